// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The cv:: glue shared by relative_orientation.cpp and relative_orientation_ransac.cpp: the read
// correspondences, the checks of the parameters and the photogrammetric result of a pose.
#ifndef OPENCV_RESECTION_RELATIVE_ORIENTATION_GLUE_HPP
#define OPENCV_RESECTION_RELATIVE_ORIENTATION_GLUE_HPP

#include <Eigen/Core>

#include <vector>

#include "opencv2/resection/relative_orientation.hpp"
#include "relative_orientation_core.hpp"

namespace cv {
namespace resection {
namespace relative {

// A pure rotation explains every pair of rays to this RMS angle (radians): no base to determine.
constexpr double kZeroBaseAngle = 1e-7;

//! The correspondences in normalised photogrammetric coordinates (x/c, y/c; y up) and the units.
struct Pair
{
    std::vector<Eigen::Vector2d> x1, x2;
    double scale = 1.0;  //!< image units per normalised unit (mean focal length, or c)
    double sx1 = 1, sy1 = 1, sx2 = 1, sy2 = 1;  //!< per-axis scales of the Sampson residual
    int count() const { return static_cast<int>(x1.size()); }
};

//! Pixels and camera matrices (undistorted, y flipped up); throws for bad input.
Pair readPixels(InputArray points1, InputArray points2, InputArray cameraMatrix1,
                InputArray distCoeffs1, InputArray cameraMatrix2, InputArray distCoeffs2,
                const char* fn);

//! Throws for parameters out of their documented ranges.
void checkParams(const RelativeOrientationParams& p, const char* fn);
//! Throws for an image unit where eigenvalues in image units^4 overflow or underflow.
void checkImageScale(const Pair& pair, const char* fn);
//! Throws for a y-parallax threshold beyond the principal distance.
void checkThreshold(const RelativeOrientationParams& p, const Pair& pair, const char* fn);

//! The kernel options of the parameters, in the normalised units of the pair.
core::PipelineOptions pipelineOptions(const RelativeOrientationParams& p, const Pair& pair);

//! The photogrammetric result of a pose; statistics over idx[0..count) (all when idx is null).
RelativeOrientation orientationOf(const core::RelativePose& pose, const Pair& pair, const int* idx,
                                  int count, const core::ResidualSpec& spec);

/** The value eq. 12 compared with the threshold for the candidate vector a solution or
 *  approximation came from (LinearSolution::lambda, a Rayleigh quotient); for those of the span
 *  search (-1) or given (-2), the Rayleigh quotient of their own coplanarity vector. Normalised
 *  units. */
double eigenvalueOf(const core::LinearSolution& lin, int eigenIndex, const Pair& pair,
                    const int* idx, int count, const core::RelativePose& pose);

//! rankDeficiency: candidate vectors within eq. 12 at twice the solution's y-parallax, minus one.
int rankDeficiencyOf(const core::LinearSolution& lin, double yParallaxNormalised, int count);

//! OpenCV's R, t (x2 = R x1 + t) of a pose.
void writeRt(const core::RelativePose& pose, OutputArray R, OutputArray t);

}  // namespace relative
}  // namespace resection
}  // namespace cv

#endif
