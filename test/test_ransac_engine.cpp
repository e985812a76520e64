// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The generic RANSAC engine (src/ransac_engine.hpp): its Fischler-Bolles stopping bound against the
// exact probability of an outlier-free sample drawn without replacement, and, through the engine
// itself on a toy estimator, that the loop keeps drawing until an outlier-free sample has been
// drawn with the requested confidence. Then the bounds that make every loop terminate
// ((a) every distinct sample drawn, (b) degenerate data, (c) the minimum support) and their stop
// reasons, on the toy and through both front ends (solvePnPRansac, findRelativeOrientation) with
// maxIterations = INT_MAX on the inputs that used to hang, each under a 10 s guard so that a
// regression fails instead of hanging; and both front ends on four threads at once. The SPRT:
// its error rates against Wald's bound, and the bounds with its acceptance 1 - 1/A.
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
#include <atomic>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <future>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "bitwise_equal.hpp"
#include "pnp_scenes.hpp"
#include "ransac_engine.hpp"
#include "stereo_pairs.hpp"

namespace {

namespace core = cv::resection::core;

// C(inliers, s) / C(n, s) through lgamma: an independent evaluation of the probability that s
// distinct indices out of n are all inliers.
double allInlierProbability(int inliers, int n, int s)
{
    auto logChoose = [](int a, int b) {
        return std::lgamma(a + 1.0) - std::lgamma(b + 1.0) - std::lgamma(a - b + 1.0);
    };
    return std::exp(logChoose(inliers, s) - logChoose(n, s));
}

/* Whether k draws meet the definition of the Fischler-Bolles bound for an outlier-free sample of
 * probability P: k is the fewest draws that miss every outlier-free sample with probability at
 * most 1 - confidence, (1 - P)^k <= 1 - confidence < (1 - P)^(k - 1). Evaluated as a power of
 * 1 - P, not through the bound's ceil(log / log) formula; `slack` is a relative tolerance on the
 * two miss probabilities, for rounding near a tie. */
::testing::AssertionResult isFewestDrawsFor(int k, double probability, double confidence,
                                            double slack = 1e-9)
{
    const double miss = std::pow(1.0 - probability, k);
    const double missBefore = std::pow(1.0 - probability, k - 1);
    const double allowed = 1.0 - confidence;
    if (!(miss <= allowed * (1.0 + slack)))
        return ::testing::AssertionFailure()
               << k << " draws miss with probability " << miss << " > " << allowed;
    if (k > 1 && !(missBefore > allowed * (1.0 - slack)))
        return ::testing::AssertionFailure() << k - 1 << " draws already miss with probability "
                                             << missBefore << " <= " << allowed;
    return ::testing::AssertionSuccess();
}

TEST(RansacEngine, StoppingBoundUsesSamplingWithoutReplacement)
{
    const int cap = 100000000;
    for (int s : {3, 4, 8})
        for (int n : {12, 30, 100, 1000})
            for (double w : {0.3, 0.5, 0.8, 0.95})
            {
                const int inliers = static_cast<int>(std::round(w * n));
                if (inliers < s)
                    continue;
                const int k = core::requiredIterations(0.99, inliers, n, s, cap);
                const double p = allInlierProbability(inliers, n, s);
                if (p >= 1.0)
                {
                    EXPECT_EQ(k, 1);
                    continue;
                }
                EXPECT_TRUE(isFewestDrawsFor(k, p, 0.99)) << "s " << s << " n " << n << " w " << w;
                // Not the bound of w^s (sampling with replacement, which stops too early): the
                // two differ wherever s / n matters.
                if (n <= 30 && s == 8)
                {
                    EXPECT_FALSE(isFewestDrawsFor(k, std::pow(w, s), 0.99))
                        << "s " << s << " n " << n << " w " << w;
                }
            }
    // Large n: the hypergeometric probability tends to w^s; the bound meets w^s's definition
    // within a percent of the miss probability.
    const int k = core::requiredIterations(0.999, 400000, 1000000, 8, cap);
    EXPECT_TRUE(isFewestDrawsFor(k, std::pow(0.4, 8), 0.999, 0.01)) << k;
    // Fewer inliers than a sample, or none: the cap.
    EXPECT_EQ(core::requiredIterations(0.99, 7, 100, 8, 5000), 5000);
    EXPECT_EQ(core::requiredIterations(0.99, 0, 100, 3, 5000), 5000);
    EXPECT_EQ(core::requiredIterations(0.99, 100, 100, 8, 5000), 1);
}

// A toy estimator: point i has the value x_i = 0 for an inlier and x_i = i + 1 for an outlier; the
// model of a sample is its largest value, so a sample gives the true model (0) exactly when it
// holds inliers only. It records the first iteration that drew an outlier-free sample.
struct ToyEstimator
{
    struct Model
    {
        double value = 0.0;
    };
    static constexpr int kMaxModels = 1;

    std::vector<double> x;
    int s = 8;
    mutable int calls = 0;
    mutable int firstClean = -1;

    int sampleSize() const { return s; }
    int pointCount() const { return static_cast<int>(x.size()); }
    bool allDegenerate = false;
    bool degenerate(const int*) const { return allDegenerate; }
    int solveMinimal(const int* sample, Model* out) const
    {
        ++calls;
        double m = 0.0;
        for (int k = 0; k < s; ++k)
            m = std::max(m, x[sample[k]]);
        if (m == 0.0 && firstClean < 0)
            firstClean = calls;
        out[0].value = m;
        return 1;
    }
    bool acceptModel(const Model&, const int*, double) const { return true; }
    double squaredResidual(const Model& m, int i) const
    {
        return (x[i] - m.value) * (x[i] - m.value);
    }
    bool refine(const std::vector<int>&, Model&) const { return false; }
    // No chance bound unless a test sets one: any support of s counts (or `support`, or the
    // chance bound of core::chanceSupport for a point caught with probability `chance`).
    int support = 0;
    double chance = 0.0;
    int minimumSupport(double, double models) const
    {
        if (chance > 0.0)
            return core::chanceSupport(pointCount(), s, chance, models, s);
        return std::max(s, support);
    }
};

TEST(RansacEngine, LoopFindsAnOutlierFreeSampleWithTheRequestedConfidence)
{
    // n = 30 with 15 inliers and samples of 8: C(15,8)/C(30,8) = 1.1e-3, while w^8 = 3.9e-3 would
    // stop after 1,177 samples for 99 % and find a clean sample in only 73 % of the runs.
    const int n = 30, inlierCount = 15, s = 8, runs = 2000;
    const double confidence = 0.99;
    ToyEstimator est;
    est.s = s;
    for (int i = 0; i < n; ++i)
        est.x.push_back(i % 2 == 0 ? 0.0 : i + 1.0);
    core::RansacOptions opt;
    opt.threshold = 0.5;
    opt.confidence = confidence;
    opt.maxIterations = 1000000;
    opt.localOptimization = false;
    opt.refine = false;
    int found = 0;
    for (int run = 0; run < runs; ++run)
    {
        opt.seed = static_cast<std::uint64_t>(run);
        est.calls = 0;
        est.firstClean = -1;
        core::RansacStats stats;
        ToyEstimator::Model best;
        std::vector<int> inliers;
        const bool ok = core::ransac(est, opt, best, inliers, stats);
        // The loop never stops before a clean sample here (outlier models keep the cap), so the
        // question is whether it would have: was the first clean sample within the bound?
        ASSERT_TRUE(ok);
        ASSERT_EQ(best.value, 0.0);
        ASSERT_EQ(static_cast<int>(inliers.size()), inlierCount);
        const int bound =
            core::requiredIterations(confidence, inlierCount, n, s, opt.maxIterations);
        found += est.firstClean <= bound;
    }
    const double rate = static_cast<double>(found) / runs;
    // Binomial standard deviation at p = 0.99 over 2,000 runs is 0.0022: 4 sigma below.
    std::cout << "[ stats    ] n 30, 15 inliers, s 8: clean sample within the 99 % bound in "
              << found << " of " << runs << " runs" << std::endl;
    EXPECT_GE(rate, confidence - 4 * std::sqrt(confidence * (1 - confidence) / runs));
}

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
// The SPRT: Wald's error bound, the cost of a rejection, and the same answer on the toy
// =================================================================================================

// A toy of n points, `inliers` of them (at seeded random positions) with the value 0.
ToyEstimator shuffledToy(int n, int inliers, int s, std::uint64_t seed)
{
    ToyEstimator est;
    est.s = s;
    for (int i = 0; i < n; ++i)
        est.x.push_back(i < inliers ? 0.0 : i + 1.0);
    resection_test::Rng rng(seed);
    for (int i = n - 1; i > 0; --i)
        std::swap(est.x[static_cast<size_t>(i)],
                  est.x[static_cast<size_t>(rng.bits() % static_cast<std::uint64_t>(i + 1))]);
    return est;
}

TEST(RansacSprt, GoodModelsAreRejectedWithinWaldsBoundAndBadOnesQuickly)
{
    // 2,000 points, 30 % of them consistent with the good model (value 0); a bad model (an
    // outlier's value) is consistent with one point. The test at epsilon = 0.3 and its prior delta
    // = 0.01 rejects the good model with probability at most 1/A (Wald), over random orders.
    const int n = 2000;
    const ToyEstimator est = shuffledToy(n, 600, 4, 5);
    ToyEstimator::Model good, bad;
    bad.value = est.x[static_cast<size_t>(
        std::find_if(est.x.begin(), est.x.end(), [](double v) { return v > 0.0; }) -
        est.x.begin())];
    int trials = 0, goodRejected = 0, badRejected = 0;
    long long badPoints = 0;
    for (std::uint64_t seed = 0; seed < 10; ++seed)
    {
        core::RansacOptions opt;
        opt.seed = seed;
        core::SprtState state(opt, n, 4);
        state.test.setEpsilon(0.3);
        ASSERT_TRUE(state.test.active);
        ASSERT_NEAR(state.test.delta, 0.01, 1e-15);
        for (int start = 0; start < n; ++start, ++trials)
        {
            const core::SprtScore g = core::scoreModelSprt(est, good, 0.25, true, HUGE_VAL,
                                                           state.order.data(), start, state.test);
            goodRejected += g.rejected;
            if (!g.rejected)
            {
                EXPECT_EQ(g.inliers, 600);
                EXPECT_EQ(g.cost, 1400 * 0.25);
            }
            const core::SprtScore b = core::scoreModelSprt(est, bad, 0.25, true, HUGE_VAL,
                                                           state.order.data(), start, state.test);
            badRejected += b.rejected;
            badPoints += b.evaluated;
        }
    }
    const double alpha = 1.0 / core::kSprtThreshold;
    const double rate = static_cast<double>(goodRejected) / trials;
    std::cout << "[ stats    ] SPRT at epsilon 0.3, delta 0.01: good model rejected in "
              << goodRejected << " of " << trials << " orders (Wald's bound " << alpha
              << "), bad model rejected in " << badRejected << " after "
              << static_cast<double>(badPoints) / trials << " points on average" << std::endl;
    EXPECT_LE(rate, alpha + 4.0 * std::sqrt(alpha / trials));
    EXPECT_EQ(badRejected, trials);
    // log(A) / log(0.99 / 0.7) = 20 points: each one outside the threshold.
    EXPECT_LE(static_cast<double>(badPoints) / trials, 21.0);
}

TEST(RansacSprt, TheLoopFindsTheSameModelWithAndWithoutTheSprt)
{
    // 1,000 points, 30 % inliers, samples of 4: the same draws (the SPRT has its own stream), the
    // same model, the rest rejected early; the bound with the acceptance draws a few more.
    for (std::uint64_t seed : {1u, 2u, 3u})
    {
        const ToyEstimator est = shuffledToy(1000, 300, 4, seed);
        core::RansacStats with, without;
        for (bool sprt : {true, false})
        {
            core::RansacOptions opt;
            opt.threshold = 0.5;
            opt.maxIterations = 100000;
            opt.seed = seed;
            opt.localOptimization = false;
            opt.refine = false;
            opt.sprt = sprt;
            ToyEstimator::Model best;
            std::vector<int> inliers;
            core::RansacStats& stats = sprt ? with : without;
            ASSERT_TRUE(core::ransac(est, opt, best, inliers, stats));
            EXPECT_EQ(best.value, 0.0);
            EXPECT_EQ(inliers.size(), 300u);
            EXPECT_EQ(stats.stopReason, core::StopReason::Confidence);
        }
        EXPECT_EQ(without.modelsRejected, 0);
        EXPECT_GE(with.iterations, without.iterations);
        EXPECT_LE(with.iterations, without.iterations + 5);
        // Every model of a sample with an outlier is bad; nearly all are rejected by the test.
        EXPECT_GT(with.modelsRejected, 0.8 * with.modelsScored);
    }
}

// =================================================================================================
// Termination through the front ends: the inputs that used to hang, under a guard
// =================================================================================================

namespace rs = cv::resection;

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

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

struct PnPCall
{
    bool ok = false;
    cv::Mat rvec, tvec, inliers;
    rs::RansacReport report;
    double seconds = 0.0;
};

PnPCall callPnP(const std::vector<cv::Point3d>& X, const std::vector<cv::Point2d>& x,
                const cv::Matx33d& K, const rs::RansacParams& p)
{
    PnPCall c;
    const auto t0 = Clock::now();
    c.ok = rs::solvePnPRansac(X, x, K, cv::noArray(), c.rvec, c.tvec, c.inliers, p, c.report);
    c.seconds = secondsSince(t0);
    return c;
}

struct RelativeCall
{
    bool ok = false;
    cv::Mat R, t, inliers;
    rs::RelativeOrientation orientation;
    rs::RansacReport report;
    double seconds = 0.0;
};

RelativeCall callRelative(const std::vector<cv::Point2d>& a, const std::vector<cv::Point2d>& b,
                          const cv::Matx33d& K, const rs::RansacParams& p)
{
    RelativeCall c;
    const auto t0 = Clock::now();
    c.ok = rs::findRelativeOrientation(a, b, K, cv::noArray(), K, cv::noArray(), c.R, c.t,
                                       c.orientation, c.inliers, p, rs::RelativeOrientationParams(),
                                       c.report);
    c.seconds = secondsSince(t0);
    return c;
}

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

// =================================================================================================
// Four threads, the same seed, the same data: bit-identical results (also run under ThreadSanitizer
// by scripts/tsan.sh)
// =================================================================================================

using resection_test::bitwiseEqual;

TEST(RansacThreads, BothFrontEndsOnFourThreadsGiveBitIdenticalResults)
{
    resection_test::SceneSpec spec;
    spec.seed = 21;
    spec.points = 400;
    spec.inlierRatio = 0.4;
    const resection_test::PnPScene sc = resection_test::makePnPScene(spec);
    resection_test::stereo::PairOptions o;
    o.points = 80;
    o.noisePx = 0.5;
    o.outlierFraction = 0.3;
    const resection_test::stereo::StereoPair sp = resection_test::stereo::makePair(o, 72, 3);
    const std::vector<cv::Point2d> a = sp.pixels1(), b = sp.pixels2();
    rs::RansacParams p;
    p.seed = 1234567;
    p.threshold = 1.5;
    const PnPCall pnpRef = callPnP(sc.objectPoints, sc.imagePoints, sc.K, p);
    const RelativeCall roRef = callRelative(a, b, sp.K(), p);
    ASSERT_TRUE(pnpRef.ok);
    ASSERT_TRUE(roRef.ok);
    constexpr int kThreads = 4, kRepeats = 2;
    std::vector<PnPCall> pnp(kThreads * kRepeats);
    std::vector<RelativeCall> ro(kThreads * kRepeats);
    std::atomic<int> ready{0};
    std::vector<std::thread> threads;
    for (int k = 0; k < kThreads; ++k)
        threads.emplace_back([&, k] {
            ++ready;
            while (ready.load() < kThreads)  // start together
                std::this_thread::yield();
            for (int r = 0; r < kRepeats; ++r)
            {
                // Alternate the order so that the two front ends overlap too.
                const size_t i = static_cast<size_t>(k * kRepeats + r);
                if ((k + r) % 2 == 0)
                {
                    pnp[i] = callPnP(sc.objectPoints, sc.imagePoints, sc.K, p);
                    ro[i] = callRelative(a, b, sp.K(), p);
                }
                else
                {
                    ro[i] = callRelative(a, b, sp.K(), p);
                    pnp[i] = callPnP(sc.objectPoints, sc.imagePoints, sc.K, p);
                }
            }
        });
    for (std::thread& t : threads)
        t.join();
    for (size_t i = 0; i < pnp.size(); ++i)
    {
        const std::string what =
            "thread " + std::to_string(i / kRepeats) + " call " + std::to_string(i % kRepeats);
        EXPECT_EQ(pnp[i].ok, pnpRef.ok) << what;
        EXPECT_TRUE(bitwiseEqual(pnp[i].rvec, pnpRef.rvec)) << what << ": rvec";
        EXPECT_TRUE(bitwiseEqual(pnp[i].tvec, pnpRef.tvec)) << what << ": tvec";
        EXPECT_TRUE(bitwiseEqual(pnp[i].inliers, pnpRef.inliers)) << what << ": inliers";
        EXPECT_TRUE(bitwiseEqual(pnp[i].report, pnpRef.report)) << what << ": PnP report";
        EXPECT_EQ(ro[i].ok, roRef.ok) << what;
        EXPECT_TRUE(bitwiseEqual(ro[i].R, roRef.R)) << what << ": R";
        EXPECT_TRUE(bitwiseEqual(ro[i].t, roRef.t)) << what << ": t";
        EXPECT_TRUE(bitwiseEqual(ro[i].inliers, roRef.inliers)) << what << ": relative inliers";
        EXPECT_TRUE(bitwiseEqual(ro[i].report, roRef.report)) << what << ": relative report";
        EXPECT_EQ(std::memcmp(&ro[i].orientation.phi1, &roRef.orientation.phi1, sizeof(double)), 0)
            << what << ": phi1";
    }
}

}  // namespace
