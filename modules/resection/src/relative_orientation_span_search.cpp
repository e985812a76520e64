// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The span search of a rank-deficient eight-point system (planar scenes): the essential matrices
// (eq. 5's internal constraints) in the span of the near-null eigenvectors of eq. 9.
#include <algorithm>
#include <cmath>

#include "least_squares.hpp"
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

// ||B B^T B - B||_F^2 over the unit sphere of alpha (d <= 4) as a problem of levenbergMarquardt():
// a step moves alpha to (alpha + step).normalized(); the rows of the unused alpha_d.. are identity
// in the normal equations (their step is zero).
struct EssentialResidualProblem
{
    using Parameters = Eigen::Vector4d;
    const Eigen::Matrix3d* basis;
    int d;

    double cost(const Eigen::Vector4d& alpha) const
    {
        Eigen::Matrix3d B;
        return essentialResidual(basis, d, alpha, B).squaredNorm();
    }
    double normalEquations(const Eigen::Vector4d& alpha, Eigen::Matrix4d& JtJ,
                           Eigen::Vector4d& Jtr) const
    {
        Eigen::Matrix3d B;
        const Eigen::Matrix<double, 9, 1> r = essentialResidual(basis, d, alpha, B);
        const Eigen::Matrix<double, 9, 4> J = essentialJacobian(basis, d, alpha, B);
        JtJ = (J.transpose() * J);
        Jtr = J.transpose() * r;
        for (int k = d; k < 4; ++k)
            JtJ(k, k) = 1.0;
        return r.squaredNorm();
    }
    Eigen::Vector4d retract(const Eigen::Vector4d& alpha, const Eigen::Vector4d& step) const
    {
        return (alpha + step).normalized();
    }
};

// Levenberg-Marquardt on the unit sphere of alpha (EssentialResidualProblem) from alpha; B
// receives the matrix of the result. @return its cost ||B B^T B - B||_F^2.
double minimiseEssentialResidual(const Eigen::Matrix3d* basis, int d, Eigen::Vector4d& alpha,
                                 Eigen::Matrix3d& B)
{
    LevenbergMarquardtOptions options;
    options.maxIterations = 50;
    options.minCost = 1e-30;
    options.initialDamping = 1e-3;
    options.minDamping = 1e-12;
    options.maxDamping = 1e8;
    options.absoluteRidge = 1e-15;
    // Converged, or at a minimum of ||B B^T B - B|| above zero (noisy data: no exact essential
    // matrix in the span), where the steps only creep: a decrease below 1e-9 of the cost moves B
    // far less than the refinement that follows resolves.
    options.relativeDecrease = 1e-9;
    options.decreaseOfOldCost = true;
    options.stepTolerance = 1e-13;
    options.stalledStep = 1e-12;  // no descent even for a step at rounding level
    const LeastSquaresReport report =
        levenbergMarquardt<4>(EssentialResidualProblem{basis, d}, alpha, options);
    essentialResidual(basis, d, alpha, B);
    return report.cost;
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
