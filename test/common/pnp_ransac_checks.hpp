// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Shared helpers of test_pnp_ransac*.cpp: the settings and scenes of the sweep, one timed run of
// cv::resection::solvePnPRansac, the checks of its contract and the bit-for-bit comparison of runs.
// It includes Eigen: under AddressSanitizer define EIGEN_MALLOC_ALREADY_ALIGNED before it, as the
// test files do (see test_p3p_random.cpp).
#ifndef RESECTION_TEST_PNP_RANSAC_CHECKS_HPP
#define RESECTION_TEST_PNP_RANSAC_CHECKS_HPP

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <opencv2/core.hpp>
#include <opencv2/resection/pnp_ransac.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "bitwise_equal.hpp"
#include "pnp_scenes.hpp"

namespace pnptest {

using namespace resection_test;

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

inline constexpr double kThreshold = 1.0;  // px
inline constexpr double kConfidence = 0.999;
inline constexpr int kMaxIterations = 100000;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
// Slack on "under the threshold": the module measures the residual in normalised coordinates times
// (fx, fy), contractViolations in pixels through K; the two differ by rounding only.
inline constexpr double kRoundingPx = 1e-9;
inline constexpr std::uint64_t kSeedBase = 20240611u;

inline SceneSpec sweepSpec(double ratio, int seedIndex)
{
    SceneSpec s;
    s.seed = kSeedBase + static_cast<std::uint64_t>(seedIndex);
    s.points = 3000;
    s.inlierRatio = ratio;
    s.noise = 0.15;
    return s;
}

inline cv::resection::RansacParams sweepParams(std::int64_t seed = 0)
{
    cv::resection::RansacParams p;
    p.threshold = kThreshold;
    p.confidence = kConfidence;
    p.maxIterations = kMaxIterations;
    p.seed = seed;
    return p;
}

inline std::vector<int> indicesFrom(const cv::Mat& m)
{
    std::vector<int> v;
    if (m.empty())
        return v;
    cv::Mat c;
    m.reshape(1, static_cast<int>(m.total())).convertTo(c, CV_32S);
    v.assign(c.ptr<int>(), c.ptr<int>() + c.total());
    return v;
}

inline double median(std::vector<double> v)
{
    if (v.empty())
        return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    const size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// ---- one run of a solver ----------------------------------------------------------------------

struct SolverRun
{
    bool ok = false;
    bool threw = false;
    std::string what;
    Eigen::Vector3d rvec = Eigen::Vector3d::Zero(), tvec = Eigen::Vector3d::Zero();
    std::vector<int> inliers;
    double rotationError = kInf;  // +inf without a pose
    double ms = 0.0;
    cv::resection::RansacReport report;  // ours only
};

using Clock = std::chrono::steady_clock;

inline double msSince(Clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

inline void finish(const PnPScene& sc, SolverRun& r)
{
    if (r.ok)
        r.rotationError = rotationErrorOf(sc, r.rvec);
}

// Runs solve(rvec, tvec, inliers) -> ok under the clock, catching cv::Exception, and fills a
// SolverRun (pose and inliers only when ok).
template <class Solve>
inline SolverRun timedRun(const PnPScene& sc, Solve solve)
{
    SolverRun r;
    const auto t0 = Clock::now();
    try
    {
        cv::Mat rvec, tvec;
        r.ok = solve(rvec, tvec, r.inliers);
        if (r.ok)
        {
            r.rvec = eigenVector3(rvec);
            r.tvec = eigenVector3(tvec);
        }
    }
    catch (const cv::Exception& e)
    {
        r.threw = true;
        r.what = e.what();
    }
    r.ms = msSince(t0);
    finish(sc, r);
    return r;
}

inline SolverRun runOurs(const PnPScene& sc, const cv::resection::RansacParams& params)
{
    cv::resection::RansacReport report;
    SolverRun r = timedRun(sc, [&](cv::Mat& rvec, cv::Mat& tvec, std::vector<int>& inliers) {
        return cv::resection::solvePnPRansac(sc.objectPoints, sc.imagePoints, sc.K, cv::noArray(),
                                             rvec, tvec, inliers, params, report);
    });
    r.report = report;
    return r;
}

// ---- checks of one of our runs -------------------------------------------------------------------

//! Residuals of every point under the returned pose (pixels, computed here).
inline std::vector<double> residuals(const PnPScene& sc, const SolverRun& r)
{
    const Eigen::Matrix3d R = rotationFromRvec(r.rvec);
    std::vector<double> e(sc.objectPoints.size());
    for (size_t i = 0; i < e.size(); ++i)
        e[i] = reprojectionErrorOf(sc, R, r.tvec, static_cast<int>(i));
    return e;
}

//! The contract of a successful run: inliers ascending, distinct, in range; exactly the points
//! under the threshold of the returned pose; the report agrees with them. Empty when all hold.
inline std::string contractViolations(const PnPScene& sc, const SolverRun& r, double threshold)
{
    std::ostringstream os;
    os << std::setprecision(17);
    const int n = static_cast<int>(sc.objectPoints.size());
    for (size_t k = 0; k < r.inliers.size(); ++k)
    {
        if (r.inliers[k] < 0 || r.inliers[k] >= n)
            os << "  inlier index " << r.inliers[k] << " out of range\n";
        if (k > 0 && !(r.inliers[k - 1] < r.inliers[k]))
            os << "  inliers not strictly ascending at position " << k << "\n";
    }
    if (!os.str().empty())
        return os.str();
    const std::vector<double> e = residuals(sc, r);
    std::vector<char> returned(static_cast<size_t>(n), 0);
    double sum = 0.0;
    int over = 0, missing = 0;
    for (int i : r.inliers)
    {
        returned[static_cast<size_t>(i)] = 1;
        sum += e[static_cast<size_t>(i)] * e[static_cast<size_t>(i)];
        if (!(e[static_cast<size_t>(i)] <= threshold + kRoundingPx) && over++ < 5)
            os << "  returned inlier " << i << " has error " << e[static_cast<size_t>(i)]
               << " px > threshold " << threshold << "\n";
    }
    for (int i = 0; i < n; ++i)
        if (!returned[static_cast<size_t>(i)] &&
            e[static_cast<size_t>(i)] < threshold - kRoundingPx && missing++ < 5)
            os << "  point " << i << " has error " << e[static_cast<size_t>(i)]
               << " px < threshold but is not among the inliers of the returned pose\n";
    if (over > 5 || missing > 5)
        os << "  (" << over << " over, " << missing << " missing in all)\n";
    if (r.report.inlierCount != static_cast<int>(r.inliers.size()))
        os << "  report.inlierCount " << r.report.inlierCount << " != inliers.size() "
           << r.inliers.size() << "\n";
    if (!r.report.success)
        os << "  report.success is false for a returned pose\n";
    if (!r.inliers.empty())
    {
        const double rms = std::sqrt(sum / static_cast<double>(r.inliers.size()));
        if (!(std::abs(r.report.rmsError - rms) <= 1e-9 * std::max(1.0, rms)))
            os << "  report.rmsError " << r.report.rmsError << " != recomputed RMS " << rms << "\n";
    }
    return os.str();
}

inline int trueInliersReturned(const PnPScene& sc, const SolverRun& r)
{
    std::vector<int> common;
    std::set_intersection(sc.trueInliers.begin(), sc.trueInliers.end(), r.inliers.begin(),
                          r.inliers.end(), std::back_inserter(common));
    return static_cast<int>(common.size());
}

inline std::string reproduction(const PnPScene& sc, const cv::resection::RansacParams& p)
{
    std::ostringstream os;
    os << describe(sc.spec) << ", params{threshold=" << p.threshold
       << ", confidence=" << p.confidence << ", maxIterations=" << p.maxIterations
       << ", seed=" << p.seed << ", score=" << p.score
       << ", localOptimization=" << p.localOptimization << ", refine=" << p.refine
       << ", fourthPointCheck=" << p.fourthPointCheck << "}";
    return os.str();
}

using resection_test::bitwiseEqual;

struct RawOutput
{
    bool ok = false;
    cv::Mat rvec, tvec, inliers;
    cv::resection::RansacReport report;
};

inline void expectIdentical(const RawOutput& a, const RawOutput& b, const std::string& what)
{
    EXPECT_EQ(a.ok, b.ok) << what;
    EXPECT_TRUE(bitwiseEqual(a.rvec, b.rvec)) << what << ": rvec";
    EXPECT_TRUE(bitwiseEqual(a.tvec, b.tvec)) << what << ": tvec";
    EXPECT_TRUE(bitwiseEqual(a.inliers, b.inliers)) << what << ": inliers";
    EXPECT_TRUE(bitwiseEqual(a.report, b.report)) << what << ": report";
}

}  // namespace pnptest

#endif
