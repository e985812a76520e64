// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The relative orientation of section 3 as a whole: linear step, candidates under eq. 12, their
// decompositions, span search, refinement, selection and merging (solveRelativeOrientation), and
// the minimal eight-point solver of the RANSAC samples (solveSample).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "relative_orientation_core.hpp"
#include "relative_orientation_rays.hpp"

namespace cv {
namespace resection {
namespace core {

using ro::matrixOf;

namespace {

// Distance of two coplanarity matrices, up to sign when `upToSign`.
double matrixDistance(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B, bool upToSign)
{
    const double d = (A - B).norm();
    return upToSign ? std::min(d, (A + B).norm()) : d;
}

bool samePose(const RelativePose& a, const RelativePose& b)
{
    return (a.Q - b.Q).norm() < 1e-6 && (a.b - b.b).norm() < 1e-6;
}

// The solution (index into sols) whose basin holds the approximation `pose`: after the
// cheirality choice of its four poses it lies within 0.02 (about 1 degree, in Q and b) of that
// solution, where the refinement (3.(7)) converges to the solution itself; -1 for none.
int convergedNear(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, int count,
                  RelativePose pose, const std::vector<Solution>& sols)
{
    if (sols.empty())
        return -1;
    resolveCheirality(x1, x2, nullptr, count, pose);
    for (size_t j = 0; j < sols.size(); ++j)
        if ((sols[j].pose.Q - pose.Q).norm() < 0.02 && (sols[j].pose.b - pose.b).norm() < 0.02)
            return static_cast<int>(j);
    return -1;
}

/* The refinement of one approximation (3.(7)), or its cost when options.refine is off. With
`probe` (the RANSAC model among the approximations, refined first) an approximation first gets
kProbeIterations; one whose cost is then still above kProbeFactor times the best solution's is
taken as converging elsewhere, to a worse minimum that cannot be the answer, and is dropped
(+inf) without the remaining iterations. */
constexpr int kProbeIterations = 5;
constexpr double kProbeFactor = 4.0;

double refineApproximation(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, int count,
                           const PipelineOptions& options, bool probe,
                           const std::vector<Solution>& sols, RelativePose& pose, int& iterations)
{
    if (!options.refine)
        return residualCost(x1, x2, nullptr, count, pose, options.residual);
    double best = std::numeric_limits<double>::infinity();
    for (const Solution& s : sols)
        best = std::min(best, s.cost);
    const int first = std::min(options.maxIterations, kProbeIterations);
    if (!probe || !(best < std::numeric_limits<double>::infinity()) ||
        first == options.maxIterations)
        return refineRelativeOrientation(x1, x2, nullptr, count, options.residual,
                                         options.maxIterations, pose, &iterations);
    double cost = refineRelativeOrientation(x1, x2, nullptr, count, options.residual, first, pose,
                                            &iterations);
    if (cost > kProbeFactor * best)
        return std::numeric_limits<double>::infinity();
    if (iterations < first)
        return cost;  // converged
    int more = 0;
    cost = refineRelativeOrientation(x1, x2, nullptr, count, options.residual,
                                     options.maxIterations - first, pose, &more);
    iterations += more;
    return cost;
}

// The candidate eigenvectors (always the smallest) and their distinct approximations.
struct Candidate
{
    RelativePose pose;
    Eigen::Matrix3d A;
    RelativeAngles angles;
    int eigenIndex;
    unsigned sources;
};

// The candidate of `out` whose coplanarity matrix is A (up to sign when `upToSign`), or null.
template <class Sink>
Candidate* findCandidate(Sink& out, const Eigen::Matrix3d& A, bool upToSign)
{
    for (Candidate& c : out)
        if (matrixDistance(c.A, A, upToSign) < 1e-6)
            return &c;
    return nullptr;
}

// Every candidate eigenvector (lambda < Th; the smallest always) is decomposed (eqs. 15-23) and
// its distinct approximations are appended to `out` (duplicates up to sign of A merged, for the
// Cheirality selection; exact duplicates only for the paper's). @return the candidate count.
template <class Sink>
int collectCandidates(const LinearSolution& lin, double threshold, const PipelineOptions& options,
                      Sink& out)
{
    const bool upToSign = options.selection == Selection::Cheirality;
    auto add = [&](const RelativePose& pose, const RelativeAngles& angles, int k) {
        const Eigen::Matrix3d A = coplanarityMatrix(pose);
        if (Candidate* c = findCandidate(out, A, upToSign))
            c->sources |= 1u << k;
        else
            out.push_back(Candidate{pose, A, angles, k, 1u << k});
    };
    int candidates = 0;
    for (int k = 0; k < 9; ++k)
    {
        if (k > 0 && !(lin.lambda[k] < threshold))
            break;
        ++candidates;
        const Eigen::Matrix3d A = matrixOf(lin.a[k]);
        RelativeAngles angles[kMaxDecompositions];
        const int nd = decomposeCoplanarity(A, options.tolerance, angles, kMaxDecompositions);
        for (int j = 0; j < nd; ++j)
            add(poseFromAngles(angles[j]), angles[j], k);
        if (nd == 0 && !(A.row(2).norm() > 1e-3))
        {
            // Eq. 16 is singular (base along the left optical axis): the SVD decomposition.
            RelativePose poses[4];
            if (decomposeCoplanaritySvd(A, poses) > 0)
                add(poses[0], anglesFromPose(poses[0]), k);
        }
    }
    return candidates;
}

// A fixed-capacity list for the minimal solver (no allocation in the RANSAC loop).
struct CandidateArray
{
    static constexpr int kCapacity = 32;
    Candidate items[kCapacity];
    int size = 0;
    Candidate* begin() { return items; }
    Candidate* end() { return items + size; }
    void push_back(const Candidate& c)
    {
        if (size < kCapacity)
            items[size++] = c;
    }
};

// Approximations from the essential matrices of the near-null eigenvector span (rank-deficient
// eight-point system): decomposed by eqs. 15-23 as the single eigenvectors are.
template <class Sink>
void collectSubspace(const LinearSolution& lin, int d, const PipelineOptions& options, Sink& out)
{
    Eigen::Matrix3d basis[4], found[16];
    for (int k = 0; k < d; ++k)
        basis[k] = matrixOf(lin.a[k]);
    const int nf = essentialInSubspace(basis, d, 0.1, found, 16);
    const bool upToSign = options.selection == Selection::Cheirality;
    const unsigned mask = (1u << d) - 1u;
    for (int f = 0; f < nf; ++f)
    {
        RelativeAngles angles[kMaxDecompositions];
        const int nd =
            decomposeCoplanarity(found[f], options.tolerance, angles, kMaxDecompositions);
        for (int j = 0; j < nd; ++j)
        {
            const RelativePose pose = poseFromAngles(angles[j]);
            const Eigen::Matrix3d A = coplanarityMatrix(pose);
            if (!findCandidate(out, A, upToSign))
                out.push_back(Candidate{pose, A, angles[j], -1, mask});
        }
    }
}

// A solution that an approximation reached again: its sources join, and the smallest eigenvector
// rank among them is kept.
void mergeSources(Solution& s, const Candidate& cand)
{
    s.sources |= cand.sources;
    if (s.eigenIndex < 0 || (cand.eigenIndex >= 0 && cand.eigenIndex < s.eigenIndex))
        s.eigenIndex = cand.eigenIndex;
}

// The refined, selected pose of a candidate joins the solutions: a new one, or merged into the
// same pose found before (keeping the lower cost). @return its index.
int addSolution(std::vector<Solution>& sols, const Candidate& cand, const RelativePose& pose,
                double cost, int inFront, int iterations)
{
    for (size_t j = 0; j < sols.size(); ++j)
        if (samePose(sols[j].pose, pose))
        {
            Solution& s = sols[j];
            mergeSources(s, cand);
            if (cost < s.cost)
            {
                s.pose = pose;
                s.cost = cost;
                s.inFront = inFront;
            }
            return static_cast<int>(j);
        }
    Solution s;
    s.pose = pose;
    s.approximation = cand.angles;
    s.cost = cost;
    s.eigenIndex = cand.eigenIndex;
    s.sources = cand.sources;
    s.inFront = inFront;
    s.iterations = iterations;
    sols.push_back(s);
    return static_cast<int>(sols.size()) - 1;
}

// One run of solveRelativeOrientation: its data, options and the candidates gathered so far.
struct PipelineRun
{
    const Eigen::Vector2d *x1, *x2;
    int count;
    const PipelineOptions& options;
    int extraCount;  //!< given poses (eigenIndex -2), first among the candidates
    PipelineResult& result;
    std::vector<Candidate> candidates;
};

// Refinement (3.(7)), selection and merging of one candidate. @return the solution it reached, -1
// for none.
int processCandidate(PipelineRun& run, const Candidate& cand)
{
    const PipelineOptions& options = run.options;
    std::vector<Solution>& sols = run.result.solutions;
    const int near = run.extraCount > 0 && options.refine && cand.eigenIndex != -2
                         ? convergedNear(run.x1, run.x2, run.count, cand.pose, sols)
                         : -1;
    if (near >= 0)
    {
        mergeSources(sols[near], cand);
        return near;
    }
    RelativePose pose = cand.pose;
    int iterations = 0;
    const bool probe = run.extraCount > 0 && options.selection == Selection::Cheirality;
    const double cost =
        refineApproximation(run.x1, run.x2, run.count, options, probe, sols, pose, iterations);
    int inFront = 0;
    if (options.selection == Selection::Cheirality)
    {
        inFront = resolveCheirality(run.x1, run.x2, nullptr, run.count, pose);
        if (2 * inFront <= run.count || !std::isfinite(cost))
            return -1;  // no majority in front of both cameras for any of the four
    }
    else
    {
        baseSignFromModelZ(run.x1, run.x2, nullptr, run.count, pose);
        inFront = pointsInFront(run.x1, run.x2, nullptr, run.count, pose);
    }
    return addSolution(sols, cand, pose, cost, inFront, iterations);
}

// Processes candidates[first..) and records each as an approximation.
void processCandidates(PipelineRun& run, size_t first)
{
    for (size_t ci = first; ci < run.candidates.size(); ++ci)
    {
        const Candidate& cand = run.candidates[ci];
        Approximation approx;
        approx.angles = cand.angles;
        approx.eigenIndex = cand.eigenIndex;
        approx.solution = processCandidate(run, cand);
        run.result.approximations.push_back(approx);
    }
}

/* The dimension of the span to search: a rank-deficient eight-point system has several
eigenvalues at the noise level of the best solution so far (or of Th without one); its single
eigenvectors are then arbitrary mixtures of the solutions, so the span is searched for matrices
that satisfy eq. 5's internal constraints. */
int spanDimension(const PipelineRun& run)
{
    const Solution* best = nullptr;
    double bestCost = std::numeric_limits<double>::infinity();
    for (const Solution& s : run.result.solutions)
        if (s.cost < bestCost)
        {
            bestCost = s.cost;
            best = &s;
        }
    if (!best)
        return std::min(4, run.result.candidates);
    const double yParallax = yParallaxRms(run.x1, run.x2, nullptr, run.count, best->pose, 1.0);
    return nearNullCount(run.result.linear, 2.0 * yParallax, run.count, 4);
}

// The solutions best (lowest cost) first, the approximations' solution indices remapped.
void sortByCost(PipelineResult& result)
{
    std::vector<Solution>& sols = result.solutions;
    std::vector<int> order(sols.size());
    for (size_t j = 0; j < order.size(); ++j)
        order[j] = static_cast<int>(j);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return sols[a].cost < sols[b].cost; });
    std::vector<int> rank(sols.size());
    std::vector<Solution> sorted;
    sorted.reserve(sols.size());
    for (size_t j = 0; j < order.size(); ++j)
    {
        rank[order[j]] = static_cast<int>(j);
        sorted.push_back(sols[order[j]]);
    }
    sols.swap(sorted);
    for (Approximation& a : result.approximations)
        if (a.solution >= 0)
            a.solution = rank[a.solution];
}

// Equally good fits (the planar ambiguity, within the ambiguity window of the best cost): the one
// of smallest y-parallax first, the approximations' solution indices remapped.
void preferSmallestYParallax(PipelineResult& result, const PipelineOptions& options, int count)
{
    std::vector<Solution>& sols = result.solutions;
    if (options.selection != Selection::Cheirality || !(options.ambiguityWindow > 0.0) ||
        sols.size() < 2)
        return;
    const double window = 1.0 + options.ambiguityWindow * std::sqrt(2.0 / std::max(1, count - 5));
    size_t pick = 0;
    for (size_t j = 1; j < sols.size() && sols[j].cost <= window * sols[0].cost; ++j)
        if (sols[j].yParallaxRms < sols[pick].yParallaxRms)
            pick = j;
    if (pick == 0)
        return;
    const int p = static_cast<int>(pick);
    std::rotate(sols.begin(), sols.begin() + p, sols.begin() + p + 1);
    for (Approximation& a : result.approximations)
        if (a.solution >= 0)
            a.solution = a.solution == p ? 0 : (a.solution < p ? a.solution + 1 : a.solution);
}

// The linear step of a sample: for eight points and the SVD form the lean null vector, unless a
// second eigenvalue lies under Th (then the SVD gives all nine, and their span is searched).
// @return false when it failed (non-finite input).
bool linearStepOfSample(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* sample,
                        int sampleSize, const PipelineOptions& options, double threshold,
                        LinearSolution& lin)
{
    const int lean =
        sampleSize == 8 && options.linear.svd
            ? solveLinearMinimal(x1, x2, sample, options.linear.hartley, threshold, lin.a[0])
            : 0;
    if (lean < 0)
        return false;
    if (lean == 0)
        return solveLinear(x1, x2, sample, sampleSize, options.linear, lin);
    lin.lambda[0] = 0.0;  // the null vector; every other eigenvalue is above Th
    for (int k = 1; k < 9; ++k)
        lin.lambda[k] = std::numeric_limits<double>::infinity();
    return true;
}

// One eigenvector: its angle sets (eqs. 15-23) approximate one coplanarity matrix, and only the
// one that fits the sample best is kept for refinement (the others nearly always converge to the
// same pose or to a worse one: refinement only for the model that can win).
void keepBestFitting(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* sample,
                     int sampleSize, const ResidualSpec& spec, CandidateArray& cands)
{
    int best = 0;
    double bestCost = std::numeric_limits<double>::infinity();
    for (int j = 0; j < cands.size; ++j)
    {
        const double c = residualCost(x1, x2, sample, sampleSize, cands.items[j].pose, spec);
        if (c < bestCost)
        {
            bestCost = c;
            best = j;
        }
    }
    cands.items[0] = cands.items[best];
    cands.size = 1;
}

}  // namespace

bool solveRelativeOrientation(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, int count,
                              const PipelineOptions& options, PipelineResult& result,
                              const RelativePose* extra, int extraCount)
{
    result = PipelineResult();
    if (!solveLinear(x1, x2, nullptr, count, options.linear, result.linear))
        return false;
    result.threshold = eigenvalueThreshold(options.yParallaxThreshold, count);
    PipelineRun run{x1, x2, count, options, extraCount, result, {}};
    std::vector<Candidate>& candidates = run.candidates;
    result.candidates = collectCandidates(result.linear, result.threshold, options, candidates);
    for (int k = 0; k < extraCount; ++k)
        candidates.push_back(
            Candidate{extra[k], coplanarityMatrix(extra[k]), anglesFromPose(extra[k]), -2, 0u});
    // Given poses (a RANSAC model, refined on these points) first: the approximations that then
    // fall in their basin need no refinement of their own (convergedNear).
    std::rotate(candidates.begin(), candidates.end() - extraCount, candidates.end());
    processCandidates(run, 0);

    const int d = spanDimension(run);
    if (d >= 2)
    {
        const size_t first = candidates.size();
        collectSubspace(result.linear, d, options, candidates);
        processCandidates(run, first);
    }

    sortByCost(result);
    for (Solution& s : result.solutions)
    {
        s.angles = anglesFromPose(s.pose);
        s.rms = std::sqrt(s.cost / count);
        s.yParallaxRms = yParallaxRms(x1, x2, nullptr, count, s.pose, options.residual.c);
    }
    preferSmallestYParallax(result, options, count);
    return true;
}

int solveSample(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* sample,
                int sampleSize, const PipelineOptions& options, RelativePose* out, int capacity)
{
    const double threshold = eigenvalueThreshold(options.yParallaxThreshold, sampleSize);
    LinearSolution lin;
    if (!linearStepOfSample(x1, x2, sample, sampleSize, options, threshold, lin))
        return 0;
    CandidateArray cands;
    const int nc = collectCandidates(lin, threshold, options, cands);
    if (nc >= 2)  // several eigenvectors at the noise level: a (near-)planar sample
        collectSubspace(lin, std::min(nc, 4), options, cands);
    else if (cands.size > 1)
        keepBestFitting(x1, x2, sample, sampleSize, options.residual, cands);
    int written = 0;
    for (int j = 0; j < cands.size && written < capacity; ++j)
    {
        RelativePose pose = cands.items[j].pose;
        if (options.sampleIterations > 0)
            refineRelativeOrientation(x1, x2, sample, sampleSize, options.residual,
                                      options.sampleIterations, pose);
        const int inFront = resolveCheirality(x1, x2, sample, sampleSize, pose);
        if (2 * inFront <= sampleSize)
            continue;
        bool duplicate = false;
        for (int k = 0; k < written && !duplicate; ++k)
            duplicate = samePose(out[k], pose);
        if (!duplicate)
            out[written++] = pose;
    }
    return written;
}

}  // namespace core
}  // namespace resection
}  // namespace cv
