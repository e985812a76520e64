// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Conventions, stated once:
//  - Pixels: OpenCV camera frame (x right, y down, z forward), undistorted through cameraMatrix and
//    distCoeffs as in cv::undistortPoints.
//  - Image coordinates (x, y): origin at the principal point, x right, y up, ray (x, y, -f), f > 0.
//  - Theodolite directions (alpha, beta), radians: alpha counter-clockwise from the instrument's x
//    axis towards its y axis (tan alpha = y / x, eq. 2.28), beta the vertical angle above the
//    instrument's horizon; ray (cos beta cos alpha, cos beta sin alpha, sin beta). A clockwise
//    horizontal-circle reading r is alpha = -r.
//  - Object coordinates: any right-handed Cartesian system; X = sum Lambda_i X_i, sum Lambda_i = 1.
//  - Station frames must be right-handed (all three above are); no orientation is ever estimated.
#ifndef OPENCV_RESECTION_TWIN_P4P_HPP
#define OPENCV_RESECTION_TWIN_P4P_HPP

#include <opencv2/core.hpp>

namespace cv {
namespace resection {

//! @addtogroup resection_intersection
//! @{

/** @brief How the twin P4P finds the length ratios (s_l, s_r) of an unknown point (Box 2.4).

All three are exact on noise-free data. They differ in conditioning; see doc/twin_p4p.md.
*/
enum TwinP4PMethod
{
    /** Default. A virtual basis: the largest triangle of the known points plus the apex
    V1 + sqrt|n| n/|n|, n = (V2 - V1) x (V3 - V1), built alike in object space and both station
    frames; (s_l, s_r) by least squares on the gap between the two rays mapped to object space by
    eq. 1.5, X the midpoint. Works for coplanar known points; close to the accuracy of
    triangulation with resected poses. */
    TWIN_P4P_VIRTUAL_BASIS = 0,
    /** The known tetrahedron; all four equations Lambda_i(l) = Lambda_i(r) (eqs. 2.12, 2.15 and
    their analogues for Delta_3, Delta_4; three are independent) by least squares in the object
    metric: the gap sum (Lambda_i(l) - Lambda_i(r)) X_i is minimised and X is its midpoint (Lambda
    averaged over both images). Needs non-coplanar known points; loses accuracy as they flatten. */
    TWIN_P4P_LEAST_SQUARES = 1,
    /** The paper's form: Delta_1(l) = Delta_1(r) and Delta_2(l) = Delta_2(r) only (Box 2.4 with
    the focal lengths restored), Lambda from the left image (eqs. 2.24-2.27). Singular when the edge
    P3 P4 lies in the epipolar plane of the point; needs non-coplanar known points. */
    TWIN_P4P_PAPER = 2
};

/** @brief Step one of the twin P4P: the distances from a perspective centre to the four known points.

The first (Grunert) step of the space resection only, by the Zeng-Wang P3P kernel of
cv::resection::solveP3P: no orientation and no station coordinates are returned.
With @p refine (default) Grunert runs on each of the four triples of known points, every solution
is completed by the fourth point's cosine-law equations and refined by Gauss-Newton on all six
cosine-law equations (weighted to angle units), and the smallest residual wins. At 0.5 px this lowers
the median distance error 1.5x (close range; 1.25x aerial), its 99th percentile 2.3x, and the views
with a distance off by more than 5 % from 12 to 3 in 2000. Without it: Box 3.1 step one literally,
the resection of points 1-3 with the fourth point's ray picking the solution, then the distances
from the resected centre (eq. 2.8).

@param knownPoints the four known points: 4x3 1-channel, 1x4/4x1 3-channel, std::vector<Point3d>
or std::vector<Point3f>; CV_32F or CV_64F.
@param imagePoints their pixel coordinates: 4x2 1-channel, 1x4/4x1 2-channel, std::vector<Point2d>
or std::vector<Point2f>.
@param cameraMatrix 3x3 camera matrix.
@param distCoeffs distortion coefficients (4, 5, 8, 12 or 14) or empty.
@param refine see above.
@return the distances D_1..D_4 (object units).

Throws cv::Exception for a wrong count, type or layout, NaN/Inf, coincident or collinear known
points, and when no real solution exists.
*/
CV_EXPORTS_W Vec4d knownPointDistances(InputArray knownPoints, InputArray imagePoints,
                                       InputArray cameraMatrix, InputArray distCoeffs,
                                       bool refine = true);

/** @brief Twin P4P (Grafarend & Shan 1997): 3D points from a stereo pair and four known points,
without orientation parameters.

For each image: the distances to the four known points (step one, cv::resection::knownPointDistances);
then for every unknown point its length ratios s_l, s_r from the image volume elements (Boxes
2.3-2.4, corrected), its Moebius barycentric coordinates Lambda_1..Lambda_4 as determinant ratios
(eqs. 2.24-2.27) and X = sum Lambda_i X_i (eq. 1.5). No rotation, no perspective centre.

@param knownPoints the four known points (not coplanar for TWIN_P4P_PAPER and
TWIN_P4P_LEAST_SQUARES; any non-collinear four for TWIN_P4P_VIRTUAL_BASIS): 4x3 1-channel,
1x4/4x1 3-channel, std::vector<Point3d/3f>; CV_32F or CV_64F.
@param knownPixelsLeft pixel coordinates of the known points in the left image: 4x2 1-channel,
1x4/4x1 2-channel, std::vector<Point2d/2f>.
@param knownPixelsRight the same in the right image.
@param pixelsLeft pixel coordinates of the N unknown points in the left image (same layouts; N >= 0).
@param pixelsRight the same in the right image (the same N, the same order).
@param cameraMatrixLeft 3x3 camera matrix of the left image.
@param distCoeffsLeft its distortion coefficients or empty.
@param cameraMatrixRight 3x3 camera matrix of the right image.
@param distCoeffsRight its distortion coefficients or empty.
@param points3d output: Nx3 CV_64F (or the caller's fixed type: Nx3 CV_32F, std::vector<Point3d>,
std::vector<Point3f>).
@param method a cv::resection::TwinP4PMethod.
@param quality optional output, Nx1 CV_64F in [0, 1]: the reciprocal condition number of the
column-scaled linear system in (s_l, s_r) (tan of half the angle between its two columns; for the
default method the half intersection angle) times the shape figure of the basis tetrahedron (1 for
a regular one, 0 for a flat one). 0 flags a singular system or a point behind a station (s <= 0);
small values flag weak points (e.g. TWIN_P4P_PAPER near its singular configuration). A point with
quality 0 still has its least-squares position in points3d (no substitute value is ever written).
@param residuals optional output, Nx1 CV_64F: the distance (object units) between the points of
the two rays mapped to object space, sum Lambda_i(l) X_i and sum Lambda_i(r) X_i.
@param refineDistances passed to knownPointDistances as @p refine.

Throws cv::Exception for: a number of known points other than four, mismatched sizes, wrong types
or layouts, NaN/Inf, coincident or collinear known points, coplanar known points with
TWIN_P4P_PAPER or TWIN_P4P_LEAST_SQUARES ("Delta = 0"), an unknown method, distances that
cannot be determined, and an unknown point whose system has no finite solution (its two rays
parallel in object space; the message names its index). The output never contains NaN.
*/
CV_EXPORTS_W void intersectTwinP4P(InputArray knownPoints, InputArray knownPixelsLeft,
                                   InputArray knownPixelsRight, InputArray pixelsLeft,
                                   InputArray pixelsRight, InputArray cameraMatrixLeft,
                                   InputArray distCoeffsLeft, InputArray cameraMatrixRight,
                                   InputArray distCoeffsRight, OutputArray points3d,
                                   int method = TWIN_P4P_VIRTUAL_BASIS,
                                   OutputArray quality = noArray(),
                                   OutputArray residuals = noArray(), bool refineDistances = true);

/** @brief Twin P4P in the photogrammetric form of the paper: image coordinates and principal distances.

The paper's Box 3.1 literally: image coordinates (x, y) with the rays (x, y, -f_l), (x, y, -f_r)
and, optionally, the distances to the known points from a resection done elsewhere.

@param knownPoints the four known points (layouts as in intersectTwinP4P).
@param knownImageLeft image coordinates of the known points in the left image (4 points).
@param knownImageRight the same in the right image.
@param imageLeft image coordinates of the N unknown points in the left image.
@param imageRight the same in the right image.
@param principalDistanceLeft f_l > 0, in the unit of the left image coordinates.
@param principalDistanceRight f_r > 0, in the unit of the right image coordinates.
@param points3d output, as in intersectTwinP4P.
@param method a cv::resection::TwinP4PMethod.
@param quality optional output, as in intersectTwinP4P.
@param residuals optional output, as in intersectTwinP4P.
@param distancesLeft optional: the distances from the left perspective centre to the four known
points (4 elements, CV_32F/CV_64F, positive); empty: computed by step one.
@param distancesRight the same for the right perspective centre.
@param refineDistances when a distance set is computed: see knownPointDistances.
*/
CV_EXPORTS_W void intersectBarycentric(
    InputArray knownPoints, InputArray knownImageLeft, InputArray knownImageRight,
    InputArray imageLeft, InputArray imageRight, double principalDistanceLeft,
    double principalDistanceRight, OutputArray points3d, int method = TWIN_P4P_VIRTUAL_BASIS,
    OutputArray quality = noArray(), OutputArray residuals = noArray(),
    InputArray distancesLeft = noArray(), InputArray distancesRight = noArray(),
    bool refineDistances = true);

/** @brief Twin P4P from theodolite directions (Box 2.6): horizontal and vertical directions from
two stations instead of image coordinates.

The directions become unit rays (cos beta cos alpha, cos beta sin alpha, sin beta) in each
instrument's frame, which need not be levelled or oriented (any rotation per station). Unlike the
paper's pseudo image coordinates x = -f cot(beta) cos(alpha), y = -f cot(beta) sin(alpha) (eq. 2.30),
which need one sign of beta per station and fail at beta = 0, the unit rays work for directions
above, below and across the horizon.

@param knownPoints the four known points (layouts as in intersectTwinP4P).
@param knownDirectionsLeft (alpha, beta) in radians of the known points from the left station:
4x2 1-channel, 1x4/4x1 2-channel, std::vector<Point2d/2f>.
@param knownDirectionsRight the same from the right station.
@param directionsLeft (alpha, beta) of the N unknown points from the left station.
@param directionsRight the same from the right station.
@param points3d output, as in intersectTwinP4P.
@param method a cv::resection::TwinP4PMethod.
@param quality optional output, as in intersectTwinP4P.
@param residuals optional output, as in intersectTwinP4P.
@param refineDistances see knownPointDistances.
*/
CV_EXPORTS_W void intersectTwinP4PTheodolite(
    InputArray knownPoints, InputArray knownDirectionsLeft, InputArray knownDirectionsRight,
    InputArray directionsLeft, InputArray directionsRight, OutputArray points3d,
    int method = TWIN_P4P_VIRTUAL_BASIS, OutputArray quality = noArray(),
    OutputArray residuals = noArray(), bool refineDistances = true);

/** @brief Moebius barycentric coordinates of points with respect to a tetrahedron (eqs. 1.6-1.12).

Lambda_i = Delta_i / Delta, Delta_i the 4x4 determinant of the homogeneous vertices with the point
in column i (six times the signed volume of the tetrahedron with vertex i replaced by the point),
so that X = sum Lambda_i X_i and sum Lambda_i = 1 (eqs. 1.3-1.5).

@param points N points (Nx3 1-channel, 1xN/Nx1 3-channel, std::vector<Point3d/3f>; N >= 0).
@param tetrahedron its four vertices X_1..X_4 (same layouts, exactly 4).
@param lambdas output Nx4 CV_64F, row k = (Lambda_1, .., Lambda_4) of point k.

Throws cv::Exception for a flat tetrahedron (coplanar vertices: Delta = 0), a vertex count other
than four, wrong layouts or types, NaN/Inf.
*/
CV_EXPORTS_W void barycentricCoordinates(InputArray points, InputArray tetrahedron,
                                         OutputArray lambdas);

//! @}

}  // namespace resection
}  // namespace cv

#endif
