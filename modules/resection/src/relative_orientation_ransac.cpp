// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// findRelativeOrientation: the Hattori-Seki eight-point estimator in the generic RANSAC engine
// (ransac_engine.hpp), then the method of section 3 on the consensus set.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "array_io.hpp"
#include "opencv2/resection/relative_orientation.hpp"
#include "precomp.hpp"
#include "ransac.hpp"
#include "ransac_engine.hpp"
#include "relative_orientation_core.hpp"
#include "relative_orientation_glue.hpp"

namespace cv {
namespace resection {

using relative::Pair;

namespace {

// Levenberg-Marquardt iterations of a local optimisation in the RANSAC loop.
constexpr int kLocalIterations = 2;

struct RelativeModel
{
    core::RelativePose pose;
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
};

class RelativeEstimator
{
public:
    using Model = RelativeModel;
    static constexpr int kMaxModels = 8;

    RelativeEstimator(const Pair& pair, const core::PipelineOptions& options)
        : pair_(pair),
          options_(options),
          bandShare_(2.0 * std::sqrt(2.0) *
                     (diagonalOverArea(pair.x1, pair.sx1, pair.sy1) +
                      diagonalOverArea(pair.x2, pair.sx2, pair.sy2)))
    {
    }

    int sampleSize() const { return 8; }
    int pointCount() const { return pair_.count(); }

    // Repeated points in either image, or the eight points of one image on a line (the rows
    // x2 (x) x1 then span at most 6 dimensions), make the eight-point system rank-deficient.
    bool degenerate(const int* s) const
    {
        for (int i = 0; i < 8; ++i)
            for (int j = i + 1; j < 8; ++j)
                if (sameRay(pair_.x1[s[i]], pair_.x1[s[j]]) ||
                    sameRay(pair_.x2[s[i]], pair_.x2[s[j]]))
                    return true;
        return collinear(pair_.x1, s) || collinear(pair_.x2, s);
    }

    int solveMinimal(const int* s, Model* out) const
    {
        core::RelativePose poses[kMaxModels];
        const int n =
            core::solveSample(pair_.x1.data(), pair_.x2.data(), s, 8, options_, poses, kMaxModels);
        for (int k = 0; k < n; ++k)
        {
            out[k].pose = poses[k];
            out[k].A = core::coplanarityMatrix(poses[k]);
        }
        return n;
    }

    bool acceptModel(const Model&, const int*, double) const { return true; }

    /* The least support that chance does not explain (core::chanceSupport): a wrong model catches
     * a point with probability p0 <= 2 sqrt(2) t (d1 / A1 + d2 / A2), d and A the diagonal and area
     * of each image's pixel bounding box. Sampson's r = |e| / sqrt(|l1|^2 + |l2|^2) (l1, l2 the
     * epipolar lines, d_k = |e| / |l_k| the distances to them) obeys 1 / r^2 = 1 / d1^2 + 1 / d2^2,
     * so r <= t needs d1 <= sqrt(2) t or d2 <= sqrt(2) t: the point lies in a band of half-width
     * sqrt(2) t about an epipolar line, whose share of a box is at most 2 sqrt(2) t d / A (a chord
     * is at most the diagonal). The y-parallax is the distance to the epipolar line in the
     * base-aligned image, within the same band for the moderate rotations of a stereo pair. */
    int minimumSupport(double threshold, double models) const
    {
        const double p0 = std::min(1.0, threshold * bandShare_);
        return core::chanceSupport(pointCount(), sampleSize(), p0, models, sampleSize());
    }

    double squaredResidual(const Model& m, int i) const
    {
        const double r = core::residual(pair_.x1[i], pair_.x2[i], m.pose, m.A, options_.residual);
        return r * r;
    }

    /* The local optimisation and the engine's final refinement: a few Levenberg-Marquardt
     * iterations (kLocalIterations) on the inliers suffice to rank a model and regather its
     * inliers; the rigorous refinement to convergence follows on the consensus set (3.(7), the
     * RANSAC model as an approximation). Without that refinement (params.refine false), all of
     * params.maxIterations. */
    bool refine(const std::vector<int>& inliers, Model& m) const
    {
        const core::RelativePose before = m.pose;
        const int iterations = options_.refine ? std::min(options_.maxIterations, kLocalIterations)
                                               : options_.maxIterations;
        core::refineRelativeOrientation(pair_.x1.data(), pair_.x2.data(), inliers.data(),
                                        static_cast<int>(inliers.size()), options_.residual,
                                        iterations, m.pose);
        m.A = core::coplanarityMatrix(m.pose);
        return m.pose.Q != before.Q || m.pose.b != before.b;
    }

private:
    // The rays (x, y, -1) of two points equal to 1e-12 of their length: a repeated point.
    static bool sameRay(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
    {
        return (a - b).squaredNorm() <= 1e-24 * (1.0 + std::max(a.squaredNorm(), b.squaredNorm()));
    }

    // The eight points x[s[k]] on a line: the smaller eigenvalue of their scatter matrix is at most
    // 1e-12 of the larger (det <= 1e-12 trace^2: a spread across the line of 1e-6 of its length;
    // det carries a rounding error of ~1e-16 trace^2, so a tighter test would miss exact lines).
    static bool collinear(const std::vector<Eigen::Vector2d>& x, const int* s)
    {
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        for (int k = 0; k < 8; ++k)
            mean += x[s[k]];
        mean /= 8.0;
        double sxx = 0.0, syy = 0.0, sxy = 0.0;
        for (int k = 0; k < 8; ++k)
        {
            const Eigen::Vector2d d = x[s[k]] - mean;
            sxx += d.x() * d.x();
            syy += d.y() * d.y();
            sxy += d.x() * d.y();
        }
        const double trace = sxx + syy;
        return sxx * syy - sxy * sxy <= 1e-12 * trace * trace;
    }

    // d / A of the pixel bounding box of normalised points (pixels (sx x, sy y)); inf when flat.
    static double diagonalOverArea(const std::vector<Eigen::Vector2d>& x, double sx, double sy)
    {
        Eigen::Vector2d lo = x[0], hi = x[0];
        for (const Eigen::Vector2d& p : x)
        {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        const double w = sx * (hi.x() - lo.x()), h = sy * (hi.y() - lo.y());
        return w * h > 0.0 ? std::hypot(w, h) / (w * h) : std::numeric_limits<double>::infinity();
    }

    const Pair& pair_;
    core::PipelineOptions options_;
    double bandShare_;  // p0 per unit threshold
};

/* The method of section 3 on the consensus set idx (copied into `consensus`), with the RANSAC
model as one more approximation: the rank-deficient (planar) case and the choice among equally
good solutions are handled there. model becomes its best solution. @return the eigenvector rank
it came from, -2 when the RANSAC model itself stays. */
int orientOnConsensus(const Pair& pair, const std::vector<int>& idx,
                      const RelativeOrientationParams& roParams, RelativeModel& model,
                      Pair& consensus, core::PipelineResult& result)
{
    int eigenIndex = -2;
    for (int i : idx)
    {
        consensus.x1.push_back(pair.x1[i]);
        consensus.x2.push_back(pair.x2[i]);
    }
    if (core::solveRelativeOrientation(consensus.x1.data(), consensus.x2.data(), consensus.count(),
                                       relative::pipelineOptions(roParams, pair), result,
                                       &model.pose, 1) &&
        !result.solutions.empty())
    {
        model.pose = result.solutions[0].pose;
        eigenIndex = result.solutions[0].eigenIndex;
    }
    model.A = core::coplanarityMatrix(model.pose);
    return eigenIndex;
}

// The correspondences within the threshold of the model that lie in front of both cameras.
std::vector<int> inliersInFront(const RelativeEstimator& estimator, const Pair& pair,
                                const RelativeModel& model, double threshold)
{
    std::vector<int> kept;
    kept.reserve(pair.x1.size());
    const double t2 = threshold * threshold;
    for (int i = 0; i < pair.count(); ++i)
        if (estimator.squaredResidual(model, i) <= t2 &&
            core::pointsInFront(pair.x1.data(), pair.x2.data(), &i, 1, model.pose) == 1)
            kept.push_back(i);
    return kept;
}

// The orientation of the returned pose: residuals over the inliers; the linear step's statistics
// are those of the consensus set (before the cheirality filter).
RelativeOrientation ransacOrientation(const RelativeModel& model, const Pair& pair,
                                      const std::vector<int>& inliers,
                                      const core::ResidualSpec& spec, const Pair& consensus,
                                      const core::PipelineResult& result, int eigenIndex)
{
    RelativeOrientation o = relative::orientationOf(model.pose, pair, inliers.data(),
                                                    static_cast<int>(inliers.size()), spec);
    o.candidates = result.candidates;
    o.eigenvectorIndex = eigenIndex;
    o.eigenvalue = relative::eigenvalueOf(result.linear, eigenIndex, consensus, nullptr,
                                          consensus.count(), model.pose) *
                   std::pow(pair.scale, 4);
    o.rankDeficiency =
        relative::rankDeficiencyOf(result.linear, o.yParallaxRms / pair.scale, consensus.count());
    return o;
}

}  // namespace

bool findRelativeOrientation(InputArray points1, InputArray points2, InputArray cameraMatrix1,
                             InputArray distCoeffs1, InputArray cameraMatrix2,
                             InputArray distCoeffs2, OutputArray R, OutputArray t,
                             RelativeOrientation& orientation, OutputArray inliers,
                             const RansacParams& params, const RelativeOrientationParams& roParams,
                             RansacReport& report)
{
    CV_INSTRUMENT_REGION();
    const char* fn = "findRelativeOrientation";
    core::RansacOptions opt = detail::ransacOptions(params, fn);
    relative::checkParams(roParams, fn);
    // The rigorous refinement of 3.(7) runs on the consensus set after the loop (below), from the
    // RANSAC model: the engine's own final refinement would only repeat it.
    if (roParams.refine)
        opt.refine = false;
    detail::checkFloatOutput(R, "R");
    detail::checkFloatOutput(t, "t");
    detail::checkIndexOutput(inliers, "inliers");
    report = RansacReport();
    orientation = RelativeOrientation();
    const Pair pair = relative::readPixels(points1, points2, cameraMatrix1, distCoeffs1,
                                           cameraMatrix2, distCoeffs2, fn);
    relative::checkImageScale(pair, fn);
    relative::checkThreshold(roParams, pair, fn);
    core::PipelineOptions options = relative::pipelineOptions(roParams, pair);
    // The candidates of a sample: eigenvalues within eq. 12 at twice the inlier threshold,
    // unless the caller set the y-parallax threshold.
    if (!(roParams.yParallaxThreshold > 0.0))
        options.yParallaxThreshold = 2.0 * params.threshold / pair.scale;
    const RelativeEstimator estimator(pair, options);

    RelativeModel model;
    std::vector<int> idx;
    core::RansacStats stats;
    bool ok = core::ransac(estimator, opt, model, idx, stats);
    const int support = estimator.minimumSupport(opt.threshold, stats.modelsScored);
    detail::reportLoopStatistics(stats, support, report);
    Pair consensus;
    core::PipelineResult result;
    int eigenIndex = -2;  // the RANSAC model itself, unless the method finds a better solution
    if (ok)
    {
        eigenIndex = orientOnConsensus(pair, idx, roParams, model, consensus, result);
        idx = inliersInFront(estimator, pair, model, params.threshold);
        const bool zeroBase =
            core::rotationOnlyRms(pair.x1.data(), pair.x2.data(), idx.data(),
                                  static_cast<int>(idx.size())) < relative::kZeroBaseAngle;
        if (zeroBase)
            report.stopReason = RANSAC_STOP_ZERO_BASE;
        ok = static_cast<int>(idx.size()) >= support && !zeroBase;
    }
    if (!ok)
    {
        // Empty outputs; fixed-size ones (Matx33d, Vec3d), which cannot be emptied, stay as they were.
        detail::clearOutput(R);
        detail::clearOutput(t);
        detail::clearOutput(inliers);
        return false;
    }
    orientation =
        ransacOrientation(model, pair, idx, options.residual, consensus, result, eigenIndex);
    report.inlierCount = static_cast<int>(idx.size());
    report.rmsError = orientation.rmsError;
    report.success = true;
    relative::writeRt(model.pose, R, t);
    detail::writeIndices(inliers, idx);
    return true;
}

bool findRelativeOrientation(InputArray points1, InputArray points2, InputArray cameraMatrix1,
                             InputArray distCoeffs1, InputArray cameraMatrix2,
                             InputArray distCoeffs2, OutputArray R, OutputArray t,
                             RelativeOrientation& orientation, OutputArray inliers,
                             const RansacParams& params, const RelativeOrientationParams& roParams)
{
    RansacReport report;
    return findRelativeOrientation(points1, points2, cameraMatrix1, distCoeffs1, cameraMatrix2,
                                   distCoeffs2, R, t, orientation, inliers, params, roParams,
                                   report);
}

}  // namespace resection
}  // namespace cv
