// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
#include "ransac.hpp"

#include <cmath>
#include <cstdint>

#include "precomp.hpp"

namespace cv {
namespace resection {

RansacParams::RansacParams()
    : threshold(2.0),
      confidence(0.999),
      maxIterations(10000),
      seed(0),
      score(RANSAC_SCORE_MSAC),
      localOptimization(true),
      refine(true),
      fourthPointCheck(true)
{
}

RansacReport::RansacReport()
    : iterations(0),
      degenerateSamples(0),
      modelsScored(0),
      localOptimizations(0),
      inlierCount(0),
      rmsError(0.0),
      success(false),
      stopReason(RANSAC_STOP_NONE),
      minimumSupport(0)
{
}

namespace detail {

namespace {
constexpr double kMinThreshold = 1e-9;  //!< pixels (see RansacParams::threshold)
}  // namespace

core::RansacOptions ransacOptions(const RansacParams& p, const char* fn)
{
    if (!(p.threshold > 0.0) || !std::isfinite(p.threshold))
        CV_Error(Error::StsBadArg,
                 format("%s: params.threshold = %g must be positive and finite (pixels)", fn,
                        p.threshold));
    // Residuals of double-precision pixels carry rounding errors far above this: no point could be
    // an inlier, and the loop would run to its support bound for nothing.
    if (p.threshold < kMinThreshold)
        CV_Error(Error::StsBadArg,
                 format("%s: params.threshold = %g is below %g pixels, under the rounding of the "
                        "residuals: no correspondence could be an inlier",
                        fn, p.threshold, kMinThreshold));
    if (!(p.confidence > 0.0 && p.confidence < 1.0))
        CV_Error(Error::StsBadArg,
                 format("%s: params.confidence = %g must lie in (0, 1)", fn, p.confidence));
    if (p.maxIterations <= 0)
        CV_Error(Error::StsBadArg,
                 format("%s: params.maxIterations = %d must be positive", fn, p.maxIterations));
    if (p.score != RANSAC_SCORE_MSAC && p.score != RANSAC_SCORE_INLIER_COUNT)
        CV_Error(Error::StsBadArg,
                 format("%s: params.score = %d must be a RansacScore (RANSAC_SCORE_MSAC = 0 or "
                        "RANSAC_SCORE_INLIER_COUNT = 1)",
                        fn, p.score));
    core::RansacOptions opt;
    opt.threshold = p.threshold;
    opt.confidence = p.confidence;
    opt.maxIterations = p.maxIterations;
    opt.seed = static_cast<std::uint64_t>(p.seed);  // two's complement: -1 -> 2^64 - 1
    opt.msac = p.score == RANSAC_SCORE_MSAC;
    opt.localOptimization = p.localOptimization;
    opt.refine = p.refine;
    return opt;
}

int stopReasonCode(core::StopReason reason)
{
    switch (reason)
    {
    case core::StopReason::None: return RANSAC_STOP_NONE;
    case core::StopReason::Confidence: return RANSAC_STOP_CONFIDENCE;
    case core::StopReason::MaxIterations: return RANSAC_STOP_MAX_ITERATIONS;
    case core::StopReason::AllSamples: return RANSAC_STOP_ALL_SAMPLES;
    case core::StopReason::Degenerate: return RANSAC_STOP_DEGENERATE;
    case core::StopReason::NoSupport: return RANSAC_STOP_NO_SUPPORT;
    case core::StopReason::SupportUnreachable: return RANSAC_STOP_SUPPORT_UNREACHABLE;
    }
    return RANSAC_STOP_NONE;
}

void reportLoopStatistics(const core::RansacStats& stats, int minimumSupport, RansacReport& report)
{
    report.iterations = stats.iterations;
    report.degenerateSamples = stats.degenerateSamples;
    report.modelsScored = stats.modelsScored;
    report.localOptimizations = stats.localOptimizations;
    report.stopReason = stopReasonCode(stats.stopReason);
    report.minimumSupport = minimumSupport;
}

}  // namespace detail
}  // namespace resection
}  // namespace cv
