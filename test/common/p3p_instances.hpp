// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
//
// The one seeded generator of synthetic P3P problems shared by the tests and the benchmarks.
// Header-only; no global state: every instance is a pure function of (family, seed, index[, options]),
// drawn from its own std::mt19937_64 seeded by mixing the three numbers, so any single instance can
// be regenerated from the triple printed in a failure report.
//
// Conventions (the same as opencv2/resection/p3p.hpp):
//  - OpenCV camera frame: x right, y down, z forward; x_cam = R X + t, t = -R C (C: the station,
//    i.e. the camera centre in object coordinates).
//  - Photogrammetric camera frame (Zeng & Wang): x right, y up, the camera looks along -z;
//    R_pg = F R_cv with F = diag(1, -1, -1); image point (x, y) = (u - cx, -(v - cy)) with f = fx.
//  - Points 1-3 (columns 0-2) are the P3P points, point 4 (column 3) is a check point.
//
// Every family below is a documented recipe; see makeInstance(). The families other than General
// and DangerCylinder reject configurations that are ill-conditioned for *any* P3P solver (thin
// triangles, station near the danger cylinder or near the plane of the points), so that a miss in
// them can only come from the special feature the family is built to exercise.
#ifndef RESECTION_TEST_P3P_INSTANCES_HPP
#define RESECTION_TEST_P3P_INSTANCES_HPP

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <opencv2/core.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <ostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace resection_test {

// ------------------------------------------------------------------------------------------------
// Random numbers: std::mt19937_64 with our own (platform-independent) conversions to doubles.
// ------------------------------------------------------------------------------------------------

inline std::uint64_t splitmix64(std::uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

class Rng
{
public:
    explicit Rng(std::uint64_t seed) : engine_(seed) {}

    //! Uniform in [0, 1), 53 random bits.
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    //! 10^U(log10 lo, log10 hi).
    double logUniform(double lo, double hi)
    {
        return std::pow(10.0, uniform(std::log10(lo), std::log10(hi)));
    }
    //! Standard normal (Box-Muller; the second value is discarded to keep the state simple).
    double normal()
    {
        double u1 = uniform();
        while (u1 <= 0.0)
            u1 = uniform();
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
    }
    //! Uniform on the unit sphere.
    Eigen::Vector3d unitVector()
    {
        for (;;)
        {
            Eigen::Vector3d v(normal(), normal(), normal());
            const double n = v.norm();
            if (n > 1e-6)
                return v / n;
        }
    }
    //! Uniform on SO(3): a uniform unit quaternion.
    Eigen::Matrix3d rotation()
    {
        for (;;)
        {
            Eigen::Vector4d q(normal(), normal(), normal(), normal());
            const double n = q.norm();
            if (n > 1e-6)
            {
                q /= n;
                return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
            }
        }
    }
    //! Uniform within the cone of half-angle @p halfAngle around +z (uniform in solid angle).
    Eigen::Vector3d unitInCone(double halfAngle)
    {
        const double c = uniform(std::cos(halfAngle), 1.0);
        const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
        const double phi = uniform(0.0, 2.0 * M_PI);
        return Eigen::Vector3d(s * std::cos(phi), s * std::sin(phi), c);
    }
    std::uint64_t bits() { return engine_(); }

private:
    std::mt19937_64 engine_;
};

// ------------------------------------------------------------------------------------------------
// Families and the instance
// ------------------------------------------------------------------------------------------------

enum class Family
{
    General,           //!< 75 deg FOV, depth U[0.1, 10], uniform rotation, random translation
    VerticalPlane,     //!< control points in a vertical plane of the object frame
    N1Zero,            //!< station on (or within 1e-12..1e-4 r of) the spindle torus through point 1
    N5Zero,            //!< the same for point 3 (trailing coefficient N5 of the quartic vanishes)
    DoubleRoot,        //!< equilateral triangle, station on its axis (n = 1 double root), perturbed
    AxisInRayPlane,    //!< rotation axis in the plane of two object rays (or along one ray)
    RotationNear0,     //!< rotation angle 0 or 1e-6..1e-3 rad (of R_cv or of R_pg)
    RotationNear180,   //!< rotation angle pi or pi - (1e-6..1e-3) rad (of R_cv or of R_pg)
    LargeCoordinates,  //!< UTM-like offsets 1e5..1e6 m, scene 10..100 m
    Nadir,             //!< vertical aerial photo (R_pg ~ I, R_cv ~ diag(1,-1,-1)), flat ground
    DangerCylinder     //!< station at a controllable distance from the danger cylinder
};

inline const char* familyName(Family f)
{
    switch (f)
    {
    case Family::General: return "General";
    case Family::VerticalPlane: return "VerticalPlane";
    case Family::N1Zero: return "N1Zero";
    case Family::N5Zero: return "N5Zero";
    case Family::DoubleRoot: return "DoubleRoot";
    case Family::AxisInRayPlane: return "AxisInRayPlane";
    case Family::RotationNear0: return "RotationNear0";
    case Family::RotationNear180: return "RotationNear180";
    case Family::LargeCoordinates: return "LargeCoordinates";
    case Family::Nadir: return "Nadir";
    case Family::DangerCylinder: return "DangerCylinder";
    }
    return "?";
}

inline std::vector<Family> allFamilies()
{
    return {Family::General,         Family::VerticalPlane,   Family::N1Zero,
            Family::N5Zero,          Family::DoubleRoot,      Family::AxisInRayPlane,
            Family::RotationNear0,   Family::RotationNear180, Family::LargeCoordinates,
            Family::Nadir,           Family::DangerCylinder};
}

//! Options of makeInstance(); the defaults draw everything from the seed.
struct Options
{
    /** DangerCylinder only: signed relative distance rho of the station from the danger cylinder
    (the horizontal distance of the station from the circumcentre is r (1 + rho), r the
    circumradius). NaN: drawn as +-10^U(-8, -1), or exactly 0 with probability 1/8. */
    double cylinderDistance = std::numeric_limits<double>::quiet_NaN();
};

/** One synthetic P3P problem. The truth is (R, C); t = -R C is derived. Pixels and bearings are
computed from the stored (rounded) object points, so the instance is exactly consistent up to the
rounding of R (X - C) and of the division by the depth. */
struct Instance
{
    Family family = Family::General;
    std::uint64_t seed = 0;
    std::uint64_t index = 0;
    int variant = 0;      //!< family-specific sub-recipe (documented in makeInstance)
    double param = 0.0;   //!< family-specific parameter (documented in makeInstance)

    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  //!< object -> OpenCV camera
    Eigen::Vector3d C = Eigen::Vector3d::Zero();      //!< station (camera centre), object frame
    Eigen::Vector3d t = Eigen::Vector3d::Zero();      //!< x_cam = R X + t, t = -R C
    Eigen::Matrix3d K = Eigen::Matrix3d::Identity();  //!< camera matrix (no skew, no distortion)
    Eigen::Matrix<double, 3, 4> X;                    //!< object points, columns; 0-2 P3P, 3 check
    Eigen::Matrix<double, 2, 4> uv;                   //!< pixel coordinates
    Eigen::Matrix<double, 3, 4> bearings;             //!< unit rays, OpenCV camera frame
    double scale = 1.0;  //!< scene scale: largest distance from the station to points 1-3

    Eigen::Matrix3d objectPoints3() const { return X.leftCols<3>(); }
    Eigen::Matrix3d bearings3() const { return bearings.leftCols<3>(); }
};

// ------------------------------------------------------------------------------------------------
// Geometry helpers
// ------------------------------------------------------------------------------------------------

//! F = diag(1, -1, -1): OpenCV camera frame <-> photogrammetric camera frame.
inline Eigen::Matrix3d cvToPhotogrammetric()
{
    return Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
}

//! Angle between two vectors, accurate at 0 and pi.
inline double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

//! Rotation angle of A B^T, accurate near 0 and near pi.
inline double rotationAngleBetween(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B)
{
    const Eigen::Matrix3d D = A * B.transpose();
    const Eigen::Vector3d w(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1));
    const double s = 0.5 * w.norm();
    const double c = 0.5 * (D.trace() - 1.0);
    // atan2 keeps full absolute accuracy near 0 and near pi (where s is small and exact).
    return std::atan2(s, c);
}

//! Rotation angle of a single rotation matrix.
inline double rotationAngle(const Eigen::Matrix3d& A)
{
    return rotationAngleBetween(A, Eigen::Matrix3d::Identity());
}

//! Rodrigues' formula, rvec -> R (accurate for any angle; exact identity for a zero vector).
inline Eigen::Matrix3d rotationFromRvec(const Eigen::Vector3d& rvec)
{
    const double theta = rvec.norm();
    if (theta == 0.0)
        return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(theta, rvec / theta).toRotationMatrix();
}

//! Exact rotation matrices for multiples of 90 degrees about z (k = 0..3).
inline Eigen::Matrix3d rotZQuarter(int k)
{
    static const int c[4] = {1, 0, -1, 0};
    static const int s[4] = {0, 1, 0, -1};
    Eigen::Matrix3d Rz;
    Rz << c[k & 3], -s[k & 3], 0, s[k & 3], c[k & 3], 0, 0, 0, 1;
    return Rz;
}

/** Rotation object -> OpenCV camera for a camera at @p C looking at @p target, rolled by @p roll
about its optical axis. */
inline Eigen::Matrix3d lookAtRotation(const Eigen::Vector3d& C, const Eigen::Vector3d& target,
                                      double roll)
{
    const Eigen::Vector3d z = (target - C).normalized();
    const Eigen::Vector3d helper =
        std::abs(z.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d x0 = helper.cross(z).normalized();
    const Eigen::Vector3d y0 = z.cross(x0);
    const Eigen::Vector3d x = std::cos(roll) * x0 + std::sin(roll) * y0;
    const Eigen::Vector3d y = z.cross(x);
    Eigen::Matrix3d R;
    R.row(0) = x.transpose();
    R.row(1) = y.transpose();
    R.row(2) = z.transpose();
    return R;
}

//! Smallest interior angle of the triangle X1 X2 X3 (radians).
inline double triangleMinAngle(const Eigen::Vector3d& X1, const Eigen::Vector3d& X2,
                               const Eigen::Vector3d& X3)
{
    const double a1 = angleBetween(X2 - X1, X3 - X1);
    const double a2 = angleBetween(X1 - X2, X3 - X2);
    const double a3 = angleBetween(X1 - X3, X2 - X3);
    return std::min(a1, std::min(a2, a3));
}

//! Circumcircle of a triangle: centre, radius, unit normal.
struct Circumcircle
{
    Eigen::Vector3d centre;
    double radius;
    Eigen::Vector3d normal;
};

inline Circumcircle circumcircle(const Eigen::Vector3d& X1, const Eigen::Vector3d& X2,
                                 const Eigen::Vector3d& X3)
{
    const Eigen::Vector3d a = X2 - X1, b = X3 - X1;
    const Eigen::Vector3d axb = a.cross(b);
    const Eigen::Vector3d off =
        (a.squaredNorm() * b - b.squaredNorm() * a).cross(axb) / (2.0 * axb.squaredNorm());
    Circumcircle c;
    c.centre = X1 + off;
    c.radius = off.norm();
    c.normal = axb.normalized();
    return c;
}

/** Position of a station relative to the danger cylinder of three points (the cylinder through
them perpendicular to their plane). */
struct CylinderPosition
{
    double rho;     //!< signed relative distance from the cylinder: (|P - O| - r) / r
    double height;  //!< distance of the station from the plane of the points, relative to r
};

inline CylinderPosition cylinderPosition(const Eigen::Matrix3d& X, const Eigen::Vector3d& C)
{
    const Circumcircle cc = circumcircle(X.col(0), X.col(1), X.col(2));
    const Eigen::Vector3d d = C - cc.centre;
    const double h = d.dot(cc.normal);
    const Eigen::Vector3d inPlane = d - h * cc.normal;
    return {(inPlane.norm() - cc.radius) / cc.radius, std::abs(h) / cc.radius};
}

/** Coefficients (N1, N2, N3, N4, N5) of the Zeng-Wang quartic (eq. 21, as corrected in doc/p3p.md:
Grunert's quartic in n = R3/R1), from the object points (columns) and the rays (columns, any
length). K12 = (L1/L2)^2, K32 = (L3/L2)^2, L1 = |X2X3|, L2 = |X3X1|, L3 = |X1X2|,
D1 = 2 cos th12, E1 = 2 cos th23, F1 = 2 cos th13. */
inline std::array<double, 5> zengWangQuartic(const Eigen::Matrix3d& X, const Eigen::Matrix3d& rays)
{
    const double L1 = (X.col(1) - X.col(2)).norm();
    const double L2 = (X.col(2) - X.col(0)).norm();
    const double L3 = (X.col(0) - X.col(1)).norm();
    const double K12 = (L1 / L2) * (L1 / L2), K32 = (L3 / L2) * (L3 / L2);
    const Eigen::Vector3d b1 = rays.col(0).normalized(), b2 = rays.col(1).normalized(),
                          b3 = rays.col(2).normalized();
    const double D1 = 2.0 * b1.dot(b2), E1 = 2.0 * b2.dot(b3), F1 = 2.0 * b1.dot(b3);
    std::array<double, 5> N;
    N[0] = (1 - K12 + K32) * (1 - K12 + K32) - K32 * E1 * E1;
    N[1] = K32 * F1 * (E1 * E1 - 2 - 2 * K32 + 4 * K12) + K12 * (D1 * E1 + 2 * F1 - 2 * K12 * F1) +
           D1 * E1 * (K32 - 1);
    N[2] = K32 * (K32 * F1 * F1 - D1 * E1 * F1 - 4 * K12 + 2 * K32 - E1 * E1 - 2 * K12 * F1 * F1) +
           K12 * (K12 * F1 * F1 + 2 * K12 - D1 * E1 * F1 - D1 * D1) + D1 * D1 + E1 * E1 - 2;
    N[3] = K32 * (2 * F1 - 2 * K32 * F1 + D1 * E1 + 4 * K12 * F1) +
           K12 * (D1 * E1 - 2 * K12 * F1 + F1 * D1 * D1 - 2 * F1) - D1 * E1;
    N[4] = (K32 - K12 - 1) * (K32 - K12 - 1) - K12 * D1 * D1;
    return N;
}

inline double maxAbs(const std::array<double, 5>& N)
{
    double m = 0.0;
    for (double v : N)
        m = std::max(m, std::abs(v));
    return m;
}

// ------------------------------------------------------------------------------------------------
// Pose errors and residuals
// ------------------------------------------------------------------------------------------------

struct PoseError
{
    double rotationFrobenius;  //!< ||R_est - R||_F
    double translation;        //!< ||t_est - t|| (absolute, object units)
    double stationRelative;    //!< ||C_est - C|| / scale
    double rotationAngle;      //!< angle of R_est R^T (radians)

    //! ||dR||_F + ||dt|| (absolute).
    double absolute() const { return rotationFrobenius + translation; }
    //! ||dR||_F + ||dC|| / scale (scale-free; the measure for large or far scenes).
    double relative() const { return rotationFrobenius + stationRelative; }
};

inline PoseError poseError(const Instance& in, const Eigen::Matrix3d& R, const Eigen::Vector3d& t)
{
    PoseError e;
    e.rotationFrobenius = (R - in.R).norm();
    e.translation = (t - in.t).norm();
    const Eigen::Vector3d C = -R.transpose() * t;
    e.stationRelative = (C - in.C).norm() / in.scale;
    e.rotationAngle = rotationAngleBetween(R, in.R);
    return e;
}

/** Residual of a pose: the largest angle (radians) between the ray to object point i under the
pose, R X_i + t, and the observed bearing of point i, over points 0..count-1. A point behind the
camera gives an angle near pi. */
inline double rayResidual(const Instance& in, const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                          int count = 3)
{
    double worst = 0.0;
    for (int i = 0; i < count; ++i)
        worst = std::max(worst, angleBetween(R * in.X.col(i) + t, in.bearings.col(i)));
    return worst;
}

//! Reprojection error (pixels) of object point i under a pose; +inf behind the camera.
inline double reprojectionError(const Instance& in, const Eigen::Matrix3d& R,
                                const Eigen::Vector3d& t, int i)
{
    const Eigen::Vector3d xc = R * in.X.col(i) + t;
    if (!(xc.z() > 0.0))
        return std::numeric_limits<double>::infinity();
    const Eigen::Vector3d p = in.K * (xc / xc.z());
    return (p.head<2>() - in.uv.col(i)).norm();
}

// ------------------------------------------------------------------------------------------------
// Conversions to the interfaces of the solvers
// ------------------------------------------------------------------------------------------------

inline std::vector<cv::Point3d> objectPointsCv(const Instance& in, int count = 3)
{
    std::vector<cv::Point3d> p;
    for (int i = 0; i < count; ++i)
        p.emplace_back(in.X(0, i), in.X(1, i), in.X(2, i));
    return p;
}

inline std::vector<cv::Point2d> imagePointsCv(const Instance& in, int count = 3)
{
    std::vector<cv::Point2d> p;
    for (int i = 0; i < count; ++i)
        p.emplace_back(in.uv(0, i), in.uv(1, i));
    return p;
}

inline cv::Matx33d cameraMatrixCv(const Instance& in)
{
    cv::Matx33d K;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            K(r, c) = in.K(r, c);
    return K;
}

//! Photogrammetric image coordinates (x, y) = (u - cx, -(v - cy)) of point i (requires fx = fy).
inline cv::Point2d photogrammetricImagePoint(const Instance& in, int i)
{
    return {in.uv(0, i) - in.K(0, 2), -(in.uv(1, i) - in.K(1, 2))};
}

//! Pretty-print an instance with full precision (for reproductions in failure reports).
inline std::string describe(const Instance& in)
{
    std::ostringstream os;
    os << std::setprecision(17);
    os << "family=" << familyName(in.family) << " seed=" << in.seed << " index=" << in.index
       << " variant=" << in.variant << " param=" << in.param << " scale=" << in.scale << "\n";
    const Eigen::IOFormat fmt(Eigen::FullPrecision, 0, ", ", "\n", "    [", "]");
    os << "  object points 1-4 (columns):\n" << in.X.format(fmt) << "\n";
    os << "  unit bearings, OpenCV camera frame (columns):\n" << in.bearings.format(fmt) << "\n";
    os << "  pixels (columns):\n" << in.uv.format(fmt) << "\n";
    os << "  K:\n" << in.K.format(fmt) << "\n";
    os << "  true R (object -> OpenCV camera):\n" << in.R.format(fmt) << "\n";
    os << "  true t:\n" << in.t.transpose().format(fmt) << "\n";
    os << "  true station C:\n" << in.C.transpose().format(fmt) << "\n";
    return os.str();
}

// ------------------------------------------------------------------------------------------------
// The generator
// ------------------------------------------------------------------------------------------------

namespace detail {

inline Eigen::Matrix3d defaultK()
{
    Eigen::Matrix3d K;
    K << 800, 0, 320, 0, 800, 240, 0, 0, 1;
    return K;
}

/** Fill t, bearings, pixels and the scale from (R, C, X, K). Returns false (reject) when a point is
not in front of the camera or lies more than @p maxHalfAngle off the optical axis. */
inline bool finalize(Instance& in, double maxHalfAngle)
{
    in.t = -in.R * in.C;
    in.scale = 0.0;
    for (int i = 0; i < 4; ++i)
    {
        // R (X - C): X - C is (nearly) exact even for UTM-sized coordinates.
        const Eigen::Vector3d xc = in.R * (in.X.col(i) - in.C);
        if (!(xc.z() > 0.0))
            return false;
        const Eigen::Vector3d b = xc.normalized();
        if (std::acos(std::min(1.0, b.z())) > maxHalfAngle)
            return false;
        in.bearings.col(i) = b;
        const Eigen::Vector3d p = in.K * (xc / xc.z());
        in.uv.col(i) = p.head<2>();
        if (i < 3)
            in.scale = std::max(in.scale, (in.X.col(i) - in.C).norm());
    }
    return true;
}

//! Guards of the well-conditioned families (see the file comment).
inline bool wellConditioned(const Eigen::Matrix3d& X3, const Eigen::Vector3d& C)
{
    const double minAngleDeg = 15.0;
    if (triangleMinAngle(X3.col(0), X3.col(1), X3.col(2)) < minAngleDeg * M_PI / 180.0)
        return false;
    const CylinderPosition cp = cylinderPosition(X3, C);
    return std::abs(cp.rho) >= 0.1 && cp.height >= 0.2;
}

/** Camera-frame points for the well-conditioned families: directions uniform in the 75 deg cone,
depths (z) uniform in [zmin, zmax]; points 1-3 pass wellConditioned() w.r.t. the origin. */
inline Eigen::Matrix<double, 3, 4> wellConditionedCameraPoints(Rng& rng, double zmin, double zmax)
{
    const double half = 37.5 * M_PI / 180.0;
    for (int attempt = 0; attempt < 100000; ++attempt)
    {
        Eigen::Matrix<double, 3, 4> P;
        for (int i = 0; i < 4; ++i)
        {
            const Eigen::Vector3d d = rng.unitInCone(half);
            P.col(i) = d * (rng.uniform(zmin, zmax) / d.z());
        }
        if (wellConditioned(P.leftCols<3>(), Eigen::Vector3d::Zero()))
            return P;
    }
    throw std::runtime_error("p3p_instances: no well-conditioned camera points found");
}

//! Random translation of the general-pose families: t uniform in [-5, 5]^3.
inline Eigen::Vector3d randomTranslation(Rng& rng)
{
    return Eigen::Vector3d(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
}

//! Set R, C, X from camera-frame points Pc and (R, t): X = R^T (Pc - t), C = -R^T t.
inline void placeCameraFramePoints(Instance& in, const Eigen::Matrix<double, 3, 4>& Pc,
                                   const Eigen::Matrix3d& R, const Eigen::Vector3d& t)
{
    in.R = R;
    in.C = -R.transpose() * t;
    for (int i = 0; i < 4; ++i)
        in.X.col(i) = R.transpose() * (Pc.col(i) - t);
}

/** A camera at C looking at the centroid of points 1-3 (target jittered by up to @p jitter),
random roll. */
inline Eigen::Matrix3d lookAtPoints(Rng& rng, const Eigen::Vector3d& C,
                                    const Eigen::Matrix<double, 3, 4>& X, double jitter)
{
    const Eigen::Vector3d centroid = X.leftCols<3>().rowwise().mean();
    const Eigen::Vector3d target = centroid + jitter * rng.unitVector() * rng.uniform();
    return lookAtRotation(C, target, rng.uniform(0.0, 2.0 * M_PI));
}

//! Random triangle in a box of half-size @p half around @p centre, min angle >= minAngle.
inline Eigen::Matrix3d randomTriangle(Rng& rng, const Eigen::Vector3d& centre, double half,
                                      double minAngle)
{
    for (;;)
    {
        Eigen::Matrix3d T;
        for (int i = 0; i < 3; ++i)
            T.col(i) = centre + half * Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1),
                                                        rng.uniform(-1, 1));
        if (triangleMinAngle(T.col(0), T.col(1), T.col(2)) >= minAngle)
            return T;
    }
}

//! Point 4: near the points 1-3 (within their circumradius around the centroid).
inline Eigen::Vector3d checkPointNear(Rng& rng, const Eigen::Matrix3d& X3)
{
    const Circumcircle cc = circumcircle(X3.col(0), X3.col(1), X3.col(2));
    return X3.rowwise().mean() + cc.radius * rng.uniform() * rng.unitVector();
}

/** Station on the spindle torus through point @p apex of the triangle: a point Q of the
circumcircle rotated about the line through the two other points. Every such station sees the
opposite side under the angle alpha or pi - alpha, alpha the triangle's angle at the apex, which is
exactly N1 = 0 (apex = point 1) or N5 = 0 (apex = point 3). */
inline Eigen::Vector3d stationOnTorus(Rng& rng, const Eigen::Matrix3d& X3, int apex)
{
    const Circumcircle cc = circumcircle(X3.col(0), X3.col(1), X3.col(2));
    const Eigen::Vector3d e1 = (X3.col(apex) - cc.centre).normalized();
    const Eigen::Vector3d e2 = cc.normal.cross(e1);
    const Eigen::Vector3d A = X3.col((apex + 1) % 3), B = X3.col((apex + 2) % 3);
    // Q anywhere on the circle (both arcs); the angle from the apex is drawn in (20, 340) deg so
    // the station stays away from the apex point itself.
    const double psi = rng.uniform(20.0, 340.0) * M_PI / 180.0;
    const Eigen::Vector3d Q = cc.centre + cc.radius * (std::cos(psi) * e1 + std::sin(psi) * e2);
    const double phi = rng.uniform(0.0, 2.0 * M_PI);
    const Eigen::AngleAxisd rot(phi, (B - A).normalized());
    return A + rot * (Q - A);
}

}  // namespace detail

/** Generate instance @p index of family @p family from @p seed.

Recipes (K = [800 0 320; 0 800 240; 0 0 1] unless said otherwise; pixels may lie outside a
640x480 image, they are only numbers):
- General: four directions uniform in the 75 deg cone around +z (half-angle 37.5 deg), depths
  z ~ U[0.1, 10] (camera frame), R uniform on SO(3), t ~ U[-5, 5]^3. No rejection at all: thin
  triangles and near-danger-cylinder stations occur at their natural rate.
- VerticalPlane: points 1-3 in a plane of the object frame whose normal is horizontal (n_z = 0):
  variant 0: normal exactly (1,0,0) (equal X), variant 1: exactly (0,1,0) (equal Y), variant 2:
  azimuth ~ U[0, 2pi) (param = azimuth). In-plane offsets U[-5, 5] m around a base point in
  [-50,50]^2 x [0,10]; station 8-25 m from the centroid, off the plane; camera looking at the
  centroid (jitter 1 m), random roll. Max 60 deg off-axis.
- N1Zero / N5Zero: a random triangle (min angle 20 deg) and a station on the spindle torus through
  point 1 (N1Zero) or point 3 (N5Zero) — see detail::stationOnTorus(). variant 0 (1/4): exactly on
  the torus (param = 0); variant 1: moved off it by param * r, param ~ 10^U(-12, -4), in a random
  direction. Camera looks at the centroid; max 60 deg off-axis.
- DoubleRoot: two symmetric scenes, half each. variant bit 2 clear: equilateral triangle (side
  s ~ U[2, 10]) in a horizontal plane (1/3) or a random one, station on its axis at height h:
  variant bit 0 set: regular tetrahedron h = s sqrt(2/3) (the paper's example; also N1 = N5 = 0),
  else h ~ U[0.5, 3] r (r = s / sqrt 3). variant bit 2 set: isosceles triangle (half-base
  b ~ U[1, 5], height a ~ b U[0.4, 5], min angle 20 deg) with the station anywhere in its
  symmetry plane (well-conditioned otherwise), axis-aligned and exactly symmetric (1/3) or moved
  rigidly. variant bit 1 set: exact (param = 0), else each of the 3 points and the station moved
  by param * size, param ~ 10^U(-9, -6), in random directions. Camera looks at the centre; max
  60 deg off-axis.
- AxisInRayPlane: well-conditioned camera-frame points (depth U[1, 10]); rotation angle
  ~ U[0.1, pi - 0.1] (param) about an axis in the plane of the rays to points (i, j), the pair
  cycling through (1,2), (2,3), (1,3). variant = 10 * frame + pair: frame 0: the axis is that of
  R_cv (OpenCV frame), frame 1: that of R_pg = F R_cv (photogrammetric frame), frame 2: the axis
  of R_cv lies along ray i itself (in two ray planes at once), frame 3: the same for R_pg.
  t ~ U[-5, 5]^3.
- RotationNear0: well-conditioned camera-frame points (depth U[1, 10]); the rotation (of R_cv for
  even variants, of R_pg for odd ones: R_cv = F R_pg) is exactly I (variants 0, 1) or an angle
  param ~ 10^U(-6, -3) about a random axis (variants 2, 3). t ~ U[-5, 5]^3.
- RotationNear180: the same with angle pi (variants 0, 1: about a coordinate axis, exact integer
  matrices; variants 2, 3: about a random axis, R = 2 k k^T - I) or pi - param, param ~
  10^U(-6, -3) (variants 4, 5). param = pi - angle.
- LargeCoordinates: scene size S ~ U[10, 100] m: well-conditioned camera-frame points with depth
  U[S/2, S]; R uniform on SO(3); station (E, N, H) with E, N ~ U[1e5, 1e6], H ~ U[0, 1000].
  param = |C| / S.
- Nadir: K = [4000 0 2000; 0 4000 1500; 0 0 1] (4000x3000 px frame, ~53 deg wide). Flat ground
  Z = Z0 ~ U[0, 500] (all four points share the same double Z0), flying height H ~ U[300, 3000] m
  above it, station (X0, Y0) ~ U[0, 2000]^2. R_pg = Rz(kappa) Rx(omega) Ry(phi): kappa a multiple
  of 90 deg (exact integer matrix, variants 0-3) or U[0, 2pi) (variant 4); omega = phi = 0 exactly
  with probability 1/4 (then param = 0), else each ~ N(0, 1 deg). R_cv = F R_pg. Ground points:
  pixels uniform in the frame intersected with the ground. param = tilt angle (rad).
- DangerCylinder: random triangle (min angle 20 deg, box half-size 5) in a horizontal plane (1/2)
  or a random one; station C = O + r (1 + rho) u + h n (O, r, n: circumcircle centre, radius,
  normal; u a random in-plane unit vector; h ~ U[0.5, 2] r); rho = options.cylinderDistance or
  drawn (see Options) (param = rho). Camera looks at the centroid; max 60 deg off-axis.
*/
inline Instance makeInstance(Family family, std::uint64_t seed, std::uint64_t index,
                             const Options& options = Options())
{
    using namespace detail;
    Rng rng(splitmix64(seed ^ splitmix64(index ^ splitmix64(static_cast<std::uint64_t>(family) +
                                                            0x51ED2701ull))));
    Instance in;
    in.family = family;
    in.seed = seed;
    in.index = index;
    in.K = defaultK();
    const Eigen::Matrix3d F = cvToPhotogrammetric();
    const double deg = M_PI / 180.0;

    for (int attempt = 0; attempt < 100000; ++attempt)
    {
        switch (family)
        {
        case Family::General: {
            Eigen::Matrix<double, 3, 4> Pc;
            for (int i = 0; i < 4; ++i)
            {
                const Eigen::Vector3d d = rng.unitInCone(37.5 * deg);
                Pc.col(i) = d * (rng.uniform(0.1, 10.0) / d.z());
            }
            const Eigen::Matrix3d R = rng.rotation();
            placeCameraFramePoints(in, Pc, R, randomTranslation(rng));
            if (finalize(in, 37.5 * deg + 1e-9))
                return in;
            break;
        }
        case Family::VerticalPlane: {
            in.variant = static_cast<int>(index % 3);
            Eigen::Vector3d n, e1;
            if (in.variant == 0)
            {
                n = Eigen::Vector3d::UnitX();
                e1 = Eigen::Vector3d::UnitY();
                in.param = 0.0;
            }
            else if (in.variant == 1)
            {
                n = Eigen::Vector3d::UnitY();
                e1 = -Eigen::Vector3d::UnitX();
                in.param = M_PI / 2;
            }
            else
            {
                in.param = rng.uniform(0.0, 2.0 * M_PI);
                n = Eigen::Vector3d(std::cos(in.param), std::sin(in.param), 0.0);
                e1 = Eigen::Vector3d(-std::sin(in.param), std::cos(in.param), 0.0);
            }
            const Eigen::Vector3d e2 = Eigen::Vector3d::UnitZ();
            const Eigen::Vector3d P0(rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(0, 10));
            for (int i = 0; i < 3; ++i)
                in.X.col(i) = P0 + rng.uniform(-5, 5) * e1 + rng.uniform(-5, 5) * e2;
            const Eigen::Matrix3d X3 = in.X.leftCols<3>();
            const Eigen::Vector3d centroid = X3.rowwise().mean();
            in.X.col(3) = centroid + rng.uniform(-5, 5) * e1 + rng.uniform(-5, 5) * e2 +
                          rng.uniform(-2, 2) * n;
            Eigen::Vector3d w = rng.unitVector();
            if (std::abs(w.dot(n)) < 0.3)
                break;
            in.C = centroid + rng.uniform(8.0, 25.0) * w;
            if (!wellConditioned(X3, in.C))
                break;
            in.R = lookAtPoints(rng, in.C, in.X, 1.0);
            if (finalize(in, 60.0 * deg))
                return in;
            break;
        }
        case Family::N1Zero:
        case Family::N5Zero: {
            const int apex = family == Family::N1Zero ? 0 : 2;
            const Eigen::Matrix3d X3 = randomTriangle(rng, Eigen::Vector3d::Zero(), 5.0, 20.0 * deg);
            in.X.leftCols<3>() = X3;
            const Circumcircle cc = circumcircle(X3.col(0), X3.col(1), X3.col(2));
            in.C = stationOnTorus(rng, X3, apex);
            in.variant = (rng.bits() & 3) == 0 ? 0 : 1;
            in.param = 0.0;
            if (in.variant == 1)
            {
                in.param = rng.logUniform(1e-12, 1e-4);
                in.C += in.param * cc.radius * rng.unitVector();
            }
            in.X.col(3) = checkPointNear(rng, X3);
            if (!wellConditioned(X3, in.C))
                break;
            // keep the station away from the three points themselves
            bool nearPoint = false;
            for (int i = 0; i < 3; ++i)
                nearPoint = nearPoint || (X3.col(i) - in.C).norm() < 0.2 * cc.radius;
            if (nearPoint)
                break;
            in.R = lookAtPoints(rng, in.C, in.X, 0.0);
            if (finalize(in, 60.0 * deg))
                return in;
            break;
        }
        case Family::DoubleRoot: {
            const bool tetrahedron = (rng.bits() & 1) != 0;
            const bool exact = (rng.bits() & 3) == 0;
            if ((rng.bits() & 1) != 0)
            {
                // Isosceles triangle (|X1X2| = |X3X2|), station anywhere in its symmetry plane:
                // R1 = R3, theta12 = theta23, so n = 1 is a root, and the roots are closed under
                // n -> 1/n: n = 1 is double unless -1 is a root. The true station is either of
                // the two solutions sharing n = 1.
                in.variant = 4 | (exact ? 2 : 0);
                const double b = rng.uniform(1.0, 5.0), a = b * rng.uniform(0.4, 5.0);
                Eigen::Matrix3d X3;
                X3.col(0) = Eigen::Vector3d(-b, 0.0, 0.0);
                X3.col(1) = Eigen::Vector3d(0.0, a, 0.0);
                X3.col(2) = Eigen::Vector3d(b, 0.0, 0.0);
                const double m = std::max(a, b);
                Eigen::Vector3d S(0.0, rng.uniform(-a, 2.0 * a),
                                  rng.uniform(0.5, 3.0) * m * (rng.bits() & 1 ? 1.0 : -1.0));
                if (index % 3 != 0)
                {
                    // a rigid motion: the symmetry holds to rounding only
                    const Eigen::Matrix3d B = rng.rotation();
                    const Eigen::Vector3d O(rng.uniform(-20, 20), rng.uniform(-20, 20),
                                            rng.uniform(-20, 20));
                    X3 = (B * X3).colwise() + O;
                    S = B * S + O;
                }
                in.X.leftCols<3>() = X3;
                in.C = S;
                in.param = 0.0;
                if (!exact)
                {
                    in.param = rng.logUniform(1e-9, 1e-6);
                    for (int k = 0; k < 3; ++k)
                        in.X.col(k) += in.param * m * rng.unitVector();
                    in.C += in.param * m * rng.unitVector();
                }
                in.X.col(3) = checkPointNear(rng, in.X.leftCols<3>());
                if (triangleMinAngle(X3.col(0), X3.col(1), X3.col(2)) < 20.0 * deg ||
                    !wellConditioned(in.X.leftCols<3>(), in.C))
                    break;
                in.R = lookAtPoints(rng, in.C, in.X, 0.05 * m);
                if (finalize(in, 60.0 * deg))
                    return in;
                break;
            }
            in.variant = (tetrahedron ? 1 : 0) | (exact ? 2 : 0);
            const double s = rng.uniform(2.0, 10.0);
            const double r = s / std::sqrt(3.0);
            const Eigen::Vector3d O(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-20, 20));
            const Eigen::Matrix3d B = (index % 3 == 0) ? Eigen::Matrix3d::Identity() : rng.rotation();
            const Eigen::Vector3d e1 = B.col(0), e2 = B.col(1), n = B.col(2);
            const double psi = rng.uniform(0.0, 2.0 * M_PI);
            for (int k = 0; k < 3; ++k)
            {
                const double a = psi + 2.0 * M_PI * k / 3.0;
                in.X.col(k) = O + r * (std::cos(a) * e1 + std::sin(a) * e2);
            }
            const double h = tetrahedron ? s * std::sqrt(2.0 / 3.0) : rng.uniform(0.5, 3.0) * r;
            in.C = O + h * (rng.bits() & 1 ? 1.0 : -1.0) * n;
            in.param = 0.0;
            if (!exact)
            {
                in.param = rng.logUniform(1e-9, 1e-6);
                for (int k = 0; k < 3; ++k)
                    in.X.col(k) += in.param * s * rng.unitVector();
                in.C += in.param * s * rng.unitVector();
            }
            in.X.col(3) = O + r * rng.uniform() * (std::cos(psi + 1.0) * e1 + std::sin(psi + 1.0) * e2) +
                          rng.uniform(-0.3, 0.3) * r * n;
            in.R = lookAtRotation(in.C, O + 0.05 * s * rng.uniform() * rng.unitVector(),
                                  rng.uniform(0.0, 2.0 * M_PI));
            if (finalize(in, 60.0 * deg))
                return in;
            break;
        }
        case Family::AxisInRayPlane: {
            const int pair = static_cast<int>(index % 3);
            const int frame = static_cast<int>((index / 3) % 4);
            in.variant = 10 * frame + pair;
            static const int pi_[3] = {0, 1, 0}, pj_[3] = {1, 2, 2};
            const Eigen::Matrix<double, 3, 4> Pc = wellConditionedCameraPoints(rng, 1.0, 10.0);
            const bool pg = (frame & 1) != 0;
            const Eigen::Matrix3d G = pg ? F : Eigen::Matrix3d::Identity();
            const Eigen::Vector3d bi = (G * Pc.col(pi_[pair])).normalized();
            const Eigen::Vector3d bj = (G * Pc.col(pj_[pair])).normalized();
            Eigen::Vector3d k;
            if (frame >= 2)
                k = bi;
            else
            {
                const double psi = rng.uniform(0.0, M_PI);
                k = (std::cos(psi) * bi + std::sin(psi) * bj).normalized();
            }
            in.param = rng.uniform(0.1, M_PI - 0.1);
            const Eigen::Matrix3d Rk = Eigen::AngleAxisd(in.param, k).toRotationMatrix();
            const Eigen::Matrix3d Rcv = pg ? Eigen::Matrix3d(F * Rk) : Rk;
            placeCameraFramePoints(in, Pc, Rcv, randomTranslation(rng));
            if (finalize(in, 37.5 * deg + 1e-9))
                return in;
            break;
        }
        case Family::RotationNear0:
        case Family::RotationNear180: {
            const bool near180 = family == Family::RotationNear180;
            const Eigen::Matrix<double, 3, 4> Pc = wellConditionedCameraPoints(rng, 1.0, 10.0);
            const int nv = near180 ? 6 : 4;
            in.variant = static_cast<int>(index % nv);
            const bool pg = (in.variant & 1) != 0;
            Eigen::Matrix3d Rk;
            if (!near180)
            {
                if (in.variant < 2)
                {
                    Rk.setIdentity();
                    in.param = 0.0;
                }
                else
                {
                    in.param = rng.logUniform(1e-6, 1e-3);
                    Rk = Eigen::AngleAxisd(in.param, rng.unitVector()).toRotationMatrix();
                }
            }
            else
            {
                if (in.variant < 2)
                {
                    const int axis = static_cast<int>(rng.bits() % 3);
                    Rk = -Eigen::Matrix3d::Identity();
                    Rk(axis, axis) = 1.0;
                    in.param = 0.0;
                }
                else if (in.variant < 4)
                {
                    const Eigen::Vector3d k = rng.unitVector();
                    Rk = 2.0 * k * k.transpose() - Eigen::Matrix3d::Identity();
                    in.param = 0.0;
                }
                else
                {
                    in.param = rng.logUniform(1e-6, 1e-3);
                    Rk = Eigen::AngleAxisd(M_PI - in.param, rng.unitVector()).toRotationMatrix();
                }
            }
            const Eigen::Matrix3d Rcv = pg ? Eigen::Matrix3d(F * Rk) : Rk;
            placeCameraFramePoints(in, Pc, Rcv, randomTranslation(rng));
            if (finalize(in, 37.5 * deg + 1e-9))
                return in;
            break;
        }
        case Family::LargeCoordinates: {
            const double S = rng.uniform(10.0, 100.0);
            const Eigen::Matrix<double, 3, 4> Pc = wellConditionedCameraPoints(rng, 0.5 * S, S);
            in.R = rng.rotation();
            in.C = Eigen::Vector3d(rng.uniform(1e5, 1e6), rng.uniform(1e5, 1e6), rng.uniform(0, 1000));
            for (int i = 0; i < 4; ++i)
                in.X.col(i) = in.C + in.R.transpose() * Pc.col(i);
            in.param = in.C.norm() / S;
            if (finalize(in, 37.5 * deg + 1e-6))
                return in;
            break;
        }
        case Family::Nadir: {
            in.K << 4000, 0, 2000, 0, 4000, 1500, 0, 0, 1;
            in.variant = static_cast<int>(index % 5);
            const Eigen::Matrix3d Rz =
                in.variant < 4 ? rotZQuarter(in.variant)
                               : Eigen::AngleAxisd(rng.uniform(0.0, 2.0 * M_PI),
                                                   Eigen::Vector3d::UnitZ())
                                     .toRotationMatrix();
            Eigen::Matrix3d Rpg = Rz;
            in.param = 0.0;
            if ((rng.bits() & 3) != 0)
            {
                const double omega = rng.normal() * deg, phi = rng.normal() * deg;
                const Eigen::Matrix3d tilt =
                    (Eigen::AngleAxisd(omega, Eigen::Vector3d::UnitX()) *
                     Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitY()))
                        .toRotationMatrix();
                Rpg = Rz * tilt;
                in.param = rotationAngle(tilt);
            }
            in.R = F * Rpg;
            const double Z0 = rng.uniform(0.0, 500.0);
            const double H = rng.uniform(300.0, 3000.0);
            in.C = Eigen::Vector3d(rng.uniform(0, 2000), rng.uniform(0, 2000), Z0 + H);
            const Eigen::Matrix3d Kinv = in.K.inverse();
            bool ok = true;
            for (int i = 0; i < 4 && ok; ++i)
            {
                const Eigen::Vector3d pix(rng.uniform(0, 4000), rng.uniform(0, 3000), 1.0);
                const Eigen::Vector3d d = in.R.transpose() * (Kinv * pix);
                if (!(d.z() < 0.0))
                {
                    ok = false;
                    break;
                }
                const double lambda = (Z0 - in.C.z()) / d.z();
                in.X.col(i) = in.C + lambda * d;
                in.X(2, i) = Z0;  // exactly flat ground
            }
            if (!ok || !wellConditioned(in.X.leftCols<3>(), in.C))
                break;
            if (finalize(in, 45.0 * deg))
                return in;
            break;
        }
        case Family::DangerCylinder: {
            const bool horizontal = (rng.bits() & 1) != 0;
            in.variant = horizontal ? 0 : 1;
            Eigen::Matrix3d X3 = randomTriangle(rng, Eigen::Vector3d::Zero(), 5.0, 20.0 * deg);
            if (horizontal)
                X3.row(2).setConstant(rng.uniform(-1.0, 1.0));
            if (triangleMinAngle(X3.col(0), X3.col(1), X3.col(2)) < 20.0 * deg)
                break;
            in.X.leftCols<3>() = X3;
            const Circumcircle cc = circumcircle(X3.col(0), X3.col(1), X3.col(2));
            double rho = options.cylinderDistance;
            if (std::isnan(rho))
            {
                if ((rng.bits() & 7) == 0)
                    rho = 0.0;
                else
                    rho = (rng.bits() & 1 ? 1.0 : -1.0) * rng.logUniform(1e-8, 1e-1);
            }
            in.param = rho;
            const Eigen::Vector3d e1 = (X3.col(0) - cc.centre).normalized();
            const Eigen::Vector3d e2 = cc.normal.cross(e1);
            const double beta = rng.uniform(0.0, 2.0 * M_PI);
            const Eigen::Vector3d u = std::cos(beta) * e1 + std::sin(beta) * e2;
            const double h = rng.uniform(0.5, 2.0) * cc.radius * (rng.bits() & 1 ? 1.0 : -1.0);
            in.C = cc.centre + cc.radius * (1.0 + rho) * u + h * cc.normal;
            in.X.col(3) = checkPointNear(rng, X3);
            in.R = lookAtPoints(rng, in.C, in.X, 0.0);
            if (finalize(in, 60.0 * deg))
                return in;
            break;
        }
        }
    }
    throw std::runtime_error(std::string("p3p_instances: rejection sampling failed for family ") +
                             familyName(family));
}

}  // namespace resection_test

#endif
