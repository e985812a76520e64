// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Files of the block orientation (doc/block_io.md has every key, unit and convention):
//  - the block file (input): cv::FileStorage YAML or JSON (chosen by the file name, as
//    cv::FileStorage does; a `.xml` name is refused: XML is not read back), keys `camera` or
//    `cameras`, `images`, `observations`, optional
//    `control_points` and `options`; observations in pixels, origin at the top-left corner of the
//    image (the outer corner of its top-left pixel, so that pixel's centre is (0.5, 0.5)), x right,
//    y down, as block.hpp states;
//  - the result file (output of orientBlock): `images`, `points`, `report`, readable names;
//  - the COLMAP text model (cameras.txt, images.txt, points3D.txt) of the oriented photographs.
// Every function throws cv::Exception (StsBadArg, StsParseError, StsError) naming the file, the key
// and the offending value. File names: `.yml`, `.yaml` (or any other name) YAML, `.json` JSON, both
// also with `.gz`; a name to which cv::FileStorage would write XML (`.xml`, `.xml.gz`, in any case)
// is refused by the readers and the writers with StsBadArg ("filename: '<name>': .xml is not
// supported: use .yml, .yaml or .json"), and the readers refuse a file of XML content. The writers
// of cv::FileStorage files refuse a string that begins and ends with the same quote character
// (" or '): cv::FileStorage writes it unescaped, as one already quoted, and does not read it back
// as written (doc/block_io.md); quotes and backslashes inside a name are escaped and read back.
// Numbers (observations, control points, options) are finite and at most 1e150 in magnitude (the
// supported range of opencv2/resection.hpp).
#ifndef OPENCV_RESECTION_BLOCK_IO_HPP
#define OPENCV_RESECTION_BLOCK_IO_HPP

#include <opencv2/core.hpp>

#include <vector>

#include "opencv2/resection/block.hpp"

namespace cv {
namespace resection {

//! @addtogroup resection_block
//! @{

/** @brief Reads a block file (cv::FileStorage YAML/JSON, schema of doc/block_io.md).

@param filename the block file, YAML or JSON (cv::FileStorage recognises them by their content); a
`.xml` / `.xml.gz` name (any case) or a file of XML content is refused (StsBadArg).
@param observations N x 4 CV_64F rows (image index, point id, x, y), pixels, in file order; image
indices checked in [0, number of images), point ids integers, every value finite and at most 1e150
in magnitude, no image and point twice.
@param cameras one BlockCamera when the file has one camera for all photographs (`camera`, or a
`cameras` sequence of one), else one per photograph (index = image index); each one checked as
writeBlock() checks its cameras (principal distance in [1e-150, 1e150], ...).
@param controlPoints M x 4 CV_64F rows (id, X, Y, Z), or empty when the file has none.
@param imageNames the names of the photographs (index = image index).
@param options BlockOptions() overridden by the keys of the file's `options` map (unknown keys are
rejected: a misspelt option is an error, not a silent default); the real-valued options finite and
at most 1e150 in magnitude (the check of writeBlock()).
*/
CV_EXPORTS_W void readBlock(const String& filename, CV_OUT Mat& observations,
                            CV_OUT std::vector<BlockCamera>& cameras, CV_OUT Mat& controlPoints,
                            CV_OUT std::vector<String>& imageNames, CV_OUT BlockOptions& options);

/** @brief Writes a block file that readBlock() reads back unchanged (every option is written).

@param filename `.json` writes JSON, anything else YAML (cv::FileStorage's rule); a `.xml` /
`.xml.gz` name (any case), to which cv::FileStorage would write XML, is refused (StsBadArg).
@param observations N x 4 (or N x 1 4-channel) rows (image index, point id, x, y), CV_32F/CV_64F,
checked as readBlock() checks them (values finite, at most 1e150 in magnitude, ...).
@param cameras one for all photographs, or one per photograph (identical ones are written once);
each checked as readBlock() checks a camera of the file, naming the camera and the field
(`cameras[k].principalDistance`): imageSize positive, pixelSize (0, 0) (a principal distance in
pixels) or both positive and at most 1e150, principalDistance in [1e-150, 1e150], principalPoint
(-1, -1) (the image centre) or within 1e9 pixels.
@param controlPoints M x 4 rows (id, X, Y, Z), or empty; values as for observations.
@param imageNames one name per photograph; the number of photographs. Non-empty, distinct, and not
beginning and ending with the same quote character (" or '), which cv::FileStorage would not read
back: StsBadArg naming the index and the name (`imageNames[3]`).
@param options written in full as the `options` map; a NaN, infinite or beyond-1e150
maxConvergenceDeg, minIntersectionAngleDeg or inlierThreshold is refused as readBlock() refuses it
(StsBadArg naming the field, e.g. `options.inlierThreshold`, and the value).
*/
CV_EXPORTS_W void writeBlock(const String& filename, InputArray observations,
                             const std::vector<BlockCamera>& cameras, InputArray controlPoints,
                             const std::vector<String>& imageNames,
                             const BlockOptions& options = BlockOptions());

/** @brief Writes the result of orientBlock() (schema of doc/block_io.md).

`images`: one map per photograph (name, oriented, R world -> camera, centre, angles_deg,
angle_order by name, route by name, partner, rms_px, observations, inliers, reason); `points`: an
opencv-matrix of rows (id, X, Y, Z, rays); `report`: every BlockReport field (datum by name).

@param filename `.json` writes JSON, anything else YAML; a `.xml` / `.xml.gz` name is refused
(StsBadArg), as by writeBlock().
@param imageNames one name per photograph, or empty (then "image_<index>"); a name that begins
and ends with the same quote character (" or ') is refused, as by writeBlock().
@param images the output of orientBlock(); a NaN or infinite R, centre, angles or rmsError is
refused (StsBadArg naming the image, e.g. `images[1].R`, its name and the value), and so is a
reason that begins and ends with the same quote character.
@param pointIds, points, rays the outputs of orientBlock() (N ids, N x 3 coordinates, N rays);
N may be 0 (`points: []` in the file).
@param report the output of orientBlock(); a NaN or infinite value is refused (`report.imageRms`).
*/
CV_EXPORTS_W void writeBlockResult(const String& filename, const std::vector<String>& imageNames,
                                   const std::vector<BlockImage>& images, InputArray pointIds,
                                   InputArray points, InputArray rays, const BlockReport& report);

/** @brief Reads a file of writeBlockResult() back (the inverse: every value as written, to the
last bit, but the angles, which are stored in degrees and come back within about 1e-15 rad).

@param filename the result file (a `.xml` / `.xml.gz` name, or XML content, is refused).
@param imageNames, images, pointIds (CV_32S), points (N x 3 CV_64F), rays (CV_32S), report as
written; a file without points gives empty pointIds, points and rays.
*/
CV_EXPORTS_W void readBlockResult(const String& filename, CV_OUT std::vector<String>& imageNames,
                                  CV_OUT std::vector<BlockImage>& images, OutputArray pointIds,
                                  OutputArray points, OutputArray rays, CV_OUT BlockReport& report);

/** @brief Writes the oriented photographs and the placed points as a COLMAP text model.

`directory` (created if missing) receives cameras.txt, images.txt and points3D.txt (COLMAP's
"Output Format": quaternion and translation world -> camera in OpenCV camera axes, t = -R C).
- cameras.txt: one camera per distinct BlockCamera, CAMERA_ID from 1; SIMPLE_PINHOLE when the focal
  lengths in pixels along x and y are equal, else PINHOLE; principal point
  BlockCamera::principalPoint, or the image centre (width / 2, height / 2) when it is (-1, -1); no
  distortion (the approximations have none).
- images.txt: the oriented photographs only, IMAGE_ID = image index + 1, NAME = imageNames[index]
  (must not contain white space); POINTS2D: every observation of the photograph in file order,
  X Y as given (the block's origin, the top-left image corner, is COLMAP's: no shift), POINT3D_ID
  -1 for a point not placed, behind the camera or with a reprojection error above inlierThreshold.
- points3D.txt: the placed points seen by at least one oriented photograph within the threshold;
  POINT3D_ID = point id + k (k = 0 when every id is >= 1, else 1 - the smallest id); colour 128;
  ERROR = RMS reprojection error over its track, pixels (the approximations' camera).

@param directory output directory.
@param observations the orientBlock() input (N x 4 rows image index, point id, x, y), checked as
by writeBlock() (values finite and at most 1e150 in magnitude, ...).
@param cameras the orientBlock() input (one for all or one per photograph), checked as by
writeBlock().
@param imageNames one name per photograph, or empty (then "image_<index>"); another number of
names is refused (StsBadArg).
@param images, pointIds, points the outputs of orientBlock(): pointIds and points of the same
count N (N may be 0: no pointIds and no points, no point placed); another count is refused.
@param inlierThreshold pixels; observations farther from their reprojection are not in the tracks;
<= 0: every observation of a placed point in front of an oriented photograph is.
*/
CV_EXPORTS_W void writeColmapModel(const String& directory, InputArray observations,
                                   const std::vector<BlockCamera>& cameras,
                                   const std::vector<String>& imageNames,
                                   const std::vector<BlockImage>& images, InputArray pointIds,
                                   InputArray points, double inlierThreshold = 0);

//! @}

}  // namespace resection
}  // namespace cv

#endif  // OPENCV_RESECTION_BLOCK_IO_HPP
