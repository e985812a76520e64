// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// cv::resection::solvePnPRansac on the seeded scenes of test/common/pnp_scenes.hpp: determinism
// (seeds, threads), the options (fourth-point check, scores, local optimisation, refine), the report.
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
#include <atomic>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "bitwise_equal.hpp"
#include "pnp_ransac_checks.hpp"
#include "pnp_scenes.hpp"

namespace {

using namespace resection_test;
using namespace pnptest;

// =================================================================================================
// Determinism
// =================================================================================================

RawOutput callRaw(const PnPScene& sc, const cv::resection::RansacParams& p)
{
    RawOutput o;
    o.ok = cv::resection::solvePnPRansac(sc.objectPoints, sc.imagePoints, sc.K, cv::noArray(),
                                         o.rvec, o.tvec, o.inliers, p, o.report);
    return o;
}

TEST(PnPRansacDeterminism, SameSeedGivesBitIdenticalOutput)
{
    for (double ratio : {0.2, 0.5, 0.8})
        for (std::int64_t seed : {std::int64_t(0), std::int64_t(12345), std::int64_t(-7)})
        {
            const PnPScene sc = makePnPScene(sweepSpec(ratio, 3));
            for (int variant = 0; variant < 2; ++variant)
            {
                cv::resection::RansacParams p = sweepParams(seed);
                p.fourthPointCheck = variant == 0;
                const RawOutput a = callRaw(sc, p), b = callRaw(sc, p);
                ASSERT_TRUE(a.ok) << reproduction(sc, p);
                expectIdentical(a, b, reproduction(sc, p));
            }
        }
}

TEST(PnPRansacDeterminism, FourThreadsAtOnceGiveIdenticalOutput)
{
    // Ratio 0.2: thousands of samples per call, so the four calls overlap for a while.
    const PnPScene sc = makePnPScene(sweepSpec(0.2, 5));
    for (std::int64_t seed : {std::int64_t(1), std::int64_t(99)})
    {
        const cv::resection::RansacParams p = sweepParams(seed);
        const RawOutput reference = callRaw(sc, p);
        ASSERT_TRUE(reference.ok);
        constexpr int kThreads = 4, kRepeats = 3;
        std::vector<RawOutput> outs(kThreads * kRepeats);
        std::vector<std::thread> threads;
        std::atomic<int> ready{0};
        for (int k = 0; k < kThreads; ++k)
            threads.emplace_back([&, k] {
                ++ready;
                while (ready.load() < kThreads)  // start together
                    std::this_thread::yield();
                for (int rep = 0; rep < kRepeats; ++rep)
                    outs[static_cast<size_t>(k * kRepeats + rep)] = callRaw(sc, p);
            });
        for (std::thread& t : threads)
            t.join();
        for (int k = 0; k < kThreads * kRepeats; ++k)
            expectIdentical(reference, outs[static_cast<size_t>(k)],
                            "thread " + std::to_string(k / kRepeats) + " call " +
                                std::to_string(k % kRepeats) + ", seed " + std::to_string(seed));
    }
}

TEST(PnPRansacDeterminism, DifferentSeedsDrawDifferentSamples)
{
    // Not required to differ in the pose, but the sampler must use the seed.
    const PnPScene sc = makePnPScene(sweepSpec(0.3, 1));
    const RawOutput a = callRaw(sc, sweepParams(1)), b = callRaw(sc, sweepParams(2));
    ASSERT_TRUE(a.ok && b.ok);
    EXPECT_FALSE(bitwiseEqual(a.report, b.report) && bitwiseEqual(a.rvec, b.rvec))
        << "seeds 1 and 2 gave the same report and the same rvec bits";
}

// =================================================================================================
// Options
// =================================================================================================

double rotationBetweenRuns(const SolverRun& a, const SolverRun& b)
{
    return rotationAngleBetween(rotationFromRvec(a.rvec), rotationFromRvec(b.rvec));
}

size_t symmetricDifference(const std::vector<int>& a, const std::vector<int>& b)
{
    std::vector<int> d;
    std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(d));
    return d.size();
}

// The fourth point selects among the P3P's solutions and vetoes no sample: the samples of three
// are those of a run without it, so it never scores more models; it scores fewer whenever a clean
// sample's fourth point is an inlier (a share w^4 of the draws, w the inlier ratio): over the
// seeds of every ratio from 0.5 on, and over all. Both end in the same pose.
TEST(PnPRansacOptions, FourthPointCheckAgreesAndCutsTheModelsScored)
{
    long long scoredOn = 0, scoredOff = 0;
    for (double ratio : {0.2, 0.3, 0.5, 0.7, 0.9})
    {
        long long ratioOn = 0, ratioOff = 0;
        for (int s = 0; s < (kSanitized ? 2 : 5); ++s)
        {
            const PnPScene sc = makePnPScene(sweepSpec(ratio, s));
            cv::resection::RansacParams on = sweepParams(s), off = sweepParams(s);
            on.fourthPointCheck = true;
            off.fourthPointCheck = false;
            const SolverRun a = runOurs(sc, on), b = runOurs(sc, off);
            ASSERT_TRUE(a.ok) << reproduction(sc, on);
            ASSERT_TRUE(b.ok) << reproduction(sc, off);
            EXPECT_EQ(contractViolations(sc, b, kThreshold), "") << reproduction(sc, off);
            // Both end in the same least-squares fit of (nearly) the same inliers.
            EXPECT_LE(symmetricDifference(a.inliers, b.inliers), 3u) << reproduction(sc, on);
            EXPECT_LT(rotationBetweenRuns(a, b), 1e-5) << reproduction(sc, on);
            EXPECT_LT((a.tvec - b.tvec).norm(), 1e-4) << reproduction(sc, on);
            EXPECT_LT(b.rotationError, 1e-3) << reproduction(sc, off);
            EXPECT_LE(a.report.modelsScored, b.report.modelsScored) << reproduction(sc, on);
            EXPECT_EQ(a.report.iterations, b.report.iterations) << reproduction(sc, on);
            ratioOn += a.report.modelsScored;
            ratioOff += b.report.modelsScored;
        }
        if (ratio >= 0.5)
        {
            EXPECT_LT(ratioOn, ratioOff) << "ratio " << ratio;
        }
        scoredOn += ratioOn;
        scoredOff += ratioOff;
    }
    EXPECT_LT(scoredOn, scoredOff);
    std::cout << "[ stats    ] models scored, fourth-point check on / off: " << scoredOn << " / "
              << scoredOff << std::endl;
}

TEST(PnPRansacOptions, ScoringAndOptimisationVariantsAllSucceed)
{
    struct Variant
    {
        const char* name;
        int score;
        bool lo, refine;
        double maxRotation;  // rad
    };
    // Without local optimisation and refinement the pose is that of a minimal sample: less
    // accurate (the limit is what a 4-point sample of 0.15 px noise gives), but still a pose.
    const Variant variants[] = {
        {"MSAC", cv::resection::RANSAC_SCORE_MSAC, true, true, 1e-3},
        {"INLIER_COUNT", cv::resection::RANSAC_SCORE_INLIER_COUNT, true, true, 1e-3},
        {"MSAC, no LO", cv::resection::RANSAC_SCORE_MSAC, false, true, 1e-3},
        {"MSAC, no refine", cv::resection::RANSAC_SCORE_MSAC, true, false, 1e-3},
        {"MSAC, no LO, no refine", cv::resection::RANSAC_SCORE_MSAC, false, false, 2e-2},
        {"INLIER_COUNT, no LO, no refine", cv::resection::RANSAC_SCORE_INLIER_COUNT, false, false,
         2e-2},
    };
    for (const Variant& v : variants)
    {
        std::vector<double> errors;
        for (double ratio : {0.3, 0.6})
            for (int s = 0; s < 3; ++s)
            {
                const PnPScene sc = makePnPScene(sweepSpec(ratio, s));
                cv::resection::RansacParams p = sweepParams(s);
                p.score = v.score;
                p.localOptimization = v.lo;
                p.refine = v.refine;
                const SolverRun r = runOurs(sc, p);
                ASSERT_TRUE(r.ok) << v.name << ": " << reproduction(sc, p);
                EXPECT_EQ(contractViolations(sc, r, kThreshold), "")
                    << v.name << ": " << reproduction(sc, p);
                EXPECT_LT(r.rotationError, v.maxRotation) << v.name << ": " << reproduction(sc, p);
                if (!v.lo)
                    EXPECT_EQ(r.report.localOptimizations, 0) << v.name;
                else
                    EXPECT_GE(r.report.localOptimizations, 1) << v.name;
                // Some true inliers are always found (a pose with only its sample is no pose).
                EXPECT_GE(trueInliersReturned(sc, r), static_cast<int>(sc.trueInliers.size() / 2))
                    << v.name << ": " << reproduction(sc, p);
                errors.push_back(r.rotationError);
            }
        std::cout << "[ stats    ] variant " << std::left << std::setw(32) << v.name << std::right
                  << " median rot err " << median(errors) << " rad" << std::endl;
    }
}

// With refine on, the returned pose minimises the Cauchy loss sum c^2 log(1 + e^2 / c^2) of the
// reprojection errors e of its inliers, c = 2 threshold, whatever the score: no
// perturbation of the pose (1e-6 rad about each axis, 1e-6 units along each axis, both signs)
// lowers that loss, computed here in pixels through K, independently of the module. Without the
// loss (least squares) the pose would fail it: the check is printed for the least-squares fit
// (cv::solvePnPRefineLM from the returned pose on the same inliers) too, which must differ.
double cauchyLoss(const PnPScene& sc, const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                  const std::vector<int>& inliers, double c)
{
    double sum = 0.0;
    for (int i : inliers)
    {
        const double e = reprojectionErrorOf(sc, R, t, i);
        sum += c * c * std::log1p(e * e / (c * c));
    }
    return sum;
}

//! Whether some perturbation of (R, t) lowers the Cauchy loss beyond rounding.
bool cauchyDescentExists(const PnPScene& sc, const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                         const std::vector<int>& inliers, double c)
{
    const double f0 = cauchyLoss(sc, R, t, inliers, c);
    for (int axis = 0; axis < 6; ++axis)
        for (double h : {1e-6, -1e-6})
        {
            Eigen::Vector3d w = Eigen::Vector3d::Zero(), dt = Eigen::Vector3d::Zero();
            (axis < 3 ? w : dt)(axis % 3) = h;
            const Eigen::Matrix3d Rp = axis < 3 ? rotationFromRvec(w) * R : R;
            if (cauchyLoss(sc, Rp, t + dt, inliers, c) < f0 * (1.0 - 1e-12))
                return true;
        }
    return false;
}

TEST(PnPRansacOptions, RefinedPoseMinimisesTheCauchyLossOfItsInliers)
{
    const double c = 2.0 * kThreshold;
    for (int score : {cv::resection::RANSAC_SCORE_MSAC, cv::resection::RANSAC_SCORE_INLIER_COUNT})
    {
        int notMinimal = 0, lsNotMinimal = 0, runs = 0;
        for (double ratio : {0.3, 0.6, 0.9})
            for (int s = 0; s < 4; ++s)
            {
                const PnPScene sc = makePnPScene(sweepSpec(ratio, s));
                cv::resection::RansacParams p = sweepParams(s);
                p.score = score;
                const SolverRun r = runOurs(sc, p);
                ASSERT_TRUE(r.ok) << reproduction(sc, p);
                const Eigen::Matrix3d R = rotationFromRvec(r.rvec);
                ++runs;
                const bool descent = cauchyDescentExists(sc, R, r.tvec, r.inliers, c);
                notMinimal += descent;
                EXPECT_FALSE(descent)
                    << "score " << score << ": a perturbation lowers the Cauchy loss of the "
                    << r.inliers.size() << " inliers of the returned pose ("
                    << std::setprecision(12) << cauchyLoss(sc, R, r.tvec, r.inliers, c) << ")\n"
                    << reproduction(sc, p);
                // The least-squares fit of the same inliers is not the Cauchy minimiser.
                std::vector<cv::Point3d> X;
                std::vector<cv::Point2d> x;
                for (int i : r.inliers)
                {
                    X.push_back(sc.objectPoints[static_cast<size_t>(i)]);
                    x.push_back(sc.imagePoints[static_cast<size_t>(i)]);
                }
                cv::Mat rvec = (cv::Mat_<double>(3, 1) << r.rvec.x(), r.rvec.y(), r.rvec.z());
                cv::Mat tvec = (cv::Mat_<double>(3, 1) << r.tvec.x(), r.tvec.y(), r.tvec.z());
                cv::solvePnPRefineLM(
                    X, x, sc.K, cv::noArray(), rvec, tvec,
                    cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-15));
                lsNotMinimal += cauchyDescentExists(sc, rotationFromRvec(eigenVector3(rvec)),
                                                    eigenVector3(tvec), r.inliers, c);
            }
        std::cout << "[ stats    ] score " << score
                  << ": returned pose not the Cauchy minimiser of its inliers in " << notMinimal
                  << " of " << runs << " runs; the least-squares fit of the same inliers in "
                  << lsNotMinimal << std::endl;
        EXPECT_GT(lsNotMinimal, runs / 2) << "the check cannot tell the two losses apart";
    }
}

// =================================================================================================
// Report
// =================================================================================================

TEST(PnPRansacReport, ReportMatchesTheReturnedPose)
{
    for (int score : {cv::resection::RANSAC_SCORE_MSAC, cv::resection::RANSAC_SCORE_INLIER_COUNT})
        for (double ratio : {0.25, 0.75})
            for (double threshold : {1.0, 2.0, 4.0})
            {
                SceneSpec spec = sweepSpec(ratio, 9);
                spec.points = 500;
                spec.noise = 0.5;
                const PnPScene sc = makePnPScene(spec);
                cv::resection::RansacParams p = sweepParams(11);
                p.threshold = threshold;
                p.score = score;
                const SolverRun r = runOurs(sc, p);
                ASSERT_TRUE(r.ok) << reproduction(sc, p);
                EXPECT_EQ(contractViolations(sc, r, threshold), "") << reproduction(sc, p);
                EXPECT_GE(r.report.iterations, 1);
                EXPECT_LE(r.report.iterations, p.maxIterations);
                EXPECT_GE(r.report.modelsScored, 1);
                EXPECT_LE(r.report.degenerateSamples, r.report.iterations);
                EXPECT_GT(r.report.rmsError, 0.0);
                EXPECT_LE(r.report.rmsError, threshold);
                EXPECT_EQ(r.report.stopReason, cv::resection::RANSAC_STOP_CONFIDENCE)
                    << reproduction(sc, p);
                EXPECT_GE(r.report.inlierCount, r.report.minimumSupport) << reproduction(sc, p);
            }
}

TEST(PnPRansacReport, MaxIterationsCapsTheSamples)
{
    const PnPScene sc = makePnPScene(sweepSpec(0.1, 0));
    cv::resection::RansacParams p = sweepParams(0);
    p.maxIterations = 500;
    cv::resection::RansacReport rep;
    cv::Mat rvec, tvec;
    cv::resection::solvePnPRansac(sc.objectPoints, sc.imagePoints, sc.K, cv::noArray(), rvec, tvec,
                                  cv::noArray(), p, rep);
    EXPECT_EQ(rep.iterations, 500);  // w = 0.1 needs ~6,900: the cap stops it
    EXPECT_EQ(rep.stopReason, cv::resection::RANSAC_STOP_MAX_ITERATIONS);
    // And the Fischler-Bolles bound stops a clean scene early.
    const PnPScene clean = makePnPScene(sweepSpec(0.9, 0));
    cv::resection::solvePnPRansac(clean.objectPoints, clean.imagePoints, clean.K, cv::noArray(),
                                  rvec, tvec, cv::noArray(), sweepParams(0), rep);
    EXPECT_TRUE(rep.success);
    EXPECT_LE(rep.iterations, 30);  // k = log(0.001) / log(1 - 0.999 * 0.9^3) = 6
    EXPECT_EQ(rep.stopReason, cv::resection::RANSAC_STOP_CONFIDENCE);
    EXPECT_GE(rep.inlierCount, rep.minimumSupport);
}

}  // namespace
