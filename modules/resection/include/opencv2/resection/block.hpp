// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Conventions, stated once:
//  - Observations: rows (image index, point id, x, y) in pixels of the image as measured, x right,
//    y down, origin at the top-left corner of the image (cv::FileStorage block files use the same).
//  - Orientation of a photograph (OpenCV): x_cam = R (X - C), R world -> camera, camera x right,
//    y down, z forward; C the projection centre. rvec/tvec of OpenCV: Rodrigues(R), t = -R C.
//  - Angles: rotationToAngles() of angles.hpp applied to M = R^T F (F = diag(1, -1, -1)), the
//    photogrammetric camera -> object rotation of Hattori & Seki 4.(3); radians in the API.
//  - Frames (the datum): without control points the model frame of the paper (4.(1)): origin at
//    the projection centre of the reference model's left photograph, axes those of its
//    photogrammetric camera frame (x right, y up, z backwards), base of the reference model = 1.
//    With >= 3 control points in the block: the control-point frame, through the absolute
//    orientation (3D similarity with scale) of the unified model.
//  - Uncalibrated cameras: the principal point is taken at the image centre and the distortion as
//    zero; only the nominal principal distance is used. Systematic image errors of tens of pixels
//    stay in the residuals, which the robust steps tolerate (BlockOptions::inlierThreshold).
#ifndef OPENCV_RESECTION_BLOCK_HPP
#define OPENCV_RESECTION_BLOCK_HPP

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace cv {
namespace resection {

//! @addtogroup resection_block
//! @{

//! How a photograph got its orientation.
enum BlockRoute
{
    BLOCK_ROUTE_NONE = 0,       //!< not oriented (BlockImage::reason says why)
    BLOCK_ROUTE_REFERENCE = 1,  //!< a photograph of the reference model (relative orientation)
    BLOCK_ROUTE_MODEL_CONNECTION = 2,  //!< independent model with an oriented photograph, connected
    BLOCK_ROUTE_RESECTION = 3          //!< space resection (Zeng-Wang P3P RANSAC) on model points
};

//! The datum of the result.
enum BlockDatum
{
    BLOCK_DATUM_MODEL = 0,   //!< model frame of the reference model (no or too few control points)
    BLOCK_DATUM_CONTROL = 1  //!< control-point frame (absolute orientation, >= 3 control points)
};

//! A camera as the user knows it before calibration.
struct CV_EXPORTS_W_SIMPLE BlockCamera
{
    CV_WRAP BlockCamera();
    CV_PROP_RW Size imageSize;  //!< pixels; its centre is the principal point of the approximations
    /** Pixel size (x, y) in mm; (0, 0) when unknown: principalDistance is then in pixels. */
    CV_PROP_RW Vec2d pixelSize;
    /** Nominal principal distance (focal length), mm when pixelSize is given, else pixels. */
    CV_PROP_RW double principalDistance;
    /** Principal point in pixels when it is known; (-1, -1) (default): the image centre
    (imageSize / 2, in the pixel convention of the observations). */
    CV_PROP_RW Point2d principalPoint;
};

//! Options of orientBlock().
struct CV_EXPORTS_W_SIMPLE BlockOptions
{
    CV_WRAP BlockOptions();
    /** Photographs (image indices) of the reference model; (-1, -1): chosen automatically, the
    first of the 4 pairs with the most common points whose model is not a weak link (convergence
    angle below maxConvergenceDeg) and has a median intersection angle of 3 degrees or more
    (doc/block_orientation.md). */
    CV_PROP_RW Vec2i referencePair;
    /** Connection order given by the caller: image indices in the order they join the block, after
    the reference pair; empty: automatic (the unoriented photograph with the most points already
    in the model next; ties by index). */
    CV_PROP_RW std::vector<int> order;
    /** Routes a photograph may take: 0 (default) both, the better fit kept (the independent model
    is then formed only when the resection fails or leaves over 10 % of the model points the
    photograph sees unexplained); BLOCK_ROUTE_MODEL_CONNECTION only (the paper's procedure);
    BLOCK_ROUTE_RESECTION only. */
    CV_PROP_RW int routes;
    //! Fewest common points of an independent model (eight-point method: >= 8).
    CV_PROP_RW int minCommonPoints;
    //! Fewest model points for a resection or the connection of a model (>= 4).
    CV_PROP_RW int minModelPoints;
    /** Weak links: pairs whose convergence angle (between the optical axes) exceeds this are not
    used as independent models (the paper: unstable near 90 degrees). Degrees, in (0, 180). */
    CV_PROP_RW double maxConvergenceDeg;
    /** Fewest degrees between two rays for a point to be intersected from them. */
    CV_PROP_RW double minIntersectionAngleDeg;
    /** Inlier threshold of the robust steps, pixels; <= 0: 1 % of the image diagonal (uncorrected
    distortion of an uncalibrated camera reaches tens of pixels). */
    CV_PROP_RW double inlierThreshold;
    /** Samples drawn at most by each RANSAC of the procedure (relative orientations, resections);
    default 1000: an outlier-free eight-point sample is then drawn with probability 0.98 at 50 %
    outliers, 0.9999 at 40 %. The bound keeps a hopeless block (mostly blunders) from running
    long: each pair or photograph costs at most this many samples. */
    CV_PROP_RW int ransacIterations;
    //! Seed of every RANSAC of the procedure (same seed, same result on every platform).
    CV_PROP_RW int64 seed;
    //! Rounds of re-resection and re-intersection of the whole block after the last photograph.
    CV_PROP_RW int refinementRounds;
    //! Order of the angles: ANGLE_ORDER_ADAPTIVE (the paper's rule) or a fixed AngleOrder.
    CV_PROP_RW int angleOrder;
    //! Print progress to stderr.
    CV_PROP_RW bool verbose;
};

//! The approximation of one photograph.
struct CV_EXPORTS_W_SIMPLE BlockImage
{
    CV_WRAP BlockImage();
    CV_PROP_RW bool oriented;   //!< false: R, centre, angles are zero; reason says why
    CV_PROP_RW Matx33d R;       //!< world -> camera (OpenCV), see the conventions
    CV_PROP_RW Vec3d centre;    //!< projection centre in the datum frame
    CV_PROP_RW Vec3d angles;    //!< (Omega, Phi, Kappa), radians, in angleOrder (angles.hpp)
    CV_PROP_RW int angleOrder;  //!< the AngleOrder used
    CV_PROP_RW int route;       //!< BlockRoute
    //! The photograph it was connected to (BLOCK_ROUTE_MODEL_CONNECTION, REFERENCE), else -1.
    CV_PROP_RW int partner;
    CV_PROP_RW double rmsError;     //!< RMS reprojection error over its inlier points, pixels
    CV_PROP_RW int observations;    //!< its observations
    CV_PROP_RW int inliers;         //!< of them, within inlierThreshold of the final block
    CV_PROP_RW std::string reason;  //!< why it is not oriented (empty when oriented)
};

//! Report of orientBlock().
struct CV_EXPORTS_W_SIMPLE BlockReport
{
    CV_WRAP BlockReport();
    CV_PROP_RW int datum;               //!< BlockDatum
    CV_PROP_RW Vec2i referencePair;     //!< the reference model used
    CV_PROP_RW std::vector<int> order;  //!< image indices in the order they were oriented
    /** Per connected model (in order): RMS of the 3D similarity of the independent model onto the
    unified model over their common points, in datum units; -1 for resections. */
    CV_PROP_RW std::vector<double> connectionRms;
    CV_PROP_RW double imageRms;         //!< RMS reprojection error over all inliers, pixels
    CV_PROP_RW double inlierThreshold;  //!< the threshold used, pixels
    //! Absolute orientation onto the control points (BLOCK_DATUM_CONTROL): scale, RMS (object units).
    CV_PROP_RW double controlScale;
    CV_PROP_RW double controlRms;
    CV_PROP_RW int controlPoints;                //!< control points used
    CV_PROP_RW bool controlReflection;           //!< the best fit onto the control was a reflection
    CV_PROP_RW std::vector<int> unoriented;      //!< image indices not oriented
    CV_PROP_RW std::vector<int> unplacedPoints;  //!< point ids with < 2 usable rays
    CV_PROP_RW double seconds;                   //!< wall time of the procedure
};

/** @brief Orients a whole block of photographs from its image points, without approximate values
(Hattori & Seki 4.: independent models, their connection, absolute orientation, adaptive angles).

A reference model (relative orientation, eight-point method with RANSAC) starts the unified model;
every other photograph joins it by whichever route fits it better: as an independent model with an
oriented photograph, connected by a 3D similarity through the common points, or by a space
resection (Zeng-Wang P3P RANSAC) on the points already in the model; new points are intersected.
The route of each photograph and its residual are reported. On a planar target the eight-point
system is rank-deficient: the candidate solutions of the reference model are told apart by a third
photograph (the one that fits best by resection decides).

@param observations N x 4 (or N x 1 4-channel) rows (image index, point id, x, y), pixels; CV_32F
or CV_64F; image index in [0, number of photographs), point ids integers; one row per image and
point (a duplicate is rejected, naming both rows).
@param cameras one BlockCamera for every photograph, or one for all (the number of photographs is
then the largest image index + 1; a photograph without observations is reported unoriented).
@param controlPoints M x 4 rows (id, X, Y, Z), or empty: model datum. Control points that the block
does not place (fewer than 2 rays) are listed in the report and not used; fewer than 3 used: model
datum.
@param images per photograph (index = image index), its approximation or why there is none.
@param pointIds ids of the placed points (>= 2 rays), ascending.
@param points their coordinates, Nx3 CV_64F, in the datum frame.
@param rays their numbers of rays (observations within the inlier threshold), CV_32S.
@param report see BlockReport.
@param options see BlockOptions.
@return the number of oriented photographs.
*/
CV_EXPORTS_W int orientBlock(InputArray observations, const std::vector<BlockCamera>& cameras,
                             InputArray controlPoints, CV_OUT std::vector<BlockImage>& images,
                             OutputArray pointIds, OutputArray points, OutputArray rays,
                             CV_OUT BlockReport& report,
                             const BlockOptions& options = BlockOptions());

//! @}

}  // namespace resection
}  // namespace cv

#endif  // OPENCV_RESECTION_BLOCK_HPP
