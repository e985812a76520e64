// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The least-squares drivers of src/least_squares.hpp on a small curve fit: both reach the exact
// parameters of consistent data, never raise the cost, and the monitor stops Levenberg-Marquardt;
// the options that the relative orientation needs act as documented.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cmath>

#include "least_squares.hpp"

namespace {

using cv::resection::core::LsqMatrix;
using cv::resection::core::LsqVector;

// y_i = a exp(b x_i) at x_i = 0, 0.25, ..., 2, data from (a, b) = (2, -0.7).
struct ExponentialFit : cv::resection::core::VectorProblem<2>
{
    double x[9], y[9];

    ExponentialFit()
    {
        for (int i = 0; i < 9; ++i)
        {
            x[i] = 0.25 * i;
            y[i] = 2.0 * std::exp(-0.7 * x[i]);
        }
    }

    double cost(const Eigen::Vector2d& p) const
    {
        double sum = 0.0;
        for (int i = 0; i < 9; ++i)
        {
            const double r = p[0] * std::exp(p[1] * x[i]) - y[i];
            sum += r * r;
        }
        return sum;
    }

    double normalEquations(const Eigen::Vector2d& p, LsqMatrix<2>& JtJ, LsqVector<2>& Jtr) const
    {
        JtJ.setZero();
        Jtr.setZero();
        for (int i = 0; i < 9; ++i)
        {
            const double e = std::exp(p[1] * x[i]);
            const Eigen::Vector2d J(e, p[0] * x[i] * e);
            JtJ += J * J.transpose();
            Jtr += J * (p[0] * e - y[i]);
        }
        return cost(p);
    }
};

// Levenberg-Marquardt on the fit from p, at most 100 iterations.
template <class Monitor = cv::resection::core::NoMonitor>
cv::resection::core::LeastSquaresReport fitByLevenbergMarquardt(Eigen::Vector2d& p,
                                                                Monitor proceed = Monitor())
{
    cv::resection::core::LevenbergMarquardtOptions options;
    options.maxIterations = 100;
    return cv::resection::core::levenbergMarquardt<2>(ExponentialFit(), p, options, proceed);
}

}  // namespace

TEST(LeastSquaresDrivers, LevenbergMarquardtReachesTheExactFit)
{
    Eigen::Vector2d p(1.0, 0.0);
    const cv::resection::core::LeastSquaresReport report = fitByLevenbergMarquardt(p);
    EXPECT_NEAR(p[0], 2.0, 1e-8);
    EXPECT_NEAR(p[1], -0.7, 1e-8);
    EXPECT_LT(report.cost, 1e-16 * report.initialCost);
    EXPECT_GT(report.acceptedSteps, 0);
    EXPECT_LE(report.iterations, 100);
}

TEST(LeastSquaresDrivers, GaussNewtonReachesTheExactFit)
{
    const ExponentialFit fit;
    Eigen::Vector2d p(1.8, -0.5);
    const cv::resection::core::LeastSquaresReport report =
        cv::resection::core::gaussNewton<2>(fit, p, cv::resection::core::GaussNewtonOptions());
    EXPECT_NEAR(p[0], 2.0, 1e-8);
    EXPECT_NEAR(p[1], -0.7, 1e-8);
    EXPECT_LT(report.cost, 1e-16 * report.initialCost);
}

TEST(LeastSquaresDrivers, MonitorStopsAndTheStartIsKeptWithoutDescent)
{
    Eigen::Vector2d p(1.0, 0.0);
    const cv::resection::core::LeastSquaresReport stopped =
        fitByLevenbergMarquardt(p, [](int it, const Eigen::Vector2d&) { return it < 2; });
    EXPECT_LE(stopped.iterations, 2);
    EXPECT_LE(stopped.cost, stopped.initialCost);
    EXPECT_NEAR(stopped.cost, ExponentialFit().cost(p), 1e-15);
    // At the exact fit the cost is zero: nothing to do, the parameters stay.
    Eigen::Vector2d exact(2.0, -0.7);
    const cv::resection::core::LeastSquaresReport none = fitByLevenbergMarquardt(exact);
    EXPECT_EQ(none.acceptedSteps, 0);
    EXPECT_EQ(exact, Eigen::Vector2d(2.0, -0.7));
}

namespace {

// A synthetic problem of one parameter: cost 1 + x / 20, normal equations JtJ = 1, Jtr = 1 (each
// step moves x by -1 / (1 + lambda + ridge)), infinite cost right of 10.
struct LinearCost : cv::resection::core::VectorProblem<1>
{
    double cost(const LsqVector<1>& x) const { return x[0] > 10.0 ? HUGE_VAL : 1.0 + x[0] / 20.0; }
    double normalEquations(const LsqVector<1>& x, LsqMatrix<1>& JtJ, LsqVector<1>& Jtr) const
    {
        JtJ(0, 0) = 1.0;
        Jtr[0] = 1.0;
        return cost(x);
    }
};

// Undamped steps of length 1, at most three.
cv::resection::core::LevenbergMarquardtOptions linearCostOptions()
{
    cv::resection::core::LevenbergMarquardtOptions options;
    options.maxIterations = 3;
    options.initialDamping = 0.0;
    options.minDamping = 0.0;
    return options;
}

cv::resection::core::LeastSquaresReport minimiseLinearCost(
    LsqVector<1>& x, const cv::resection::core::LevenbergMarquardtOptions& options)
{
    return cv::resection::core::levenbergMarquardt<1>(LinearCost(), x, options);
}

}  // namespace

TEST(LeastSquaresDrivers, DecreaseOfTheNewOrTheOldCost)
{
    // Each step lowers the cost by 0.05: from 1 to 0.95 first, 0.05 of the old cost and 0.0526 of
    // the new one.
    cv::resection::core::LevenbergMarquardtOptions options = linearCostOptions();
    options.relativeDecrease = 0.051;
    LsqVector<1> x = LsqVector<1>::Zero();
    EXPECT_EQ(minimiseLinearCost(x, options).acceptedSteps, 3);
    EXPECT_EQ(x[0], -3.0);
    options.relativeDecrease = 0.053;
    x.setZero();
    EXPECT_EQ(minimiseLinearCost(x, options).acceptedSteps, 1);
    options.relativeDecrease = 0.051;
    options.decreaseOfOldCost = true;
    x.setZero();
    const cv::resection::core::LeastSquaresReport ofOld = minimiseLinearCost(x, options);
    EXPECT_EQ(ofOld.acceptedSteps, 1);
    EXPECT_EQ(ofOld.iterations, 1);
    EXPECT_EQ(x[0], -1.0);
    options.relativeDecrease = 0.049;
    x.setZero();
    EXPECT_EQ(minimiseLinearCost(x, options).acceptedSteps, 3);
}

TEST(LeastSquaresDrivers, AbsoluteRidgeAfterTheDamping)
{
    cv::resection::core::LevenbergMarquardtOptions options = linearCostOptions();
    options.maxIterations = 1;
    options.initialDamping = 1.0;
    options.absoluteRidge = 2.0;
    LsqVector<1> x = LsqVector<1>::Zero();
    minimiseLinearCost(x, options);
    EXPECT_EQ(x[0], -0.25);  // -1 / (1 (1 + 1) + 2), not -1 / ((1 + 2) (1 + 1))
}

TEST(LeastSquaresDrivers, FiniteStartOnly)
{
    cv::resection::core::LevenbergMarquardtOptions options = linearCostOptions();
    LsqVector<1> x = LsqVector<1>::Constant(10.5);
    EXPECT_EQ(minimiseLinearCost(x, options).acceptedSteps, 3);  // any finite cost is lower
    EXPECT_EQ(x[0], 7.5);
    options.finiteStartOnly = true;
    x.setConstant(10.5);
    const cv::resection::core::LeastSquaresReport kept = minimiseLinearCost(x, options);
    EXPECT_EQ(kept.iterations, 0);
    EXPECT_EQ(kept.cost, HUGE_VAL);
    EXPECT_EQ(x[0], 10.5);
}
