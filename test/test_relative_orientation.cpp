// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Hattori-Seki relative orientation (opencv2/resection/relative_orientation.hpp) on the pairs of
// test/common/stereo_pairs.hpp: the generator, noise-free pairs, options, input forms, bad input, the
// hole of the paper's selection rule, candidates other than the smallest eigenvalue, the report's
// eigenvalues, the object units. Definitions: test/common/relative_orientation_checks.hpp.
// Eigen under ASan: see test_p3p_random.cpp (the same allocator switch, before the first include).
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "opencv2/resection/relative_orientation.hpp"
#include "relative_orientation_checks.hpp"
#include "stereo_pairs.hpp"

namespace {

using namespace resection_test;
using namespace resection_test::stereo;
using namespace rotest;

double baseDirectionDifference(const rs::RelativeOrientation& o, const Eigen::Vector3d& truth)
{
    return (Eigen::Vector3d(o.baseDirection[0], o.baseDirection[1], o.baseDirection[2]) - truth)
        .norm();
}

// ================================================================================================
// The generator
// ================================================================================================

TEST(RelativeStereoPairs, ConsistentAndDeterministic)
{
    for (Scene scene : {Scene::Volume, Scene::Flat, Scene::NearPlanar, Scene::Planar, Scene::Paper})
    {
        SCOPED_TRACE(sceneName(scene));
        PairOptions o;
        o.scene = scene;
        o.points = 15;
        o.maxAngleDeg = scene == Scene::Paper ? 3.0 : 30.0;
        for (std::uint64_t i = 0; i < 50; ++i)
        {
            const StereoPair sp = makePair(o, kSeed, i);
            const StereoPair again = makePair(o, kSeed, i);
            ASSERT_EQ(sp.x1, again.x1);
            ASSERT_EQ(sp.x2, again.x2);
            ASSERT_EQ(sp.size(), 15);
            // The truth is one geometry: x2 ~ R x1 + t for the model points, coplanarity holds.
            const Eigen::Matrix3d F = flip();
            for (int k = 0; k < sp.size(); ++k)
            {
                const Eigen::Vector3d X1 = F * sp.m.transpose() * sp.model[k];  // OpenCV frame 1
                const Eigen::Vector3d X2 = sp.R * X1 + sp.t;
                ASSERT_GT(X1.z(), 0.0);
                ASSERT_GT(X2.z(), 0.0);
                const Eigen::Vector2d p2(sp.c() * X2.x() / X2.z(), -sp.c() * X2.y() / X2.z());
                ASSERT_LT((p2 - sp.x2True[k]).norm(), 1e-11);
                ASSERT_LE(std::abs(sp.x1[k].x()), kHalfW);
                ASSERT_LE(std::abs(sp.x2[k].y()), kHalfH);
            }
            ASSERT_NEAR((sp.R * sp.R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-14);
            ASSERT_NEAR(sp.t.norm(), 1.0, 1e-14);
            if (scene == Scene::Planar)
            {
                for (const Eigen::Vector3d& P : sp.model)
                    ASSERT_NEAR(sp.planeNormal.dot(P - Eigen::Vector3d(0.5, 0.0, -2.5)), 0.0,
                                1e-12);
            }
        }
    }
    PairOptions noisy;
    noisy.noisePx = 1.0;
    noisy.outlierFraction = 0.3;
    noisy.points = 40;
    const StereoPair sp = makePair(noisy, kSeed, 7);
    EXPECT_EQ(std::count(sp.inlier.begin(), sp.inlier.end(), 0), 12);
    EXPECT_NE(makePair(noisy, kSeed, 7).x1, makePair(noisy, kSeed + 1, 7).x1);
}

// ================================================================================================
// relativeOrientation: noise-free pairs
// ================================================================================================

TEST(RelativeOrientation, NoiseFreeRecoversTheTruth)
{
    noteSanitizer();
    for (Scene scene : {Scene::Volume, Scene::Flat, Scene::NearPlanar, Scene::Paper})
        for (int points : {12, 20, 50})
        {
            PairOptions o;
            o.scene = scene;
            o.points = points;
            o.maxAngleDeg = scene == Scene::Paper ? 3.0 : 30.0;
            double worstAngle = 0.0, worstBase = 0.0;
            int single = 0;
            const int count = trials(150);
            for (int i = 0; i < count; ++i)
            {
                const StereoPair sp = makePair(o, kSeed + 10, static_cast<std::uint64_t>(i));
                const std::vector<rs::RelativeOrientation> sols = ours(sp);
                ASSERT_FALSE(sols.empty()) << sp.describe();
                const double da = angleDifference(sols[0], sp.angles);
                const double db = baseDirectionDifference(sols[0], sp.base);
                EXPECT_LT(da, 1e-9) << sp.describe();
                EXPECT_LT(db, 1e-9) << sp.describe();
                EXPECT_EQ(sols[0].pointsInFront, points);
                EXPECT_EQ(sols[0].rankDeficiency, 0) << sp.describe();
                worstAngle = std::max(worstAngle, da);
                worstBase = std::max(worstBase, db);
                single += sols.size() == 1 ? 1 : 0;
            }
            std::cout << "[ stats    ] noise-free " << sceneName(scene) << ", " << points
                      << " points: worst angle error " << worstAngle << " rad, worst base "
                      << worstBase << ", a single solution in " << single << "/" << count
                      << std::endl;
        }
}

TEST(RelativeOrientation, OptionsInputFormsAndLayouts)
{
    PairOptions o;
    o.points = 16;
    const StereoPair sp = makePair(o, kSeed + 11, 3);
    const std::vector<cv::Point2d> p1 = sp.pixels1(), p2 = sp.pixels2();
    // Every option still reaches the truth on noise-free data.
    for (int variant = 0; variant < 5; ++variant)
    {
        rs::RelativeOrientationParams p;
        p.hartleyNormalization = variant != 1;
        p.svd = variant != 2;
        p.residual =
            variant == 3 ? rs::RELATIVE_RESIDUAL_Y_PARALLAX : rs::RELATIVE_RESIDUAL_SAMPSON;
        p.yParallaxThreshold = variant == 4 ? 1e-6 : 0.0;  // smallest eigenvector only
        const std::vector<rs::RelativeOrientation> sols = ours(sp, p);
        ASSERT_FALSE(sols.empty()) << variant;
        EXPECT_LT(angleDifference(sols[0], sp.angles), 1e-9) << variant;
        if (variant == 4)
        {
            EXPECT_EQ(sols[0].candidates, 1);
        }
    }
    // Without refinement the solutions are the canonicalised closed-form approximations.
    rs::RelativeOrientationParams noRefine;
    noRefine.refine = false;
    const std::vector<rs::RelativeOrientation> approx = ours(sp, noRefine);
    ASSERT_FALSE(approx.empty());
    EXPECT_LT(angleDifference(approx[0], sp.angles), 1e-9);

    // Layouts and depths: vector<Point2d/2f>, Nx2, 1xN and Nx1 2-channel, CV_32F, a non-continuous
    // ROI; the photogrammetric form in mm; normalised coordinates through identity matrices.
    std::vector<cv::Point2f> f1(p1.begin(), p1.end()), f2(p2.begin(), p2.end());
    cv::Mat nx2 = cv::Mat(p1).reshape(1).clone(), nx2b = cv::Mat(p2).reshape(1).clone();
    cv::Mat row1 = cv::Mat(p1).reshape(2, 1).clone(), row2 = cv::Mat(p2).reshape(2, 1).clone();
    cv::Mat wide1(16, 4, CV_64F, cv::Scalar(0)), wide2(16, 4, CV_64F, cv::Scalar(0));
    nx2.copyTo(wide1.colRange(1, 3));
    nx2b.copyTo(wide2.colRange(1, 3));
    const cv::Mat roi1 = wide1.colRange(1, 3), roi2 = wide2.colRange(1, 3);
    ASSERT_FALSE(roi1.isContinuous());
    std::vector<rs::RelativeOrientation> sols;
    auto check = [&](cv::InputArray a, cv::InputArray b, double tol, const char* what) {
        sols.clear();
        ASSERT_GE(rs::relativeOrientation(a, b, sp.K(), cv::noArray(), sp.K(), cv::noArray(), sols),
                  1)
            << what;
        EXPECT_LT(angleDifference(sols[0], sp.angles), tol) << what;
    };
    check(p1, p2, 1e-9, "vector<Point2d>");
    check(f1, f2, 2e-6, "vector<Point2f>");
    check(nx2, nx2b, 1e-9, "Nx2 CV_64F");
    check(row1, row2, 1e-9, "1xN CV_64FC2");
    check(cv::Mat(p1), cv::Mat(p2), 1e-9, "Nx1 CV_64FC2");
    check(roi1, roi2, 1e-9, "non-continuous Nx2");
    cv::Mat n32, n32b;
    nx2.convertTo(n32, CV_32F);
    nx2b.convertTo(n32b, CV_32F);
    check(n32, n32b, 2e-6, "Nx2 CV_32F");
    // Different cameras: image 2 re-expressed with another camera matrix.
    const cv::Matx33d K2(3000, 0, 1000, 0, 3100, 800, 0, 0, 1);
    std::vector<cv::Point2d> q2;
    for (const cv::Point2d& p : p2)
        q2.emplace_back(K2(0, 2) + K2(0, 0) * (p.x - sp.K()(0, 2)) / sp.f(),
                        K2(1, 2) + K2(1, 1) * (p.y - sp.K()(1, 2)) / sp.f());
    sols.clear();
    ASSERT_GE(rs::relativeOrientation(p1, q2, sp.K(), cv::noArray(), K2, cv::noArray(), sols), 1);
    EXPECT_LT(angleDifference(sols[0], sp.angles), 1e-9);
    // Normalised coordinates: identity camera matrices.
    std::vector<cv::Point2d> n1, n2;
    for (int i = 0; i < sp.size(); ++i)
    {
        n1.emplace_back(sp.x1[i].x() / sp.c(), -sp.x1[i].y() / sp.c());
        n2.emplace_back(sp.x2[i].x() / sp.c(), -sp.x2[i].y() / sp.c());
    }
    sols.clear();
    ASSERT_GE(rs::relativeOrientation(n1, n2, cv::Matx33d::eye(), cv::noArray(), cv::Matx33d::eye(),
                                      cv::noArray(), sols),
              1);
    EXPECT_LT(angleDifference(sols[0], sp.angles), 1e-9);
    // Photogrammetric form (mm, y up, c).
    rs::RelativeOrientationReport report;
    sols.clear();
    ASSERT_GE(rs::relativeOrientationPhotogrammetric(sp.mm1(), sp.mm2(), sp.c(), sols,
                                                     rs::RelativeOrientationParams(), report),
              1);
    EXPECT_LT(angleDifference(sols[0], sp.angles), 1e-9);
    // The report: nine ascending eigenvalues, Th of eq. 12, approximations linked to solutions.
    ASSERT_EQ(report.eigenvalues.size(), 9u);
    for (size_t k = 1; k < 9; ++k)
        EXPECT_LE(report.eigenvalues[k - 1], report.eigenvalues[k]);
    const double thDy = 2.0 / 45.0 * sp.c();
    EXPECT_NEAR(report.threshold, 0.5 * thDy * thDy * sp.size() * sp.c() * sp.c(),
                1e-9 * report.threshold);
    ASSERT_EQ(report.approximations.size(), report.approximationSolution.size());
    ASSERT_FALSE(report.approximations.empty());
    for (size_t k = 0; k < report.approximations.size(); ++k)
    {
        EXPECT_LT(report.approximationSolution[k], static_cast<int>(sols.size()));
        EXPECT_EQ(report.approximations[k].approximation.size(), 5u);
    }
    EXPECT_EQ(sols[0].eigenvectorIndex, 0);
    EXPECT_NEAR(sols[0].eigenvalue, report.eigenvalues[0], 1e-30 + 1e-12 * report.eigenvalues[8]);
    // With lens distortion: distorted pixels and the coefficients give the same orientation.
    const cv::Vec<double, 5> dist(-0.08, 0.02, 1e-4, -2e-4, 0.0);
    std::vector<cv::Point3d> rays1, rays2;
    for (int i = 0; i < sp.size(); ++i)
    {
        rays1.emplace_back(sp.x1[i].x() / sp.c(), -sp.x1[i].y() / sp.c(), 1.0);
        rays2.emplace_back(sp.x2[i].x() / sp.c(), -sp.x2[i].y() / sp.c(), 1.0);
    }
    std::vector<cv::Point2d> d1, d2;
    cv::projectPoints(rays1, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), sp.K(), dist, d1);
    cv::projectPoints(rays2, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), sp.K(), dist, d2);
    sols.clear();
    ASSERT_GE(rs::relativeOrientation(d1, d2, sp.K(), dist, sp.K(), dist, sols), 1);
    EXPECT_LT(angleDifference(sols[0], sp.angles), 1e-6);
}

TEST(RelativeOrientation, BadInputThrowsOrReturnsEmpty)
{
    PairOptions o;
    o.points = 12;
    const StereoPair sp = makePair(o, kSeed + 12, 0);
    const std::vector<cv::Point2d> p1 = sp.pixels1(), p2 = sp.pixels2();
    const cv::Matx33d K = sp.K();
    std::vector<rs::RelativeOrientation> sols;
    auto code = [&](cv::InputArray a, cv::InputArray b, cv::InputArray K1, cv::InputArray K2,
                    const rs::RelativeOrientationParams& p = rs::RelativeOrientationParams()) {
        try
        {
            rs::relativeOrientation(a, b, K1, cv::noArray(), K2, cv::noArray(), sols, p);
        }
        catch (const cv::Exception& e)
        {
            EXPECT_FALSE(e.err.empty());
            return e.code;
        }
        return 0;
    };
    const std::vector<cv::Point2d> seven1(p1.begin(), p1.begin() + 7),
        seven2(p2.begin(), p2.begin() + 7);
    EXPECT_EQ(code(seven1, seven2, K, K), cv::Error::StsBadSize);
    EXPECT_EQ(code(p1, seven2, K, K), cv::Error::StsBadSize);
    std::vector<cv::Point2d> nan1 = p1;
    nan1[3].x = std::nan("");
    EXPECT_EQ(code(nan1, p2, K, K), cv::Error::StsBadArg);
    const std::vector<cv::Point2d> same(12, cv::Point2d(100, 200));
    EXPECT_EQ(code(same, p2, K, K), cv::Error::StsBadArg);
    EXPECT_EQ(code(p1, same, K, K), cv::Error::StsBadArg);
    EXPECT_EQ(code(p1, p1, K, K), cv::Error::StsBadArg);  // zero base: identical images
    // A pure rotation (no parallax) is a zero base too.
    std::vector<cv::Point2d> rotated;
    const Eigen::Matrix3d Rz =
        Eigen::AngleAxisd(0.1, Eigen::Vector3d(0.2, 0.5, 1).normalized()).toRotationMatrix();
    for (const cv::Point2d& p : p1)
    {
        const Eigen::Vector3d r =
            Rz * Eigen::Vector3d((p.x - K(0, 2)) / K(0, 0), (p.y - K(1, 2)) / K(1, 1), 1);
        rotated.emplace_back(K(0, 2) + K(0, 0) * r.x() / r.z(), K(1, 2) + K(1, 1) * r.y() / r.z());
    }
    EXPECT_EQ(code(p1, rotated, K, K), cv::Error::StsBadArg);
    EXPECT_EQ(code(p1, p2, cv::Matx33d(0, 0, 0, 0, 1, 0, 0, 0, 1), K), cv::Error::StsBadArg);
    EXPECT_EQ(code(p1, p2, cv::Mat::eye(2, 2, CV_64F), K), cv::Error::StsBadSize);
    cv::Mat bytes(12, 2, CV_8U, cv::Scalar(3));
    EXPECT_EQ(code(bytes, p2, K, K), cv::Error::StsUnsupportedFormat);
    EXPECT_EQ(code(cv::Mat(12, 3, CV_64F, cv::Scalar(1)), p2, K, K), cv::Error::StsBadSize);
    rs::RelativeOrientationParams bad;
    bad.maxIterations = 0;
    EXPECT_EQ(code(p1, p2, K, K, bad), cv::Error::StsBadArg);
    bad = rs::RelativeOrientationParams();
    bad.residual = 7;
    EXPECT_EQ(code(p1, p2, K, K, bad), cv::Error::StsBadArg);
    bad = rs::RelativeOrientationParams();
    bad.consistencyTolerance = 0.0;
    EXPECT_EQ(code(p1, p2, K, K, bad), cv::Error::StsBadArg);
    bad = rs::RelativeOrientationParams();
    bad.selection = 3;
    EXPECT_EQ(code(p1, p2, K, K, bad), cv::Error::StsBadArg);
    EXPECT_EQ(code(p1, p2, K, K), 0);
    rs::RelativeOrientationReport report;
    EXPECT_THROW(rs::relativeOrientationPhotogrammetric(sp.mm1(), sp.mm2(), 0.0, sols,
                                                        rs::RelativeOrientationParams(), report),
                 cv::Exception);
    // The RANSAC version: the same input errors throw; a zero base returns false, outputs empty.
    cv::Mat R = cv::Mat::ones(3, 3, CV_64F), t = cv::Mat::ones(3, 1, CV_64F);
    std::vector<int> inliers{1, 2, 3};
    rs::RelativeOrientation ro;
    EXPECT_THROW(
        rs::findRelativeOrientation(seven1, seven2, K, cv::noArray(), K, cv::noArray(), R, t, ro),
        cv::Exception);
    EXPECT_THROW(
        rs::findRelativeOrientation(nan1, p2, K, cv::noArray(), K, cv::noArray(), R, t, ro),
        cv::Exception);
    rs::RansacParams badRansac;
    badRansac.threshold = -1;
    EXPECT_THROW(rs::findRelativeOrientation(p1, p2, K, cv::noArray(), K, cv::noArray(), R, t, ro,
                                             inliers, badRansac),
                 cv::Exception);
    rs::RansacReport zeroBase;
    EXPECT_FALSE(rs::findRelativeOrientation(p1, rotated, K, cv::noArray(), K, cv::noArray(), R, t,
                                             ro, inliers, rs::RansacParams(),
                                             rs::RelativeOrientationParams(), zeroBase));
    EXPECT_EQ(zeroBase.stopReason, rs::RANSAC_STOP_ZERO_BASE);  // says why
    EXPECT_TRUE(R.empty());
    EXPECT_TRUE(t.empty());
    EXPECT_TRUE(inliers.empty());
    // Fixed-size outputs cannot be emptied: they are left as they were, nothing throws.
    cv::Matx33d Rx = cv::Matx33d::eye() * 2.0;
    cv::Vec3d tx(7, 8, 9);
    EXPECT_FALSE(
        rs::findRelativeOrientation(p1, rotated, K, cv::noArray(), K, cv::noArray(), Rx, tx, ro));
    EXPECT_EQ(Rx(0, 0), 2.0);
    EXPECT_EQ(tx[2], 9.0);
    ASSERT_TRUE(
        rs::findRelativeOrientation(p1, p2, K, cv::noArray(), K, cv::noArray(), Rx, tx, ro));
    EXPECT_NEAR(cv::norm(tx), 1.0, 1e-12);
}

// ================================================================================================
// The paper's selection rule and its hole; candidates other than the smallest eigenvalue
// ================================================================================================

TEST(RelativeOrientation, PaperSelectionHoleIsClosedByCheirality)
{
    // Noise-free 12-20-point pairs. The paper's rule (lowest residual, B from the model Z)
    // sometimes returns a model turned by 180 degrees with the same zero residual; the
    // cheirality selection must never.
    rs::RelativeOrientationParams paper;
    paper.selection = rs::RELATIVE_SELECT_PAPER;
    for (Scene scene : {Scene::Paper, Scene::Volume})
        for (int points : {12, 16, 20})
        {
            PairOptions o;
            o.scene = scene;
            o.points = points;
            o.maxAngleDeg = scene == Scene::Paper ? 3.0 : 30.0;
            int holes = 0, halfTurns = 0;
            const int count = trials(400);
            for (int i = 0; i < count; ++i)
            {
                const StereoPair sp = makePair(o, kSeed + 20, static_cast<std::uint64_t>(i));
                const std::vector<rs::RelativeOrientation> fixed = ours(sp);
                ASSERT_FALSE(fixed.empty());
                EXPECT_LT(angleDifference(fixed[0], sp.angles), 1e-9) << sp.describe();
                const std::vector<rs::RelativeOrientation> literal = ours(sp, paper);
                ASSERT_FALSE(literal.empty());
                if (angleDifference(literal[0], sp.angles) < 1e-9)
                    continue;
                ++holes;
                // What the hole returns: a zero residual, the rotation or the base turned by pi.
                const Errors e = errorsOf(sp, poseOf(literal[0]));
                const bool halfTurn =
                    std::abs(e.rotation - M_PI) < 1e-6 || std::abs(e.base - M_PI) < 1e-6;
                halfTurns += halfTurn ? 1 : 0;
                EXPECT_LT(literal[0].rmsError, 1e-9);
                EXPECT_LT(literal[0].pointsInFront, points);
            }
            std::cout << "[ stats    ] paper selection rule, noise-free " << sceneName(scene)
                      << ", " << points << " points: wrong in " << holes << "/" << count << " ("
                      << std::setprecision(3) << 100.0 * holes / count << " %, " << halfTurns
                      << " of them a half-turn of the rotation or the base), cheirality selection "
                         "wrong in 0"
                      << std::setprecision(6) << std::endl;
            ::testing::Test::RecordProperty(std::string("paper_rule_failures_") + sceneName(scene) +
                                                "_" + std::to_string(points),
                                            std::to_string(holes));
            if (scene == Scene::Volume)
            {
                EXPECT_GT(holes, 0) << "the test set must contain the hole";
            }
            EXPECT_EQ(halfTurns, holes);
        }
}

TEST(RelativeOrientation, RightCandidateIsNotTheSmallestEigenvalue)
{
    // With noise the smallest eigenvalue's eigenvector does not always lead to the answer (the
    // paper's 5.(1) picks the third). Flat 12-point pairs with 1 px: every candidate under Th
    // against the smallest eigenvector alone (a tiny Th_Dy).
    PairOptions o;
    o.scene = Scene::Flat;
    o.points = 12;
    o.noisePx = 1.0;
    rs::RelativeOrientationParams smallestOnly;
    smallestOnly.yParallaxThreshold = 1e-9;
    int all = 0, smallest = 0, rescued = 0, notSmallest = 0;
    // Not reduced under ASan: the cases are rare (about 1 %), and 600 pairs take 0.2 s in Release.
    const int count = 600;
    for (int i = 0; i < count; ++i)
    {
        const StereoPair sp = makePair(o, kSeed + 30, static_cast<std::uint64_t>(i));
        const std::vector<rs::RelativeOrientation> a = ours(sp), b = ours(sp, smallestOnly);
        const bool okA = !a.empty() && errorsOf(sp, poseOf(a[0])).success();
        const bool okB = !b.empty() && errorsOf(sp, poseOf(b[0])).success();
        all += okA;
        smallest += okB;
        if (okA && a[0].eigenvectorIndex > 0)
        {
            ++notSmallest;  // solved from the k-th eigenvector, k > 0, none of eigenvector 0's
            EXPECT_GE(a[0].candidates, a[0].eigenvectorIndex + 1);
        }
        rescued += okA && !okB;
    }
    std::cout << "[ stats    ] Flat, 12 points, 1 px: all candidates under Th " << all << "/"
              << count << ", smallest eigenvector only " << smallest << "/" << count
              << "; solved from an "
              << "eigenvector other than the smallest in " << notSmallest << " pairs, " << rescued
              << " pairs solved only with every candidate" << std::endl;
    EXPECT_GT(notSmallest, 0) << "the test set must contain such cases";
    EXPECT_GT(rescued, 0);
    EXPECT_GE(all, smallest);
}

// ---- what the report says: the eigenvalues of X^T X ---------------------------------------------

// The eigenvalues of X^T X (eq. 9) of the rays (x, y, -c), ascending, computed here on the raw X
// (no normalisation, no SVD): one row u1 (x) u2 per correspondence (eq. 3).
std::vector<double> normalMatrixEigenvalues(const StereoPair& sp)
{
    Eigen::Matrix<double, 9, 9> XtX = Eigen::Matrix<double, 9, 9>::Zero();
    for (int i = 0; i < sp.size(); ++i)
    {
        const Eigen::Vector3d u1(sp.x1[i].x(), sp.x1[i].y(), -sp.c());
        const Eigen::Vector3d u2(sp.x2[i].x(), sp.x2[i].y(), -sp.c());
        Eigen::Matrix<double, 9, 1> row;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                row[3 * a + b] = u1[a] * u2[b];
        XtX += row * row.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> es(XtX);
    const Eigen::Matrix<double, 9, 1> ev = es.eigenvalues();
    return std::vector<double>(ev.data(), ev.data() + 9);
}

TEST(RelativeReport, EigenvaluesAreThoseOfXtXWithAndWithoutHartley)
{
    // RelativeOrientationReport::eigenvalues are the eigenvalues of X^T X in image units^4, also
    // with Hartley normalisation (whose candidate vectors, mapped back, are not eigenvectors of
    // X^T X: their Rayleigh quotients differ from the eigenvalues by up to a factor 8 here).
    // Tolerance: both sides are backward stable, so each eigenvalue is within a few eps times
    // lambda_max of the exact one (the library's SVD of X is better still); 1e-12 lambda_max is
    // 4500 eps, and the 1e-9 relative part covers the rest. The Rayleigh quotients miss by far
    // more.
    for (Scene scene : {Scene::Volume, Scene::Flat, Scene::Planar})
        for (double noise : {0.0, 0.5})
            for (int points : {12, 50})
            {
                PairOptions o;
                o.scene = scene;
                o.points = points;
                o.noisePx = noise;
                const StereoPair sp = makePair(o, kSeed + 120, 0);
                const std::vector<double> truth = normalMatrixEigenvalues(sp);
                for (bool hartley : {true, false})
                {
                    rs::RelativeOrientationParams p;
                    p.hartleyNormalization = hartley;
                    std::vector<rs::RelativeOrientation> sols;
                    rs::RelativeOrientationReport report;
                    rs::relativeOrientationPhotogrammetric(sp.mm1(), sp.mm2(), sp.c(), sols, p,
                                                           report);
                    ASSERT_EQ(report.eigenvalues.size(), 9u);
                    for (int k = 0; k < 9; ++k)
                        EXPECT_NEAR(report.eigenvalues[k], truth[k],
                                    1e-9 * truth[k] + 1e-12 * truth[8])
                            << "k = " << k << ", Hartley " << hartley << ", " << sp.describe();
                }
            }
}

// ---- scale-free: the unit of the object coordinates ---------------------------------------------

// The pair of `sp` with its object coordinates and base in another unit (times `unit`): the same
// rays, the image coordinates projected again (the noise and outliers of sp added back).
StereoPair inObjectUnit(const StereoPair& sp, double unit)
{
    StereoPair out = sp;
    const Eigen::Vector3d base = unit * Eigen::Vector3d::UnitX();
    for (int i = 0; i < sp.size(); ++i)
    {
        const Eigen::Vector3d P = unit * sp.model[i];
        Eigen::Vector2d p1, p2;
        const bool inFront = stereo::detail::project(sp.m.transpose() * P, sp.c(), p1) &&
                             stereo::detail::project(sp.n.transpose() * (P - base), sp.c(), p2);
        EXPECT_TRUE(inFront);
        out.model[i] = P;
        out.x1[i] = p1 + (sp.x1[i] - sp.x1True[i]);
        out.x2[i] = p2 + (sp.x2[i] - sp.x2True[i]);
    }
    return out;
}

TEST(RelativeOrientation, ObjectUnitsFromMillimetresToMegametresGiveTheSameAnswer)
{
    // Object coordinates and base in units from 1e-3 to 1e6 of the generated ones, image
    // coordinates as they are: the same success and the same angles (to 1e-9 rad, rounding of the
    // projection and of the refinement) for relativeOrientation and findRelativeOrientation.
    PairOptions o;
    o.points = 60;
    o.noisePx = 0.5;
    const StereoPair spClean = makePair(o, kSeed + 130, 2);
    o.outlierFraction = 0.3;
    const StereoPair sp = makePair(o, kSeed + 130, 2);
    std::vector<double> reference, referenceRansac;
    bool referenceFound = false;
    for (double unit : {1.0, 1e-3, 1e-1, 1e3, 1e6})
    {
        const StereoPair scaled = inObjectUnit(spClean, unit);
        const std::vector<rs::RelativeOrientation> sols = ours(scaled);
        ASSERT_FALSE(sols.empty()) << unit;
        const std::vector<double> angles = {sols[0].phi1, sols[0].kappa1, sols[0].omega2,
                                            sols[0].phi2, sols[0].kappa2};
        const StereoPair scaledOutliers = inObjectUnit(sp, unit);
        cv::Mat R, t;
        rs::RelativeOrientation ro;
        rs::RansacParams params;
        params.seed = 5;
        const bool found = rs::findRelativeOrientation(
            scaledOutliers.pixels1(), scaledOutliers.pixels2(), sp.K(), cv::noArray(), sp.K(),
            cv::noArray(), R, t, ro, cv::noArray(), params);
        const std::vector<double> anglesRansac = {ro.phi1, ro.kappa1, ro.omega2, ro.phi2,
                                                  ro.kappa2};
        if (unit == 1.0)
        {
            reference = angles;
            referenceRansac = anglesRansac;
            referenceFound = found;
            EXPECT_TRUE(found);
            EXPECT_TRUE(errorsOf(sp, poseOf(sols[0])).success());
            continue;
        }
        EXPECT_EQ(found, referenceFound) << unit;
        EXPECT_LT(maxAngleDifference(sols[0], reference), 1e-9) << unit;
        EXPECT_LT(maxAngleDifference(ro, referenceRansac), 1e-9) << unit;
    }
}

}  // namespace
