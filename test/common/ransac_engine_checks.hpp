// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Shared helpers of test_ransac_engine*.cpp: a toy estimator for the generic RANSAC engine
// (src/ransac_engine.hpp) and timed calls of both front ends (solvePnPRansac,
// findRelativeOrientation).
#ifndef RESECTION_TEST_RANSAC_ENGINE_CHECKS_HPP
#define RESECTION_TEST_RANSAC_ENGINE_CHECKS_HPP

#include <opencv2/resection/pnp_ransac.hpp>
#include <opencv2/resection/relative_orientation.hpp>

#include <algorithm>
#include <chrono>
#include <vector>

#include "ransac_engine.hpp"

namespace enginetest {

namespace core = cv::resection::core;

// A toy estimator: point i has the value x_i = 0 for an inlier and x_i = i + 1 for an outlier; the
// model of a sample is its largest value, so a sample gives the true model (0) exactly when it
// holds inliers only. It records the first iteration that drew an outlier-free sample.
struct ToyEstimator
{
    struct Model
    {
        double value = 0.0;
    };
    static constexpr int kMaxModels = 1;

    std::vector<double> x;
    int s = 8;
    mutable int calls = 0;
    mutable int firstClean = -1;

    int sampleSize() const { return s; }
    int pointCount() const { return static_cast<int>(x.size()); }
    bool allDegenerate = false;
    bool degenerate(const int*) const { return allDegenerate; }
    int solveMinimal(const int* sample, Model* out) const
    {
        ++calls;
        double m = 0.0;
        for (int k = 0; k < s; ++k)
            m = std::max(m, x[sample[k]]);
        if (m == 0.0 && firstClean < 0)
            firstClean = calls;
        out[0].value = m;
        return 1;
    }
    bool acceptModel(const Model&, const int*, double) const { return true; }
    double squaredResidual(const Model& m, int i) const
    {
        return (x[i] - m.value) * (x[i] - m.value);
    }
    bool refine(const std::vector<int>&, Model&) const { return false; }
    // No chance bound unless a test sets one: any support of s counts (or `support`, or the
    // chance bound of core::chanceSupport for a point caught with probability `chance`).
    int support = 0;
    double chance = 0.0;
    int minimumSupport(double, double models) const
    {
        if (chance > 0.0)
            return core::chanceSupport(pointCount(), s, chance, models, s);
        return std::max(s, support);
    }
};

namespace rs = cv::resection;

using Clock = std::chrono::steady_clock;

inline double secondsSince(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct PnPCall
{
    bool ok = false;
    cv::Mat rvec, tvec, inliers;
    rs::RansacReport report;
    double seconds = 0.0;
};

inline PnPCall callPnP(const std::vector<cv::Point3d>& X, const std::vector<cv::Point2d>& x,
                       const cv::Matx33d& K, const rs::RansacParams& p)
{
    PnPCall c;
    const auto t0 = Clock::now();
    c.ok = rs::solvePnPRansac(X, x, K, cv::noArray(), c.rvec, c.tvec, c.inliers, p, c.report);
    c.seconds = secondsSince(t0);
    return c;
}

struct RelativeCall
{
    bool ok = false;
    cv::Mat R, t, inliers;
    rs::RelativeOrientation orientation;
    rs::RansacReport report;
    double seconds = 0.0;
};

inline RelativeCall callRelative(const std::vector<cv::Point2d>& a,
                                 const std::vector<cv::Point2d>& b, const cv::Matx33d& K,
                                 const rs::RansacParams& p)
{
    RelativeCall c;
    const auto t0 = Clock::now();
    c.ok = rs::findRelativeOrientation(a, b, K, cv::noArray(), K, cv::noArray(), c.R, c.t,
                                       c.orientation, c.inliers, p, rs::RelativeOrientationParams(),
                                       c.report);
    c.seconds = secondsSince(t0);
    return c;
}

}  // namespace enginetest

#endif
