// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Absolute orientation, robustness: degenerate sets, bad input, 20 % blunders with the RANSAC
// variant, and the fuzzer findings (test/fuzz/regressions/estimateSimilarity3D*-contract-*.tape).
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <gtest/gtest.h>

#include "absolute_orientation_checks.hpp"
#include "expect_throws.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "absolute_orientation_core.hpp"
#include "opencv2/resection/absolute_orientation.hpp"

namespace {

using namespace abstest;

// ---- degenerate sets and bad input ------------------------------------------------------------

TEST(AbsoluteOrientation, DegenerateSetsReturnFalse)
{
    Random rnd(kSeed + 9);
    ProblemOptions o;
    o.points = 6;
    const Problem base = makeProblem(rnd, o);
    auto fails = [](const Problem& p, const double* w = nullptr) {
        core::Similarity s;
        s.scale = 42.0;
        const bool ok =
            core::similarityFit(p.model.data(), p.object.data(), w, nullptr, p.count(), s);
        if (!ok)
        {
            EXPECT_EQ(s.scale, 42.0);  // left as it was
        }
        return !ok;
    };
    Problem coincident = base;
    for (Eigen::Vector3d& m : coincident.model)
        m = Eigen::Vector3d(1e6, 2e6, 3.0);
    EXPECT_TRUE(fails(coincident));
    Problem coincidentObject = base;
    for (Eigen::Vector3d& x : coincidentObject.object)
        x = Eigen::Vector3d(5e5, 5.7e6, 300.0);
    EXPECT_TRUE(fails(coincidentObject));
    Problem line = base;  // collinear model, object on the image of the line plus noise
    const Eigen::Vector3d dir = rnd.normal3().normalized();
    for (int i = 0; i < line.count(); ++i)
    {
        line.model[i] = Eigen::Vector3d(1e6, 2e6, 0) + (10.0 * i - 3.3) * dir;
        line.object[i] = base.scale * (base.R * line.model[i]) + base.t + 0.01 * rnd.normal3();
    }
    EXPECT_TRUE(fails(line));
    Problem objectLine = base;  // collinear object points
    for (int i = 0; i < objectLine.count(); ++i)
        objectLine.object[i] = Eigen::Vector3d(1, 2, 3) + (0.7 * i * i) * dir;
    EXPECT_TRUE(fails(objectLine));
    Problem nearLine = line;  // 1e-3 off the line over 50: determined
    for (Eigen::Vector3d& m : nearLine.model)
        m += 1e-3 * rnd.normal3();
    EXPECT_FALSE(fails(nearLine));
    std::vector<double> two(base.count(), 0.0);  // two points of positive weight: a line
    two[0] = two[3] = 1.0;
    EXPECT_TRUE(fails(base, two.data()));
    std::vector<double> negative(base.count(), 1.0);
    negative[2] = -1.0;
    EXPECT_TRUE(fails(base, negative.data()));
    std::vector<double> zero(base.count(), 0.0);
    EXPECT_TRUE(fails(base, zero.data()));
    core::Similarity s;
    EXPECT_FALSE(
        core::similarityFit(base.model.data(), base.object.data(), nullptr, nullptr, 2, s));
    const int idx[3] = {0, 0, 0};  // repeated indices: coincident
    EXPECT_FALSE(core::similarityFit(base.model.data(), base.object.data(), nullptr, idx, 3, s));

    // The public API: false, R = I, t = 0, scale = 0, empty report.
    cv::Matx33d R(2, 0, 0, 0, 2, 0, 0, 0, 2);
    cv::Vec3d t(1, 2, 3);
    double scale = 7;
    rs::SimilarityReport report;
    report.rmsError = 5;
    EXPECT_FALSE(rs::estimateSimilarity3D(cvPoints(line.model), cvPoints(line.object), R, t, scale,
                                          cv::noArray(), rs::SIMILARITY_SCALE_LEAST_SQUARES,
                                          report));
    EXPECT_EQ(cv::norm(R - cv::Matx33d::eye()), 0.0);
    EXPECT_EQ(cv::norm(t), 0.0);
    EXPECT_EQ(scale, 0.0);
    EXPECT_EQ(report.rmsError, 0.0);
    EXPECT_TRUE(report.residuals.empty());
}

using resection_test::expectThrows;

TEST(AbsoluteOrientation, BadInputThrowsNamingArgumentAndValue)
{
    Random rnd(kSeed + 10);
    const Problem p = makeProblem(rnd, ProblemOptions());
    const std::vector<cv::Point3d> M = cvPoints(p.model), X = cvPoints(p.object);
    cv::Matx33d R;
    cv::Vec3d t;
    double s = 0;
    auto run = [&](cv::InputArray a, cv::InputArray b, cv::InputArray w = cv::noArray(),
                   int method = 0) { rs::estimateSimilarity3D(a, b, R, t, s, w, method); };
    expectThrows([&] { run(cv::Mat(10, 2, CV_64F, cv::Scalar(1)), X); }, cv::Error::StsBadSize,
                 "modelPoints is 10x2", "Nx2 model");
    expectThrows([&] { run(M, cv::Mat(10, 4, CV_64F, cv::Scalar(1))); }, cv::Error::StsBadSize,
                 "objectPoints is 10x4", "Nx4 object");
    std::vector<cv::Point3d> nine(X.begin(), X.end() - 1);
    expectThrows([&] { run(M, nine); }, cv::Error::StsBadSize,
                 "objectPoints has 9 points but "
                 "modelPoints has 10",
                 "n mismatch");
    std::vector<cv::Point3d> two(M.begin(), M.begin() + 2);
    expectThrows([&] { run(two, two); }, cv::Error::StsBadSize, "2 were given", "2 points");
    std::vector<cv::Point3d> nan = M;
    nan[4].y = std::nan("");
    expectThrows([&] { run(nan, X); }, cv::Error::StsBadArg,
                 "modelPoints: point 4 coordinate 1 = nan", "NaN");
    std::vector<cv::Point3d> inf = X;
    inf[7].z = HUGE_VAL;
    expectThrows([&] { run(M, inf); }, cv::Error::StsBadArg,
                 "objectPoints: point 7 coordinate 2 = inf", "Inf");
    expectThrows([&] { run(cv::Mat(10, 3, CV_32S, cv::Scalar(1)), X); },
                 cv::Error::StsUnsupportedFormat, "modelPoints has type CV_32SC1", "int points");
    std::vector<double> w(10, 1.0);
    w[2] = -1.0;
    expectThrows([&] { run(M, X, w); }, cv::Error::StsBadArg, "weights[2] = -1", "negative");
    w[2] = std::nan("");
    expectThrows([&] { run(M, X, w); }, cv::Error::StsBadArg, "weights[2] = nan", "NaN weight");
    std::vector<double> w9(9, 1.0);
    expectThrows([&] { run(M, X, w9); }, cv::Error::StsBadSize,
                 "weights has 9 values but modelPoints has 10", "weights mismatch");
    expectThrows([&] { run(M, X, std::vector<double>(10, 0.0)); }, cv::Error::StsBadArg,
                 "weights are all zero", "zero weights");
    expectThrows([&] { run(M, X, cv::Mat(10, 3, CV_64F, cv::Scalar(1))); }, cv::Error::StsBadSize,
                 "weights is 10x3", "weights matrix");
    expectThrows([&] { run(M, X, cv::noArray(), 7); }, cv::Error::StsBadArg, "scaleMethod = 7",
                 "scale method");
    rs::RansacParams bad;
    bad.threshold = -1;
    expectThrows([&] { rs::estimateSimilarity3DRansac(M, X, R, t, s, cv::noArray(), bad); },
                 cv::Error::StsBadArg, "params.threshold = -1", "threshold");
    bad = rs::RansacParams();
    bad.confidence = 1.5;
    expectThrows([&] { rs::estimateSimilarity3DRansac(M, X, R, t, s, cv::noArray(), bad); },
                 cv::Error::StsBadArg, "params.confidence = 1.5", "confidence");
    cv::Mat_<float> floatInliers;
    expectThrows([&] { rs::estimateSimilarity3DRansac(M, X, R, t, s, floatInliers); },
                 cv::Error::StsUnsupportedFormat, "inliers", "float inliers");
    expectThrows([&] { rs::estimateSimilarity3DRansac(M, nine, R, t, s); }, cv::Error::StsBadSize,
                 "objectPoints has 9 points", "RANSAC n mismatch");
}

// ---- RANSAC -----------------------------------------------------------------------------------

TEST(AbsoluteOrientationRansac, TwentyPercentBlundersRecovered)
{
    Random rnd(kSeed + 11);
    int exactSets = 0;
    double worstR = 0, worstT = 0;
    const int count = trials(100);
    for (int k = 0; k < count; ++k)
    {
        ProblemOptions o;
        o.points = 50 + k;
        o.noise = 0.001;
        o.offset = k % 2 ? 1e6 : 0.0;
        Problem p = makeProblem(rnd, o);
        std::vector<int> truth;
        for (int i = 0; i < p.count(); ++i)
        {
            if (i % 5 == 2)  // 20 % blunders, 1-100 m off
                p.object[i] += rnd.normal3().normalized() * std::exp(rnd.uniform(0.0, 4.6));
            else
                truth.push_back(i);
        }
        cv::Matx33d R;
        cv::Vec3d t;
        double s = 0;
        std::vector<int> inliers;
        rs::RansacParams params;
        params.threshold = 0.01;  // 10 sigma (per coordinate)
        params.seed = k;
        rs::SimilarityReport report;
        rs::RansacReport rr;
        ASSERT_TRUE(rs::estimateSimilarity3DRansac(cvPoints(p.model), cvPoints(p.object), R, t, s,
                                                   inliers, params,
                                                   rs::SIMILARITY_SCALE_LEAST_SQUARES, report, rr));
        exactSets += inliers == truth;
        EXPECT_EQ(rr.inlierCount, static_cast<int>(inliers.size()));
        EXPECT_EQ(report.residuals.size(), p.model.size());
        // The pose is the least-squares fit of the true inliers.
        core::Similarity ref;
        ASSERT_TRUE(core::similarityFit(p.model.data(), p.object.data(), nullptr, truth.data(),
                                        static_cast<int>(truth.size()), ref));
        if (inliers == truth)
        {
            worstR = std::max(worstR, rotationError(toEigen(R), ref.R));
            worstT = std::max(worstT, (Eigen::Vector3d(t[0], t[1], t[2]) - ref.t).norm());
            EXPECT_NEAR(s / ref.scale, 1.0, 1e-12);
            EXPECT_NEAR(report.rmsError, ref.rms, 1e-9);
        }
        EXPECT_LT(rotationError(toEigen(R), p.R) * objectSpread(p), 0.005);
    }
    stats("RANSAC 20 % blunders, 1 mm noise: inlier set exact in " + std::to_string(exactSets) +
          " / " + std::to_string(count) + "; vs LS fit of the true inliers: rotation " +
          num(worstR) + " rad, translation " + num(worstT) + " m");
    EXPECT_EQ(exactSets, count);
    EXPECT_LT(worstR, 1e-12);
    EXPECT_LT(worstT, 1e-8);
}

TEST(AbsoluteOrientationRansac, DegenerateAndDeterministic)
{
    Random rnd(kSeed + 12);
    ProblemOptions o;
    o.points = 30;
    o.noise = 0.001;
    Problem p = makeProblem(rnd, o);
    for (int i = 0; i < p.count(); i += 4)
        p.object[i] += Eigen::Vector3d(5, -3, 2);
    cv::Matx33d R1, R2;
    cv::Vec3d t1, t2;
    double s1 = 0, s2 = 0;
    std::vector<int> in1, in2;
    rs::RansacParams params;
    params.threshold = 0.01;
    params.seed = 5;
    ASSERT_TRUE(rs::estimateSimilarity3DRansac(cvPoints(p.model), cvPoints(p.object), R1, t1, s1,
                                               in1, params));
    ASSERT_TRUE(rs::estimateSimilarity3DRansac(cvPoints(p.model), cvPoints(p.object), R2, t2, s2,
                                               in2, params));
    EXPECT_EQ(in1, in2);
    EXPECT_EQ(cv::norm(R1 - R2), 0.0);
    EXPECT_EQ(s1, s2);
    // Collinear model: no similarity, the loop says so.
    Problem line = p;
    for (int i = 0; i < line.count(); ++i)
        line.model[i] = Eigen::Vector3d(i, 2.0 * i, -0.5 * i);
    rs::SimilarityReport report;
    rs::RansacReport rr;
    EXPECT_FALSE(rs::estimateSimilarity3DRansac(cvPoints(line.model), cvPoints(line.object), R1, t1,
                                                s1, in1, params, rs::SIMILARITY_SCALE_LEAST_SQUARES,
                                                report, rr));
    EXPECT_EQ(rr.stopReason, rs::RANSAC_STOP_DEGENERATE);
    EXPECT_TRUE(in1.empty());
    EXPECT_EQ(s1, 0.0);
}

// ---- fuzzer findings (test/fuzz/regressions/estimateSimilarity3D*-contract-*.tape) -------------

TEST(AbsoluteOrientationFuzz, TinyWeightsFitAsUnitWeights)
{
    // Denormal weights underflowed in the weighted sums (false returned for a sound set).
    Random rnd(kSeed + 31);
    const Problem p = makeProblem(rnd, ProblemOptions());
    for (double wi : {std::numeric_limits<double>::denorm_min(), 1e-310, 1e-300})
    {
        const std::vector<double> w(p.model.size(), wi);
        cv::Matx33d R;
        cv::Vec3d t;
        double s = 0;
        ASSERT_TRUE(rs::estimateSimilarity3D(cvPoints(p.model), cvPoints(p.object), R, t, s, w))
            << "weights " << wi;
        EXPECT_LT(rotationError(toEigen(R), p.R), 1e-12);
        EXPECT_NEAR(s / p.scale, 1.0, 1e-12);
    }
}

TEST(AbsoluteOrientationFuzz, ReflectionFlagAgreesWithItsRmsForEveryScaleRule)
{
    // "reflection: the improper fit's RMS is below half the returned fit's", with the same scale
    // rule; it was judged with the least-squares scale for RmsRatio / Fixed too.
    Random rnd(kSeed + 32);
    int flagged = 0, cases = 0;
    for (int k = 0; k < 300; ++k)
    {
        ProblemOptions o;
        o.points = 4 + k % 10;
        o.noise = rnd.uniform(0.0, 60.0);
        Problem p = makeProblem(rnd, o);
        for (Eigen::Vector3d& m : p.model)
            m.z() = -m.z();
        for (int rule : {rs::SIMILARITY_SCALE_LEAST_SQUARES, rs::SIMILARITY_SCALE_RMS_RATIO,
                         rs::SIMILARITY_SCALE_FIXED})
        {
            cv::Matx33d R;
            cv::Vec3d t;
            double s = 0;
            rs::SimilarityReport r;
            ASSERT_TRUE(rs::estimateSimilarity3D(cvPoints(p.model), cvPoints(p.object), R, t, s,
                                                 cv::noArray(), rule, r));
            ++cases;
            flagged += r.reflection;
            if (r.reflection)
                EXPECT_LT(r.reflectionRmsError, 0.5 * r.rmsError) << "rule " << rule << " k " << k;
            else if (r.reflectionRmsError < 0.49 * r.rmsError)
                ADD_FAILURE() << "not flagged: rule " << rule << " k " << k << " reflected RMS "
                              << r.reflectionRmsError << " RMS " << r.rmsError;
        }
    }
    stats("mirrored sets with noise: reflection flagged in " + std::to_string(flagged) + " / " +
          std::to_string(cases));
    EXPECT_GT(flagged, 0);
    EXPECT_LT(flagged, cases);
}

TEST(AbsoluteOrientationFuzz, RansacKeepsTheScaleRuleWithoutRefine)
{
    // With params.refine = false the loop's least-squares model was returned: scale != 1 for
    // SIMILARITY_SCALE_FIXED.
    Random rnd(kSeed + 33);
    ProblemOptions rigid;
    rigid.unitScale = true;  // a rigid motion: the fixed scale fits
    const Problem p = makeProblem(rnd, rigid);
    rs::RansacParams params;
    params.threshold = 1e-6 * objectSpread(p);
    params.refine = false;
    cv::Matx33d R;
    cv::Vec3d t;
    double s = 0;
    std::vector<int> inliers;
    ASSERT_TRUE(rs::estimateSimilarity3DRansac(cvPoints(p.model), cvPoints(p.object), R, t, s,
                                               inliers, params, rs::SIMILARITY_SCALE_FIXED));
    EXPECT_EQ(s, 1.0);
    EXPECT_LT(rotationError(toEigen(R), p.R), 1e-12);
    EXPECT_EQ(inliers.size(), p.model.size());
    const Problem q = makeProblem(rnd, ProblemOptions());
    ASSERT_TRUE(rs::estimateSimilarity3DRansac(cvPoints(q.model), cvPoints(q.object), R, t, s,
                                               inliers, params, rs::SIMILARITY_SCALE_RMS_RATIO));
    EXPECT_NEAR(s / q.scale, 1.0, 1e-12);  // noise-free: the RMS ratio is the scale
    // A set of another scale has no rigid fit: false, not a scaled loop model.
    EXPECT_FALSE(rs::estimateSimilarity3DRansac(cvPoints(q.model), cvPoints(q.object), R, t, s,
                                                inliers, params, rs::SIMILARITY_SCALE_FIXED));
}

TEST(AbsoluteOrientationFuzz, ExtremeWeightRatiosAndTinySetsDoNotUnderflow)
{
    Random rnd(kSeed + 34);
    const Problem p = makeProblem(rnd, ProblemOptions());
    // All weights 1e-300 but one: the scatter's invariants (1e-600) underflowed, "collinear".
    std::vector<double> w(p.model.size(), 1e-300);
    w.back() = 1.0;
    cv::Matx33d R;
    cv::Vec3d t;
    double s = 0;
    ASSERT_TRUE(rs::estimateSimilarity3D(cvPoints(p.model), cvPoints(p.object), R, t, s, w));
    EXPECT_LT(rotationError(toEigen(R), p.R), 1e-9);
    // A set of 1e-300 with noise: the residuals are about 1e-300, not 0 (squares underflowed).
    std::vector<Eigen::Vector3d> m, o;
    for (int i = 0; i < p.count(); ++i)
    {
        m.push_back(p.model[i] * 1e-300);
        o.push_back((p.object[i] + rnd.normal3()) * 1e-300);
    }
    rs::SimilarityReport report;
    ASSERT_TRUE(rs::estimateSimilarity3D(cvPoints(m), cvPoints(o), R, t, s, cv::noArray(),
                                         rs::SIMILARITY_SCALE_LEAST_SQUARES, report));
    ASSERT_EQ(report.residuals.size(), m.size());
    for (double r : report.residuals)
        EXPECT_GT(r, 1e-303);
    EXPECT_GT(report.rmsError, 1e-303);
}

TEST(AbsoluteOrientationFuzz, RansacCollinearSetIsDegenerateWhateverMaxIterations)
{
    std::vector<cv::Point3d> m, o;
    for (int i = 0; i < 40; ++i)
    {
        m.emplace_back(1 + 0.25 * i, 2 - 0.5 * i, 0.125 * i);  // exactly collinear
        o.emplace_back(10 + 0.7 * i + (i % 3), 3 * i, 5 + (i % 5));
    }
    for (int maxIterations : {1, 1000, 10000})
    {
        rs::RansacParams params;
        params.maxIterations = maxIterations;
        cv::Matx33d R;
        cv::Vec3d t;
        double s = 0;
        std::vector<int> inliers;
        rs::SimilarityReport report;
        rs::RansacReport rr;
        EXPECT_FALSE(rs::estimateSimilarity3DRansac(
            m, o, R, t, s, inliers, params, rs::SIMILARITY_SCALE_LEAST_SQUARES, report, rr));
        EXPECT_EQ(rr.stopReason, rs::RANSAC_STOP_DEGENERATE) << "maxIterations " << maxIterations;
    }
}

}  // namespace
