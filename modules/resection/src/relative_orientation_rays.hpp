// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Small inline helpers shared by the relative_orientation_*.cpp stages: the ray of a normalised
// image point, index selection, the coplanarity matrix of a parameter vector, the model Z axis.
#ifndef OPENCV_RESECTION_RELATIVE_ORIENTATION_RAYS_HPP
#define OPENCV_RESECTION_RELATIVE_ORIENTATION_RAYS_HPP

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "relative_orientation_core.hpp"

namespace cv {
namespace resection {
namespace core {
namespace ro {

constexpr double kPi = 3.14159265358979323846;

inline Eigen::Vector3d ray(const Eigen::Vector2d& x) { return Eigen::Vector3d(x.x(), x.y(), -1.0); }

inline int at(const int* idx, int k) { return idx ? idx[k] : k; }

// To (-pi, pi].
inline double wrapAngle(double a)
{
    a = std::remainder(a, 2.0 * kPi);
    return a <= -kPi ? a + 2.0 * kPi : a;
}

inline Eigen::Matrix3d matrixOf(const CoplanarityVector& a)
{
    Eigen::Matrix3d A;
    A << a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8];
    return A;
}

// The model Z axis of the canonical m (third row of modelRotations' m) and s = sqrt(1 - b3^2).
inline Eigen::Vector3d modelZ(const Eigen::Vector3d& b, double& s)
{
    s = std::sqrt(std::max(0.0, 1.0 - b.z() * b.z()));
    if (!(s > 1e-12))
        return Eigen::Vector3d(-b.z(), 0.0, 0.0);  // kappa1 = 0: Y = e2, Z = X x Y
    return (Eigen::Vector3d::UnitZ() - b.z() * b) / s;
}

}  // namespace ro
}  // namespace core
}  // namespace resection
}  // namespace cv

#endif
