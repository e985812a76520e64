// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The argument glue shared by every public function (src/array_io.*): output writers (fixed
// types, fixed sizes, pre-allocated ROIs), the supported range and its scale-invariance, and the
// messages. Each case is a regression of a defect found by the hostile-input campaign (test/fuzz/).
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/resection.hpp>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace rs = cv::resection;

namespace {

// Runs f, expects a cv::Exception whose message contains every one of `parts`.
void expectError(const std::function<void()>& f, const std::vector<std::string>& parts)
{
    try
    {
        f();
        ADD_FAILURE() << "no exception; expected one mentioning " << parts.front();
    }
    catch (const cv::Exception& e)
    {
        for (const std::string& p : parts)
            EXPECT_NE(e.msg.find(p), std::string::npos)
                << "message: " << e.msg << "\nmissing: " << p;
    }
}

bool allFinite(const cv::Mat& m)
{
    cv::Mat d;
    m.convertTo(d, CV_64F);
    return cv::checkRange(d);
}

const cv::Matx33d kK(800, 0, 320, 0, 780, 240, 0, 0, 1);

// Four object points and their pixels under a known pose.
struct Scene
{
    std::vector<cv::Point3d> X{
        {-1.0, -0.5, 0.3}, {1.2, -0.4, -0.2}, {0.1, 1.1, 0.4}, {0.4, 0.2, -0.6}};
    cv::Vec3d rvec{0.2, -0.3, 0.1}, tvec{0.1, -0.2, 4.0};
    std::vector<cv::Point2d> uv;
    Scene() { cv::projectPoints(X, rvec, tvec, kK, cv::noArray(), uv); }
};

const std::vector<cv::Point3d> kTetrahedron{{0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {0.5, 0.5, 2}};

TEST(OutputWriters, FixedSizeOutputsAreCheckedBeforeAnyWrite)
{
    // OpenCV 4.6's create(n, 4) accepts a Vec4d for n = 3 or 4; the writes then ran past it.
    struct Guarded
    {
        cv::Vec4d v;
        std::array<double, 16> guard;
    };
    for (int n : {1, 3, 4})
    {
        Guarded g{};
        g.guard.fill(42.0);
        const std::vector<cv::Point3d> points(kTetrahedron.begin(),
                                              kTetrahedron.begin() + std::min(n, 4));
        if (n == 1)
        {
            rs::barycentricCoordinates(points, kTetrahedron, g.v);
            EXPECT_NEAR(g.v[0], 1.0, 1e-12);  // the first vertex
            EXPECT_NEAR(g.v[1] + g.v[2] + g.v[3], 0.0, 1e-12);
        }
        else
            expectError([&] { rs::barycentricCoordinates(points, kTetrahedron, g.v); },
                        {"lambdas", "fixed-size"});
        for (double x : g.guard)
            ASSERT_EQ(x, 42.0) << "write past a fixed-size output, n = " << n;
    }
    cv::Matx<double, 1, 4> row;
    rs::barycentricCoordinates(std::vector<cv::Point3d>{kTetrahedron[2]}, kTetrahedron, row);
    EXPECT_NEAR(row(0, 2), 1.0, 1e-12);
    cv::Vec4d four;
    expectError([&] { rs::exteriorOrientationToRvecTvec(rs::ExteriorOrientation(), four, four); },
                {"rvec", "fixed-size"});
}

TEST(OutputWriters, IntegerOutputsAreRejectedByName)
{
    const Scene s;
    cv::Mat_<int> ri, ti;
    expectError([&] { rs::exteriorOrientationToRvecTvec(rs::ExteriorOrientation(), ri, ti); },
                {"rvec", "CV_32S", "CV_32F or CV_64F"});
    expectError([&] { rs::relativeOrientationToRt(rs::RelativeOrientation(), ri, ti); },
                {"R", "CV_32S"});
    cv::Mat_<int> points3d, lambdas;
    expectError([&] { rs::barycentricCoordinates(kTetrahedron, kTetrahedron, lambdas); },
                {"lambdas", "CV_32S"});
    cv::Mat_<uchar> rvecs;
    std::vector<cv::Mat> tvecs;
    expectError([&] { rs::solveP3P(s.X, s.uv, kK, cv::noArray(), rvecs, tvecs); },
                {"rvecs", "CV_8U"});
    cv::Mat_<float> inliersF;
    cv::Mat r, t;
    std::vector<cv::Point3d> X;
    std::vector<cv::Point2d> uv;
    for (int i = 0; i < 12; ++i)
    {
        X.emplace_back(std::sin(i), std::cos(2 * i), 0.3 * i - 1.5);
    }
    cv::projectPoints(X, s.rvec, s.tvec, kK, cv::noArray(), uv);
    expectError([&] { rs::solvePnPRansac(X, uv, kK, cv::noArray(), r, t, inliersF); },
                {"inliers", "CV_32S"});
    // A threshold under the rounding of the residuals: rejected at once (with maxIterations =
    // INT_MAX the loop ran to its support bound, for seconds, to find no inlier).
    rs::RansacParams tiny;
    tiny.threshold = 1e-300;
    tiny.maxIterations = std::numeric_limits<int>::max();
    expectError([&] { rs::solvePnPRansac(X, uv, kK, cv::noArray(), r, t, cv::noArray(), tiny); },
                {"params.threshold = 1e-300", "rounding"});
}

TEST(OutputWriters, PreallocatedRegionsOfInterestAreWrittenInPlace)
{
    cv::Mat big(6, 8, CV_64F, cv::Scalar(-7.0));
    cv::Mat roi = big(cv::Rect(2, 1, 4, 3));  // 3x4, not continuous
    ASSERT_FALSE(roi.isContinuous());
    const std::vector<cv::Point3d> points(kTetrahedron.begin(), kTetrahedron.begin() + 3);
    rs::barycentricCoordinates(points, kTetrahedron, roi);
    EXPECT_EQ(roi.data, big.ptr(1, 2));  // the caller's buffer
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(big.at<double>(1 + i, 2 + i), 1.0, 1e-12);
    EXPECT_EQ(big.at<double>(0, 0), -7.0);
    EXPECT_EQ(big.at<double>(1, 6), -7.0);

    cv::Mat bigR(5, 5, CV_64F, cv::Scalar(0.0));
    cv::Mat R = bigR(cv::Rect(1, 1, 3, 3)), tcol = bigR(cv::Rect(4, 0, 1, 3));
    const rs::RelativeOrientation ro = rs::relativeOrientationFromAngles(0.1, 0.2, 0.3, -0.1, 0.05);
    rs::relativeOrientationToRt(ro, R, tcol);
    EXPECT_EQ(R.data, bigR.ptr(1, 1));
    EXPECT_EQ(tcol.data, bigR.ptr(0, 4));
    cv::Mat Rref, tref;
    rs::relativeOrientationToRt(ro, Rref, tref);
    EXPECT_LT(cv::norm(R, Rref), 1e-15);
    EXPECT_LT(cv::norm(tcol, tref), 1e-15);
    cv::Mat_<float> bigF(4, 4, 0.f);  // a fixed CV_32F ROI is written in place, in CV_32F
    cv::Mat_<float> tF = bigF(cv::Rect(1, 1, 1, 3));
    rs::relativeOrientationToRt(ro, cv::noArray(), tF);
    EXPECT_EQ(tF.data, bigF.ptr(1, 1));
    EXPECT_LT(cv::norm(tF, cv::Mat_<float>(tref)), 1e-6);
}

TEST(SupportedRange, RotationsAtExtremeMagnitudes)
{
    // |rvec| = 1e149: still a rotation (the norm of r does not overflow).
    const rs::ExteriorOrientation eo =
        rs::exteriorOrientationFromRvecTvec(cv::Vec3d(1e149, -2e149, 3e148), cv::Vec3d(1, 2, 3));
    EXPECT_TRUE(allFinite(cv::Mat(eo.R)));
    EXPECT_LT(cv::norm(eo.R * eo.R.t(), cv::Matx33d::eye()), 1e-12);
    expectError([] { rs::exteriorOrientationFromRvecTvec(cv::Vec3d(1e155, 0, 0), cv::Vec3d()); },
                {"rvec", "1e+155", "scale"});

    // Pope parameters need not be normalised, at any magnitude.
    const cv::Vec4d q(0.3, -0.5, 0.7, 0.1);
    const cv::Matx33d R = rs::popeToRotationMatrix(q);
    for (double s : {1e200, 1e-161, 1e-300, 1e300, 1e-322})
        EXPECT_LT(cv::norm(rs::popeToRotationMatrix(q * s), R), 1e-14) << s;
    rs::ExteriorOrientation big;
    big.pope = q * 1e200;
    cv::Mat r1, t1, r2, t2;
    rs::exteriorOrientationToRvecTvec(big, r1, t1);
    big.pope = q;
    rs::exteriorOrientationToRvecTvec(big, r2, t2);
    EXPECT_LT(cv::norm(r1, r2), 1e-14);

    // The is-a-rotation tests are NaN-safe: 1e300 R overflows R R^T, and is no rotation.
    expectError([&] { rs::rotationMatrixToPope(R * 1e300); }, {"not a rotation"});
    expectError([&] { rs::relativeOrientationFromRt(cv::Mat(R * 1e300), cv::Vec3d(1, 0, 0)); },
                {"not a rotation"});
    // The base direction of a huge or tiny t is that of the unit t.
    const rs::RelativeOrientation unit =
        rs::relativeOrientationFromRt(cv::Mat(R), cv::Vec3d(1, 0, 0));
    for (double s : {1e149, 1e-300})
    {
        const rs::RelativeOrientation o =
            rs::relativeOrientationFromRt(cv::Mat(R), cv::Vec3d(s, 0, 0));
        EXPECT_LT(cv::norm(o.baseDirection - unit.baseDirection), 1e-15) << s;
        EXPECT_NEAR(o.kappa2, unit.kappa2, 1e-15);
    }
}

TEST(SupportedRange, CriticalConicAndAngleAtExtremeScales)
{
    rs::ExteriorOrientation a, b;
    b.station = cv::Vec3d(0.3, -0.2, 0.1);
    b.pope = cv::Vec4d(0.99, 0.05, -0.1, 0.02);
    for (double f : {1e-149, 1e-20, 1.0, 1e20, 1e149})
    {
        const cv::Matx33d C = rs::criticalConic(a, b, f);
        EXPECT_TRUE(allFinite(cv::Mat(C))) << f;
        EXPECT_NEAR(cv::norm(C), 1.0, 1e-12) << f;
        const double angle = rs::criticalCurveAngle(a, b, cv::Point2d(0.1 * f, -0.05 * f), f);
        EXPECT_TRUE(std::isfinite(angle) && angle >= 0.0) << f;
        // The angle is a property of the ray: the same at every unit of the image coordinates.
        EXPECT_NEAR(angle, rs::criticalCurveAngle(a, b, cv::Point2d(0.1, -0.05), 1.0), 1e-12) << f;
    }
    expectError([&] { rs::criticalConic(a, b, 1e160); }, {"principalDistance", "1e+160", "scale"});

    cv::Mat r1 = cv::Mat::zeros(3, 1, CV_64F), t1 = cv::Mat::zeros(3, 1, CV_64F);
    cv::Mat r2 = (cv::Mat_<double>(3, 1) << 0.1, -0.2, 0.05),
            t2 = (cv::Mat_<double>(3, 1) << 1, 0, 0);
    for (double fx : {1e-149, 1e149})
    {
        const cv::Matx33d K(fx, 0, 320, 0, fx, 240, 0, 0, 1);
        const cv::Matx33d C = rs::criticalConicPixels(r1, t1, r2, t2, K);
        EXPECT_TRUE(allFinite(cv::Mat(C))) << fx;
    }
    for (double fx : {1e-300, 1e300, 4.9e-324})
    {
        const cv::Matx33d K(fx, 0, 320, 0, fx, 240, 0, 0, 1);
        expectError([&] { rs::criticalConicPixels(r1, t1, r2, t2, K); }, {"fx", "scale"});
        expectError(
            [&] {
                rs::criticalCurveAnglePixels(r1, t1, r2, t2, K, cv::noArray(), {100, 50});
            },
            {"fx", "scale"});
    }
    // A pixel whose ray lies (numerically) in the image plane is a scale problem too.
    const cv::Matx33d tiny(1e-140, 0, 0, 0, 1e-140, 0, 0, 0, 1);
    expectError(
        [&] {
            rs::criticalCurveAnglePixels(r1, t1, r2, t2, tiny, cv::noArray(), {1e-100, 0});
        },
        {"slope", "scale"});
}

TEST(SupportedRange, ResectionIsScaleInvariant)
{
    const Scene s;
    std::vector<cv::Mat> rvecs, tvecs;
    const int n = rs::solveP3P(std::vector<cv::Point3d>(s.X.begin(), s.X.begin() + 3),
                               std::vector<cv::Point2d>(s.uv.begin(), s.uv.begin() + 3), kK,
                               cv::noArray(), rvecs, tvecs);
    ASSERT_GE(n, 2);
    for (double scale : {1e-140, 1e-60, 1e60, 1e140})
    {
        std::vector<cv::Point3d> Xs;
        for (int i = 0; i < 3; ++i)
            Xs.push_back(s.X[i] * scale + cv::Point3d(3, -2, 1) * scale);
        std::vector<cv::Mat> rv, tv;
        ASSERT_EQ(rs::solveP3P(Xs, std::vector<cv::Point2d>(s.uv.begin(), s.uv.begin() + 3), kK,
                               cv::noArray(), rv, tv),
                  n)
            << scale;
        for (int i = 0; i < n; ++i)
        {
            EXPECT_LT(cv::norm(rv[i], rvecs[i]), 1e-9) << scale;
            // x_cam = R X + t: the camera-frame point of the shifted, scaled X.
            cv::Matx33d R;
            cv::Rodrigues(rv[i], R);
            const cv::Vec3d xc = R * cv::Vec3d(Xs[0].x, Xs[0].y, Xs[0].z) + cv::Vec3d(tv[i]);
            cv::Matx33d R0;
            cv::Rodrigues(rvecs[i], R0);
            const cv::Vec3d xc0 =
                R0 * cv::Vec3d(s.X[0].x, s.X[0].y, s.X[0].z) + cv::Vec3d(tvecs[i]);
            EXPECT_LT(cv::norm(xc * (1.0 / scale) - xc0), 1e-8 * cv::norm(xc0)) << scale;
        }
    }
    std::vector<cv::Point3d> huge = s.X;
    huge[1].x = 1e300;
    expectError([&] { rs::solveP3P(huge, s.uv, kK, cv::noArray(), rvecs, tvecs); },
                {"objectPoints", "point 1 coordinate 0", "1e+300", "scale"});
}

TEST(SupportedRange, BarycentricCoordinatesAreScaleInvariantAndRejectFlatTetrahedra)
{
    const std::vector<cv::Point3d> P{{0.3, 0.4, 0.5}, {1, 1, 1}, {-2, 0.5, 3}};
    cv::Mat L0;
    rs::barycentricCoordinates(P, kTetrahedron, L0);
    for (double s : {1e-200, 1e-100, 1e100, 1e149})
    {
        std::vector<cv::Point3d> Ps, Ts;
        for (const cv::Point3d& p : P)
            Ps.push_back((p + cv::Point3d(5, 6, 7)) * s);
        for (const cv::Point3d& p : kTetrahedron)
            Ts.push_back((p + cv::Point3d(5, 6, 7)) * s);
        cv::Mat L;
        rs::barycentricCoordinates(Ps, Ts, L);
        EXPECT_LT(cv::norm(L, L0, cv::NORM_INF), 1e-12) << s;
    }
    const std::vector<cv::Point3d> collinear{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3.3, 3.3, 3.3}};
    cv::Mat L;
    expectError([&] { rs::barycentricCoordinates(P, collinear, L); }, {"flat"});
    const std::vector<cv::Point3d> nearlyCollinear{
        {0, 0, 0}, {1, 1e-9, 0}, {2, 0, 1e-9}, {3, 1e-9, 1e-9}};
    expectError([&] { rs::barycentricCoordinates(P, nearlyCollinear, L); }, {"flat"});
}

TEST(SupportedRange, RelativeOrientationScaleProblemsAreNamed)
{
    std::vector<cv::Point2d> p1, p2;
    for (int i = 0; i < 12; ++i)
    {
        p1.emplace_back(100 + 37 * i, 80 + 23 * ((i * 7) % 11));
        p2.emplace_back(90 + 35 * i + 3 * (i % 3), 85 + 23 * ((i * 7) % 11));
    }
    std::vector<rs::RelativeOrientation> sols;
    for (double fx : {4.9e-324, 1e-300, 1e300})
    {
        const cv::Matx33d K(fx, 0, 320, 0, fx, 240, 0, 0, 1);
        expectError(
            [&] { rs::relativeOrientation(p1, p2, K, cv::noArray(), K, cv::noArray(), sols); },
            {"cameraMatrix1", "fx", "scale"});
    }
    const cv::Matx33d far(1e100, 0, 320, 0, 1e100, 240, 0, 0, 1);
    expectError(
        [&] { rs::relativeOrientation(p1, p2, far, cv::noArray(), far, cv::noArray(), sols); },
        {"points1", "rad", "scale"});
    const cv::Matx33d anisotropic(1e-140, 0, 320, 0, 969, 240, 0, 0, 1);  // fuzzer finding
    expectError(
        [&] {
            rs::relativeOrientation(p1, p2, anisotropic, cv::noArray(), kK, cv::noArray(), sols);
        },
        {"cameraMatrix1", "fy / fx", "scale"});
    rs::RelativeOrientationParams creeping;  // a refinement allowed INT_MAX iterations
    creeping.maxIterations = std::numeric_limits<int>::max();
    expectError(
        [&] {
            rs::relativeOrientation(p1, p2, kK, cv::noArray(), kK, cv::noArray(), sols, creeping);
        },
        {"params.maxIterations = 2147483647", "[1, 1000]"});
    rs::RelativeOrientationParams params;
    params.yParallaxThreshold = 1e300;
    expectError(
        [&] {
            rs::relativeOrientation(p1, p2, kK, cv::noArray(), kK, cv::noArray(), sols, params);
        },
        {"yParallaxThreshold", "1e+300"});
}

TEST(OutputWriters, FloatOutputsOfResultsBeyondFloatRangeAreRejected)
{
    // A station at 1e140 gives tvec ~ 1e140: a CV_32F output would hold inf.
    rs::ExteriorOrientation eo;
    eo.station = cv::Vec3d(1e140, -2e140, 3e140);
    cv::Mat_<float> rf, tf;
    expectError([&] { rs::exteriorOrientationToRvecTvec(eo, rf, tf); }, {"tvec", "float"});
    cv::Mat rd, td;
    rs::exteriorOrientationToRvecTvec(eo, rd, td);
    EXPECT_TRUE(allFinite(td));
    const Scene s;
    std::vector<cv::Point3d> far;
    for (const cv::Point3d& p : s.X)
        far.push_back(p * 1e140);
    std::vector<cv::Mat> rv;
    cv::Mat_<float> tvf;
    expectError([&] { rs::solveP3P(far, s.uv, kK, cv::noArray(), rv, tvf); }, {"tvecs", "float"});
}

TEST(SupportedRange, RelativeOrientationImageUnitsBeyond1e75AreAScaleProblem)
{
    // Eigenvalues in image units^4 would overflow: c = 1e100 with coordinates of the same scale.
    std::vector<cv::Point2d> a, b;
    for (int i = 0; i < 12; ++i)
    {
        a.emplace_back(1e99 * std::sin(1.3 * i), 1e99 * std::cos(0.7 * i));
        b.emplace_back(1e99 * std::sin(1.3 * i + 0.2), 1e99 * std::cos(0.7 * i) + 3e97 * (i % 3));
    }
    std::vector<rs::RelativeOrientation> sols;
    rs::RelativeOrientationReport report;
    expectError(
        [&] {
            rs::relativeOrientationPhotogrammetric(a, b, 1e100, sols,
                                                   rs::RelativeOrientationParams(), report);
        },
        {"1e+100", "1e75", "scale"});
}

TEST(Messages, RejectionsNameTheArgumentAndTheValue)
{
    const Scene s;
    std::vector<cv::Mat> rv, tv;
    cv::Matx33d K = kK;
    K(0, 0) = -3;
    expectError([&] { rs::solveP3P(s.X, s.uv, K, cv::noArray(), rv, tv); },
                {"cameraMatrix", "fx = -3"});
    expectError([&] { rs::solveP3P(s.X, s.uv, kK, std::vector<double>(3, 0.1), rv, tv); },
                {"distCoeffs", "has 3 elements", "4, 5, 8, 12 or 14"});
    std::vector<cv::Point2d> nan = s.uv;
    nan[2].y = std::nan("");
    expectError([&] { rs::solveP3P(s.X, nan, kK, cv::noArray(), rv, tv); },
                {"imagePoints", "point 2 coordinate 1", "nan"});
    expectError([&] { rs::solveP3P(cv::Mat(4, 3, CV_8U), s.uv, kK, cv::noArray(), rv, tv); },
                {"objectPoints", "CV_8U"});
    expectError(
        [&] { rs::solveP3P(cv::Mat::zeros(4, 5, CV_64F), s.uv, kK, cv::noArray(), rv, tv); },
        {"objectPoints", "4x5"});
    std::vector<rs::ExteriorOrientation> sol;
    expectError([&] { rs::spaceResection(s.X, s.uv, 0.0, sol); }, {"principalDistance = 0"});
    expectError([&] { rs::popeToRotationMatrix(cv::Vec4d(0, 0, 0, 0)); }, {"pope", "(0, 0, 0, 0)"});
}

}  // namespace
