// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The robust pose: cv::resection::solvePnPRansac (Zeng-Wang P3P in the Fischler-Bolles
// RANSAC engine of src/ransac.hpp) on the seeded scenes of test/common/pnp_scenes.hpp (3,000
// points, 0.15 px Gaussian noise on the inliers, outliers uniform in the 640 x 480 image), and the
// same scenes through cv::solvePnPRansac (SOLVEPNP_P3P, SOLVEPNP_AP3P, the UsacParams overload with
// its default method) and OpenGV's sac::Ransac<AbsolutePoseSacProblem> (KNEIP).
//
// The settings of the sweep, the same for every solver compared (kThreshold etc. below):
//  - inlier threshold 1 px on the reprojection error (OpenGV: 1 - cos(atan(1 px / f)), its
//    angular equivalent at the principal point); with 0.15 px noise a true inlier lies beyond it
//    with probability exp(-1 / (2 * 0.15^2)) ~ 2e-10;
//  - confidence 0.999, maxIterations 100,000 (OpenCV: iterationsCount; OpenGV: max_iterations).
//    At an inlier ratio of 0.1 a sampler of 4 correspondences (ours with the fourth-point check,
//    cv::solvePnPRansac P3P/AP3P, OpenGV KNEIP) needs log(0.001) / log(1 - 0.1^4) ~ 69,000 samples.
// Definitions:
//  - "rotation error": the angle of R R_true^T, radians;
//  - "success" (cross-check): a pose was returned and its rotation error is below 1e-3 rad;
//  - "median rotation error" of a solver at a ratio: over all seeds of that ratio, a run without a
//    pose counted as +inf.
// Seeds: 20 per ratio in Release (the protocol). Two exceptions, both printed:
//  - cv::solvePnPRansac P3P/AP3P and OpenGV score every sample on all 3,000 points; at ratio 0.1
//    (69,000 samples) one call costs 6-7 s, so 20 seeds would take ~400 s of CPU. At that ratio
//    these three run on the first kSlowPeerSeeds (2) seeds; their successes are compared with ours
//    on exactly those seeds, their medians only printed (a median of two values is no statistic).
//    DISABLED_CrossCheckAllSeeds runs them on all 20 seeds and compares the medians too
//    (--gtest_also_run_disabled_tests --gtest_filter='*CrossCheckAllSeeds*', ~4 min on 2 cores).
//  - Under AddressSanitizer (__SANITIZE_ADDRESS__) the sweep uses 4 seeds per ratio and the slow
//    peers 1 seed at ratio 0.1 (kSanitized): the contract of every run and the successes are
//    checked, the medians printed but not compared (a median of 4 values is no statistic).
// Every solver's success rate and median rotation error per ratio is printed as "[ stats    ]" lines
// and recorded as GoogleTest properties.
// Under AddressSanitizer Eigen replaces malloc by its own aligned allocation (Eigen/src/Core/util/
// Memory.h tests __SANITIZE_ADDRESS__), but libopengv was built without it: see test_p3p_random.cpp.
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <opengv/types.hpp>  // before the sac headers, which use Eigen's macros

#include <opencv2/calib3d.hpp>
#include <opencv2/resection.hpp>
#include <opencv2/resection/pnp_ransac.hpp>

#include <opengv/absolute_pose/CentralAbsoluteAdapter.hpp>
#include <opengv/sac/Ransac.hpp>
#include <opengv/sac_problems/absolute_pose/AbsolutePoseSacProblem.hpp>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bitwise_equal.hpp"
#include "pnp_scenes.hpp"

namespace {

using namespace resection_test;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

constexpr double kThreshold = 1.0;  // px
constexpr double kConfidence = 0.999;
constexpr int kMaxIterations = 100000;
constexpr double kSuccessRotation = 1e-3;  // rad
constexpr double kInf = std::numeric_limits<double>::infinity();
// Slack on "under the threshold": the module measures the residual in normalised coordinates times
// (fx, fy), this file in pixels through K; the two differ by rounding only.
constexpr double kRoundingPx = 1e-9;

const std::vector<double> kRatios = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
constexpr int kSeedsPerRatio = kSanitized ? 4 : 20;
constexpr int kSlowPeerSeeds = kSanitized ? 1 : 2;  // cv P3P/AP3P and OpenGV at ratio 0.1 only
constexpr std::uint64_t kSeedBase = 20240611u;

SceneSpec sweepSpec(double ratio, int seedIndex)
{
    SceneSpec s;
    s.seed = kSeedBase + static_cast<std::uint64_t>(seedIndex);
    s.points = 3000;
    s.inlierRatio = ratio;
    s.noise = 0.15;
    return s;
}

cv::resection::RansacParams sweepParams(std::int64_t seed = 0)
{
    cv::resection::RansacParams p;
    p.threshold = kThreshold;
    p.confidence = kConfidence;
    p.maxIterations = kMaxIterations;
    p.seed = seed;
    return p;
}

std::vector<int> indicesFrom(const cv::Mat& m)
{
    std::vector<int> v;
    if (m.empty())
        return v;
    cv::Mat c;
    m.reshape(1, static_cast<int>(m.total())).convertTo(c, CV_32S);
    v.assign(c.ptr<int>(), c.ptr<int>() + c.total());
    return v;
}

double median(std::vector<double> v)
{
    if (v.empty())
        return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    const size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::string propertyKey(const std::string& s)
{
    std::string key = s;
    for (char& c : key)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    return key;
}

//! Runs f(0..count-1) on up to 4 threads (the jobs are independent and deterministic).
void parallelFor(int count, const std::function<void(int)>& f)
{
    const unsigned hw = std::thread::hardware_concurrency();
    const int threads = std::max(1, std::min(4, static_cast<int>(hw == 0 ? 1 : hw)));
    std::atomic<int> next{0};
    std::vector<std::thread> pool;
    for (int k = 0; k < threads; ++k)
        pool.emplace_back([&] {
            for (int i = next++; i < count; i = next++)
                f(i);
        });
    for (std::thread& t : pool)
        t.join();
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

double msSince(Clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void finish(const PnPScene& sc, SolverRun& r)
{
    if (r.ok)
        r.rotationError = rotationErrorOf(sc, r.rvec);
}

// Runs solve(rvec, tvec, inliers) -> ok under the clock, catching cv::Exception, and fills a
// SolverRun (pose and inliers only when ok).
template <class Solve>
SolverRun timedRun(const PnPScene& sc, Solve solve)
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

SolverRun runOurs(const PnPScene& sc, const cv::resection::RansacParams& params)
{
    cv::resection::RansacReport report;
    SolverRun r = timedRun(sc, [&](cv::Mat& rvec, cv::Mat& tvec, std::vector<int>& inliers) {
        return cv::resection::solvePnPRansac(sc.objectPoints, sc.imagePoints, sc.K, cv::noArray(),
                                             rvec, tvec, inliers, params, report);
    });
    r.report = report;
    return r;
}

SolverRun runOpenCV(const PnPScene& sc, int flags)
{
    return timedRun(sc, [&](cv::Mat& rvec, cv::Mat& tvec, std::vector<int>& inliers) {
        cv::Mat mask;
        const bool ok = cv::solvePnPRansac(
            sc.objectPoints, sc.imagePoints, sc.K, cv::noArray(), rvec, tvec, false, kMaxIterations,
            static_cast<float>(kThreshold), kConfidence, mask, flags);
        if (ok)
            inliers = indicesFrom(mask);
        return ok;
    });
}

SolverRun runUsac(const PnPScene& sc)
{
    return timedRun(sc, [&](cv::Mat& rvec, cv::Mat& tvec, std::vector<int>& inliers) {
        cv::UsacParams up;  // its default method (USAC_DEFAULT's components), our settings
        up.threshold = kThreshold;
        up.confidence = kConfidence;
        up.maxIterations = kMaxIterations;
        cv::Mat K = cv::Mat(sc.K).clone();  // an InputOutputArray in this overload
        cv::Mat mask;
        const bool ok = cv::solvePnPRansac(sc.objectPoints, sc.imagePoints, K, cv::noArray(), rvec,
                                           tvec, mask, up);
        if (ok)
            inliers = indicesFrom(mask);
        return ok;
    });
}

// OpenGV: unit bearings of the observed pixels (camera frame), world points; the model is
// [R_wc | c] (camera to world): R = R_wc^T, t = -R_wc^T c. Two results of one sac::Ransac run:
// [0] the model as sac::Ransac returns it (the P3P of its best sample), [1] that model refined by
// the problem's optimizeModelCoefficients on its inliers (OpenGV's nonlinear optimisation). The
// time of [1] includes the RANSAC.
std::vector<SolverRun> runOpenGV(const PnPScene& sc)
{
    using Problem = opengv::sac_problems::absolute_pose::AbsolutePoseSacProblem;
    std::vector<SolverRun> out(2);
    opengv::bearingVectors_t bearings;
    opengv::points_t points;
    const int n = static_cast<int>(sc.objectPoints.size());
    for (int i = 0; i < n; ++i)
    {
        bearings.push_back(observedBearing(sc, i));
        const cv::Point3d& X = sc.objectPoints[static_cast<size_t>(i)];
        points.push_back(Eigen::Vector3d(X.x, X.y, X.z));
    }
    opengv::absolute_pose::CentralAbsoluteAdapter adapter(bearings, points);
    const auto t0 = Clock::now();
    auto problem = std::make_shared<Problem>(adapter, Problem::KNEIP, false);  // fixed seed
    opengv::sac::Ransac<Problem> ransac(
        kMaxIterations, 1.0 - std::cos(std::atan(kThreshold / sc.K(0, 0))), kConfidence);
    ransac.sac_model_ = problem;
    const bool ok = ransac.computeModel() && ransac.model_coefficients_.allFinite();
    out[0].ms = msSince(t0);
    const auto store = [&](SolverRun& r, const opengv::transformation_t& T) {
        r.ok = ok && T.allFinite();
        if (!r.ok)
            return;
        const Eigen::Matrix3d R = T.block<3, 3>(0, 0).transpose();
        const Eigen::AngleAxisd aa(R);
        r.rvec = aa.angle() * aa.axis();
        r.tvec = -R * T.col(3);
        r.inliers = ransac.inliers_;
        r.rotationError = rotationAngleBetween(rotationFromRvec(r.rvec), sc.R);
    };
    store(out[0], ransac.model_coefficients_);
    opengv::transformation_t refined = ransac.model_coefficients_;
    if (ok)
        problem->optimizeModelCoefficients(ransac.inliers_, ransac.model_coefficients_, refined);
    out[1].ms = msSince(t0);
    store(out[1], refined);
    return out;
}

struct Peer
{
    std::vector<std::string> names;  // one per result of run()
    bool slow;  // scores every sample on all points: reduced seeds at ratio 0.1
    std::function<std::vector<SolverRun>(const PnPScene&)> run;
};

std::vector<Peer> peers()
{
    return {
        {{"cv::solvePnPRansac SOLVEPNP_P3P"},
         true,
         [](const PnPScene& s) { return std::vector<SolverRun>{runOpenCV(s, cv::SOLVEPNP_P3P)}; }},
        {{"cv::solvePnPRansac SOLVEPNP_AP3P"},
         true,
         [](const PnPScene& s) { return std::vector<SolverRun>{runOpenCV(s, cv::SOLVEPNP_AP3P)}; }},
        {{"cv::solvePnPRansac UsacParams"},
         false,
         [](const PnPScene& s) { return std::vector<SolverRun>{runUsac(s)}; }},
        {{"opengv sac KNEIP", "opengv sac KNEIP + optimize"}, true, [](const PnPScene& s) {
             return runOpenGV(s);
         }}};
}

// ---- checks of one of our runs -------------------------------------------------------------------

//! Residuals of every point under the returned pose (pixels, computed here).
std::vector<double> residuals(const PnPScene& sc, const SolverRun& r)
{
    const Eigen::Matrix3d R = rotationFromRvec(r.rvec);
    std::vector<double> e(sc.objectPoints.size());
    for (size_t i = 0; i < e.size(); ++i)
        e[i] = reprojectionErrorOf(sc, R, r.tvec, static_cast<int>(i));
    return e;
}

//! The contract of a successful run: inliers ascending, distinct, in range; exactly the points
//! under the threshold of the returned pose; the report agrees with them. Empty when all hold.
std::string contractViolations(const PnPScene& sc, const SolverRun& r, double threshold)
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

int trueInliersReturned(const PnPScene& sc, const SolverRun& r)
{
    std::vector<int> common;
    std::set_intersection(sc.trueInliers.begin(), sc.trueInliers.end(), r.inliers.begin(),
                          r.inliers.end(), std::back_inserter(common));
    return static_cast<int>(common.size());
}

std::string reproduction(const PnPScene& sc, const cv::resection::RansacParams& p)
{
    std::ostringstream os;
    os << describe(sc.spec) << ", params{threshold=" << p.threshold
       << ", confidence=" << p.confidence << ", maxIterations=" << p.maxIterations
       << ", seed=" << p.seed << ", score=" << p.score
       << ", localOptimization=" << p.localOptimization << ", refine=" << p.refine
       << ", fourthPointCheck=" << p.fourthPointCheck << "}";
    return os.str();
}

// ---- per-ratio statistics ------------------------------------------------------------------------

struct Cell
{
    int runs = 0, successes = 0, threw = 0;
    std::vector<double> errors;  // +inf without a pose
    double ms = 0.0;

    void add(const SolverRun& r)
    {
        ++runs;
        if (r.threw)
            ++threw;
        if (r.ok && r.rotationError < kSuccessRotation)
            ++successes;
        errors.push_back(r.ok ? r.rotationError : kInf);
        ms += r.ms;
    }
    double rate() const { return runs ? static_cast<double>(successes) / runs : 0.0; }
    double medianError() const { return median(errors); }
};

void printCell(const std::string& context, const std::string& solver, const Cell& c)
{
    std::ostringstream os;
    os << "[ stats    ] " << context << " " << std::left << std::setw(34) << solver << std::right
       << " success " << std::setw(2) << c.successes << "/" << std::setw(2) << c.runs << " ("
       << std::fixed << std::setprecision(1) << std::setw(5) << 100.0 * c.rate() << " %)"
       << std::defaultfloat << std::setprecision(3) << ", median rot err " << c.medianError()
       << " rad, mean " << (c.runs ? c.ms / c.runs : 0.0) << " ms/call";
    if (c.threw)
        os << ", threw " << c.threw;
    std::cout << os.str() << std::endl;
    const std::string key = propertyKey(context + " " + solver);
    ::testing::Test::RecordProperty(key + "_rate", std::to_string(c.rate()));
    ::testing::Test::RecordProperty(key + "_median_rot", std::to_string(c.medianError()));
}

// =================================================================================================
// Ours alone, on the whole sweep: on every seed of every ratio a pose within 1e-3 rad that keeps at
// least 99 % of the true inliers
// =================================================================================================

TEST(PnPRansacSweep, EveryRatioReturnsTheTruePoseAndNearlyAllTrueInliers)
{
    if (kSanitized)
        std::cout << "[ stats    ] AddressSanitizer build: " << kSeedsPerRatio
                  << " seeds per ratio instead of 20" << std::endl;
    const int nr = static_cast<int>(kRatios.size());
    std::vector<PnPScene> scenes(static_cast<size_t>(nr * kSeedsPerRatio));
    std::vector<SolverRun> runs(scenes.size());
    parallelFor(static_cast<int>(scenes.size()), [&](int job) {
        scenes[static_cast<size_t>(job)] = makePnPScene(
            sweepSpec(kRatios[static_cast<size_t>(job / kSeedsPerRatio)], job % kSeedsPerRatio));
        runs[static_cast<size_t>(job)] = runOurs(scenes[static_cast<size_t>(job)], sweepParams());
    });
    for (int ri = 0; ri < nr; ++ri)
    {
        Cell cell;
        double worstShare = 1.0, worstRot = 0.0;
        int iterations = 0, scored = 0;
        for (int s = 0; s < kSeedsPerRatio; ++s)
        {
            const size_t job = static_cast<size_t>(ri * kSeedsPerRatio + s);
            const PnPScene& sc = scenes[job];
            const SolverRun& r = runs[job];
            cell.add(r);
            const std::string repro = reproduction(sc, sweepParams());
            ASSERT_FALSE(r.threw) << r.what << "\n" << repro;
            ASSERT_TRUE(r.ok) << "no pose\n" << repro;
            EXPECT_EQ(contractViolations(sc, r, kThreshold), "") << repro;
            const int found = trueInliersReturned(sc, r);
            const double share =
                static_cast<double>(found) / static_cast<double>(sc.trueInliers.size());
            EXPECT_GE(share, 0.99)
                << found << " of " << sc.trueInliers.size() << " true inliers returned\n"
                << repro;
            EXPECT_LT(r.rotationError, 1e-3) << repro;
            worstShare = std::min(worstShare, share);
            worstRot = std::max(worstRot, r.rotationError);
            iterations += r.report.iterations;
            scored += r.report.modelsScored;
        }
        std::ostringstream os;
        os << "ratio " << std::fixed << std::setprecision(1) << kRatios[static_cast<size_t>(ri)];
        printCell(os.str(), "ours cv::resection::solvePnPRansac", cell);
        std::cout << "[ stats    ] " << os.str() << "   worst share of true inliers returned "
                  << std::setprecision(4) << worstShare << ", worst rot err " << std::defaultfloat
                  << std::setprecision(3) << worstRot << " rad, mean iterations "
                  << iterations / kSeedsPerRatio << ", mean models scored "
                  << scored / kSeedsPerRatio << std::endl;
    }
}

// The defaults (2 px, confidence 0.999, at most 10,000 samples) hold at 90 % outliers on
// the scenes of perf/perf_pnp_ransac.cpp (3,000 points, 0.5 px noise): every one of 20 seeded
// scenes gives the pose, and the loop ends by its confidence, not by the cap. Samples of four
// (the old veto of the fourth point) needed log(0.001) / log(1 - 0.1^4) ~ 69,000 samples and
// found 10 of 20; samples of three need ~6,900.
TEST(PnPRansacSweep, DefaultsHoldAtNinetyPercentOutliers)
{
    const int seeds = kSanitized ? 4 : 20;
    std::vector<PnPScene> scenes(static_cast<size_t>(seeds));
    std::vector<SolverRun> runs(scenes.size());
    parallelFor(seeds, [&](int k) {
        SceneSpec spec = sweepSpec(0.1, k);
        spec.noise = 0.5;
        scenes[static_cast<size_t>(k)] = makePnPScene(spec);
        runs[static_cast<size_t>(k)] =
            runOurs(scenes[static_cast<size_t>(k)], cv::resection::RansacParams());
    });
    Cell cell;
    long long iterations = 0, scored = 0;
    for (int k = 0; k < seeds; ++k)
    {
        const SolverRun& r = runs[static_cast<size_t>(k)];
        const std::string repro =
            reproduction(scenes[static_cast<size_t>(k)], cv::resection::RansacParams());
        cell.add(r);
        ASSERT_TRUE(r.ok) << repro;
        EXPECT_LT(r.rotationError, kSuccessRotation) << repro;
        EXPECT_EQ(r.report.stopReason, cv::resection::RANSAC_STOP_CONFIDENCE) << repro;
        EXPECT_EQ(contractViolations(scenes[static_cast<size_t>(k)], r, 2.0), "") << repro;
        iterations += r.report.iterations;
        scored += r.report.modelsScored;
    }
    printCell("defaults, 90 % outliers, 0.5 px", "ours cv::resection::solvePnPRansac", cell);
    std::cout << "[ stats    ] defaults, 90 % outliers: mean iterations " << iterations / seeds
              << ", mean models scored " << scored / seeds << std::endl;
    EXPECT_EQ(cell.successes, seeds);
}

// =================================================================================================
// Cross-check on identical data
// =================================================================================================

/* Every solver on the same scenes. At each ratio, for every peer result on the seeds it ran:
 * ours succeeds at least as often; and, where the peer ran all seeds of the ratio, ours has a
 * median rotation error no larger. (With the reduced seeds of the slow peers at ratio 0.1 the
 * median of two or three values is no statistic: there only the successes are compared, and the
 * medians are printed; DISABLED_CrossCheckAllSeeds compares them on all 20 seeds.) */
void crossCheck(int slowPeerSeedsAt01)
{
    const std::vector<Peer> ps = peers();
    const int np = static_cast<int>(ps.size());
    const int nr = static_cast<int>(kRatios.size());
    std::cout << "[ stats    ] settings of every solver: threshold " << kThreshold
              << " px, confidence " << kConfidence << ", maxIterations " << kMaxIterations << "; "
              << kSeedsPerRatio << " seeds per ratio";
    if (slowPeerSeedsAt01 < kSeedsPerRatio)
        std::cout << "; at ratio 0.1 cv P3P/AP3P and OpenGV run on the first " << slowPeerSeedsAt01
                  << " seeds only (successes compared with ours on those)";
    if (kSanitized)
        std::cout << " [AddressSanitizer build: fewer seeds, medians printed, not compared]";
    std::cout << std::endl;

    // Jobs (ratio, seed, solver), solver -1 = ours; the slow ones (low ratio) first.
    struct Job
    {
        int ratio, seed, solver;
    };
    std::vector<Job> jobs;
    for (int ri = 0; ri < nr; ++ri)
        for (int s = 0; s < kSeedsPerRatio; ++s)
            for (int k = -1; k < np; ++k)
            {
                if (k >= 0 && ps[static_cast<size_t>(k)].slow && ri == 0 && s >= slowPeerSeedsAt01)
                    continue;
                jobs.push_back({ri, s, k});
            }
    std::vector<std::vector<SolverRun>> out(jobs.size());
    parallelFor(static_cast<int>(jobs.size()), [&](int j) {
        const Job& job = jobs[static_cast<size_t>(j)];
        const PnPScene sc =
            makePnPScene(sweepSpec(kRatios[static_cast<size_t>(job.ratio)], job.seed));
        out[static_cast<size_t>(j)] = job.solver < 0
                                          ? std::vector<SolverRun>{runOurs(sc, sweepParams())}
                                          : ps[static_cast<size_t>(job.solver)].run(sc);
    });

    for (int ri = 0; ri < nr; ++ri)
    {
        std::ostringstream ctx;
        ctx << "ratio " << std::fixed << std::setprecision(1) << kRatios[static_cast<size_t>(ri)];
        std::vector<const SolverRun*> ours(static_cast<size_t>(kSeedsPerRatio), nullptr);
        // theirs[k][v]: (seed, run) of result v of peer k
        std::vector<std::vector<std::vector<std::pair<int, const SolverRun*>>>> theirs(
            static_cast<size_t>(np));
        for (int k = 0; k < np; ++k)
            theirs[static_cast<size_t>(k)].resize(ps[static_cast<size_t>(k)].names.size());
        for (size_t j = 0; j < jobs.size(); ++j)
        {
            if (jobs[j].ratio != ri)
                continue;
            if (jobs[j].solver < 0)
                ours[static_cast<size_t>(jobs[j].seed)] = &out[j][0];
            else
                for (size_t v = 0; v < out[j].size(); ++v)
                    theirs[static_cast<size_t>(jobs[j].solver)][v].push_back(
                        {jobs[j].seed, &out[j][v]});
        }
        Cell oursAll;
        for (const SolverRun* r : ours)
            oursAll.add(*r);
        printCell(ctx.str(), "ours cv::resection::solvePnPRansac", oursAll);
        double bestRate = 0.0, bestMedian = kInf;
        std::string bestRateBy, bestMedianBy;
        for (int k = 0; k < np; ++k)
            for (size_t v = 0; v < ps[static_cast<size_t>(k)].names.size(); ++v)
            {
                Cell peer, oursSame;
                for (const auto& [seed, run] : theirs[static_cast<size_t>(k)][v])
                {
                    peer.add(*run);
                    oursSame.add(*ours[static_cast<size_t>(seed)]);
                }
                const std::string& name = ps[static_cast<size_t>(k)].names[v];
                printCell(ctx.str(), name, peer);
                // Medians are compared on the protocol's 20 seeds only (not on the reduced seeds
                // of the slow peers at 0.1, nor under AddressSanitizer): a median of 1-4 values
                // is no statistic. Successes are compared on every seed run.
                const bool allSeeds = peer.runs == kSeedsPerRatio && peer.runs >= 20;
                if (peer.runs < kSeedsPerRatio)
                    printCell(ctx.str(), "  ours on the same seeds", oursSame);
                EXPECT_GE(oursSame.successes, peer.successes)
                    << ctx.str() << ": successes vs " << name;
                if (allSeeds)
                {
                    EXPECT_LE(oursAll.medianError(), peer.medianError())
                        << ctx.str() << ": median rotation error vs " << name;
                }
                if (peer.rate() > bestRate)
                {
                    bestRate = peer.rate();
                    bestRateBy = name;
                }
                if (allSeeds && peer.medianError() < bestMedian)
                {
                    bestMedian = peer.medianError();
                    bestMedianBy = name;
                }
            }
        std::cout << "[ stats    ] " << ctx.str() << "   best peer: success " << 100.0 * bestRate
                  << " % (" << bestRateBy << "), median rot err on all seeds " << bestMedian
                  << " rad (" << bestMedianBy << "); ours " << 100.0 * oursAll.rate() << " %, "
                  << oursAll.medianError() << " rad" << std::endl;
    }
}

TEST(PnPRansacCrossCheck, AtLeastAsGoodAsTheBestPeerAtEveryRatio) { crossCheck(kSlowPeerSeeds); }

// The full protocol for the slow peers too (~400 s of CPU at ratio 0.1): run on demand with
// --gtest_also_run_disabled_tests --gtest_filter=*CrossCheckAllSeeds*.
TEST(PnPRansacCrossCheck, DISABLED_CrossCheckAllSeeds) { crossCheck(kSeedsPerRatio); }

// =================================================================================================
// Determinism
// =================================================================================================

using resection_test::bitwiseEqual;

struct RawOutput
{
    bool ok = false;
    cv::Mat rvec, tvec, inliers;
    cv::resection::RansacReport report;
};

RawOutput callRaw(const PnPScene& sc, const cv::resection::RansacParams& p)
{
    RawOutput o;
    o.ok = cv::resection::solvePnPRansac(sc.objectPoints, sc.imagePoints, sc.K, cv::noArray(),
                                         o.rvec, o.tvec, o.inliers, p, o.report);
    return o;
}

void expectIdentical(const RawOutput& a, const RawOutput& b, const std::string& what)
{
    EXPECT_EQ(a.ok, b.ok) << what;
    EXPECT_TRUE(bitwiseEqual(a.rvec, b.rvec)) << what << ": rvec";
    EXPECT_TRUE(bitwiseEqual(a.tvec, b.tvec)) << what << ": tvec";
    EXPECT_TRUE(bitwiseEqual(a.inliers, b.inliers)) << what << ": inliers";
    EXPECT_TRUE(bitwiseEqual(a.report, b.report)) << what << ": report";
}

TEST(PnPRansacDeterminism, SameSeedGivesBitIdenticalOutput)
{
    for (double ratio : {0.2, 0.5, 0.8})
        for (std::int64_t seed : {std::int64_t(0), std::int64_t(12345), std::int64_t(-7)})
        {
            const PnPScene sc = makePnPScene(sweepSpec(ratio, 3));
            for (int variant = 0; variant < 2; ++variant)
            {
                cv::resection::RansacParams p = sweepParams(seed);
                p.fourthPointCheck = variant == 0;
                const RawOutput a = callRaw(sc, p), b = callRaw(sc, p);
                ASSERT_TRUE(a.ok) << reproduction(sc, p);
                expectIdentical(a, b, reproduction(sc, p));
            }
        }
}

TEST(PnPRansacDeterminism, FourThreadsAtOnceGiveIdenticalOutput)
{
    // Ratio 0.2: thousands of samples per call, so the four calls overlap for a while.
    const PnPScene sc = makePnPScene(sweepSpec(0.2, 5));
    for (std::int64_t seed : {std::int64_t(1), std::int64_t(99)})
    {
        const cv::resection::RansacParams p = sweepParams(seed);
        const RawOutput reference = callRaw(sc, p);
        ASSERT_TRUE(reference.ok);
        constexpr int kThreads = 4, kRepeats = 3;
        std::vector<RawOutput> outs(kThreads * kRepeats);
        std::vector<std::thread> threads;
        std::atomic<int> ready{0};
        for (int k = 0; k < kThreads; ++k)
            threads.emplace_back([&, k] {
                ++ready;
                while (ready.load() < kThreads)  // start together
                    std::this_thread::yield();
                for (int rep = 0; rep < kRepeats; ++rep)
                    outs[static_cast<size_t>(k * kRepeats + rep)] = callRaw(sc, p);
            });
        for (std::thread& t : threads)
            t.join();
        for (int k = 0; k < kThreads * kRepeats; ++k)
            expectIdentical(reference, outs[static_cast<size_t>(k)],
                            "thread " + std::to_string(k / kRepeats) + " call " +
                                std::to_string(k % kRepeats) + ", seed " + std::to_string(seed));
    }
}

TEST(PnPRansacDeterminism, DifferentSeedsDrawDifferentSamples)
{
    // Not required to differ in the pose, but the sampler must use the seed.
    const PnPScene sc = makePnPScene(sweepSpec(0.3, 1));
    const RawOutput a = callRaw(sc, sweepParams(1)), b = callRaw(sc, sweepParams(2));
    ASSERT_TRUE(a.ok && b.ok);
    EXPECT_FALSE(bitwiseEqual(a.report, b.report) && bitwiseEqual(a.rvec, b.rvec))
        << "seeds 1 and 2 gave the same report and the same rvec bits";
}

// =================================================================================================
// Options
// =================================================================================================

double rotationBetweenRuns(const SolverRun& a, const SolverRun& b)
{
    return rotationAngleBetween(rotationFromRvec(a.rvec), rotationFromRvec(b.rvec));
}

size_t symmetricDifference(const std::vector<int>& a, const std::vector<int>& b)
{
    std::vector<int> d;
    std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(d));
    return d.size();
}

// The fourth point selects among the P3P's solutions and vetoes no sample: the samples of three
// are those of a run without it, so it never scores more models; it scores fewer whenever a clean
// sample's fourth point is an inlier (a share w^4 of the draws, w the inlier ratio): over the
// seeds of every ratio from 0.5 on, and over all. Both end in the same pose.
TEST(PnPRansacOptions, FourthPointCheckAgreesAndCutsTheModelsScored)
{
    long long scoredOn = 0, scoredOff = 0;
    for (double ratio : {0.2, 0.3, 0.5, 0.7, 0.9})
    {
        long long ratioOn = 0, ratioOff = 0;
        for (int s = 0; s < (kSanitized ? 2 : 5); ++s)
        {
            const PnPScene sc = makePnPScene(sweepSpec(ratio, s));
            cv::resection::RansacParams on = sweepParams(s), off = sweepParams(s);
            on.fourthPointCheck = true;
            off.fourthPointCheck = false;
            const SolverRun a = runOurs(sc, on), b = runOurs(sc, off);
            ASSERT_TRUE(a.ok) << reproduction(sc, on);
            ASSERT_TRUE(b.ok) << reproduction(sc, off);
            EXPECT_EQ(contractViolations(sc, b, kThreshold), "") << reproduction(sc, off);
            // Both end in the same least-squares fit of (nearly) the same inliers.
            EXPECT_LE(symmetricDifference(a.inliers, b.inliers), 3u) << reproduction(sc, on);
            EXPECT_LT(rotationBetweenRuns(a, b), 1e-5) << reproduction(sc, on);
            EXPECT_LT((a.tvec - b.tvec).norm(), 1e-4) << reproduction(sc, on);
            EXPECT_LT(b.rotationError, 1e-3) << reproduction(sc, off);
            EXPECT_LE(a.report.modelsScored, b.report.modelsScored) << reproduction(sc, on);
            EXPECT_EQ(a.report.iterations, b.report.iterations) << reproduction(sc, on);
            ratioOn += a.report.modelsScored;
            ratioOff += b.report.modelsScored;
        }
        if (ratio >= 0.5)
        {
            EXPECT_LT(ratioOn, ratioOff) << "ratio " << ratio;
        }
        scoredOn += ratioOn;
        scoredOff += ratioOff;
    }
    EXPECT_LT(scoredOn, scoredOff);
    std::cout << "[ stats    ] models scored, fourth-point check on / off: " << scoredOn << " / "
              << scoredOff << std::endl;
}

TEST(PnPRansacOptions, ScoringAndOptimisationVariantsAllSucceed)
{
    struct Variant
    {
        const char* name;
        int score;
        bool lo, refine;
        double maxRotation;  // rad
    };
    // Without local optimisation and refinement the pose is that of a minimal sample: less
    // accurate (the limit is what a 4-point sample of 0.15 px noise gives), but still a pose.
    const Variant variants[] = {
        {"MSAC", cv::resection::RANSAC_SCORE_MSAC, true, true, 1e-3},
        {"INLIER_COUNT", cv::resection::RANSAC_SCORE_INLIER_COUNT, true, true, 1e-3},
        {"MSAC, no LO", cv::resection::RANSAC_SCORE_MSAC, false, true, 1e-3},
        {"MSAC, no refine", cv::resection::RANSAC_SCORE_MSAC, true, false, 1e-3},
        {"MSAC, no LO, no refine", cv::resection::RANSAC_SCORE_MSAC, false, false, 2e-2},
        {"INLIER_COUNT, no LO, no refine", cv::resection::RANSAC_SCORE_INLIER_COUNT, false, false,
         2e-2},
    };
    for (const Variant& v : variants)
    {
        std::vector<double> errors;
        for (double ratio : {0.3, 0.6})
            for (int s = 0; s < 3; ++s)
            {
                const PnPScene sc = makePnPScene(sweepSpec(ratio, s));
                cv::resection::RansacParams p = sweepParams(s);
                p.score = v.score;
                p.localOptimization = v.lo;
                p.refine = v.refine;
                const SolverRun r = runOurs(sc, p);
                ASSERT_TRUE(r.ok) << v.name << ": " << reproduction(sc, p);
                EXPECT_EQ(contractViolations(sc, r, kThreshold), "")
                    << v.name << ": " << reproduction(sc, p);
                EXPECT_LT(r.rotationError, v.maxRotation) << v.name << ": " << reproduction(sc, p);
                if (!v.lo)
                    EXPECT_EQ(r.report.localOptimizations, 0) << v.name;
                else
                    EXPECT_GE(r.report.localOptimizations, 1) << v.name;
                // Some true inliers are always found (a pose with only its sample is no pose).
                EXPECT_GE(trueInliersReturned(sc, r), static_cast<int>(sc.trueInliers.size() / 2))
                    << v.name << ": " << reproduction(sc, p);
                errors.push_back(r.rotationError);
            }
        std::cout << "[ stats    ] variant " << std::left << std::setw(32) << v.name << std::right
                  << " median rot err " << median(errors) << " rad" << std::endl;
    }
}

// With refine on, the returned pose minimises the Cauchy loss sum c^2 log(1 + e^2 / c^2) of the
// reprojection errors e of its inliers, c = 2 threshold, whatever the score: no
// perturbation of the pose (1e-6 rad about each axis, 1e-6 units along each axis, both signs)
// lowers that loss, computed here in pixels through K, independently of the module. Without the
// loss (least squares) the pose would fail it: the check is printed for the least-squares fit
// (cv::solvePnPRefineLM from the returned pose on the same inliers) too, which must differ.
double cauchyLoss(const PnPScene& sc, const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                  const std::vector<int>& inliers, double c)
{
    double sum = 0.0;
    for (int i : inliers)
    {
        const double e = reprojectionErrorOf(sc, R, t, i);
        sum += c * c * std::log1p(e * e / (c * c));
    }
    return sum;
}

//! Whether some perturbation of (R, t) lowers the Cauchy loss beyond rounding.
bool cauchyDescentExists(const PnPScene& sc, const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                         const std::vector<int>& inliers, double c)
{
    const double f0 = cauchyLoss(sc, R, t, inliers, c);
    for (int axis = 0; axis < 6; ++axis)
        for (double h : {1e-6, -1e-6})
        {
            Eigen::Vector3d w = Eigen::Vector3d::Zero(), dt = Eigen::Vector3d::Zero();
            (axis < 3 ? w : dt)(axis % 3) = h;
            const Eigen::Matrix3d Rp = axis < 3 ? rotationFromRvec(w) * R : R;
            if (cauchyLoss(sc, Rp, t + dt, inliers, c) < f0 * (1.0 - 1e-12))
                return true;
        }
    return false;
}

TEST(PnPRansacOptions, RefinedPoseMinimisesTheCauchyLossOfItsInliers)
{
    const double c = 2.0 * kThreshold;
    for (int score : {cv::resection::RANSAC_SCORE_MSAC, cv::resection::RANSAC_SCORE_INLIER_COUNT})
    {
        int notMinimal = 0, lsNotMinimal = 0, runs = 0;
        for (double ratio : {0.3, 0.6, 0.9})
            for (int s = 0; s < 4; ++s)
            {
                const PnPScene sc = makePnPScene(sweepSpec(ratio, s));
                cv::resection::RansacParams p = sweepParams(s);
                p.score = score;
                const SolverRun r = runOurs(sc, p);
                ASSERT_TRUE(r.ok) << reproduction(sc, p);
                const Eigen::Matrix3d R = rotationFromRvec(r.rvec);
                ++runs;
                const bool descent = cauchyDescentExists(sc, R, r.tvec, r.inliers, c);
                notMinimal += descent;
                EXPECT_FALSE(descent)
                    << "score " << score << ": a perturbation lowers the Cauchy loss of the "
                    << r.inliers.size() << " inliers of the returned pose ("
                    << std::setprecision(12) << cauchyLoss(sc, R, r.tvec, r.inliers, c) << ")\n"
                    << reproduction(sc, p);
                // The least-squares fit of the same inliers is not the Cauchy minimiser.
                std::vector<cv::Point3d> X;
                std::vector<cv::Point2d> x;
                for (int i : r.inliers)
                {
                    X.push_back(sc.objectPoints[static_cast<size_t>(i)]);
                    x.push_back(sc.imagePoints[static_cast<size_t>(i)]);
                }
                cv::Mat rvec = (cv::Mat_<double>(3, 1) << r.rvec.x(), r.rvec.y(), r.rvec.z());
                cv::Mat tvec = (cv::Mat_<double>(3, 1) << r.tvec.x(), r.tvec.y(), r.tvec.z());
                cv::solvePnPRefineLM(
                    X, x, sc.K, cv::noArray(), rvec, tvec,
                    cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-15));
                lsNotMinimal += cauchyDescentExists(sc, rotationFromRvec(eigenVector3(rvec)),
                                                    eigenVector3(tvec), r.inliers, c);
            }
        std::cout << "[ stats    ] score " << score
                  << ": returned pose not the Cauchy minimiser of its inliers in " << notMinimal
                  << " of " << runs << " runs; the least-squares fit of the same inliers in "
                  << lsNotMinimal << std::endl;
        EXPECT_GT(lsNotMinimal, runs / 2) << "the check cannot tell the two losses apart";
    }
}

// =================================================================================================
// Bad input, no pose, input and output layouts
// =================================================================================================

// A small clean scene for the input tests.
PnPScene smallScene(int points = 60, double ratio = 0.8)
{
    SceneSpec s;
    s.seed = 77;
    s.points = points;
    s.inlierRatio = ratio;
    s.noise = 0.15;
    return makePnPScene(s);
}

template <class F>
void expectCvError(F f, const std::string& fragment, const std::string& what)
{
    try
    {
        f();
        ADD_FAILURE() << what << ": no cv::Exception";
    }
    catch (const cv::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
            << what << ": the message does not mention \"" << fragment << "\": " << e.what();
    }
    catch (const std::exception& e)
    {
        ADD_FAILURE() << what << ": not a cv::Exception: " << e.what();
    }
}

TEST(PnPRansacInput, BadInputThrowsCvException)
{
    const PnPScene sc = smallScene();
    const std::vector<cv::Point3d>& X = sc.objectPoints;
    const std::vector<cv::Point2d>& x = sc.imagePoints;
    const cv::Matx33d K = sc.K;
    cv::Mat rvec, tvec, inliers;
    const auto call = [&](const std::vector<cv::Point3d>& X_, const std::vector<cv::Point2d>& x_,
                          const cv::resection::RansacParams& p) {
        return [&, X_, x_, p] {
            cv::resection::solvePnPRansac(X_, x_, K, cv::noArray(), rvec, tvec, inliers, p);
        };
    };
    const cv::resection::RansacParams def;
    // fewer than 4 points
    for (int n : {1, 2, 3})
        expectCvError(call({X.begin(), X.begin() + n}, {x.begin(), x.begin() + n}, def),
                      "at least 4", std::to_string(n) + " points");
    expectCvError(
        [&] { cv::resection::solvePnPRansac(cv::Mat(), cv::Mat(), K, cv::noArray(), rvec, tvec); },
        "empty", "no points");
    // mismatched sizes
    expectCvError(call(X, {x.begin(), x.end() - 1}, def), "imagePoints", "one image point fewer");
    expectCvError(call({X.begin(), X.end() - 1}, x, def), "objectPoints", "one object point fewer");
    // NaN / Inf
    {
        std::vector<cv::Point3d> Xn = X;
        Xn[7].y = std::numeric_limits<double>::quiet_NaN();
        expectCvError(call(Xn, x, def), "NaN", "NaN object point");
        std::vector<cv::Point2d> xi = x;
        xi[11].x = std::numeric_limits<double>::infinity();
        expectCvError(call(X, xi, def), "NaN or Inf", "Inf image point");
        std::vector<cv::Point2f> xf(x.begin(), x.end());
        xf[3].y = -std::numeric_limits<float>::infinity();
        expectCvError([&] { cv::resection::solvePnPRansac(X, xf, K, cv::noArray(), rvec, tvec); },
                      "Inf", "-Inf float image point");
    }
    // parameters
    for (double t : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()})
    {
        cv::resection::RansacParams p;
        p.threshold = t;
        expectCvError(call(X, x, p), "threshold", "threshold " + std::to_string(t));
    }
    for (double c : {0.0, 1.0, -0.5, 1.5, std::numeric_limits<double>::quiet_NaN()})
    {
        cv::resection::RansacParams p;
        p.confidence = c;
        expectCvError(call(X, x, p), "confidence", "confidence " + std::to_string(c));
    }
    for (int m : {0, -5})
    {
        cv::resection::RansacParams p;
        p.maxIterations = m;
        expectCvError(call(X, x, p), "maxIterations", "maxIterations " + std::to_string(m));
    }
}

void expectNoPose(bool ok, const cv::Mat& rvec, const cv::Mat& tvec, const std::vector<int>& inl,
                  const cv::resection::RansacReport& rep, const std::string& what)
{
    EXPECT_FALSE(ok) << what;
    EXPECT_TRUE(rvec.empty()) << what << ": rvec " << rvec;
    EXPECT_TRUE(tvec.empty()) << what << ": tvec " << tvec;
    EXPECT_TRUE(inl.empty()) << what << ": " << inl.size() << " inliers";
    EXPECT_FALSE(rep.success) << what;
    EXPECT_EQ(rep.inlierCount, 0) << what;
}

TEST(PnPRansacNoPose, DegenerateDataReturnsFalseWithEmptyOutputs)
{
    const PnPScene sc = smallScene(40);
    const cv::Matx33d K = sc.K;
    struct Case
    {
        const char* name;
        std::vector<cv::Point3d> X;
        std::vector<cv::Point2d> x;
    };
    std::vector<Case> cases;
    cases.push_back({"one repeated object point", std::vector<cv::Point3d>(40, sc.objectPoints[0]),
                     sc.imagePoints});
    {
        std::vector<cv::Point3d> line;
        for (int i = 0; i < 40; ++i)
            line.emplace_back(0.1 * i, 0.2 * i - 1.0, 0.05 * i + 6.0);
        cases.push_back({"collinear object points", line, sc.imagePoints});
    }
    cases.push_back({"one repeated image point", sc.objectPoints,
                     std::vector<cv::Point2d>(40, sc.imagePoints[0])});
    for (const Case& c : cases)
    {
        // Outputs that held something before the call: they must come back empty.
        cv::Mat rvec = cv::Mat::ones(3, 1, CV_64F), tvec = cv::Mat::ones(3, 1, CV_64F);
        std::vector<int> inl = {1, 2, 3};
        cv::resection::RansacReport rep;
        bool ok = true;
        ASSERT_NO_THROW(ok = cv::resection::solvePnPRansac(c.X, c.x, K, cv::noArray(), rvec, tvec,
                                                           inl, cv::resection::RansacParams(), rep))
            << c.name;
        expectNoPose(ok, rvec, tvec, inl, rep, c.name);
        // Every sample is degenerate. With samples of three, bound (c) of the repeated or collinear
        // object points (a minimum support of a few points out of 40) comes before the default
        // 10,000 samples: the loop stops by itself, as degenerate. The repeated image point's
        // minimum support (all pixels in one spot: chance explains any support) is out of reach,
        // so only (a) stops it: after 68,314 samples (C(40, 3) ln 1000 / (1 - 1/A), samples of
        // three with the SPRT) without a cap, after the 10,000 with the default.
        const bool imageRepeated = std::string(c.name) == "one repeated image point";
        EXPECT_EQ(rep.degenerateSamples, rep.iterations) << c.name;
        EXPECT_EQ(rep.stopReason, imageRepeated ? cv::resection::RANSAC_STOP_MAX_ITERATIONS
                                                : cv::resection::RANSAC_STOP_DEGENERATE)
            << c.name;
        EXPECT_LE(rep.iterations, 10000) << c.name;
        cv::resection::RansacParams unbounded;
        unbounded.maxIterations = std::numeric_limits<int>::max();
        ok = cv::resection::solvePnPRansac(c.X, c.x, K, cv::noArray(), rvec, tvec, inl, unbounded,
                                           rep);
        expectNoPose(ok, rvec, tvec, inl, rep, c.name);
        EXPECT_EQ(rep.stopReason, cv::resection::RANSAC_STOP_DEGENERATE) << c.name;
        EXPECT_EQ(rep.degenerateSamples, rep.iterations) << c.name;
        EXPECT_LE(rep.iterations, 68314) << c.name;
        // The Mat form of the inliers too.
        cv::Mat inlMat = cv::Mat::ones(3, 1, CV_32S);
        ok = cv::resection::solvePnPRansac(c.X, c.x, K, cv::noArray(), rvec, tvec, inlMat);
        EXPECT_FALSE(ok) << c.name;
        EXPECT_TRUE(inlMat.empty()) << c.name;
    }
}

// All correspondences wrong (every pixel uniform in the image): a robust estimator must not report
// a pose. A model through its own minimal sample always "has" 3-4 inliers, so support that is
// nothing but the sample is no support (Fischler & Bolles ask for a consensus set well beyond the
// sample). Default parameters (2 px), and the 1 px of the sweep.
TEST(PnPRansacNoPose, AllOutliersReturnFalse)
{
    int falsePoses = 0, runs = 0;
    for (int points : {100, 3000})
        for (double threshold : {2.0, 1.0})
            for (int s = 0; s < 4; ++s)
            {
                SceneSpec spec = sweepSpec(0.0, s);
                spec.points = points;
                const PnPScene sc = makePnPScene(spec);
                cv::resection::RansacParams p;
                p.threshold = threshold;
                p.seed = s;
                cv::Mat rvec, tvec;
                std::vector<int> inl;
                cv::resection::RansacReport rep;
                const bool ok = cv::resection::solvePnPRansac(
                    sc.objectPoints, sc.imagePoints, sc.K, cv::noArray(), rvec, tvec, inl, p, rep);
                ++runs;
                if (ok)
                    ++falsePoses;
                expectNoPose(ok, rvec, tvec, inl, rep,
                             reproduction(sc, p) + " (" + std::to_string(rep.inlierCount) +
                                 " inliers of " + std::to_string(points) + ", rms " +
                                 std::to_string(rep.rmsError) + " px)");
                // No model reaches the minimum support: the loop ends by maxIterations (10,000)
                // or, at 100 points, possibly by the samples that would have found one.
                EXPECT_TRUE(rep.stopReason == cv::resection::RANSAC_STOP_MAX_ITERATIONS ||
                            rep.stopReason == cv::resection::RANSAC_STOP_NO_SUPPORT)
                    << rep.stopReason << " " << reproduction(sc, p);
                EXPECT_GE(rep.minimumSupport, 4);
            }
    std::cout << "[ stats    ] all-outlier scenes with a pose returned: " << falsePoses << " of "
              << runs << std::endl;
}

// cv::solvePnPRansac accepts fixed-size outputs (cv::Vec3d) and returns false when it finds no pose;
// a fixed-size output cannot be released, so "empty outputs" must not mean an exception here.
TEST(PnPRansacNoPose, FixedSizeOutputsReturnFalseWithoutThrowing)
{
    const PnPScene sc = smallScene(40);
    const std::vector<cv::Point3d> X(40, sc.objectPoints[0]);  // degenerate: no pose
    cv::Vec3d rvec(1, 2, 3), tvec(4, 5, 6);
    std::vector<int> inl;
    bool ok = false;  // what a caller is told when the call throws: nothing
    EXPECT_NO_THROW(ok = cv::resection::solvePnPRansac(X, sc.imagePoints, sc.K, cv::noArray(), rvec,
                                                       tvec, inl));
    EXPECT_FALSE(ok);
    // (what cv::solvePnPRansac does with the same call)
    cv::Vec3d r2, t2;
    EXPECT_NO_THROW(ok = cv::solvePnPRansac(X, sc.imagePoints, sc.K, cv::noArray(), r2, t2, false,
                                            100, 2.0f, 0.99, cv::noArray(), cv::SOLVEPNP_P3P));
    EXPECT_FALSE(ok);
    // A pose found: Vec3d outputs work.
    const PnPScene good = smallScene(60);
    ASSERT_TRUE(cv::resection::solvePnPRansac(good.objectPoints, good.imagePoints, good.K,
                                              cv::noArray(), rvec, tvec, inl));
    EXPECT_LT(rotationErrorOf(good, Eigen::Vector3d(rvec[0], rvec[1], rvec[2])), 1e-3);
}

// The module accepts a skewed camera matrix [fx s cx; 0 fy cy; 0 0 1] and normalises the pixels
// with it, but the residual is scale (fx, fy) times the difference of normalised coordinates: with
// s != 0 that is not the pixel reprojection error the threshold is documented in. Exact
// correspondences through a skewed K (s = 200 px), one moved 1.95 px down: its pixel error is
// 1.95 px < 2 px, so it is an inlier of the (exact) pose.
TEST(PnPRansacInput, SkewedCameraMatrixKeepsThresholdsInPixels)
{
    PnPScene sc = smallScene(60, 1.0);
    sc.K(0, 1) = 200.0;
    for (size_t i = 0; i < sc.objectPoints.size(); ++i)
    {
        const cv::Point3d& P = sc.objectPoints[i];
        const Eigen::Vector3d xc = sc.R * Eigen::Vector3d(P.x, P.y, P.z) + sc.t;
        sc.imagePoints[i] =
            cv::Point2d(sc.K(0, 0) * xc.x() / xc.z() + sc.K(0, 1) * xc.y() / xc.z() + sc.K(0, 2),
                        sc.K(1, 1) * xc.y() / xc.z() + sc.K(1, 2));
    }
    sc.imagePoints[7].y += 1.95;
    cv::resection::RansacParams p;
    p.threshold = 2.0;
    const SolverRun r = runOurs(sc, p);
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(contractViolations(sc, r, p.threshold), "") << "skew " << sc.K(0, 1) << " px";
    // Point 7 (1.95 px off) is an inlier, so the refined pose is the minimiser of the Cauchy loss
    // (scale 4 px = 2 threshold) of all 60 points, not the truth. OpenCV's camera model has no
    // skew (cv::solvePnPRefineLM cannot serve), so check optimality directly: the pixel loss
    // through the skewed K does not decrease when the pose moves by 1e-6 along any of its six
    // parameters.
    ASSERT_EQ(r.inliers.size(), sc.objectPoints.size());
    auto cost = [&](const Eigen::Vector3d& rv, const Eigen::Vector3d& tv) {
        const Eigen::Matrix3d R = rotationFromRvec(rv);
        double c = 0.0;
        for (size_t i = 0; i < sc.objectPoints.size(); ++i)
        {
            const cv::Point3d& P = sc.objectPoints[i];
            const Eigen::Vector3d xc = R * Eigen::Vector3d(P.x, P.y, P.z) + tv;
            const double u =
                sc.K(0, 0) * xc.x() / xc.z() + sc.K(0, 1) * xc.y() / xc.z() + sc.K(0, 2);
            const double v = sc.K(1, 1) * xc.y() / xc.z() + sc.K(1, 2);
            const double e2 = (u - sc.imagePoints[i].x) * (u - sc.imagePoints[i].x) +
                              (v - sc.imagePoints[i].y) * (v - sc.imagePoints[i].y);
            c += 16.0 * std::log1p(e2 / 16.0);  // c^2 log(1 + e^2 / c^2) at c = 4 px
        }
        return c;
    };
    const double c0 = cost(r.rvec, r.tvec);
    EXPECT_LT(cost(Eigen::Vector3d(sc.rvec()[0], sc.rvec()[1], sc.rvec()[2]), sc.t),
              16.0 * std::log1p(1.95 * 1.96 / 16.0));
    for (int k = 0; k < 6; ++k)
        for (double h : {1e-6, -1e-6})
        {
            Eigen::Vector3d rv = r.rvec, tv = r.tvec;
            (k < 3 ? rv : tv)[k % 3] += h;
            EXPECT_GE(cost(rv, tv), c0 * (1.0 - 1e-9)) << "parameter " << k << " step " << h;
        }
}

TEST(PnPRansacInput, FloatDoubleAndLayoutsAgree)
{
    const PnPScene sc = makePnPScene(sweepSpec(0.5, 2));
    const int n = static_cast<int>(sc.objectPoints.size());
    // The scene rounded to float; its double copy holds exactly the same numbers.
    std::vector<cv::Point3f> Xf(sc.objectPoints.begin(), sc.objectPoints.end());
    std::vector<cv::Point2f> xf(sc.imagePoints.begin(), sc.imagePoints.end());
    std::vector<cv::Point3d> Xd(Xf.begin(), Xf.end());
    std::vector<cv::Point2d> xd(xf.begin(), xf.end());
    const cv::Mat Xd_nx3 = cv::Mat(Xd).reshape(1, n).clone(),
                  xd_nx2 = cv::Mat(xd).reshape(1, n).clone();
    const cv::Mat Xf_nx3 = cv::Mat(Xf).reshape(1, n).clone(),
                  xf_nx2 = cv::Mat(xf).reshape(1, n).clone();
    const cv::Mat Xd_1xn = cv::Mat(Xd).reshape(3, 1).clone(),
                  xd_1xn = cv::Mat(xd).reshape(2, 1).clone();
    cv::Mat K32;
    cv::Mat(sc.K).convertTo(K32, CV_32F);  // 800, 320, 240 are exact in float
    const cv::resection::RansacParams p = sweepParams(4);

    RawOutput ref;
    ref.ok = cv::resection::solvePnPRansac(Xd, xd, sc.K, cv::noArray(), ref.rvec, ref.tvec,
                                           ref.inliers, p, ref.report);
    ASSERT_TRUE(ref.ok);
    EXPECT_EQ(ref.rvec.type(), CV_64F);
    EXPECT_EQ(ref.rvec.rows * ref.rvec.cols, 3);
    EXPECT_EQ(ref.inliers.type(), CV_32S);
    EXPECT_EQ(ref.inliers.cols, 1);
    struct Layout
    {
        const char* name;
        cv::Mat X, x, K;
    };
    const Layout layouts[] = {
        {"vector<Point3f>/<Point2f>", cv::Mat(Xf), cv::Mat(xf), cv::Mat(sc.K)},
        {"Nx3 / Nx2 CV_64F", Xd_nx3, xd_nx2, cv::Mat(sc.K)},
        {"Nx3 / Nx2 CV_32F", Xf_nx3, xf_nx2, cv::Mat(sc.K)},
        {"1xN 3-ch / 2-ch CV_64F", Xd_1xn, xd_1xn, cv::Mat(sc.K)},
        {"Nx3 CV_32F points, Nx2 CV_64F pixels, CV_32F K", Xf_nx3, xd_nx2, K32},
    };
    for (const Layout& l : layouts)
    {
        RawOutput o;
        o.ok = cv::resection::solvePnPRansac(l.X, l.x, l.K, cv::noArray(), o.rvec, o.tvec,
                                             o.inliers, p, o.report);
        expectIdentical(ref, o, l.name);
    }
    // The std::vector<Point3f> inputs directly (not through a Mat header), and float outputs.
    {
        cv::Mat_<float> rvec32, tvec32;
        std::vector<int> inl;
        ASSERT_TRUE(
            cv::resection::solvePnPRansac(Xf, xf, sc.K, cv::noArray(), rvec32, tvec32, inl, p));
        EXPECT_EQ(rvec32.type(), CV_32F);
        cv::Mat r64;
        ref.rvec.convertTo(r64, CV_32F);
        EXPECT_TRUE(bitwiseEqual(r64, cv::Mat(rvec32).reshape(1, 3))) << "CV_32F rvec";
        EXPECT_EQ(indicesFrom(ref.inliers), inl);
    }
    // And the unrounded double scene is within noise of the float one.
    const SolverRun full = runOurs(sc, p);
    ASSERT_TRUE(full.ok);
    EXPECT_LT(
        rotationAngleBetween(rotationFromRvec(full.rvec), rotationFromRvec(eigenVector3(ref.rvec))),
        1e-5);
}

TEST(PnPRansacInput, InliersAsVectorAndAsMat)
{
    const PnPScene sc = makePnPScene(sweepSpec(0.4, 6));
    const cv::resection::RansacParams p = sweepParams(3);
    cv::Mat r1, t1, r2, t2, inlMat;
    std::vector<int> inlVec;
    ASSERT_TRUE(cv::resection::solvePnPRansac(sc.objectPoints, sc.imagePoints, sc.K, cv::noArray(),
                                              r1, t1, inlVec, p));
    ASSERT_TRUE(cv::resection::solvePnPRansac(sc.objectPoints, sc.imagePoints, sc.K, cv::noArray(),
                                              r2, t2, inlMat, p));
    EXPECT_EQ(inlMat.type(), CV_32S);
    EXPECT_EQ(inlMat.cols, 1);
    EXPECT_EQ(inlMat.rows, static_cast<int>(inlVec.size()));
    EXPECT_EQ(indicesFrom(inlMat), inlVec);
    EXPECT_TRUE(std::is_sorted(inlVec.begin(), inlVec.end()));
    EXPECT_TRUE(std::adjacent_find(inlVec.begin(), inlVec.end()) == inlVec.end());
    EXPECT_TRUE(bitwiseEqual(r1, r2));
    EXPECT_TRUE(bitwiseEqual(t1, t2));
    // Without inliers and without a report: the same pose.
    cv::Mat r3, t3;
    ASSERT_TRUE(cv::resection::solvePnPRansac(sc.objectPoints, sc.imagePoints, sc.K, cv::noArray(),
                                              r3, t3, cv::noArray(), p));
    EXPECT_TRUE(bitwiseEqual(r1, r3));
    EXPECT_TRUE(bitwiseEqual(t1, t3));
}

TEST(PnPRansacReport, ReportMatchesTheReturnedPose)
{
    for (int score : {cv::resection::RANSAC_SCORE_MSAC, cv::resection::RANSAC_SCORE_INLIER_COUNT})
        for (double ratio : {0.25, 0.75})
            for (double threshold : {1.0, 2.0, 4.0})
            {
                SceneSpec spec = sweepSpec(ratio, 9);
                spec.points = 500;
                spec.noise = 0.5;
                const PnPScene sc = makePnPScene(spec);
                cv::resection::RansacParams p = sweepParams(11);
                p.threshold = threshold;
                p.score = score;
                const SolverRun r = runOurs(sc, p);
                ASSERT_TRUE(r.ok) << reproduction(sc, p);
                EXPECT_EQ(contractViolations(sc, r, threshold), "") << reproduction(sc, p);
                EXPECT_GE(r.report.iterations, 1);
                EXPECT_LE(r.report.iterations, p.maxIterations);
                EXPECT_GE(r.report.modelsScored, 1);
                EXPECT_LE(r.report.degenerateSamples, r.report.iterations);
                EXPECT_GT(r.report.rmsError, 0.0);
                EXPECT_LE(r.report.rmsError, threshold);
                EXPECT_EQ(r.report.stopReason, cv::resection::RANSAC_STOP_CONFIDENCE)
                    << reproduction(sc, p);
                EXPECT_GE(r.report.inlierCount, r.report.minimumSupport) << reproduction(sc, p);
            }
}

TEST(PnPRansacReport, MaxIterationsCapsTheSamples)
{
    const PnPScene sc = makePnPScene(sweepSpec(0.1, 0));
    cv::resection::RansacParams p = sweepParams(0);
    p.maxIterations = 500;
    cv::resection::RansacReport rep;
    cv::Mat rvec, tvec;
    cv::resection::solvePnPRansac(sc.objectPoints, sc.imagePoints, sc.K, cv::noArray(), rvec, tvec,
                                  cv::noArray(), p, rep);
    EXPECT_EQ(rep.iterations, 500);  // w = 0.1 needs ~6,900: the cap stops it
    EXPECT_EQ(rep.stopReason, cv::resection::RANSAC_STOP_MAX_ITERATIONS);
    // And the Fischler-Bolles bound stops a clean scene early.
    const PnPScene clean = makePnPScene(sweepSpec(0.9, 0));
    cv::resection::solvePnPRansac(clean.objectPoints, clean.imagePoints, clean.K, cv::noArray(),
                                  rvec, tvec, cv::noArray(), sweepParams(0), rep);
    EXPECT_TRUE(rep.success);
    EXPECT_LE(rep.iterations, 30);  // k = log(0.001) / log(1 - 0.999 * 0.9^3) = 6
    EXPECT_EQ(rep.stopReason, cv::resection::RANSAC_STOP_CONFIDENCE);
    EXPECT_GE(rep.inlierCount, rep.minimumSupport);
}

}  // namespace
