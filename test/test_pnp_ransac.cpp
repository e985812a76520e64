// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The robust pose: cv::resection::solvePnPRansac (Zeng-Wang P3P in the Fischler-Bolles
// RANSAC engine of src/ransac.hpp) on the seeded scenes of test/common/pnp_scenes.hpp (3,000
// points, 0.15 px Gaussian noise on the inliers, outliers uniform in the 640 x 480 image), and the
// same scenes through cv::solvePnPRansac (SOLVEPNP_P3P, SOLVEPNP_AP3P, the UsacParams overload with
// its default method) and OpenGV's sac::Ransac<AbsolutePoseSacProblem> (KNEIP): ours alone on
// the sweep, and the cross-check. Determinism, the options and the report are tested in
// test_pnp_ransac_options.cpp; bad input, no pose and the layouts in test_pnp_ransac_input.cpp.
//
// The settings of the sweep, the same for every solver compared (kThreshold etc. in
// test/common/pnp_ransac_checks.hpp):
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
#include <opencv2/resection/pnp_ransac.hpp>

#include <opengv/absolute_pose/CentralAbsoluteAdapter.hpp>
#include <opengv/sac/Ransac.hpp>
#include <opengv/sac_problems/absolute_pose/AbsolutePoseSacProblem.hpp>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "pnp_ransac_checks.hpp"
#include "pnp_scenes.hpp"

namespace {

using namespace resection_test;
using namespace pnptest;

constexpr double kSuccessRotation = 1e-3;  // rad

const std::vector<double> kRatios = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
constexpr int kSeedsPerRatio = kSanitized ? 4 : 20;
constexpr int kSlowPeerSeeds = kSanitized ? 1 : 2;  // cv P3P/AP3P and OpenGV at ratio 0.1 only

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

// ---- the peers ----------------------------------------------------------------------------------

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

}  // namespace
