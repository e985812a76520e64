// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The approximate path of the Zeng-Wang P3P kernel (solveP3PZengWangApproximate()): the near-roots
// of eq. 21, least squares on eqs. 12-14 and a Kabsch pose of the distances found.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "least_squares.hpp"
#include "p3p_core.hpp"
#include "p3p_stages.hpp"
#include "quartic.hpp"

namespace cv {
namespace resection {
namespace core {
namespace zengwang {

namespace {

// Starting distances of a near-root n: R1 and R3 by eqs. 28-29, R2 by eq. 30 (its discriminant
// clamped at zero: the near-root satisfies eqs. 12-14 only approximately), the candidate that
// fits eq. 13 better. False when eq. 28 has no real R1.
bool startingDistances(const CosineLaw& law, double n, double* r)
{
    const double den = n * n - law.F1 * n + 1.0;
    if (!(den > 0.0))
        return false;
    r[0] = std::sqrt(law.L2s / den);  // eq. 28
    r[2] = n * r[0];                  // eq. 29
    const double b = law.D1 * r[0], disc = std::max(0.0, b * b - 4.0 * (r[0] * r[0] - law.L3s));
    const double t[2] = {0.5 * (b + std::sqrt(disc)), 0.5 * (b - std::sqrt(disc))};  // eq. 30
    double fit[2];
    for (int i = 0; i < 2; ++i)
        fit[i] = std::abs(t[i] * (t[i] - law.E1 * r[2]) + r[2] * r[2] - law.L1s);  // eq. 13
    r[1] = fit[0] <= fit[1] ? t[0] : t[1];
    return r[1] > 0.0;
}

// Lower estimate of the ray misfit of distances r: a change d of the angle between rays i and j
// changes eq. 12 (13, 14) by about 2 sin(theta) R_i R_j d, so |f| / (2 R_i R_j) bounds the angle
// error of the pair from below, up to the factor sin(theta) <= 1 and a factor 2 over one ray.
double misfitEstimate(const double* r, const double* f)
{
    return 0.5 * largest(std::abs(f[0]) / (r[0] * r[1]), std::abs(f[1]) / (r[1] * r[2]),
                         std::abs(f[2]) / (r[2] * r[0]));
}

// Eqs. 12-14 as a least-squares problem of levenbergMarquardt() in the distances (R1, R2, R3).
struct CosineLawProblem : VectorProblem<3>
{
    const CosineLaw& law;

    explicit CosineLawProblem(const CosineLaw& l) : law(l) {}

    double cost(const Eigen::Vector3d& r) const
    {
        double f[3];
        law.residuals(r.data(), f);
        return f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
    }

    double normalEquations(const Eigen::Vector3d& r, Eigen::Matrix3d& JtJ,
                           Eigen::Vector3d& Jtr) const
    {
        double f[3], j[6];
        law.residuals(r.data(), f);
        law.jacobian(r.data(), j);
        Eigen::Matrix3d J;
        J << j[0], j[1], 0, 0, j[2], j[3], j[4], 0, j[5];
        const Eigen::Vector3d fv(f[0], f[1], f[2]);
        JtJ.noalias() = J.transpose() * J;
        Jtr.noalias() = J.transpose() * fv;
        return fv.squaredNorm();
    }

    // misfitEstimate() of the residuals at r.
    double misfit(const Eigen::Vector3d& r) const
    {
        double f[3];
        law.residuals(r.data(), f);
        return misfitEstimate(r.data(), f);
    }
};

// Least squares on eqs. 12-14 by Levenberg-Marquardt (the minimum has a nonzero residual and a
// singular Jacobian, where plain Newton diverges): stops when a step gains less than 1e-10 of the
// cost, or gives up after 4 steps whose misfit estimate still exceeds 4 maxRayError (most
// complex pairs lie far from the real axis). Returns false then, or if a distance turns
// non-positive.
bool leastSquaresDistances(const CosineLaw& law, double maxRayError, double* r)
{
    const CosineLawProblem problem(law);
    LevenbergMarquardtOptions options;
    options.maxIterations = 100;
    Eigen::Vector3d x(r[0], r[1], r[2]);
    levenbergMarquardt<3>(problem, x, options, [&](int it, const Eigen::Vector3d& at) {
        return it < 4 || problem.misfit(at) <= 4.0 * maxRayError;
    });
    std::copy(x.data(), x.data() + 3, r);
    return r[0] > 0.0 && r[1] > 0.0 && r[2] > 0.0 && problem.misfit(x) <= 4.0 * maxRayError;
}

// Pose of inconsistent distances (Kabsch): the rotation and station that bring the control points
// P_k closest, in least squares, to the camera-frame points r_k u_k; its rayError is the largest
// angle between u_k and R (P_k - S). False when a point lies behind the camera.
bool procrustesPose(const Eigen::Matrix3d& P, const Eigen::Matrix3d& u, const double* r,
                    P3PSolution& sol)
{
    Eigen::Matrix3d Y;
    for (int k = 0; k < 3; ++k)
        Y.col(k) = r[k] * u.col(k);
    const Eigen::Vector3d pc = P.rowwise().mean(), yc = Y.rowwise().mean();
    const Eigen::Matrix3d H = (P.colwise() - pc) * (Y.colwise() - yc).transpose();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
    sol.R = svd.matrixV() * D * svd.matrixU().transpose();
    sol.station = pc - sol.R.transpose() * yc;
    sol.rayError = 0.0;
    for (int k = 0; k < 3; ++k)
    {
        const Eigen::Vector3d v = sol.R * (P.col(k) - sol.station);
        if (!(v.dot(u.col(k)) > 0.0))
            return false;
        sol.rayError =
            std::max(sol.rayError, std::atan2(v.cross(u.col(k)).norm(), v.dot(u.col(k))));
    }
    return std::isfinite(sol.rayError);
}

// Tries the approximate solution of the distances r: its Kabsch pose, kept when every point lies
// in front, its rayError is at most maxRayError and it is no copy of a solution from first on (of
// two approximate copies the better fit stays; an exact one always wins).
void appendApproximate(const Problem& p, const double* r, double maxRayError, size_t first,
                       std::vector<P3PSolution>& solutions)
{
    P3PSolution sol = makeSolution(p, r);
    sol.approximate = true;
    // Two starts near one double root reach the same least-squares minimum only up to the slow
    // convergence there (J singular): closer than 1e-3 of the scene size, they are one solution.
    const double copy = 1e-3 * std::sqrt(p.scale);
    size_t same = solutions.size();
    for (size_t i = first; i < solutions.size() && same == solutions.size(); ++i)
        if ((solutions[i].distances - sol.distances).cwiseAbs().maxCoeff() <= copy)
            same = i;
    if (same != solutions.size() && !solutions[same].approximate)
        return;
    if (!procrustesPose(p.in.P, p.in.u, r, sol) || !(sol.rayError <= maxRayError))
        return;
    if (same == solutions.size())
        solutions.push_back(sol);
    else if (sol.rayError < solutions[same].rayError)
        solutions[same] = sol;
}

// Approximate solutions of the near-roots (solveP3PZengWangApproximate()), appended after the
// exact ones, which start at solutions[first].
void appendApproximateSolutions(const Problem& p, double maxRayError, size_t first,
                                std::vector<P3PSolution>& solutions)
{
    double nearRoots[4];
    const int nnear = positiveQuarticNearRoots(p.N, nearRoots);
    for (int k = 0; k < nnear; ++k)
    {
        // Two candidates per near-root: the least-squares minimum of eqs. 12-14 and the starting
        // distances themselves (eqs. 28-30 at the near-root). The minimum is the better fit of the
        // equations, but it lies on the side of the nearest real root that the noise pushed it
        // to, or is that root (then a copy of an exact solution, not kept); the start is a guess
        // between the pair's two merged solutions and is often closer to the noise-free pose.
        // General, 1 px, 10^5 instances: 96.614 % found with the minimum only, 96.767 % with both.
        double start[3];
        if (!startingDistances(p.law, nearRoots[k], start))
            continue;
        double r[3] = {start[0], start[1], start[2]};
        if (leastSquaresDistances(p.law, maxRayError, r))
            appendApproximate(p, r, maxRayError, first, solutions);
        appendApproximate(p, start, maxRayError, first, solutions);
    }
    // At most four solutions: drop the approximate ones with the largest rayError first.
    while (solutions.size() - first > 4)
    {
        size_t worst = solutions.size();
        for (size_t i = first; i < solutions.size(); ++i)
            if (solutions[i].approximate &&
                (worst == solutions.size() || solutions[i].rayError > solutions[worst].rayError))
                worst = i;
        if (worst == solutions.size())
            break;
        solutions.erase(solutions.begin() + static_cast<std::ptrdiff_t>(worst));
    }
}

}  // namespace
}  // namespace zengwang

int solveP3PZengWangApproximate(const Eigen::Matrix3d& objectPoints,
                                const Eigen::Matrix3d& bearings, double maxRayError,
                                std::vector<P3PSolution>& solutions)
{
    zengwang::Problem p;
    if (!zengwang::setUp(objectPoints, bearings, p))
        return 0;
    const size_t first = solutions.size();
    zengwang::appendExactSolutions(p, solutions);
    zengwang::appendApproximateSolutions(p, maxRayError, first, solutions);
    return static_cast<int>(solutions.size() - first);
}

}  // namespace core
}  // namespace resection
}  // namespace cv
