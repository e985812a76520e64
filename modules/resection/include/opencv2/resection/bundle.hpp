// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Conventions, stated once:
//  - Observations, orientations, frames and angles: those of block.hpp (rows (image index, point
//    id, x, y) in pixels, x right, y down, origin the top-left image corner; R world -> camera in
//    OpenCV's camera axes, C the projection centre; angles of M = R^T F, angles.hpp).
//  - Image units: mm when InteriorOrientation::pixelSize is given, else pixels (pixel size 1).
//  - Photogrammetric image frame of the interior orientation: origin at the image centre (the
//    pixel point imageSize / 2, block.hpp's convention), x right, y up, in image units:
//    x = (u - width / 2) * pixelSize[0], y = -(v - height / 2) * pixelSize[1].
//  - Brown's model as in Hattori & Seki eq. 36 corrects the *measured* coordinates: with
//    xb = x - x0, yb = y - y0, r^2 = xb^2 + yb^2, d = K1 r^2 + K2 r^4 + K3 r^6,
//      x_corrected = xb + xb d + P1 (r^2 + 2 xb^2) + 2 P2 xb yb + B1 xb + B2 yb
//      y_corrected = yb + yb d + 2 P1 xb yb + P2 (r^2 + 2 yb^2)
//    and the collinearity condition x_corrected = -c U / W, y_corrected = -c V / W with (U, V, W)
//    the point in the photogrammetric camera frame (x right, y up, z backwards). B1, B2 are the
//    affinity (scale difference) and shear of Fraser's extension.
//  - Residuals, sigma0 and RMS values are in pixels: the collinearity residual in image units
//    divided by the pixel size.
#ifndef OPENCV_RESECTION_BUNDLE_HPP
#define OPENCV_RESECTION_BUNDLE_HPP

#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "opencv2/resection/block.hpp"

namespace cv {
namespace resection {

//! @addtogroup resection_bundle
//! @{

//! The interior-orientation parameters, as bits of BundleOptions::calibrate.
enum InteriorParameter
{
    INTERIOR_C = 1,     //!< principal distance c
    INTERIOR_X0 = 2,    //!< principal point x0
    INTERIOR_Y0 = 4,    //!< principal point y0
    INTERIOR_K1 = 8,    //!< radial distortion K1
    INTERIOR_K2 = 16,   //!< radial distortion K2
    INTERIOR_K3 = 32,   //!< radial distortion K3
    INTERIOR_P1 = 64,   //!< decentering distortion P1
    INTERIOR_P2 = 128,  //!< decentering distortion P2
    INTERIOR_B1 = 256,  //!< affinity B1
    INTERIOR_B2 = 512,  //!< shear B2
    INTERIOR_NONE = 0,  //!< the interior orientation held fixed (a plain bundle adjustment)
    //! eq. 36 of Hattori & Seki: c, x0, y0, K1, K2, P1, P2
    INTERIOR_PAPER = INTERIOR_C | INTERIOR_X0 | INTERIOR_Y0 | INTERIOR_K1 | INTERIOR_K2 |
                     INTERIOR_P1 | INTERIOR_P2,
    //! every parameter: eq. 36, K3, affinity and shear
    INTERIOR_ALL = INTERIOR_PAPER | INTERIOR_K3 | INTERIOR_B1 | INTERIOR_B2
};

//! The datum of the adjustment.
enum BundleDatum
{
    /** Control points when the block has >= 3 of them (not collinear) with >= 2 rays each, else a
    free network (default). */
    BUNDLE_DATUM_AUTO = -1,
    //! The control points, held fixed (BundleOptions::controlSigma = 0) or weighted.
    BUNDLE_DATUM_CONTROL = 0,
    /** Minimal constraints as in the paper: X, Y, Z of two object points and Z of a third held at
    their approximations (BundleOptions::minimalPoints, or chosen: the pair farthest apart and the
    point farthest from their line). */
    BUNDLE_DATUM_MINIMAL = 1,
    /** Free network: inner constraints over the object points. The solution is the least-squares
    one whose points keep the centroid, orientation and scale of the approximations; standard
    deviations are those of the pseudo-inverse of the normal matrix over all unknowns (inner
    constraints; computed up to 1500 unknowns, above that BundleReport::message says so). */
    BUNDLE_DATUM_FREE = 2
};

//! Robust loss on each image point's residual (BundleOptions::loss).
enum BundleLoss
{
    BUNDLE_LOSS_NONE = 0,   //!< least squares
    BUNDLE_LOSS_HUBER = 1,  //!< Huber, BundleOptions::lossScale pixels
    BUNDLE_LOSS_CAUCHY = 2  //!< Cauchy, BundleOptions::lossScale pixels
};

//! Linear solver of each Levenberg-Marquardt step (BundleOptions::linearSolver).
enum BundleLinearSolver
{
    //! DENSE_SCHUR up to 60 photographs (cameras' reduced system dense), else SPARSE_SCHUR
    BUNDLE_SOLVER_AUTO = 0,
    BUNDLE_SOLVER_DENSE_SCHUR = 1,  //!< Ceres DENSE_SCHUR
    BUNDLE_SOLVER_SPARSE_SCHUR = 2  //!< Ceres SPARSE_SCHUR
};

/** @brief Interior orientation of one camera: principal distance, principal point, Brown's
distortion (eq. 36), affinity and shear, in image units (see the conventions). */
struct CV_EXPORTS_W_SIMPLE InteriorOrientation
{
    CV_WRAP InteriorOrientation();
    CV_PROP_RW Size imageSize;   //!< pixels
    CV_PROP_RW Vec2d pixelSize;  //!< mm per pixel (x, y); (0, 0): image units are pixels
    CV_PROP_RW double c;         //!< principal distance, image units (> 0)
    CV_PROP_RW double x0;        //!< principal point, image units, photogrammetric image frame
    CV_PROP_RW double y0;        //!< principal point, image units, photogrammetric image frame
    CV_PROP_RW double K1;        //!< radial distortion, image units^-2
    CV_PROP_RW double K2;        //!< radial distortion, image units^-4
    CV_PROP_RW double K3;        //!< radial distortion, image units^-6
    CV_PROP_RW double P1;        //!< decentering distortion, image units^-1
    CV_PROP_RW double P2;        //!< decentering distortion, image units^-1
    CV_PROP_RW double B1;        //!< affinity (dimensionless)
    CV_PROP_RW double B2;        //!< shear (dimensionless)
};

//! Options of adjustBundle().
struct CV_EXPORTS_W_SIMPLE BundleOptions
{
    CV_WRAP BundleOptions();
    //! InteriorParameter bits estimated; the others are held at their given values.
    CV_PROP_RW int calibrate;
    /** Camera of each photograph (index = image index); empty: one camera for all when one is
    given, else camera k for photograph k. */
    CV_PROP_RW std::vector<int> imageCameras;
    CV_PROP_RW int datum;  //!< BundleDatum
    //! BUNDLE_DATUM_MINIMAL: ids of the points (XYZ, XYZ, Z); (-1, -1, -1): chosen.
    CV_PROP_RW Vec3i minimalPoints;
    //! Standard deviation of the control coordinates, object units; 0: held fixed.
    CV_PROP_RW double controlSigma;
    //! A priori standard deviation of an image coordinate, pixels (the weight unit).
    CV_PROP_RW double imageSigma;
    CV_PROP_RW int loss;          //!< BundleLoss
    CV_PROP_RW double lossScale;  //!< pixels; <= 0: 3 * imageSigma
    /** An observation whose residual exceeds this many sigma0 (its larger coordinate) is flagged
    an outlier (BundleReport::outliers). */
    CV_PROP_RW double outlierSigmas;
    //! Points with fewer rays (observations of adjusted photographs) are not adjusted (>= 2).
    CV_PROP_RW int minRays;
    CV_PROP_RW int maxIterations;         //!< Levenberg-Marquardt iterations at most
    CV_PROP_RW double functionTolerance;  //!< relative change of the cost that ends the iterations
    CV_PROP_RW int linearSolver;          //!< BundleLinearSolver
    CV_PROP_RW int threads;               //!< Ceres threads (>= 1)
    //! Compute the standard deviations (Ceres covariance; the cost grows with the points).
    CV_PROP_RW bool precisions;
    //! Correlations of interior parameters above this (absolute) are listed in the report.
    CV_PROP_RW double correlationLimit;
    //! Order of the output angles: ANGLE_ORDER_ADAPTIVE or a fixed AngleOrder (angles.hpp).
    CV_PROP_RW int angleOrder;
    CV_PROP_RW bool verbose;  //!< print Ceres' progress to stdout
};

//! One adjusted photograph.
struct CV_EXPORTS_W_SIMPLE BundleImage
{
    CV_WRAP BundleImage();
    CV_PROP_RW bool adjusted;      //!< false: not in the adjustment (no approximation, no points)
    CV_PROP_RW int camera;         //!< index of its InteriorOrientation
    CV_PROP_RW Matx33d R;          //!< world -> camera (OpenCV)
    CV_PROP_RW Vec3d centre;       //!< projection centre, datum frame
    CV_PROP_RW Vec3d angles;       //!< (Omega, Phi, Kappa), radians, in angleOrder
    CV_PROP_RW int angleOrder;     //!< the AngleOrder used
    CV_PROP_RW Vec3d anglesSigma;  //!< standard deviations of the angles, radians
    CV_PROP_RW Vec3d centreSigma;  //!< standard deviations of the centre, object units
    CV_PROP_RW double rmsError;    //!< RMS residual over its observations (outliers excluded), px
    CV_PROP_RW int observations;   //!< its observations in the adjustment
    CV_PROP_RW int outliers;       //!< of them, flagged as outliers
};

//! What adjustBundle() found and how well.
struct CV_EXPORTS_W_SIMPLE BundleReport
{
    CV_WRAP BundleReport();
    //! Ceres ended with convergence (function, gradient or parameter tolerance).
    CV_PROP_RW bool converged;
    CV_PROP_RW std::string message;  //!< Ceres' termination message, or why no precisions
    CV_PROP_RW int iterations;
    CV_PROP_RW int datum;                 //!< BundleDatum used (never AUTO)
    CV_PROP_RW std::string linearSolver;  //!< "DENSE_SCHUR" or "SPARSE_SCHUR"
    CV_PROP_RW double sigma0;             //!< a posteriori sigma0, pixels: sqrt(v^T v / redundancy)
    CV_PROP_RW double rmsError;           //!< RMS image residual (outliers excluded), pixels
    CV_PROP_RW double initialRmsError;    //!< RMS image residual of the approximations, pixels
    CV_PROP_RW int observations;          //!< image points in the adjustment (x and y count once)
    CV_PROP_RW int unknowns;              //!< parameters estimated
    CV_PROP_RW int redundancy;  //!< 2 observations + constraints - unknowns + datum defect
    //! Standard deviations of the interior orientations (same layout; 0 where held fixed).
    CV_PROP_RW std::vector<InteriorOrientation> cameraSigmas;
    /** Interior parameters correlated above correlationLimit, one line each, e.g.
    "camera 0: K1 K3 -0.973". */
    CV_PROP_RW std::vector<std::string> correlations;
    //! Observation rows (input order) flagged as outliers.
    CV_PROP_RW std::vector<int> outliers;
    //! Rays of each adjusted point (order of adjustedPointIds), outliers included.
    CV_PROP_RW std::vector<int> pointRays;
    //! RMS residual of each adjusted point over its rays, outliers excluded (0 if none), pixels.
    CV_PROP_RW std::vector<double> pointRms;
    //! Ids of the points not adjusted: fewer than minRays rays, or no approximation.
    CV_PROP_RW std::vector<int> weakPoints;
    CV_PROP_RW double controlRms;        //!< RMS of the control residuals, object units (0: fixed)
    CV_PROP_RW bool precisionsComputed;  //!< false: message says why (e.g. rank deficiency)
    CV_PROP_RW double seconds;           //!< wall time (adjustment + covariance)
};

/** @brief Interior orientation of a BlockCamera: c its principal distance, the principal point
from BlockCamera::principalPoint (image centre when unknown), no distortion. */
CV_EXPORTS_W InteriorOrientation interiorFromBlockCamera(const BlockCamera& camera);

/** @brief OpenCV's camera model (cv::undistort, cv::projectPoints) of an interior orientation.

fx = c / ((1 + B1) pixelSize[0]), fy = c / pixelSize[1], skew fx B2, cx = width / 2 + x0 /
pixelSize[0], cy = height / 2 - y0 / pixelSize[1] (doc/bundle_adjustment.md); the distortion
coefficients (k1, k2, p1, p2, k3) are the linear least-squares fit of OpenCV's distortion (ideal ->
distorted) to the inverse of eq. 36 on a 41 x 31 grid of pixels over the image (eq. 36 is not
OpenCV's model: the fit is exact only without distortion).
@param io the interior orientation.
@param cameraMatrix 3x3 CV_64F.
@param distCoeffs 1x5 CV_64F (k1, k2, p1, p2, k3).
@return RMS over the grid of the distance between a measured pixel and OpenCV's distortion of its
eq. 36 correction, pixels (0 up to rounding when the distortion is zero).
*/
CV_EXPORTS_W double interiorToOpenCV(const InteriorOrientation& io, OutputArray cameraMatrix,
                                     OutputArray distCoeffs);

/** @brief The inverse of interiorToOpenCV(): eq. 36 fitted to OpenCV's model.
@param cameraMatrix 3x3 (fx, fy, cx, cy, skew).
@param distCoeffs empty or 4, 5, 8, 12 or 14 coefficients (k1, k2, p1, p2[, k3[, ...]]): OpenCV's
model as cv::undistortPoints applies it; eq. 36's radial and decentering terms are fitted to it.
@param imageSize pixels.
@param pixelSize mm per pixel, or (0, 0): image units pixels.
@param io the interior orientation (B1 from fy / fx, B2 = skew / fx).
@return RMS of the fit over the grid, pixels.
*/
CV_EXPORTS_W double interiorFromOpenCV(InputArray cameraMatrix, InputArray distCoeffs,
                                       Size imageSize, Vec2d pixelSize,
                                       CV_OUT InteriorOrientation& io);

/** @brief Self-calibrating bundle adjustment (Hattori & Seki 5.(2), Brown's model eq. 36) from the
approximations of orientBlock(), on Ceres (Levenberg-Marquardt, Schur complement).

@param observations N x 4 rows (image index, point id, x, y), pixels, CV_32F/CV_64F (as orientBlock).
@param cameras the interior orientations to start from: one for all photographs, or one per camera
of BundleOptions::imageCameras (e.g. interiorFromBlockCamera() of the block's camera).
@param controlPoints M x 4 rows (id, X, Y, Z) in any frame (the approximations are first brought
onto them by a similarity), or empty.
@param approximations orientBlock()'s images (index = image index); unoriented ones stay out.
@param pointIds, points orientBlock()'s placed points (ids, N x 3): the approximations.
@param calibrated the adjusted interior orientations (layout of cameras).
@param images per photograph, its adjusted orientation.
@param adjustedPointIds ids of the adjusted points, ascending (CV_32S).
@param adjustedPoints N x 3 CV_64F.
@param pointSigmas N x 3 CV_64F standard deviations (zeros when precisions are off or failed).
@param report see BundleReport.
@param options see BundleOptions.
@return sigma0 (pixels).
Throws cv::Exception (StsBadArg and the like) naming the argument and value on bad input, and
StsNotImplemented when the module was built without Ceres. The inputs are never modified.
*/
CV_EXPORTS_W double adjustBundle(
    InputArray observations, const std::vector<InteriorOrientation>& cameras,
    InputArray controlPoints, const std::vector<BlockImage>& approximations, InputArray pointIds,
    InputArray points, CV_OUT std::vector<InteriorOrientation>& calibrated,
    CV_OUT std::vector<BundleImage>& images, OutputArray adjustedPointIds,
    OutputArray adjustedPoints, OutputArray pointSigmas, CV_OUT BundleReport& report,
    const BundleOptions& options = BundleOptions());

//! @}

}  // namespace resection
}  // namespace cv

#endif  // OPENCV_RESECTION_BUNDLE_HPP
