// This file is part of the resection module (OpenCV-contrib style).
#include "ransac_params.hpp"

#include <cmath>
#include <cstdint>

#include "precomp.hpp"

namespace cv {
namespace resection {
namespace detail {

core::RansacOptions ransacOptions(const RansacParams& p, const char* fn)
{
    if (!(p.threshold > 0.0) || !std::isfinite(p.threshold))
        CV_Error(Error::StsBadArg, format("%s: params.threshold must be positive (pixels)", fn));
    if (!(p.confidence > 0.0 && p.confidence < 1.0))
        CV_Error(Error::StsBadArg, format("%s: params.confidence must lie in (0, 1)", fn));
    if (p.maxIterations <= 0)
        CV_Error(Error::StsBadArg, format("%s: params.maxIterations must be positive", fn));
    if (p.score != RANSAC_SCORE_MSAC && p.score != RANSAC_SCORE_INLIER_COUNT)
        CV_Error(Error::StsBadArg, format("%s: params.score must be a RansacScore", fn));
    core::RansacOptions opt;
    opt.threshold = p.threshold;
    opt.confidence = p.confidence;
    opt.maxIterations = p.maxIterations;
    opt.seed = static_cast<std::uint64_t>(p.seed);
    opt.msac = p.score == RANSAC_SCORE_MSAC;
    opt.localOptimization = p.localOptimization;
    opt.refine = p.refine;
    return opt;
}

void reportLoopStatistics(const core::RansacStats& stats, RansacReport& report)
{
    report.iterations = stats.iterations;
    report.degenerateSamples = stats.degenerateSamples;
    report.modelsScored = stats.modelsScored;
    report.localOptimizations = stats.localOptimizations;
}

}  // namespace detail
}  // namespace resection
}  // namespace cv
