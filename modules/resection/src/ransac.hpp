// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The public RANSAC parameters and report (opencv2/resection/ransac.hpp) at the boundary of the
// generic engine (ransac_engine.hpp): one validation and one conversion for every robust front end.
#ifndef OPENCV_RESECTION_RANSAC_PARAMS_HPP
#define OPENCV_RESECTION_RANSAC_PARAMS_HPP

#include "opencv2/resection/ransac.hpp"
#include "ransac_engine.hpp"

namespace cv {
namespace resection {
namespace detail {

//! The engine's options of params; throws StsBadArg (prefixed by fn, naming the field and its
//! value) for a threshold that is not positive and finite, a confidence outside (0, 1),
//! maxIterations <= 0 or an unknown score.
core::RansacOptions ransacOptions(const RansacParams& params, const char* fn);

//! The RansacStopReason of an engine stop reason.
int stopReasonCode(core::StopReason reason);

//! Copies the loop's counters and stop reason into report (iterations, degenerate samples, models
//! scored, local optimisations, stopReason) and the front end's minimum support of a success; the
//! other fields are the caller's.
void reportLoopStatistics(const core::RansacStats& stats, int minimumSupport, RansacReport& report);

}  // namespace detail
}  // namespace resection
}  // namespace cv

#endif
