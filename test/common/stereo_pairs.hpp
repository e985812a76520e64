// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
//
// The one seeded generator of synthetic stereo pairs for the relative orientation, shared by the
// tests and the benchmarks. Header-only; no global state: every pair is a pure function of
// (options, seed, index), drawn from its own Rng (p3p_instances.hpp) seeded by mixing the numbers,
// so any pair can be regenerated from the triple printed in a failure report.
//
// Conventions (those of opencv2/resection/relative_orientation.hpp and test/data/examples_ro_p4p.json):
//  - Camera: c = 45 mm (PairOptions::cMm), 1 px = 10 um, format 56 x 42 mm (5600 x 4200 px),
//    K = [[c / 0.01, 0, 2800], [0, c / 0.01, 2100], [0, 0, 1]] (4500 px for 45 mm), no distortion.
//  - Image coordinates (x, y) in mm, principal-point origin, y UP; pixels u = cx + x / 0.01,
//    v = cy - y / 0.01.
//  - Model: left camera at the origin, right camera at (1, 0, 0) (B = 1), m = [phi1][kappa1],
//    n = [omega2][phi2][kappa2] (eq. 13, passive elementary rotations); the cameras look along -Z.
//    A model point P is seen at u1 ~ m^T P, u2 ~ n^T (P - (1, 0, 0)), u = (x, y, -c).
//  - OpenCV truth: R = F n^T m F, t = -F n^T (1, 0, 0)^T (unit), F = diag(1, -1, -1).
//
// Scenes (every point is visible in both formats, in front of both cameras):
//  - Volume:     depths Z in [-3.2, -1.5] (a deep scene, as ro_00 of the shared examples)
//  - Flat:       Z = -2.5 +- 0.125 (relief 10 % of the distance)
//  - NearPlanar: Z = -2.5 +- 0.0125 (relief 1 %)
//  - Planar:     every point on one plane through (0.5, 0, -2.5), tilted by up to 20 degrees
//  - Paper:      Hattori & Seki's weak configuration (5.(1)): 1.5 m base, 5 m x 5 m x 0.5 m target
//                field at about 2.5 m, 50 % overlap: in base units Z = -1.67 +- 0.167, so the
//                45 mm images overlap by half. Near-vertical photography is maxAngleDeg = 3.
// Angles are uniform in +-maxAngleDeg (each of the five). Noise: Gaussian, sigma noisePx pixels
// per coordinate, on both images. Outliers: round(outlierFraction * points) correspondences get a
// uniformly random image-2 point in the format (inlier[i] = 0).
#ifndef RESECTION_TEST_STEREO_PAIRS_HPP
#define RESECTION_TEST_STEREO_PAIRS_HPP

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <opencv2/core.hpp>

#include <cmath>
#include <cstdint>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "p3p_instances.hpp"  // Rng, splitmix64, angleBetween, rotationAngleBetween

namespace resection_test {
namespace stereo {

enum class Scene
{
    Volume,
    Flat,
    NearPlanar,
    Planar,
    Paper
};

inline const char* sceneName(Scene s)
{
    switch (s)
    {
    case Scene::Volume: return "Volume";
    case Scene::Flat: return "Flat";
    case Scene::NearPlanar: return "NearPlanar";
    case Scene::Planar: return "Planar";
    case Scene::Paper: return "Paper";
    }
    return "?";
}

struct PairOptions
{
    Scene scene = Scene::Volume;
    int points = 20;
    double maxAngleDeg = 30.0;  //!< Paper scene: 3 degrees is the paper's near-vertical setting
    double noisePx = 0.0;
    double outlierFraction = 0.0;
    double cMm = 45.0;  //!< principal distance (a long one is a narrow lens)
    //! Depths of the scene times this (with cMm / 45 a narrow lens keeps the overlap).
    double distanceScale = 1.0;
};

constexpr double kPixel = 0.01;  //!< mm per pixel
constexpr double kHalfW = 28.0;  //!< half format width, mm
constexpr double kHalfH = 21.0;  //!< half format height, mm
constexpr double kCx = 2800.0, kCy = 2100.0;

//! [phi1][kappa1] (eq. 13-1), written out independently of the library.
inline Eigen::Matrix3d leftRotation(double phi, double kappa)
{
    Eigen::Matrix3d P, K;
    P << std::cos(phi), 0, -std::sin(phi), 0, 1, 0, std::sin(phi), 0, std::cos(phi);
    K << std::cos(kappa), std::sin(kappa), 0, -std::sin(kappa), std::cos(kappa), 0, 0, 0, 1;
    return P * K;
}

//! [omega2][phi2][kappa2] (eq. 13-2).
inline Eigen::Matrix3d rightRotation(double omega, double phi, double kappa)
{
    Eigen::Matrix3d W;
    W << 1, 0, 0, 0, std::cos(omega), std::sin(omega), 0, -std::sin(omega), std::cos(omega);
    return W * leftRotation(phi, kappa);
}

inline Eigen::Matrix3d flip() { return Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal(); }

struct StereoPair
{
    PairOptions options;
    std::uint64_t seed = 0, index = 0;
    Eigen::Matrix<double, 5, 1> angles;  //!< true (phi1, kappa1, omega2, phi2, kappa2), radians
    Eigen::Matrix3d m, n;                //!< true rotations of eq. 13
    Eigen::Vector3d base;  //!< true unit base in the left photogrammetric frame (m^T e1)
    Eigen::Matrix3d R;     //!< OpenCV truth, x2 = R x1 + t
    Eigen::Vector3d t;
    Eigen::Vector3d planeNormal = Eigen::Vector3d::Zero();  //!< Planar scene only
    std::vector<Eigen::Vector3d> model;                     //!< model points (B = 1)
    std::vector<Eigen::Vector2d> x1, x2;  //!< measured image coordinates, mm (noise, outliers)
    std::vector<Eigen::Vector2d> x1True, x2True;  //!< noise-free, mm
    std::vector<int> inlier;                      //!< 1 inlier, 0 outlier

    int size() const { return static_cast<int>(x1.size()); }
    double c() const { return options.cMm; }           //!< principal distance, mm
    double f() const { return options.cMm / kPixel; }  //!< focal length, pixels
    cv::Matx33d K() const { return cv::Matx33d(f(), 0, kCx, 0, f(), kCy, 0, 0, 1); }
    static cv::Point2d pixel(const Eigen::Vector2d& mm)
    {
        return {kCx + mm.x() / kPixel, kCy - mm.y() / kPixel};
    }
    std::vector<cv::Point2d> pixels1() const { return toPixels(x1); }
    std::vector<cv::Point2d> pixels2() const { return toPixels(x2); }
    std::vector<cv::Point2d> mm1() const { return toPoints(x1); }
    std::vector<cv::Point2d> mm2() const { return toPoints(x2); }
    //! Unit bearings in the OpenCV camera frames (for OpenGV): F (x, y, -c) / |.|.
    std::vector<Eigen::Vector3d> bearings(int image) const
    {
        std::vector<Eigen::Vector3d> b;
        for (const Eigen::Vector2d& p : image == 1 ? x1 : x2)
            b.push_back((flip() * Eigen::Vector3d(p.x(), p.y(), -c())).normalized());
        return b;
    }

    std::string describe() const
    {
        std::ostringstream os;
        os << std::setprecision(17) << "scene=" << sceneName(options.scene)
           << " points=" << options.points << " maxAngleDeg=" << options.maxAngleDeg
           << " noisePx=" << options.noisePx << " outliers=" << options.outlierFraction
           << " cMm=" << options.cMm << " distanceScale=" << options.distanceScale
           << " seed=" << seed << " index=" << index
           << " angles(deg)=" << (angles * 180.0 / M_PI).transpose();
        return os.str();
    }

private:
    static std::vector<cv::Point2d> toPixels(const std::vector<Eigen::Vector2d>& v)
    {
        std::vector<cv::Point2d> out;
        for (const Eigen::Vector2d& p : v)
            out.push_back(pixel(p));
        return out;
    }
    static std::vector<cv::Point2d> toPoints(const std::vector<Eigen::Vector2d>& v)
    {
        std::vector<cv::Point2d> out;
        for (const Eigen::Vector2d& p : v)
            out.emplace_back(p.x(), p.y());
        return out;
    }
};

namespace detail {

inline bool inFormat(const Eigen::Vector2d& p)
{
    return std::abs(p.x()) <= kHalfW && std::abs(p.y()) <= kHalfH;
}

// Image coordinates (mm) of the camera ray r (camera frame) with r_z < 0; false behind the camera.
inline bool project(const Eigen::Vector3d& r, double c, Eigen::Vector2d& p)
{
    if (!(r.z() < 0.0))
        return false;
    p = Eigen::Vector2d(-c * r.x() / r.z(), -c * r.y() / r.z());
    return true;
}

}  // namespace detail

/** One stereo pair. Throws std::runtime_error when the rejection sampling fails (not for the
documented scenes and angle ranges). */
inline StereoPair makePair(const PairOptions& options, std::uint64_t seed, std::uint64_t index)
{
    Rng rng(splitmix64(seed ^ splitmix64(index + 0x51ED5EEDull) ^
                       (static_cast<std::uint64_t>(options.scene) << 56)));
    StereoPair sp;
    sp.options = options;
    sp.seed = seed;
    sp.index = index;
    const double deg = M_PI / 180.0;
    const bool paper = options.scene == Scene::Paper;
    const double zMid = paper ? -2.5 / 1.5 : -2.5;
    double zHalf = 0.0;
    switch (options.scene)
    {
    case Scene::Volume: zHalf = 0.85; break;
    case Scene::Flat: zHalf = 0.125; break;
    case Scene::NearPlanar: zHalf = 0.0125; break;
    case Scene::Planar: zHalf = 0.0; break;
    case Scene::Paper: zHalf = 0.25 / 1.5; break;
    }
    const double zCentre = (options.scene == Scene::Volume ? -2.35 : zMid) * options.distanceScale;
    zHalf *= options.distanceScale;
    const Eigen::Vector3d e1 = Eigen::Vector3d::UnitX();
    for (int attempt = 0; attempt < 1000; ++attempt)
    {
        for (int k = 0; k < 5; ++k)
            sp.angles[k] = rng.uniform(-options.maxAngleDeg, options.maxAngleDeg) * deg;
        sp.m = leftRotation(sp.angles[0], sp.angles[1]);
        sp.n = rightRotation(sp.angles[2], sp.angles[3], sp.angles[4]);
        const Eigen::Vector3d planePoint(0.5, 0.0, zMid * options.distanceScale);
        if (options.scene == Scene::Planar)
        {
            const double tilt = rng.uniform(0.0, 20.0) * deg, az = rng.uniform(0.0, 2.0 * M_PI);
            sp.planeNormal = Eigen::Vector3d(std::sin(tilt) * std::cos(az),
                                             std::sin(tilt) * std::sin(az), std::cos(tilt));
        }
        sp.model.clear();
        sp.x1True.clear();
        sp.x2True.clear();
        int tries = 0;
        while (static_cast<int>(sp.model.size()) < options.points && tries < 400 * options.points)
        {
            ++tries;
            // A point uniform in the left format, on the scene surface.
            const Eigen::Vector2d p1(rng.uniform(-kHalfW, kHalfW), rng.uniform(-kHalfH, kHalfH));
            const Eigen::Vector3d d = sp.m * Eigen::Vector3d(p1.x(), p1.y(), -options.cMm);
            double lambda;
            if (options.scene == Scene::Planar)
            {
                const double den = sp.planeNormal.dot(d);
                if (std::abs(den) < 1e-12)
                    continue;
                lambda = sp.planeNormal.dot(planePoint) / den;
            }
            else
            {
                if (!(d.z() < 0.0))
                    continue;
                lambda = (zCentre + rng.uniform(-zHalf, zHalf)) / d.z();
            }
            if (!(lambda > 0.0))
                continue;
            const Eigen::Vector3d P = lambda * d;
            if (P.norm() > 20.0 * options.distanceScale)
                continue;
            Eigen::Vector2d p1b, p2;
            if (!detail::project(sp.m.transpose() * P, options.cMm, p1b) ||
                !detail::project(sp.n.transpose() * (P - e1), options.cMm, p2) ||
                !detail::inFormat(p2))
                continue;
            sp.model.push_back(P);
            sp.x1True.push_back(p1b);
            sp.x2True.push_back(p2);
        }
        if (static_cast<int>(sp.model.size()) < options.points)
            continue;  // too little overlap for these angles: draw new ones
        sp.base = sp.m.transpose() * e1;
        sp.R = flip() * sp.n.transpose() * sp.m * flip();
        sp.t = -(flip() * sp.n.transpose() * e1);
        sp.x1 = sp.x1True;
        sp.x2 = sp.x2True;
        const double sigma = options.noisePx * kPixel;
        if (sigma > 0.0)
            for (int i = 0; i < options.points; ++i)
            {
                sp.x1[i] += sigma * Eigen::Vector2d(rng.normal(), rng.normal());
                sp.x2[i] += sigma * Eigen::Vector2d(rng.normal(), rng.normal());
            }
        sp.inlier.assign(options.points, 1);
        const int outliers =
            static_cast<int>(std::lround(options.outlierFraction * options.points));
        for (int k = 0; k < outliers;)
        {
            const int i = static_cast<int>(rng.bits() % static_cast<std::uint64_t>(options.points));
            if (!sp.inlier[i])
                continue;
            sp.inlier[i] = 0;
            sp.x2[i] = Eigen::Vector2d(rng.uniform(-kHalfW, kHalfW), rng.uniform(-kHalfH, kHalfH));
            ++k;
        }
        return sp;
    }
    throw std::runtime_error("stereo_pairs: rejection sampling failed for " +
                             std::string(sceneName(options.scene)));
}

// ---- errors ------------------------------------------------------------------------------------

//! Rotation error (radians) of an estimate R (x2 = R x1 + t) against the pair's truth.
inline double rotationError(const StereoPair& sp, const Eigen::Matrix3d& R)
{
    return rotationAngleBetween(R, sp.R);
}

//! Angle (radians) between an estimated translation direction and the true one.
inline double baseError(const StereoPair& sp, const Eigen::Vector3d& t)
{
    return angleBetween(t, sp.t);
}

}  // namespace stereo
}  // namespace resection_test

#endif
