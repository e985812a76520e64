// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// cv:: entry points of the absolute orientation (absolute_orientation_core.cpp): argument checks
// and conversions, the report, and the similarity estimator in the generic RANSAC engine.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "absolute_orientation_core.hpp"
#include "array_io.hpp"
#include "opencv2/resection/absolute_orientation.hpp"
#include "precomp.hpp"
#include "ransac.hpp"
#include "ransac_engine.hpp"

namespace cv {
namespace resection {

SimilarityReport::SimilarityReport() : rmsError(0.0), reflection(false), reflectionRmsError(0.0) {}

namespace {

struct PointPairs
{
    std::vector<Eigen::Vector3d> model, object;
    int count() const { return static_cast<int>(model.size()); }
};

std::vector<Eigen::Vector3d> toVectors(const std::vector<double>& xyz)
{
    std::vector<Eigen::Vector3d> v(xyz.size() / 3);
    for (size_t i = 0; i < v.size(); ++i)
        v[i] = Eigen::Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    return v;
}

PointPairs readPairs(InputArray modelPoints, InputArray objectPoints, const char* fn)
{
    PointPairs p;
    p.model = toVectors(detail::readPointList(modelPoints, 3, "modelPoints"));
    p.object = toVectors(detail::readPointList(objectPoints, 3, "objectPoints"));
    if (p.model.size() != p.object.size())
        CV_Error(Error::StsBadSize, format("%s: objectPoints has %d points but modelPoints has %d",
                                           fn, static_cast<int>(p.object.size()), p.count()));
    if (p.count() < 3)
        CV_Error(Error::StsBadSize,
                 format("%s: at least 3 point pairs are needed, %d were given", fn, p.count()));
    return p;
}

// N weights: finite, >= 0, not all zero; empty: none (all 1).
std::vector<double> readWeights(InputArray weights, int n, const char* fn)
{
    std::vector<double> w;
    if (weights.empty())
        return w;
    Mat m = weights.getMat();
    if (m.depth() != CV_32F && m.depth() != CV_64F)
        CV_Error(Error::StsUnsupportedFormat, format("%s: weights has type %s: CV_32F or CV_64F is "
                                                     "needed",
                                                     fn, typeToString(m.type()).c_str()));
    const int count = m.checkVector(1);
    if (count < 0)
        CV_Error(Error::StsBadSize,
                 format("%s: weights is %dx%d with %d channel(s): it must be 1xN/Nx1 1-channel or "
                        "a std::vector<double>",
                        fn, m.rows, m.cols, m.channels()));
    if (count != n)
        CV_Error(Error::StsBadSize,
                 format("%s: weights has %d values but modelPoints has %d points", fn, count, n));
    Mat w64;
    m.reshape(1, count).convertTo(w64, CV_64F);
    w.assign(w64.ptr<double>(), w64.ptr<double>() + count);
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
    {
        if (!std::isfinite(w[i]) || w[i] < 0.0 || w[i] > detail::kMaxMagnitude)
            CV_Error(Error::StsBadArg,
                     format("%s: weights[%d] = %g: a weight must be finite, >= 0 and at most %g",
                            fn, i, w[i], detail::kMaxMagnitude));
        sum += w[i];
    }
    if (!(sum > 0.0))
        CV_Error(Error::StsBadArg, format("%s: weights are all zero: no point is used", fn));
    // The fit does not change with a common factor: weights below 0.5 are scaled up by a power of
    // two (exact: the weighted sums scale exactly, the result is the same to the bit), so that tiny
    // (e.g. denormal) weights do not underflow in those sums.
    int exponent = 0;
    std::frexp(*std::max_element(w.begin(), w.end()), &exponent);
    if (exponent < 0)
        for (double& x : w)
            x = std::ldexp(x, -exponent);
    return w;
}

core::ScaleMethod scaleMethodOf(int scaleMethod, const char* fn)
{
    switch (scaleMethod)
    {
    case SIMILARITY_SCALE_LEAST_SQUARES: return core::ScaleMethod::LeastSquares;
    case SIMILARITY_SCALE_RMS_RATIO: return core::ScaleMethod::RmsRatio;
    case SIMILARITY_SCALE_FIXED: return core::ScaleMethod::Fixed;
    default: break;
    }
    CV_Error(Error::StsBadArg,
             format("%s: scaleMethod = %d must be a SimilarityScale (0, 1 or 2)", fn, scaleMethod));
}

void writeSimilarity(const core::Similarity& s, Matx33d& R, Vec3d& t, double& scale)
{
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            R(r, c) = s.R(r, c);
    t = Vec3d(s.t.x(), s.t.y(), s.t.z());
    scale = s.scale;
}

void writeFailure(Matx33d& R, Vec3d& t, double& scale, SimilarityReport& report)
{
    R = Matx33d::eye();
    t = Vec3d(0, 0, 0);
    scale = 0.0;
    report = SimilarityReport();
}

// The report of a fit: its RMS and reflection, the residual of every point (in the given frame),
// and the RMS of the best improper fit of the same points.
void fillReport(const core::Similarity& s, const core::SimilarityDiagnostics& d,
                const PointPairs& p, SimilarityReport& report)
{
    report.rmsError = s.rms;
    report.reflection = s.reflection;
    report.reflectionRmsError = d.reflectedRms;
    report.residuals.resize(p.model.size());
    for (size_t i = 0; i < p.model.size(); ++i)
        report.residuals[i] =  // stableNorm: no underflow of the squares for sets of 1e-300
            (p.object[i] - (s.scale * (s.R * p.model[i]) + s.t)).stableNorm();
}

}  // namespace

namespace {

// estimateSimilarity3D; the report (with its residual and reflected-fit passes) only if asked.
bool fitSimilarity(InputArray modelPoints, InputArray objectPoints, Matx33d& R, Vec3d& t,
                   double& scale, InputArray weights, int scaleMethod, SimilarityReport* report)
{
    const char* fn = "estimateSimilarity3D";
    const core::ScaleMethod method = scaleMethodOf(scaleMethod, fn);
    const PointPairs p = readPairs(modelPoints, objectPoints, fn);
    const std::vector<double> w = readWeights(weights, p.count(), fn);
    core::Similarity s;
    core::SimilarityDiagnostics d;
    if (!core::similarityFit(p.model.data(), p.object.data(), w.empty() ? nullptr : w.data(),
                             nullptr, p.count(), s, method, report ? &d : nullptr))
    {
        SimilarityReport unused;
        writeFailure(R, t, scale, report ? *report : unused);
        return false;
    }
    writeSimilarity(s, R, t, scale);
    if (report)
        fillReport(s, d, p, *report);
    return true;
}

}  // namespace

bool estimateSimilarity3D(InputArray modelPoints, InputArray objectPoints, Matx33d& R, Vec3d& t,
                          double& scale, InputArray weights, int scaleMethod,
                          SimilarityReport& report)
{
    CV_INSTRUMENT_REGION();
    return fitSimilarity(modelPoints, objectPoints, R, t, scale, weights, scaleMethod, &report);
}

bool estimateSimilarity3D(InputArray modelPoints, InputArray objectPoints, Matx33d& R, Vec3d& t,
                          double& scale, InputArray weights, int scaleMethod)
{
    CV_INSTRUMENT_REGION();
    return fitSimilarity(modelPoints, objectPoints, R, t, scale, weights, scaleMethod, nullptr);
}

bool estimateSimilarity3DRansac(InputArray modelPoints, InputArray objectPoints, Matx33d& R,
                                Vec3d& t, double& scale, OutputArray inliers,
                                const RansacParams& params, int scaleMethod,
                                SimilarityReport& report, RansacReport& ransacReport)
{
    CV_INSTRUMENT_REGION();
    const char* fn = "estimateSimilarity3DRansac";
    const core::RansacOptions opt = detail::ransacOptions(params, fn);
    const core::ScaleMethod method = scaleMethodOf(scaleMethod, fn);
    detail::checkIndexOutput(inliers, "inliers");
    ransacReport = RansacReport();
    const PointPairs p = readPairs(modelPoints, objectPoints, fn);
    // The loop and local optimisation fit by least squares; the final fit by scaleMethod below.
    const core::SimilarityEstimator estimator(p.model.data(), p.object.data(), nullptr, p.count());
    core::Similarity model;
    std::vector<int> idx;
    core::RansacStats stats;
    const bool found = core::ransac(estimator, opt, model, idx, stats);
    const int support = estimator.minimumSupport(opt.threshold, stats.modelsScored);
    detail::reportLoopStatistics(stats, support, ransacReport);
    // Collinear or coincident sets (every sample degenerate) are RANSAC_STOP_DEGENERATE as
    // documented, also when maxIterations ended the loop before the engine's run-length rule.
    if (!found && stats.iterations > 0 && stats.degenerateSamples == stats.iterations)
        ransacReport.stopReason = RANSAC_STOP_DEGENERATE;
    bool ok = found && static_cast<int>(idx.size()) >= support;
    core::Similarity centred = model;
    core::SimilarityDiagnostics d;
    // The fit of the requested scale rule to the final inliers: with refine, and whenever the rule
    // is not the least squares of the loop's models (a loop model would not obey it: scale 1 of
    // SIMILARITY_SCALE_FIXED).
    const bool finalFit = opt.refine || method != core::ScaleMethod::LeastSquares;
    if (ok && finalFit)
        ok = core::similarityFit(estimator.centredModel().data(), estimator.centredObject().data(),
                                 nullptr, idx.data(), static_cast<int>(idx.size()), centred, method,
                                 &d);
    if (ok)  // the inliers of the similarity returned
    {
        core::collectInliers(estimator, centred, opt.threshold * opt.threshold, idx);
        ok = static_cast<int>(idx.size()) >= std::max(3, support);
    }
    if (!ok)
    {
        writeFailure(R, t, scale, report);
        detail::clearOutput(inliers);
        return false;
    }
    const core::Similarity s = estimator.toOriginal(centred);
    writeSimilarity(s, R, t, scale);
    fillReport(s, d, p, report);
    double sum = 0.0;
    for (int i : idx)
        sum += estimator.squaredResidual(centred, i);
    report.rmsError = std::sqrt(sum / static_cast<double>(idx.size()));
    if (!finalFit)  // the loop's model: no final fit, no reflection diagnosis
        report.reflection = false;
    ransacReport.inlierCount = static_cast<int>(idx.size());
    ransacReport.rmsError = report.rmsError;
    ransacReport.success = true;
    detail::writeIndices(inliers, idx);
    return true;
}

bool estimateSimilarity3DRansac(InputArray modelPoints, InputArray objectPoints, Matx33d& R,
                                Vec3d& t, double& scale, OutputArray inliers,
                                const RansacParams& params, int scaleMethod)
{
    SimilarityReport report;
    RansacReport ransacReport;
    return estimateSimilarity3DRansac(modelPoints, objectPoints, R, t, scale, inliers, params,
                                      scaleMethod, report, ransacReport);
}

}  // namespace resection
}  // namespace cv
