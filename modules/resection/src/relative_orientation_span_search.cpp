// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The span search of a rank-deficient eight-point system (planar scenes): the essential matrices
// (eq. 5's internal constraints) in the span of the near-null eigenvectors of eq. 9.
#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

#include "relative_orientation_core.hpp"

namespace cv {
namespace resection {
namespace core {

namespace {

// r = vec(B B^T B - B) with B = sqrt(2) A(alpha) / ||A(alpha)||, A(alpha) = sum alpha_k basis[k].
Eigen::Matrix<double, 9, 1> essentialResidual(const Eigen::Matrix3d* basis, int d,
                                              const Eigen::Vector4d& alpha, Eigen::Matrix3d& B)
{
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    for (int k = 0; k < d; ++k)
        A += alpha[k] * basis[k];
    B = A * (std::sqrt(2.0) / A.norm());
    const Eigen::Matrix3d E = B * B.transpose() * B - B;
    return Eigen::Map<const Eigen::Matrix<double, 9, 1>>(E.data());
}

/* The Jacobian of essentialResidual() at alpha (B its matrix there), analytic: with
A = sum alpha_k basis[k] and B = sqrt(2) A / ||A||, dB/dalpha_k = (sqrt(2) / ||A||) (basis[k] -
A (A : basis[k]) / ||A||^2) =: B_k, and d(B B^T B - B) = B_k B^T B + B B_k^T B + B B^T B_k - B_k.
Columns d..3 are zero. */
Eigen::Matrix<double, 9, 4> essentialJacobian(const Eigen::Matrix3d* basis, int d,
                                              const Eigen::Vector4d& alpha,
                                              const Eigen::Matrix3d& B)
{
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    for (int k = 0; k < d; ++k)
        A += alpha[k] * basis[k];
    const double n2 = A.squaredNorm(), scale = std::sqrt(2.0 / n2);
    const Eigen::Matrix3d BtB = B.transpose() * B, BBt = B * B.transpose();
    Eigen::Matrix<double, 9, 4> J = Eigen::Matrix<double, 9, 4>::Zero();
    for (int k = 0; k < d; ++k)
    {
        const Eigen::Matrix3d Bk = scale * (basis[k] - A * (A.cwiseProduct(basis[k]).sum() / n2));
        const Eigen::Matrix3d dE = Bk * BtB + B * (Bk.transpose() * B) + BBt * Bk - Bk;
        J.col(k) = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(dE.data());
    }
    return J;
}

// Levenberg-Marquardt on the unit sphere of alpha (essentialJacobian(); d <= 4) from alpha; B
// receives the matrix of the result. @return its cost ||B B^T B - B||_F^2.
double minimiseEssentialResidual(const Eigen::Matrix3d* basis, int d, Eigen::Vector4d& alpha,
                                 Eigen::Matrix3d& B)
{
    Eigen::Matrix<double, 9, 1> r = essentialResidual(basis, d, alpha, B);
    double cost = r.squaredNorm(), mu = 1e-3;
    for (int it = 0; it < 50 && cost > 1e-30; ++it)
    {
        const Eigen::Matrix<double, 9, 4> J = essentialJacobian(basis, d, alpha, B);
        Eigen::Matrix4d M = (J.transpose() * J);
        const Eigen::Vector4d g = J.transpose() * r;
        M.diagonal() *= 1.0 + mu;
        for (int k = d; k < 4; ++k)
            M(k, k) = 1.0;
        M.diagonal().array() += 1e-15;
        const Eigen::Vector4d step = M.ldlt().solve(-g);
        if (!step.allFinite())
            break;
        const Eigen::Vector4d next = (alpha + step).normalized();
        Eigen::Matrix3d Bn;
        const Eigen::Matrix<double, 9, 1> rn = essentialResidual(basis, d, next, Bn);
        if (rn.squaredNorm() < cost)
        {
            // Converged, or at a minimum of ||B B^T B - B|| above zero (noisy data: no exact
            // essential matrix in the span), where the steps only creep: a decrease below 1e-9 of
            // the cost moves B far less than the refinement that follows resolves.
            const bool converged = step.norm() < 1e-13 || cost - rn.squaredNorm() <= 1e-9 * cost;
            alpha = next;
            r = rn;
            B = Bn;
            cost = rn.squaredNorm();
            mu = std::max(1e-12, 0.1 * mu);
            if (converged)
                break;
        }
        else if ((mu *= 10.0) > 1e8 || step.norm() < 1e-12)
            break;  // no descent even for a step at rounding level
    }
    return cost;
}

}  // namespace

int essentialInSubspace(const Eigen::Matrix3d* basis, int d, double accept, Eigen::Matrix3d* out,
                        int capacity)
{
    if (d < 1 || d > 4)
        return 0;
    Eigen::Vector4d starts[16];
    int ns = 0;
    for (int i = 0; i < d; ++i)
        starts[ns++] = Eigen::Vector4d::Unit(i);
    for (int i = 0; i < d; ++i)
        for (int j = i + 1; j < d; ++j)
        {
            starts[ns++] = (Eigen::Vector4d::Unit(i) + Eigen::Vector4d::Unit(j)) / std::sqrt(2.0);
            starts[ns++] = (Eigen::Vector4d::Unit(i) - Eigen::Vector4d::Unit(j)) / std::sqrt(2.0);
        }
    int written = 0;
    for (int st = 0; st < ns; ++st)
    {
        Eigen::Vector4d alpha = starts[st];
        Eigen::Matrix3d B;
        const double cost = minimiseEssentialResidual(basis, d, alpha, B);
        if (!(std::sqrt(cost) < accept))
            continue;
        bool duplicate = false;
        for (int k = 0; k < written && !duplicate; ++k)
            duplicate = std::min((out[k] - B).norm(), (out[k] + B).norm()) < 1e-6;
        if (!duplicate && written < capacity)
            out[written++] = B;
    }
    return written;
}

}  // namespace core
}  // namespace resection
}  // namespace cv
