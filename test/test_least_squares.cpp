// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The least-squares drivers of src/least_squares.hpp on a small curve fit: both reach the exact
// parameters of consistent data, never raise the cost, and the monitor stops Levenberg-Marquardt.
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
