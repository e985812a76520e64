// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Valid random scenes for the fuzzer (points in front of one or two cameras, projected by a tiny
// projector of our own) and their perturbations: scale, duplicates, collinear/coplanar points,
// outliers, noise.
#ifndef RESECTION_FUZZ_SCENE_HPP
#define RESECTION_FUZZ_SCENE_HPP

#include <opencv2/core.hpp>

#include <vector>

#include "fuzz_oracle.hpp"
#include "fuzz_tape.hpp"

namespace rfuzz {

//! OpenCV pose: x_cam = R X + t.
struct Pose
{
    cv::Matx33d R;
    cv::Vec3d t;
};

//! Rotation matrix of a rotation vector (Rodrigues' formula).
cv::Matx33d rotationOf(const cv::Vec3d& rvec);
//! Rotation vector of a rotation matrix (through cv::Rodrigues).
cv::Vec3d rotationVectorOf(const cv::Matx33d& R);
//! A uniformly random rotation vector with angle below maxAngle.
cv::Vec3d randomRotationVector(Rng& rng, double maxAngle);

//! One camera of a scene: intrinsics, distortion (k1 k2 p1 p2 [k3 [k4 k5 k6]]) and pose.
struct View
{
    cv::Matx33d K = cv::Matx33d::eye();
    std::vector<double> dist;
    Pose pose;
};

//! Pixel of X seen by a view (pinhole, then the radial-tangential model); false if behind.
bool projectPixel(const View& view, const cv::Vec3d& X, cv::Point2d& pixel);

//! Scene geometry: shapes (tape byte, 16 values; 0-7 general).
enum Shape
{
    S_GENERAL = 0,
    S_COPLANAR = 8,
    S_COLLINEAR = 9,
    S_DUP_ALL = 10,
    S_DUP_SOME = 11,
    S_TINY = 12,
    S_PURE_ROTATION = 13,
    S_COPLANAR_TILTED = 14,
    S_NEAR_COLLINEAR = 15
};

//! A scene: object points seen by one or two views.
struct Scene
{
    int shape = S_GENERAL;
    double scale = 1.0;              //!< factor applied to object points and stations
    std::vector<cv::Vec3d> X;        //!< object points (scaled)
    View view[2];                    //!< poses (translations scaled)
    std::vector<cv::Point2d> px[2];  //!< pixels (noise, outliers; independent of scale)
    std::vector<bool> outlier;       //!< pixels replaced at random
    bool exactCollinear = false;     //!< collinear in exact arithmetic, unscaled
    bool exactCoplanar = false;      //!< all Z exactly 0 (any scale)
    bool coincident = false;         //!< two object points are equal
    bool identical = false;          //!< all object points are equal

    //! Object coordinates as one array (3 per point).
    std::vector<double> objectCoords() const;
    //! Pixels of a view as one array (2 per point).
    std::vector<double> pixelCoords(int v) const;
    //! Camera-frame coordinates of point i in view v.
    cv::Vec3d cameraPoint(int v, int i) const;
};

/** @brief Reads a scene description from the tape (seed, shape, scale, outliers, noise) and builds
it: n points in front of `views` (1 or 2) cameras with the given intrinsics and distortion.
`fixedPoints` leading points stay outlier-free and noise-free (the known points of the twin
P4P). Notes the choices on the call. */
Scene makeScene(Tape& t, Call& c, int n, int views, const cv::Matx33d* K,
                const std::vector<double>* dist, int fixedPoints = 0);

}  // namespace rfuzz

#endif
