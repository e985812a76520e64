// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The rotations of eq. 13 and the decomposition of a coplanarity matrix into the five angles of
// the dependent pair (Hattori & Seki 1993, 3.(3)-(6), eqs. 14-23), with the SVD fallback.
// The corrections of the printed equations are those of doc/relative_orientation.md (3.(4):
// m21 n31 = p1 + m31 n21; eqs. 20-22: "n_2n" is n23; after eq. 23 "sin phi2 != 0" means = 0).
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

#include "numerics.hpp"
#include "relative_orientation_core.hpp"
#include "relative_orientation_rays.hpp"

namespace cv {
namespace resection {
namespace core {

using ro::kPi;
using ro::wrapAngle;

// ---- rotations (eq. 13) -------------------------------------------------------------------------

Eigen::Matrix3d leftRotation(double phi1, double kappa1)
{
    const double cp = std::cos(phi1), sp = std::sin(phi1), ck = std::cos(kappa1),
                 sk = std::sin(kappa1);
    Eigen::Matrix3d m;  // [phi1][kappa1], eq. 13-1
    m << cp * ck, cp * sk, -sp, -sk, ck, 0.0, sp * ck, sp * sk, cp;
    return m;
}

Eigen::Matrix3d rightRotation(double omega2, double phi2, double kappa2)
{
    const double co = std::cos(omega2), so = std::sin(omega2);
    Eigen::Matrix3d w;  // [omega2] = Rx(-omega2)
    w << 1, 0, 0, 0, co, so, 0, -so, co;
    return w * leftRotation(phi2, kappa2);  // [omega2][phi2][kappa2], eq. 13-2
}

Eigen::Matrix3d coplanarityMatrix(const RelativePose& pose)
{
    return -crossProductMatrix(pose.b) * pose.Q;
}

RelativePose poseFromRotations(const Eigen::Matrix3d& m, const Eigen::Matrix3d& n)
{
    RelativePose p;
    p.b = m.row(0).transpose();
    p.Q = m.transpose() * n;
    return p;
}

RelativePose poseFromAngles(const RelativeAngles& a)
{
    return poseFromRotations(leftRotation(a[0], a[1]), rightRotation(a[2], a[3], a[4]));
}

void modelRotations(const RelativePose& pose, Eigen::Matrix3d& m, Eigen::Matrix3d& n)
{
    const Eigen::Vector3d& b = pose.b;
    const double s = std::hypot(b.x(), b.y());
    // Model Y = e3 x b / |e3 x b| lies in the left image plane (m23 = 0); Z = X x Y, m33 = s >= 0.
    const Eigen::Vector3d Y =
        s > 1e-12 ? Eigen::Vector3d(-b.y() / s, b.x() / s, 0.0) : Eigen::Vector3d::UnitY();
    m.row(0) = b.transpose();
    m.row(1) = Y.transpose();
    m.row(2) = b.cross(Y).transpose();
    n = m * pose.Q;
}

RelativeAngles anglesFromPose(const RelativePose& pose)
{
    Eigen::Matrix3d m, n;
    modelRotations(pose, m, n);
    RelativeAngles a;
    a[0] = std::atan2(-m(0, 2), m(2, 2));               // m13 = -sin phi1, m33 = cos phi1
    a[1] = std::atan2(-m(1, 0), m(1, 1));               // m21 = -sin kappa1, m22 = cos kappa1
    const double cphi2 = std::hypot(n(1, 2), n(2, 2));  // cos phi2 >= 0 (eq. 21)
    a[3] = std::atan2(-n(0, 2), cphi2);                 // n13 = -sin phi2
    // omega2 from n23, n33 (eq. 20); at phi2 = +-pi/2 only omega2 -+ kappa2 is defined: omega2 = 0.
    a[2] = cphi2 > 1e-12 ? std::atan2(n(1, 2), n(2, 2)) : 0.0;
    // kappa2 from row 2 of [omega2]^T n = [phi2][kappa2], which is (-sin kappa2, cos kappa2, 0):
    // well conditioned even near phi2 = +-pi/2, and consistent with the omega2 just taken.
    const double co = std::cos(a[2]), so = std::sin(a[2]);
    a[4] = std::atan2(-(co * n(1, 0) - so * n(2, 0)), co * n(1, 1) - so * n(2, 1));
    for (int k = 0; k < 5; ++k)
        a[k] = wrapAngle(a[k]);
    return a;
}

// ---- decomposition (3.(3)-(6)) ------------------------------------------------------------------

namespace {

// A unit (cos, sin) pair: an angle by its cosine and sine, without trigonometric functions.
struct Rotor
{
    double c = 1.0, s = 0.0;
};

// The (cos, sin) of atan2(y, x); (1, 0) for atan2(0, 0) = 0.
inline Rotor rotorOf(double y, double x)
{
    const double h = std::sqrt(x * x + y * y);
    return h > 0.0 ? Rotor{x / h, y / h} : Rotor{};
}

/* The four kappa1 of eq. 18 as (cos, sin): sin 2 kappa1 = s2k gives alpha = asin(s2k) in
[-pi/2, pi/2] and kappa1 = alpha / 2, alpha / 2 + pi, (pi - alpha) / 2, (pi - alpha) / 2 - pi.
cos alpha = sqrt((1 - s2k)(1 + s2k)) >= 0; the half angle alpha / 2 in [-pi/4, pi/4] has
cos = sqrt((1 + cos alpha) / 2) >= 1 / sqrt(2) and sin = sin alpha / (2 cos(alpha / 2)); the
others follow by kappa + pi -> (-c, -s) and pi / 2 - kappa -> (s, c). */
void kappaRotors(double s2k, Rotor out[4])
{
    const double ca = std::sqrt(std::max(0.0, (1.0 - s2k) * (1.0 + s2k)));
    const double ch = std::sqrt(0.5 * (1.0 + ca)), sh = s2k / (2.0 * ch);
    out[0] = {ch, sh};
    out[1] = {-ch, -sh};
    out[2] = {sh, ch};
    out[3] = {-sh, -ch};
}

/* Eqs. 20-23 for one (kappa1, phi1): the phi2 of |sin phi2| = |n13| (n1 = n2 x n3) and cos phi2
= +-hypot(n23, n33), omega2 (22), kappa2 (23, lines 1-2) and the consistency test of (23), lines
3-4. The angle sets that pass are written from out[written] on (at most capacity); returns the new
count (also counting those beyond capacity). Angles by their (cos, sin), atan2 for the output only. */
int rightAngles(const Eigen::Vector3d& n2, const Eigen::Vector3d& n3, double phi1, double kappa1,
                double tolerance, RelativeAngles* out, int written, int capacity)
{
    const double cphi = std::sqrt(n2.z() * n2.z() + n3.z() * n3.z());
    const double s13 = std::abs(n2.x() * n3.y() - n2.y() * n3.x());
    const Rotor base = rotorOf(s13, cphi);  // phi2 = base, -base, pi - base, -(pi - base)
    const Rotor phis[4] = {
        {base.c, base.s}, {base.c, -base.s}, {-base.c, base.s}, {-base.c, -base.s}};
    for (int k = 0; k < 4; ++k)
    {
        const double cp2 = phis[k].c, sp2 = phis[k].s;
        if (!(std::abs(cp2) > 1e-12))
            continue;
        const Rotor om = rotorOf(n2.z() / cp2, n3.z() / cp2);  // (22)
        const double co = om.c, so = om.s;
        // (23), lines 1-2: [-co, so sp2; so sp2, co] (sin k2, cos k2) = (n21, n22).
        const double a11 = -co, a12 = so * sp2, a22 = co;
        const double det = a11 * a22 - a12 * a12;
        if (!(std::abs(det) > 1e-12))
            continue;
        const double sk2 = (n2.x() * a22 - a12 * n2.y()) / det;
        const double ck2 = (a11 * n2.y() - a12 * n2.x()) / det;
        // (23), lines 3-4 as the consistency test.
        if (std::abs(so * sk2 + co * sp2 * ck2 - n3.x()) > tolerance ||
            std::abs(-so * ck2 + co * sp2 * sk2 - n3.y()) > tolerance)
            continue;
        if (written < capacity)
        {
            const double b = std::atan2(base.s, base.c);
            const double phi2[4] = {b, -b, kPi - b, -(kPi - b)};
            out[written] << phi1, kappa1, wrapAngle(std::atan2(so, co)), wrapAngle(phi2[k]),
                std::atan2(sk2, ck2);
        }
        ++written;
    }
    return written;
}

}  // namespace

int decomposeCoplanarity(const Eigen::Matrix3d& Ain, double tolerance, RelativeAngles* out,
                         int capacity)
{
    const double norm = Ain.norm();
    if (!(norm > 0.0) || !std::isfinite(norm))
        return 0;
    const Eigen::Matrix3d A = Ain * (std::sqrt(2.0) / norm);
    const Eigen::Vector3d p = A.row(0).transpose(), q = A.row(1).transpose(),
                          r = A.row(2).transpose();
    // (15): m23 = 0 gives m33 n2k = -r_k (14); m33 = cos phi1 > 0 (positive images).
    const double m33 = r.norm();
    if (!(m33 > 1e-3))
        return 0;
    const Eigen::Vector3d n2 = -r / m33;  // (16)
    const double m31 = -p.dot(n2);        // (17-1)
    const double m32 = -q.dot(n2);        // (17-2)
    // 3.(4): m21 n3 = p + m31 n2, m22 n3 = q + m32 n2 (the printed first one lost its "+").
    const Eigen::Vector3d P = p + m31 * n2, Qv = q + m32 * n2;
    // (18): m21 m22 |n3|^2 = -sin(kappa1) cos(kappa1) = -sin(2 kappa1) / 2.
    Rotor kappas[4];
    kappaRotors(std::clamp(-2.0 * P.dot(Qv), -1.0, 1.0), kappas);
    // |phi1| from m33 = cos phi1 (15) and |sin phi1| = |(m31, m32)| (17, eq. 13-1): sin |phi1|
    // = hypot(m31, m32) / hypot(hypot(m31, m32), m33), not via acos(m33) (half the digits for
    // small phi1).
    const double s1 = std::sqrt(m31 * m31 + m32 * m32);
    const Rotor phi1Abs = rotorOf(s1, m33);
    int written = 0;
    for (const Rotor& kappa : kappas)
    {
        const double sk = kappa.s, ck = kappa.c;
        // (19): the better conditioned of the two expressions for n3.
        const Eigen::Vector3d n3 =
            std::abs(sk) >= std::abs(ck) ? Eigen::Vector3d(P / -sk) : Eigen::Vector3d(Qv / ck);
        if (!(n3.z() > 0.0))  // positive right image: n33 > 0
            continue;
        for (int sign1 = 0; sign1 < 2; ++sign1)
        {
            // Eq. 17 with eq. 13-1: m31 = sin phi1 cos kappa1, m32 = sin phi1 sin kappa1.
            const double sp1 = sign1 == 0 ? phi1Abs.s : -phi1Abs.s;
            if (std::abs(sp1 * ck - m31) > tolerance || std::abs(sp1 * sk - m32) > tolerance)
                continue;
            const double phi1 = std::atan2(sp1, phi1Abs.c), kappa1 = wrapAngle(std::atan2(sk, ck));
            written = rightAngles(n2, n3, phi1, kappa1, tolerance, out, written, capacity);
        }
    }
    return std::min(written, capacity);
}

int decomposeCoplanaritySvd(const Eigen::Matrix3d& A, RelativePose* out)
{
    if (!A.allFinite())
        return 0;
    // -A = [b]x Q = U diag(1, 1, 0) V^T: b = +-U e3, Q = U W V^T or U W^T V^T (det +1).
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(-A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d U = svd.matrixU(), V = svd.matrixV();
    if (U.determinant() < 0)
        U.col(2) = -U.col(2);
    if (V.determinant() < 0)
        V.col(2) = -V.col(2);
    Eigen::Matrix3d W;
    W << 0, -1, 0, 1, 0, 0, 0, 0, 1;
    const Eigen::Matrix3d R1 = U * W * V.transpose(), R2 = U * W.transpose() * V.transpose();
    const Eigen::Vector3d b = U.col(2);
    out[0] = {R1, b};
    out[1] = {R1, -b};
    out[2] = {R2, b};
    out[3] = {R2, -b};
    return 4;
}

}  // namespace core
}  // namespace resection
}  // namespace cv
