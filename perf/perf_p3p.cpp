// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Time per P3P solve on 1,000 noise-free General instances of test/common/p3p_instances.hpp (the
// same generator and seed as test/test_p3p_random.cpp), cycled: one call per benchmark iteration.
//
//  BM_Core_ZengWang           core::solveP3PZengWang: unit bearings precomputed, the output vector
//                             reserved before the loop and cleared in it (no allocation).
//  BM_Core_ZengWangApproximate core::solveP3PZengWangApproximate, the same way (the near-roots of
//                             eq. 21 and their least-squares solutions on top of the exact ones).
//  BM_Entry_ResectionSolveP3P cv::resection::solveP3P: std::vector<Point3d> / <Point2d> pixels,
//                             Matx33d K, no distortion, std::vector<Mat> outputs declared outside
//                             the loop (their buffers are reused, as for cv::solveP3P).
//  BM_Entry_SpaceResection    cv::resection::spaceResection: the same points in photogrammetric
//                             image coordinates (x right, y up, f = fx), the ExteriorOrientation
//                             output vector reused.
//  BM_OpenCV_SolveP3P_P3P     cv::solveP3P(..., SOLVEPNP_P3P), the inputs and outputs of the entry.
//  BM_OpenCV_SolveP3P_AP3P    cv::solveP3P(..., SOLVEPNP_AP3P), the same inputs and outputs.
//  BM_OpenGV_Kneip / _Gao     opengv::absolute_pose::p3p_kneip / p3p_gao: the CentralAbsoluteAdapter
//                             of every instance (and its unit bearings and points) is built once,
//                             outside the timing; the timed call includes OpenGV's own allocation
//                             of the returned std::vector of transformations. Only with OpenGV.
// Counter `solutions`: solutions returned per call. After the table the ratios of perf/peers.json
// (program perf_p3p) are printed from the median CPU time per iteration: see ratio_reporter.hpp.
// Under AddressSanitizer the top-level CMakeLists.txt keeps Eigen's malloc (OpenGV's ABI).
#include <benchmark/benchmark.h>

#include "ratio_reporter.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/resection.hpp>

#if RESECTION_PERF_HAVE_OPENGV
#include <opengv/absolute_pose/CentralAbsoluteAdapter.hpp>
#include <opengv/absolute_pose/methods.hpp>
#endif

#include <cstdint>
#include <memory>
#include <vector>

#include "p3p_core.hpp"
#include "p3p_instances.hpp"

namespace {

constexpr std::uint64_t kSeed = 20240611u;  // the tests' seed, p3ptest::kSeed
constexpr size_t kInstances = 1000;

// Everything the solvers read, precomputed once; immutable after construction.
struct Problems
{
    std::vector<Eigen::Matrix3d> objectPoints, bearings;  // columns, for the kernel
    std::vector<std::vector<cv::Point3d>> objectCv;
    std::vector<std::vector<cv::Point2d>> pixels, photogrammetric;
    std::vector<cv::Matx33d> K;
#if RESECTION_PERF_HAVE_OPENGV
    std::vector<opengv::bearingVectors_t> gvBearings;
    std::vector<opengv::points_t> gvPoints;
    std::vector<std::unique_ptr<opengv::absolute_pose::CentralAbsoluteAdapter>> adapters;
#endif

    Problems()
    {
#if RESECTION_PERF_HAVE_OPENGV
        gvBearings.resize(kInstances);  // sized up front: the adapters keep references into them
        gvPoints.resize(kInstances);
#endif
        for (size_t i = 0; i < kInstances; ++i)
        {
            const resection_test::Instance in =
                resection_test::makeInstance(resection_test::Family::General, kSeed, i);
            objectPoints.push_back(in.objectPoints3());
            bearings.push_back(in.bearings3());
            objectCv.push_back(resection_test::objectPointsCv(in));
            pixels.push_back(resection_test::imagePointsCv(in));
            K.push_back(resection_test::cameraMatrixCv(in));
            CV_Assert(in.K(0, 0) == in.K(1, 1));  // photogrammetric coordinates need fx = fy
            photogrammetric.emplace_back();
            for (int k = 0; k < 3; ++k)
                photogrammetric.back().push_back(resection_test::photogrammetricImagePoint(in, k));
#if RESECTION_PERF_HAVE_OPENGV
            for (int k = 0; k < 3; ++k)
            {
                gvBearings[i].push_back(in.bearings.col(k));
                gvPoints[i].push_back(in.X.col(k));
            }
            adapters.push_back(std::make_unique<opengv::absolute_pose::CentralAbsoluteAdapter>(
                gvBearings[i], gvPoints[i]));
#endif
        }
    }
};

const Problems& problems()
{
    static const Problems p;  // built on first use, before any timing starts (see main)
    return p;
}

// The timing loop every benchmark shares: solve(i) solves instance i and returns its number of
// solutions; the instances are cycled.
template <typename Solve>
void cycle(benchmark::State& state, Solve&& solve)
{
    size_t i = 0;
    long long total = 0;
    for (auto _ : state)
    {
        total += solve(i);
        benchmark::ClobberMemory();
        if (++i == kInstances)
            i = 0;
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["solutions"] =
        benchmark::Counter(static_cast<double>(total), benchmark::Counter::kAvgIterations);
}

void BM_Core_ZengWang(benchmark::State& state)
{
    const Problems& p = problems();
    std::vector<cv::resection::core::P3PSolution> solutions;
    solutions.reserve(16);
    cycle(state, [&](size_t i) {
        solutions.clear();
        const int n =
            cv::resection::core::solveP3PZengWang(p.objectPoints[i], p.bearings[i], solutions);
        benchmark::DoNotOptimize(solutions.data());
        return n;
    });
}

// The kernel with the approximate solutions (default P3PParams::maxRayError) on the same
// noise-free instances: the cost of asking for them when there is nothing to recover.
void BM_Core_ZengWangApproximate(benchmark::State& state)
{
    const Problems& p = problems();
    std::vector<cv::resection::core::P3PSolution> solutions;
    solutions.reserve(16);
    const double maxRayError = cv::resection::P3PParams().maxRayError;
    cycle(state, [&](size_t i) {
        solutions.clear();
        const int n = cv::resection::core::solveP3PZengWangApproximate(
            p.objectPoints[i], p.bearings[i], maxRayError, solutions);
        benchmark::DoNotOptimize(solutions.data());
        return n;
    });
}

// cv::resection::solveP3P (flags < 0) or cv::solveP3P(flags), the same inputs and outputs.
void runSolveP3P(benchmark::State& state, int flags)
{
    const Problems& p = problems();
    std::vector<cv::Mat> rvecs, tvecs;
    cycle(state, [&](size_t i) {
        const int n = flags < 0 ? cv::resection::solveP3P(p.objectCv[i], p.pixels[i], p.K[i],
                                                          cv::noArray(), rvecs, tvecs)
                                : cv::solveP3P(p.objectCv[i], p.pixels[i], p.K[i], cv::noArray(),
                                               rvecs, tvecs, flags);
        benchmark::DoNotOptimize(rvecs.data());
        benchmark::DoNotOptimize(tvecs.data());
        return n;
    });
}

void BM_Entry_ResectionSolveP3P(benchmark::State& state) { runSolveP3P(state, -1); }
void BM_OpenCV_SolveP3P_P3P(benchmark::State& state) { runSolveP3P(state, cv::SOLVEPNP_P3P); }
void BM_OpenCV_SolveP3P_AP3P(benchmark::State& state) { runSolveP3P(state, cv::SOLVEPNP_AP3P); }

void BM_Entry_SpaceResection(benchmark::State& state)
{
    const Problems& p = problems();
    std::vector<cv::resection::ExteriorOrientation> solutions;
    cycle(state, [&](size_t i) {
        const int n = cv::resection::spaceResection(p.objectCv[i], p.photogrammetric[i],
                                                    p.K[i](0, 0), solutions);
        benchmark::DoNotOptimize(solutions.data());
        return n;
    });
}

BENCHMARK(BM_Core_ZengWang)->Unit(benchmark::kNanosecond);
BENCHMARK(BM_Core_ZengWangApproximate)->Unit(benchmark::kNanosecond);
BENCHMARK(BM_Entry_ResectionSolveP3P)->Unit(benchmark::kNanosecond);
BENCHMARK(BM_Entry_SpaceResection)->Unit(benchmark::kNanosecond);
BENCHMARK(BM_OpenCV_SolveP3P_P3P)->Unit(benchmark::kNanosecond);
BENCHMARK(BM_OpenCV_SolveP3P_AP3P)->Unit(benchmark::kNanosecond);

#if RESECTION_PERF_HAVE_OPENGV
void runOpenGV(benchmark::State& state, bool gao)
{
    const Problems& p = problems();
    cycle(state, [&](size_t i) {
        const opengv::transformations_t T = gao ? opengv::absolute_pose::p3p_gao(*p.adapters[i])
                                                : opengv::absolute_pose::p3p_kneip(*p.adapters[i]);
        benchmark::DoNotOptimize(T.data());
        return static_cast<int>(T.size());
    });
}

void BM_OpenGV_Kneip(benchmark::State& state) { runOpenGV(state, false); }
void BM_OpenGV_Gao(benchmark::State& state) { runOpenGV(state, true); }

BENCHMARK(BM_OpenGV_Kneip)->Unit(benchmark::kNanosecond);
BENCHMARK(BM_OpenGV_Gao)->Unit(benchmark::kNanosecond);
#endif

}  // namespace

int main(int argc, char** argv)
{
    // Generate the instances and build the OpenGV adapters before timing.
    return resection_perf::runMain(argc, argv, "perf_p3p", [] { (void)problems(); });
}
