// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The internals of orientBlock() (block.hpp): the tracks of the observations, the unified model
// being built, and the geometric steps of the procedure (Hattori & Seki 4.). Internal frame: any
// right-handed frame; poses x_cam = R (X - C) in OpenCV camera axes; pixels as measured.
#ifndef OPENCV_RESECTION_BLOCK_CORE_HPP
#define OPENCV_RESECTION_BLOCK_CORE_HPP

#include <opencv2/core.hpp>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "opencv2/resection/block.hpp"

namespace cv {
namespace resection {
namespace block {

struct Observation
{
    int image = 0;
    int point = 0;  //!< dense index into Tracks::pointId
    Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
};

//! The observations grouped by photograph and by point.
struct Tracks
{
    int images = 0;
    std::vector<Observation> obs;
    std::vector<std::vector<int>> ofImage;   //!< observation indices per photograph
    std::vector<std::vector<int>> ofPoint;   //!< observation indices per point
    std::vector<int> pointId;                //!< dense point index -> id, ascending
    std::vector<std::vector<int>> pointsOf;  //!< dense point indices per photograph, ascending
    int indexOf(int id) const;               //!< dense index of an id, -1 if absent
    int commonCount(int a, int b) const;     //!< points seen by both (a merge, no allocation)
};

/** Reads the N x 4 observations (image, id, x, y) for `imageCount` photographs; throws naming the
 *  row and the value for a bad layout, NaN, an image index out of range, a non-integer or
 *  out-of-range id, or a duplicate (image, id); messages start with `fn`, the public function. */
Tracks readTracks(InputArray observations, int imageCount, const char* fn = "orientBlock");

//! The approximations' camera: principal point at the image centre, no distortion, pixels.
struct Camera
{
    Matx33d K;
    double diagonal = 0;  //!< image diagonal, pixels
};

/** One Camera per photograph from the user's BlockCamera list (one per photograph, or one for all);
 *  throws naming the camera and the value for a bad size, pixel size or principal distance. */
std::vector<Camera> readCameras(const std::vector<BlockCamera>& cameras, int imageCount);

struct Pose
{
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  //!< world -> camera (OpenCV axes)
    Eigen::Vector3d C = Eigen::Vector3d::Zero();      //!< projection centre
};

//! The unified model under construction.
struct Model
{
    std::vector<char> oriented;
    std::vector<Pose> pose;
    std::vector<char> placed;
    std::vector<Eigen::Vector3d> X;
    std::vector<BlockImage> info;  //!< route, partner, reason per photograph

    Model(int images, int points);
    //! Placed points seen by photograph `image`: observation indices.
    std::vector<int> placedObservations(const Tracks& t, int image) const;
};

// ---- geometry (block_geometry.cpp) -------------------------------------------------------------

//! Reprojection error of X in pixels; +inf when X is not in front of the camera.
double reprojectionError(const Camera& cam, const Pose& pose, const Eigen::Vector3d& X,
                         const Eigen::Vector2d& pixel);

//! Unit viewing ray of a pixel, world frame.
Eigen::Vector3d worldRay(const Camera& cam, const Pose& pose, const Eigen::Vector2d& pixel);

/** Intersects point p from the oriented photographs that see it: rays closest in the least-squares
 *  sense, weighted to approximate angular errors, rays beyond `threshold` pixels dropped one at a
 *  time. Success needs >= 2 rays, all in front, two of them at least minAngle (radians) apart.
 *  @return the number of rays used (0: not placed). */
int intersectPoint(const Tracks& t, const std::vector<Camera>& cams, const Model& m, int p,
                   double threshold, double minAngle, Eigen::Vector3d& X);

//! Places (or re-places, with `all`) the points seen by the given photograph / every photograph.
void intersectPoints(const Tracks& t, const std::vector<Camera>& cams, Model& m,
                     const std::vector<int>& points, double threshold, double minAngle);

/** Space resection of photograph `image` on its placed points (Zeng-Wang P3P RANSAC, refined).
 *  @return false when it fails (reason set). */
bool resect(const Tracks& t, const Camera& cam, const Model& m, int image, const RansacParams& rp,
            int minPoints, Pose& pose, std::string& reason);

//! Observations of photograph `image` within `threshold` pixels of the model, and their RMS.
int countInliers(const Tracks& t, const Camera& cam, const Model& m, int image, const Pose& pose,
                 double threshold, double& rms);

/** Relative orientation of photographs a and b (eight-point RANSAC on the common points): the pose
 *  of b in the camera frame of a (x_b = R x_a + t, |t| = 1), candidate poses (more than one for a
 *  rank-deficient system), the common observations (pairs of observation indices) and the inliers
 *  among them. @return false (reason set) when it fails. */
struct PairOrientation
{
    std::vector<Pose> candidates;  //!< pose of b in a's frame: R, C = -R^T t
    std::vector<std::pair<int, int>> common;
    std::vector<int> inliers;  //!< indices into common
    double convergenceDeg = 0;
};
bool orientPair(const Tracks& t, const std::vector<Camera>& cams, int a, int b,
                const RansacParams& rp, int minCommon, PairOrientation& out, std::string& reason);

//! Common observations (pairs of observation indices) of photographs a and b.
std::vector<std::pair<int, int>> commonObservations(const Tracks& t, int a, int b);

/** Intersection of one point from two poses (midpoint of the common perpendicular), false when
 *  the rays are parallel or the point is behind either camera. */
bool intersectTwo(const Eigen::Vector3d& Ca, const Eigen::Vector3d& ra, const Eigen::Vector3d& Cb,
                  const Eigen::Vector3d& rb, Eigen::Vector3d& X);

}  // namespace block
}  // namespace resection
}  // namespace cv

#endif  // OPENCV_RESECTION_BLOCK_CORE_HPP
