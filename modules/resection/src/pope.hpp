// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Pope parameters (d, a, b, c) and rotation vectors, in Eigen (shared by the kernels and the glue).
#ifndef OPENCV_RESECTION_POPE_HPP
#define OPENCV_RESECTION_POPE_HPP

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

#include "numerics.hpp"

namespace cv {
namespace resection {
namespace core {

//! Rotation matrix of eq. 38 (Zeng & Wang 1992) from unit Pope parameters (d, a, b, c); it is the
//! transpose of the Hamilton rotation matrix of the quaternion (d, a, b, c).
inline Eigen::Matrix3d popeMatrix(const Eigen::Vector4d& q)
{
    const double d = q[0], a = q[1], b = q[2], c = q[3];
    Eigen::Matrix3d R;
    R << d * d + a * a - b * b - c * c, 2 * (a * b + c * d), 2 * (a * c - b * d),  //
        2 * (a * b - c * d), d * d - a * a + b * b - c * c, 2 * (b * c + a * d),   //
        2 * (a * c + b * d), 2 * (b * c - a * d), d * d - a * a - b * b + c * c;
    return R;
}

//! Pope parameters of a rotation matrix (inverse of eq. 38), canonical d >= 0.
inline Eigen::Vector4d popeFromRotation(const Eigen::Matrix3d& R)
{
    const Eigen::Quaterniond q(R);  // Hamilton quaternion, robust branch on the largest diagonal
    Eigen::Vector4d pope(q.w(), -q.x(), -q.y(), -q.z());
    pope.normalize();
    return pope[0] < 0 ? Eigen::Vector4d(-pope) : pope;
}

//! Rotation vector (axis * angle) of a rotation matrix, accurate up to and including 180 degrees
//! (through the quaternion, unlike the trace formula of cv::Rodrigues).
inline Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R)
{
    Eigen::Quaterniond q(R);
    if (q.w() < 0)
        q.coeffs() = -q.coeffs();
    const Eigen::Vector3d v = q.vec();
    const double s = v.norm();
    if (s == 0.0)
        return Eigen::Vector3d::Zero();
    return (2.0 * std::atan2(s, q.w()) / s) * v;
}

//! Rotation matrix of a rotation vector, through the unit quaternion (no loss near 0 or 180 degrees).
//! The angle is the overflow-free norm of r (any finite r; beyond ~1e16 rad the angle modulo 2 pi
//! is not resolved by a double, but the result is still a rotation).
inline Eigen::Matrix3d rotationFromVector(const Eigen::Vector3d& r)
{
    const double theta = std::hypot(r.x(), r.y(), r.z());
    const double k = theta > 1e-12 ? std::sin(0.5 * theta) / theta : 0.5;
    const Eigen::Quaterniond q(std::cos(0.5 * theta), k * r.x(), k * r.y(), k * r.z());
    return q.normalized().toRotationMatrix();
}

//! v / |v| without overflow or underflow for any finite non-zero v (scaled by its largest entry
//! first); the zero vector when v is zero or not finite.
template <int N>
Eigen::Matrix<double, N, 1> unitVector(const Eigen::Matrix<double, N, 1>& v)
{
    const double big = v.cwiseAbs().maxCoeff();
    if (!(big > 0.0) || !std::isfinite(big))
        return Eigen::Matrix<double, N, 1>::Zero();
    const Eigen::Matrix<double, N, 1> w = v / big;
    return w / w.norm();
}

}  // namespace core
}  // namespace resection
}  // namespace cv

#endif
