// This file is part of the resection module tests.
// The generic RANSAC engine (src/ransac.hpp): its Fischler-Bolles stopping bound against the
// exact probability of an outlier-free sample drawn without replacement, and, through the engine
// itself on a toy estimator, that the loop keeps drawing until an outlier-free sample has been
// drawn with the requested confidence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <vector>

#include "ransac.hpp"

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

int iterationsFor(double confidence, double probability)
{
    return static_cast<int>(std::ceil(std::log(1.0 - confidence) / std::log1p(-probability)));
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
                const int expected = std::max(1, iterationsFor(0.99, p));
                // ceil() of nearly equal numbers: allow one sample of rounding.
                EXPECT_LE(std::abs(k - expected), 1) << "s " << s << " n " << n << " w " << w;
            }
    // Large n: the hypergeometric probability tends to w^s.
    const int k = core::requiredIterations(0.999, 400000, 1000000, 8, cap);
    EXPECT_NEAR(k, iterationsFor(0.999, std::pow(0.4, 8)), 0.001 * k);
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
    bool degenerate(const int*) const { return false; }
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

}  // namespace
