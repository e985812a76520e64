// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Rotation angles (Omega, Phi, Kappa) of a camera rotation in one of three multiplication orders,
// with the adaptive choice of Hattori & Seki 4.(3); doc/angles.md derives every formula.
//  - [omega] = Rx(-omega), [phi] = Ry(-phi), [kappa] = Rz(-kappa) (passive, as eq. 13);
//  - M maps photogrammetric camera rays (x, y, -c) to object space: X - C = lambda M u;
//  - orders: 0 = [Omega][Phi][K], 1 = [K][Phi][Omega], 2 = [K][Omega][Phi]; -1 = adaptive:
//    order 0 if |M13| <= 0.8, else 1 if |M31| <= 0.8, else 2 (then |M32| < 0.6).
// The angles are always stored as (Omega, Phi, Kappa), whatever the order.
#ifndef OPENCV_RESECTION_ANGLES_CORE_HPP
#define OPENCV_RESECTION_ANGLES_CORE_HPP

#include <Eigen/Core>

namespace cv {
namespace resection {
namespace core {

constexpr int kAngleOrderAdaptive = -1;      //!< choose by the 0.8 rule of 4.(3)
constexpr int kAngleOrderOmegaPhiKappa = 0;  //!< [Omega][Phi][K]
constexpr int kAngleOrderKappaPhiOmega = 1;  //!< [K][Phi][Omega]
constexpr int kAngleOrderKappaOmegaPhi = 2;  //!< [K][Omega][Phi]
constexpr double kAngleSwitch = 0.8;         //!< the 0.8 of the adaptive rule

/** Angles (Omega, Phi, Kappa) of the rotation M in `order` (-1: the adaptive rule). The middle
 *  angle is in [-pi/2, pi/2] (atan2 of its sine and of the hypot of the two entries that carry its
 *  cosine), the outer ones in (-pi, pi]; the second outer angle comes from a row of the product
 *  with the first factor removed, so that the rotation round-trips to rounding error even at the
 *  gimbal lock of a fixed order. At cos(middle) = 0 exactly, the angle of the left factor is 0.
 *  M is used as given (not re-orthonormalised); it should be a rotation (the caller checks).
 *  @return the order used (0, 1 or 2), or -1 (angles untouched) for an unknown order. */
int rotationToAngles(const Eigen::Matrix3d& M, Eigen::Vector3d& angles, int order);

//! The rotation of the angles (Omega, Phi, Kappa) in `order` (0, 1 or 2); the identity for any
//! other order.
Eigen::Matrix3d anglesToRotation(const Eigen::Vector3d& angles, int order);

//! [omega] = Rx(-omega) (eq. 13).
Eigen::Matrix3d omegaMatrix(double omega);
//! [phi] = Ry(-phi) (eq. 13).
Eigen::Matrix3d phiMatrix(double phi);
//! [kappa] = Rz(-kappa) (eq. 13).
Eigen::Matrix3d kappaMatrix(double kappa);

}  // namespace core
}  // namespace resection
}  // namespace cv

#endif
