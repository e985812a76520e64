// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The generic RANSAC engine (src/ransac_engine.hpp): its Fischler-Bolles stopping bound against the
// exact probability of an outlier-free sample drawn without replacement, and, through the engine
// itself on a toy estimator, that the loop keeps drawing until an outlier-free sample has been
// drawn with the requested confidence. The SPRT: its error rates against Wald's bound, and the
// bounds with its acceptance 1 - 1/A. Both front ends (solvePnPRansac, findRelativeOrientation) on
// four threads at once. The bounds that make every loop terminate and their stop reasons:
// test_ransac_engine_termination.cpp.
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
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "bitwise_equal.hpp"
#include "pnp_scenes.hpp"
#include "ransac_engine.hpp"
#include "ransac_engine_checks.hpp"
#include "stereo_pairs.hpp"

namespace {

using namespace enginetest;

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
