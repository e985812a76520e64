// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Conventions, stated once:
//  - R, t (OpenCV): x2 = R x1 + t between the OpenCV camera frames of image 1 and image 2
//    (x right, y down, z forward), |t| = 1: the convention of cv::recoverPose.
//  - RelativeOrientation (photogrammetric, Hattori & Seki eq. 1): image vector u = (x, y, -c),
//    x right, y up; left camera at the model origin, right camera at (B, 0, 0) with B = +1;
//    lambda1 m u1 = lambda2 n u2 + (B, 0, 0) with m = [phi1][kappa1], n = [omega2][phi2][kappa2],
//    [omega] = Rx(-omega), [phi] = Ry(-phi), [kappa] = Rz(-kappa) (eq. 13).
//  - Conversion: F = diag(1, -1, -1), R = F n^T m F, t = -F n^T (1, 0, 0)^T.
//  - Image units: pixels for the functions with camera matrices (residuals in pixels of the
//    undistorted image), the unit of the image coordinates for relativeOrientationPhotogrammetric.
#ifndef OPENCV_RESECTION_RELATIVE_ORIENTATION_HPP
#define OPENCV_RESECTION_RELATIVE_ORIENTATION_HPP

#include <opencv2/core.hpp>

#include <vector>

#include "opencv2/resection/ransac.hpp"

namespace cv {
namespace resection {

//! @addtogroup resection_relative
//! @{

//! Residual of the rigorous relative orientation and of the RANSAC scoring.
enum RelativeResidual
{
    //! Sampson distance of the coplanarity condition (first-order geometric error), image units
    RELATIVE_RESIDUAL_SAMPSON = 0,
    //! y-parallax of eq. 10, Dy = c (Y1 Z2 - Y2 Z1) / (Z1 Z2), image units (the classical residual)
    RELATIVE_RESIDUAL_Y_PARALLAX = 1
};

//! How the solution is chosen among the refined candidates.
enum RelativeSelection
{
    /** Keep the refined candidates with most points in front of both cameras for one of the four
    poses of their coplanarity matrix, canonicalised (default; closes the hole of the paper's rule). */
    RELATIVE_SELECT_CHEIRALITY = 0,
    /** The paper's rule (3.(7)): lowest residual, sign of B from the model Z of the points, no test
    of the twisted pair. Returns a 180-degree-wrong model in 1-2 % of noise-free 12-20-point pairs;
    for comparison only. */
    RELATIVE_SELECT_PAPER = 1
};

/** @brief Parameters of cv::resection::relativeOrientation and findRelativeOrientation. */
struct CV_EXPORTS_W_SIMPLE RelativeOrientationParams
{
    CV_WRAP RelativeOrientationParams();

    /** y-parallax threshold Th_Dy of eq. 11, image units: the candidate vectors a of eq. 9 (the
    eigenvectors of X^T X; with hartleyNormalization those of the normalised system, mapped back)
    whose Rayleigh quotient ||X a||^2 / a^T a is below Th = 0.5 Th_Dy^2 n c^2 (eq. 12: the bound for
    coplanarity residuals at the y-parallax Th_Dy) are decomposed. <= 0 (default): the paper's
    2 mm at c = 45 mm, i.e. 0.0444 c; for the samples of findRelativeOrientation twice the RANSAC
    threshold (the consensus set then uses the default). */
    CV_PROP_RW double yParallaxThreshold;
    //! Hartley normalisation of the image coordinates in the linear step. Default true.
    CV_PROP_RW bool hartleyNormalization;
    //! Solve the linear step by the SVD of X (default true); false: eig(X^T X) as eq. 9 is printed.
    CV_PROP_RW bool svd;
    //! RelativeResidual of the refinement and of the RANSAC scoring. Default RELATIVE_RESIDUAL_SAMPSON.
    CV_PROP_RW int residual;
    //! RelativeSelection. Default RELATIVE_SELECT_CHEIRALITY.
    CV_PROP_RW int selection;
    //! Rigorous relative orientation (nonlinear least squares on 5 parameters). Default true.
    CV_PROP_RW bool refine;
    //! Iterations of the refinement (Levenberg-Marquardt), in [1, 1000]. Default 30.
    CV_PROP_RW int maxIterations;
    //! Tolerance of the consistency tests of eqs. 17 and 23 (the paper's 0.3), > 0.
    CV_PROP_RW double consistencyTolerance;
};

/** @brief One relative orientation of a pair, in the photogrammetric terms of Hattori & Seki.

The angles are those of eq. 13 for the dependent pair with B = +1, canonical: phi1, phi2 in
[-pi/2, pi/2], kappa1, omega2, kappa2 in (-pi, pi] (phi1 and kappa1 are the spherical angles of the
base in the left camera frame). Convert with relativeOrientationToRt().
*/
struct CV_EXPORTS_W_SIMPLE RelativeOrientation
{
    CV_WRAP RelativeOrientation();

    CV_PROP_RW double phi1;    //!< left camera, radians (m = [phi1][kappa1])
    CV_PROP_RW double kappa1;  //!< left camera, radians
    CV_PROP_RW double omega2;  //!< right camera, radians (n = [omega2][phi2][kappa2])
    CV_PROP_RW double phi2;    //!< right camera, radians
    CV_PROP_RW double kappa2;  //!< right camera, radians
    //! m = [phi1][kappa1]: left camera ray -> model (eq. 13-1); m23 = 0, m33 >= 0.
    CV_PROP_RW Matx33d m;
    //! n = [omega2][phi2][kappa2]: right camera ray -> model (eq. 13-2).
    CV_PROP_RW Matx33d n;
    //! Unit base direction (left -> right projection centre) in the left photogrammetric camera
    //! frame (x right, y up, z backwards): the first row of m.
    CV_PROP_RW Vec3d baseDirection;
    /** RMS y-parallax of eqs. 10-11 over the points used, image units. A point whose rays are
    coplanar to working precision counts 0; one that is not coplanar and whose ray lies in the
    model's XY plane (90 degrees off the model's nadir, where eq. 10 divides by zero) makes it
    +inf. */
    CV_PROP_RW double yParallaxRms;
    //! RMS of the residual that was minimised (RelativeOrientationParams::residual), image units.
    CV_PROP_RW double rmsError;
    /** Number of candidate vectors (eq. 9) whose Rayleigh quotient lies under the threshold Th of
    eq. 12, which were decomposed (the smallest one always counts); findRelativeOrientation: on the
    consensus set. */
    CV_PROP_RW int candidates;
    /** Rank (0 = smallest) of the first candidate vector whose approximation converged here;
    -1: from the essential matrices of the span of the near-null eigenvectors (a rank-deficient,
    e.g. planar, system); -2 (findRelativeOrientation): the RANSAC model itself. */
    CV_PROP_RW int eigenvectorIndex;
    /** The Rayleigh quotient lambda = a^T X^T X a / a^T a of the candidate vector a it came from
    (eq. 9, image units^4: rays (x, y, -c), a^T a = 2), the value eq. 12 compared with the
    threshold; for eigenvectorIndex < 0 that of the solution's own coplanarity vector. It is the
    eigenvalue of X^T X of that rank when hartleyNormalization is off; with it, the candidate
    vectors are not eigenvectors of X^T X and the value differs from
    RelativeOrientationReport::eigenvalues. */
    CV_PROP_RW double eigenvalue;
    /** Candidate vectors whose Rayleigh quotient (see eigenvalue) is not above
    0.5 n (2 yParallaxRms)^2 c^2 (eq. 12 at twice the y-parallax of this solution), minus one: 0
    for a well-posed eight-point system; >= 1 when it is rank-deficient at the noise level of the
    data (planar or near-planar scene): then the answer may be ambiguous and the other solutions
    returned deserve a look. */
    CV_PROP_RW int rankDeficiency;
    //! Correspondences (of those used) in front of both cameras.
    CV_PROP_RW int pointsInFront;
    //! The closed-form approximation (phi1, kappa1, omega2, phi2, kappa2) of eqs. 15-23 it was
    //! refined from, radians (equal to the angles when refinement is off).
    CV_PROP_RW std::vector<double> approximation;
};

/** @brief What the closed-form stage of relativeOrientation found (the paper's Table 1). */
struct CV_EXPORTS_W_SIMPLE RelativeOrientationReport
{
    CV_WRAP RelativeOrientationReport();

    /** All nine eigenvalues of X^T X (eq. 9), ascending, image units^4 (rays (x, y, -c)), with or
    without hartleyNormalization. Eq. 12 compares the threshold with the Rayleigh quotients of the
    candidate vectors (RelativeOrientation::eigenvalue of the approximations), which equal these
    only when hartleyNormalization is off. */
    CV_PROP_RW std::vector<double> eigenvalues;
    //! The threshold Th of eq. 12, image units^4.
    CV_PROP_RW double threshold;
    /** Every distinct approximation of eqs. 15-23 that passed the conditions of 3.(3)-(6), before
    refinement, in eigenvector order (angles, eigenvectorIndex, eigenvalue, yParallaxRms and
    rmsError of the approximation itself are set). */
    CV_PROP_RW std::vector<RelativeOrientation> approximations;
    //! For each approximation, the index of the returned solution it converged to, or -1
    //! (rejected: no majority of points in front of both cameras).
    CV_PROP_RW std::vector<int> approximationSolution;
};

/** @brief Hattori-Seki relative orientation of a pair from N >= 8 correspondences (no outliers).

The linear coplanarity step (eqs. 3, 6-9) solved by the SVD of X, every candidate vector whose
Rayleigh quotient is below the threshold of eq. 12 decomposed into the five angles (eqs. 15-23, all
angle sets that pass the paper's conditions), each refined by nonlinear least squares on five
parameters, then the pose of most points in front of both cameras kept and canonicalised (B = +1,
m33 >= 0).

@param points1 N pixels of image 1: Nx2 1-channel, 1xN/Nx1 2-channel, std::vector<Point2f/2d>;
CV_32F or CV_64F.
@param points2 the N corresponding pixels of image 2, same layouts.
@param cameraMatrix1 3x3 camera matrix of image 1 (identity: points1 are normalised coordinates
(x/z, y/z), and image units are normalised units).
@param distCoeffs1 distortion coefficients of image 1 (4, 5, 8, 12 or 14) or empty.
@param cameraMatrix2 3x3 camera matrix of image 2.
@param distCoeffs2 distortion coefficients of image 2 or empty.
@param solutions output: every distinct refined solution, best (lowest residual) first; several
for (near-)planar scenes; empty when no candidate has most points in front of both cameras.
@param params parameters.
@return the number of solutions.

Image units are pixels of a camera with the mean focal length (fx1 + fy1 + fx2 + fy2) / 4 (the
Sampson residual uses each image's own fx, fy). Throws cv::Exception (StsBadSize) for fewer than 8
points or mismatched sizes, (StsBadArg) for NaN/Inf, all points of an image identical, a zero base
(the images are related by a pure rotation: no parallax), bad parameters (yParallaxThreshold
beyond the principal distance, i.e. a y-parallax of 45 degrees, included) or camera matrices,
values outside the supported range of opencv2/resection.hpp or an image unit (the mean focal
length) outside [1e-75, 1e75], where eigenvalues in image units^4 overflow, (StsUnsupportedFormat)
for other depths.
*/
CV_EXPORTS_W int relativeOrientation(
    InputArray points1, InputArray points2, InputArray cameraMatrix1, InputArray distCoeffs1,
    InputArray cameraMatrix2, InputArray distCoeffs2,
    CV_OUT std::vector<RelativeOrientation>& solutions,
    const RelativeOrientationParams& params = RelativeOrientationParams());

/** @brief relativeOrientation that also returns the report of its closed-form stage (Python:
relativeOrientationWithReport).

The same computation and results as the overload above, plus the eigenvalues of X^T X, the
threshold of eq. 12 and every approximation before refinement.

@param points1 see relativeOrientation.
@param points2 see relativeOrientation.
@param cameraMatrix1 see relativeOrientation.
@param distCoeffs1 see relativeOrientation.
@param cameraMatrix2 see relativeOrientation.
@param distCoeffs2 see relativeOrientation.
@param solutions see relativeOrientation.
@param params see relativeOrientation.
@param report output: the eigenvalues, the threshold and every approximation before refinement.
@return the number of solutions.
*/
CV_EXPORTS_AS(relativeOrientationWithReport)
int relativeOrientation(InputArray points1, InputArray points2, InputArray cameraMatrix1,
                        InputArray distCoeffs1, InputArray cameraMatrix2, InputArray distCoeffs2,
                        CV_OUT std::vector<RelativeOrientation>& solutions,
                        const RelativeOrientationParams& params,
                        CV_OUT RelativeOrientationReport& report);

/** @brief relativeOrientation in the paper's form: image coordinates and one principal distance.

@param imageCoordinates1 N >= 8 image coordinates (x, y) of image 1: principal-point origin,
x right, y up, in the unit of @p principalDistance (e.g. mm); layouts as for points1 above.
@param imageCoordinates2 the N corresponding image coordinates of image 2.
@param principalDistance c > 0, the same for both images.
@param solutions output, as for relativeOrientation; image units are those of the coordinates.
@param params parameters (yParallaxThreshold in the unit of the coordinates).
@param report output: eigenvalues (rays (x, y, -c) as in eq. 3), threshold, approximations.
@return the number of solutions.
*/
CV_EXPORTS_W int relativeOrientationPhotogrammetric(
    InputArray imageCoordinates1, InputArray imageCoordinates2, double principalDistance,
    CV_OUT std::vector<RelativeOrientation>& solutions, const RelativeOrientationParams& params,
    CV_OUT RelativeOrientationReport& report);

/** @brief Robust relative orientation: the Hattori-Seki eight-point estimator in RANSAC (MSAC,
local optimisation by the rigorous refinement, final refinement), a drop-in for
cv::findEssentialMat + cv::recoverPose.

Each sample of 8 correspondences is solved by the linear step, its candidate eigenvectors
decomposed by eqs. 15-23 and the pose of most sample points in front kept; models are scored by
the residual of RelativeOrientationParams::residual (Sampson by default) in pixels. A sample
contributes at most 32 candidate poses, taken in the order of their Rayleigh quotients (smallest
first; the rest, from eigenvectors far above the threshold of eq. 12, are not tried), and at most 8
models after the cheirality test.

@param points1 N >= 8 pixels of image 1 (layouts as for relativeOrientation).
@param points2 the N corresponding pixels of image 2.
@param cameraMatrix1 3x3 camera matrix of image 1.
@param distCoeffs1 distortion coefficients of image 1 or empty.
@param cameraMatrix2 3x3 camera matrix of image 2.
@param distCoeffs2 distortion coefficients of image 2 or empty.
@param R output 3x3 rotation, x2 = R x1 + t (CV_64F unless the caller fixed the depth).
@param t output 3x1 unit translation.
@param orientation output: the photogrammetric form of the returned pose, its residuals measured
on the inliers.
@param inliers output: ascending indices of the correspondences within the threshold that lie in
front of both cameras (Mx1 CV_32S or std::vector<int>), like the mask of recoverPose.
@param params RANSAC parameters: threshold on the residual in pixels, confidence, maxIterations,
seed, score, localOptimization, refine (fourthPointCheck is not used).
@param roParams relative orientation parameters (residual, yParallaxThreshold of the sample
candidates, hartleyNormalization, maxIterations of the refinements).
@return true when a pose was found with at least RansacReport::minimumSupport inliers in front of
both cameras (at least 8, and more than a wrong model would catch by chance: a Poisson bound from
the share of the image the threshold band around an epipolar line covers); false otherwise, with
the reason in RansacReport::stopReason (RANSAC_STOP_ZERO_BASE when the inliers fit a pure rotation
exactly: relativeOrientation throws for such data), and empty R, t and inliers (fixed-size outputs
such as Matx33d, which cannot be emptied, are left as they were).

Throws cv::Exception for fewer than 8 points, mismatched sizes, NaN/Inf, all points of an image
identical, or bad parameters.
*/
CV_EXPORTS_W bool findRelativeOrientation(
    InputArray points1, InputArray points2, InputArray cameraMatrix1, InputArray distCoeffs1,
    InputArray cameraMatrix2, InputArray distCoeffs2, OutputArray R, OutputArray t,
    CV_OUT RelativeOrientation& orientation, OutputArray inliers = noArray(),
    const RansacParams& params = RansacParams(),
    const RelativeOrientationParams& roParams = RelativeOrientationParams());

/** @overload
@param points1 see above.
@param points2 see above.
@param cameraMatrix1 see above.
@param distCoeffs1 see above.
@param cameraMatrix2 see above.
@param distCoeffs2 see above.
@param R see above.
@param t see above.
@param orientation see above.
@param inliers see above.
@param params see above.
@param roParams see above.
@param report output: iterations, models scored, inliers and RMS residual (pixels) of the run.
@return true when a pose was found (see above).
*/
CV_EXPORTS_W bool findRelativeOrientation(
    InputArray points1, InputArray points2, InputArray cameraMatrix1, InputArray distCoeffs1,
    InputArray cameraMatrix2, InputArray distCoeffs2, OutputArray R, OutputArray t,
    CV_OUT RelativeOrientation& orientation, OutputArray inliers, const RansacParams& params,
    const RelativeOrientationParams& roParams, CV_OUT RansacReport& report);

/** @brief OpenCV R, t (x2 = R x1 + t, |t| = 1) of a relative orientation.
@param orientation the relative orientation; its five angles are used (m, n are rebuilt by eq. 13).
@param R output 3x3 rotation, R = F n^T m F (CV_64F unless fixed by the caller).
@param t output 3x1 unit translation, t = -F n^T (1, 0, 0)^T.
*/
CV_EXPORTS_W void relativeOrientationToRt(const RelativeOrientation& orientation, OutputArray R,
                                          OutputArray t);

/** @brief Canonical relative orientation of an OpenCV pose (inverse of relativeOrientationToRt).
@param R 3x3 rotation (CV_32F/CV_64F, orthonormal with det +1 to within 1e-6).
@param t 3-vector, nonzero (its length is ignored: the model has B = +1).
@return the angles, m, n and baseDirection; the statistics fields are zero, candidates 0,
approximation empty.
*/
CV_EXPORTS_W RelativeOrientation relativeOrientationFromRt(InputArray R, InputArray t);

/** @brief Relative orientation from the five angles of eq. 13 (m, n and baseDirection filled).
@param phi1 radians.
@param kappa1 radians.
@param omega2 radians.
@param phi2 radians.
@param kappa2 radians.
@return the orientation with m = [phi1][kappa1], n = [omega2][phi2][kappa2] and the angles as given
(not canonicalised); the statistics fields are zero.
*/
CV_EXPORTS_W RelativeOrientation relativeOrientationFromAngles(double phi1, double kappa1,
                                                               double omega2, double phi2,
                                                               double kappa2);

//! @}

}  // namespace resection
}  // namespace cv

#endif
