// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Small shared numerics of the kernels and the glue: the cross-product matrix, the flip between the
// photogrammetric and the OpenCV camera axes, and the is-a-rotation test.
#ifndef OPENCV_RESECTION_NUMERICS_HPP
#define OPENCV_RESECTION_NUMERICS_HPP

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>

namespace cv {
namespace resection {
namespace core {

//! The cross-product (skew-symmetric) matrix [v]x: [v]x w = v x w.
inline Eigen::Matrix3d crossProductMatrix(const Eigen::Vector3d& v)
{
    Eigen::Matrix3d S;
    S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return S;
}

//! F = diag(1, -1, -1), which maps the photogrammetric camera axes (z towards the viewer) onto
//! OpenCV's (z forward) and back: R_cv = F R_photogrammetric.
inline Eigen::Matrix3d photogrammetricFlip()
{
    return Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
}

//! |R R^T - I|_F, the orthogonality defect of R (isRotationMatrix()).
inline double orthogonalityDefect(const Eigen::Matrix3d& R)
{
    return (R * R.transpose() - Eigen::Matrix3d::Identity()).norm();
}

//! Whether R is a rotation matrix: finite, |R R^T - I|_F <= tol and |det R - 1| <= tol. NaN-safe
//! (a product that overflows fails the test instead of passing it).
inline bool isRotationMatrix(const Eigen::Matrix3d& R, double tol)
{
    if (!R.allFinite() || !(R.cwiseAbs().maxCoeff() <= 2.0))
        return false;
    return orthogonalityDefect(R) <= tol && std::abs(R.determinant() - 1.0) <= tol;
}

}  // namespace core
}  // namespace resection
}  // namespace cv

#endif
