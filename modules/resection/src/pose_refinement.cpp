// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
#include "pose_refinement.hpp"

#include <Eigen/Cholesky>

#include <cmath>

#include "pope.hpp"

namespace cv {
namespace resection {
namespace core {

namespace {

struct NormalEquations
{
    Eigen::Matrix<double, 6, 6> JtJ;
    Eigen::Matrix<double, 6, 1> Jtr;
    double cost;
};

// Cost, and optionally the normal equations, of the pose on the selected points: least squares
// for c = 0, else the Cauchy loss rho(s) = c^2 log(1 + s / c^2) of s = |r|^2, with the Gauss-Newton
// model of the loss of Triggs et al. (2000): gradient rho' J^T r and the Hessian
// J^T (rho' I + 2 rho'' r r^T) J (rho' = 1 / (1 + s / c^2), rho'' = -rho'^2 / c^2), which converges
// as fast as least squares does; where rho' + 2 rho'' s <= 0 (|r| >= c) the second term is dropped
// (iteratively reweighted least squares), which keeps the matrix positive semi-definite.
void accumulate(const Eigen::Vector3d* X, const Eigen::Vector2d* x, const int* indices, int count,
                const Eigen::Matrix2d& A, const CameraPose& pose, double c, NormalEquations* ne,
                double& cost)
{
    const double ic2 = c > 0.0 ? 1.0 / (c * c) : 0.0;
    cost = 0.0;
    if (ne)
    {
        ne->JtJ.setZero();
        ne->Jtr.setZero();
    }
    for (int k = 0; k < count; ++k)
    {
        const int i = indices ? indices[k] : k;
        const Eigen::Vector3d RX = pose.R * X[i];
        const Eigen::Vector3d Xc = RX + pose.t;
        if (!(Xc.z() > 0.0))
        {
            cost += 1e30;  // behind the camera: this pose is worse than any in front
            continue;
        }
        const double iz = 1.0 / Xc.z();
        const double u = Xc.x() * iz, v = Xc.y() * iz;
        const Eigen::Vector2d res = A * Eigen::Vector2d(u - x[i].x(), v - x[i].y());
        const double r2 = res.squaredNorm();
        cost += c > 0.0 ? c * c * std::log1p(r2 * ic2) : r2;
        if (!ne)
            continue;
        const double w = c > 0.0 ? 1.0 / (1.0 + r2 * ic2) : 1.0;  // rho'
        const double w2 = c > 0.0 ? -2.0 * w * w * ic2 : 0.0;     // 2 rho''
        const bool curved = w + w2 * r2 > 0.0;
        // A d(u, v)/dXc, then dXc/dw = -[RX]x (left perturbation), dXc/dt = I.
        Eigen::Matrix<double, 2, 3> dp;
        dp << iz, 0.0, -u * iz, 0.0, iz, -v * iz;
        dp = A * dp;
        Eigen::Matrix3d skew;
        skew << 0, RX.z(), -RX.y(), -RX.z(), 0, RX.x(), RX.y(), -RX.x(), 0;  // -[RX]x
        Eigen::Matrix<double, 2, 6> J;
        J.leftCols<3>() = dp * skew;
        J.rightCols<3>() = dp;
        if (curved && w2 != 0.0)
        {
            const Eigen::Matrix2d W = w * Eigen::Matrix2d::Identity() + w2 * res * res.transpose();
            ne->JtJ.noalias() += J.transpose() * W * J;
        }
        else
            ne->JtJ.noalias() += w * (J.transpose() * J);
        ne->Jtr.noalias() += w * (J.transpose() * res);
    }
    if (ne)
        ne->cost = cost;
}

}  // namespace

bool refinePose(const Eigen::Vector3d* objectPoints, const Eigen::Vector2d* imagePoints,
                const int* indices, int count, const Eigen::Matrix2d& pixelScale, CameraPose& pose,
                int maxIterations, double cauchyScale)
{
    const double c = cauchyScale;
    if (count < 3)
        return false;
    NormalEquations ne;
    double cost;
    accumulate(objectPoints, imagePoints, indices, count, pixelScale, pose, c, &ne, cost);
    const double initial = cost;
    double lambda = 1e-6;
    for (int it = 0; it < maxIterations; ++it)
    {
        Eigen::Matrix<double, 6, 6> A = ne.JtJ;
        A.diagonal() *= 1.0 + lambda;
        A.diagonal().array() += 1e-12 * (ne.JtJ.diagonal().maxCoeff() + 1e-300);
        const Eigen::Matrix<double, 6, 1> step = A.ldlt().solve(-ne.Jtr);
        if (!step.allFinite())
            break;
        CameraPose next;
        next.R = rotationFromVector(step.head<3>()) * pose.R;
        next.t = pose.t + step.tail<3>();
        double nextCost;
        accumulate(objectPoints, imagePoints, indices, count, pixelScale, next, c, nullptr,
                   nextCost);
        if (nextCost < cost)
        {
            const bool converged = cost - nextCost <= 1e-12 * cost;
            pose = next;
            cost = nextCost;
            lambda = std::max(1e-9, lambda * 0.1);
            if (converged)
                break;
            accumulate(objectPoints, imagePoints, indices, count, pixelScale, pose, c, &ne, cost);
        }
        else
        {
            lambda *= 10.0;
            if (lambda > 1e6)
                break;
        }
    }
    return cost < initial;
}

}  // namespace core
}  // namespace resection
}  // namespace cv
