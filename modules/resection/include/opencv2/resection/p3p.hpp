// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Conventions, stated once:
//  - rvec/tvec: x_cam = R(rvec) X + tvec, OpenCV camera frame (x right, y down, z forward).
//  - ExteriorOrientation: Xc = R (X - station), photogrammetric camera frame; an image point
//    (x, y) with principal distance f > 0 is the ray (x, y, -f), x right, y up.
//  - Conversion between the two: R_cv = diag(1,-1,-1) R, t_cv = -R_cv station, u = x, v = -y.
#ifndef OPENCV_RESECTION_P3P_HPP
#define OPENCV_RESECTION_P3P_HPP

#include <opencv2/core.hpp>

#include <vector>

namespace cv {
namespace resection {

//! @addtogroup resection_p3p
//! @{

/** @brief Exterior orientation of one photograph, in the terms of Zeng & Wang (1992).

A point X of the object (ground) system maps to the photogrammetric camera frame by
`Xc = R (X - station)`; it is seen at the image point (x, y) = (-f Xc_x / Xc_z, -f Xc_y / Xc_z)
with Xc_z < 0 (eq. 1). `R` is the Pope matrix of eq. 38 built from `pope` = (d, a, b, c),
d^2 + a^2 + b^2 + c^2 = 1 (eq. 39), canonicalised with d >= 0.
*/
struct CV_EXPORTS_W_SIMPLE ExteriorOrientation
{
    CV_WRAP ExteriorOrientation();

    //! Exposure station (Xs, Ys, Zs) in object coordinates.
    CV_PROP_RW Vec3d station;
    //! Rotation object -> camera frame, Xc = R (X - station); equals popeToRotationMatrix(pope).
    CV_PROP_RW Matx33d R;
    //! Pope parameters (d, a, b, c) of R (eq. 38), unit norm, d >= 0.
    CV_PROP_RW Vec4d pope;
    //! Root n = R3 / R1 of the quartic (eq. 21) this solution comes from (distances to points 3 and 1).
    CV_PROP_RW double n;
    /** Fourth-point check: distance between the measured and the predicted image point of the
    fourth control point, in the units of the image coordinates; -1 when no fourth point was given;
    +infinity when the fourth point lies behind the camera for this solution. */
    CV_PROP_RW double fourthPointError;
    /** Conditioning of the solution, scale-free in [0, 1]: |det J| / (|J_1| |J_2| |J_3|) for the
    Jacobian J of eqs. 12-14 with respect to the distances (R1, R2, R3) at this solution, J_i its
    rows. 1 for a well-conditioned resection; 0 on the danger cylinder (the station on the cylinder
    through the three control points, normal to their plane), where two solutions merge; near it
    the figure falls in proportion to the relative distance from the cylinder, and the errors of
    the solution grow as its inverse. Approximate solutions sit at such a merger: ~0. -1 when the
    orientation does not come from a resection (exteriorOrientationFromRvecTvec). */
    CV_PROP_RW double conditioning;
    /** True for an approximate solution (only returned when P3PParams::approximate asks for
    them): image noise made a pair of roots of eq. 21 complex, and this pose fits the three rays
    from distances near the pair: the least-squares solution of eqs. 12-14, or the distances of
    eqs. 28-30 at the pair itself (see doc/p3p.md); its rayError says how well. */
    CV_PROP_RW bool approximate;
    /** Approximate solutions: the largest angle (radians) between a measured ray of points 1-3 and
    the ray of this pose to the control point. Exact solutions: 0 (they reproduce the rays to
    rounding). */
    CV_PROP_RW double rayError;
};

/** @brief Options of spaceResection() and solveP3P() beyond the exact solutions.

With image noise, two solutions near a double root of eq. 21 (a station near the danger cylinder)
can turn into a complex pair that the exact solver drops. With @ref approximate set, each such pair
gives up to two approximate solutions (the least-squares distances of eqs. 12-14, and the distances
of eqs. 28-30 at the pair, each with the best pose of the three points), returned after the exact
ones and flagged ExteriorOrientation::approximate; at most four solutions in all.
*/
struct CV_EXPORTS_W_SIMPLE P3PParams
{
    CV_WRAP P3PParams();

    //! Also return approximate solutions (default false: exact solutions only).
    CV_PROP_RW bool approximate;
    /** Largest accepted ExteriorOrientation::rayError of an approximate solution, radians, in
    (0, pi/2]; default 0.004 (3.2 px at f = 800 px: about three times the misfit of a 1-px
    noise). Noise-free data can have a complex pair near the real axis too; a smaller value
    returns fewer such near-fits. */
    CV_PROP_RW double maxRayError;
};

/** @brief Closed-form space resection of Zeng & Wang (1992) in the photogrammetric form.

Solves eqs. 8-14 for the distances from the exposure station to the three control points through
the quartic in n = R3/R1 (eq. 21). The station follows from the distances by aligning the triad of
the control points with that of the rays (the solution of the sphere equations 32-37, on the side
the rays are seen from, without the mixed-product test), and the rotation is the Pope matrix of
the Pope-Hinsken rotation axis (eqs. 46-55). With a fourth point, the solutions are checked
against it and sorted by its image error, best first (the paper's fourth-point selection).

@param objectPoints 3 or 4 control points in object coordinates: Nx3 1-channel, 1xN/Nx1 3-channel,
or std::vector<Point3d> / std::vector<Point3f>; CV_32F or CV_64F.
@param imageCoordinates the corresponding image coordinates (x, y), origin at the principal point,
x right, y up, in the unit of @p principalDistance: Nx2 1-channel, 1xN/Nx1 2-channel, or
std::vector<Point2d> / std::vector<Point2f>.
@param principalDistance f > 0 (same unit as the image coordinates).
@param solutions output: every real solution with all three control points in front of the
camera (0 to 4), without duplicates; with a fourth point sorted by ExteriorOrientation::fourthPointError.
@return the number of solutions.

Throws cv::Exception (StsBadArg / StsBadSize / StsUnsupportedFormat) for wrong counts or types,
mismatched sizes, NaN/Inf, f <= 0, coincident or collinear control points or image points.
*/
CV_EXPORTS_W int spaceResection(InputArray objectPoints, InputArray imageCoordinates,
                                double principalDistance,
                                CV_OUT std::vector<ExteriorOrientation>& solutions);

/** @brief spaceResection() with options: the approximate solutions of noisy data on request.

@param objectPoints as in spaceResection().
@param imageCoordinates as in spaceResection().
@param principalDistance as in spaceResection().
@param params P3PParams; with P3PParams::approximate the approximate solutions follow the exact
ones (with a fourth point all are sorted by its error together).
@param solutions output: the solutions, each with its ExteriorOrientation::conditioning and
ExteriorOrientation::approximate flag.
@return the number of solutions (0 to 4).

Throws as spaceResection(), and StsOutOfRange for P3PParams::maxRayError outside (0, pi/2].
*/
CV_EXPORTS_W int spaceResection(InputArray objectPoints, InputArray imageCoordinates,
                                double principalDistance, const P3PParams& params,
                                CV_OUT std::vector<ExteriorOrientation>& solutions);

/** @brief Perspective-three-point pose by the Zeng-Wang closed form, with cv::solveP3P's interface.

@param objectPoints 3 or 4 object points: Nx3 1-channel, 1xN/Nx1 3-channel,
std::vector<Point3f> or std::vector<Point3d>; CV_32F or CV_64F.
@param imagePoints the corresponding pixel coordinates: Nx2 1-channel, 1xN/Nx1 2-channel,
std::vector<Point2f> or std::vector<Point2d>.
@param cameraMatrix 3x3 camera intrinsic matrix (fx, fy > 0).
@param distCoeffs distortion coefficients (4, 5, 8, 12 or 14 elements) or empty for none; the image
points are undistorted through them as in cv::undistortPoints.
@param rvecs output rotation vectors (see cv::Rodrigues), one per solution: they bring object points
into the OpenCV camera frame together with @p tvecs. CV_64F unless the caller fixed the depth.
@param tvecs output translation vectors, one per solution.
@return the number of solutions (0 to 4).

With 3 points every real solution with the points in front of the camera is returned (no
duplicates). With 4 points the solutions of points 1-3 are sorted by the reprojection error of the
fourth point, best first (Zeng & Wang's fourth-point check); none is dropped.
*/
CV_EXPORTS_W int solveP3P(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
                          InputArray distCoeffs, OutputArrayOfArrays rvecs,
                          OutputArrayOfArrays tvecs);

/** @brief solveP3P() with options and the quality of every solution.

@param objectPoints as in solveP3P().
@param imagePoints as in solveP3P().
@param cameraMatrix as in solveP3P().
@param distCoeffs as in solveP3P().
@param params P3PParams; with P3PParams::approximate the approximate solutions of noisy data are
returned too (after the exact ones; with 4 points all are sorted by the fourth point's error).
@param rvecs output rotation vectors, one per solution.
@param tvecs output translation vectors, one per solution.
@param conditioning output Nx1 CV_64F: ExteriorOrientation::conditioning of each solution (0 on
the danger cylinder, up to 1), e.g. for a RANSAC to rank or skip ill-conditioned samples.
@param approximate output Nx1 CV_8U: 1 for an approximate solution, 0 for an exact one.
@return the number of solutions (0 to 4).

Throws as solveP3P(), and StsOutOfRange for P3PParams::maxRayError outside (0, pi/2].
*/
CV_EXPORTS_W int solveP3P(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
                          InputArray distCoeffs, const P3PParams& params, OutputArrayOfArrays rvecs,
                          OutputArrayOfArrays tvecs, OutputArray conditioning,
                          OutputArray approximate);

/** @brief Pope rotation matrix of eq. 38 from the parameters (d, a, b, c).
@param pope (d, a, b, c); need not be normalised (it is normalised first), must not be zero.
@return R with Xc = R (X - station); R (a, b, c)^T = (a, b, c)^T (eq. 40).
*/
CV_EXPORTS_W Matx33d popeToRotationMatrix(const Vec4d& pope);

/** @brief Pope parameters (d, a, b, c) of a rotation matrix (inverse of eq. 38), d >= 0.
@param R a rotation matrix (orthonormal, det +1 to within 1e-6; it is not re-orthogonalised).
@return the unit Pope parameters (d, a, b, c) with popeToRotationMatrix(result) = R.
*/
CV_EXPORTS_W Vec4d rotationMatrixToPope(const Matx33d& R);

/** @brief OpenCV pose (rvec, tvec) of a photogrammetric exterior orientation.

Uses R_cv = diag(1,-1,-1) R and t_cv = -R_cv station; pixel coordinates then follow with the camera
matrix [[f, 0, 0], [0, f, 0], [0, 0, 1]] as u = x, v = -y. Accurate up to and including 180 degrees.
@param eo the exterior orientation.
@param rvec output 3x1 CV_64F rotation vector.
@param tvec output 3x1 CV_64F translation vector.
*/
CV_EXPORTS_W void exteriorOrientationToRvecTvec(const ExteriorOrientation& eo, OutputArray rvec,
                                                OutputArray tvec);

/** @brief Photogrammetric exterior orientation of an OpenCV pose (inverse of exteriorOrientationToRvecTvec).
@param rvec 3x1 or 1x3 rotation vector, CV_32F or CV_64F.
@param tvec 3x1 or 1x3 translation vector, CV_32F or CV_64F.
@return the exterior orientation with n = 0 and fourthPointError = -1.
*/
CV_EXPORTS_W ExteriorOrientation exteriorOrientationFromRvecTvec(InputArray rvec, InputArray tvec);

/** @brief Critical conic of two resection solutions in photogrammetric image coordinates (eqs. 58-62).

An image point (x, y) whose rays under the two solutions are coplanar with the base
B = station2 - station1 (eq. 60) satisfies (x, y, 1) C (x, y, 1)^T = 0: a fourth control point seen
there may not tell the two solutions apart (eq. 62).
@param first one solution.
@param second another solution of the same resection.
@param principalDistance f > 0, in the unit of the image coordinates.
@return C, symmetric 3x3, homogeneous in (x, y, 1), scaled to unit Frobenius norm (sign arbitrary).
*/
CV_EXPORTS_W Matx33d criticalConic(const ExteriorOrientation& first,
                                   const ExteriorOrientation& second, double principalDistance);

/** @brief Angle (radians, >= 0) between the ray of an image point and the critical cone (eq. 61).

The critical surface of eq. 61 is the cone of camera-frame rays v with det[B; R1^T v; R2^T v] = 0.
The result is the angular distance from the ray (x, y, -f) to that cone: near 0 the point lies on
the critical curve (eq. 62), and a fourth control point seen there cannot disambiguate the two
solutions if it also lies at the forward intersection of its two rays.
@param first one solution.
@param second another solution of the same resection.
@param imagePoint the image coordinates (x, y) of the fourth point.
@param principalDistance f > 0.
@return the angle in radians, in [0, pi/2]; independent of the unit of the image coordinates.
*/
CV_EXPORTS_W double criticalCurveAngle(const ExteriorOrientation& first,
                                       const ExteriorOrientation& second, const Point2d& imagePoint,
                                       double principalDistance);

/** @brief Critical conic of two OpenCV poses in pixel coordinates (the OpenCV form of criticalConic).
@param rvec1 rotation vector of the first solution.
@param tvec1 translation vector of the first solution.
@param rvec2 rotation vector of the second solution.
@param tvec2 translation vector of the second solution.
@param cameraMatrix 3x3 intrinsic matrix.
@return C, symmetric 3x3, homogeneous in pixel coordinates (u, v, 1), unit Frobenius norm.
*/
CV_EXPORTS_W Matx33d criticalConicPixels(InputArray rvec1, InputArray tvec1, InputArray rvec2,
                                         InputArray tvec2, InputArray cameraMatrix);

/** @brief Angle (radians) between the ray of a pixel and the critical cone of two OpenCV poses.
@param rvec1 rotation vector of the first solution.
@param tvec1 translation vector of the first solution.
@param rvec2 rotation vector of the second solution.
@param tvec2 translation vector of the second solution.
@param cameraMatrix 3x3 intrinsic matrix.
@param distCoeffs distortion coefficients or empty; the pixel is undistorted first.
@param imagePoint pixel coordinates (u, v) of the fourth point.
@return the angle in radians between the undistorted ray of the pixel and the critical cone.
*/
CV_EXPORTS_W double criticalCurveAnglePixels(InputArray rvec1, InputArray tvec1, InputArray rvec2,
                                             InputArray tvec2, InputArray cameraMatrix,
                                             InputArray distCoeffs, const Point2d& imagePoint);

//! @}

}  // namespace resection
}  // namespace cv

#endif
