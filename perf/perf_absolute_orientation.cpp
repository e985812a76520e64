// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Absolute orientation: time per call on the same 100 random similarities (scale 0.01-100, 0.05
// noise, general 3D points) for N = 3, 10, 100 and 10000 point pairs (the benchmark argument),
// cycled: one call per benchmark iteration.
//
//  BM_Core_SimilarityFit         core::similarityFit (Eigen::Vector3d arrays, three passes, SVD).
//  BM_Entry_EstimateSimilarity3D cv::resection::estimateSimilarity3D on std::vector<Point3d>
//                                (reading and checking the input, the report's residuals).
//  BM_OpenCV_EstimateAffine3D    cv::estimateAffine3D(src, dst, &scale, true) (OpenCV 4.6 Umeyama).
//  BM_Eigen_Umeyama              Eigen::umeyama(src, dst, true) on 3xN matrices built once.
// After the table the ratios ours / peer are printed from the median CPU time per iteration: those
// of perf/peers.json for this program if it lists any, else the pairs below (kPairs).
#include <benchmark/benchmark.h>

#include "ratio_reporter.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <opencv2/calib3d.hpp>

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "absolute_orientation_core.hpp"
#include "opencv2/resection/absolute_orientation.hpp"
#include "random.hpp"

namespace {

namespace rs = cv::resection;
namespace core = cv::resection::core;

constexpr std::uint64_t kSeed = 19930624u;  // the tests' seed, abstest::kSeed
constexpr size_t kSets = 100;

double uniform(core::SplitMix64& g) { return static_cast<double>(g.next() >> 11) * 0x1.0p-53; }

double normal(core::SplitMix64& g)
{
    const double u = 1.0 - uniform(g), v = uniform(g);
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * v);
}

// Everything the solvers read for one point count, precomputed once; immutable afterwards.
struct Problems
{
    int points = 0;
    std::vector<std::vector<Eigen::Vector3d>> model, object;
    std::vector<std::vector<cv::Point3d>> cvModel, cvObject;
    std::vector<Eigen::Matrix3Xd> src, dst;

    explicit Problems(int n) : points(n)
    {
        core::SplitMix64 g(kSeed + static_cast<std::uint64_t>(n));
        for (size_t k = 0; k < kSets; ++k)
        {
            const Eigen::Matrix3d R = Eigen::Quaterniond(normal(g), normal(g), normal(g), normal(g))
                                          .normalized()
                                          .toRotationMatrix();
            const double s = std::exp(std::log(0.01) + uniform(g) * std::log(1e4));
            const Eigen::Vector3d t(100 * normal(g), 100 * normal(g), 100 * normal(g));
            std::vector<Eigen::Vector3d> m(n), o(n);
            Eigen::Matrix3Xd a(3, n), b(3, n);
            std::vector<cv::Point3d> cm(n), co(n);
            for (int i = 0; i < n; ++i)
            {
                m[i] = Eigen::Vector3d(normal(g), normal(g), normal(g)) * (100.0 / s);
                o[i] = s * (R * m[i]) + t + 0.05 * Eigen::Vector3d(normal(g), normal(g), normal(g));
                a.col(i) = m[i];
                b.col(i) = o[i];
                cm[i] = cv::Point3d(m[i].x(), m[i].y(), m[i].z());
                co[i] = cv::Point3d(o[i].x(), o[i].y(), o[i].z());
            }
            model.push_back(m);
            object.push_back(o);
            src.push_back(a);
            dst.push_back(b);
            cvModel.push_back(cm);
            cvObject.push_back(co);
        }
    }
};

const Problems& problems(int n)
{
    static const std::map<int, std::shared_ptr<const Problems>> all = [] {
        std::map<int, std::shared_ptr<const Problems>> m;
        for (int n : {3, 10, 100, 10000})
            m[n] = std::make_shared<const Problems>(n);
        return m;
    }();
    return *all.at(n);
}

void BM_Core_SimilarityFit(benchmark::State& state)
{
    const Problems& p = problems(static_cast<int>(state.range(0)));
    core::Similarity s;
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(core::similarityFit(p.model[i].data(), p.object[i].data(), nullptr,
                                                     nullptr, p.points, s));
        benchmark::DoNotOptimize(s.R.data());
        if (++i == kSets)
            i = 0;
    }
}

void BM_Entry_EstimateSimilarity3D(benchmark::State& state)
{
    const Problems& p = problems(static_cast<int>(state.range(0)));
    cv::Matx33d R;
    cv::Vec3d t;
    double scale = 0;
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(
            rs::estimateSimilarity3D(p.cvModel[i], p.cvObject[i], R, t, scale));
        benchmark::DoNotOptimize(R.val);
        if (++i == kSets)
            i = 0;
    }
}

void BM_OpenCV_EstimateAffine3D(benchmark::State& state)
{
    const Problems& p = problems(static_cast<int>(state.range(0)));
    double scale = 0;
    size_t i = 0;
    for (auto _ : state)
    {
        cv::Mat T = cv::estimateAffine3D(p.cvModel[i], p.cvObject[i], &scale, true);
        benchmark::DoNotOptimize(T.data);
        if (++i == kSets)
            i = 0;
    }
}

void BM_Eigen_Umeyama(benchmark::State& state)
{
    const Problems& p = problems(static_cast<int>(state.range(0)));
    size_t i = 0;
    for (auto _ : state)
    {
        Eigen::Matrix4d T = Eigen::umeyama(p.src[i], p.dst[i], true);
        benchmark::DoNotOptimize(T.data());
        if (++i == kSets)
            i = 0;
    }
}

#define ABSOLUTE_SIZES Arg(3)->Arg(10)->Arg(100)->Arg(10000)
BENCHMARK(BM_Core_SimilarityFit)->ABSOLUTE_SIZES->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Entry_EstimateSimilarity3D)->ABSOLUTE_SIZES->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OpenCV_EstimateAffine3D)->ABSOLUTE_SIZES->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Eigen_Umeyama)->ABSOLUTE_SIZES->Unit(benchmark::kMicrosecond);

// The pairs printed when perf/peers.json has none for this program (the lines to add there).
std::vector<resection_perf::PeerPair> defaultPairs()
{
    std::vector<resection_perf::PeerPair> pairs;
    for (const char* n : {"3", "10", "100", "10000"})
    {
        const std::string a = std::string("/") + n;
        const std::string l = std::string("absolute N=") + n + ": ";
        pairs.push_back({"perf_absolute_orientation", "BM_Core_SimilarityFit" + a,
                         "BM_OpenCV_EstimateAffine3D" + a,
                         l + "core similarityFit / estimateAffine3D"});
        pairs.push_back({"perf_absolute_orientation", "BM_Core_SimilarityFit" + a,
                         "BM_Eigen_Umeyama" + a, l + "core similarityFit / Eigen::umeyama"});
        pairs.push_back({"perf_absolute_orientation", "BM_Entry_EstimateSimilarity3D" + a,
                         "BM_OpenCV_EstimateAffine3D" + a,
                         l + "estimateSimilarity3D / estimateAffine3D"});
        pairs.push_back({"perf_absolute_orientation", "BM_Entry_EstimateSimilarity3D" + a,
                         "BM_Eigen_Umeyama" + a, l + "estimateSimilarity3D / Eigen::umeyama"});
    }
    return pairs;
}

}  // namespace

int main(int argc, char** argv)
{
    return resection_perf::runMain(
        argc, argv, "perf_absolute_orientation", [] { (void)problems(3); },
        [](const resection_perf::RatioReporter& reporter) {
            if (resection_perf::readPeerPairs(RESECTION_PERF_PEERS_FILE,
                                              "perf_absolute_orientation")
                    .empty())
                resection_perf::printRatios(reporter, defaultPairs());
        });
}
