// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Files of the bundle adjustment (doc/block_io.md, "The bundle result file" and "COLMAP model of
// an adjusted block"): the result of adjustBundle() as a cv::FileStorage report (YAML or JSON),
// with every camera also in OpenCV's form (camera_matrix, dist_coeffs), and the adjusted block as a
// COLMAP text model with OPENCV / FULL_OPENCV cameras. Conventions of bundle.hpp; every function
// throws cv::Exception naming the argument and the offending value.
#ifndef OPENCV_RESECTION_BUNDLE_IO_HPP
#define OPENCV_RESECTION_BUNDLE_IO_HPP

#include <opencv2/core.hpp>

#include <vector>

#include "opencv2/resection/bundle.hpp"

namespace cv {
namespace resection {

//! @addtogroup resection_bundle
//! @{

/** @brief Writes the result of adjustBundle() (schema of doc/block_io.md, "The bundle result
file").

`cameras`: per camera its image size, pixel size, c, x0, y0, K1 .. B2 (image units of bundle.hpp),
their standard deviations (`sigma`), and OpenCV's form (`camera_matrix` 3x3, `dist_coeffs` 1x5,
`opencv_fit_rms_px` of interiorToOpenCV()); `images`: per photograph name, adjusted, camera, R
(world -> camera, OpenCV), centre, angles_deg, angle_order by name, their standard deviations,
rms_px, observations, outliers; `points`: an opencv-matrix of rows (id, X, Y, Z, sX, sY, sZ, rays,
rms_px);
`report`: every BundleReport field (sigma0_px, rms_px, iterations, seconds, datum by name, ...).

@param filename `.json` writes JSON, anything else YAML (cv::FileStorage's rule); a `.xml` /
`.xml.gz` name (any case), to which cv::FileStorage would write XML, is refused with StsBadArg
("filename: '<name>': .xml is not supported: use .yml, .yaml or .json"), as by the writers of
block_io.hpp.
@param imageNames one name per photograph, or empty (then "image_<index>"); a name that begins
and ends with the same quote character (" or '), which cv::FileStorage writes unescaped and does
not read back as written, is refused (StsBadArg naming the index and the name), as by writeBlock().
@param calibrated, images, pointIds, points, pointSigmas, report the outputs of adjustBundle();
a NaN or infinite value of an image (R, centre, angles, their sigmas, rmsError) or of the report
(sigma0, rmsError, initialRmsError, controlRms, seconds, pointRms, cameraSigmas) is refused
(StsBadArg naming the field, e.g. `report.sigma0`, and the value): the file holds finite numbers.
*/
CV_EXPORTS_W void writeBundleResult(const String& filename, const std::vector<String>& imageNames,
                                    const std::vector<InteriorOrientation>& calibrated,
                                    const std::vector<BundleImage>& images, InputArray pointIds,
                                    InputArray points, InputArray pointSigmas,
                                    const BundleReport& report);

/** @brief Writes an adjusted block as a COLMAP text model (cameras.txt, images.txt, points3D.txt).

As writeColmapModel() (block_io.hpp) for the images and points, with the adjusted orientations and
points; each calibrated camera is written in OpenCV's form of interiorToOpenCV(): model OPENCV
(fx, fy, cx, cy, k1, k2, p1, p2), or FULL_OPENCV (k3 and k4 = k5 = k6 = 0) when k3 is not zero.
COLMAP's models have no skew: the shear B2 is left out of the camera (the reprojection
errors show its effect). ERROR of points3D.txt is the RMS reprojection error over the track with the
written camera model, pixels.

@param directory output directory (created if missing).
@param observations the adjustBundle() input (N x 4 rows image index, point id, x, y), checked as
by writeColmapModel() (values finite and at most 1e150 in magnitude, ...).
@param calibrated, images, pointIds, points the outputs of adjustBundle().
@param imageNames one name per photograph, or empty (then "image_<index>"); no white space; another
number of names is refused (StsBadArg).
@param inlierThreshold pixels; observations farther from their reprojection are not in the tracks;
<= 0: every observation of an adjusted point in front of an adjusted photograph is.
*/
CV_EXPORTS_W void writeBundleColmap(const String& directory, InputArray observations,
                                    const std::vector<InteriorOrientation>& calibrated,
                                    const std::vector<String>& imageNames,
                                    const std::vector<BundleImage>& images, InputArray pointIds,
                                    InputArray points, double inlierThreshold = 0);

//! @}

}  // namespace resection
}  // namespace cv

#endif  // OPENCV_RESECTION_BUNDLE_IO_HPP
