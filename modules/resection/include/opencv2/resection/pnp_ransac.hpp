// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Robust pose (solvePnPRansac) on the RANSAC parameters of ransac.hpp. Conventions, stated once:
//  - rvec/tvec: x_cam = R(rvec) X + tvec, OpenCV camera frame (x right, y down, z forward).
//  - Residuals and thresholds are reprojection errors in pixels (of the undistorted image).
#ifndef OPENCV_RESECTION_PNP_RANSAC_HPP
#define OPENCV_RESECTION_PNP_RANSAC_HPP

#include "opencv2/resection/ransac.hpp"

namespace cv {
namespace resection {

//! @addtogroup resection_robust
//! @{

/** @brief Robust pose from many 3D-2D correspondences: Zeng-Wang P3P in a Fischler-Bolles RANSAC
(samples of three, MSAC scoring with SPRT early rejection, local optimisation, final refinement),
with cv::solvePnPRansac's interface.

With params.refine the final refinement minimises the Cauchy loss c^2 log(1 + e^2 / c^2) of the
reprojection errors e of the inliers, c = 2 threshold, re-selecting the inliers (the points
within the threshold) from the refined pose until they settle (at most 3 rounds): the returned
pose minimises that loss over the returned inliers.

@param objectPoints N >= 4 object points: Nx3 1-channel, 1xN/Nx1 3-channel,
std::vector<Point3f>/<Point3d>; CV_32F or CV_64F.
@param imagePoints the N corresponding pixels: Nx2 1-channel, 1xN/Nx1 2-channel,
std::vector<Point2f>/<Point2d>.
@param cameraMatrix 3x3 intrinsic matrix.
@param distCoeffs distortion coefficients (4, 5, 8, 12 or 14) or empty.
@param rvec output rotation vector (3x1, CV_64F unless fixed by the caller).
@param tvec output translation vector (3x1).
@param inliers output indices of the inliers of the returned (final, refined) pose: an Mx1
CV_32S array or std::vector<int>, ascending, like cv::solvePnPRansac.
@param params RANSAC parameters.
@return true when a pose was found whose support chance does not explain: at least 4 inliers, and
more than a wrong model would catch (a Poisson bound from the share of the image points' bounding
box that the threshold disc covers, and the number of models scored, at 1 %). Otherwise false,
with empty rvec, tvec and inliers (fixed-size outputs, which cannot be emptied, are left as
they were).

Throws cv::Exception for fewer than 4 points, mismatched sizes, NaN/Inf, threshold <= 0 or
confidence outside (0, 1), maxIterations <= 0.
*/
CV_EXPORTS_W bool solvePnPRansac(InputArray objectPoints, InputArray imagePoints,
                                 InputArray cameraMatrix, InputArray distCoeffs, OutputArray rvec,
                                 OutputArray tvec, OutputArray inliers = noArray(),
                                 const RansacParams& params = RansacParams());

/** @overload
@param objectPoints see above.
@param imagePoints see above.
@param cameraMatrix see above.
@param distCoeffs see above.
@param rvec see above.
@param tvec see above.
@param inliers see above.
@param params see above.
@param report output: iterations, models scored, inliers and RMS error of the run, why the loop
stopped (RansacStopReason) and the minimum support a pose needed.
*/
CV_EXPORTS_W bool solvePnPRansac(InputArray objectPoints, InputArray imagePoints,
                                 InputArray cameraMatrix, InputArray distCoeffs, OutputArray rvec,
                                 OutputArray tvec, OutputArray inliers, const RansacParams& params,
                                 CV_OUT RansacReport& report);

//! @}

}  // namespace resection
}  // namespace cv

#endif
