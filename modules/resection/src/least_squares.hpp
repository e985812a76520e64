// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The one small nonlinear least-squares driver of the solvers' polishing steps: Levenberg-Marquardt
// (Marquardt's diagonal damping) and Gauss-Newton with step halving, header-only, fixed-size.
#ifndef OPENCV_RESECTION_LEAST_SQUARES_HPP
#define OPENCV_RESECTION_LEAST_SQUARES_HPP

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace cv {
namespace resection {
namespace core {

/* A least-squares problem of N parameters is a class with
 *     using Parameters = ...;  // an Eigen::Matrix<double, N, 1>, or a point of a manifold
 *     double cost(const Parameters& x) const;   // sum of squared (or robustified) residuals,
 *                                               // HUGE_VAL where x is outside the domain
 *     double normalEquations(const Parameters& x, Eigen::Matrix<double, N, N>& JtJ,
 *                            Eigen::Matrix<double, N, 1>& Jtr) const;  // returns cost(x)
 *     Parameters retract(const Parameters& x, const Eigen::Matrix<double, N, 1>& step) const;
 * (VectorProblem<N> supplies retract = x + step.) The drivers evaluate these on fixed-size Eigen
 * types only: nothing is allocated in their loops. */

template <int N>
using LsqVector = Eigen::Matrix<double, N, 1>;
template <int N>
using LsqMatrix = Eigen::Matrix<double, N, N>;

//! Base of a problem whose parameters are a plain N-vector: the step is added.
template <int N>
struct VectorProblem
{
    using Parameters = LsqVector<N>;
    Parameters retract(const Parameters& x, const LsqVector<N>& step) const { return x + step; }
};

/** Levenberg-Marquardt. Each iteration solves (JtJ + lambda diag(JtJ) + ridge I) d = -Jtr by LDLT,
 *  ridge = relativeRidge * max diag(JtJ); a step that lowers the cost is taken and lambda falls
 *  tenfold (not below minDamping), else lambda rises tenfold. It stops
 *  - at a cost of at most minCost (0: an exact fit), after maxIterations steps (taken or not), or
 *    when the solve fails;
 *  - converged: a taken step lowers the cost by at most relativeDecrease of the new cost (of the
 *    old cost with decreaseOfOldCost), or is shorter than stepTolerance (Euclidean norm of d);
 *  - given up: lambda exceeds maxDamping, or a rejected step is shorter than stalledStep;
 *  - at once, with finiteStartOnly, when the cost of the start is not finite (a NaN cost never
 *    iterates; without it an infinite one takes any step of finite cost).
 *  The ridge compares the diagonal entries of all parameters: it is scale-free only when they share
 *  one unit (not for rotation and translation in object units; pose refinement uses none).
 *  absoluteRidge, added to every diagonal entry after the damping and the relative ridge, is a
 *  fixed floor in the unit of JtJ instead. */
struct LevenbergMarquardtOptions
{
    int maxIterations = 10;
    double initialDamping = 1e-3;
    double minDamping = 1e-12;
    double maxDamping = 1e12;
    double relativeDecrease = 1e-10;
    double relativeRidge = 0.0;
    double absoluteRidge = 0.0;
    double stepTolerance = 0.0;  //!< 0: no test on the length of a taken step
    double stalledStep = 0.0;    //!< 0: no test on the length of a rejected step
    double minCost = 0.0;
    bool decreaseOfOldCost = false;  //!< relativeDecrease of the cost before the step
    bool finiteStartOnly = false;    //!< no iteration from a start of infinite cost
};

//! What a driver did: the final cost, the iterations run and the steps taken.
struct LeastSquaresReport
{
    double initialCost = 0.0;
    double cost = 0.0;
    int iterations = 0;
    int acceptedSteps = 0;
};

//! The monitor of a driver that never stops it early.
struct NoMonitor
{
    template <class Parameters>
    bool operator()(int, const Parameters&) const
    {
        return true;
    }
};

/** Minimises problem.cost over x from x (updated in place; it only ever takes cost-lowering steps).
 *  `proceed(iteration, x)` is asked before every iteration and stops the driver when false (e.g. a
 *  start that is visibly not converging to an acceptable minimum). */
template <int N, class Problem, class Monitor = NoMonitor>
LeastSquaresReport levenbergMarquardt(const Problem& problem, typename Problem::Parameters& x,
                                      const LevenbergMarquardtOptions& options,
                                      Monitor proceed = Monitor())
{
    LsqMatrix<N> JtJ;
    LsqVector<N> Jtr;
    LeastSquaresReport report;
    double cost = problem.normalEquations(x, JtJ, Jtr);
    report.initialCost = cost;
    double lambda = options.initialDamping;
    int it = 0;
    const bool start = !options.finiteStartOnly || std::isfinite(cost);
    for (; start && it < options.maxIterations && cost > options.minCost; ++it)
    {
        if (!proceed(it, x))
            break;
        LsqMatrix<N> A = JtJ;
        A.diagonal() *= 1.0 + lambda;
        if (options.relativeRidge > 0.0)
            A.diagonal().array() += options.relativeRidge * (JtJ.diagonal().maxCoeff() + 1e-300);
        if (options.absoluteRidge > 0.0)
            A.diagonal().array() += options.absoluteRidge;
        const LsqVector<N> step = A.ldlt().solve(-Jtr);
        if (!step.allFinite())
            break;
        const double length = step.norm();
        const typename Problem::Parameters next = problem.retract(x, step);
        const double nextCost = problem.cost(next);
        if (!(nextCost < cost))
        {
            lambda *= 10.0;
            if (lambda > options.maxDamping || length < options.stalledStep)
                break;
            continue;
        }
        const double reference = options.decreaseOfOldCost ? cost : nextCost;
        const bool converged = cost - nextCost <= options.relativeDecrease * reference ||
                               length < options.stepTolerance;
        x = next;
        cost = nextCost;
        ++report.acceptedSteps;
        lambda = std::max(options.minDamping, 0.1 * lambda);
        if (converged)
        {
            ++it;
            break;
        }
        cost = problem.normalEquations(x, JtJ, Jtr);
    }
    report.cost = cost;
    report.iterations = it;
    return report;
}

/** Gauss-Newton with step halving, for problems whose minimum the undamped step reaches fast. Each
 *  iteration solves JtJ d = -Jtr (Cholesky; it stops when JtJ is not positive definite) and tries
 *  x + d, x + d / 2, ... (at most maxHalvings trials) until the cost falls; it stops when none
 *  does, after maxIterations, at zero cost, or converged: the step moved no coordinate by more than
 *  relativeStep of the largest |x_k|, or lowered the cost by at most relativeDecrease of the new
 *  cost (Gauss-Newton on a nonzero residual converges linearly; the rest is rounding). */
struct GaussNewtonOptions
{
    int maxIterations = 20;
    int maxHalvings = 8;
    double relativeStep = 1e-12;
    double relativeDecrease = 1e-10;
};

template <int N, class Problem>
LeastSquaresReport gaussNewton(const Problem& problem, LsqVector<N>& x,
                               const GaussNewtonOptions& options)
{
    LsqMatrix<N> JtJ;
    LsqVector<N> Jtr;
    LeastSquaresReport report;
    double cost = problem.cost(x);
    report.initialCost = cost;
    int it = 0;
    for (; it < options.maxIterations && cost > 0.0; ++it)
    {
        problem.normalEquations(x, JtJ, Jtr);
        const Eigen::LLT<LsqMatrix<N>> llt(JtJ);
        if (llt.info() != Eigen::Success)
            break;
        const LsqVector<N> step = llt.solve(-Jtr);
        if (!step.allFinite())
            break;
        LsqVector<N> trial;
        double next = HUGE_VAL, fraction = 1.0;
        for (int halving = 0; halving < options.maxHalvings; ++halving, fraction *= 0.5)
        {
            trial = x + fraction * step;
            next = problem.cost(trial);
            if (next < cost)
                break;
        }
        if (!(next < cost))
            break;
        const double moved = (trial - x).cwiseAbs().maxCoeff();
        const double decrease = cost - next;
        x = trial;
        cost = next;
        ++report.acceptedSteps;
        if (moved <= options.relativeStep * x.cwiseAbs().maxCoeff() ||
            decrease <= options.relativeDecrease * next)
        {
            ++it;
            break;
        }
    }
    report.cost = cost;
    report.iterations = it;
    return report;
}

}  // namespace core
}  // namespace resection
}  // namespace cv

#endif
