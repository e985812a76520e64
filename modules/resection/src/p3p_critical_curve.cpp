// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The critical curve of space resection (Zeng & Wang 1992, eqs. 56-62): image points whose rays
// under two solutions are coplanar with the base, so that a fourth control point seen there may
// fit both solutions.
#include <cmath>

#include <Eigen/Core>
#include <opencv2/core/eigen.hpp>

#include "array_io.hpp"
#include "numerics.hpp"
#include "pope.hpp"
#include "precomp.hpp"

namespace cv {
namespace resection {

namespace {

// Eq. 61 as a quadratic form in camera-frame rays v: det[B; R1^T v; R2^T v] = v^T Q v with
// Q = sym(-R1 [B]x R2^T), B = C2 - C1 (eq. 60). Ri: object -> camera, Ci: stations. Valid in any
// camera frame (photogrammetric or OpenCV) as long as both Ri use the same one. The cone is
// homogeneous in B, so B is taken as a unit vector (no overflow at any scale of the stations).
Eigen::Matrix3d criticalCone(const Eigen::Matrix3d& R1, const Eigen::Vector3d& C1,
                             const Eigen::Matrix3d& R2, const Eigen::Vector3d& C2)
{
    const Eigen::Vector3d B = core::unitVector<3>(C2 - C1);
    if (!(B.norm() > 0.5))
        CV_Error(Error::StsBadArg,
                 "critical curve: the two solutions coincide or share the station (zero base): no "
                 "cone");
    const Eigen::Matrix3d M = -R1 * core::crossProductMatrix(B) * R2.transpose();
    const Eigen::Matrix3d Q = 0.5 * (M + M.transpose());
    const double len = Q.norm();
    if (!(len > 1e-12))
        CV_Error(Error::StsBadArg, format("critical curve: the two solutions coincide (|Q| = %g "
                                          "for a unit base)",
                                          len));
    return Q / len;
}

// Angular distance from the ray v to the cone w^T Q w = 0: Newton projection of the unit ray
// along the tangential gradient of the quadratic form (first step = the first-order distance).
double angleToCone(const Eigen::Matrix3d& Q, const Eigen::Vector3d& ray)
{
    const Eigen::Vector3d v = core::unitVector<3>(ray);
    Eigen::Vector3d w = v;
    for (int it = 0; it < 16; ++it)
    {
        const double f = w.dot(Q * w);
        Eigen::Vector3d g = 2.0 * (Q * w);
        g -= g.dot(w) * w;
        const double gg = g.squaredNorm();
        if (std::abs(f) <= 1e-15 || gg == 0.0)
            break;
        w = (w - (f / gg) * g).normalized();
    }
    const double angle = std::atan2(v.cross(w).norm(), v.dot(w));
    return angle > 0.5 * CV_PI ? CV_PI - angle : angle;  // -w lies on the cone too
}

Eigen::Matrix3d popeRotation(const ExteriorOrientation& eo, const char* name)
{
    const Vec4d q = detail::readPope(eo.pope, name);
    return core::popeMatrix(Eigen::Vector4d(q[0], q[1], q[2], q[3]));
}

Eigen::Vector3d stationOf(const ExteriorOrientation& eo, const char* name)
{
    detail::checkCoordinates(eo.station.val, 1, 3, name);
    return Eigen::Vector3d(eo.station[0], eo.station[1], eo.station[2]);
}

Eigen::Matrix3d photogrammetricCone(const ExteriorOrientation& first,
                                    const ExteriorOrientation& second)
{
    return criticalCone(popeRotation(first, "critical curve: first.pope"),
                        stationOf(first, "critical curve: first.station"),
                        popeRotation(second, "critical curve: second.pope"),
                        stationOf(second, "critical curve: second.station"));
}

Eigen::Matrix3d openCvCone(InputArray rvec1, InputArray tvec1, InputArray rvec2, InputArray tvec2)
{
    Eigen::Vector3d r1, t1, r2, t2;
    cv2eigen(Matx31d(detail::readVector3(rvec1, "rvec1")), r1);
    cv2eigen(Matx31d(detail::readVector3(tvec1, "tvec1")), t1);
    cv2eigen(Matx31d(detail::readVector3(rvec2, "rvec2")), r2);
    cv2eigen(Matx31d(detail::readVector3(tvec2, "tvec2")), t2);
    const Eigen::Matrix3d R1 = core::rotationFromVector(r1), R2 = core::rotationFromVector(r2);
    return criticalCone(R1, -(R1.transpose() * t1), R2, -(R2.transpose() * t2));
}

// T^T C T scaled to unit Frobenius norm; T is scaled to its largest entry first (the conic is
// homogeneous), so that no product overflows for any accepted camera matrix or principal distance.
Matx33d transformedConic(const Eigen::Matrix3d& C, const Eigen::Matrix3d& T)
{
    const Eigen::Matrix3d S = T / T.cwiseAbs().maxCoeff();
    const Eigen::Matrix3d out = S.transpose() * C * S;
    const double len = out.norm();
    Matx33d m;
    eigen2cv(Eigen::Matrix3d(out / len), m);
    if (!(len > 0.0) || !std::isfinite(len))
        CV_Error(Error::StsBadArg,
                 "critical conic: the conic vanishes at this scale of the camera "
                 "(a scale problem)");
    return m;
}

}  // namespace

Matx33d criticalConic(const ExteriorOrientation& first, const ExteriorOrientation& second,
                      double principalDistance)
{
    detail::checkFocal(principalDistance, "criticalConic: principalDistance");
    // Eq. 62: substitute the ray (x, y, -f) = D (x, y, 1), D = diag(1, 1, -f).
    const Eigen::Matrix3d D = Eigen::Vector3d(1, 1, -principalDistance).asDiagonal();
    return transformedConic(photogrammetricCone(first, second), D);
}

double criticalCurveAngle(const ExteriorOrientation& first, const ExteriorOrientation& second,
                          const Point2d& imagePoint, double principalDistance)
{
    detail::checkFocal(principalDistance, "criticalCurveAngle: principalDistance");
    double xy[2] = {imagePoint.x, imagePoint.y};
    detail::checkCoordinates(xy, 1, 2, "criticalCurveAngle: imagePoint");
    detail::normaliseImageCoordinates(xy, 1, principalDistance, "criticalCurveAngle: imagePoint",
                                      "principalDistance");
    return angleToCone(photogrammetricCone(first, second), Eigen::Vector3d(xy[0], xy[1], -1.0));
}

Matx33d criticalConicPixels(InputArray rvec1, InputArray tvec1, InputArray rvec2, InputArray tvec2,
                            InputArray cameraMatrix)
{
    Eigen::Matrix3d K;
    cv2eigen(detail::readCameraMatrix(cameraMatrix), K);
    // Rays (x/z, y/z, 1) = K^-1 (u, v, 1); K^-1 of the upper-triangular K, entries <= 1e300.
    Eigen::Matrix3d Kinv = Eigen::Matrix3d::Identity();
    Kinv(0, 0) = 1.0 / K(0, 0);
    Kinv(1, 1) = 1.0 / K(1, 1);
    Kinv(0, 1) = -K(0, 1) / (K(0, 0) * K(1, 1));
    Kinv(1, 2) = -K(1, 2) / K(1, 1);
    Kinv(0, 2) = -(K(0, 2) + Kinv(0, 1) * K(0, 0) * K(1, 2)) / K(0, 0);
    return transformedConic(openCvCone(rvec1, tvec1, rvec2, tvec2), Kinv);
}

double criticalCurveAnglePixels(InputArray rvec1, InputArray tvec1, InputArray rvec2,
                                InputArray tvec2, InputArray cameraMatrix, InputArray distCoeffs,
                                const Point2d& imagePoint)
{
    const Matx33d K = detail::readCameraMatrix(cameraMatrix);
    const bool distorted = detail::readDistortion(distCoeffs);
    double xy[2] = {imagePoint.x, imagePoint.y};
    detail::checkCoordinates(xy, 1, 2, "criticalCurveAnglePixels: imagePoint");
    detail::normalisePixels(xy, 1, K, distCoeffs, distorted,
                            "criticalCurveAnglePixels: imagePoint");
    return angleToCone(openCvCone(rvec1, tvec1, rvec2, tvec2), Eigen::Vector3d(xy[0], xy[1], 1.0));
}

}  // namespace resection
}  // namespace cv
