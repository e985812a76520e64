// This file is part of the resection module (OpenCV-contrib style).
// A generic RANSAC engine (Fischler & Bolles 1981) with MSAC scoring and local optimisation.
// The loop knows nothing of geometry: the model fitting is a plug-in (the Estimator below), so
// the P3P pose and, later, the eight-point relative orientation run in the same loop.
#ifndef OPENCV_RESECTION_RANSAC_HPP
#define OPENCV_RESECTION_RANSAC_HPP

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace cv {
namespace resection {
namespace core {

struct RansacOptions
{
    double threshold = 1.0;     //!< inlier threshold on the residual (same unit as residual())
    double confidence = 0.999;  //!< probability of an outlier-free sample, in (0, 1)
    int maxIterations = 10000;  //!< cap on the samples drawn
    std::uint64_t seed = 0;     //!< seed of the sampler (no global state)
    bool msac = true;           //!< truncated quadratic cost; false: count inliers
    bool localOptimization = true;
    bool refine = true;
};

struct RansacStats
{
    int iterations = 0;
    int degenerateSamples = 0;
    int modelsScored = 0;
    int localOptimizations = 0;
};

/* The Estimator concept:
 *   using Model = ...;                       copyable model type
 *   static constexpr int kMaxModels;         most models of one minimal solve
 *   int sampleSize() const;                  correspondences drawn per sample
 *   int pointCount() const;
 *   bool degenerate(const int* sample) const;             reject before solving
 *   int solveMinimal(const int* sample, Model* out) const; 0..kMaxModels models
 *   bool acceptModel(const Model& m, const int* sample, double threshold2) const;
 *                                            a cheap pre-test before scoring (e.g. a 4th point)
 *   double squaredResidual(const Model& m, int i) const;
 *   bool refine(const std::vector<int>& inliers, Model& m) const;  nonlinear LS from m
 */

//! The number of samples after which an outlier-free one has been drawn with the given
//! confidence: k = log(1 - p) / log(1 - P), where P is the probability that a sample of s
//! distinct correspondences out of n, of which `inliers` are inliers, holds inliers only:
//! P = prod_{j<s} (inliers - j) / (n - j) (drawing without replacement, as the engine does).
//! The textbook w^s (w = inliers / n) overstates P for small n and large s — for s = 8,
//! n = 100, w = 0.4 it is 1.6 times P — and stops the loop that much too early.
inline int requiredIterations(double confidence, int inliers, int n, int sampleSize, int cap)
{
    if (inliers < sampleSize || n < sampleSize)
        return cap;
    double allInliers = 1.0;
    for (int j = 0; j < sampleSize; ++j)
        allInliers *= static_cast<double>(inliers - j) / static_cast<double>(n - j);
    if (allInliers <= 0.0)
        return cap;
    if (allInliers >= 1.0)
        return 1;
    const double k = std::log(1.0 - confidence) / std::log1p(-allInliers);
    return k >= cap ? cap : std::max(1, static_cast<int>(std::ceil(k)));
}

//! Cost of a model (lower is better): MSAC sum of min(r^2, t^2), or the number of outliers.
//! Scoring stops early once the cost exceeds `bound` (it can only grow).
template <class Estimator>
double scoreModel(const Estimator& est, const typename Estimator::Model& m, double threshold2,
                  bool msac, double bound, int* inlierCount)
{
    const int n = est.pointCount();
    double cost = 0.0;
    int inliers = 0;
    for (int i = 0; i < n; ++i)
    {
        const double r2 = est.squaredResidual(m, i);
        if (r2 <= threshold2)
        {
            ++inliers;
            if (msac)
                cost += r2;
        }
        else
            cost += msac ? threshold2 : 1.0;
        if (cost > bound)
        {
            if (inlierCount)
                *inlierCount = -1;  // not known: scoring stopped
            return std::numeric_limits<double>::infinity();
        }
    }
    if (inlierCount)
        *inlierCount = inliers;
    return cost;
}

template <class Estimator>
void collectInliers(const Estimator& est, const typename Estimator::Model& m, double threshold2,
                    std::vector<int>& inliers)
{
    inliers.clear();
    for (int i = 0, n = est.pointCount(); i < n; ++i)
        if (est.squaredResidual(m, i) <= threshold2)
            inliers.push_back(i);
}

/** Re-estimates a model from its inliers and re-scores it, while that lowers the cost (at most
 *  `rounds` times). Returns the best cost; m and cost are updated in place. */
template <class Estimator>
double optimiseLocally(const Estimator& est, typename Estimator::Model& m, double cost,
                       const RansacOptions& opt, int rounds, std::vector<int>& inliers)
{
    const double t2 = opt.threshold * opt.threshold;
    std::vector<int> previous;
    for (int round = 0; round < rounds; ++round)
    {
        collectInliers(est, m, t2, inliers);
        if (static_cast<int>(inliers.size()) < est.sampleSize() || inliers == previous)
            break;  // too few, or the same set as the last round: the estimate would not change
        previous = inliers;
        typename Estimator::Model candidate = m;
        if (!est.refine(inliers, candidate))
            break;
        const double c = scoreModel(est, candidate, t2, opt.msac,
                                    std::numeric_limits<double>::infinity(), nullptr);
        // Kept unless it scores worse: with inlier counting the refit of the same inliers scores
        // the same and is still the better (least-squares) estimate.
        if (c > cost)
            break;
        m = candidate;
        cost = c;
    }
    return cost;
}

/** RANSAC over an Estimator. Returns false when no model has at least sampleSize() inliers.
 *  On success `best` is the final (refined, if opt.refine) model and `inliers` its inliers,
 *  ascending. Deterministic for a given seed. */
template <class Estimator>
bool ransac(const Estimator& est, const RansacOptions& opt, typename Estimator::Model& best,
            std::vector<int>& inliers, RansacStats& stats)
{
    using Model = typename Estimator::Model;
    const int n = est.pointCount();
    const int s = est.sampleSize();
    stats = RansacStats();
    inliers.clear();
    if (n < s)
        return false;
    const double t2 = opt.threshold * opt.threshold;
    std::mt19937_64 rng(opt.seed);
    std::uniform_int_distribution<int> pick(0, n - 1);

    double bestCost = std::numeric_limits<double>::infinity();
    int bestInliers = 0;
    bool found = false;
    int needed = opt.maxIterations;
    std::vector<int> sample(s), scratch;
    Model models[Estimator::kMaxModels];
    while (stats.iterations < needed)
    {
        ++stats.iterations;
        for (int k = 0; k < s; ++k)  // s distinct indices
        {
            int idx;
            do
                idx = pick(rng);
            while (std::find(sample.begin(), sample.begin() + k, idx) != sample.begin() + k);
            sample[k] = idx;
        }
        if (est.degenerate(sample.data()))
        {
            ++stats.degenerateSamples;
            continue;
        }
        const int nm = est.solveMinimal(sample.data(), models);
        for (int k = 0; k < nm; ++k)
        {
            if (!est.acceptModel(models[k], sample.data(), t2))
                continue;
            ++stats.modelsScored;
            int count = 0;
            double cost = scoreModel(est, models[k], t2, opt.msac, bestCost, &count);
            if (!(cost < bestCost) || count < s)
                continue;
            Model m = models[k];
            if (opt.localOptimization)
            {
                ++stats.localOptimizations;
                cost = optimiseLocally(est, m, cost, opt, 3, scratch);
                scoreModel(est, m, t2, opt.msac, std::numeric_limits<double>::infinity(), &count);
            }
            best = m;
            bestCost = cost;
            bestInliers = count;
            found = true;
            needed = std::min(
                needed, requiredIterations(opt.confidence, bestInliers, n, s, opt.maxIterations));
        }
    }
    if (!found)
        return false;
    if (opt.refine)
        bestCost = optimiseLocally(est, best, bestCost, opt, 5, scratch);
    collectInliers(est, best, t2, inliers);  // the inliers of the model returned
    return static_cast<int>(inliers.size()) >= s;
}

}  // namespace core
}  // namespace resection
}  // namespace cv

#endif
