// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Relative orientation: time per call on the same 200 Volume pairs of test/common/stereo_pairs.hpp
// (0.5 px noise, rotations +-30 degrees, the 45 mm camera), for N = 8, 12, 50 and 200
// correspondences (the benchmark argument), cycled: one call per benchmark iteration.
//
//  BM_Core_LinearStep          core::solveLinear: Hartley normalisation, the SVD of X (Householder QR
//                              to 9 x 9, one-sided Jacobi preconditioned by eig(R^T R)), all nine
//                              eigenvectors mapped back and their eigenvalues (eq. 9).
//  BM_Core_LinearStepLiteral   core::solveLinear as eq. 9 is printed: eig(X^T X), no normalisation.
//  BM_Core_Full                core::solveRelativeOrientation: linear step, every candidate under Th,
//                              eqs. 15-23, refinement, cheirality, merging (the whole method).
//  BM_Entry_RelativeOrientation cv::resection::relativeOrientation: std::vector<Point2d> pixels,
//                              Matx33d K, std::vector<RelativeOrientation> output reused.
//  BM_OpenGV_Eightpt           opengv::relative_pose::eightpt (its adapter and unit bearings built
//                              once, outside the timing). Only with OpenGV.
//  BM_OpenCV_FindFundamental8  cv::findFundamentalMat(points1, points2, FM_8POINT) on the pixels.
//  BM_OpenCV_EssentialRecover  cv::findEssentialMat(points1, points2, K) (RANSAC, 0.999, 1 px) +
//                              cv::recoverPose, cv::setRNGSeed(0) first: OpenCV's answer to the same
//                              question (N >= 8 here).
//  BM_Ransac_*                 100 points, 30 % outliers, threshold 1 px: findRelativeOrientation
//                              (seed 0) and findEssentialMat RANSAC + recoverPose, USAC_DEFAULT +
//                              recoverPose.
//  BM_Ransac_*/points:P/outliers:O  the same at P = 200 correspondences and O = 10, 30, 60, 70 %
//                              outliers (0.5 px, 1 px, confidence 0.999), against findEssentialMat
//                              RANSAC, USAC_DEFAULT and USAC_ACCURATE + recoverPose. Both sides get
//                              the same cap of kRowMaxSamples samples (never reached: the
//                              confidence stops every side) and no minimum count. Counters, from
//                              one untimed pass over 50 of the pairs: success (rotation < 1 degree,
//                              base < 5 degrees), median rotation error (degrees; pi for a
//                              failure), and for ours the samples drawn, models scored and the
//                              CPU time per sample drawn (us). After the ratios of perf/peers.json
//                              the ratios ours / peer of these rows are printed.
// After the table the ratios of perf/peers.json (program perf_relative_orientation) are printed
// from the median CPU time per iteration (less disturbed than the real time on a shared machine):
// linear step / OpenGV eightpt (the target is <= 1), and the others beside their peers.
// Under AddressSanitizer the top-level CMakeLists.txt keeps Eigen's malloc (OpenGV's ABI).
#include <benchmark/benchmark.h>

#include "ratio_reporter.hpp"

#include <Eigen/Core>

#include <opencv2/calib3d.hpp>

#if RESECTION_PERF_HAVE_OPENGV
#include <opengv/relative_pose/CentralRelativeAdapter.hpp>
#include <opengv/relative_pose/methods.hpp>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/eigen.hpp>

#include "opencv2/resection/relative_orientation.hpp"
#include "relative_orientation_core.hpp"
#include "stereo_pairs.hpp"

namespace {

using namespace resection_test::stereo;
namespace rs = cv::resection;
namespace core = cv::resection::core;

constexpr std::uint64_t kSeed = 19930622u;  // the tests' seed, rotest::kSeed
constexpr size_t kPairs = 200;
constexpr int kRowPoints = 200;                   // the RANSAC rows of issue 14, part 4
constexpr int kRowOutliers[] = {10, 30, 60, 70};  // percent
constexpr int kRowMaxSamples = 1000000;           // cap of both sides: the confidence decides
constexpr size_t kRowAccuracyPairs = 50;          // pairs of the untimed pass of the counters

// Everything the solvers read for one point count, precomputed once; immutable afterwards.
struct Problems
{
    int points = 0;
    std::vector<std::vector<Eigen::Vector2d>> x1, x2;  // normalised photogrammetric (kernels)
    std::vector<std::vector<cv::Point2d>> p1, p2;      // pixels (cv:: entries)
    std::vector<Eigen::Matrix3d> R;                    // truth, x2 = R x1 + t
    std::vector<Eigen::Vector3d> t;
    cv::Matx33d K;
#if RESECTION_PERF_HAVE_OPENGV
    std::vector<opengv::bearingVectors_t> b1, b2;
    std::vector<std::unique_ptr<opengv::relative_pose::CentralRelativeAdapter>> adapters;
#endif
    core::PipelineOptions options;

    Problems(int n, double outliers) : points(n)
    {
        PairOptions o;
        o.points = n;
        o.noisePx = 0.5;
        o.outlierFraction = outliers;
#if RESECTION_PERF_HAVE_OPENGV
        b1.resize(kPairs);  // sized up front: the adapters keep references into them
        b2.resize(kPairs);
#endif
        for (size_t i = 0; i < kPairs; ++i)
        {
            const StereoPair sp = makePair(o, kSeed + 100, i);
            K = sp.K();
            std::vector<Eigen::Vector2d> a, b;
            for (int k = 0; k < sp.size(); ++k)
            {
                a.push_back(sp.x1[k] / sp.c());
                b.push_back(sp.x2[k] / sp.c());
            }
            x1.push_back(a);
            x2.push_back(b);
            p1.push_back(sp.pixels1());
            p2.push_back(sp.pixels2());
            R.push_back(sp.R);
            t.push_back(sp.t);
#if RESECTION_PERF_HAVE_OPENGV
            for (const Eigen::Vector3d& v : sp.bearings(1))
                b1[i].push_back(v);
            for (const Eigen::Vector3d& v : sp.bearings(2))
                b2[i].push_back(v);
            adapters.push_back(
                std::make_unique<opengv::relative_pose::CentralRelativeAdapter>(b1[i], b2[i]));
#endif
        }
        // The options of relativeOrientation for this camera (pixels as image units).
        const double f = K(0, 0);
        options.residual.sx1 = options.residual.sy1 = options.residual.sx2 = options.residual.sy2 =
            f;
        options.residual.c = f;
    }
};

const Problems& problems(int n)
{
    static const std::map<int, std::shared_ptr<const Problems>> all = [] {
        std::map<int, std::shared_ptr<const Problems>> m;
        for (int n : {8, 12, 50, 200})
            m[n] = std::make_shared<const Problems>(n, 0.0);
        m[-100] = std::make_shared<const Problems>(100, 0.3);  // the RANSAC set
        for (int o : kRowOutliers)                             // the RANSAC rows: key -(1000 P + O)
            m[-(1000 * kRowPoints + o)] = std::make_shared<const Problems>(kRowPoints, 0.01 * o);
        return m;
    }();
    return *all.at(n);
}

void linearStep(benchmark::State& state, const core::LinearOptions& opt)
{
    const Problems& p = problems(static_cast<int>(state.range(0)));
    core::LinearSolution lin;
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(
            core::solveLinear(p.x1[i].data(), p.x2[i].data(), nullptr, p.points, opt, lin));
        benchmark::DoNotOptimize(lin.lambda);
        if (++i == kPairs)
            i = 0;
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_Core_LinearStep(benchmark::State& state) { linearStep(state, core::LinearOptions()); }

void BM_Core_LinearStepLiteral(benchmark::State& state)
{
    core::LinearOptions opt;
    opt.svd = false;
    opt.hartley = false;
    linearStep(state, opt);
}

void BM_Core_Full(benchmark::State& state)
{
    const Problems& p = problems(static_cast<int>(state.range(0)));
    core::PipelineResult result;
    size_t i = 0;
    long long solutions = 0;
    for (auto _ : state)
    {
        core::solveRelativeOrientation(p.x1[i].data(), p.x2[i].data(), p.points, p.options, result);
        solutions += static_cast<long long>(result.solutions.size());
        benchmark::DoNotOptimize(result.solutions.data());
        if (++i == kPairs)
            i = 0;
    }
    state.counters["solutions"] =
        benchmark::Counter(static_cast<double>(solutions), benchmark::Counter::kAvgIterations);
}

void BM_Entry_RelativeOrientation(benchmark::State& state)
{
    const Problems& p = problems(static_cast<int>(state.range(0)));
    std::vector<rs::RelativeOrientation> sols;
    size_t i = 0;
    for (auto _ : state)
    {
        rs::relativeOrientation(p.p1[i], p.p2[i], p.K, cv::noArray(), p.K, cv::noArray(), sols);
        benchmark::DoNotOptimize(sols.data());
        if (++i == kPairs)
            i = 0;
    }
}

#if RESECTION_PERF_HAVE_OPENGV
void BM_OpenGV_Eightpt(benchmark::State& state)
{
    const Problems& p = problems(static_cast<int>(state.range(0)));
    size_t i = 0;
    for (auto _ : state)
    {
        const opengv::essential_t E = opengv::relative_pose::eightpt(*p.adapters[i]);
        benchmark::DoNotOptimize(E.data());
        if (++i == kPairs)
            i = 0;
    }
}
BENCHMARK(BM_OpenGV_Eightpt)->Arg(8)->Arg(12)->Arg(50)->Arg(200)->Unit(benchmark::kMicrosecond);
#endif

void BM_OpenCV_FindFundamental8(benchmark::State& state)
{
    const Problems& p = problems(static_cast<int>(state.range(0)));
    size_t i = 0;
    for (auto _ : state)
    {
        const cv::Mat F = cv::findFundamentalMat(p.p1[i], p.p2[i], cv::FM_8POINT);
        benchmark::DoNotOptimize(F.data);
        if (++i == kPairs)
            i = 0;
    }
}

void essentialRecover(benchmark::State& state, const Problems& p, int method)
{
    size_t i = 0;
    cv::Mat R, t, mask;
    for (auto _ : state)
    {
        cv::setRNGSeed(0);
        const cv::Mat E =
            cv::findEssentialMat(p.p1[i], p.p2[i], cv::Mat(p.K), method, 0.999, 1.0, mask);
        if (E.rows == 3)
            cv::recoverPose(E, p.p1[i], p.p2[i], cv::Mat(p.K), R, t, mask);
        benchmark::DoNotOptimize(R.data);
        if (++i == kPairs)
            i = 0;
    }
}

void BM_OpenCV_EssentialRecover(benchmark::State& state)
{
    essentialRecover(state, problems(static_cast<int>(state.range(0))), cv::RANSAC);
}

void BM_Ransac_FindRelativeOrientation(benchmark::State& state)
{
    const Problems& p = problems(-100);
    size_t i = 0;
    cv::Mat R, t;
    std::vector<int> inliers;
    rs::RelativeOrientation ro;
    rs::RansacParams params;
    params.threshold = 1.0;
    for (auto _ : state)
    {
        rs::findRelativeOrientation(p.p1[i], p.p2[i], p.K, cv::noArray(), p.K, cv::noArray(), R, t,
                                    ro, inliers, params);
        benchmark::DoNotOptimize(R.data);
        if (++i == kPairs)
            i = 0;
    }
}

void BM_Ransac_OpenCV_EssentialRansac(benchmark::State& state)
{
    essentialRecover(state, problems(-100), cv::RANSAC);
}

void BM_Ransac_OpenCV_EssentialUsac(benchmark::State& state)
{
    essentialRecover(state, problems(-100), cv::USAC_DEFAULT);
}

// ---- the RANSAC rows (points:200/outliers:O) ----------------------------------------------------

const Problems& rowProblems(int outliersPercent)
{
    return problems(-(1000 * kRowPoints + outliersPercent));
}

// Rotation error (degrees) and base error (degrees) of an estimate against pair i's truth; pi
// (180 degrees) when there is no estimate.
void poseErrors(const Problems& p, size_t i, const cv::Mat& R, const cv::Mat& t, double& rotation,
                double& base)
{
    rotation = base = 180.0;
    if (R.rows != 3 || R.cols != 3 || t.total() != 3)
        return;
    Eigen::Matrix3d Re;
    Eigen::Vector3d te;
    cv::Mat R64, t64;
    R.convertTo(R64, CV_64F);
    t.reshape(1, 3).convertTo(t64, CV_64F);
    cv::cv2eigen(R64, Re);
    cv::cv2eigen(t64, te);
    const Eigen::AngleAxisd d(Re.transpose() * p.R[i]);
    rotation = std::abs(d.angle()) * 180.0 / M_PI;
    base = std::atan2(te.cross(p.t[i]).norm(), te.dot(p.t[i])) * 180.0 / M_PI;
}

// Success rate and median rotation error over the 200 pairs (the counters of a row).
struct RowAccuracy
{
    int ok = 0;
    std::vector<double> rotation;
    void add(double rot, double base)
    {
        ok += rot < 1.0 && base < 5.0 ? 1 : 0;
        rotation.push_back(rot);
    }
    void write(benchmark::State& state) const
    {
        std::vector<double> r = rotation;
        std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2), r.end());
        state.counters["success"] = static_cast<double>(ok) / static_cast<double>(rotation.size());
        state.counters["median_rot_deg"] = r[r.size() / 2];
    }
};

rs::RansacParams rowParams()
{
    rs::RansacParams params;
    params.threshold = 1.0;
    params.confidence = 0.999;
    params.maxIterations = kRowMaxSamples;
    return params;
}

void ransacRowOurs(benchmark::State& state, int outliersPercent)
{
    const Problems& p = rowProblems(outliersPercent);
    const rs::RansacParams params = rowParams();
    cv::Mat R, t;
    std::vector<int> inliers;
    rs::RelativeOrientation ro;
    rs::RansacReport report;
    RowAccuracy acc;
    double samples = 0.0, scored = 0.0, seconds = 0.0;
    for (size_t i = 0; i < kRowAccuracyPairs; ++i)  // untimed: the counters
    {
        const std::clock_t c0 = std::clock();
        const bool ok = rs::findRelativeOrientation(p.p1[i], p.p2[i], p.K, cv::noArray(), p.K,
                                                    cv::noArray(), R, t, ro, inliers, params,
                                                    rs::RelativeOrientationParams(), report);
        seconds += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
        double rot, base;
        poseErrors(p, i, ok ? R : cv::Mat(), ok ? t : cv::Mat(), rot, base);
        acc.add(rot, base);
        samples += report.iterations;
        scored += report.modelsScored;
    }
    size_t i = 0;
    for (auto _ : state)
    {
        rs::findRelativeOrientation(p.p1[i], p.p2[i], p.K, cv::noArray(), p.K, cv::noArray(), R, t,
                                    ro, inliers, params);
        benchmark::DoNotOptimize(R.data);
        if (++i == kPairs)
            i = 0;
    }
    acc.write(state);
    state.counters["samples"] = samples / kRowAccuracyPairs;
    state.counters["models_scored"] = scored / kRowAccuracyPairs;
    state.counters["us_per_sample"] = 1e6 * seconds / std::max(1.0, samples);
}

void ransacRowPeer(benchmark::State& state, int outliersPercent, int method)
{
    const Problems& p = rowProblems(outliersPercent);
    cv::Mat R, t, mask;
    RowAccuracy acc;
    auto run = [&](size_t i) {
        cv::setRNGSeed(0);
        const cv::Mat E = cv::findEssentialMat(p.p1[i], p.p2[i], cv::Mat(p.K), method, 0.999, 1.0,
                                               kRowMaxSamples, mask);
        if (E.rows != 3 || E.cols != 3)
            return false;  // no model, or several stacked (none chosen)
        cv::recoverPose(E, p.p1[i], p.p2[i], cv::Mat(p.K), R, t, mask);
        return true;
    };
    for (size_t i = 0; i < kRowAccuracyPairs; ++i)  // untimed: the counters
    {
        const bool ok = run(i);
        double rot, base;
        poseErrors(p, i, ok ? R : cv::Mat(), ok ? t : cv::Mat(), rot, base);
        acc.add(rot, base);
    }
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(run(i));
        if (++i == kPairs)
            i = 0;
    }
    acc.write(state);
}

struct RowPeer
{
    const char* name;
    int method;
};
constexpr RowPeer kRowPeers[] = {{"BM_Ransac_OpenCV_EssentialRansac", cv::RANSAC},
                                 {"BM_Ransac_OpenCV_EssentialUsac", cv::USAC_DEFAULT},
                                 {"BM_Ransac_OpenCV_EssentialUsacAccurate", cv::USAC_ACCURATE}};

std::string rowName(const char* base, int outliersPercent)
{
    return std::string(base) + "/points:" + std::to_string(kRowPoints) +
           "/outliers:" + std::to_string(outliersPercent);
}

void registerRansacRows()
{
    for (int o : kRowOutliers)
    {
        benchmark::RegisterBenchmark(rowName("BM_Ransac_FindRelativeOrientation", o).c_str(),
                                     [o](benchmark::State& s) { ransacRowOurs(s, o); })
            ->Unit(benchmark::kMillisecond);
        for (const RowPeer& peer : kRowPeers)
        {
            const int method = peer.method;
            benchmark::RegisterBenchmark(rowName(peer.name, o).c_str(), [o, method](
                                                                            benchmark::State& s) {
                ransacRowPeer(s, o, method);
            })->Unit(benchmark::kMillisecond);
        }
    }
}

// ours / peer for every row that ran, from the median CPU times.
void printRowRatios(const resection_perf::RatioReporter& reporter)
{
    for (int o : kRowOutliers)
        for (const RowPeer& peer : kRowPeers)
        {
            const double a = reporter.nanoseconds(rowName("BM_Ransac_FindRelativeOrientation", o));
            const double b = reporter.nanoseconds(rowName(peer.name, o));
            if (a > 0.0 && b > 0.0)
                std::printf(
                    "ratio relative RANSAC %d pts %d%%: findRelativeOrientation / %s "
                    "%8.4f  (%s / %s)\n",
                    kRowPoints, o, peer.name + 17, a / b, resection_perf::formatTime(a).c_str(),
                    resection_perf::formatTime(b).c_str());
        }
}

#define RELATIVE_SIZES Arg(8)->Arg(12)->Arg(50)->Arg(200)
BENCHMARK(BM_Core_LinearStep)->RELATIVE_SIZES->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Core_LinearStepLiteral)->RELATIVE_SIZES->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OpenCV_FindFundamental8)->RELATIVE_SIZES->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Core_Full)->RELATIVE_SIZES->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Entry_RelativeOrientation)->RELATIVE_SIZES->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OpenCV_EssentialRecover)->RELATIVE_SIZES->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ransac_FindRelativeOrientation)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Ransac_OpenCV_EssentialRansac)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Ransac_OpenCV_EssentialUsac)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv)
{
    // Generate every instance and adapter before timing.
    return resection_perf::runMain(
        argc, argv, "perf_relative_orientation",
        [] {
            (void)problems(8);
            registerRansacRows();
        },
        printRowRatios);
}
