// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
//
// The synthetic camera-calibration block of Hattori & Seki (1993), 5.(2), Fig. 1, Fig. 5, Table 2:
// the test, benchmark and sample data of the block orientation. Header-only, OpenCV core only (no
// Eigen, no library internals), no global state: a block is a pure function of
// (noisePx, distortion, seed); the geometry does not depend on the seed, only the noise does.
// doc/calibration_block.md describes the block; the summary:
//
//  - World frame (metres): X horizontal along the 5 m side of the target field, Y up (the 4 m
//    side), Z horizontal towards the cameras (the 2 m depth); right-handed; origin at the centre
//    of the field's bounding box.
//  - Targets: 63, ids 101..163 (not indices, on purpose), on a 9 x 7 grid over X in [-2.5, 2.5],
//    Y in [-2, 2], jittered by up to +-4 cm, depths a fixed permutation of 63 stratified levels in
//    (-1, 1). Fixed: drawn from a constant stream, whatever the seed.
//  - Stations: 6 m from the field centre, photographs 1-5 1 m above it (upper), 6-10 1 m below it
//    (lower, 2 m under photograph k - 5), plan azimuths 45, 22.5, 0, -22.5, -45 degrees from +Z
//    (towards +X) for photographs 1..5 and again for 6..10. Every optical axis points at the field
//    centre; photographs 3 and 8 are the frontal pair (reference model of Fig. 5, base 2 m).
//  - Kappa: photograph k is rolled by kappa_k = 90 (k - 1) mod 360 degrees about its axis from the
//    upright orientation (image x horizontal, y up), with eq. 13's passive [kappa]:
//    M_k = [a_x a_y a_z] [kappa_k], M camera -> world (photogrammetric camera frame: x right, y up,
//    the camera looks along -z), a_z = (C - O) / |C - O|, a_x = unit(Y x a_z), a_y = a_z x a_x.
//    OpenCV: R_k = F M_k^T (world -> camera: x right, y down, z forward), F = diag(1, -1, -1),
//    t_k = -R_k C_k.
//  - Camera: CRC-1 23 cm x 23 cm format scanned at 10 um: 23000 x 23000 px; the fiducial centre
//    (origin of the photogrammetric image coordinates) is the image centre ((W - 1) / 2, (H - 1) / 2)
//    in OpenCV pixel coordinates (pixel centres at integers, origin at the top-left pixel):
//    u = cx0 + x / 0.01, v = cy0 - y / 0.01 (x right, y up, mm).
//  - Interior orientation (truth) = Table 2 "mpv.": c = 249.575 mm, x0 = -0.076, y0 = -0.341 mm,
//    K1 = -0.373e-7 mm^-2, K2 = -0.136e-12 mm^-4, P1 = 0.609e-6, P2 = -0.291e-6 mm^-1 (K1..P2 = 0
//    when the block is made without distortion; c, x0, y0 stay).
//  - Eq. 36 is Brown's CORRECTION of measured coordinates (fiducial origin): with u = x - x0,
//    v = y - y0, r^2 = u^2 + v^2,
//      dx = -x0 + (K1 r^2 + K2 r^4) u + P1 (r^2 + 2 u^2) + 2 P2 u v,
//      dy = -y0 + (K1 r^2 + K2 r^4) v + 2 P1 u v + P2 (r^2 + 2 v^2),
//    and x + dx, y + dy are the ideal coordinates about the principal point: the central projection
//    (x + dx, y + dy) = (-c X_c / Z_c, -c Y_c / Z_c), (X_c, Y_c, Z_c) = M^T (X - C). The generator
//    inverts it: measured = the root of u + D(u, v) = ideal (Newton, |residual| <= 1e-12 mm), plus
//    (x0, y0).
//  - Observations: every target whose noise-free measured coordinates lie at least 1 mm inside the
//    format (|x|, |y| <= 114 mm) and in front of the camera; rows image-major, ids ascending, as a
//    block file stores them: (image index 0-based, point id, u px, v px), CV_64F.
//  - Noise: Gaussian, sigma noisePx pixels, added to u and v (after the distortion), one polar
//    (Marsaglia) pair per row from SplitMix64(seed); the logarithm is computed here from IEEE-754
//    basic operations with forced rounding of every product (see portableLog), so the noise is
//    the same bit for bit on every platform (test_calibration_block.cpp pins values computed
//    independently in Python).
#ifndef RESECTION_TEST_CALIBRATION_BLOCK_HPP
#define RESECTION_TEST_CALIBRATION_BLOCK_HPP

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "random.hpp"

namespace resection_test {

namespace calibration_detail {

using cv::resection::core::SplitMix64;  // src/random.hpp: the module's portable generator

/** a * b rounded to double. The volatile store keeps a compiler from fusing the product with a
following addition into an FMA (GCC contracts across statements by default on AArch64, PowerPC),
which would change the last bits from one platform to another. */
inline double product(double a, double b)
{
    volatile double p = a * b;
    return p;
}

/** Natural logarithm of s > 0 (finite, normal or not) from IEEE-754 basic operations only:
s = m 2^e (frexp, exact), m in [sqrt(1/2), sqrt(2)), ln m = 2 atanh(z) = 2 sum z^(2k+1) / (2k+1),
z = (m - 1) / (m + 1), |z| <= 0.1716, 15 terms (truncation < 1e-23); e ln 2 with ln 2 split into a
high part with zero low bits (exact products for |e| < 2^11) and a low part (fdlibm's constants).
Accurate to about 1 ulp; identical on every platform with IEEE-754 doubles. */
inline double portableLog(double s)
{
    int e = 0;
    double m = std::frexp(s, &e);  // s = m 2^e, m in [0.5, 1)
    if (m < 0.70710678118654752440)
    {
        m *= 2.0;  // exact
        --e;
    }
    const double z = (m - 1.0) / (m + 1.0);
    const double z2 = product(z, z);
    double sum = 1.0 / 29.0;
    for (int k = 13; k >= 0; --k)
        sum = product(sum, z2) + 1.0 / (2.0 * k + 1.0);
    const double ln2Hi = 6.93147180369123816490e-01, ln2Lo = 1.90821492927058770002e-10;
    const double de = static_cast<double>(e);
    return product(de, ln2Hi) + (product(de, ln2Lo) + product(2.0 * z, sum));
}

/** Two independent standard normal draws by Marsaglia's polar method: a = 2 U1 - 1, b = 2 U2 - 1
(U from SplitMix64::unit, in this order), redrawn until 0 < s = a^2 + b^2 < 1; then
f = sqrt(-2 ln s / s), the draws are (a f, b f). */
inline void gaussianPair(SplitMix64& rng, double& n1, double& n2)
{
    for (;;)
    {
        const double a = 2.0 * rng.unit() - 1.0;  // exact
        const double b = 2.0 * rng.unit() - 1.0;
        const double s = product(a, a) + product(b, b);
        if (s > 0.0 && s < 1.0)
        {
            const double f = std::sqrt(-2.0 * portableLog(s) / s);
            n1 = a * f;
            n2 = b * f;
            return;
        }
    }
}

}  // namespace calibration_detail

//! Brown's interior orientation of eq. 36, in the units of Table 2 (mm).
struct BrownInterior
{
    double c = 0.0;   //!< principal distance, mm
    double x0 = 0.0;  //!< principal point, mm, fiducial origin, x right
    double y0 = 0.0;  //!< principal point, mm, y up
    double K1 = 0.0;  //!< radial, mm^-2
    double K2 = 0.0;  //!< radial, mm^-4
    double P1 = 0.0;  //!< tangential (decentring), mm^-1
    double P2 = 0.0;  //!< tangential, mm^-1
};

/** Eq. 36: the correction (dx, dy) ADDED to measured image coordinates (mm, fiducial origin, y up)
to give the ideal ones about the principal point. r is computed from the measured coordinates. */
inline cv::Vec2d correctionEq36(const BrownInterior& io, const cv::Vec2d& measured)
{
    const double u = measured[0] - io.x0, v = measured[1] - io.y0;
    const double r2 = u * u + v * v;
    const double radial = io.K1 * r2 + io.K2 * r2 * r2;
    return {-io.x0 + radial * u + io.P1 * (r2 + 2.0 * u * u) + 2.0 * io.P2 * u * v,
            -io.y0 + radial * v + 2.0 * io.P1 * u * v + io.P2 * (r2 + 2.0 * v * v)};
}

//! Ideal coordinates (mm, principal-point origin, y up) of measured ones: x + dx (eq. 36).
inline cv::Vec2d idealFromMeasured(const BrownInterior& io, const cv::Vec2d& measured)
{
    return measured + correctionEq36(io, measured);
}

/** Measured coordinates (mm, fiducial origin) whose eq. 36 correction gives @p ideal: Newton on
F(u, v) = (u, v) + D(u, v) - ideal with the analytic Jacobian (u = x - x0, v = y - y0, D the
radial and tangential terms), from (u, v) = ideal, until |F| <= 1e-12 mm. Throws
std::runtime_error if 50 iterations do not get there (not within the 23 cm format). */
inline cv::Vec2d measuredFromIdeal(const BrownInterior& io, const cv::Vec2d& ideal)
{
    double u = ideal[0], v = ideal[1];
    for (int it = 0; it < 50; ++it)
    {
        const double r2 = u * u + v * v;
        const double g = io.K1 * r2 + io.K2 * r2 * r2, dg = io.K1 + 2.0 * io.K2 * r2;  // dg/d(r^2)
        const double fx = u + g * u + io.P1 * (r2 + 2.0 * u * u) + 2.0 * io.P2 * u * v - ideal[0];
        const double fy = v + g * v + 2.0 * io.P1 * u * v + io.P2 * (r2 + 2.0 * v * v) - ideal[1];
        if (std::abs(fx) <= 1e-12 && std::abs(fy) <= 1e-12)
            return {u + io.x0, v + io.y0};
        const double a = 1.0 + g + 2.0 * u * u * dg + 6.0 * io.P1 * u + 2.0 * io.P2 * v;
        const double b = 2.0 * u * v * dg + 2.0 * io.P1 * v + 2.0 * io.P2 * u;  // symmetric
        const double d = 1.0 + g + 2.0 * v * v * dg + 2.0 * io.P1 * u + 6.0 * io.P2 * v;
        const double det = a * d - b * b;
        u -= (d * fx - b * fy) / det;
        v -= (a * fy - b * fx) / det;
    }
    throw std::runtime_error("calibration_block: eq. 36 inversion did not converge at (" +
                             std::to_string(ideal[0]) + ", " + std::to_string(ideal[1]) + ") mm");
}

//! The synthetic calibration block; see the file comment and doc/calibration_block.md.
struct CalibrationBlock
{
    // camera: the inputs a user has
    cv::Size imageSize;            //!< 23000 x 23000 px: the 23 cm format at 10 um
    double pixelSizeMm = 0.0;      //!< 0.01 mm per pixel
    cv::Point2d fiducialCentrePx;  //!< origin of the image coordinates: ((W-1)/2, (H-1)/2)
    double nominalPrincipalDistanceMm = 0.0;  //!< 249.5 (Table 2 "approx.")
    double formatHalfMm = 0.0;                //!< 115: half the side of the square format
    // truth: interior orientation (Table 2 mpv.; K1..P2 zero without distortion)
    double c = 0.0, x0 = 0.0, y0 = 0.0, K1 = 0.0, K2 = 0.0, P1 = 0.0, P2 = 0.0;
    // truth: exterior orientations, photograph k = index k - 1
    std::vector<cv::Matx33d> R;      //!< OpenCV world -> camera (x right, y down, z forward)
    std::vector<cv::Vec3d> centres;  //!< projection centres, world frame, metres
    std::vector<double> kappaDeg;    //!< roll about the optical axis from upright, eq. 13 [kappa]
    std::vector<double> azimuthDeg;  //!< plan azimuth of the station from +Z towards +X
    std::vector<int> pointIds;       //!< 101..163
    std::vector<cv::Vec3d> points;   //!< targets, world frame, metres
    /** N x 4 CV_64F rows (image index 0-based, point id, u, v): pixels, x right, y down, OpenCV
    pixel coordinates from the top-left pixel; image-major, ids ascending. */
    cv::Mat observations;
    /** Fig. 5: models as image index pairs (a, b), the reference model first ((2, 7) = photographs
    3 and 8); in every later pair image a is already connected and b joins. */
    std::vector<cv::Vec2i> connection;
    double noisePx = 0.0;
    bool distortion = false;
    std::uint64_t seed = 0;

    int images() const { return static_cast<int>(R.size()); }
    BrownInterior interior() const { return {c, x0, y0, K1, K2, P1, P2}; }
    //! OpenCV translation t = -R C of image k.
    cv::Vec3d t(int k) const { return -(R[k] * centres[k]); }
    //! K of the distortion-free camera: f = c / pixel, principal point at the fiducial centre
    //! shifted by (x0, -y0) / pixel.
    cv::Matx33d cameraMatrix() const
    {
        const double f = c / pixelSizeMm;
        return {f,   0.0, fiducialCentrePx.x + x0 / pixelSizeMm,
                0.0, f,   fiducialCentrePx.y - y0 / pixelSizeMm,
                0.0, 0.0, 1.0};
    }
    //! Image coordinates (mm, fiducial origin, y up) of a pixel.
    cv::Vec2d pixelToMm(const cv::Point2d& px) const
    {
        return {(px.x - fiducialCentrePx.x) * pixelSizeMm,
                -(px.y - fiducialCentrePx.y) * pixelSizeMm};
    }
    cv::Point2d mmToPixel(const cv::Vec2d& mm) const
    {
        return {fiducialCentrePx.x + mm[0] / pixelSizeMm, fiducialCentrePx.y - mm[1] / pixelSizeMm};
    }
    /** Ideal image coordinates (mm, principal-point origin, y up) of world point X in image k:
    (c X / Z, -c Y / Z) of the OpenCV camera point R (X - C). False when not in front. */
    bool idealPoint(int k, const cv::Vec3d& X, cv::Vec2d& ideal) const
    {
        const cv::Vec3d q = R[k] * (X - centres[k]);
        if (!(q[2] > 0.0))
            return false;
        ideal = cv::Vec2d(c * q[0] / q[2], -c * q[1] / q[2]);
        return true;
    }
    /** Noise-free measured pixel of X in image k (ideal point, eq. 36 inverted, to pixels); false
    when not in front of the camera or not 1 mm inside the format. */
    bool measuredPixel(int k, const cv::Vec3d& X, cv::Point2d& px) const
    {
        cv::Vec2d ideal;
        if (!idealPoint(k, X, ideal))
            return false;
        // far outside the format: not seen (and eq. 36 need not be invertible out there)
        if (!(std::abs(ideal[0]) <= formatHalfMm + 5.0 && std::abs(ideal[1]) <= formatHalfMm + 5.0))
            return false;
        const cv::Vec2d m = measuredFromIdeal(interior(), ideal);
        if (!(std::abs(m[0]) <= formatHalfMm - 1.0 && std::abs(m[1]) <= formatHalfMm - 1.0))
            return false;
        px = mmToPixel(m);
        return true;
    }
};

namespace calibration_detail {

//! Camera -> world rotation (photogrammetric camera frame) looking from C at O, rolled by kappa.
inline cv::Matx33d cameraToWorld(const cv::Vec3d& C, const cv::Vec3d& O, double kappa)
{
    const cv::Vec3d az = cv::normalize(C - O);
    const cv::Vec3d ax = cv::normalize(cv::Vec3d(0.0, 1.0, 0.0).cross(az));
    const cv::Vec3d ay = az.cross(ax);
    const cv::Matx33d A(ax[0], ay[0], az[0], ax[1], ay[1], az[1], ax[2], ay[2], az[2]);
    const double ck = std::cos(kappa), sk = std::sin(kappa);
    const cv::Matx33d K(ck, sk, 0.0, -sk, ck, 0.0, 0.0, 0.0, 1.0);  // eq. 13 [kappa]
    return A * K;
}

//! The 63 targets: 9 x 7 grid, +-4 cm jitter, stratified depths, from a constant stream.
inline void makeTargets(CalibrationBlock& b)
{
    SplitMix64 rng(0x5EC1CA1B1993ull);
    std::vector<int> level(63);
    for (int i = 0; i < 63; ++i)
        level[i] = i;
    for (int i = 62; i > 0; --i)  // Fisher-Yates with a (negligibly biased) modulo draw
        std::swap(level[i],
                  level[static_cast<int>(rng.next() % static_cast<std::uint64_t>(i + 1))]);
    for (int j = 0; j < 7; ++j)
        for (int i = 0; i < 9; ++i)
        {
            const int n = 9 * j + i;
            const double X = -2.5 + 5.0 * i / 8.0 + 0.08 * (rng.unit() - 0.5);
            const double Y = -2.0 + 4.0 * j / 6.0 + 0.08 * (rng.unit() - 0.5);
            const double Z = -1.0 + 2.0 * (level[n] + 0.5) / 63.0;
            b.pointIds.push_back(101 + n);
            b.points.emplace_back(X, Y, Z);
        }
}

//! Ten stations (Fig. 1): 6 m from the centre, +-1 m in height, plan azimuths 45..-45 degrees.
inline void makeStations(CalibrationBlock& b)
{
    const double deg = CV_PI / 180.0, distance = 6.0, height = 1.0;
    const double radius = std::sqrt(distance * distance - height * height);
    for (int k = 0; k < 10; ++k)
    {
        const double az = 45.0 - 22.5 * (k % 5), kappa = std::fmod(90.0 * k, 360.0);
        const cv::Vec3d C(radius * std::sin(az * deg), k < 5 ? height : -height,
                          radius * std::cos(az * deg));
        const cv::Matx33d M = cameraToWorld(C, cv::Vec3d(0.0, 0.0, 0.0), kappa * deg);
        b.R.push_back(cv::Matx33d::diag(cv::Vec3d(1.0, -1.0, -1.0)) * M.t());
        b.centres.push_back(C);
        b.kappaDeg.push_back(kappa);
        b.azimuthDeg.push_back(az);
    }
    // Fig. 5: the reference model 3-8, then every other photograph joined to the reference
    // photograph of its own level (upper to 3, lower to 8).
    b.connection = {{2, 7}, {2, 1}, {2, 3}, {2, 0}, {2, 4}, {7, 6}, {7, 8}, {7, 5}, {7, 9}};
}

}  // namespace calibration_detail

/** The calibration block with Gaussian noise of @p noisePx pixels per coordinate (0: none), with
the Table 2 lens distortion or without it (then K1 = K2 = P1 = P2 = 0; c, x0, y0 stay), the noise
drawn from SplitMix64(@p seed). The geometry and the rows are the same for every seed and noise. */
inline CalibrationBlock makeCalibrationBlock(double noisePx, bool distortion, std::uint64_t seed)
{
    if (!(noisePx >= 0.0 && std::isfinite(noisePx)))
        throw std::invalid_argument("makeCalibrationBlock: noisePx must be >= 0, got " +
                                    std::to_string(noisePx));
    CalibrationBlock b;
    b.imageSize = cv::Size(23000, 23000);
    b.pixelSizeMm = 0.01;
    b.fiducialCentrePx = cv::Point2d(0.5 * (b.imageSize.width - 1), 0.5 * (b.imageSize.height - 1));
    b.nominalPrincipalDistanceMm = 249.5;
    b.formatHalfMm = 115.0;
    b.c = 249.575;
    b.x0 = -0.076;
    b.y0 = -0.341;
    if (distortion)
    {
        b.K1 = -0.373e-7;
        b.K2 = -0.136e-12;
        b.P1 = 0.609e-6;
        b.P2 = -0.291e-6;
    }
    b.noisePx = noisePx;
    b.distortion = distortion;
    b.seed = seed;
    calibration_detail::makeTargets(b);
    calibration_detail::makeStations(b);
    std::vector<double> rows;
    calibration_detail::SplitMix64 rng(seed);
    for (int k = 0; k < b.images(); ++k)
        for (std::size_t i = 0; i < b.points.size(); ++i)
        {
            cv::Point2d px;
            if (!b.measuredPixel(k, b.points[i], px))
                continue;
            double n1 = 0.0, n2 = 0.0;
            calibration_detail::gaussianPair(rng, n1, n2);
            rows.insert(rows.end(), {static_cast<double>(k), static_cast<double>(b.pointIds[i]),
                                     px.x + noisePx * n1, px.y + noisePx * n2});
        }
    b.observations = cv::Mat(static_cast<int>(rows.size() / 4), 4, CV_64F, rows.data()).clone();
    return b;
}

// ---- the paper's unified model frame (for comparisons with Table 2) ------------------------------

/** An exterior orientation in Hattori & Seki's unified model frame (4.(1)) as Table 2 prints it:
origin at photograph 3, axes those of photograph 3's photogrammetric camera frame (X_M, Y_M along
its x, y; Z_M backwards from the field), scale such that the reference base 3-8 is 1. The angles
are those that reproduce Table 2: the MODEL -> CAMERA rotation (photogrammetric frames) is
Q = Rx(Omega) Ry(Phi) Rz(K) with right-handed (active) elementary rotations, i.e. camera -> model
= [K][Phi][Omega] in eq. 13's passive notation: sin Phi = Q13, Omega = atan2(-Q23, Q33),
K = atan2(-Q12, Q11). Evidence (doc/calibration_block.md): Table 2's photograph 10 agrees with this
block's photograph 10 to 1.2 degrees in this reading, and is 75 degrees off read as camera -> model
[Omega][Phi][K], 171 degrees read as model -> camera [Omega][Phi][K]. */
struct ModelOrientation
{
    double omegaDeg = 0.0, phiDeg = 0.0, kappaDeg = 0.0;
    cv::Vec3d centre;      //!< (X0, Y0, Z0), model units
    cv::Matx33d rotation;  //!< Q = Rx(Omega) Ry(Phi) Rz(K), model -> camera (photogrammetric)
};

//! Model coordinates of a world point (unified model frame, see ModelOrientation).
inline cv::Vec3d toUnifiedModel(const CalibrationBlock& b, const cv::Vec3d& X)
{
    const cv::Matx33d F = cv::Matx33d::diag(cv::Vec3d(1.0, -1.0, -1.0));
    const cv::Matx33d M3 = (F * b.R[2]).t();  // camera 3 -> world
    const double scale = 1.0 / cv::norm(b.centres[7] - b.centres[2]);
    return scale * (M3.t() * (X - b.centres[2]));
}

//! Exterior orientation of image k in the unified model frame.
inline ModelOrientation unifiedModelOrientation(const CalibrationBlock& b, int k)
{
    const cv::Matx33d F = cv::Matx33d::diag(cv::Vec3d(1.0, -1.0, -1.0));
    const cv::Matx33d M3 = (F * b.R[2]).t(), Mk = (F * b.R[k]).t();
    ModelOrientation o;
    o.rotation = (M3.t() * Mk).t();
    const cv::Matx33d& P = o.rotation;
    const double deg = 180.0 / CV_PI;
    o.phiDeg = std::asin(std::max(-1.0, std::min(1.0, P(0, 2)))) * deg;
    o.omegaDeg = std::atan2(-P(1, 2), P(2, 2)) * deg;
    o.kappaDeg = std::atan2(-P(0, 1), P(0, 0)) * deg;
    o.centre = toUnifiedModel(b, b.centres[k]);
    return o;
}

}  // namespace resection_test

#endif
