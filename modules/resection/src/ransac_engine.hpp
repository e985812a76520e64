// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// A generic RANSAC engine (Fischler & Bolles 1981) with MSAC scoring, Wald's sequential
// probability ratio test (SPRT; Matas & Chum 2005, Chum & Matas 2008) for the early rejection of
// bad models, and local optimisation. The loop knows nothing of geometry: the model fitting is a
// plug-in (the Estimator below), so the P3P pose and the eight-point relative orientation run in
// the same loop. It draws its samples from a fully specified generator (random.hpp) and stops by
// the bounds (a)-(c) of ransac() when no further draw can help: every input terminates and says
// why (RansacStats::stopReason).
#ifndef OPENCV_RESECTION_RANSAC_ENGINE_HPP
#define OPENCV_RESECTION_RANSAC_ENGINE_HPP

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "random.hpp"

namespace cv {
namespace resection {
namespace core {

struct RansacOptions
{
    double threshold = 1.0;     //!< inlier threshold on the residual (same unit as residual())
    double confidence = 0.999;  //!< probability of an outlier-free sample, in (0, 1)
    int maxIterations = 10000;  //!< cap on the samples drawn
    std::uint64_t seed = 0;     //!< seed of the sampler (SplitMix64, random.hpp; no global state)
    bool msac = true;           //!< truncated quadratic cost; false: count inliers
    bool localOptimization = true;
    bool refine = true;
    //! SPRT early rejection while scoring (sprtAcceptance(), SprtTest); false: every model is
    //! scored on all points in index order (the bounds then use acceptance 1).
    bool sprt = true;
};

//! Why the loop stopped (the public RansacStopReason, without the OpenCV headers).
enum class StopReason
{
    None,                //!< the loop did not run
    Confidence,          //!< a model with the minimum support, and its Fischler-Bolles bound drawn
    MaxIterations,       //!< opt.maxIterations drawn first
    AllSamples,          //!< exhaustiveSamples() drawn: every distinct sample, w.p. p
    Degenerate,          //!< degenerateRun() degenerate samples in a row, or every one degenerate
    NoSupport,           //!< samples that find a model of the minimum support w.p. p, none found
    SupportUnreachable,  //!< the minimum support exceeds the number of points: nothing solved
};

struct RansacStats
{
    int iterations = 0;
    int degenerateSamples = 0;
    int modelsScored = 0;    //!< models evaluated (on all points, or until the SPRT rejected them)
    int modelsRejected = 0;  //!< of those, rejected by the SPRT before their last point
    int localOptimizations = 0;
    int minimumSupport = 0;  //!< the stopping support m* (stoppingSupport())
    StopReason stopReason = StopReason::None;
};

/* The Estimator concept:
 *   using Model = ...;                       copyable model type
 *   static constexpr int kMaxModels;         most models of one minimal solve
 *   int sampleSize() const;                  correspondences drawn per sample
 *   int pointCount() const;
 *   bool degenerate(const int* sample) const;             reject before solving
 *   int solveMinimal(const int* sample, Model* out) const; 0..kMaxModels models
 *   bool acceptModel(const Model& m, const int* sample, double threshold2) const;
 *                                            a cheap pre-test before scoring. It must not reject
 *                                            the model of an outlier-free sample (the bounds
 *                                            assume it is scored): a test on further points
 *                                            that may be outliers (a T(d,d) test) belongs
 *                                            in solveMinimal, where it can order or select
 *                                            among the solutions without vetoing all of them
 *   double squaredResidual(const Model& m, int i) const;
 *                                            any point, in any order (the SPRT visits the
 *                                            points in a seeded random order)
 *   bool refine(const std::vector<int>& inliers, Model& m) const;  nonlinear LS from m
 *   int minimumSupport(double threshold, double models) const;
 *                                            the least inlier count (>= sampleSize()) that chance
 *                                            does not explain when `models` models are scored
 */

/** The SPRT's decision threshold A (SprtTest): a model is rejected once the likelihood ratio of
"bad model" to "good model" over its points so far exceeds A. By Wald's bound a good model (one
whose points are inliers with probability epsilon) is then rejected with probability at most 1/A
(Chum & Matas 2008). Their optimal A for a P3P (a solve costs ~200 residuals) is ~10^2..10^3; a
larger A costs only log(A) / (drift per point) more points per rejected model (~100 at 10 %
inliers), while the bounds below lose the factor 1 - 1/A: A = 1000. */
constexpr double kSprtThreshold = 1000.0;

/** The probability that the model of an outlier-free sample survives the scoring: 1 - 1/A with
the SPRT (opt.sprt), 1 without. Every bound below multiplies the probability of drawing an
outlier-free sample by it: k = log(1 - p) / log(1 - P (1 - 1/A)) (Chum & Matas 2008). */
inline double sprtAcceptance(const RansacOptions& opt)
{
    return opt.sprt ? 1.0 - 1.0 / kSprtThreshold : 1.0;
}

/** The number of samples after which an outlier-free one has been drawn, and its model accepted,
with the given confidence: k = log(1 - p) / log(1 - a P), rounded up, at least 1, where a is the
acceptance (sprtAcceptance(); 1 by default) and P the probability that a sample of s distinct
correspondences out of n, of which `inliers` are inliers, holds inliers only:
P = prod_{j<s} (inliers - j) / (n - j) (drawing without replacement, as the engine does). +inf when
P = 0 (fewer inliers than s). The textbook w^s (w = inliers / n) overstates P for small n and
large s — for s = 8, n = 100, w = 0.4 it is 1.6 times P — and stops the loop that much too early.
*/
inline double requiredSamples(double confidence, int inliers, int n, int sampleSize,
                              double acceptance = 1.0)
{
    if (inliers < sampleSize || n < sampleSize)
        return std::numeric_limits<double>::infinity();
    double allInliers = acceptance;
    for (int j = 0; j < sampleSize; ++j)
        allInliers *= static_cast<double>(inliers - j) / static_cast<double>(n - j);
    if (allInliers <= 0.0)
        return std::numeric_limits<double>::infinity();
    if (allInliers >= 1.0)
        return 1.0;
    return std::max(1.0, std::ceil(std::log(1.0 - confidence) / std::log1p(-allInliers)));
}

//! requiredSamples() as an int, at most cap.
inline int requiredIterations(double confidence, int inliers, int n, int sampleSize, int cap,
                              double acceptance = 1.0)
{
    const double k = requiredSamples(confidence, inliers, n, sampleSize, acceptance);
    return k >= cap ? cap : static_cast<int>(k);
}

/** Cap (a), "every distinct sample drawn": k = log(1 - p) / log(1 - a / C(n, s)) (at most
ceil(C(n, s) ln(1 / (1 - p)) / a)), a the acceptance (sprtAcceptance(), 1 by default). After k
uniform draws from the C(n, s) distinct samples each one of them, in particular any outlier-free
one, has been drawn (and its model accepted) with probability p: more draws cannot find a model
that these have not. It equals requiredSamples() for s inliers, the bound (c) below for a minimum
support of s. */
inline double exhaustiveSamples(double confidence, int n, int sampleSize, double acceptance = 1.0)
{
    if (n < sampleSize)
        return 0.0;
    double distinct = 1.0;  // C(n, s) in floating point (inf beyond 1e308 is fine)
    for (int j = 0; j < sampleSize; ++j)
        distinct *= static_cast<double>(n - j) / static_cast<double>(j + 1);
    if (!(distinct > 1.0))
        return 1.0;
    return std::max(1.0,
                    std::ceil(std::log(1.0 - confidence) / std::log1p(-acceptance / distinct)));
}

/** Share of non-degenerate samples below which the data count as degenerate (bound (b)).
After D = log(1 - p) / log(1 - q) degenerate samples in a row (kDegenerateRun(), q = this share)
the share of non-degenerate samples is below q with confidence p: were it q or more, such a run
would have probability (1 - q)^D <= 1 - p. Every outlier-free sample of a model whose inliers are in
general position is non-degenerate, so in such data any model would take more than
ln(1 / (1 - p)) / q draws, i.e. more than D again, to be found with confidence p; the loop stops
(RANSAC_STOP_DEGENERATE). D = 690,773 at p = 0.999: 0.03 s of PnP degeneracy tests. Only data in
which fewer than 1 in 10^5 samples are non-degenerate can stop this way: e.g. collinear or
identical object points, or all but a few points repeated. */
constexpr double kDegenerateShare = 1e-5;

inline double degenerateRun(double confidence)
{
    return std::ceil(std::log(1.0 - confidence) / std::log1p(-kDegenerateShare));
}

/** The least support that chance does not explain: besides the s points of its sample, a wrong
model catches each of the other n - s points with probability p0; over `models` scored models,
k more inliers arise by chance with probability models * P(Poisson((n - s) p0) >= k). Returns
s + the smallest k that makes this at most 1 % (a normal tail, lambda + 8 sqrt(lambda), for
lambda = (n - s) p0 > 30), and at least `floor`. */
inline int chanceSupport(int n, int s, double p0, double models, int floor)
{
    const double lambda = (n - s) * p0;
    int k = 0;
    if (lambda > 30.0)
        k = static_cast<int>(std::ceil(lambda + 8.0 * std::sqrt(lambda)));  // normal tail
    else
    {
        double term = std::exp(-lambda), below = 0.0;  // P(X = k), P(X < k)
        while (k < n && std::max(1.0, models) * (1.0 - below) > 0.01)
        {
            below += term;
            ++k;
            term *= lambda / k;
        }
    }
    return std::max(floor, s + k);
}

/** Bound (c), the stopping support m*: the smallest m such that, were the loop to draw the
requiredSamples() for m inliers (at most `cap`), chance would not explain m inliers among the models
those draws could score (kMaxModels per draw): m >= minimumSupport(threshold, kMaxModels *
min(cap, requiredSamples(m))). The right side does not grow with m, so the set of such m is
[m*, inf): found by bisection. After requiredSamples(m*) draws without a model of m* inliers, one
would have been drawn with confidence p if it existed; a model with fewer is not a success. */
template <class Estimator>
int stoppingSupport(const Estimator& est, const RansacOptions& opt, double cap)
{
    const int n = est.pointCount(), s = est.sampleSize();
    const auto support = [&](int m) {
        const double draws = std::min(
            cap, requiredSamples(opt.confidence, std::min(m, n), n, s, sprtAcceptance(opt)));
        return est.minimumSupport(opt.threshold, Estimator::kMaxModels * draws);
    };
    int lo = s, hi = std::max(s, support(s));  // support(hi) <= support(s) <= hi
    while (lo < hi)
    {
        const int mid = lo + (hi - lo) / 2;
        if (support(mid) <= mid)
            hi = mid;
        else
            lo = mid + 1;
    }
    return hi;
}

//! The number of draws at which the loop stops, and why.
struct StopLimit
{
    double draws;
    StopReason reason;

    //! Lowers the limit to `k` draws for `why` (also at k == draws when `onTie`).
    void tighten(double k, StopReason why, bool onTie)
    {
        if (k < draws || (onTie && k == draws))
        {
            draws = k;
            reason = why;
        }
    }
};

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

/** Wald's sequential probability ratio test of "the model is bad" (each point consistent with
probability delta) against "the model is good" (probability epsilon > delta), point by point in a
random order (Matas & Chum 2005; Chum & Matas 2008): the log likelihood ratio grows by
log((1 - delta) / (1 - epsilon)) for a point outside the threshold and by log(delta / epsilon) for
one within; the model is rejected when it exceeds log(A), A = kSprtThreshold. Both shares are
estimated as the loop runs:
 - epsilon: the inlier share of the best model once it has the stopping support m* (a lower bound
   of the share of the model sought); before that, the least share at which maxIterations draws
   find an outlier-free sample with probability 1/2, w0 = (1 - 2^(-1/maxIterations))^(1/s) (a
   model with fewer inliers is mostly beyond the cap anyway; w0 = 0.041 for s = 3 and 10,000
   draws; with the share reachable at confidence p, 0.088, the models of 95 % outlier scenes were
   rejected too often). A lower epsilon only makes rejection rarer;
 - delta: the share of consistent points among the points evaluated of the rejected models, from
   a prior of 0.01 with the weight of 100 points.
The test is off (every point scored) while epsilon <= 2 delta: it would reject nothing useful. */
struct SprtTest
{
    double epsilon = 0.0, delta = 0.01;
    double consistentSeen = 1.0, pointsSeen = 100.0;  // delta's running estimate (prior 0.01)
    double stepIn = 0.0, stepOut = 0.0, logA = std::log(kSprtThreshold);
    bool active = false;

    void setEpsilon(double e)
    {
        epsilon = e;
        update();
    }
    //! A rejected model's evaluated points and how many of them were consistent.
    void addRejected(int consistent, int points)
    {
        consistentSeen += consistent;
        pointsSeen += points;
        delta = consistentSeen / pointsSeen;
        update();
    }

private:
    void update()
    {
        active = epsilon > 2.0 * delta && epsilon < 1.0;
        if (!active)
            return;
        stepIn = std::log(delta / epsilon);
        stepOut = std::log((1.0 - delta) / (1.0 - epsilon));
    }
};

//! The least inlier share at which maxIterations draws of s find an outlier-free sample with
//! probability 1/2.
inline double reachableShare(const RansacOptions& opt, int sampleSize)
{
    const double P = -std::expm1(std::log(0.5) / opt.maxIterations);
    return std::pow(P, 1.0 / sampleSize);
}

//! What scoreModelSprt() found.
struct SprtScore
{
    double cost = std::numeric_limits<double>::infinity();  //!< +inf when stopped or rejected
    int inliers = -1;                                       //!< -1 when stopped or rejected
    bool rejected = false;  //!< by the SPRT (then consistent/evaluated feed delta)
    int consistent = 0, evaluated = 0;
};

/** scoreModel() with the SPRT: the points in the order order[start], order[start + 1], ...
(cyclically), stopped once the cost exceeds `bound` or the test rejects the model. */
template <class Estimator>
SprtScore scoreModelSprt(const Estimator& est, const typename Estimator::Model& m,
                         double threshold2, bool msac, double bound, const int* order, int start,
                         const SprtTest& test)
{
    const int n = est.pointCount();
    SprtScore out;
    double cost = 0.0, lambda = 0.0;
    int inliers = 0;
    for (int k = 0, j = start; k < n; ++k, j = j + 1 == n ? 0 : j + 1)
    {
        const double r2 = est.squaredResidual(m, order[j]);
        if (r2 <= threshold2)
        {
            ++inliers;
            cost += msac ? r2 : 0.0;
            lambda += test.stepIn;
        }
        else
        {
            cost += msac ? threshold2 : 1.0;
            lambda += test.stepOut;
        }
        if (cost > bound)
            return out;
        if (test.active && lambda > test.logA)
        {
            out.rejected = true;
            out.consistent = inliers;
            out.evaluated = k + 1;
            return out;
        }
    }
    out.cost = cost;
    out.inliers = inliers;
    return out;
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

//! The best model so far, its cost and its inlier count.
template <class Model>
struct BestModel
{
    Model model;
    double cost = std::numeric_limits<double>::infinity();
    int inliers = 0;
};

/** The SPRT's state of one run: the test, a random order of the points (a seeded Fisher-Yates
shuffle) and the generator of where each model's evaluation starts in it, so that the points of
every evaluation come in a random order. Its own stream (from the seed): the samples drawn are
those of a run without the SPRT. */
struct SprtState
{
    SprtTest test;
    std::vector<int> order;
    SplitMix64 rng;

    SprtState(const RansacOptions& opt, int n, int sampleSize)
        : order(static_cast<size_t>(n)), rng(SplitMix64(opt.seed ^ 0x5350525457414C44ull).next())
    {
        for (int i = 0; i < n; ++i)
            order[static_cast<size_t>(i)] = i;
        for (int i = n - 1; i > 0; --i)
            std::swap(order[static_cast<size_t>(i)],
                      order[rng.uniform(static_cast<std::uint32_t>(i + 1))]);
        test.setEpsilon(reachableShare(opt, sampleSize));
    }
};

/** One model's cost (+inf when scoring stopped at `bound` or the SPRT rejected it) and inlier
count (-1 then); counts it in stats.modelsScored (and modelsRejected). */
template <class Estimator>
double evaluateModel(const Estimator& est, const RansacOptions& opt,
                     const typename Estimator::Model& m, double bound, SprtState* sprt,
                     RansacStats& stats, int* inliers)
{
    const double t2 = opt.threshold * opt.threshold;
    ++stats.modelsScored;
    if (!sprt)
        return scoreModel(est, m, t2, opt.msac, bound, inliers);
    const int n = est.pointCount();
    const int start = static_cast<int>(sprt->rng.uniform(static_cast<std::uint32_t>(n)));
    const SprtScore r =
        scoreModelSprt(est, m, t2, opt.msac, bound, sprt->order.data(), start, sprt->test);
    if (r.rejected)
    {
        ++stats.modelsRejected;
        sprt->test.addRejected(r.consistent, r.evaluated);
    }
    *inliers = r.inliers;
    return r.cost;
}

/** Scores the models of one sample and keeps the best; a new best lowers the limit to its
Fischler-Bolles bound once it has the stopping support, and becomes the SPRT's epsilon. */
template <class Estimator>
void scoreSample(const Estimator& est, const RansacOptions& opt, const int* sample,
                 const typename Estimator::Model* models, int count,
                 BestModel<typename Estimator::Model>& best, StopLimit& limit, RansacStats& stats,
                 std::vector<int>& scratch, SprtState* sprt)
{
    using Model = typename Estimator::Model;
    const int n = est.pointCount(), s = est.sampleSize();
    const double t2 = opt.threshold * opt.threshold;
    for (int k = 0; k < count; ++k)
    {
        if (!est.acceptModel(models[k], sample, t2))
            continue;
        int inliers = 0;
        double cost = evaluateModel(est, opt, models[k], best.cost, sprt, stats, &inliers);
        if (!(cost < best.cost) || inliers < s)
            continue;
        Model m = models[k];
        if (opt.localOptimization)
        {
            ++stats.localOptimizations;
            cost = optimiseLocally(est, m, cost, opt, 3, scratch);
            scoreModel(est, m, t2, opt.msac, std::numeric_limits<double>::infinity(), &inliers);
        }
        best.model = m;
        best.cost = cost;
        best.inliers = inliers;
        if (inliers < stats.minimumSupport)
            continue;
        limit.tighten(requiredSamples(opt.confidence, inliers, n, s, sprtAcceptance(opt)),
                      StopReason::Confidence, true);
        if (sprt)
            sprt->test.setEpsilon(static_cast<double>(inliers) / n);
    }
}

/** The limit before the first draw: maxIterations, (a) every distinct sample drawn, and (c) the
draws that find a model of the stopping support m* with confidence p (stats.minimumSupport is set
to m*). On equal counts the more specific reason is given. With m* > n no model can succeed: the
loop then only tells degenerate data (every sample degenerate up to (a) or (b)) from the rest (its
first non-degenerate sample ends it, StopReason::SupportUnreachable), solving nothing. */
template <class Estimator>
StopLimit initialLimit(const Estimator& est, const RansacOptions& opt, RansacStats& stats)
{
    const int n = est.pointCount(), s = est.sampleSize();
    StopLimit limit{static_cast<double>(opt.maxIterations), StopReason::MaxIterations};
    const double a = sprtAcceptance(opt);
    limit.tighten(exhaustiveSamples(opt.confidence, n, s, a), StopReason::AllSamples, true);
    stats.minimumSupport = stoppingSupport(est, opt, limit.draws);
    if (stats.minimumSupport > s && stats.minimumSupport <= n)  // at m* = s, (c) is (a)
        limit.tighten(requiredSamples(opt.confidence, stats.minimumSupport, n, s, a),
                      StopReason::NoSupport, false);
    return limit;
}

/** RANSAC over an Estimator. Returns false when no model has at least sampleSize() inliers.
On success `model` is the final (refined, if opt.refine) model and `inliers` its inliers,
ascending. Deterministic for a given seed, on every platform (random.hpp).

The loop stops at the first of: opt.maxIterations draws; (a) exhaustiveSamples(); (c) the
requiredSamples() for max(best model's inliers, m*) inliers, m* = stoppingSupport(); (b)
degenerateRun() degenerate samples in a row; (a) and (c) with the SPRT's acceptance
(sprtAcceptance()). stats.stopReason says which; a stop by (a) or (c) after degenerate samples only
is reported as StopReason::Degenerate. */
template <class Estimator>
bool ransac(const Estimator& est, const RansacOptions& opt, typename Estimator::Model& model,
            std::vector<int>& inliers, RansacStats& stats)
{
    const int n = est.pointCount();
    const int s = est.sampleSize();
    stats = RansacStats();
    inliers.clear();
    if (n < s)
    {
        stats.minimumSupport = s;
        stats.stopReason = StopReason::SupportUnreachable;
        return false;
    }
    StopLimit limit = initialLimit(est, opt, stats);
    const double degenerateLimit = degenerateRun(opt.confidence);
    SplitMix64 rng(opt.seed);
    BestModel<typename Estimator::Model> best;
    double inARow = 0.0;
    std::vector<int> sample(s), scratch;
    typename Estimator::Model models[Estimator::kMaxModels];
    const bool unreachable = stats.minimumSupport > n;
    std::unique_ptr<SprtState> sprt;
    if (opt.sprt && !unreachable)
        sprt = std::make_unique<SprtState>(opt, n, s);
    while (stats.iterations < limit.draws)
    {
        ++stats.iterations;
        drawSample(rng, n, s, sample.data());
        if (est.degenerate(sample.data()))
        {
            ++stats.degenerateSamples;
            if (++inARow >= degenerateLimit)
                limit = StopLimit{static_cast<double>(stats.iterations), StopReason::Degenerate};
            continue;
        }
        inARow = 0.0;
        if (unreachable)
        {
            limit =
                StopLimit{static_cast<double>(stats.iterations), StopReason::SupportUnreachable};
            break;
        }
        const int count = est.solveMinimal(sample.data(), models);
        scoreSample(est, opt, sample.data(), models, count, best, limit, stats, scratch,
                    sprt.get());
    }
    stats.stopReason = limit.reason;
    if (stats.iterations > 0 && stats.degenerateSamples == stats.iterations &&
        (limit.reason == StopReason::AllSamples || limit.reason == StopReason::NoSupport))
        stats.stopReason = StopReason::Degenerate;
    if (!(best.cost < std::numeric_limits<double>::infinity()))
        return false;  // no model with at least s inliers
    model = best.model;
    if (opt.refine)
        optimiseLocally(est, model, best.cost, opt, 5, scratch);
    collectInliers(est, model, opt.threshold * opt.threshold, inliers);  // of the model returned
    return static_cast<int>(inliers.size()) >= s;
}

}  // namespace core
}  // namespace resection
}  // namespace cv

#endif
