// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Reading and checking the InputArray arguments and writing the OutputArray results of the public
// functions. The supported range, stated once: every coordinate, camera-matrix entry and principal
// distance is finite with magnitude at most kMaxMagnitude (1e150), focal lengths and principal
// distances at least kMinFocal (1e-150), and normalised image coordinates (ray slopes x/z, y/z) at
// most kMaxSlope (1e8, a ray 1e-8 rad from the image plane). Beyond these the products the
// solvers form (squares, fourth powers of slopes) would overflow or underflow: such input is
// rejected as a scale problem, naming the argument and the value. Within them every function is
// scale-invariant where its geometry is (object points are centred and scaled internally).
#ifndef OPENCV_RESECTION_ARRAY_IO_HPP
#define OPENCV_RESECTION_ARRAY_IO_HPP

#include <opencv2/core.hpp>

#include <vector>

namespace cv {
namespace resection {
namespace detail {

constexpr double kMaxMagnitude = 1e150;  //!< largest accepted |coordinate|, |K entry|, f
constexpr double kMinFocal = 1e-150;     //!< smallest accepted focal length / principal distance
constexpr double kMaxSlope = 1e8;        //!< largest accepted |x/z|, |y/z| of a normalised ray
constexpr double kMaxAspect = 1e6;       //!< largest accepted fy / fx and fx / fy

//! Throws StsBadArg unless kMinFocal <= f <= kMaxMagnitude (finite), naming `name`, the value and
//! `what` it is ("the focal lengths", "the principal distance").
void checkFocal(double f, const char* name, const char* what = "the principal distance");

/** Reads up to maxCount points of `dims` (2 or 3) coordinates from any layout cv:: functions accept
 *  (Nxdims 1-channel, 1xN / Nx1 dims-channel, std::vector<Point2f/2d/3f/3d>), CV_32F or CV_64F,
 *  continuous or not, into out[dims * i + k]. Throws on a bad layout, type, count above maxCount,
 *  or a NaN/Inf coordinate. @return the number of points. */
int readPoints(InputArray points, int dims, double* out, int maxCount, const char* name);

//! The range check of readPoints() on coordinates already read (e.g. after a conversion).
void checkCoordinates(const double* v, int count, int dims, const char* name);

//! readPoints() for any number of points: the coordinates as one array (dims per point).
std::vector<double> readPointList(InputArray points, int dims, const char* name);

//! 3x3 CV_32F/CV_64F camera matrix, finite, fx, fy in [kMinFocal, kMaxMagnitude], fy / fx within
//! [1 / kMaxAspect, kMaxAspect], other entries at most kMaxMagnitude, last row (0, 0, 1). `name` is used in the messages.
Matx33d readCameraMatrix(InputArray cameraMatrix, const char* name = "cameraMatrix");

//! True when distCoeffs is non-empty and has a non-zero coefficient; throws on a bad size or NaN.
bool readDistortion(InputArray distCoeffs, const char* name = "distCoeffs");

/** Pixel coordinates (u, v) -> undistorted normalised camera coordinates (x, y) (z = 1), through
 *  K^-1 directly or through cv::undistortPoints when distorted. In place on xy (2 * count).
 *  Throws (scale problem, naming `points`, `camera` and fx) when a slope exceeds kMaxSlope, or when
 *  distinct pixels all map to rays within 1e-12 rad of each other (fx too large for the pixels). */
void normalisePixels(double* xy, int count, const Matx33d& K, InputArray distCoeffs, bool distorted,
                     const char* points = "imagePoints", const char* camera = "cameraMatrix");

/** Photogrammetric image coordinates (x, y) with principal distance f -> slopes (x / f, y / f), in
 *  place, with the checks of normalisePixels (naming `points` and `fname`). */
void normaliseImageCoordinates(double* xy, int count, double f, const char* points,
                               const char* fname);

//! A 3-vector (3x1, 1x3, 1x1 3-channel; CV_32F/CV_64F), finite.
Vec3d readVector3(InputArray v, const char* name);

//! Unit Pope parameters (d, a, b, c) of any finite non-zero 4-vector, at any magnitude; throws
//! StsBadArg naming `name` and the values otherwise.
Vec4d readPope(const Vec4d& pope, const char* name);

//! Throws StsBadArg when two of the `count` (3 or 4) points coincide, or the first three are
//! collinear.
void checkControlPoints(const Vec3d* X, int count, const char* what);

//! Throws StsBadArg when two of the `count` points Y, given in their frame (pointFrame(): centred,
//! unit scale), lie within 1e-12 of each other: "<what>: two <kind> coincide (points i and j)".
void checkDistinctPoints(const Vec3d* Y, int count, const char* what, const char* kind);

//! Centre (centroid) and scale (largest |X - centre|, > 0 unless all coincide) of points; the
//! solvers work on (X - centre) / scale, so that any magnitude up to kMaxMagnitude behaves alike.
void pointFrame(const double* X, int count, Vec3d& centre, double& scale);

//! Throws StsBadArg when two of the `count` (3 or 4) rays coincide, or the first three are coplanar
//! (image points collinear).
void checkRayTriple(const Vec3d* u, int count, const char* what);

/** Writes a rows x cols result (row-major doubles) to an output in the caller's layout, converted
 *  to the caller's fixed depth (CV_32F / CV_64F; any other fixed depth is rejected by name) or to
 *  CV_64F. A fixed-size output (Matx, Vec) must have exactly that shape, or the transposed one for
 *  a vector; a pre-allocated output of that size and type is written in place (ROIs included). With
 *  `packChannels`, the default layout is rows x 1 with cols channels (cv::solveP3P's tvecs); a
 *  caller's fixed channel count equal to cols (std::vector<Point3d>) is always honoured. */
void writeMatrix(OutputArray out, const double* data, int rows, int cols, const char* name,
                 bool packChannels = false);

//! Writes one 3x1 vector per element of v to an OutputArrayOfArrays (std::vector<Mat>, or a
//! single Nx1 3-channel / Nx3 1-channel array); depth CV_64F unless the caller fixed it.
void writeVectors(OutputArrayOfArrays out, const Vec3d* v, int count, const char* name = "output");

//! Writes a 3x1 vector to an OutputArray (a 1x3 fixed-size output is accepted too).
void writeVector(OutputArray out, const Vec3d& v, const char* name = "output");

//! Writes indices as an Mx1 CV_32S array (1xM for a std::vector<int>), if out is needed; a caller's
//! fixed type other than CV_32S is rejected by name.
void writeIndices(OutputArray out, const std::vector<int>& indices, const char* name = "inliers");

//! Empties an output that is needed (the "no result" of a robust estimator); a fixed-size output
//! (Matx, Vec), which cannot be emptied, is left as it was.
void clearOutput(OutputArray out);

//! Throws unless a needed output can hold a CV_32F/CV_64F result (checked before any work, so that
//! a wrong output type is reported before the computation, not after it).
void checkFloatOutput(OutputArray out, const char* name);

//! The same for an index output: a needed output with a fixed type must be CV_32S.
void checkIndexOutput(OutputArray out, const char* name);

//! The same for a flag output (writeFlags()): a needed output with a fixed type must be CV_8U.
void checkFlagOutput(OutputArray out, const char* name);

//! Writes flags (0 / 1) as an Nx1 CV_8U array if out is needed; an empty output for none.
void writeFlags(OutputArray out, const std::vector<uchar>& flags);

}  // namespace detail
}  // namespace resection
}  // namespace cv

#endif
