// This file is part of the resection module (OpenCV-contrib style).
// The public RANSAC parameters and report (opencv2/resection/robust.hpp) at the boundary of the
// generic engine (ransac.hpp): one validation and one conversion for every robust front end.
#ifndef OPENCV_RESECTION_RANSAC_PARAMS_HPP
#define OPENCV_RESECTION_RANSAC_PARAMS_HPP

#include "opencv2/resection/robust.hpp"
#include "ransac.hpp"

namespace cv {
namespace resection {
namespace detail {

//! The engine's options of params; throws StsBadArg (prefixed by fn) for a threshold that is not
//! positive and finite, a confidence outside (0, 1), maxIterations <= 0 or an unknown score.
core::RansacOptions ransacOptions(const RansacParams& params, const char* fn);

//! Copies the loop's counters into report (iterations, degenerate samples, models scored, local
//! optimisations); the other fields are the caller's.
void reportLoopStatistics(const core::RansacStats& stats, RansacReport& report);

}  // namespace detail
}  // namespace resection
}  // namespace cv

#endif
