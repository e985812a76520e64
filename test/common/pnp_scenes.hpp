// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
//
// The seeded generator of robust-PnP scenes (many 3D-2D correspondences, a known share of them
// outliers) shared by test/test_pnp_ransac*.cpp and perf/perf_pnp_ransac.cpp. Header-only, no global
// state: a scene is a pure function of its SceneSpec, drawn from its own resection_test::Rng (the
// platform-independent conversions of p3p_instances.hpp) seeded by splitmix64 of the spec, so any
// scene can be regenerated from the spec printed in a failure report.
//
// The recipe (makePnPScene):
//  - camera K = [800 0 320; 0 800 240; 0 0 1], image 640 x 480 pixels, no distortion;
//  - true pose: R uniform on SO(3), station C uniform in [-5, 5]^3, t = -R C;
//  - every point: a pixel uniform in the image, a depth z uniform in [zmin, zmax] (default 2..10),
//    back-projected and mapped to the object frame, X = R^T (z K^-1 (u, v, 1) - t). So all object
//    points are real points in front of the camera, inside the field of view;
//  - exactly round(inlierRatio * n) of them (a seeded random subset) are inliers: their observed
//    pixel is the exact projection plus N(0, noise^2) per coordinate;
//  - the others are outliers: their observed pixel is drawn uniformly in the image, independently
//    of the true projection (a wrong match). A few of them may by chance land within a threshold of
//    their true projection; isInlier marks the recipe, not that coincidence.
#ifndef RESECTION_TEST_PNP_SCENES_HPP
#define RESECTION_TEST_PNP_SCENES_HPP

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "p3p_instances.hpp"

namespace resection_test {

struct SceneSpec
{
    std::uint64_t seed = 0;
    int points = 3000;
    double inlierRatio = 0.5;  //!< in [0, 1]
    double noise = 0.15;       //!< standard deviation of the inlier pixel noise, per coordinate
    double zmin = 2.0, zmax = 10.0;
};

struct PnPScene
{
    SceneSpec spec;
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  //!< true rotation, object -> OpenCV camera
    Eigen::Vector3d t = Eigen::Vector3d::Zero();      //!< x_cam = R X + t
    Eigen::Vector3d C = Eigen::Vector3d::Zero();      //!< station
    cv::Matx33d K{800, 0, 320, 0, 800, 240, 0, 0, 1};
    cv::Size imageSize{640, 480};
    std::vector<cv::Point3d> objectPoints;
    std::vector<cv::Point2d> imagePoints;  //!< observed pixels (noisy inliers, random outliers)
    std::vector<cv::Point2d> truePixels;   //!< exact projections of objectPoints
    std::vector<char> isInlier;
    std::vector<int> trueInliers;  //!< indices with isInlier, ascending

    cv::Vec3d rvec() const
    {
        const Eigen::AngleAxisd aa(R);
        const Eigen::Vector3d r = aa.angle() * aa.axis();
        return {r.x(), r.y(), r.z()};
    }
    cv::Vec3d tvec() const { return {t.x(), t.y(), t.z()}; }
};

inline std::string describe(const SceneSpec& s)
{
    std::ostringstream os;
    os << "scene{seed=" << s.seed << ", points=" << s.points << ", inlierRatio=" << s.inlierRatio
       << ", noise=" << s.noise << " px, z=[" << s.zmin << ", " << s.zmax << "]}";
    return os.str();
}

inline PnPScene makePnPScene(const SceneSpec& spec)
{
    PnPScene sc;
    sc.spec = spec;
    const std::uint64_t ratioBits = static_cast<std::uint64_t>(std::llround(spec.inlierRatio * 1e6));
    Rng rng(splitmix64(splitmix64(splitmix64(spec.seed ^ 0x504E5053ull) +
                                  static_cast<std::uint64_t>(spec.points)) +
                       ratioBits));
    sc.R = rng.rotation();
    sc.C = Eigen::Vector3d(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
    sc.t = -sc.R * sc.C;
    const int n = spec.points;
    const double fx = sc.K(0, 0), fy = sc.K(1, 1), cx = sc.K(0, 2), cy = sc.K(1, 2);
    const double W = sc.imageSize.width, H = sc.imageSize.height;

    // The inlier subset: a seeded Fisher-Yates shuffle (our own, platform-independent).
    const int nin = std::clamp(static_cast<int>(std::lround(spec.inlierRatio * n)), 0, n);
    std::vector<int> order(static_cast<size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    for (int i = n - 1; i > 0; --i)
        std::swap(order[static_cast<size_t>(i)],
                  order[static_cast<size_t>(rng.bits() % static_cast<std::uint64_t>(i + 1))]);
    sc.isInlier.assign(static_cast<size_t>(n), 0);
    for (int k = 0; k < nin; ++k)
        sc.isInlier[static_cast<size_t>(order[static_cast<size_t>(k)])] = 1;

    sc.objectPoints.resize(static_cast<size_t>(n));
    sc.imagePoints.resize(static_cast<size_t>(n));
    sc.truePixels.resize(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
    {
        const double u = rng.uniform(0.0, W), v = rng.uniform(0.0, H);
        const double z = rng.uniform(spec.zmin, spec.zmax);
        const Eigen::Vector3d Pc((u - cx) / fx * z, (v - cy) / fy * z, z);
        const Eigen::Vector3d X = sc.R.transpose() * (Pc - sc.t);
        sc.objectPoints[static_cast<size_t>(i)] = cv::Point3d(X.x(), X.y(), X.z());
        // The projection of the stored object point (so that a noise-free inlier is exact).
        const Eigen::Vector3d xc = sc.R * X + sc.t;
        const cv::Point2d p(fx * xc.x() / xc.z() + cx, fy * xc.y() / xc.z() + cy);
        sc.truePixels[static_cast<size_t>(i)] = p;
        if (sc.isInlier[static_cast<size_t>(i)])
        {
            const double du = spec.noise * rng.normal(), dv = spec.noise * rng.normal();
            sc.imagePoints[static_cast<size_t>(i)] = cv::Point2d(p.x + du, p.y + dv);
            sc.trueInliers.push_back(i);
        }
        else
        {
            const double ou = rng.uniform(0.0, W), ov = rng.uniform(0.0, H);
            sc.imagePoints[static_cast<size_t>(i)] = cv::Point2d(ou, ov);
        }
    }
    return sc;
}

// ------------------------------------------------------------------------------------------------
// Evaluation helpers (rvec/tvec as any 3-element CV_32F/CV_64F array)
// ------------------------------------------------------------------------------------------------

inline Eigen::Vector3d eigenVector3(const cv::Mat& m)
{
    cv::Mat d;
    m.reshape(1, static_cast<int>(m.total() * m.channels())).convertTo(d, CV_64F);
    return Eigen::Vector3d(d.at<double>(0), d.at<double>(1), d.at<double>(2));
}

//! Rotation angle (radians) between the rotation of rvec and the scene's true rotation.
inline double rotationErrorOf(const PnPScene& sc, const Eigen::Vector3d& rvec)
{
    return rotationAngleBetween(rotationFromRvec(rvec), sc.R);
}

//! Pixel reprojection error of point i under (rvec, tvec); +inf behind the camera. Computed here
//! in double, independently of the code under test (no distortion, K of the scene).
inline double reprojectionErrorOf(const PnPScene& sc, const Eigen::Matrix3d& R,
                                  const Eigen::Vector3d& t, int i)
{
    const cv::Point3d& P = sc.objectPoints[static_cast<size_t>(i)];
    const Eigen::Vector3d xc = R * Eigen::Vector3d(P.x, P.y, P.z) + t;
    if (!(xc.z() > 0.0))
        return std::numeric_limits<double>::infinity();
    const double u = sc.K(0, 0) * xc.x() / xc.z() + sc.K(0, 1) * xc.y() / xc.z() + sc.K(0, 2);
    const double v = sc.K(1, 1) * xc.y() / xc.z() + sc.K(1, 2);
    const cv::Point2d& q = sc.imagePoints[static_cast<size_t>(i)];
    return std::hypot(u - q.x, v - q.y);
}

//! The bearing (unit ray, OpenCV camera frame) of the observed pixel i.
inline Eigen::Vector3d observedBearing(const PnPScene& sc, int i)
{
    const cv::Point2d& q = sc.imagePoints[static_cast<size_t>(i)];
    const double y = (q.y - sc.K(1, 2)) / sc.K(1, 1);
    const double x = (q.x - sc.K(0, 2) - sc.K(0, 1) * y) / sc.K(0, 0);
    return Eigen::Vector3d(x, y, 1.0).normalized();
}

}  // namespace resection_test

#endif
