// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The generic RANSAC engine (src/ransac_engine.hpp): the bounds that make every loop terminate
// ((a) every distinct sample drawn, (b) degenerate data, (c) the minimum support) and their stop
// reasons, on a toy estimator and through both front ends (solvePnPRansac, findRelativeOrientation)
// with maxIterations = INT_MAX on the inputs that used to hang, each under a 10 s guard so that a
// regression fails instead of hanging.
// Under AddressSanitizer Eigen replaces malloc by its own aligned allocation; the test executable
// links OpenGV, built without it, so every file of it that includes Eigen makes the same choice
// (see test_p3p_random.cpp). Before the first Eigen include.
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <gtest/gtest.h>

#include <opencv2/resection/pnp_ransac.hpp>
#include <opencv2/resection/relative_orientation.hpp>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <iostream>
#include <string>
#include <vector>

#include "pnp_scenes.hpp"
#include "ransac_engine.hpp"
#include "ransac_engine_checks.hpp"
#include "stereo_pairs.hpp"

namespace {

using namespace enginetest;

// =================================================================================================
// Termination: the bounds (a)-(c) and the stop reasons, on the toy estimator
// =================================================================================================

// A toy with no model of s inliers: every point an outlier (x_i = i + 1), so no sample finds one.
ToyEstimator outlierToy(int n, int s)
{
    ToyEstimator est;
    est.s = s;
    for (int i = 0; i < n; ++i)
        est.x.push_back(i + 1.0);
    return est;
}

struct ToyRun
{
    bool ok = false;
    core::RansacStats stats;
};

ToyRun runToy(const ToyEstimator& est, int maxIterations, double confidence = 0.999,
              bool sprt = true)
{
    core::RansacOptions opt;
    opt.threshold = 0.5;
    opt.confidence = confidence;
    opt.maxIterations = maxIterations;
    opt.sprt = sprt;
    opt.localOptimization = false;
    opt.refine = false;
    ToyRun r;
    ToyEstimator::Model best;
    std::vector<int> inliers;
    r.ok = core::ransac(est, opt, best, inliers, r.stats);
    return r;
}

TEST(RansacTermination, BoundsOfTheLoop)
{
    // (a): log(1 - p) / log(1 - 1 / C(n, s)) lies within ln(1 / (1 - p)) below C(n, s) ln(1/(1-p)).
    for (int n : {4, 10, 20, 40, 100})
        for (int s : {3, 4, 8})
        {
            if (n < s)
                continue;
            const double distinct =
                std::exp(std::lgamma(n + 1.0) - std::lgamma(s + 1.0) - std::lgamma(n - s + 1.0));
            const double ln = std::log(1000.0);
            const double k = core::exhaustiveSamples(0.999, n, s);
            if (std::round(distinct) == 1.0)
                EXPECT_EQ(k, 1.0);
            else
            {
                EXPECT_LE(k, std::ceil(distinct * ln) * (1 + 1e-12)) << n << " choose " << s;
                EXPECT_GE(k, distinct * ln - ln) << n << " choose " << s;
            }
            // It is the requiredSamples() of s inliers: one outlier-free sample among C(n, s).
            EXPECT_NEAR(k, core::requiredSamples(0.999, s, n, s), 1e-9 * k);
            // With the SPRT's acceptance a, the probability of a draw that finds a given sample
            // is a / C(n, s): ln(1 / (1 - p)) C(n, s) / a, within ln(1 / (1 - p)) / a below.
            const double a = 1.0 - 1.0 / core::kSprtThreshold;
            const double ka = core::exhaustiveSamples(0.999, n, s, a);
            if (std::round(distinct) > 1.0)
            {
                EXPECT_LE(ka, std::ceil(distinct * ln / a) * (1 + 1e-12)) << n << " choose " << s;
                EXPECT_GE(ka, (distinct * ln - ln) / a) << n << " choose " << s;
            }
            EXPECT_NEAR(ka, core::requiredSamples(0.999, s, n, s, a), 1e-9 * ka);
        }
    // (b): 690,773 degenerate samples in a row at p = 0.999 (a share of non-degenerate samples of
    // 1e-5 would leave such a run with probability 0.001).
    const double d = core::degenerateRun(0.999);
    EXPECT_EQ(d, 690773.0);
    EXPECT_LE(std::pow(1.0 - 1e-5, d), 0.001);
    EXPECT_GT(std::pow(1.0 - 1e-5, d - 1), 0.001);
}

TEST(RansacTermination, StoppingSupportIsTheSmallestSelfConsistentSupport)
{
    // m* = min { m : m >= minimumSupport(kMaxModels * min(cap, requiredSamples(m))) }.
    for (int n : {20, 40, 100, 1000})
        for (double chance : {1e-4, 1e-3, 1e-2, 0.05})
            for (int s : {4, 8})
            {
                ToyEstimator est = outlierToy(n, s);
                est.chance = chance;
                core::RansacOptions opt;
                opt.maxIterations = INT_MAX;
                const double a = core::sprtAcceptance(opt);
                EXPECT_EQ(a, 1.0 - 1.0 / core::kSprtThreshold);  // the SPRT is on by default
                const double cap =
                    std::min<double>(INT_MAX, core::exhaustiveSamples(0.999, n, s, a));
                const auto support = [&](int m) {
                    const double draws =
                        std::min(cap, core::requiredSamples(0.999, std::min(m, n), n, s, a));
                    return est.minimumSupport(0.0, ToyEstimator::kMaxModels * draws);
                };
                const int m = core::stoppingSupport(est, opt, cap);
                EXPECT_GE(m, s);
                EXPECT_LE(support(m), m) << "n " << n << " chance " << chance << " s " << s;
                if (m > s)
                {
                    EXPECT_GT(support(m - 1), m - 1)
                        << "n " << n << " chance " << chance << " s " << s;
                }
            }
}

TEST(RansacTermination, EveryStopReasonOnTheToy)
{
    using core::StopReason;
    // Confidence: the half-inlier toy of the test above, without an iteration cap.
    {
        ToyEstimator est;
        est.s = 8;
        for (int i = 0; i < 30; ++i)
            est.x.push_back(i % 2 == 0 ? 0.0 : i + 1.0);
        const ToyRun r = runToy(est, INT_MAX);
        EXPECT_TRUE(r.ok);
        EXPECT_EQ(r.stats.stopReason, StopReason::Confidence);
        EXPECT_LE(r.stats.iterations,
                  core::requiredSamples(0.999, 15, 30, 8, 1.0 - 1.0 / core::kSprtThreshold));
    }
    // maxIterations: no model, a small cap.
    {
        const ToyRun r = runToy(outlierToy(30, 8), 1000);
        EXPECT_FALSE(r.ok);
        EXPECT_EQ(r.stats.stopReason, StopReason::MaxIterations);
        EXPECT_EQ(r.stats.iterations, 1000);
    }
    // (a) all samples: 12 points, samples of 4, no model; C(12, 4) = 495 -> 3,416 draws at 0.999
    // without the SPRT, 3,420 with it (acceptance 1 - 1/A of an outlier-free sample's model).
    for (bool sprt : {false, true})
    {
        const ToyRun r = runToy(outlierToy(12, 4), INT_MAX, 0.999, sprt);
        EXPECT_FALSE(r.ok);
        EXPECT_EQ(r.stats.stopReason, StopReason::AllSamples);
        EXPECT_EQ(
            r.stats.iterations,
            core::exhaustiveSamples(0.999, 12, 4, sprt ? 1.0 - 1.0 / core::kSprtThreshold : 1.0));
        EXPECT_EQ(r.stats.iterations, sprt ? 3420 : 3416);
    }
    // (c) no support: a minimum support of 6 out of 30 (samples of 4), never reached.
    {
        ToyEstimator est = outlierToy(30, 4);
        est.support = 6;
        const ToyRun r = runToy(est, INT_MAX);
        EXPECT_FALSE(r.ok);
        EXPECT_EQ(r.stats.stopReason, StopReason::NoSupport);
        EXPECT_EQ(r.stats.minimumSupport, 6);
        EXPECT_EQ(r.stats.iterations,
                  core::requiredSamples(0.999, 6, 30, 4, 1.0 - 1.0 / core::kSprtThreshold));
    }
    // A support beyond n: nothing solved; the first non-degenerate sample ends the loop.
    {
        ToyEstimator est = outlierToy(30, 4);
        est.support = 31;
        const ToyRun r = runToy(est, INT_MAX);
        EXPECT_FALSE(r.ok);
        EXPECT_EQ(r.stats.stopReason, StopReason::SupportUnreachable);
        EXPECT_EQ(r.stats.iterations, 1);
        // The same with degenerate data: degenerate, after (a).
        est.allDegenerate = true;
        const ToyRun d = runToy(est, INT_MAX);
        EXPECT_EQ(d.stats.stopReason, StopReason::Degenerate);
        EXPECT_EQ(d.stats.iterations,
                  core::exhaustiveSamples(0.999, 30, 4, 1.0 - 1.0 / core::kSprtThreshold));
    }
    // (b) degenerate data, small n: every sample degenerate, stopped by (a) and reported as such.
    {
        ToyEstimator est = outlierToy(20, 4);
        est.allDegenerate = true;
        const ToyRun r = runToy(est, INT_MAX);
        EXPECT_FALSE(r.ok);
        EXPECT_EQ(r.stats.stopReason, StopReason::Degenerate);
        EXPECT_EQ(r.stats.iterations,
                  core::exhaustiveSamples(0.999, 20, 4, 1.0 - 1.0 / core::kSprtThreshold));
        EXPECT_EQ(r.stats.degenerateSamples, r.stats.iterations);
    }
    // (b) degenerate data, large n: C(1000, 4) is out of reach; the run of degenerate samples ends it.
    {
        ToyEstimator est = outlierToy(1000, 4);
        est.allDegenerate = true;
        const ToyRun r = runToy(est, INT_MAX);
        EXPECT_FALSE(r.ok);
        EXPECT_EQ(r.stats.stopReason, StopReason::Degenerate);
        EXPECT_EQ(r.stats.iterations, core::degenerateRun(0.999));
        EXPECT_EQ(r.stats.degenerateSamples, r.stats.iterations);
    }
}

// =================================================================================================
// Termination through the front ends: the inputs that used to hang, under a guard
// =================================================================================================

/* Runs f() on another thread and waits at most `seconds` for it: a loop that no longer terminates
 * fails the test (and ends the program, since the thread cannot be stopped) instead of hanging
 * until ctest's own timeout. */
template <class F>
auto withinSeconds(double seconds, const char* what, F f) -> decltype(f())
{
    auto future = std::async(std::launch::async, f);
    if (future.wait_for(std::chrono::duration<double>(seconds)) != std::future_status::ready)
    {
        ADD_FAILURE() << what << " did not finish within " << seconds << " s";
        std::fprintf(stderr, "%s did not finish within %g s: aborting the test program\n", what,
                     seconds);
        std::fflush(stdout);
        std::fflush(stderr);
        std::_Exit(1);
    }
    return future.get();
}

// Sanitizer builds (ThreadSanitizer: scripts/tsan.sh) run 5-10 times slower: a longer guard, and the
// time limits below become the sample counts only.
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
constexpr double kGuardSeconds = kSanitized ? 60.0 : 10.0;

const cv::Matx33d kK(800, 0, 320, 0, 800, 240, 0, 0, 1);

rs::RansacParams unbounded(double threshold = 2.0)
{
    rs::RansacParams p;
    p.maxIterations = INT_MAX;
    p.threshold = threshold;
    return p;
}

std::vector<cv::Point2d> randomPixels(resection_test::Rng& rng, int n)
{
    std::vector<cv::Point2d> v;
    for (int i = 0; i < n; ++i)
    {
        const double u = rng.uniform(0.0, 640.0);
        v.emplace_back(u, rng.uniform(0.0, 480.0));
    }
    return v;
}

void printRun(const std::string& what, bool ok, const rs::RansacReport& r, double seconds)
{
    std::cout << "[ stats    ] " << what << ": returned " << ok << ", stopReason " << r.stopReason
              << ", " << r.iterations << " samples (" << r.degenerateSamples << " degenerate), "
              << r.modelsScored << " models scored, minimum support " << r.minimumSupport << ", "
              << seconds << " s" << std::endl;
}

TEST(RansacHangs, PnPOnIdenticalPointsStopsAsDegenerate)
{
    // 20 identical correspondences: every sample is degenerate. Used to run to INT_MAX.
    const std::vector<cv::Point3d> X(20, cv::Point3d(1, 2, 8));
    const std::vector<cv::Point2d> x(20, cv::Point2d(300, 200));
    const PnPCall c = withinSeconds(kGuardSeconds, "solvePnPRansac on 20 identical points",
                                    [&] { return callPnP(X, x, kK, unbounded()); });
    printRun("solvePnPRansac, 20 identical points, maxIterations INT_MAX", c.ok, c.report,
             c.seconds);
    EXPECT_FALSE(c.ok);
    EXPECT_FALSE(c.report.success);
    EXPECT_EQ(c.report.stopReason, rs::RANSAC_STOP_DEGENERATE);
    EXPECT_EQ(c.report.degenerateSamples, c.report.iterations);
    // Bound (a): every distinct sample of 3 drawn (7,880 draws for C(20, 3) = 1140, with the
    // SPRT's acceptance).
    EXPECT_LE(c.report.iterations,
              std::ceil(core::exhaustiveSamples(0.999, 20, 3, 1.0 - 1.0 / core::kSprtThreshold)));
    // Identical object points with distinct pixels, and collinear object points, at 20 and at 1000
    // points (C(1000, 4) = 4e10 distinct samples: the degenerate run ends it, not (a)).
    resection_test::Rng rng(11);
    for (int n : {20, 1000})
    {
        const std::vector<cv::Point3d> same(static_cast<size_t>(n), cv::Point3d(1, 2, 8));
        std::vector<cv::Point3d> line;
        for (int i = 0; i < n; ++i)
            line.emplace_back(0.1 * i, 0.2 * i - 1.0, 0.05 * i + 6.0);
        const std::vector<cv::Point2d> pixels = randomPixels(rng, n);
        const std::vector<cv::Point3d>* objects[] = {&same, &line};
        for (const std::vector<cv::Point3d>* object : objects)
        {
            const std::string what = std::string("solvePnPRansac, ") + std::to_string(n) +
                                     (object == &same ? " identical" : " collinear") +
                                     " object points, maxIterations INT_MAX";
            const PnPCall r = withinSeconds(kGuardSeconds, what.c_str(), [&] {
                return callPnP(*object, pixels, kK, unbounded());
            });
            printRun(what, r.ok, r.report, r.seconds);
            EXPECT_FALSE(r.ok) << what;
            EXPECT_EQ(r.report.stopReason, rs::RANSAC_STOP_DEGENERATE) << what;
            EXPECT_EQ(r.report.degenerateSamples, r.report.iterations) << what;
            EXPECT_LE(r.report.iterations, core::degenerateRun(0.999)) << what;
        }
    }
}

TEST(RansacHangs, RelativeOnPureOutliersStopsWithoutSupport)
{
    // 40 correspondences of random, uncorrelated pixels. Used to run to INT_MAX: without a chance
    // bound every model of 8 "inliers" kept the Fischler-Bolles bound at the cap.
    resection_test::Rng rng(40);
    const std::vector<cv::Point2d> a = randomPixels(rng, 40), b = randomPixels(rng, 40);
    const RelativeCall c =
        withinSeconds(kGuardSeconds, "findRelativeOrientation on 40 pure outliers",
                      [&] { return callRelative(a, b, kK, unbounded()); });
    printRun("findRelativeOrientation, 40 pure outliers, maxIterations INT_MAX", c.ok, c.report,
             c.seconds);
    EXPECT_FALSE(c.ok);
    EXPECT_FALSE(c.report.success);
    EXPECT_EQ(c.report.stopReason, rs::RANSAC_STOP_NO_SUPPORT);
    EXPECT_GT(c.report.minimumSupport, 8);
    // 12,137 samples (bound (c) at the stopping support 18 of 40), ~0.5 s.
    EXPECT_LE(c.report.iterations, 20000);
}

TEST(RansacMinimumSupport, ThresholdAsLargeAsTheImageFindsNoPoseInEitherFrontEnd)
{
    // With threshold 1e300 every point is an "inlier" of every model: no support beyond chance.
    // findRelativeOrientation used to return true here with whatever pose came first.
    const resection_test::PnPScene sc = [] {
        resection_test::SceneSpec spec;
        spec.seed = 5;
        spec.points = 60;
        spec.inlierRatio = 0.8;
        return resection_test::makePnPScene(spec);
    }();
    const PnPCall pnp = withinSeconds(kGuardSeconds, "solvePnPRansac, threshold 1e300", [&] {
        return callPnP(sc.objectPoints, sc.imagePoints, sc.K, unbounded(1e300));
    });
    EXPECT_FALSE(pnp.ok);
    EXPECT_EQ(pnp.report.stopReason, rs::RANSAC_STOP_SUPPORT_UNREACHABLE);
    EXPECT_EQ(pnp.report.modelsScored, 0);
    EXPECT_LE(pnp.report.iterations, 3);  // up to the first non-degenerate sample
    EXPECT_GT(pnp.report.minimumSupport, 60);
    resection_test::stereo::PairOptions o;
    o.points = 60;
    o.noisePx = 0.5;
    const resection_test::stereo::StereoPair sp = resection_test::stereo::makePair(o, 71, 0);
    const RelativeCall ro = withinSeconds(kGuardSeconds, "findRelativeOrientation, 1e300", [&] {
        return callRelative(sp.pixels1(), sp.pixels2(), sp.K(), unbounded(1e300));
    });
    EXPECT_FALSE(ro.ok);
    EXPECT_TRUE(ro.R.empty());
    EXPECT_EQ(ro.report.stopReason, rs::RANSAC_STOP_SUPPORT_UNREACHABLE);
    EXPECT_EQ(ro.report.modelsScored, 0);
    EXPECT_GT(ro.report.minimumSupport, 60);
    // The same pair at a sane threshold: a pose, stopped by the confidence bound.
    const RelativeCall good = callRelative(sp.pixels1(), sp.pixels2(), sp.K(), unbounded(2.0));
    EXPECT_TRUE(good.ok);
    EXPECT_EQ(good.report.stopReason, rs::RANSAC_STOP_CONFIDENCE);
    EXPECT_GE(good.report.inlierCount, good.report.minimumSupport);
}

TEST(RansacMinimumSupport, SuccessfulRunsStopByConfidenceAndMeetTheSupport)
{
    for (double ratio : {0.3, 0.9})
    {
        resection_test::SceneSpec spec;
        spec.seed = 9;
        spec.points = 500;
        spec.inlierRatio = ratio;
        const resection_test::PnPScene sc = resection_test::makePnPScene(spec);
        const PnPCall c = withinSeconds(kGuardSeconds, "solvePnPRansac", [&] {
            return callPnP(sc.objectPoints, sc.imagePoints, sc.K, unbounded(1.0));
        });
        EXPECT_TRUE(c.ok) << "ratio " << ratio;
        EXPECT_EQ(c.report.stopReason, rs::RANSAC_STOP_CONFIDENCE) << "ratio " << ratio;
        EXPECT_GE(c.report.inlierCount, c.report.minimumSupport) << "ratio " << ratio;
        EXPECT_GE(c.report.minimumSupport, 4);
    }
}

}  // namespace
