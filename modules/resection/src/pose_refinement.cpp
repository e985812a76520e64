// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
#include "pose_refinement.hpp"

#include <cmath>

#include "least_squares.hpp"
#include "numerics.hpp"
#include "pope.hpp"

namespace cv {
namespace resection {
namespace core {

namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// The reprojection errors of the selected points as a problem of levenbergMarquardt(): the
// parameters are the pose, a step (w, dt) moves it to (exp([w]x) R, t + dt).
struct ReprojectionProblem
{
    using Parameters = CameraPose;
    const Eigen::Vector3d* X;
    const Eigen::Vector2d* x;
    const int* indices;
    int count;
    Eigen::Matrix2d A;
    double c;  // Cauchy scale, 0 for least squares

    double cost(const CameraPose& pose) const { return accumulate(pose, nullptr, nullptr); }
    double normalEquations(const CameraPose& pose, Matrix6d& JtJ, Vector6d& Jtr) const
    {
        return accumulate(pose, &JtJ, &Jtr);
    }
    CameraPose retract(const CameraPose& pose, const Vector6d& step) const
    {
        CameraPose next;
        next.R = rotationFromVector(step.head<3>()) * pose.R;
        next.t = pose.t + step.tail<3>();
        return next;
    }

    // Cost, and optionally the normal equations, of the pose on the selected points: least
    // squares for c = 0, else the Cauchy loss rho(s) = c^2 log(1 + s / c^2) of s = |r|^2, with the
    // Gauss-Newton model of the loss of Triggs et al. (2000): gradient rho' J^T r and the Hessian
    // J^T (rho' I + 2 rho'' r r^T) J (rho' = 1 / (1 + s / c^2), rho'' = -rho'^2 / c^2), which
    // converges as fast as least squares does; where rho' + 2 rho'' s <= 0 (|r| >= c) the second
    // term is dropped (iteratively reweighted least squares), which keeps the matrix positive
    // semi-definite.
    double accumulate(const CameraPose& pose, Matrix6d* JtJ, Vector6d* Jtr) const
    {
        const double ic2 = c > 0.0 ? 1.0 / (c * c) : 0.0;
        double cost = 0.0;
        if (JtJ)
        {
            JtJ->setZero();
            Jtr->setZero();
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
            if (!JtJ)
                continue;
            const double w = c > 0.0 ? 1.0 / (1.0 + r2 * ic2) : 1.0;  // rho'
            const double w2 = c > 0.0 ? -2.0 * w * w * ic2 : 0.0;     // 2 rho''
            const bool curved = w + w2 * r2 > 0.0;
            // A d(u, v)/dXc, then dXc/dw = -[RX]x (left perturbation), dXc/dt = I.
            Eigen::Matrix<double, 2, 3> dp;
            dp << iz, 0.0, -u * iz, 0.0, iz, -v * iz;
            dp = A * dp;
            Eigen::Matrix<double, 2, 6> J;
            J.leftCols<3>() = dp * crossProductMatrix(-RX);
            J.rightCols<3>() = dp;
            if (curved && w2 != 0.0)
            {
                const Eigen::Matrix2d W =
                    w * Eigen::Matrix2d::Identity() + w2 * res * res.transpose();
                JtJ->noalias() += J.transpose() * W * J;
            }
            else
                JtJ->noalias() += w * (J.transpose() * J);
            Jtr->noalias() += w * (J.transpose() * res);
        }
        return cost;
    }
};

}  // namespace

bool refinePose(const Eigen::Vector3d* objectPoints, const Eigen::Vector2d* imagePoints,
                const int* indices, int count, const Eigen::Matrix2d& pixelScale, CameraPose& pose,
                int maxIterations, double cauchyScale)
{
    if (count < 3)
        return false;
    const ReprojectionProblem problem{objectPoints, imagePoints, indices,
                                      count,        pixelScale,  cauchyScale};
    LevenbergMarquardtOptions options;
    options.maxIterations = maxIterations;
    options.initialDamping = 1e-6;
    options.minDamping = 1e-9;
    options.maxDamping = 1e6;
    options.relativeDecrease = 1e-12;
    const LeastSquaresReport report = levenbergMarquardt<6>(problem, pose, options);
    return report.cost < report.initialCost;
}

}  // namespace core
}  // namespace resection
}  // namespace cv
