// This file is part of the resection module (OpenCV-contrib style).
// Reading and checking the InputArray arguments shared by the public functions.
#ifndef OPENCV_RESECTION_INPUT_ARRAYS_HPP
#define OPENCV_RESECTION_INPUT_ARRAYS_HPP

#include <opencv2/core.hpp>

#include <vector>

namespace cv {
namespace resection {
namespace detail {

/** Reads up to maxCount points of `dims` (2 or 3) coordinates from any layout cv:: functions accept
 *  (Nxdims 1-channel, 1xN / Nx1 dims-channel, std::vector<Point2f/2d/3f/3d>), CV_32F or CV_64F,
 *  continuous or not, into out[dims * i + k]. Throws on a bad layout, type, count above maxCount,
 *  or a NaN/Inf coordinate. @return the number of points. */
int readPoints(InputArray points, int dims, double* out, int maxCount, const char* name);

//! readPoints() for any number of points: the coordinates as one array (dims per point).
std::vector<double> readPointList(InputArray points, int dims, const char* name);

//! 3x3 CV_32F/CV_64F camera matrix, finite, fx > 0, fy > 0, last row (0, 0, 1).
Matx33d readCameraMatrix(InputArray cameraMatrix);

//! True when distCoeffs is non-empty and has a non-zero coefficient; throws on a bad size or NaN.
bool readDistortion(InputArray distCoeffs);

/** Pixel coordinates (u, v) -> undistorted normalised camera coordinates (x, y) (z = 1), through
 *  K^-1 directly or through cv::undistortPoints when distorted. In place on xy (2 * count). */
void normalisePixels(double* xy, int count, const Matx33d& K, InputArray distCoeffs,
                     bool distorted);

//! A 3-vector (3x1, 1x3, 1x1 3-channel; CV_32F/CV_64F), finite.
Vec3d readVector3(InputArray v, const char* name);

//! Throws StsBadArg when two of the three points coincide or the three are collinear.
void checkControlTriangle(const Vec3d* X, const char* what);

//! Throws StsBadArg when two rays coincide or the three rays are coplanar (image points collinear).
void checkRayTriple(const Vec3d* u, const char* what);

//! Writes one 3x1 vector per element of v to an OutputArrayOfArrays (std::vector<Mat>, or a
//! single Nx1 3-channel array); depth CV_64F unless the caller fixed it.
void writeVectors(OutputArrayOfArrays out, const Vec3d* v, int count);

//! Writes a 3x1 vector to an OutputArray; depth CV_64F unless the caller fixed it.
void writeVector(OutputArray out, const Vec3d& v);

//! Writes indices as an Mx1 CV_32S array (1xM for a std::vector<int>), if out is needed.
void writeIndices(OutputArray out, const std::vector<int>& indices);

//! Empties an output that is needed (the "no result" of a robust estimator); a fixed-size output
//! (Matx, Vec), which cannot be emptied, is left as it was.
void clearOutput(OutputArray out);

}  // namespace detail
}  // namespace resection
}  // namespace cv

#endif
