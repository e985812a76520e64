// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
//
// The one seeded generator of synthetic twin P4P problems (Grafarend & Shan 1997) shared by
// test/test_twin_p4p*.cpp and perf/perf_twin_p4p.cpp. Header-only, no global state: a scene is a
// pure function of (geometry, seed, index, options), drawn from its own std::mt19937_64 (the Rng of
// p3p_instances.hpp) seeded by mixing the three numbers.
//
// Conventions:
//  - OpenCV camera frame (x right, y down, z forward): x_cam = R X + t, t = -R C.
//  - Photogrammetric image coordinates (x, y) = (u - cx, -(v - cy)), principal distance f = fx = fy.
//  - Theodolite: R maps object to instrument frame (levelled: a rotation about z by the azimuth of
//    the zero mark); direction (alpha, beta) = (atan2(y, x), atan2(z, hypot(x, y))) of R (X - C).
//
// Geometries (see makeTwinScene):
//  - CloseRange: known and unknown points in a 4 m cube, two cameras 8-12 m away with a base of
//    0.3-0.6 of the distance, f_l != f_r in 800-2000 px.
//  - Aerial: vertical photography with 60 % forward overlap: f = 10000 px, a 15000 px square
//    format (a 152 mm / 230 mm camera at 15.3 um), base = 0.4 of the ground coverage, small
//    tilts, terrain relief 5 % of the flying height; the four known points near the corners of the
//    overlap (so the known tetrahedron is flat, as in practice), P3 P4 a diagonal unless
//    edgeAlongBase.
//  - Theodolite: two levelled stations 30-60 m apart, points 20-80 m away, above, below or across
//    the horizon of the stations.
#ifndef RESECTION_TEST_TWIN_P4P_SCENES_HPP
#define RESECTION_TEST_TWIN_P4P_SCENES_HPP

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "p3p_instances.hpp"

namespace resection_test {

enum class TwinGeometry
{
    CloseRange,
    Aerial,
    Theodolite
};

inline const char* twinGeometryName(TwinGeometry g)
{
    switch (g)
    {
    case TwinGeometry::CloseRange: return "close-range";
    case TwinGeometry::Aerial: return "aerial";
    case TwinGeometry::Theodolite: return "theodolite";
    }
    return "?";
}

struct TwinSceneOptions
{
    int unknowns = 20;  //!< number of unknown points
    //! Gaussian noise (sigma per coordinate) on every observation: pixels, or radians (Theodolite).
    double noise = 0.0;
    /** Known tetrahedron (CloseRange, Theodolite): NaN: four random points with a shape figure
    (core::tetrahedronShape) >= 0.3; >= 0: a triangle (smallest angle >= 30 deg) and the fourth
    point above it at `thickness` times the triangle's longest side (0: coplanar). Aerial: NaN keeps
    the terrain's own heights; >= 0 puts the known points on a plane tilted by that ratio. */
    double thickness = std::numeric_limits<double>::quiet_NaN();
    //! Theodolite: +1 every point above both stations' horizon, -1 below, 0 across (both signs).
    int horizon = 0;
    /** CloseRange: NaN off; >= 0 puts every unknown point at this distance (relative to the scene
    size) from the plane through the left centre spanned by the base and the known edge P3 P4, i.e.
    near the singular configuration of the paper's two-equation form (0: exactly in it). */
    double epipolarOffset = std::numeric_limits<double>::quiet_NaN();
    //! Aerial: flying height above the datum (m).
    double flyingHeight = 1000.0;
    /** Aerial: label the known points around the model's perimeter so that the edge P3 P4 runs
    along the base (parallel to every epipolar plane: the paper's form is singular for all points);
    false (default): P3 P4 is a diagonal of the model. */
    bool edgeAlongBase = false;
};

struct TwinScene
{
    TwinGeometry geometry = TwinGeometry::CloseRange;
    std::uint64_t seed = 0, index = 0;
    Eigen::Matrix<double, 3, 4> known;  //!< known points (columns)
    Eigen::Matrix3Xd unknown;           //!< unknown points (columns), the truth
    Eigen::Matrix3d R[2];               //!< object -> camera (OpenCV) / instrument frame
    Eigen::Vector3d C[2];               //!< perspective centres / stations
    Eigen::Matrix3d K[2];               //!< camera matrices (identity for Theodolite)
    //! Observations (pixels, or (alpha, beta) in radians), noisy; *True: noise-free.
    Eigen::Matrix<double, 2, 4> obsKnown[2], obsKnownTrue[2];
    Eigen::Matrix2Xd obsUnknown[2], obsUnknownTrue[2];
    double scale = 1.0;  //!< scene size: the largest distance between two known or unknown points

    Eigen::Vector3d t(int c) const { return -R[c] * C[c]; }
    //! Distance from station c to known point j.
    double distance(int c, int j) const { return (known.col(j) - C[c]).norm(); }
};

namespace twin_detail {

inline std::uint64_t mix(std::uint64_t a, std::uint64_t b, std::uint64_t c)
{
    return splitmix64(splitmix64(splitmix64(a) ^ b) ^ c);
}

//! Four random points in the box centre +- half with a shape figure >= minShape.
inline Eigen::Matrix<double, 3, 4> wellShapedTetrahedron(Rng& rng, const Eigen::Vector3d& centre,
                                                         const Eigen::Vector3d& half,
                                                         double minShape)
{
    for (int attempt = 0; attempt < 100000; ++attempt)
    {
        Eigen::Matrix<double, 3, 4> T;
        for (int k = 0; k < 4; ++k)
            for (int r = 0; r < 3; ++r)
                T(r, k) = centre[r] + half[r] * rng.uniform(-1, 1);
        // The shape figure of core::tetrahedronShape, recomputed here (tests must not trust it).
        double longest = 0.0, area = 0.0;
        for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j)
                longest = std::max(longest, (T.col(i) - T.col(j)).norm());
        for (int m = 0; m < 4; ++m)
        {
            const int a = (m + 1) % 4, b = (m + 2) % 4, d = (m + 3) % 4;
            area = std::max(area, 0.5 * (T.col(b) - T.col(a)).cross(T.col(d) - T.col(a)).norm());
        }
        const double six =
            std::abs((T.col(1) - T.col(0)).cross(T.col(2) - T.col(0)).dot(T.col(3) - T.col(0)));
        const double shape = six / (2.0 * area) / longest / std::sqrt(2.0 / 3.0);
        if (shape >= minShape)
            return T;
    }
    throw std::runtime_error("twin_p4p_scenes: no well-shaped tetrahedron");
}

/** A triangle (smallest angle >= 30 deg) in the box and a fourth point above it, at thickness times
the longest side from its plane, its foot within 0.6 circumradii of the centroid. */
inline Eigen::Matrix<double, 3, 4> flattenedTetrahedron(Rng& rng, const Eigen::Vector3d& centre,
                                                        double half, double thickness)
{
    const Eigen::Matrix3d tri = detail::randomTriangle(rng, centre, half, 30.0 * M_PI / 180.0);
    const Circumcircle cc = circumcircle(tri.col(0), tri.col(1), tri.col(2));
    double longest = 0.0;
    for (int i = 0; i < 3; ++i)
        longest = std::max(longest, (tri.col(i) - tri.col((i + 1) % 3)).norm());
    const Eigen::Vector3d g = tri.rowwise().mean();
    Eigen::Vector3d inPlane = rng.unitVector();
    inPlane -= inPlane.dot(cc.normal) * cc.normal;
    inPlane.normalize();
    Eigen::Matrix<double, 3, 4> T;
    T.leftCols<3>() = tri;
    const double sign = rng.uniform() < 0.5 ? -1.0 : 1.0;
    T.col(3) = g + 0.6 * cc.radius * std::sqrt(rng.uniform()) * inPlane +
               sign * thickness * longest * cc.normal;
    return T;
}

inline void observeCamera(TwinScene& s, int c, const Eigen::Vector3d& X, double* uv)
{
    const Eigen::Vector3d xc = s.R[c] * (X - s.C[c]);
    const Eigen::Vector3d p = s.K[c] * (xc / xc.z());
    uv[0] = p.x();
    uv[1] = p.y();
}

inline void observeTheodolite(const TwinScene& s, int c, const Eigen::Vector3d& X, double* ab)
{
    const Eigen::Vector3d d = s.R[c] * (X - s.C[c]);
    ab[0] = std::atan2(d.y(), d.x());
    ab[1] = std::atan2(d.z(), std::hypot(d.x(), d.y()));
}

//! Fill the observations (noise-free and noisy) and the scale. False: a point behind a camera.
inline bool observe(TwinScene& s, Rng& rng, double noise)
{
    const int n = static_cast<int>(s.unknown.cols());
    for (int c = 0; c < 2; ++c)
    {
        s.obsUnknown[c].resize(2, n);
        s.obsUnknownTrue[c].resize(2, n);
        for (int k = 0; k < 4 + n; ++k)
        {
            const Eigen::Vector3d X =
                k < 4 ? Eigen::Vector3d(s.known.col(k)) : Eigen::Vector3d(s.unknown.col(k - 4));
            double o[2];
            if (s.geometry == TwinGeometry::Theodolite)
                observeTheodolite(s, c, X, o);
            else
            {
                if (!((s.R[c] * (X - s.C[c])).z() > 0.0))
                    return false;
                observeCamera(s, c, X, o);
            }
            const double n0 = noise * rng.normal(), n1 = noise * rng.normal();
            if (k < 4)
            {
                s.obsKnownTrue[c].col(k) << o[0], o[1];
                s.obsKnown[c].col(k) << o[0] + n0, o[1] + n1;
            }
            else
            {
                s.obsUnknownTrue[c].col(k - 4) << o[0], o[1];
                s.obsUnknown[c].col(k - 4) << o[0] + n0, o[1] + n1;
            }
        }
    }
    s.scale = 0.0;
    Eigen::Matrix3Xd all(3, 4 + n);
    all << s.known, s.unknown;
    Eigen::Vector3d lo = all.rowwise().minCoeff(), hi = all.rowwise().maxCoeff();
    s.scale = (hi - lo).norm();
    return true;
}

inline Eigen::Matrix3d cameraK(Rng& rng, double f)
{
    Eigen::Matrix3d K;
    K << f, 0, 640 + rng.uniform(-20, 20), 0, f, 480 + rng.uniform(-20, 20), 0, 0, 1;
    return K;
}

inline Eigen::Matrix3d smallRotation(Rng& rng, double maxAngle)
{
    const Eigen::Vector3d axis = rng.unitVector();
    return Eigen::AngleAxisd(rng.uniform(-maxAngle, maxAngle), axis).toRotationMatrix();
}

inline void makeCloseRange(TwinScene& s, Rng& rng, const TwinSceneOptions& o)
{
    const Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    s.known = std::isnan(o.thickness)
                  ? wellShapedTetrahedron(rng, centre, Eigen::Vector3d(2, 2, 2), 0.3)
                  : flattenedTetrahedron(rng, centre, 2.0, o.thickness);
    // Cameras: the left one 8-12 m from the centre within 60 deg of +Z, the right one displaced
    // by a base of 0.3-0.6 times the distance, perpendicular to the left viewing direction.
    const Eigen::Vector3d dir = rng.unitInCone(60.0 * M_PI / 180.0);
    const double dist = rng.uniform(8.0, 12.0);
    s.C[0] = dir * dist;
    Eigen::Vector3d b = rng.unitVector();
    b -= b.dot(dir) * dir;
    b.normalize();
    s.C[1] = s.C[0] + rng.uniform(0.3, 0.6) * dist * b;
    for (int c = 0; c < 2; ++c)
    {
        const Eigen::Vector3d target = 0.3 * rng.unitVector();
        s.R[c] = lookAtRotation(s.C[c], target, rng.uniform(0.0, 2.0 * M_PI));
        s.K[c] = cameraK(rng, rng.uniform(800.0, 2000.0));
    }
    s.unknown.resize(3, o.unknowns);
    const bool singular = !std::isnan(o.epipolarOffset);
    const Eigen::Vector3d base = s.C[1] - s.C[0], edge = s.known.col(3) - s.known.col(2);
    const Eigen::Vector3d normal = base.cross(edge).normalized();
    for (int i = 0; i < o.unknowns; ++i)
    {
        Eigen::Vector3d X(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
        if (singular)
        {
            // The plane through C_l spanned by the base and P3 P4, plus the requested offset.
            const double side = rng.uniform() < 0.5 ? -1.0 : 1.0;
            X -= (X - s.C[0]).dot(normal) * normal;
            X += side * o.epipolarOffset * 4.0 * std::sqrt(3.0) * normal;
        }
        s.unknown.col(i) = X;
    }
}

inline void makeAerial(TwinScene& s, Rng& rng, const TwinSceneOptions& o)
{
    const double H = o.flyingHeight, f = 10000.0, format = 15000.0;
    const double G = H * format / f;  // ground coverage of one photograph
    const double B = 0.4 * G;         // 60 % forward overlap
    const double relief = 0.05 * H;
    s.C[0] =
        Eigen::Vector3d(-0.5 * B, rng.uniform(-0.01, 0.01) * B, H * (1 + rng.uniform(-0.01, 0.01)));
    s.C[1] =
        Eigen::Vector3d(0.5 * B, rng.uniform(-0.01, 0.01) * B, H * (1 + rng.uniform(-0.01, 0.01)));
    const Eigen::Matrix3d nadir = Eigen::Vector3d(1, -1, -1).asDiagonal();  // z down, y image down
    for (int c = 0; c < 2; ++c)
    {
        s.R[c] = nadir * smallRotation(rng, 2.0 * M_PI / 180.0).transpose();
        s.K[c] << f, 0, 0.5 * format + rng.uniform(-5, 5), 0, f, 0.5 * format + rng.uniform(-5, 5),
            0, 0, 1;
    }
    // The overlap: |X| <= G/2 - B/2, |Y| <= G/2 (less a margin of 5 % of G).
    const double ox = 0.5 * G - 0.5 * B - 0.05 * G, oy = 0.45 * G;
    const double tilt = std::isnan(o.thickness) ? 0.0 : o.thickness;
    const double ax = rng.uniform(-1, 1), ay = rng.uniform(-1, 1);
    // Corners of the overlap: 1 (-,-), 2 (+,+), 3 (+,-), 4 (-,+), so that the edge P3 P4 is a
    // diagonal; with edgeAlongBase 1 (-,-), 2 (+,-), 3 (+,+), 4 (-,+): P3 P4 along the base.
    const double cornerX[2][4] = {{-1, 1, 1, -1}, {-1, 1, 1, -1}};
    const double cornerY[2][4] = {{-1, 1, -1, 1}, {-1, -1, 1, 1}};
    const int labelling = o.edgeAlongBase ? 1 : 0;
    for (int k = 0; k < 4; ++k)
    {
        const double sx = cornerX[labelling][k], sy = cornerY[labelling][k];
        const double X = sx * ox * rng.uniform(0.75, 0.95), Y = sy * oy * rng.uniform(0.75, 0.95);
        const double Z = std::isnan(o.thickness) ? rng.uniform(0.0, relief)
                                                 : 0.5 * relief + tilt * (ax * X + ay * Y);
        s.known.col(k) = Eigen::Vector3d(X, Y, Z);
    }
    s.unknown.resize(3, o.unknowns);
    for (int i = 0; i < o.unknowns; ++i)
        s.unknown.col(i) =
            Eigen::Vector3d(rng.uniform(-ox, ox), rng.uniform(-oy, oy), rng.uniform(0.0, relief));
}

inline void makeTheodolite(TwinScene& s, Rng& rng, const TwinSceneOptions& o)
{
    // Stations at height 0; the points 20-80 m away, in front of the base.
    const double base = rng.uniform(30.0, 60.0);
    s.C[0] = Eigen::Vector3d(0, 0, 0);
    s.C[1] = Eigen::Vector3d(base, rng.uniform(-2, 2), 0);
    for (int c = 0; c < 2; ++c)
    {
        s.R[c] = Eigen::AngleAxisd(rng.uniform(0.0, 2.0 * M_PI), Eigen::Vector3d::UnitZ())
                     .toRotationMatrix()
                     .transpose();
        s.K[c].setIdentity();
    }
    auto height = [&]() {
        if (o.horizon > 0)
            return rng.uniform(1.0, 25.0);
        if (o.horizon < 0)
            return -rng.uniform(1.0, 25.0);
        return rng.uniform(-20.0, 20.0);
    };
    const Eigen::Vector3d centre(0.5 * base, 50.0, 0.0);
    const Eigen::Vector3d half(30.0, 25.0, 20.0);
    for (;;)
    {
        s.known = std::isnan(o.thickness) ? wellShapedTetrahedron(rng, centre, half, 0.3)
                                          : flattenedTetrahedron(rng, centre, 25.0, o.thickness);
        for (int k = 0; k < 4; ++k)
            s.known(2, k) = o.horizon == 0
                                ? s.known(2, k)
                                : (o.horizon > 0 ? 1.0 : -1.0) * (1.0 + std::abs(s.known(2, k)));
        bool across = o.horizon != 0;
        double lo = 0.0, hi = 0.0;
        for (int k = 0; k < 4; ++k)
        {
            lo = std::min(lo, s.known(2, k));
            hi = std::max(hi, s.known(2, k));
        }
        across = across || (lo < -1.0 && hi > 1.0);  // "across": the known points straddle it too
        if (across)
            break;
    }
    s.unknown.resize(3, o.unknowns);
    for (int i = 0; i < o.unknowns; ++i)
        s.unknown.col(i) = Eigen::Vector3d(centre.x() + rng.uniform(-30, 30),
                                           centre.y() + rng.uniform(-25, 25), height());
}

}  // namespace twin_detail

/** One scene. Deterministic in (geometry, seed, index, options). Throws std::runtime_error if no
valid scene was found (never happens with the documented options). */
inline TwinScene makeTwinScene(TwinGeometry geometry, std::uint64_t seed, std::uint64_t index,
                               const TwinSceneOptions& options = TwinSceneOptions())
{
    Rng rng(twin_detail::mix(seed, index, static_cast<std::uint64_t>(geometry) + 0x7715));
    for (int attempt = 0; attempt < 1000; ++attempt)
    {
        TwinScene s;
        s.geometry = geometry;
        s.seed = seed;
        s.index = index;
        switch (geometry)
        {
        case TwinGeometry::CloseRange: twin_detail::makeCloseRange(s, rng, options); break;
        case TwinGeometry::Aerial: twin_detail::makeAerial(s, rng, options); break;
        case TwinGeometry::Theodolite: twin_detail::makeTheodolite(s, rng, options); break;
        }
        if (twin_detail::observe(s, rng, options.noise))
            return s;
    }
    throw std::runtime_error("twin_p4p_scenes: no valid scene");
}

// ---- conversions to the cv:: interfaces ---------------------------------------------------------

inline std::vector<cv::Point3d> knownPointsCv(const TwinScene& s)
{
    std::vector<cv::Point3d> p;
    for (int k = 0; k < 4; ++k)
        p.emplace_back(s.known(0, k), s.known(1, k), s.known(2, k));
    return p;
}

//! Observations of the known (known = true) or unknown points in image c, noisy or noise-free.
inline std::vector<cv::Point2d> observationsCv(const TwinScene& s, int c, bool known,
                                               bool noisy = true)
{
    std::vector<cv::Point2d> p;
    if (known)
    {
        const Eigen::Matrix<double, 2, 4>& m = noisy ? s.obsKnown[c] : s.obsKnownTrue[c];
        for (int k = 0; k < 4; ++k)
            p.emplace_back(m(0, k), m(1, k));
    }
    else
    {
        const Eigen::Matrix2Xd& m = noisy ? s.obsUnknown[c] : s.obsUnknownTrue[c];
        for (int k = 0; k < m.cols(); ++k)
            p.emplace_back(m(0, k), m(1, k));
    }
    return p;
}

//! Photogrammetric image coordinates (x, y) = (u - cx, -(v - cy)) of pixels of camera c.
inline std::vector<cv::Point2d> imageCoordinatesCv(const TwinScene& s, int c,
                                                   const std::vector<cv::Point2d>& pixels)
{
    std::vector<cv::Point2d> p;
    for (const cv::Point2d& q : pixels)
        p.emplace_back(q.x - s.K[c](0, 2), -(q.y - s.K[c](1, 2)));
    return p;
}

inline cv::Matx33d cameraMatrixCv(const TwinScene& s, int c)
{
    cv::Matx33d K;
    for (int r = 0; r < 3; ++r)
        for (int q = 0; q < 3; ++q)
            K(r, q) = s.K[c](r, q);
    return K;
}

//! K [R | t] of a pose (R, t), for cv::triangulatePoints.
inline cv::Matx34d projectionMatrixCv(const Eigen::Matrix3d& K, const Eigen::Matrix3d& R,
                                      const Eigen::Vector3d& t)
{
    Eigen::Matrix<double, 3, 4> Rt;
    Rt << R, t;
    const Eigen::Matrix<double, 3, 4> P = K * Rt;
    cv::Matx34d out;
    for (int r = 0; r < 3; ++r)
        for (int q = 0; q < 4; ++q)
            out(r, q) = P(r, q);
    return out;
}

}  // namespace resection_test

#endif
