// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Accepted input layouts and types of cv::resection::solveP3P / spaceResection, output layouts,
// and the errors for bad input.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/resection.hpp>

#include <cmath>
#include <limits>

namespace {

// A well-conditioned instance: four points in front of a camera with a known pose.
struct Instance
{
    std::vector<cv::Point3d> X;
    std::vector<cv::Point2d> uv;
    cv::Matx33d K{800, 0, 320, 0, 780, 240, 0, 0, 1};
    cv::Vec3d rvec{0.2, -0.3, 0.1}, tvec{0.1, -0.2, 4.0};

    Instance()
    {
        X = {{-1.0, -0.5, 0.3}, {1.2, -0.4, -0.2}, {0.1, 1.1, 0.4}, {0.4, 0.2, -0.6}};
        cv::projectPoints(X, rvec, tvec, K, cv::noArray(), uv);
    }
};

double poseError(const cv::Mat& r, const cv::Mat& t, const cv::Vec3d& rt, const cv::Vec3d& tt)
{
    cv::Mat R, Rt;
    cv::Rodrigues(r, R);
    cv::Rodrigues(rt, Rt);
    return cv::norm(R - Rt) + cv::norm(t.reshape(1, 3) - cv::Mat(tt));
}

// Index of the true pose among the solutions, -1 if absent.
int findTruth(const std::vector<cv::Mat>& rvecs, const std::vector<cv::Mat>& tvecs,
              const Instance& in, double tol)
{
    for (size_t i = 0; i < rvecs.size(); ++i)
        if (poseError(rvecs[i], tvecs[i], in.rvec, in.tvec) < tol)
            return static_cast<int>(i);
    return -1;
}

TEST(P3PInput, FourPointsPutTheTruePoseFirst)
{
    Instance in;
    std::vector<cv::Mat> rvecs, tvecs;
    const int n = cv::resection::solveP3P(in.X, in.uv, in.K, cv::noArray(), rvecs, tvecs);
    ASSERT_GE(n, 1);
    ASSERT_EQ(rvecs.size(), static_cast<size_t>(n));
    EXPECT_EQ(findTruth(rvecs, tvecs, in, 1e-9), 0);
    for (int i = 0; i < n; ++i)
    {
        EXPECT_EQ(rvecs[i].type(), CV_64F);
        EXPECT_EQ(rvecs[i].total(), 3u);
    }
}

TEST(P3PInput, AllLayoutsAndDepthsAgree)
{
    Instance in;
    std::vector<cv::Mat> r0, t0;
    ASSERT_GE(cv::resection::solveP3P(in.X, in.uv, in.K, cv::noArray(), r0, t0), 1);
    const cv::Mat X64 = cv::Mat(in.X).reshape(1, 4).clone();  // 4x3 1-channel
    const cv::Mat x64 = cv::Mat(in.uv).reshape(1, 4).clone();
    cv::Mat X32, x32;
    X64.convertTo(X32, CV_32F);
    x64.convertTo(x32, CV_32F);
    std::vector<cv::Point3f> Xf(in.X.begin(), in.X.end());
    std::vector<cv::Point2f> xf(in.uv.begin(), in.uv.end());
    // A non-continuous view: every other column of a wider matrix.
    cv::Mat wide(4, 6, CV_64F);
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 3; ++k)
            wide.at<double>(i, 2 * k) = X64.at<double>(i, k);
    cv::Mat wideView(4, 3, CV_64F, wide.data, 6 * sizeof(double));  // stride 6, not continuous
    cv::Mat roi = cv::Mat(8, 3, CV_64F, cv::Scalar(0)).rowRange(0, 8);
    X64.copyTo(roi.rowRange(0, 4));
    cv::Mat big(4, 4, CV_64F, cv::Scalar(0));
    X64.copyTo(big.colRange(0, 3));
    const cv::Mat nonContinuous = big.colRange(0, 3);
    ASSERT_FALSE(nonContinuous.isContinuous());

    struct Layout
    {
        const char* name;
        cv::Mat X, x;
        double tol;  // float inputs carry 1e-7 relative rounding of the data
    };
    const std::vector<Layout> layouts = {
        {"Nx3 / Nx2 CV_64F", X64, x64, 1e-12},
        {"1xN 3-channel / 1xN 2-channel", X64.reshape(3, 1), x64.reshape(2, 1), 1e-12},
        {"Nx1 3-channel / Nx1 2-channel", X64.reshape(3, 4), x64.reshape(2, 4), 1e-12},
        {"Nx3 CV_32F", X32, x32, 1e-4},
        {"vector<Point3f>", cv::Mat(Xf), cv::Mat(xf), 1e-4},
        {"non-continuous Nx3", nonContinuous, x64, 1e-12},
    };
    for (const Layout& l : layouts)
    {
        std::vector<cv::Mat> r, t;
        const int n = cv::resection::solveP3P(l.X, l.x, in.K, cv::noArray(), r, t);
        ASSERT_EQ(n, static_cast<int>(r0.size())) << l.name;
        for (int i = 0; i < n; ++i)
        {
            EXPECT_LT(cv::norm(r[i] - r0[i]), l.tol) << l.name;
            EXPECT_LT(cv::norm(t[i] - t0[i]), l.tol * 10) << l.name;
        }
    }
    // The camera matrix as CV_32F too.
    std::vector<cv::Mat> r, t;
    ASSERT_EQ(cv::resection::solveP3P(in.X, in.uv, cv::Matx33f(in.K), cv::noArray(), r, t),
              static_cast<int>(r0.size()));
    EXPECT_LT(cv::norm(r[0] - r0[0]), 1e-4);
}

TEST(P3PInput, OutputLayouts)
{
    Instance in;
    std::vector<cv::Mat> r0, t0;
    const int n = cv::resection::solveP3P(in.X, in.uv, in.K, cv::noArray(), r0, t0);
    ASSERT_GE(n, 1);
    // std::vector<Vec3d>: one element per solution.
    std::vector<cv::Vec3d> rv, tv;
    ASSERT_EQ(cv::resection::solveP3P(in.X, in.uv, in.K, cv::noArray(), rv, tv), n);
    ASSERT_EQ(rv.size(), static_cast<size_t>(n));
    EXPECT_LT(cv::norm(cv::Mat(rv[0]) - r0[0]), 1e-15);
    EXPECT_LT(cv::norm(cv::Mat(tv[0]) - t0[0]), 1e-15);
    // A caller-fixed float depth.
    std::vector<cv::Mat> rf(1), tf(1);
    rf[0].create(3, 1, CV_32F);
    std::vector<cv::Vec3f> rvf, tvf;
    ASSERT_EQ(cv::resection::solveP3P(in.X, in.uv, in.K, cv::noArray(), rvf, tvf), n);
    EXPECT_NEAR(rvf[0][0], r0[0].at<double>(0), 1e-6);
    // Reusing output vectors with stale content: they are resized to the solution count.
    std::vector<cv::Mat> stale(7), stale2(7);
    ASSERT_EQ(cv::resection::solveP3P(in.X, in.uv, in.K, cv::noArray(), stale, stale2), n);
    EXPECT_EQ(stale.size(), static_cast<size_t>(n));
    // std::vector<UMat> (cv2's UMat variant passes these): the same values, 3x1 CV_64F each.
    std::vector<cv::UMat> ru, tu;
    ASSERT_EQ(cv::resection::solveP3P(in.X, in.uv, in.K, cv::noArray(), ru, tu), n);
    ASSERT_EQ(ru.size(), static_cast<size_t>(n));
    ASSERT_EQ(tu.size(), static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
    {
        const cv::Mat r = ru[i].getMat(cv::ACCESS_READ), t = tu[i].getMat(cv::ACCESS_READ);
        EXPECT_EQ(r.type(), CV_64F);
        EXPECT_EQ(r.size(), cv::Size(1, 3));
        EXPECT_EQ(cv::norm(r - r0[i], cv::NORM_INF), 0.0);
        EXPECT_EQ(cv::norm(t - t0[i], cv::NORM_INF), 0.0);
    }
}

TEST(P3PInput, DistortedPixelsAreUndistorted)
{
    Instance in;
    const cv::Vec<double, 5> dist(-0.2, 0.05, 0.001, -0.002, 0.0);
    std::vector<cv::Point2d> distorted;
    cv::projectPoints(in.X, in.rvec, in.tvec, in.K, dist, distorted);
    std::vector<cv::Mat> r, t;
    ASSERT_GE(cv::resection::solveP3P(in.X, distorted, in.K, dist, r, t), 1);
    // cv::undistortPoints iterates: its accuracy (~1e-9 px here) bounds the pose accuracy.
    EXPECT_EQ(findTruth(r, t, in, 1e-6), 0);
    // All-zero coefficients are no distortion.
    std::vector<cv::Mat> r0, t0;
    ASSERT_GE(cv::resection::solveP3P(in.X, in.uv, in.K, cv::Mat::zeros(1, 5, CV_64F), r0, t0), 1);
    EXPECT_EQ(findTruth(r0, t0, in, 1e-9), 0);
}

TEST(P3PInput, ThreePointsGiveEverySolutionInFront)
{
    Instance in;
    std::vector<cv::Point3d> X(in.X.begin(), in.X.begin() + 3);
    std::vector<cv::Point2d> x(in.uv.begin(), in.uv.begin() + 3);
    std::vector<cv::Mat> r, t;
    const int n = cv::resection::solveP3P(X, x, in.K, cv::noArray(), r, t);
    ASSERT_GE(n, 1);
    EXPECT_GE(findTruth(r, t, in, 1e-9), 0);
    for (int i = 0; i < n; ++i)
    {
        std::vector<cv::Point2d> back;
        cv::projectPoints(X, r[i], t[i], in.K, cv::noArray(), back);
        cv::Mat R;
        cv::Rodrigues(r[i], R);
        for (int k = 0; k < 3; ++k)
        {
            const cv::Mat Xc = R * cv::Mat(cv::Vec3d(X[k])) + t[i];
            EXPECT_GT(Xc.at<double>(2), 0.0) << "solution " << i << " point " << k;
            EXPECT_LT(cv::norm(back[k] - x[k]), 1e-8);
        }
        for (int j = 0; j < i; ++j)
            EXPECT_GT(cv::norm(r[i] - r[j]) + cv::norm(t[i] - t[j]), 1e-6) << "duplicate";
    }
}

TEST(P3PInput, ImpossibleGeometryGivesNoSolution)
{
    // Mutually orthogonal rays need R1^2 + R2^2 = |12|^2, R2^2 + R3^2 = |23|^2,
    // R3^2 + R1^2 = |31|^2: with sides 1, 1, 1.9 that forces R2^2 < 0.
    // |12| = 1, |23| = 1, |31| = 1.9 (a valid triangle: 1 + 1 > 1.9).
    const double a = 1.9 / 2.0, h = std::sqrt(1.0 - a * a);
    const std::vector<cv::Point3d> Xs = {{-a, 0, 0}, {0, h, 0}, {a, 0, 0}};
    const cv::Matx33d K(1, 0, 0, 0, 1, 0, 0, 0, 1);
    // The rays (1,0,0), (0,1,0), (0,0,1) rotated so that (1,1,1) becomes the optical axis (a
    // common rotation keeps them orthogonal): axis (1,-1,0), angle atan(sqrt 2).
    const double angle = std::atan(std::sqrt(2.0)) / std::sqrt(2.0);
    cv::Matx33d Rm;
    cv::Rodrigues(cv::Vec3d(angle, -angle, 0.0), Rm);
    std::vector<cv::Point2d> x;
    for (const cv::Vec3d& e : {cv::Vec3d(1, 0, 0), cv::Vec3d(0, 1, 0), cv::Vec3d(0, 0, 1)})
    {
        const cv::Vec3d v = Rm * e;
        ASSERT_GT(v[2], 0.1);
        x.emplace_back(v[0] / v[2], v[1] / v[2]);
    }
    std::vector<cv::Mat> r(3), t(3);
    EXPECT_EQ(cv::resection::solveP3P(Xs, x, K, cv::noArray(), r, t), 0);
    EXPECT_TRUE(r.empty());
    EXPECT_TRUE(t.empty());
}

// Expects a cv::Exception with the given code whose message contains `what`.
#define EXPECT_CV_ERROR(statement, errorCode, fragment)                               \
    do                                                                                \
    {                                                                                 \
        try                                                                           \
        {                                                                             \
            statement;                                                                \
            ADD_FAILURE() << "no exception from " #statement;                         \
        }                                                                             \
        catch (const cv::Exception& e)                                                \
        {                                                                             \
            EXPECT_EQ(e.code, errorCode) << e.what();                                 \
            EXPECT_NE(std::string(e.err).find(fragment), std::string::npos) << e.err; \
        }                                                                             \
    } while (0)

TEST(P3PInput, BadInputThrowsWithAClearMessage)
{
    Instance in;
    std::vector<cv::Mat> r, t;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    auto solve = [&](const std::vector<cv::Point3d>& X, const std::vector<cv::Point2d>& x) {
        return cv::resection::solveP3P(X, x, in.K, cv::noArray(), r, t);
    };
    const std::vector<cv::Point3d> X3(in.X.begin(), in.X.begin() + 3);
    const std::vector<cv::Point2d> x3(in.uv.begin(), in.uv.begin() + 3);

    // Counts and sizes.
    EXPECT_CV_ERROR(solve({in.X[0], in.X[1]}, {in.uv[0], in.uv[1]}), cv::Error::StsBadSize,
                    "3 or 4 points");
    std::vector<cv::Point3d> X5 = in.X;
    X5.push_back({0, 0, 1});
    std::vector<cv::Point2d> x5 = in.uv;
    x5.push_back({1, 1});
    EXPECT_CV_ERROR(solve(X5, x5), cv::Error::StsBadSize, "at most 4");
    EXPECT_CV_ERROR(solve(in.X, x3), cv::Error::StsBadSize, "imagePoints has 3 points");
    EXPECT_CV_ERROR(
        cv::resection::solveP3P(std::vector<cv::Point3d>(), x3, in.K, cv::noArray(), r, t),
        cv::Error::StsBadArg, "empty");
    EXPECT_CV_ERROR(cv::resection::solveP3P(cv::Mat(3, 4, CV_64F, cv::Scalar(1)), x3, in.K,
                                            cv::noArray(), r, t),
                    cv::Error::StsBadSize, "Nx3");
    EXPECT_CV_ERROR(cv::resection::solveP3P(X3, cv::Mat(3, 3, CV_64F, cv::Scalar(1)), in.K,
                                            cv::noArray(), r, t),
                    cv::Error::StsBadSize, "Nx2");
    // Types.
    EXPECT_CV_ERROR(
        cv::resection::solveP3P(cv::Mat(3, 3, CV_8U, cv::Scalar(1)), x3, in.K, cv::noArray(), r, t),
        cv::Error::StsUnsupportedFormat, "CV_32F or CV_64F");
    EXPECT_CV_ERROR(cv::resection::solveP3P(X3, cv::Mat(3, 2, CV_32S, cv::Scalar(1)), in.K,
                                            cv::noArray(), r, t),
                    cv::Error::StsUnsupportedFormat, "CV_32F or CV_64F");
    // NaN / Inf anywhere.
    for (double bad : {nan, inf, -inf})
    {
        std::vector<cv::Point3d> Xb = X3;
        Xb[1].y = bad;
        EXPECT_CV_ERROR(solve(Xb, x3), cv::Error::StsBadArg, "NaN or Inf");
        std::vector<cv::Point2d> xb = x3;
        xb[2].x = bad;
        EXPECT_CV_ERROR(solve(X3, xb), cv::Error::StsBadArg, "NaN or Inf");
        std::vector<cv::Point3d> X4b = in.X;
        X4b[3].z = bad;
        EXPECT_CV_ERROR(solve(X4b, in.uv), cv::Error::StsBadArg, "NaN or Inf");
        cv::Matx33d Kb = in.K;
        Kb(0, 2) = bad;
        EXPECT_CV_ERROR(cv::resection::solveP3P(X3, x3, Kb, cv::noArray(), r, t),
                        cv::Error::StsBadArg, "NaN or Inf");
        EXPECT_CV_ERROR(cv::resection::solveP3P(X3, x3, in.K, cv::Vec4d(0, bad, 0, 0), r, t),
                        cv::Error::StsBadArg, "NaN or Inf");
    }
    // Camera matrix and distortion.
    cv::Matx33d Kneg = in.K;
    Kneg(0, 0) = -800;
    EXPECT_CV_ERROR(cv::resection::solveP3P(X3, x3, Kneg, cv::noArray(), r, t),
                    cv::Error::StsBadArg, "focal lengths");
    cv::Matx33d Kzero = in.K;
    Kzero(1, 1) = 0;
    EXPECT_CV_ERROR(cv::resection::solveP3P(X3, x3, Kzero, cv::noArray(), r, t),
                    cv::Error::StsBadArg, "focal lengths");
    EXPECT_CV_ERROR(cv::resection::solveP3P(X3, x3, cv::Matx22d(1, 0, 0, 1), cv::noArray(), r, t),
                    cv::Error::StsBadSize, "3x3");
    EXPECT_CV_ERROR(cv::resection::solveP3P(X3, x3, in.K, cv::Vec3d(0.1, 0, 0), r, t),
                    cv::Error::StsBadSize, "distCoeffs");
    // Degenerate control points and image points.
    EXPECT_CV_ERROR(solve({X3[0], X3[0], X3[2]}, x3), cv::Error::StsBadArg, "coincide");
    EXPECT_CV_ERROR(solve({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, x3), cv::Error::StsBadArg,
                    "collinear");
    EXPECT_CV_ERROR(solve(X3, {x3[0], x3[0], x3[2]}), cv::Error::StsBadArg,
                    "image points coincide");
    EXPECT_CV_ERROR(solve(X3, {{100, 100}, {200, 200}, {300, 300}}), cv::Error::StsBadArg,
                    "collinear");
}

TEST(SpaceResectionInput, BadInputThrows)
{
    const std::vector<cv::Point3d> X = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const std::vector<cv::Point2d> x = {{-1, -1}, {1, -1}, {0, 1}};
    std::vector<cv::resection::ExteriorOrientation> sol;
    for (double f : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()})
        EXPECT_CV_ERROR(cv::resection::spaceResection(X, x, f, sol), cv::Error::StsBadArg,
                        "principal distance");
    EXPECT_CV_ERROR(cv::resection::spaceResection(
                        X, std::vector<cv::Point2d>(x.begin(), x.begin() + 2), 1.0, sol),
                    cv::Error::StsBadSize, "imagePoints has 2 points");
    EXPECT_CV_ERROR(
        cv::resection::spaceResection(X, std::vector<cv::Point2d>{x[0], x[1], x[1]}, 1.0, sol),
        cv::Error::StsBadArg, "coincide");
    // A fourth control point on one of the first three (fuzzer finding: it was accepted).
    EXPECT_CV_ERROR(cv::resection::spaceResection(
                        std::vector<cv::Point3d>{X[0], X[1], X[2], X[1]},
                        std::vector<cv::Point2d>{x[0], x[1], x[2], {0.5, 0.5}}, 1.0, sol),
                    cv::Error::StsBadArg, "control points coincide (points 1 and 3)");
}

TEST(CriticalCurveInput, BadInputThrows)
{
    cv::resection::ExteriorOrientation a, b;
    b.station = cv::Vec3d(1, 0, 0);
    EXPECT_CV_ERROR(cv::resection::criticalConic(a, a, 1.0), cv::Error::StsBadArg, "coincide");
    EXPECT_CV_ERROR(cv::resection::criticalConic(a, b, 0.0), cv::Error::StsBadArg,
                    "principal distance");
    EXPECT_CV_ERROR(cv::resection::criticalCurveAngle(a, b, cv::Point2d(std::nan(""), 0), 1.0),
                    cv::Error::StsBadArg, "NaN or Inf");
    cv::resection::ExteriorOrientation z = b;
    z.pope = cv::Vec4d(0, 0, 0, 0);
    EXPECT_CV_ERROR(cv::resection::criticalConic(a, z, 1.0), cv::Error::StsBadArg, "Pope");
    EXPECT_CV_ERROR(
        cv::resection::criticalConicPixels(cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 1), cv::Vec2d(0, 0),
                                           cv::Vec3d(1, 0, 1), cv::Matx33d::eye()),
        cv::Error::StsBadArg, "3-vector");
}

}  // namespace
