// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Conventions, stated once:
//  - objectPoints_i ~ scale * R * modelPoints_i + t (Hattori & Seki eq. 24, X = S A X_M + B, with
//    R = A and t = B): R maps model axes to object axes, a proper rotation (det R = +1) always;
//    t is in object units (it is where the model origin lands). Residuals, RMS values and the
//    RANSAC threshold are distances |object - (scale R model + t)| in object units.
//  - The inverse (object -> model) is R^T / scale, -R^T t / scale.
#ifndef OPENCV_RESECTION_ABSOLUTE_ORIENTATION_HPP
#define OPENCV_RESECTION_ABSOLUTE_ORIENTATION_HPP

#include <opencv2/core.hpp>

#include <vector>

#include "opencv2/resection/ransac.hpp"

namespace cv {
namespace resection {

//! @addtogroup resection_absolute
//! @{

//! How estimateSimilarity3D chooses the scale.
enum SimilarityScale
{
    /** Least squares (Umeyama 1991): the scale that, with R and t, minimises
    sum w_i |object_i - (scale R model_i + t)|^2, scale = tr(R^T N) / sum w_i |model_i - centroid|^2
    (default; the answer of cv::estimateAffine3D and Eigen::umeyama). */
    SIMILARITY_SCALE_LEAST_SQUARES = 0,
    /** Eq. 25 of the paper: the ratio of the weighted RMS spreads of the two sets about their
    centroids. Symmetric (the inverse transformation has the inverse scale) and independent of the
    rotation, but not the least-squares scale: with noise on the object points it is larger by a
    factor ~ sqrt(1 + rms^2 / spread^2). */
    SIMILARITY_SCALE_RMS_RATIO = 1,
    //! scale = 1: the rigid motion (Arun 1987) for sets in the same unit.
    SIMILARITY_SCALE_FIXED = 2
};

/** @brief What estimateSimilarity3D found besides R, t and the scale. */
struct CV_EXPORTS_W_SIMPLE SimilarityReport
{
    CV_WRAP SimilarityReport();

    //! Weighted RMS of |object_i - (scale R model_i + t)| over the points fitted (for the RANSAC
    //! variant: its inliers), object units.
    CV_PROP_RW double rmsError;
    /** The best fit was a reflection: det(V U^T) < 0 for the SVD N = V Lambda U^T of eq. 29 and
    the improper fit's RMS is below half the returned (proper) fit's. The model is then mirrored
    (a left-handed frame upstream, one axis flipped); R is still the best proper rotation, and
    rmsError shows how badly it fits. Never set for coplanar sets (3 points included), which a
    rotation fits as well as a reflection. */
    CV_PROP_RW bool reflection;
    //! RMS of the best improper fit (det = -1, the same scale rule), object units: close to
    //! rmsError for coplanar sets, far below it when reflection is set.
    CV_PROP_RW double reflectionRmsError;
    //! |object_i - (scale R model_i + t)| of every input point, in input order, object units
    //! (outliers of the RANSAC variant included).
    CV_PROP_RW std::vector<double> residuals;
};

/** @brief Absolute orientation: the 3D similarity objectPoints ~ scale R modelPoints + t from
N >= 3 point pairs (Hattori & Seki 4.(2), eqs. 24-32), weighted least squares.

The centroids are removed and both sets scaled to unit RMS spread (the paper's eqs. 25-26, done
internally also so that offsets such as UTM coordinates of 1e6 m cost no precision); N = sum w_i
x_i m_i^T (eq. 29) is decomposed by an SVD N = V Lambda U^T and R = V diag(1, 1, det(V U^T)) U^T,
the least-squares proper rotation for any N of rank >= 2: 3 points and coplanar sets included, where
the paper's eqs. 31-32 divide by a zero eigenvalue. Then the scale (see SimilarityScale) and
t = c_object - scale R c_model. Closed form, no iteration; like cv::estimateAffine3D(src, dst,
&scale, true) (src = modelPoints, dst = objectPoints) with weights, 3 points and the reflection
diagnosis.

@param modelPoints N >= 3 model points: Nx3 1-channel, 1xN/Nx1 3-channel,
std::vector<Point3f>/<Point3d>; CV_32F or CV_64F.
@param objectPoints the N corresponding object (e.g. control) points, same layouts.
@param R output rotation, det R = +1.
@param t output translation, object units.
@param scale output scale (> 0).
@param weights optional N weights (1xN/Nx1 1-channel CV_32F/CV_64F or std::vector<double>): finite,
>= 0, not all zero (a zero weight drops the point); empty: all 1.
@param scaleMethod SimilarityScale.
@return true; false when the weighted set does not determine a similarity: all points (of positive
weight) coincident in either set, the points of either set collinear (their scatter matrix's second
eigenvalue at most 1e-14 of the first: within ~1e-7 of their extent from a line, where the
rotation about the line is undetermined) or the two sets correlated in one direction only
(sigma_2(N) <= 1e-14 sigma_1(N)). Then R = I, t = 0, scale = 0.

Throws cv::Exception naming the argument and the offending value: (StsBadSize) fewer than 3 points,
different counts of modelPoints, objectPoints and weights; (StsBadArg) NaN/Inf or magnitudes beyond
1e150 in the points, negative, NaN or all-zero weights, an unknown scaleMethod;
(StsUnsupportedFormat) other depths.
*/
CV_EXPORTS_W bool estimateSimilarity3D(InputArray modelPoints, InputArray objectPoints,
                                       CV_OUT Matx33d& R, CV_OUT Vec3d& t, CV_OUT double& scale,
                                       InputArray weights = noArray(),
                                       int scaleMethod = SIMILARITY_SCALE_LEAST_SQUARES);

/** @brief estimateSimilarity3D that also returns its report (Python:
estimateSimilarity3DWithReport).
@param modelPoints see above.
@param objectPoints see above.
@param R see above.
@param t see above.
@param scale see above.
@param weights see above.
@param scaleMethod see above.
@param report output: RMS error, reflection diagnosis and the residual of every point (zeros and
empty residuals when false is returned).
@return see above.
*/
CV_EXPORTS_AS(estimateSimilarity3DWithReport)
bool estimateSimilarity3D(InputArray modelPoints, InputArray objectPoints, CV_OUT Matx33d& R,
                          CV_OUT Vec3d& t, CV_OUT double& scale, InputArray weights,
                          int scaleMethod, CV_OUT SimilarityReport& report);

/** @brief Robust absolute orientation: estimateSimilarity3D in the module's Fischler-Bolles RANSAC
(MSAC scoring, local optimisation, final fit), for point sets with blunders.

Samples of 3 pairs (collinear or coincident ones are skipped) are solved in closed form and scored
on the distance |object_i - (scale R model_i + t)| in object units; each new best model is refitted
to its inliers (least squares, the optimal estimate: localOptimization), and the returned model is
the fit of scaleMethod to the final inliers (refine).

@param modelPoints N >= 3 model points (layouts as for estimateSimilarity3D).
@param objectPoints the N corresponding object points.
@param R output rotation, det R = +1.
@param t output translation.
@param scale output scale.
@param inliers output: ascending indices of the pairs within params.threshold of the returned
similarity (Mx1 CV_32S or std::vector<int>).
@param params RANSAC parameters; threshold is a distance in object units (not pixels);
fourthPointCheck is not used.
@param scaleMethod SimilarityScale of the final fit (the samples and local optimisation use least
squares).
@return true when a similarity was found with at least RansacReport::minimumSupport inliers (at
least 3, and more than a wrong model would catch by chance: a Poisson bound from the volume of the
threshold ball in the bounding box of the object points); otherwise false with R = I, t = 0,
scale = 0, empty inliers, and the reason in RansacReport::stopReason (RANSAC_STOP_DEGENERATE for
collinear or coincident sets).

Throws cv::Exception for fewer than 3 points, mismatched sizes, NaN/Inf or bad parameters.
*/
CV_EXPORTS_W bool estimateSimilarity3DRansac(InputArray modelPoints, InputArray objectPoints,
                                             CV_OUT Matx33d& R, CV_OUT Vec3d& t,
                                             CV_OUT double& scale, OutputArray inliers = noArray(),
                                             const RansacParams& params = RansacParams(),
                                             int scaleMethod = SIMILARITY_SCALE_LEAST_SQUARES);

/** @overload
@param modelPoints see above.
@param objectPoints see above.
@param R see above.
@param t see above.
@param scale see above.
@param inliers see above.
@param params see above.
@param scaleMethod see above.
@param report output: rmsError over the inliers, reflection diagnosis of the final fit, residuals
of all points.
@param ransacReport output: iterations, models scored, inliers, RMS error (object units), why the
loop stopped and the minimum support.
@return see above.
*/
CV_EXPORTS_W bool estimateSimilarity3DRansac(InputArray modelPoints, InputArray objectPoints,
                                             CV_OUT Matx33d& R, CV_OUT Vec3d& t,
                                             CV_OUT double& scale, OutputArray inliers,
                                             const RansacParams& params, int scaleMethod,
                                             CV_OUT SimilarityReport& report,
                                             CV_OUT RansacReport& ransacReport);

//! @}

}  // namespace resection
}  // namespace cv

#endif  // OPENCV_RESECTION_ABSOLUTE_ORIENTATION_HPP
