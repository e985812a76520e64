// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Nonlinear least-squares refinement of a camera pose on reprojection errors (Levenberg-Marquardt
// on the six pose parameters). Pure Eigen kernel, no allocation.
#ifndef OPENCV_RESECTION_POSE_REFINEMENT_HPP
#define OPENCV_RESECTION_POSE_REFINEMENT_HPP

#include <Eigen/Core>

namespace cv {
namespace resection {
namespace core {

//! A camera pose x_cam = R X + t (OpenCV frame).
struct CameraPose
{
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
};

/** Minimises sum_i rho(|A (proj(R X_i + t) - x_i)|^2) over the pose, for the points i in indices
 *  (all count points when indices is null): rho(s) = s (least squares) for cauchyScale = 0, else
 *  the Cauchy loss rho(s) = c^2 log(1 + s / c^2), c = cauchyScale pixels (Levenberg-Marquardt on
 *  its iteratively reweighted normal equations). x_i are normalised image coordinates (x/z, y/z);
 *  A = [fx s; 0 fy], the upper-left of the camera matrix, turns their differences into pixels.
 *  Points behind the camera make a step fail. Rotation updates are R <- exp([w]x) R.
 *  @return true when the cost decreased (pose updated), false when it was left unchanged. */
bool refinePose(const Eigen::Vector3d* objectPoints, const Eigen::Vector2d* imagePoints,
                const int* indices, int count, const Eigen::Matrix2d& pixelScale, CameraPose& pose,
                int maxIterations = 10, double cauchyScale = 0.0);

}  // namespace core
}  // namespace resection
}  // namespace cv

#endif
