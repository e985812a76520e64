// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Rotation angles with the adaptive order of Hattori & Seki 4.(3); the decompositions are derived
// in doc/angles.md (the matrices of the three orders, written out there).
#include <cmath>

#include <Eigen/Core>
#include <opencv2/core/eigen.hpp>

#include "angles_core.hpp"
#include "array_io.hpp"
#include "numerics.hpp"
#include "pope.hpp"
#include "precomp.hpp"

namespace cv {
namespace resection {

static_assert(ANGLE_ORDER_ADAPTIVE == core::kAngleOrderAdaptive &&
                  ANGLE_ORDER_OMEGA_PHI_KAPPA == core::kAngleOrderOmegaPhiKappa &&
                  ANGLE_ORDER_KAPPA_PHI_OMEGA == core::kAngleOrderKappaPhiOmega &&
                  ANGLE_ORDER_KAPPA_OMEGA_PHI == core::kAngleOrderKappaOmegaPhi,
              "AngleOrder and the core constants must agree");

namespace core {

namespace {

constexpr double kPi = 3.14159265358979323846;

//! An outer angle from atan2, in (-pi, pi] (atan2(-0, x < 0) = -pi), without a negative zero.
double outerAngle(double y, double x)
{
    const double a = std::atan2(y, x);
    return a <= -kPi ? kPi : a + 0.0;
}

/** The common pattern of the three orders. s = sine of the middle angle, (y1, x1) = sine and
cosine of the left factor's angle, each times cos(middle); the middle angle is atan2(s, |(y1, x1)|),
in [-pi/2, pi/2]. The left angle is atan2(y1, x1), 0 when both vanish (the lock). */
void middleAndLeft(double s, double y1, double x1, double& middle, double& left)
{
    const double c = std::hypot(y1, x1);
    middle = std::atan2(s, c);
    left = c > 0.0 ? outerAngle(y1, x1) : 0.0;
}

}  // namespace

Eigen::Matrix3d omegaMatrix(double omega)
{
    const double c = std::cos(omega), s = std::sin(omega);
    Eigen::Matrix3d m;
    m << 1, 0, 0, 0, c, s, 0, -s, c;
    return m;
}

Eigen::Matrix3d phiMatrix(double phi)
{
    const double c = std::cos(phi), s = std::sin(phi);
    Eigen::Matrix3d m;
    m << c, 0, -s, 0, 1, 0, s, 0, c;
    return m;
}

Eigen::Matrix3d kappaMatrix(double kappa)
{
    const double c = std::cos(kappa), s = std::sin(kappa);
    Eigen::Matrix3d m;
    m << c, s, 0, -s, c, 0, 0, 0, 1;
    return m;
}

int rotationToAngles(const Eigen::Matrix3d& M, Eigen::Vector3d& angles, int order)
{
    if (order == kAngleOrderAdaptive)  // 4.(3): |cos| of the middle angle >= 0.6
        order = std::abs(M(0, 2)) <= kAngleSwitch   ? kAngleOrderOmegaPhiKappa
                : std::abs(M(2, 0)) <= kAngleSwitch ? kAngleOrderKappaPhiOmega
                                                    : kAngleOrderKappaOmegaPhi;
    double omega = 0.0, phi = 0.0, kappa = 0.0;
    if (order == kAngleOrderOmegaPhiKappa)
    {
        // M13 = -sin Phi, (M23, M33) = cos Phi (sin Omega, cos Omega); [Omega]^T M = [Phi][K] has
        // the row 2 (-sin K, cos K, 0).
        middleAndLeft(-M(0, 2), M(1, 2), M(2, 2), phi, omega);
        const double c = std::cos(omega), s = std::sin(omega);
        kappa = outerAngle(-(c * M(1, 0) - s * M(2, 0)), c * M(1, 1) - s * M(2, 1));
    }
    else if (order == kAngleOrderKappaPhiOmega)
    {
        // M31 = sin Phi, (-M21, M11) = cos Phi (sin K, cos K); [K]^T M = [Phi][Omega] has the
        // row 2 (0, cos Omega, sin Omega).
        middleAndLeft(M(2, 0), -M(1, 0), M(0, 0), phi, kappa);
        const double c = std::cos(kappa), s = std::sin(kappa);
        omega = outerAngle(s * M(0, 2) + c * M(1, 2), s * M(0, 1) + c * M(1, 1));
    }
    else if (order == kAngleOrderKappaOmegaPhi)
    {
        // M32 = -sin Omega, (M12, M22) = cos Omega (sin K, cos K); [K]^T M = [Omega][Phi] has the
        // row 1 (cos Phi, 0, -sin Phi).
        middleAndLeft(-M(2, 1), M(0, 1), M(1, 1), omega, kappa);
        const double c = std::cos(kappa), s = std::sin(kappa);
        phi = outerAngle(-(c * M(0, 2) - s * M(1, 2)), c * M(0, 0) - s * M(1, 0));
    }
    else
        return -1;
    angles = Eigen::Vector3d(omega, phi, kappa);
    return order;
}

Eigen::Matrix3d anglesToRotation(const Eigen::Vector3d& a, int order)
{
    switch (order)
    {
    case kAngleOrderOmegaPhiKappa: return omegaMatrix(a[0]) * phiMatrix(a[1]) * kappaMatrix(a[2]);
    case kAngleOrderKappaPhiOmega: return kappaMatrix(a[2]) * phiMatrix(a[1]) * omegaMatrix(a[0]);
    case kAngleOrderKappaOmegaPhi: return kappaMatrix(a[2]) * omegaMatrix(a[0]) * phiMatrix(a[1]);
    default: return Eigen::Matrix3d::Identity();
    }
}

}  // namespace core

namespace {

// An angle order for decomposing (ANGLE_ORDER_ADAPTIVE allowed) or composing (fixed orders only).
void checkOrder(int order, int lowest, const char* fn)
{
    const bool adaptiveAllowed = lowest == ANGLE_ORDER_ADAPTIVE;
    if (order < lowest || order > ANGLE_ORDER_KAPPA_OMEGA_PHI)
        CV_Error(Error::StsBadArg,
                 format("%s: order = %d is not %s (ANGLE_ORDER_OMEGA_PHI_KAPPA = 0, "
                        "ANGLE_ORDER_KAPPA_PHI_OMEGA = 1, ANGLE_ORDER_KAPPA_OMEGA_PHI = 2%s)",
                        fn, order, adaptiveAllowed ? "an AngleOrder" : "a fixed AngleOrder",
                        adaptiveAllowed ? ", ANGLE_ORDER_ADAPTIVE = -1" : ""));
}

//! The order of a decomposition: a fixed AngleOrder or ANGLE_ORDER_ADAPTIVE.
void checkDecompositionOrder(int order, const char* fn)
{
    checkOrder(order, ANGLE_ORDER_ADAPTIVE, fn);
}

//! The order of a composition: a fixed AngleOrder.
void checkFixedOrder(int order, const char* fn)
{
    checkOrder(order, ANGLE_ORDER_OMEGA_PHI_KAPPA, fn);
}

//! A 3x3 rotation matrix argument: layout, type, finiteness, orthonormality (tolerance 1e-6, as
//! rotationMatrixToPope and relativeOrientationFromRt).
Eigen::Matrix3d readRotation(const Mat& m, const char* fn, const char* name)
{
    if (m.rows != 3 || m.cols != 3 || m.channels() != 1)
        CV_Error(Error::StsBadSize, format("%s: %s is %dx%d with %d channel(s): it must be 3x3 "
                                           "1-channel",
                                           fn, name, m.rows, m.cols, m.channels()));
    if (m.depth() != CV_32F && m.depth() != CV_64F)
        CV_Error(Error::StsUnsupportedFormat, format("%s: %s has type %s: it must be CV_32F or "
                                                     "CV_64F",
                                                     fn, name, typeToString(m.type()).c_str()));
    Matx33d x;
    if (m.depth() == CV_64F)  // row by row (a region of interest is not continuous)
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                x(r, c) = m.at<double>(r, c);
    else
        m.convertTo(Mat(3, 3, CV_64F, x.val), CV_64F);
    for (int i = 0; i < 9; ++i)
        if (!std::isfinite(x.val[i]))
            CV_Error(Error::StsBadArg, format("%s: %s(%d, %d) = %g must be finite", fn, name, i / 3,
                                              i % 3, x.val[i]));
    Eigen::Matrix3d e;
    cv2eigen(x, e);
    if (!core::isRotationMatrix(e, 1e-6))
        CV_Error(Error::StsBadArg,
                 format("%s: %s is not a rotation matrix (|%s %s^T - I| = %g and |det %s - 1| = "
                        "%g must be <= 1e-6; first row [%g %g %g])",
                        fn, name, name, name, core::orthogonalityDefect(e), name,
                        std::abs(e.determinant() - 1.0), x(0, 0), x(0, 1), x(0, 2)));
    return e;
}

Eigen::Vector3d readAngles(const Vec3d& angles, const char* fn)
{
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(angles[k]))
            CV_Error(Error::StsBadArg, format("%s: angles = (%g, %g, %g) must be finite", fn,
                                              angles[0], angles[1], angles[2]));
    return Eigen::Vector3d(angles[0], angles[1], angles[2]);
}

int decompose(const Eigen::Matrix3d& M, Vec3d& angles, int order)
{
    Eigen::Vector3d a;
    const int used = core::rotationToAngles(M, a, order);
    angles = Vec3d(a[0], a[1], a[2]);
    return used;
}

Matx33d toMatx(const Eigen::Matrix3d& e)
{
    Matx33d m;
    eigen2cv(e, m);
    return m;
}

}  // namespace

int rotationToAngles(InputArray M, Vec3d& angles, int order)
{
    CV_INSTRUMENT_REGION();
    checkDecompositionOrder(order, "rotationToAngles");
    return decompose(readRotation(M.getMat(), "rotationToAngles", "M"), angles, order);
}

Matx33d anglesToRotation(const Vec3d& angles, int order)
{
    checkFixedOrder(order, "anglesToRotation");
    return toMatx(core::anglesToRotation(readAngles(angles, "anglesToRotation"), order));
}

int rotationToAnglesCv(InputArray R, Vec3d& angles, int order)
{
    CV_INSTRUMENT_REGION();
    checkDecompositionOrder(order, "rotationToAnglesCv");
    const Mat m = R.getMat();
    Eigen::Matrix3d Rcv;
    if (m.total() * m.channels() == 3)  // a rotation vector (cv::Rodrigues' other form)
    {
        const Vec3d r = detail::readVector3(R, "rotationToAnglesCv: R (rotation vector)");
        Rcv = core::rotationFromVector(Eigen::Vector3d(r[0], r[1], r[2]));
    }
    else
        Rcv = readRotation(m, "rotationToAnglesCv", "R");
    return decompose(Eigen::Matrix3d(Rcv.transpose() * core::photogrammetricFlip()), angles,
                     order);  // M = R^T F
}

Matx33d anglesToRotationCv(const Vec3d& angles, int order)
{
    checkFixedOrder(order, "anglesToRotationCv");
    const Eigen::Matrix3d M =
        core::anglesToRotation(readAngles(angles, "anglesToRotationCv"), order);
    return toMatx(core::photogrammetricFlip() * M.transpose());  // R = F M^T
}

}  // namespace resection
}  // namespace cv
