// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Points per second of the twin P4P intersection (Grafarend & Shan 1997) beside
// cv::triangulatePoints, on the same data in the same run: one close-range scene of
// test/common/twin_p4p_scenes.hpp (the generator of test/test_twin_p4p.cpp), 0.5 px noise, with
// N = 100 / 10 000 unknown points. Items processed = unknown points, so items_per_second is points
// per second.
//
//  BM_TwinP4P/<method>/N      cv::resection::intersectTwinP4P: std::vector<Point3d/Point2d> inputs,
//                             Matx33d K, no distortion, a cv::Mat output declared outside the loop;
//                             includes step one (the distances: P3P + refinement, twice).
//  BM_TwinP4P_Kernel/<m>/N    core::TwinIntersector::intersect per point, rays precomputed (step
//                             one and init() outside the timing): the per-point cost alone.
//  BM_TriangulatePoints/N     cv::triangulatePoints with K [R | t] of the true poses, the same
//                             std::vector<Point2d> pixels, 4xN output.
//  BM_TriangulatePoints3D/N   the same plus cv::convertPointsFromHomogeneous (what a caller needs
//                             to get Nx3 points, as intersectTwinP4P returns).
// After the table the ratios of perf/peers.json (program perf_twin_p4p) are printed: CPU time per
// iteration ours / cv::triangulatePoints on the same N points (the inverse of the ratio of points
// per second: 0.5 means ours intersects twice as many points per second).
#include <benchmark/benchmark.h>

#include "ratio_reporter.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/resection/twin_p4p.hpp>

#include <cstdint>
#include <vector>

#include "twin_p4p_core.hpp"
#include "twin_p4p_scenes.hpp"

namespace {

constexpr std::uint64_t kSeed = 19970301u;  // the tests' seed, twintest::kSeed

struct Problem
{
    resection_test::TwinScene scene;
    std::vector<cv::Point3d> known;
    std::vector<cv::Point2d> knownPx[2], unknownPx[2];
    cv::Matx33d K[2];
    cv::Matx34d P[2];
    Eigen::Matrix<double, 3, 4> knownRays[2];
    Eigen::Matrix3Xd rays[2];
};

Problem makeProblem(int n)
{
    resection_test::TwinSceneOptions o;
    o.noise = 0.5;
    o.unknowns = n;
    Problem p;
    p.scene = resection_test::makeTwinScene(resection_test::TwinGeometry::CloseRange, kSeed, 0, o);
    p.known = resection_test::knownPointsCv(p.scene);
    for (int c = 0; c < 2; ++c)
    {
        p.knownPx[c] = resection_test::observationsCv(p.scene, c, true);
        p.unknownPx[c] = resection_test::observationsCv(p.scene, c, false);
        p.K[c] = resection_test::cameraMatrixCv(p.scene, c);
        p.P[c] = resection_test::projectionMatrixCv(p.scene.K[c], p.scene.R[c], p.scene.t(c));
        const Eigen::Matrix3d Kinv = p.scene.K[c].inverse();
        for (int k = 0; k < 4; ++k)
            p.knownRays[c].col(k) = Kinv * Eigen::Vector3d(p.knownPx[c][k].x, p.knownPx[c][k].y, 1);
        p.rays[c].resize(3, n);
        for (int i = 0; i < n; ++i)
            p.rays[c].col(i) = Kinv * Eigen::Vector3d(p.unknownPx[c][i].x, p.unknownPx[c][i].y, 1);
    }
    return p;
}

const Problem& problem(int n)
{
    static const Problem small = makeProblem(100), large = makeProblem(10000);
    return n == 100 ? small : large;
}

void BM_TwinP4P(benchmark::State& state)
{
    const int method = static_cast<int>(state.range(0));
    const Problem& p = problem(static_cast<int>(state.range(1)));
    cv::Mat out;
    for (auto _ : state)
    {
        cv::resection::intersectTwinP4P(p.known, p.knownPx[0], p.knownPx[1], p.unknownPx[0],
                                        p.unknownPx[1], p.K[0], cv::noArray(), p.K[1],
                                        cv::noArray(), out, method);
        benchmark::DoNotOptimize(out.data);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * state.range(1));
}

void BM_TwinP4P_Kernel(benchmark::State& state)
{
    const Problem& p = problem(static_cast<int>(state.range(1)));
    namespace core = cv::resection::core;
    Eigen::Vector4d D[2];
    for (int c = 0; c < 2; ++c)
        core::knownPointDistances(p.scene.known, p.knownRays[c], true, D[c]);
    core::TwinIntersector twin;
    twin.init(p.scene.known, p.knownRays[0], D[0], p.knownRays[1], D[1],
              static_cast<core::TwinMethod>(state.range(0)), core::TwinWeighting::Euclidean);
    const Eigen::Index n = p.rays[0].cols();
    Eigen::Matrix3Xd X(3, n);
    for (auto _ : state)
    {
        for (Eigen::Index i = 0; i < n; ++i)
        {
            Eigen::Vector3d P;
            double q, g;
            twin.intersect(p.rays[0].col(i), p.rays[1].col(i), P, q, g);
            X.col(i) = P;
        }
        benchmark::DoNotOptimize(X.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * n);
}

void BM_TriangulatePoints(benchmark::State& state)
{
    const Problem& p = problem(static_cast<int>(state.range(0)));
    cv::Mat X4;
    for (auto _ : state)
    {
        cv::triangulatePoints(p.P[0], p.P[1], p.unknownPx[0], p.unknownPx[1], X4);
        benchmark::DoNotOptimize(X4.data);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_TriangulatePoints3D(benchmark::State& state)
{
    const Problem& p = problem(static_cast<int>(state.range(0)));
    cv::Mat X4, X3;
    for (auto _ : state)
    {
        cv::triangulatePoints(p.P[0], p.P[1], p.unknownPx[0], p.unknownPx[1], X4);
        cv::convertPointsFromHomogeneous(X4.t(), X3);
        benchmark::DoNotOptimize(X3.data);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}

BENCHMARK(BM_TwinP4P)
    ->ArgNames({"method", "N"})
    ->ArgsProduct({{cv::resection::TWIN_P4P_VIRTUAL_BASIS, cv::resection::TWIN_P4P_LEAST_SQUARES,
                    cv::resection::TWIN_P4P_PAPER},
                   {100, 10000}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TwinP4P_Kernel)
    ->ArgNames({"method", "N"})
    ->ArgsProduct({{0, 1, 2}, {10000}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TriangulatePoints)->ArgName("N")->Arg(100)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TriangulatePoints3D)
    ->ArgName("N")
    ->Arg(100)
    ->Arg(10000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv)
{
    // Generate both scenes before any timing.
    return resection_perf::runMain(argc, argv, "perf_twin_p4p", [] { (void)problem(100); });
}
