// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// cv::resection::solvePnPRansac on bad input (cv::Exception), on data without a pose (false, empty
// outputs), with a skewed camera matrix, and with every input and output type and layout.
// Under AddressSanitizer Eigen replaces malloc by its own aligned allocation; the test executable
// links OpenGV, built without it, so every file of it that includes Eigen makes the same choice
// (see test_p3p_random.cpp). Before the first Eigen include.
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <opencv2/calib3d.hpp>
#include <opencv2/resection/pnp_ransac.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "bitwise_equal.hpp"
#include "pnp_ransac_checks.hpp"
#include "pnp_scenes.hpp"

namespace {

using namespace resection_test;
using namespace pnptest;

// =================================================================================================
// Bad input, no pose, input and output layouts
// =================================================================================================

// A small clean scene for the input tests.
PnPScene smallScene(int points = 60, double ratio = 0.8)
{
    SceneSpec s;
    s.seed = 77;
    s.points = points;
    s.inlierRatio = ratio;
    s.noise = 0.15;
    return makePnPScene(s);
}

template <class F>
void expectCvError(F f, const std::string& fragment, const std::string& what)
{
    try
    {
        f();
        ADD_FAILURE() << what << ": no cv::Exception";
    }
    catch (const cv::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
            << what << ": the message does not mention \"" << fragment << "\": " << e.what();
    }
    catch (const std::exception& e)
    {
        ADD_FAILURE() << what << ": not a cv::Exception: " << e.what();
    }
}

TEST(PnPRansacInput, BadInputThrowsCvException)
{
    const PnPScene sc = smallScene();
    const std::vector<cv::Point3d>& X = sc.objectPoints;
    const std::vector<cv::Point2d>& x = sc.imagePoints;
    const cv::Matx33d K = sc.K;
    cv::Mat rvec, tvec, inliers;
    const auto call = [&](const std::vector<cv::Point3d>& X_, const std::vector<cv::Point2d>& x_,
                          const cv::resection::RansacParams& p) {
        return [&, X_, x_, p] {
            cv::resection::solvePnPRansac(X_, x_, K, cv::noArray(), rvec, tvec, inliers, p);
        };
    };
    const cv::resection::RansacParams def;
    // fewer than 4 points
    for (int n : {1, 2, 3})
        expectCvError(call({X.begin(), X.begin() + n}, {x.begin(), x.begin() + n}, def),
                      "at least 4", std::to_string(n) + " points");
    expectCvError(
        [&] { cv::resection::solvePnPRansac(cv::Mat(), cv::Mat(), K, cv::noArray(), rvec, tvec); },
        "empty", "no points");
    // mismatched sizes
    expectCvError(call(X, {x.begin(), x.end() - 1}, def), "imagePoints", "one image point fewer");
    expectCvError(call({X.begin(), X.end() - 1}, x, def), "objectPoints", "one object point fewer");
    // NaN / Inf
    {
        std::vector<cv::Point3d> Xn = X;
        Xn[7].y = std::numeric_limits<double>::quiet_NaN();
        expectCvError(call(Xn, x, def), "NaN", "NaN object point");
        std::vector<cv::Point2d> xi = x;
        xi[11].x = std::numeric_limits<double>::infinity();
        expectCvError(call(X, xi, def), "NaN or Inf", "Inf image point");
        std::vector<cv::Point2f> xf(x.begin(), x.end());
        xf[3].y = -std::numeric_limits<float>::infinity();
        expectCvError([&] { cv::resection::solvePnPRansac(X, xf, K, cv::noArray(), rvec, tvec); },
                      "Inf", "-Inf float image point");
    }
    // parameters
    for (double t : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()})
    {
        cv::resection::RansacParams p;
        p.threshold = t;
        expectCvError(call(X, x, p), "threshold", "threshold " + std::to_string(t));
    }
    for (double c : {0.0, 1.0, -0.5, 1.5, std::numeric_limits<double>::quiet_NaN()})
    {
        cv::resection::RansacParams p;
        p.confidence = c;
        expectCvError(call(X, x, p), "confidence", "confidence " + std::to_string(c));
    }
    for (int m : {0, -5})
    {
        cv::resection::RansacParams p;
        p.maxIterations = m;
        expectCvError(call(X, x, p), "maxIterations", "maxIterations " + std::to_string(m));
    }
}

void expectNoPose(bool ok, const cv::Mat& rvec, const cv::Mat& tvec, const std::vector<int>& inl,
                  const cv::resection::RansacReport& rep, const std::string& what)
{
    EXPECT_FALSE(ok) << what;
    EXPECT_TRUE(rvec.empty()) << what << ": rvec " << rvec;
    EXPECT_TRUE(tvec.empty()) << what << ": tvec " << tvec;
    EXPECT_TRUE(inl.empty()) << what << ": " << inl.size() << " inliers";
    EXPECT_FALSE(rep.success) << what;
    EXPECT_EQ(rep.inlierCount, 0) << what;
}

TEST(PnPRansacNoPose, DegenerateDataReturnsFalseWithEmptyOutputs)
{
    const PnPScene sc = smallScene(40);
    const cv::Matx33d K = sc.K;
    struct Case
    {
        const char* name;
        std::vector<cv::Point3d> X;
        std::vector<cv::Point2d> x;
    };
    std::vector<Case> cases;
    cases.push_back({"one repeated object point", std::vector<cv::Point3d>(40, sc.objectPoints[0]),
                     sc.imagePoints});
    {
        std::vector<cv::Point3d> line;
        for (int i = 0; i < 40; ++i)
            line.emplace_back(0.1 * i, 0.2 * i - 1.0, 0.05 * i + 6.0);
        cases.push_back({"collinear object points", line, sc.imagePoints});
    }
    cases.push_back({"one repeated image point", sc.objectPoints,
                     std::vector<cv::Point2d>(40, sc.imagePoints[0])});
    for (const Case& c : cases)
    {
        // Outputs that held something before the call: they must come back empty.
        cv::Mat rvec = cv::Mat::ones(3, 1, CV_64F), tvec = cv::Mat::ones(3, 1, CV_64F);
        std::vector<int> inl = {1, 2, 3};
        cv::resection::RansacReport rep;
        bool ok = true;
        ASSERT_NO_THROW(ok = cv::resection::solvePnPRansac(c.X, c.x, K, cv::noArray(), rvec, tvec,
                                                           inl, cv::resection::RansacParams(), rep))
            << c.name;
        expectNoPose(ok, rvec, tvec, inl, rep, c.name);
        // Every sample is degenerate. With samples of three, bound (c) of the repeated or collinear
        // object points (a minimum support of a few points out of 40) comes before the default
        // 10,000 samples: the loop stops by itself, as degenerate. The repeated image point's
        // minimum support (all pixels in one spot: chance explains any support) is out of reach,
        // so only (a) stops it: after 68,314 samples (C(40, 3) ln 1000 / (1 - 1/A), samples of
        // three with the SPRT) without a cap, after the 10,000 with the default.
        const bool imageRepeated = std::string(c.name) == "one repeated image point";
        EXPECT_EQ(rep.degenerateSamples, rep.iterations) << c.name;
        EXPECT_EQ(rep.stopReason, imageRepeated ? cv::resection::RANSAC_STOP_MAX_ITERATIONS
                                                : cv::resection::RANSAC_STOP_DEGENERATE)
            << c.name;
        EXPECT_LE(rep.iterations, 10000) << c.name;
        cv::resection::RansacParams unbounded;
        unbounded.maxIterations = std::numeric_limits<int>::max();
        ok = cv::resection::solvePnPRansac(c.X, c.x, K, cv::noArray(), rvec, tvec, inl, unbounded,
                                           rep);
        expectNoPose(ok, rvec, tvec, inl, rep, c.name);
        EXPECT_EQ(rep.stopReason, cv::resection::RANSAC_STOP_DEGENERATE) << c.name;
        EXPECT_EQ(rep.degenerateSamples, rep.iterations) << c.name;
        EXPECT_LE(rep.iterations, 68314) << c.name;
        // The Mat form of the inliers too.
        cv::Mat inlMat = cv::Mat::ones(3, 1, CV_32S);
        ok = cv::resection::solvePnPRansac(c.X, c.x, K, cv::noArray(), rvec, tvec, inlMat);
        EXPECT_FALSE(ok) << c.name;
        EXPECT_TRUE(inlMat.empty()) << c.name;
    }
}

// All correspondences wrong (every pixel uniform in the image): a robust estimator must not report
// a pose. A model through its own minimal sample always "has" 3-4 inliers, so support that is
// nothing but the sample is no support (Fischler & Bolles ask for a consensus set well beyond the
// sample). Default parameters (2 px), and the 1 px of the sweep.
TEST(PnPRansacNoPose, AllOutliersReturnFalse)
{
    int falsePoses = 0, runs = 0;
    for (int points : {100, 3000})
        for (double threshold : {2.0, 1.0})
            for (int s = 0; s < 4; ++s)
            {
                SceneSpec spec = sweepSpec(0.0, s);
                spec.points = points;
                const PnPScene sc = makePnPScene(spec);
                cv::resection::RansacParams p;
                p.threshold = threshold;
                p.seed = s;
                cv::Mat rvec, tvec;
                std::vector<int> inl;
                cv::resection::RansacReport rep;
                const bool ok = cv::resection::solvePnPRansac(
                    sc.objectPoints, sc.imagePoints, sc.K, cv::noArray(), rvec, tvec, inl, p, rep);
                ++runs;
                if (ok)
                    ++falsePoses;
                expectNoPose(ok, rvec, tvec, inl, rep,
                             reproduction(sc, p) + " (" + std::to_string(rep.inlierCount) +
                                 " inliers of " + std::to_string(points) + ", rms " +
                                 std::to_string(rep.rmsError) + " px)");
                // No model reaches the minimum support: the loop ends by maxIterations (10,000)
                // or, at 100 points, possibly by the samples that would have found one.
                EXPECT_TRUE(rep.stopReason == cv::resection::RANSAC_STOP_MAX_ITERATIONS ||
                            rep.stopReason == cv::resection::RANSAC_STOP_NO_SUPPORT)
                    << rep.stopReason << " " << reproduction(sc, p);
                EXPECT_GE(rep.minimumSupport, 4);
            }
    std::cout << "[ stats    ] all-outlier scenes with a pose returned: " << falsePoses << " of "
              << runs << std::endl;
}

// cv::solvePnPRansac accepts fixed-size outputs (cv::Vec3d) and returns false when it finds no pose;
// a fixed-size output cannot be released, so "empty outputs" must not mean an exception here.
TEST(PnPRansacNoPose, FixedSizeOutputsReturnFalseWithoutThrowing)
{
    const PnPScene sc = smallScene(40);
    const std::vector<cv::Point3d> X(40, sc.objectPoints[0]);  // degenerate: no pose
    cv::Vec3d rvec(1, 2, 3), tvec(4, 5, 6);
    std::vector<int> inl;
    bool ok = false;  // what a caller is told when the call throws: nothing
    EXPECT_NO_THROW(ok = cv::resection::solvePnPRansac(X, sc.imagePoints, sc.K, cv::noArray(), rvec,
                                                       tvec, inl));
    EXPECT_FALSE(ok);
    // (what cv::solvePnPRansac does with the same call)
    cv::Vec3d r2, t2;
    EXPECT_NO_THROW(ok = cv::solvePnPRansac(X, sc.imagePoints, sc.K, cv::noArray(), r2, t2, false,
                                            100, 2.0f, 0.99, cv::noArray(), cv::SOLVEPNP_P3P));
    EXPECT_FALSE(ok);
    // A pose found: Vec3d outputs work.
    const PnPScene good = smallScene(60);
    ASSERT_TRUE(cv::resection::solvePnPRansac(good.objectPoints, good.imagePoints, good.K,
                                              cv::noArray(), rvec, tvec, inl));
    EXPECT_LT(rotationErrorOf(good, Eigen::Vector3d(rvec[0], rvec[1], rvec[2])), 1e-3);
}

// The module accepts a skewed camera matrix [fx s cx; 0 fy cy; 0 0 1] and normalises the pixels
// with it, but the residual is scale (fx, fy) times the difference of normalised coordinates: with
// s != 0 that is not the pixel reprojection error the threshold is documented in. Exact
// correspondences through a skewed K (s = 200 px), one moved 1.95 px down: its pixel error is
// 1.95 px < 2 px, so it is an inlier of the (exact) pose.
TEST(PnPRansacInput, SkewedCameraMatrixKeepsThresholdsInPixels)
{
    PnPScene sc = smallScene(60, 1.0);
    sc.K(0, 1) = 200.0;
    for (size_t i = 0; i < sc.objectPoints.size(); ++i)
    {
        const cv::Point3d& P = sc.objectPoints[i];
        const Eigen::Vector3d xc = sc.R * Eigen::Vector3d(P.x, P.y, P.z) + sc.t;
        sc.imagePoints[i] =
            cv::Point2d(sc.K(0, 0) * xc.x() / xc.z() + sc.K(0, 1) * xc.y() / xc.z() + sc.K(0, 2),
                        sc.K(1, 1) * xc.y() / xc.z() + sc.K(1, 2));
    }
    sc.imagePoints[7].y += 1.95;
    cv::resection::RansacParams p;
    p.threshold = 2.0;
    const SolverRun r = runOurs(sc, p);
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(contractViolations(sc, r, p.threshold), "") << "skew " << sc.K(0, 1) << " px";
    // Point 7 (1.95 px off) is an inlier, so the refined pose is the minimiser of the Cauchy loss
    // (scale 4 px = 2 threshold) of all 60 points, not the truth. OpenCV's camera model has no
    // skew (cv::solvePnPRefineLM cannot serve), so check optimality directly: the pixel loss
    // through the skewed K does not decrease when the pose moves by 1e-6 along any of its six
    // parameters.
    ASSERT_EQ(r.inliers.size(), sc.objectPoints.size());
    auto cost = [&](const Eigen::Vector3d& rv, const Eigen::Vector3d& tv) {
        const Eigen::Matrix3d R = rotationFromRvec(rv);
        double c = 0.0;
        for (size_t i = 0; i < sc.objectPoints.size(); ++i)
        {
            const cv::Point3d& P = sc.objectPoints[i];
            const Eigen::Vector3d xc = R * Eigen::Vector3d(P.x, P.y, P.z) + tv;
            const double u =
                sc.K(0, 0) * xc.x() / xc.z() + sc.K(0, 1) * xc.y() / xc.z() + sc.K(0, 2);
            const double v = sc.K(1, 1) * xc.y() / xc.z() + sc.K(1, 2);
            const double e2 = (u - sc.imagePoints[i].x) * (u - sc.imagePoints[i].x) +
                              (v - sc.imagePoints[i].y) * (v - sc.imagePoints[i].y);
            c += 16.0 * std::log1p(e2 / 16.0);  // c^2 log(1 + e^2 / c^2) at c = 4 px
        }
        return c;
    };
    const double c0 = cost(r.rvec, r.tvec);
    EXPECT_LT(cost(Eigen::Vector3d(sc.rvec()[0], sc.rvec()[1], sc.rvec()[2]), sc.t),
              16.0 * std::log1p(1.95 * 1.96 / 16.0));
    for (int k = 0; k < 6; ++k)
        for (double h : {1e-6, -1e-6})
        {
            Eigen::Vector3d rv = r.rvec, tv = r.tvec;
            (k < 3 ? rv : tv)[k % 3] += h;
            EXPECT_GE(cost(rv, tv), c0 * (1.0 - 1e-9)) << "parameter " << k << " step " << h;
        }
}

TEST(PnPRansacInput, FloatDoubleAndLayoutsAgree)
{
    const PnPScene sc = makePnPScene(sweepSpec(0.5, 2));
    const int n = static_cast<int>(sc.objectPoints.size());
    // The scene rounded to float; its double copy holds exactly the same numbers.
    std::vector<cv::Point3f> Xf(sc.objectPoints.begin(), sc.objectPoints.end());
    std::vector<cv::Point2f> xf(sc.imagePoints.begin(), sc.imagePoints.end());
    std::vector<cv::Point3d> Xd(Xf.begin(), Xf.end());
    std::vector<cv::Point2d> xd(xf.begin(), xf.end());
    const cv::Mat Xd_nx3 = cv::Mat(Xd).reshape(1, n).clone(),
                  xd_nx2 = cv::Mat(xd).reshape(1, n).clone();
    const cv::Mat Xf_nx3 = cv::Mat(Xf).reshape(1, n).clone(),
                  xf_nx2 = cv::Mat(xf).reshape(1, n).clone();
    const cv::Mat Xd_1xn = cv::Mat(Xd).reshape(3, 1).clone(),
                  xd_1xn = cv::Mat(xd).reshape(2, 1).clone();
    cv::Mat K32;
    cv::Mat(sc.K).convertTo(K32, CV_32F);  // 800, 320, 240 are exact in float
    const cv::resection::RansacParams p = sweepParams(4);

    RawOutput ref;
    ref.ok = cv::resection::solvePnPRansac(Xd, xd, sc.K, cv::noArray(), ref.rvec, ref.tvec,
                                           ref.inliers, p, ref.report);
    ASSERT_TRUE(ref.ok);
    EXPECT_EQ(ref.rvec.type(), CV_64F);
    EXPECT_EQ(ref.rvec.rows * ref.rvec.cols, 3);
    EXPECT_EQ(ref.inliers.type(), CV_32S);
    EXPECT_EQ(ref.inliers.cols, 1);
    struct Layout
    {
        const char* name;
        cv::Mat X, x, K;
    };
    const Layout layouts[] = {
        {"vector<Point3f>/<Point2f>", cv::Mat(Xf), cv::Mat(xf), cv::Mat(sc.K)},
        {"Nx3 / Nx2 CV_64F", Xd_nx3, xd_nx2, cv::Mat(sc.K)},
        {"Nx3 / Nx2 CV_32F", Xf_nx3, xf_nx2, cv::Mat(sc.K)},
        {"1xN 3-ch / 2-ch CV_64F", Xd_1xn, xd_1xn, cv::Mat(sc.K)},
        {"Nx3 CV_32F points, Nx2 CV_64F pixels, CV_32F K", Xf_nx3, xd_nx2, K32},
    };
    for (const Layout& l : layouts)
    {
        RawOutput o;
        o.ok = cv::resection::solvePnPRansac(l.X, l.x, l.K, cv::noArray(), o.rvec, o.tvec,
                                             o.inliers, p, o.report);
        expectIdentical(ref, o, l.name);
    }
    // The std::vector<Point3f> inputs directly (not through a Mat header), and float outputs.
    {
        cv::Mat_<float> rvec32, tvec32;
        std::vector<int> inl;
        ASSERT_TRUE(
            cv::resection::solvePnPRansac(Xf, xf, sc.K, cv::noArray(), rvec32, tvec32, inl, p));
        EXPECT_EQ(rvec32.type(), CV_32F);
        cv::Mat r64;
        ref.rvec.convertTo(r64, CV_32F);
        EXPECT_TRUE(bitwiseEqual(r64, cv::Mat(rvec32).reshape(1, 3))) << "CV_32F rvec";
        EXPECT_EQ(indicesFrom(ref.inliers), inl);
    }
    // And the unrounded double scene is within noise of the float one.
    const SolverRun full = runOurs(sc, p);
    ASSERT_TRUE(full.ok);
    EXPECT_LT(
        rotationAngleBetween(rotationFromRvec(full.rvec), rotationFromRvec(eigenVector3(ref.rvec))),
        1e-5);
}

TEST(PnPRansacInput, InliersAsVectorAndAsMat)
{
    const PnPScene sc = makePnPScene(sweepSpec(0.4, 6));
    const cv::resection::RansacParams p = sweepParams(3);
    cv::Mat r1, t1, r2, t2, inlMat;
    std::vector<int> inlVec;
    ASSERT_TRUE(cv::resection::solvePnPRansac(sc.objectPoints, sc.imagePoints, sc.K, cv::noArray(),
                                              r1, t1, inlVec, p));
    ASSERT_TRUE(cv::resection::solvePnPRansac(sc.objectPoints, sc.imagePoints, sc.K, cv::noArray(),
                                              r2, t2, inlMat, p));
    EXPECT_EQ(inlMat.type(), CV_32S);
    EXPECT_EQ(inlMat.cols, 1);
    EXPECT_EQ(inlMat.rows, static_cast<int>(inlVec.size()));
    EXPECT_EQ(indicesFrom(inlMat), inlVec);
    EXPECT_TRUE(std::is_sorted(inlVec.begin(), inlVec.end()));
    EXPECT_TRUE(std::adjacent_find(inlVec.begin(), inlVec.end()) == inlVec.end());
    EXPECT_TRUE(bitwiseEqual(r1, r2));
    EXPECT_TRUE(bitwiseEqual(t1, t2));
    // Without inliers and without a report: the same pose.
    cv::Mat r3, t3;
    ASSERT_TRUE(cv::resection::solvePnPRansac(sc.objectPoints, sc.imagePoints, sc.K, cv::noArray(),
                                              r3, t3, cv::noArray(), p));
    EXPECT_TRUE(bitwiseEqual(r1, r3));
    EXPECT_TRUE(bitwiseEqual(t1, t3));
}

}  // namespace
