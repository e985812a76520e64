// This file is part of the resection module (OpenCV-contrib style).
// Conventions, stated once:
//  - rvec/tvec: x_cam = R(rvec) X + tvec, OpenCV camera frame (x right, y down, z forward).
//  - Residuals and thresholds are reprojection errors in pixels (of the undistorted image).
#ifndef OPENCV_RESECTION_ROBUST_HPP
#define OPENCV_RESECTION_ROBUST_HPP

#include <opencv2/core.hpp>

namespace cv {
namespace resection {

//! @addtogroup resection_robust
//! @{

//! How RANSAC scores a model.
enum RansacScore
{
    RANSAC_SCORE_MSAC = 0,         //!< truncated quadratic: sum of min(e^2, threshold^2) (default)
    RANSAC_SCORE_INLIER_COUNT = 1  //!< Fischler-Bolles: the number of points within the threshold
};

/** @brief Parameters of the Fischler-Bolles RANSAC front end.

The loop stops when k = log(1 - confidence) / log(1 - P) samples have been drawn, or after
maxIterations; P = C(I, s) / C(N, s) is the probability that s distinct points out of N are all
inliers, for the I inliers of the best model so far (w^s, w = I / N, for large N).
*/
struct CV_EXPORTS_W_SIMPLE RansacParams
{
    CV_WRAP RansacParams();

    //! Inlier threshold on the reprojection error, in pixels (> 0). Default 2.
    CV_PROP_RW double threshold;
    //! Probability of drawing at least one outlier-free sample, in (0, 1). Default 0.999.
    CV_PROP_RW double confidence;
    //! Upper bound on the number of samples (> 0). Default 10000.
    CV_PROP_RW int maxIterations;
    //! Seed of the random sampler: the same seed gives the same answer, on any thread. Default 0.
    CV_PROP_RW int64 seed;
    //! RansacScore: RANSAC_SCORE_MSAC (default) or RANSAC_SCORE_INLIER_COUNT.
    CV_PROP_RW int score;
    //! Local optimisation: re-estimate every new best model from its inliers (nonlinear least
    //! squares on the reprojection error) and re-score it. Default true.
    CV_PROP_RW bool localOptimization;
    //! Final nonlinear refinement on all inliers of the best model. Default true.
    CV_PROP_RW bool refine;
    /** Fourth-point check (Zeng & Wang; Fischler & Bolles): draw four correspondences, solve the
    P3P on three and keep only the solutions that the fourth supports (within the threshold)
    before scoring them on all points. Default true. */
    CV_PROP_RW bool fourthPointCheck;
};

//! @brief What a RANSAC run did.
struct CV_EXPORTS_W_SIMPLE RansacReport
{
    CV_WRAP RansacReport();

    CV_PROP_RW int iterations;          //!< samples drawn
    CV_PROP_RW int degenerateSamples;   //!< samples rejected before solving (repeated/collinear)
    CV_PROP_RW int modelsScored;        //!< models scored on all points
    CV_PROP_RW int localOptimizations;  //!< local optimisation runs
    CV_PROP_RW int inlierCount;         //!< inliers of the returned pose
    CV_PROP_RW double rmsError;         //!< RMS reprojection error of those inliers, pixels
    CV_PROP_RW bool success;            //!< whether a pose was returned
};

/** @brief Robust pose from many 3D-2D correspondences: Zeng-Wang P3P in a Fischler-Bolles RANSAC
(MSAC scoring, local optimisation, final refinement), with cv::solvePnPRansac's interface.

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
@param report output: iterations, models scored, inliers and RMS error of the run.
*/
CV_EXPORTS_W bool solvePnPRansac(InputArray objectPoints, InputArray imagePoints,
                                 InputArray cameraMatrix, InputArray distCoeffs, OutputArray rvec,
                                 OutputArray tvec, OutputArray inliers, const RansacParams& params,
                                 CV_OUT RansacReport& report);

//! @}

}  // namespace resection
}  // namespace cv

#endif
