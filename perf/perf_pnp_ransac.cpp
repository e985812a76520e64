// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Time per robust-pose call on the scenes of issue 3 (test/common/pnp_scenes.hpp: K = 800 px,
// 640 x 480 image, depths 2..10, outliers uniform in the image), one thread, the same instances
// for every solver in one run:
//
//  500pts_30out    500 points, 30 % outliers, 0.5 px noise
//  3000pts_XXout   3,000 points, XX = 10, 30, 50, 70, 80, 90, 95 % outliers, 0.5 px noise (issue 14)
//
// Every solver gets the same settings: threshold 2 px (OpenGV: 1 - cos(atan(2 px / f))),
// confidence 0.999, at most 10,000 iterations (the defaults of cv::resection::RansacParams):
//
//  ours            cv::resection::solvePnPRansac (default RansacParams, threshold 2 px, seed 0),
//                  std::vector<Point3d>/<Point2d> in, Mat rvec/tvec, std::vector<int> inliers
//  cv_P3P          cv::solvePnPRansac(..., iterationsCount, 2 px, 0.999, inliers, SOLVEPNP_P3P)
//  cv_AP3P         the same with SOLVEPNP_AP3P
//  cv_USAC         cv::solvePnPRansac(..., inliers, UsacParams) with its default method
//  cv_MAGSAC       cv::solvePnPRansac(..., iterationsCount, 2 px, 0.999, inliers, USAC_MAGSAC)
//  opengv          opengv::sac::Ransac<AbsolutePoseSacProblem>(KNEIP).computeModel(); the adapter
//                  (unit bearings, points) of every instance is built once, outside the timing
//  opengv_optimize the same plus AbsolutePoseSacProblem::optimizeModelCoefficients on the inliers
//                  (the two OpenGV rows only when OpenGV was found)
//
// Each benchmark iteration is one pass over the first `timed` instances of the scene (16, or fewer
// at 70 % outliers and more), so every repetition times the same calls: RANSAC times vary several-fold
// between instances, and a run of one or two calls per repetition would time different
// instances for different solvers. Time = per pass; items_per_second = calls per second. Counters:
//  rot_err         mean rotation error (rad) of the calls timed;
//  med_rot_err     median rotation error over all `instances` of the scene (one untimed pass per
//                  benchmark, the same instances for every solver; +inf counted for no pose);
//  success         share of those instances with a pose within 1e-3 rad.
// After the table the ratios of perf/peers.json (program perf_pnp_ransac) are printed from the
// median CPU time per pass (= per call on the same instances): ours / cv_P3P (the target of issue 3: at least 3x faster, a ratio
// <= 0.333), ours / cv_AP3P, ours / cv_USAC and ours / opengv per scene; then the accuracy pass
// of every solver.
// --success_scenes=N [--success_outliers=0.95] [--success_solver=ours] runs no benchmark: it counts the successes of every
// solver on N seeded scenes of 3,000 points at that outlier share, with 95 % Wilson intervals and
// the clean-sample ceiling of uniform three-point sampling (see successSweep()).
// --accuracy_scenes=N limits the accuracy pass (the success and med_rot_err columns) to the first
// N scenes of each row: the ctest smoke run uses 2, which keeps it to about a tenth of the time.
// Under AddressSanitizer the top-level CMakeLists.txt keeps Eigen's malloc (OpenGV's ABI).
#include <benchmark/benchmark.h>

#include "ratio_reporter.hpp"

#include <Eigen/Core>
#if RESECTION_PERF_HAVE_OPENGV
#include <opengv/types.hpp>  // before the sac headers, which use Eigen's macros
#endif

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/resection.hpp>
#include <opencv2/resection/pnp_ransac.hpp>

#if RESECTION_PERF_HAVE_OPENGV
#include <opengv/absolute_pose/CentralAbsoluteAdapter.hpp>
#include <opengv/sac/Ransac.hpp>
#include <opengv/sac_problems/absolute_pose/AbsolutePoseSacProblem.hpp>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "pnp_scenes.hpp"

namespace {

using namespace resection_test;
#if RESECTION_PERF_HAVE_OPENGV
using Problem = opengv::sac_problems::absolute_pose::AbsolutePoseSacProblem;
#endif

constexpr std::uint64_t kSeed = 20240611u;
constexpr int kMaxInstances = 20;
constexpr double kThreshold = 2.0;
constexpr double kConfidence = 0.999;
constexpr int kMaxIterations = 10000;

struct SceneDef
{
    const char* name;
    int points;
    double outliers;
    int instances;  //!< seeded scenes of the accuracy pass (<= kMaxInstances)
    int timed;      //!< instances 0..timed-1 make one benchmark iteration (<= instances)
};

// The slow peers take ~0.3 s per call at 80 % outliers and run to maxIterations beyond: a pass over
// 4 (2) instances keeps ten repetitions of them within a minute. The rows of issue 14 (3,000 points
// x 10..95 % outliers) have 20 scenes each for the success counts.
const SceneDef kScenes[] = {
    {"500pts_30out", 500, 0.3, 16, 16},   {"3000pts_10out", 3000, 0.1, 20, 16},
    {"3000pts_30out", 3000, 0.3, 20, 16}, {"3000pts_50out", 3000, 0.5, 20, 16},
    {"3000pts_70out", 3000, 0.7, 20, 8},  {"3000pts_80out", 3000, 0.8, 20, 4},
    {"3000pts_90out", 3000, 0.9, 20, 2},  {"3000pts_95out", 3000, 0.95, 20, 2}};
constexpr int kSceneCount = static_cast<int>(sizeof(kScenes) / sizeof(kScenes[0]));

enum class Solver
{
    Ours,
    CvP3P,
    CvAP3P,
    CvUsac,
    CvMagsac,
    OpenGV,
    OpenGVOptimize
};

const char* solverName(Solver s)
{
    switch (s)
    {
    case Solver::Ours: return "ours";
    case Solver::CvP3P: return "cv_P3P";
    case Solver::CvAP3P: return "cv_AP3P";
    case Solver::CvUsac: return "cv_USAC";
    case Solver::CvMagsac: return "cv_MAGSAC";
    case Solver::OpenGV: return "opengv";
    case Solver::OpenGVOptimize: return "opengv_optimize";
    }
    return "?";
}

const Solver kSolvers[] = {Solver::Ours,   Solver::CvP3P,         Solver::CvAP3P,
                           Solver::CvUsac, Solver::CvMagsac,
#if RESECTION_PERF_HAVE_OPENGV
                           Solver::OpenGV, Solver::OpenGVOptimize
#endif
};

// One instance, with everything every solver reads precomputed; immutable after construction.
struct Instance
{
    PnPScene scene;
    cv::Mat K;  // CV_64F 3x3
#if RESECTION_PERF_HAVE_OPENGV
    opengv::bearingVectors_t bearings;
    opengv::points_t points;
    std::unique_ptr<opengv::absolute_pose::CentralAbsoluteAdapter> adapter;
#endif
};

struct Scenes
{
    std::vector<std::vector<std::unique_ptr<Instance>>> byScene;

    Scenes()
    {
        byScene.resize(kSceneCount);
        for (int s = 0; s < kSceneCount; ++s)
            for (int i = 0; i < kScenes[s].instances; ++i)
            {
                SceneSpec spec;
                spec.seed = kSeed + static_cast<std::uint64_t>(i);
                spec.points = kScenes[s].points;
                spec.inlierRatio = 1.0 - kScenes[s].outliers;
                spec.noise = 0.5;
                auto in = std::make_unique<Instance>();
                in->scene = makePnPScene(spec);
                in->K = cv::Mat(in->scene.K).clone();
#if RESECTION_PERF_HAVE_OPENGV
                for (int k = 0; k < spec.points; ++k)
                {
                    in->bearings.push_back(observedBearing(in->scene, k));
                    const cv::Point3d& X = in->scene.objectPoints[static_cast<size_t>(k)];
                    in->points.push_back(Eigen::Vector3d(X.x, X.y, X.z));
                }
                in->adapter = std::make_unique<opengv::absolute_pose::CentralAbsoluteAdapter>(
                    in->bearings, in->points);
#endif
                byScene[static_cast<size_t>(s)].push_back(std::move(in));
            }
    }
};

const Scenes& scenes()
{
    static const Scenes s;  // built in main, before any timing
    return s;
}

// Reused output buffers of one benchmark (as a caller would reuse them).
struct Outputs
{
    cv::Mat rvec, tvec, inliersMat;
    std::vector<int> inliers;
};

/** One call; returns the rotation error (rad) of the pose, +inf without one. */
double solveOnce(Solver solver, const Instance& in, Outputs& o)
{
    const PnPScene& sc = in.scene;
    bool ok = false;
    switch (solver)
    {
    case Solver::Ours: {
        cv::resection::RansacParams p;
        p.threshold = kThreshold;
        p.confidence = kConfidence;
        p.maxIterations = kMaxIterations;
        ok = cv::resection::solvePnPRansac(sc.objectPoints, sc.imagePoints, in.K, cv::noArray(),
                                           o.rvec, o.tvec, o.inliers, p);
        break;
    }
    case Solver::CvP3P:
    case Solver::CvAP3P:
        ok = cv::solvePnPRansac(sc.objectPoints, sc.imagePoints, in.K, cv::noArray(), o.rvec,
                                o.tvec, false, kMaxIterations, static_cast<float>(kThreshold),
                                kConfidence, o.inliersMat,
                                solver == Solver::CvP3P ? cv::SOLVEPNP_P3P : cv::SOLVEPNP_AP3P);
        break;
    case Solver::CvUsac: {
        cv::UsacParams up;
        up.threshold = kThreshold;
        up.confidence = kConfidence;
        up.maxIterations = kMaxIterations;
        cv::Mat K = in.K;  // InputOutputArray in this overload; a header on the instance's K
        ok = cv::solvePnPRansac(sc.objectPoints, sc.imagePoints, K, cv::noArray(), o.rvec, o.tvec,
                                o.inliersMat, up);
        break;
    }
    case Solver::CvMagsac:
        ok = cv::solvePnPRansac(sc.objectPoints, sc.imagePoints, in.K, cv::noArray(), o.rvec,
                                o.tvec, false, kMaxIterations, static_cast<float>(kThreshold),
                                kConfidence, o.inliersMat, cv::USAC_MAGSAC);
        break;
    case Solver::OpenGV:
    case Solver::OpenGVOptimize: {
#if RESECTION_PERF_HAVE_OPENGV
        auto problem = std::make_shared<Problem>(*in.adapter, Problem::KNEIP, false);
        opengv::sac::Ransac<Problem> ransac(
            kMaxIterations, 1.0 - std::cos(std::atan(kThreshold / sc.K(0, 0))), kConfidence);
        ransac.sac_model_ = problem;
        if (!ransac.computeModel())
            return std::numeric_limits<double>::infinity();
        opengv::transformation_t T = ransac.model_coefficients_;
        if (solver == Solver::OpenGVOptimize)
            problem->optimizeModelCoefficients(ransac.inliers_, ransac.model_coefficients_, T);
        if (!T.allFinite())
            return std::numeric_limits<double>::infinity();
        const Eigen::Matrix3d Rwc = T.block<3, 3>(0, 0);
        return rotationAngleBetween(Rwc.transpose(), sc.R);
#else
        return std::numeric_limits<double>::infinity();  // not registered without OpenGV
#endif
    }
    }
    if (!ok)
        return std::numeric_limits<double>::infinity();
    return rotationErrorOf(sc, eigenVector3(o.rvec));
}

struct Accuracy
{
    double median = 0.0, worst = 0.0;
    int successes = 0;
    int instances = 0;  //!< the instances of the pass
};

// The untimed accuracy pass of one (solver, scene) over its first `count` instances, computed
// once (count is the same for the whole run).
const Accuracy& accuracy(Solver solver, int scene, int count)
{
    static std::mutex mutex;
    static std::map<std::pair<int, int>, Accuracy> cache;
    std::lock_guard<std::mutex> lock(mutex);
    const auto key = std::make_pair(static_cast<int>(solver), scene);
    auto it = cache.find(key);
    if (it != cache.end())
        return it->second;
    std::vector<double> e;
    Outputs o;
    Accuracy a;
    const auto& instances = scenes().byScene[static_cast<size_t>(scene)];
    for (size_t i = 0; i < std::min(instances.size(), static_cast<size_t>(count)); ++i)
    {
        e.push_back(solveOnce(solver, *instances[i], o));
        if (e.back() < 1e-3)
            ++a.successes;
    }
    std::sort(e.begin(), e.end());
    a.median = e.size() % 2 ? e[e.size() / 2] : 0.5 * (e[e.size() / 2 - 1] + e[e.size() / 2]);
    a.worst = e.back();
    a.instances = static_cast<int>(e.size());
    return cache[key] = a;
}

void runBenchmark(benchmark::State& state, Solver solver, int scene, int accuracyScenes)
{
    const auto& instances = scenes().byScene[static_cast<size_t>(scene)];
    const Accuracy& acc = accuracy(solver, scene, accuracyScenes);  // before the timed loop
    const size_t timed = static_cast<size_t>(kScenes[scene].timed);
    CV_Assert(timed >= 1 && timed <= instances.size());
    Outputs o;
    double errSum = 0.0;
    long long calls = 0;
    for (auto _ : state)
    {
        for (size_t i = 0; i < timed; ++i)
        {
            const double e = solveOnce(solver, *instances[i], o);
            benchmark::DoNotOptimize(e);
            benchmark::ClobberMemory();
            errSum += std::isfinite(e) ? e : 0.0;
            ++calls;
        }
    }
    state.SetItemsProcessed(state.iterations() * static_cast<long long>(timed));
    state.counters["rot_err"] = calls ? errSum / static_cast<double>(calls) : 0.0;
    state.counters["med_rot_err"] = acc.median;
    state.counters["success"] = static_cast<double>(acc.successes) / acc.instances;
}

std::string benchmarkName(Solver solver, int scene)
{
    return std::string(kScenes[scene].name) + "/" + solverName(solver);
}

/** The probability that at least one of `samples` uniform samples of three distinct points of
`n` holds only inliers, with `inliers` of them: the ceiling of every RANSAC that draws uniform
minimal samples (cv_USAC and cv_MAGSAC too), whatever it does with a clean sample. */
double cleanSampleCeiling(int n, int inliers, int samples)
{
    const double p = static_cast<double>(inliers) * (inliers - 1) * (inliers - 2) /
                     (static_cast<double>(n) * (n - 1) * (n - 2));
    return 1.0 - std::exp(samples * std::log1p(-p));
}

/** --success_scenes=N [--success_outliers=0.95] [--success_solver=NAME]: the success count of every solver on N seeded
scenes of 3,000 points at that outlier share (seeds kSeed + i, as the benchmark rows), with the
95 % Wilson interval of each share and the clean-sample ceiling; no timing. The 20 scenes of a
row resolve a success share only to about +-0.2; this settles whether two solvers differ. */
int successSweep(int count, double outliers, const std::string& only)
{
    cv::setNumThreads(1);
    SceneSpec spec;
    spec.points = 3000;
    spec.inlierRatio = 1.0 - outliers;
    spec.noise = 0.5;
    std::vector<int> successes(std::size(kSolvers), 0);
    for (int i = 0; i < count; ++i)
    {
        spec.seed = kSeed + static_cast<std::uint64_t>(i);
        Instance in;
        in.scene = makePnPScene(spec);
        in.K = cv::Mat(in.scene.K).clone();
#if RESECTION_PERF_HAVE_OPENGV
        for (int k = 0; k < spec.points; ++k)
        {
            in.bearings.push_back(observedBearing(in.scene, k));
            const cv::Point3d& X = in.scene.objectPoints[static_cast<size_t>(k)];
            in.points.push_back(Eigen::Vector3d(X.x, X.y, X.z));
        }
        in.adapter =
            std::make_unique<opengv::absolute_pose::CentralAbsoluteAdapter>(in.bearings, in.points);
#endif
        Outputs o;
        for (size_t s = 0; s < std::size(kSolvers); ++s)
            if (only.empty() || only == solverName(kSolvers[s]))
                successes[s] += solveOnce(kSolvers[s], in, o) < 1e-3 ? 1 : 0;
    }
    const int inliers = static_cast<int>(std::lround(spec.inlierRatio * spec.points));
    std::printf(
        "success on %d scenes of %d points, %.0f %% outliers, 0.5 px, threshold %.1f px, "
        "maxIterations %d; clean-sample ceiling %.4f\n",
        count, spec.points, 100.0 * outliers, kThreshold, kMaxIterations,
        cleanSampleCeiling(spec.points, inliers, kMaxIterations));
    const double z = 1.959964;
    for (size_t s = 0; s < std::size(kSolvers); ++s)
    {
        if (!only.empty() && only != solverName(kSolvers[s]))
            continue;
        const double k = successes[s], n = count, ph = k / n;
        const double centre = (ph + z * z / (2 * n)) / (1 + z * z / n);
        const double half =
            z / (1 + z * z / n) * std::sqrt(ph * (1 - ph) / n + z * z / (4 * n * n));
        std::printf("  %-16s %4d/%d = %.3f  (95 %% Wilson %.3f-%.3f)\n", solverName(kSolvers[s]),
                    successes[s], count, ph, centre - half, centre + half);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    int sweepScenes = 0;
    double sweepOutliers = 0.95;
    std::string sweepSolver;
    int accuracyScenes = std::numeric_limits<int>::max();
    int kept = 1;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (a.rfind("--success_scenes=", 0) == 0)
            sweepScenes = std::stoi(a.substr(17));
        else if (a.rfind("--success_outliers=", 0) == 0)
            sweepOutliers = std::stod(a.substr(19));
        else if (a.rfind("--success_solver=", 0) == 0)
            sweepSolver = a.substr(17);
        else if (a.rfind("--accuracy_scenes=", 0) == 0)
            accuracyScenes = std::max(1, std::stoi(a.substr(18)));
        else
            argv[kept++] = argv[i];
    }
    argc = kept;
    if (sweepScenes > 0)
        return successSweep(sweepScenes, sweepOutliers, sweepSolver);
    const auto prepare = [accuracyScenes] {
        cv::setNumThreads(
            1);          // one thread for every solver (cv::solvePnPRansac uses no more anyway)
        (void)scenes();  // generate the instances and build the OpenGV adapters before timing
        for (int s = 0; s < kSceneCount; ++s)
            for (Solver solver : kSolvers)
                benchmark::RegisterBenchmark(benchmarkName(solver, s).c_str(),
                                             [solver, s, accuracyScenes](benchmark::State& st) {
                                                 runBenchmark(st, solver, s, accuracyScenes);
                                             })
                    ->Unit(benchmark::kMicrosecond);
    };
    const auto after = [accuracyScenes](const resection_perf::RatioReporter& reporter) {
        std::printf(
            "settings of every solver: threshold %.1f px, confidence %.3f, maxIterations %d, "
            "one thread\n",
            kThreshold, kConfidence, kMaxIterations);
        for (int s = 0; s < kSceneCount; ++s)
        {
            const double oursNs = reporter.nanoseconds(benchmarkName(Solver::Ours, s));
            for (Solver solver : kSolvers)
            {
                const double ns = reporter.nanoseconds(benchmarkName(solver, s));
                if (ns < 0.0)
                    continue;
                const Accuracy& a = accuracy(solver, s, accuracyScenes);
                std::printf(
                    "accuracy %-30s median rot err %.3g rad, worst %.3g rad, %2d/%d within 1e-3 "
                    "rad, ours/this time %.3f\n",
                    benchmarkName(solver, s).c_str(), a.median, a.worst, a.successes, a.instances,
                    oursNs >= 0.0 ? oursNs / ns : -1.0);
            }
        }
    };
    return resection_perf::runMain(argc, argv, "perf_pnp_ransac", prepare, after);
}
