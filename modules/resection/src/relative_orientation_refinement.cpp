// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The residuals of a relative orientation (Sampson's, the y-parallax of eq. 10) and the rigorous
// relative orientation of 3.(7): Levenberg-Marquardt (least_squares.hpp) on the five parameters of
// a pose.
#include <cmath>
#include <limits>

#include "least_squares.hpp"
#include "numerics.hpp"
#include "pope.hpp"
#include "relative_orientation_core.hpp"
#include "relative_orientation_rays.hpp"

namespace cv {
namespace resection {
namespace core {

using ro::at;
using ro::modelZ;
using ro::ray;

// ---- residuals ----------------------------------------------------------------------------------

double residual(const Eigen::Vector2d& x1, const Eigen::Vector2d& x2, const RelativePose& pose,
                const Eigen::Matrix3d& A, const ResidualSpec& spec)
{
    const Eigen::Vector3d u1 = ray(x1), u2 = ray(x2);
    const Eigen::Vector3d Au2 = A * u2;
    const double w = u1.dot(Au2);  // the coplanarity condition (eq. 2 / 3)
    if (spec.kind == Residual::Sampson)
    {
        const Eigen::Vector3d Atu1 = A.transpose() * u1;
        const double g = Au2.x() * Au2.x() / (spec.sx1 * spec.sx1) +
                         Au2.y() * Au2.y() / (spec.sy1 * spec.sy1) +
                         Atu1.x() * Atu1.x() / (spec.sx2 * spec.sx2) +
                         Atu1.y() * Atu1.y() / (spec.sy2 * spec.sy2);
        return g > 0.0 ? w / std::sqrt(g)
                       : (w == 0.0 ? 0.0 : std::numeric_limits<double>::infinity());
    }
    // Eq. 10: Dy = c (Y1 Z2 - Y2 Z1) / (Z1 Z2), (X, Y, Z)_1 = m u1, (X, Y, Z)_2 = n u2 = m Q u2;
    // Y1 Z2 - Y2 Z1 = u1^T A u2. A triple product within its rounding error (|A| <= 1) says the
    // rays are coplanar to working precision: no y-parallax, even for a ray on the base line or
    // in the model's XY plane (Z = 0), where the quotient is 0 / 0.
    if (std::abs(w) <= 8.0 * std::numeric_limits<double>::epsilon() * u1.norm() * u2.norm())
        return 0.0;
    double s;
    const Eigen::Vector3d mz = modelZ(pose.b, s);
    const double z1 = mz.dot(u1), z2 = mz.dot(pose.Q * u2);
    const double d = z1 * z2;
    return d != 0.0 ? spec.c * w / d : std::numeric_limits<double>::infinity();
}

double residualCost(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx, int count,
                    const RelativePose& pose, const ResidualSpec& spec)
{
    const Eigen::Matrix3d A = coplanarityMatrix(pose);
    double cost = 0.0;
    for (int k = 0; k < count; ++k)
    {
        const int i = at(idx, k);
        const double r = residual(x1[i], x2[i], pose, A, spec);
        cost += r * r;
    }
    return cost;
}

double rayleighQuotient(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx,
                        int count, const RelativePose& pose)
{
    // a^T X^T X a / a^T a = ||v||^2 / 2 for a^T a = 2 (eq. 9), v_i = u1^T A u2 (eq. 3).
    const Eigen::Matrix3d A = coplanarityMatrix(pose);
    double sum = 0.0;
    for (int k = 0; k < count; ++k)
    {
        const int i = at(idx, k);
        const double w = ray(x1[i]).dot(A * ray(x2[i]));
        sum += w * w;
    }
    return 0.5 * sum;
}

double yParallaxRms(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx, int count,
                    const RelativePose& pose, double c)
{
    if (count <= 0)
        return 0.0;
    ResidualSpec spec;
    spec.kind = Residual::YParallax;
    spec.c = c;
    return std::sqrt(residualCost(x1, x2, idx, count, pose, spec) / count);
}

// ---- rigorous relative orientation (3.(7)) ------------------------------------------------------

namespace {

// Two unit vectors spanning the plane orthogonal to the unit vector b.
void tangentBasis(const Eigen::Vector3d& b, Eigen::Vector3d& t1, Eigen::Vector3d& t2)
{
    int axis = 0;
    if (std::abs(b.y()) < std::abs(b[axis]))
        axis = 1;
    if (std::abs(b.z()) < std::abs(b[axis]))
        axis = 2;
    t1 = b.cross(Eigen::Vector3d::Unit(axis)).normalized();
    t2 = b.cross(t1);
}

using Vector5 = Eigen::Matrix<double, 5, 1>;

// What the residuals and their derivatives by the parameters (w, beta) of a pose need (Q exp([w]x),
// b + beta1 t1 + beta2 t2): A and dA / dw_k = -[b]x Q [e_k]x, dA / dbeta_j = -[t_j]x Q; for the
// y-parallax also the model Z axis and its derivatives along the tangents.
struct PoseLinearisation
{
    const RelativePose& pose;
    Eigen::Matrix3d A;
    Eigen::Matrix3d dA[5];
    Eigen::Vector3d mz, dmz[2];

    PoseLinearisation(const RelativePose& p, Residual kind) : pose(p), A(coplanarityMatrix(p))
    {
        Eigen::Vector3d t[2];
        tangentBasis(pose.b, t[0], t[1]);
        const Eigen::Matrix3d SbQ = crossProductMatrix(pose.b) * pose.Q;
        for (int k = 0; k < 3; ++k)
            dA[k] = -SbQ * crossProductMatrix(Eigen::Vector3d::Unit(k));
        for (int j = 0; j < 2; ++j)
            dA[3 + j] = -crossProductMatrix(t[j]) * pose.Q;
        double s = 1.0;
        mz = modelZ(pose.b, s);
        if (kind != Residual::YParallax)
            return;
        const Eigen::Vector3d& b = pose.b;
        const double s3 = s * s * s;
        for (int j = 0; j < 2; ++j)
        {
            const double t3 = t[j].z();
            dmz[j] = (-t3 * b - b.z() * t[j]) / s +
                     (b.z() * t3 / s3) * (Eigen::Vector3d::UnitZ() - b.z() * b);
        }
    }
};

// Sampson residual r of the rays (u1, u2) and its gradient J; false where it is undefined (g = 0).
bool sampsonRow(const PoseLinearisation& L, const ResidualSpec& spec, const Eigen::Vector3d& u1,
                const Eigen::Vector3d& u2, double& r, Vector5& J)
{
    const Eigen::Vector3d Au2 = L.A * u2, Atu1 = L.A.transpose() * u1;
    const double w = u1.dot(Au2);
    const double i1 = 1.0 / (spec.sx1 * spec.sx1), i2 = 1.0 / (spec.sy1 * spec.sy1),
                 i3 = 1.0 / (spec.sx2 * spec.sx2), i4 = 1.0 / (spec.sy2 * spec.sy2);
    const double g = Au2.x() * Au2.x() * i1 + Au2.y() * Au2.y() * i2 + Atu1.x() * Atu1.x() * i3 +
                     Atu1.y() * Atu1.y() * i4;
    if (!(g > 0.0))
        return false;
    const double ig = 1.0 / std::sqrt(g);
    r = w * ig;
    for (int p = 0; p < 5; ++p)
    {
        const Eigen::Vector3d dAu2 = L.dA[p] * u2, dAtu1 = L.dA[p].transpose() * u1;
        const double dw = u1.dot(dAu2);
        const double dg = 2.0 * (Au2.x() * dAu2.x() * i1 + Au2.y() * dAu2.y() * i2 +
                                 Atu1.x() * dAtu1.x() * i3 + Atu1.y() * dAtu1.y() * i4);
        J[p] = dw * ig - 0.5 * r * dg / g;
    }
    return true;
}

// Y-parallax r of eq. 10 of the rays (u1, u2) and its gradient J; false where Z1 Z2 = 0.
bool yParallaxRow(const PoseLinearisation& L, const ResidualSpec& spec, const Eigen::Vector3d& u1,
                  const Eigen::Vector3d& u2, double& r, Vector5& J)
{
    const double w = u1.dot(L.A * u2);
    const Eigen::Vector3d v = L.pose.Q * u2;
    const double z1 = L.mz.dot(u1), z2 = L.mz.dot(v);
    const double d = z1 * z2;
    if (!(std::abs(d) > 0.0))
        return false;
    r = spec.c * w / d;
    for (int p = 0; p < 5; ++p)
    {
        const double dw = u1.dot(L.dA[p] * u2);
        double dz1 = 0.0, dz2;
        if (p < 3)  // dv = Q (e_p x u2)
            dz2 = L.mz.dot(L.pose.Q * Eigen::Vector3d::Unit(p).cross(u2));
        else
        {
            dz1 = L.dmz[p - 3].dot(u1);
            dz2 = L.dmz[p - 3].dot(v);
        }
        J[p] = spec.c * dw / d - r * (dz1 / z1 + dz2 / z2);
    }
    return true;
}

// The normal equations of the residuals over the selected points at a pose, and their cost (the
// points where a residual is undefined left out).
double normalEquations(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx,
                       int count, const ResidualSpec& spec, const RelativePose& pose,
                       Eigen::Matrix<double, 5, 5>& JtJ, Vector5& Jtr)
{
    const PoseLinearisation L(pose, spec.kind);
    JtJ.setZero();
    Jtr.setZero();
    double cost = 0.0;
    Vector5 J;
    for (int k = 0; k < count; ++k)
    {
        const int i = at(idx, k);
        const Eigen::Vector3d u1 = ray(x1[i]), u2 = ray(x2[i]);
        double r;
        const bool defined = spec.kind == Residual::Sampson ? sampsonRow(L, spec, u1, u2, r, J)
                                                            : yParallaxRow(L, spec, u1, u2, r, J);
        if (!defined)
            continue;
        cost += r * r;
        JtJ.noalias() += J * J.transpose();
        Jtr.noalias() += J * r;
    }
    return cost;
}

RelativePose applyStep(const RelativePose& pose, const Vector5& step)
{
    Eigen::Vector3d t1, t2;
    tangentBasis(pose.b, t1, t2);
    RelativePose next;
    next.Q = pose.Q * rotationFromVector(step.head<3>());
    next.b = (pose.b + step[3] * t1 + step[4] * t2).normalized();
    return next;
}

// The residuals of the selected points as a problem of levenbergMarquardt() in the five parameters
// (w, beta) of a pose (PoseLinearisation).
struct RelativeOrientationProblem
{
    using Parameters = RelativePose;
    const Eigen::Vector2d* x1;
    const Eigen::Vector2d* x2;
    const int* idx;
    int count;
    const ResidualSpec& spec;

    double cost(const RelativePose& pose) const
    {
        return residualCost(x1, x2, idx, count, pose, spec);
    }
    double normalEquations(const RelativePose& pose, Eigen::Matrix<double, 5, 5>& JtJ,
                           Vector5& Jtr) const
    {
        return core::normalEquations(x1, x2, idx, count, spec, pose, JtJ, Jtr);
    }
    RelativePose retract(const RelativePose& pose, const Vector5& step) const
    {
        return applyStep(pose, step);
    }
};

}  // namespace

double refineRelativeOrientation(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2,
                                 const int* idx, int count, const ResidualSpec& spec,
                                 int maxIterations, RelativePose& pose, int* iterations)
{
    const RelativeOrientationProblem problem{x1, x2, idx, count, spec};
    if (count < 5)
    {
        Eigen::Matrix<double, 5, 5> JtJ;
        Vector5 Jtr;
        if (iterations)
            *iterations = 0;
        return problem.normalEquations(pose, JtJ, Jtr);
    }
    LevenbergMarquardtOptions options;
    options.maxIterations = maxIterations;
    options.initialDamping = 1e-4;
    options.minDamping = 1e-9;
    options.maxDamping = 1e8;
    options.relativeDecrease = 1e-14;
    options.decreaseOfOldCost = true;
    options.relativeRidge = 1e-15;
    options.stepTolerance = 1e-15;
    // A rejected step below 1e-12 (radians, unit base) is rounding at the minimum: the larger
    // damping that follows would only shorten it, and the pose stays as it is.
    options.stalledStep = 1e-12;
    options.finiteStartOnly = true;
    const LeastSquaresReport report = levenbergMarquardt<5>(problem, pose, options);
    if (iterations)
        *iterations = report.iterations;
    return report.cost;
}

}  // namespace core
}  // namespace resection
}  // namespace cv
