// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Scale invariance of the solvers: one scene in object units from 1e-3 to 1e6 (points and camera
// centres scaled together) gives the same success and the same angles at every scale; lengths
// scale with the units. A threshold that is absolute in object units would break one end.
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "opencv2/resection/absolute_orientation.hpp"
#include "opencv2/resection/p3p.hpp"
#include "opencv2/resection/pnp_ransac.hpp"
#include "opencv2/resection/twin_p4p.hpp"
#include "p3p_core.hpp"
#include "twin_p4p_core.hpp"

namespace {

const double kUnits[] = {1e-3, 1e-1, 1.0, 1e3, 1e6};

// Angles agree to this (radians) at every scale; relative lengths to kLengthTolerance (closed
// forms); iterated results to their stopping rules (kIteratedTolerance: a relative cost decrease
// of 1e-10 leaves ~1e-9 of the distances) and intersections to the rounding of the normalisation
// times their conditioning (kIntersectionTolerance, a 1:3 base to distance ratio).
constexpr double kAngleTolerance = 1e-9;
constexpr double kLengthTolerance = 1e-9;
constexpr double kIteratedTolerance = 1e-8;
constexpr double kIntersectionTolerance = 1e-7;

const cv::Matx33d kCamera(800, 0, 320, 0, 800, 240, 0, 0, 1);

// The angle of A B^T, through the quaternion (accurate near zero, unlike acos of the trace).
double rotationAngle(const cv::Matx33d& A, const cv::Matx33d& B)
{
    Eigen::Matrix3d D;
    cv::cv2eigen(cv::Matx33d(A * B.t()), D);
    const Eigen::Quaterniond q(D);
    return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

cv::Matx33d rotationOf(const cv::Vec3d& rvec)
{
    cv::Matx33d R;
    cv::Rodrigues(rvec, R);
    return R;
}

// A camera looking at points around the origin (unit size) from about 6 units away.
struct Scene
{
    std::vector<cv::Point3d> X;  // unit object units
    cv::Matx33d R;
    cv::Vec3d t;  // x_cam = R X + t

    cv::Point2d pixel(const cv::Point3d& P, double noise, std::mt19937& rng) const
    {
        std::normal_distribution<double> n(0.0, 1.0);
        const cv::Vec3d c = R * cv::Vec3d(P.x, P.y, P.z) + t;
        return cv::Point2d(kCamera(0, 0) * c[0] / c[2] + kCamera(0, 2) + noise * n(rng),
                           kCamera(1, 1) * c[1] / c[2] + kCamera(1, 2) + noise * n(rng));
    }
};

Scene makeScene(int points, std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Scene s;
    for (int i = 0; i < points; ++i)
        s.X.emplace_back(u(rng), u(rng), u(rng));
    s.R = rotationOf(cv::Vec3d(0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng)));
    s.t = cv::Vec3d(0.2 * u(rng), 0.2 * u(rng), 6.0);
    return s;
}

std::vector<cv::Point3d> scaled(const std::vector<cv::Point3d>& X, double s)
{
    std::vector<cv::Point3d> out;
    for (const cv::Point3d& P : X)
        out.emplace_back(s * P.x, s * P.y, s * P.z);
    return out;
}

// Solutions of cv::resection::solveP3P as (R, t) pairs.
int solveP3P(const std::vector<cv::Point3d>& X, const std::vector<cv::Point2d>& x,
             std::vector<cv::Matx33d>& R, std::vector<cv::Vec3d>& t)
{
    std::vector<cv::Mat> rvecs, tvecs;
    const int n = cv::resection::solveP3P(X, x, kCamera, cv::noArray(), rvecs, tvecs);
    R.clear();
    t.clear();
    for (int k = 0; k < n; ++k)
    {
        R.push_back(rotationOf(cv::Vec3d(rvecs[k])));
        t.push_back(cv::Vec3d(tvecs[k]));
    }
    return n;
}

}  // namespace

// The P3P kernel on raw (not normalised) object points, and solveP3P through its glue.
TEST(ScaleInvariance, P3P)
{
    std::mt19937 rng(20261222);
    for (int trial = 0; trial < 50; ++trial)
    {
        const Scene scene = makeScene(4, rng);
        std::vector<cv::Point2d> x;
        for (const cv::Point3d& P : scene.X)
            x.push_back(scene.pixel(P, 0.0, rng));
        std::vector<cv::Matx33d> R1;
        std::vector<cv::Vec3d> t1;
        const int n1 = solveP3P(scene.X, x, R1, t1);
        ASSERT_GE(n1, 1) << "trial " << trial;
        Eigen::Matrix3d P1, B;
        for (int k = 0; k < 3; ++k)
        {
            P1.col(k) = Eigen::Vector3d(scene.X[k].x, scene.X[k].y, scene.X[k].z);
            B.col(k) = Eigen::Vector3d((x[k].x - 320) / 800, (x[k].y - 240) / 800, 1.0);
        }
        std::vector<cv::resection::core::P3PSolution> k1;
        const int kernel1 = cv::resection::core::solveP3PZengWang(P1, B, k1);
        for (double s : kUnits)
        {
            std::vector<cv::Matx33d> R;
            std::vector<cv::Vec3d> t;
            ASSERT_EQ(solveP3P(scaled(scene.X, s), x, R, t), n1) << "units " << s;
            // The same solutions (their order may differ: roots that rounding reorders).
            for (int k = 0; k < n1; ++k)
            {
                int j = 0;
                for (int i = 1; i < n1; ++i)
                    if (rotationAngle(R[i], R1[k]) < rotationAngle(R[j], R1[k]))
                        j = i;
                EXPECT_LE(rotationAngle(R[j], R1[k]), kAngleTolerance) << "units " << s;
                EXPECT_LE(cv::norm(t[j] - s * t1[k]), kLengthTolerance * s * cv::norm(t1[k]));
            }
            std::vector<cv::resection::core::P3PSolution> ks;
            ASSERT_EQ(cv::resection::core::solveP3PZengWang(s * P1, B, ks), kernel1)
                << "kernel, units " << s;
            for (int k = 0; k < kernel1; ++k)
            {
                double angle = HUGE_VAL;
                int j = 0;
                for (int i = 0; i < kernel1; ++i)
                {
                    const double a = Eigen::AngleAxisd(ks[i].R * k1[k].R.transpose()).angle();
                    if (a < angle)
                        angle = a, j = i;
                }
                EXPECT_LE(angle, kAngleTolerance) << "kernel, units " << s;
                EXPECT_LE((ks[j].station - s * k1[k].station).norm(),
                          kLengthTolerance * s * k1[k].station.norm());
            }
        }
    }
}

// Step one of the twin P4P (both variants, kernel on raw points) and the intersection.
TEST(ScaleInvariance, TwinP4P)
{
    std::mt19937 rng(7);
    const cv::Matx33d Rr = rotationOf(cv::Vec3d(0.05, -0.3, 0.02));
    for (int trial = 0; trial < 20; ++trial)
    {
        const Scene left = makeScene(10, rng);
        Scene right = left;
        right.R = Rr * left.R;
        right.t = Rr * left.t + cv::Vec3d(-2.0, 0.1, 0.3);
        std::vector<cv::Point2d> xl, xr;
        for (const cv::Point3d& P : left.X)
        {
            xl.push_back(left.pixel(P, 0.1, rng));
            xr.push_back(right.pixel(P, 0.1, rng));
        }
        const std::vector<cv::Point3d> known(left.X.begin(), left.X.begin() + 4);
        const std::vector<cv::Point2d> kl(xl.begin(), xl.begin() + 4),
            kr(xr.begin(), xr.begin() + 4);
        const std::vector<cv::Point2d> ul(xl.begin() + 4, xl.end()), ur(xr.begin() + 4, xr.end());
        cv::resection::core::Matrix34d X1, rays;
        for (int k = 0; k < 4; ++k)
        {
            X1.col(k) = Eigen::Vector3d(known[k].x, known[k].y, known[k].z);
            rays.col(k) = Eigen::Vector3d((kl[k].x - 320) / 800, (kl[k].y - 240) / 800, 1.0);
        }
        for (const bool refine : {false, true})
        {
            const cv::Vec4d D1 =
                cv::resection::knownPointDistances(known, kl, kCamera, cv::noArray(), refine);
            Eigen::Vector4d K1;
            ASSERT_TRUE(cv::resection::core::knownPointDistances(X1, rays, refine, K1));
            for (double s : kUnits)
            {
                const cv::Vec4d D = cv::resection::knownPointDistances(
                    scaled(known, s), kl, kCamera, cv::noArray(), refine);
                EXPECT_LE(cv::norm(D - s * D1), kIteratedTolerance * s * cv::norm(D1))
                    << "units " << s << " refine " << refine;
                Eigen::Vector4d K;
                ASSERT_TRUE(cv::resection::core::knownPointDistances(s * X1, rays, refine, K))
                    << "kernel, units " << s << " refine " << refine;
                EXPECT_LE((K - s * K1).norm(), kIteratedTolerance * s * K1.norm())
                    << "kernel, units " << s << " refine " << refine;
            }
        }
        cv::Mat P1;
        cv::resection::intersectTwinP4P(known, kl, kr, ul, ur, kCamera, cv::noArray(), kCamera,
                                        cv::noArray(), P1);
        for (double s : kUnits)
        {
            cv::Mat P;
            cv::resection::intersectTwinP4P(scaled(known, s), kl, kr, ul, ur, kCamera,
                                            cv::noArray(), kCamera, cv::noArray(), P);
            ASSERT_EQ(P.rows, P1.rows);
            EXPECT_LE(cv::norm(P - s * P1), kIntersectionTolerance * s * cv::norm(P1))
                << "units " << s;
        }
    }
}

// The similarity of two point sets, both in the same units.
TEST(ScaleInvariance, AbsoluteOrientation)
{
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0.0, 1e-3);
    for (int trial = 0; trial < 20; ++trial)
    {
        const Scene scene = makeScene(8, rng);
        const double modelScale = 0.37;
        std::vector<cv::Point3d> model, object;
        for (const cv::Point3d& P : scene.X)
        {
            const cv::Vec3d o = scene.R * cv::Vec3d(P.x, P.y, P.z) + scene.t;
            model.emplace_back(modelScale * P.x, modelScale * P.y, modelScale * P.z);
            object.emplace_back(o[0] + noise(rng), o[1] + noise(rng), o[2] + noise(rng));
        }
        cv::Matx33d R1;
        cv::Vec3d t1;
        double scale1 = 0;
        ASSERT_TRUE(cv::resection::estimateSimilarity3D(model, object, R1, t1, scale1));
        for (double s : kUnits)
        {
            cv::Matx33d R;
            cv::Vec3d t;
            double scale = 0;
            ASSERT_TRUE(cv::resection::estimateSimilarity3D(scaled(model, s), scaled(object, s), R,
                                                            t, scale))
                << "units " << s;
            EXPECT_LE(rotationAngle(R, R1), kAngleTolerance) << "units " << s;
            EXPECT_NEAR(scale / scale1, 1.0, kLengthTolerance) << "units " << s;
            EXPECT_LE(cv::norm(t - s * t1), kLengthTolerance * s * cv::norm(t1)) << "units " << s;
        }
    }
}

// solvePnPRansac: P3P samples, scoring in pixels, the Levenberg-Marquardt refinement of the pose.
TEST(ScaleInvariance, PoseRefinementInPnPRansac)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 10; ++trial)
    {
        const Scene scene = makeScene(60, rng);
        std::vector<cv::Point2d> x;
        for (size_t i = 0; i < scene.X.size(); ++i)
            x.push_back(i % 5 == 4 ? cv::Point2d(640 * u(rng), 480 * u(rng))  // 20 % outliers
                                   : scene.pixel(scene.X[i], 0.5, rng));
        cv::resection::RansacParams params;
        params.threshold = 2.0;
        params.seed = 5 + trial;
        cv::Vec3d r1, t1;
        std::vector<int> in1;
        ASSERT_TRUE(
            cv::resection::solvePnPRansac(scene.X, x, kCamera, cv::noArray(), r1, t1, in1, params));
        for (double s : kUnits)
        {
            cv::Vec3d r, t;
            std::vector<int> in;
            ASSERT_TRUE(cv::resection::solvePnPRansac(scaled(scene.X, s), x, kCamera, cv::noArray(),
                                                      r, t, in, params))
                << "units " << s;
            EXPECT_EQ(in, in1) << "units " << s;
            // The refined pose is a minimum of the pixel errors: to 1e-7 rad (its stopping rule
            // is a relative cost decrease of 1e-12) whatever the units.
            EXPECT_LE(rotationAngle(rotationOf(r), rotationOf(r1)), 1e-7) << "units " << s;
            EXPECT_LE(cv::norm(t - s * t1), 1e-7 * s * cv::norm(t1)) << "units " << s;
        }
    }
}
