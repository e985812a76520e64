// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Block orientation: the time of the whole procedure cv::resection::orientBlock (block.hpp) on
// synthetic convergent blocks, against the number of photographs and the number of points.
//
// The blocks (makeBlock, seeded, generated before any timing):
//  - object: `points` points on a bumpy dome, direction uniform on the unit sphere above
//    z = -0.2, radius uniform in [0.85, 1.15]; the outward direction is the surface normal;
//  - photographs: `photos` stations on a sphere cap (elevation 15..65 deg, golden-angle spiral in
//    azimuth), distance 3.2..3.8 from the centre, each looking at a point jittered by up to 0.4
//    around the centre (y of the camera roughly down); one shared camera, f = 1500 px, 1280 x 960,
//    principal point at the image centre, no distortion;
//  - a photograph sees a point when its projection (cv::projectPoints) is inside the image and
//    the surface faces it (angle between the normal and the ray to the station below 75 deg): each
//    photograph sees roughly a third of the points. Observed pixel = projection + N(0, 0.5^2) px.
//
// Benchmarks, one call per iteration, one thread (cv::setNumThreads(1)):
//  photos:<n>/points:<P>/ours          cv::resection::orientBlock, default BlockOptions (automatic
//                                      reference pair and order, both routes, 3 refinement
//                                      rounds, threshold 1 % of the diagonal = 16 px)
//  photos:<n>/points:<P>/cv_AP3P       the reference unit: cv::solvePnPRansac (SOLVEPNP_AP3P) once
//                                      per photograph on its true 3D points and observed pixels
//                                      (the resection work any incremental method does at least
//                                      once); same threshold, confidence 0.999, 10,000 iterations
//  photos:<n>/points:<P>/cv_ITERATIVE  the same with the default flag (SOLVEPNP_ITERATIVE)
// OpenCV has no block orientation: the ratio ours / cv_AP3P says how many single resections of
// every photograph the whole procedure costs. Counters of ours: oriented photographs, image RMS
// (px), largest rotation error of a photograph relative to the first photograph of the reference
// pair (deg; a datum-free check that the block is right), observations.
//
// Default run (ctest's smoke run, perf/run.sh): the small blocks of kQuick. The full sweep
// (photos 10, 20, 50, 100, 200 at 1000 points; points 60, 300, 1000, 3000, 10000 at 20 photos)
// with RESECTION_PERF_BLOCK_SWEEP=full in the environment or the flag --block_sweep=full (=large:
// also 500 and 1000 photographs at 1000 points, about a minute per call at 1000); it then prints the growth table: per size the times, the ratio and the exponent a of
// time ~ size^a between consecutive sizes, and the least-squares exponent over the sweep.
// After the table the ratios of perf/peers.json (program perf_block) are printed.
#include <benchmark/benchmark.h>

#include "ratio_reporter.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/resection/block.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "p3p_instances.hpp"

namespace {

namespace rs = cv::resection;
using resection_test::Rng;

constexpr std::uint64_t kSeed = 20240917u;
constexpr double kFocal = 1500.0;
constexpr int kWidth = 1280, kHeight = 960;
constexpr double kNoise = 0.5;
constexpr double kMaxIncidenceDeg = 75.0;
constexpr double kConfidence = 0.999;
constexpr int kMaxIterations = 10000;

struct BlockSize
{
    int photos, points;
};

// The default run: quick enough for ctest's smoke run (each call under 0.1 s), both in the sweep.
const BlockSize kQuick[] = {{10, 1000}, {20, 300}};
// The full sweep: photographs at 1000 points, then points at 20 photographs.
const int kSweepPhotos[] = {10, 20, 50, 100, 200};
// RESECTION_PERF_BLOCK_SWEEP=large: the full sweep and these larger blocks (about a minute).
const int kLargePhotos[] = {500, 1000};
const int kSweepPoints[] = {60, 300, 1000, 3000, 10000};
constexpr int kSweepFixedPoints = 1000, kSweepFixedPhotos = 20;

struct Photo
{
    Eigen::Matrix3d R;  //!< world -> camera (OpenCV)
    Eigen::Vector3d C;
    std::vector<cv::Point3d> object;  //!< true 3D points it sees
    std::vector<cv::Point2d> pixels;  //!< their observed pixels
};

struct Block
{
    BlockSize size{0, 0};
    cv::Matx33d K{kFocal, 0, 0.5 * kWidth, 0, kFocal, 0.5 * kHeight, 0, 0, 1};
    std::vector<rs::BlockCamera> cameras;
    cv::Mat observations;  //!< N x 4 CV_64F (image, id, x, y)
    std::vector<Photo> photos;
    double threshold = 0;  //!< the block's default inlier threshold, 1 % of the diagonal
};

// Station k of n: golden-angle spiral on the cap, looking at a jittered centre.
Photo makeStation(int k, int n, Rng& rng)
{
    const double elevation = (15.0 + 50.0 * (k + 0.5) / n) * CV_PI / 180.0;
    const double azimuth = k * CV_PI * (3.0 - std::sqrt(5.0));
    const double distance = rng.uniform(3.2, 3.8);
    Photo p;
    p.C = distance * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                     std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
    const Eigen::Vector3d target = 0.4 * rng.uniform() * rng.unitVector();
    const Eigen::Vector3d z = (target - p.C).normalized();
    const Eigen::Vector3d x = Eigen::Vector3d(0, 0, -1).cross(z).normalized();
    const Eigen::Vector3d y = z.cross(x);
    p.R.row(0) = x.transpose();
    p.R.row(1) = y.transpose();
    p.R.row(2) = z.transpose();
    return p;
}

// The points it sees (inside the image, surface facing it), with 0.5 px noise; appends the rows.
void observe(Photo& p, int image, const std::vector<Eigen::Vector3d>& X, const cv::Matx33d& K,
             Rng& rng, std::vector<double>& rows)
{
    std::vector<cv::Point3d> all;
    for (const Eigen::Vector3d& v : X)
        all.emplace_back(v.x(), v.y(), v.z());
    cv::Mat Rm;
    cv::eigen2cv(p.R, Rm);
    cv::Mat rvec;
    cv::Rodrigues(Rm, rvec);
    const Eigen::Vector3d t = -p.R * p.C;
    const cv::Vec3d tvec(t.x(), t.y(), t.z());
    std::vector<cv::Point2d> uv;
    cv::projectPoints(all, rvec, tvec, K, cv::noArray(), uv);
    const double cosMax = std::cos(kMaxIncidenceDeg * CV_PI / 180.0);
    for (size_t i = 0; i < X.size(); ++i)
    {
        const Eigen::Vector3d ray = (p.C - X[i]).normalized();
        if ((p.R * (X[i] - p.C)).z() <= 0 || X[i].normalized().dot(ray) < cosMax)
            continue;
        const cv::Point2d q(uv[i].x + kNoise * rng.normal(), uv[i].y + kNoise * rng.normal());
        if (!(q.x >= 0 && q.x < kWidth && q.y >= 0 && q.y < kHeight))
            continue;
        p.object.push_back(all[i]);
        p.pixels.push_back(q);
        rows.insert(rows.end(), {double(image), double(i), q.x, q.y});
    }
}

Block makeBlock(BlockSize size)
{
    Rng rng(kSeed + 7919u * static_cast<std::uint64_t>(size.photos) +
            static_cast<std::uint64_t>(size.points));
    Block b;
    b.size = size;
    rs::BlockCamera cam;
    cam.imageSize = cv::Size(kWidth, kHeight);
    cam.principalDistance = kFocal;
    b.cameras = {cam};
    b.threshold = 0.01 * std::hypot(double(kWidth), double(kHeight));
    std::vector<Eigen::Vector3d> X;
    while ((int)X.size() < size.points)
    {
        const Eigen::Vector3d u = rng.unitVector();
        if (u.z() > -0.2)
            X.push_back(rng.uniform(0.85, 1.15) * u);
    }
    std::vector<double> rows;
    for (int k = 0; k < size.photos; ++k)
    {
        b.photos.push_back(makeStation(k, size.photos, rng));
        observe(b.photos.back(), k, X, b.K, rng, rows);
    }
    b.observations = cv::Mat((int)rows.size() / 4, 4, CV_64F, rows.data()).clone();
    return b;
}

std::string sizeName(BlockSize s)
{
    return "photos:" + std::to_string(s.photos) + "/points:" + std::to_string(s.points);
}

// 0 quick (default), 1 full, 2 large: from RESECTION_PERF_BLOCK_SWEEP or --block_sweep=, which
// is taken out of argv (Google Benchmark rejects flags it does not know).
int sweepOf(int& argc, char** argv)
{
    const auto parse = [](const char* v) {
        return std::strcmp(v, "large") == 0 ? 2 : std::strcmp(v, "full") == 0 ? 1 : 0;
    };
    int sweep = 0;
    if (const char* e = std::getenv("RESECTION_PERF_BLOCK_SWEEP"))
        sweep = parse(e);
    const char* flag = "--block_sweep=";
    int out = 1;
    for (int i = 1; i < argc; ++i)
    {
        if (std::strncmp(argv[i], flag, std::strlen(flag)) == 0)
            sweep = parse(argv[i] + std::strlen(flag));
        else
            argv[out++] = argv[i];
    }
    argc = out;
    return sweep;
}

std::vector<BlockSize> sizesOf(int sweep)
{
    if (sweep == 0)
        return std::vector<BlockSize>(std::begin(kQuick), std::end(kQuick));
    std::vector<BlockSize> s;
    for (int n : kSweepPhotos)
        s.push_back({n, kSweepFixedPoints});
    if (sweep == 2)
        for (int n : kLargePhotos)
            s.push_back({n, kSweepFixedPoints});
    for (int p : kSweepPoints)
        if (p != kSweepFixedPoints)
            s.push_back({kSweepFixedPhotos, p});
    return s;
}

// The blocks, generated once in prepare() (before any timing); immutable afterwards.
std::map<std::pair<int, int>, std::unique_ptr<Block>>& blocks()
{
    static std::map<std::pair<int, int>, std::unique_ptr<Block>> b;
    return b;
}

const Block& blockOf(BlockSize s) { return *blocks().at({s.photos, s.points}); }

double angleBetween(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B)
{
    const double c = 0.5 * ((A.transpose() * B).trace() - 1.0);
    return std::acos(std::max(-1.0, std::min(1.0, c)));
}

// Largest error (deg) of R_i R_r^T against the truth: free of the datum (rotation, scale, shift).
double relativeRotationError(const Block& b, const std::vector<rs::BlockImage>& images, int r)
{
    double worst = 0;
    Eigen::Matrix3d Rr;
    cv::cv2eigen(cv::Mat(images[(size_t)r].R), Rr);
    for (size_t i = 0; i < images.size(); ++i)
    {
        if (!images[i].oriented)
            continue;
        Eigen::Matrix3d Ri;
        cv::cv2eigen(cv::Mat(images[i].R), Ri);
        const Eigen::Matrix3d truth = b.photos[i].R * b.photos[(size_t)r].R.transpose();
        worst = std::max(worst, angleBetween(Ri * Rr.transpose(), truth));
    }
    return worst * 180.0 / CV_PI;
}

void benchmarkOurs(benchmark::State& state, BlockSize size)
{
    const Block& b = blockOf(size);
    std::vector<rs::BlockImage> images;
    cv::Mat ids, points, rays;
    rs::BlockReport report;
    int oriented = 0;
    for (auto _ : state)
    {
        oriented = rs::orientBlock(b.observations, b.cameras, cv::noArray(), images, ids, points,
                                   rays, report);
        benchmark::DoNotOptimize(oriented);
        benchmark::ClobberMemory();
    }
    state.counters["oriented"] = oriented;
    state.counters["photos"] = size.photos;
    state.counters["obs"] = b.observations.rows;
    state.counters["rms_px"] = report.imageRms;
    state.counters["rot_err_deg"] = relativeRotationError(b, images, report.referencePair[0]);
}

void benchmarkReference(benchmark::State& state, BlockSize size, int flags)
{
    const Block& b = blockOf(size);
    const cv::Mat K(b.K);
    cv::Mat rvec, tvec, inliers;
    int solved = 0;
    for (auto _ : state)
    {
        solved = 0;
        for (const Photo& p : b.photos)
        {
            if (p.object.size() < 4)
                continue;
            solved += cv::solvePnPRansac(p.object, p.pixels, K, cv::noArray(), rvec, tvec, false,
                                         kMaxIterations, static_cast<float>(b.threshold),
                                         kConfidence, inliers, flags);
            benchmark::ClobberMemory();
        }
    }
    state.counters["oriented"] = solved;
    state.counters["photos"] = size.photos;
    state.counters["obs"] = b.observations.rows;
}

const char* const kSolvers[] = {"ours", "cv_AP3P", "cv_ITERATIVE"};

// Time ~ size^a: between consecutive sizes and by least squares in log-log over the run.
void printGrowth(const resection_perf::RatioReporter& r, const std::vector<BlockSize>& sizes,
                 bool byPhotos)
{
    std::printf("\ngrowth against the number of %s (%s fixed):\n",
                byPhotos ? "photographs" : "points", byPhotos ? "1000 points" : "20 photographs");
    std::printf("%8s %8s %12s %12s %12s %10s %10s %6s\n", byPhotos ? "photos" : "points", "obs",
                "ours", "cv_AP3P", "cv_ITER", "ours/AP3P", "ours/ITER", "a");
    std::vector<double> lx, ly;
    double prevS = 0, prevT = 0;
    for (const BlockSize& s : sizes)
    {
        const std::string name = sizeName(s);
        const double t = r.nanoseconds(name + "/ours"), ref = r.nanoseconds(name + "/cv_AP3P"),
                     it = r.nanoseconds(name + "/cv_ITERATIVE");
        if (t <= 0)
            continue;
        const double x = byPhotos ? s.photos : s.points;
        char a[16] = "";
        if (prevT > 0)
            std::snprintf(a, sizeof a, "%.2f", std::log(t / prevT) / std::log(x / prevS));
        const auto time = [](double ns) {
            return ns > 0 ? resection_perf::formatTime(ns) : std::string("n/a");
        };
        const auto ratio = [t](double ns) {
            char buf[16] = "n/a";
            if (ns > 0)
                std::snprintf(buf, sizeof buf, "%.1f", t / ns);
            return std::string(buf);
        };
        std::printf("%8.0f %8d %12s %12s %12s %10s %10s %6s\n", x, blockOf(s).observations.rows,
                    time(t).c_str(), time(ref).c_str(), time(it).c_str(), ratio(ref).c_str(),
                    ratio(it).c_str(), a);
        lx.push_back(std::log(x)), ly.push_back(std::log(t));
        prevS = x, prevT = t;
    }
    if (lx.size() < 2)
        return;
    std::printf("least-squares exponent over the sweep: a = %.2f\n",
                resection_perf::logLogSlope(lx, ly));
}

}  // namespace

int main(int argc, char** argv)
{
    const int sweep = sweepOf(argc, argv);
    const bool full = sweep > 0;
    const std::vector<BlockSize> sizes = sizesOf(sweep);
    const auto prepare = [&sizes] {
        cv::setNumThreads(1);
        for (const BlockSize& s : sizes)
            blocks()[{s.photos, s.points}] = std::make_unique<Block>(makeBlock(s));
        for (const BlockSize& s : sizes)
            for (const char* solver : kSolvers)
            {
                const std::string name = sizeName(s) + "/" + solver;
                auto* bm =
                    benchmark::RegisterBenchmark(name.c_str(), [s, solver](benchmark::State& st) {
                        if (std::strcmp(solver, "ours") == 0)
                            benchmarkOurs(st, s);
                        else
                            benchmarkReference(st, s,
                                               std::strcmp(solver, "cv_AP3P") == 0
                                                   ? cv::SOLVEPNP_AP3P
                                                   : cv::SOLVEPNP_ITERATIVE);
                    });
                bm->Unit(benchmark::kMillisecond);
            }
    };
    const auto after = [sweep, full, &sizes](const resection_perf::RatioReporter& r) {
        std::printf(
            "blocks: f = %.0f px, %d x %d, %.1f px noise, threshold 1 %% of the diagonal, "
            "one thread; %s sweep (RESECTION_PERF_BLOCK_SWEEP=full or large)\n",
            kFocal, kWidth, kHeight, kNoise,
            sweep == 2 ? "large"
            : full     ? "full"
                       : "quick");
        if (!full)
            return;
        std::vector<BlockSize> byPhotos, byPoints;
        for (const BlockSize& s : sizes)
        {
            if (s.points == kSweepFixedPoints)
                byPhotos.push_back(s);
            if (s.photos == kSweepFixedPhotos)
                byPoints.push_back(s);
        }
        std::sort(byPoints.begin(), byPoints.end(),
                  [](const BlockSize& a, const BlockSize& b) { return a.points < b.points; });
        printGrowth(r, byPhotos, true);
        printGrowth(r, byPoints, false);
    };
    return resection_perf::runMain(argc, argv, "perf_block", prepare, after);
}
