// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Bundle adjustment: the time of the self-calibrating bundle adjustment cv::resection::adjustBundle
// (bundle.hpp) on synthetic aerial blocks of known truth, against their size; Ceres threads 1 and
// 2, DENSE_SCHUR and SPARSE_SCHUR, standard deviations on and off; and the whole real-block run
// (orientBlock + adjustBundle + covariance) on the DBAT block when it is present.
//
// The blocks (makeBlock, seeded, generated before any timing; SplitMix64 of src/random.hpp and the
// portable Gaussian of calibration_block.hpp, so the draws are the same on every platform):
//  - photographs: `photos` stations on a grid of strips at flying height 1 (+-2 %), 0.4 apart in
//    both directions (60 % forward and side overlap), taken in serpentine order; each tilted up to
//    5 deg in a random direction and rolled by 90 (k mod 4) deg about its axis;
//  - camera (the truth): 3000 x 3000 px, c = 3012.5 px, principal point (11.3, -7.9) px,
//    K1 = -3e-9, K2 = 2.6e-16 px^-2/-4 (about -8 px at the edge), P1 = 2e-7, P2 = -1e-7 px^-1
//    (bundle.hpp's eq. 36 in pixels); footprint about 1 x 1 at the ground;
//  - points: `points` points over the strips' area, ground height 0.15 sin(..) cos(..) +- 0.05,
//    drawn until that many are seen (1 px inside the image) by at least 3 photographs: about 6
//    rays per point whatever the size. Observed pixel = projection + N(0, 0.5^2) px.
//  - start: the perturbed truth (rotations 0.005 rad and centres 0.01 per axis, points 0.005,
//    uniform), the nominal camera c = 3000 px, principal point at the centre, no distortion;
//    INTERIOR_PAPER (c, x0, y0, K1, K2, P1, P2), minimal datum (BUNDLE_DATUM_MINIMAL, chosen;
//    the free datum's covariance is a dense SVD of all unknowns, infeasible beyond small blocks).
//
// Benchmarks (one adjustBundle call per iteration; cv::setNumThreads(1); process CPU time, so
// Ceres' worker threads count, and the run names of adjustBundle end in /process_time; the wall
// time per call is kept too, for the table):
//  photos:<n>/points:<P>/sparse_t1      SPARSE_SCHUR, 1 thread, precisions off
//  photos:<n>/points:<P>/sparse_t2      the same with 2 threads
//  photos:<n>/points:<P>/dense_t1, _t2  DENSE_SCHUR (up to kMaxDensePhotos photographs)
//  photos:<n>/points:<P>/sparse_t1_cov  SPARSE_SCHUR, 1 thread, precisions on (Ceres covariance of
//                                       every unknown; up to kMaxCovPoints points)
//  photos:<n>/points:<P>/cv_project     the reference unit: one cv::projectPoints pass over every
//                                       observation (per photograph, true pose, OpenCV's model of
//                                       the true camera), i.e. one evaluation of the residuals
//  photos:<n>/points:<P>/cv_refineLM    cv::solvePnPRefineLM once per photograph from the
//                                       perturbed pose on its true points (motion-only LM)
//  dbat/orient_adjust_cov               the DBAT block (../shared/data/dbat_camcal; skipped when
//                                       absent): readBlock outside the timing, then orientBlock +
//                                       adjustBundle (INTERIOR_ALL, 4 control points weighted 1 mm,
//                                       precisions on), as test_bundle.cpp calibrateRealBlock
// There is no bundle adjuster among the dependencies: the ratios of perf/peers.json are against
// the two OpenCV reference units (how many residual passes / per-photograph refinements the
// adjustment costs); sparse / dense and 2 threads / 1 are printed in the growth table.
//
// Default run (ctest's smoke run, perf/run.sh): the blocks of kQuick. The sweep (kSweep) with
// RESECTION_PERF_BUNDLE_SWEEP=full or --bundle_sweep=full prints the growth table: per size the
// wall times, iterations, time per iteration, covariance time (precisions on - off), the ratios,
// and the exponent a of time ~ observations^a.
#include <benchmark/benchmark.h>

#include "ratio_reporter.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/resection/block.hpp>
#include <opencv2/resection/block_io.hpp>
#include <opencv2/resection/bundle.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "calibration_block.hpp"

namespace {

namespace rs = cv::resection;
using resection_test::BrownInterior;
using resection_test::calibration_detail::SplitMix64;

constexpr std::uint64_t kSeed = 20250101u;
constexpr int kSide = 3000;  // square image, px
constexpr double kNoise = 0.5, kSpacing = 0.4, kMargin = 1.0;
constexpr int kMinRays = 3;
const BrownInterior kTruth{3012.5, 11.3, -7.9, -3e-9, 2.6e-16, 2e-7, -1e-7};
constexpr double kNominalC = 3000.0;

struct BlockSize
{
    int photos, points;
};

const BlockSize kQuick[] = {{10, 60}, {20, 500}};
const BlockSize kSweep[] = {{10, 60},    {20, 500},    {50, 2000},
                            {100, 5000}, {200, 20000}, {500, 50000}};
constexpr int kMaxDensePhotos = 500;
constexpr int kMaxCovPoints = 5000;

struct Block
{
    BlockSize size{0, 0};
    cv::Mat observations;  //!< N x 4 CV_64F (image, id, u, v)
    std::vector<cv::Matx33d> R;
    std::vector<cv::Vec3d> C;
    std::vector<cv::Vec3d> X;
    std::vector<std::vector<int>> seen;  //!< per photograph, the indices of its points
    std::vector<std::vector<cv::Point2d>> pixels;
    std::vector<rs::BlockImage> start;  //!< the perturbed truth
    cv::Mat startIds, startPoints;
    cv::Matx33d K;  //!< OpenCV's model of the true camera (interiorToOpenCV)
    cv::Mat dist;
};

double uniform(SplitMix64& rng, double lo, double hi) { return lo + (hi - lo) * rng.unit(); }

//! Station k of n: grid of strips (serpentine), tilt <= 5 deg, kappa 90 (k mod 4) deg.
void addStation(Block& b, int k, int columns, SplitMix64& rng)
{
    const int row = k / columns, i = k % columns, col = row % 2 ? columns - 1 - i : i;
    b.C.emplace_back(kSpacing * col, kSpacing * row, 1.0 + uniform(rng, -0.02, 0.02));
    const double kappa = 0.5 * CV_PI * (k % 4), tilt = uniform(rng, 0, 5) * CV_PI / 180.0,
                 dir = uniform(rng, 0, 2 * CV_PI);
    cv::Matx33d Rk, Rt;
    cv::Rodrigues(cv::Vec3d(0, 0, kappa), Rk);
    cv::Rodrigues(cv::Vec3d(tilt * std::cos(dir), tilt * std::sin(dir), 0), Rt);
    b.R.push_back(Rt * Rk * cv::Matx33d::diag(cv::Vec3d(1, -1, -1)));  // nadir: camera z down
}

//! Measured pixel of X in photograph k (eq. 36 inverted); false when not 1 px inside the image.
bool measure(const Block& b, int k, const cv::Vec3d& X, cv::Point2d& px)
{
    const cv::Vec3d q = b.R[(size_t)k] * (X - b.C[(size_t)k]);
    if (!(q[2] > 0))
        return false;
    const cv::Vec2d ideal(kTruth.c * q[0] / q[2], -kTruth.c * q[1] / q[2]);
    const double half = 0.5 * kSide;
    if (std::abs(ideal[0]) > half + 50 || std::abs(ideal[1]) > half + 50)
        return false;
    // in kilopixels, where the inversion's tolerance (1e-12) is far above the rounding
    const double kilo = 1e-3;
    const BrownInterior scaled{kTruth.c * kilo,
                               kTruth.x0 * kilo,
                               kTruth.y0 * kilo,
                               kTruth.K1 / (kilo * kilo),
                               kTruth.K2 / std::pow(kilo, 4),
                               kTruth.P1 / kilo,
                               kTruth.P2 / kilo};
    const cv::Vec2d m = resection_test::measuredFromIdeal(scaled, ideal * kilo) / kilo;
    if (std::abs(m[0]) > half - 1 - 4 * kNoise || std::abs(m[1]) > half - 1 - 4 * kNoise)
        return false;
    px = cv::Point2d(half + m[0], half - m[1]);
    return true;
}

//! Points over the strips' area until `points` are seen by >= kMinRays photographs; the rows.
void addPoints(Block& b, int columns, int rows, SplitMix64& rng, std::vector<double>& obs)
{
    b.seen.assign(b.C.size(), {});
    b.pixels.assign(b.C.size(), {});
    std::vector<std::pair<int, cv::Point2d>> hits;
    while ((int)b.X.size() < b.size.points)
    {
        const double x = uniform(rng, -0.3, kSpacing * (columns - 1) + 0.3),
                     y = uniform(rng, -0.3, kSpacing * (rows - 1) + 0.3);
        const cv::Vec3d X(x, y,
                          0.15 * std::sin(3.7 * x) * std::cos(2.9 * y) + uniform(rng, -0.05, 0.05));
        hits.clear();
        for (int k = 0; k < (int)b.C.size(); ++k)
        {
            cv::Point2d px;
            if (std::abs(b.C[(size_t)k][0] - x) < kMargin &&
                std::abs(b.C[(size_t)k][1] - y) < kMargin && measure(b, k, X, px))
                hits.emplace_back(k, px);
        }
        if ((int)hits.size() < kMinRays)
            continue;
        const int id = (int)b.X.size();
        b.X.push_back(X);
        for (const auto& h : hits)
        {
            double n1 = 0, n2 = 0;
            resection_test::calibration_detail::gaussianPair(rng, n1, n2);
            const cv::Point2d q(h.second.x + kNoise * n1, h.second.y + kNoise * n2);
            b.seen[(size_t)h.first].push_back(id);
            b.pixels[(size_t)h.first].push_back(q);
            obs.insert(obs.end(), {double(h.first), double(id), q.x, q.y});
        }
    }
}

//! The start of the adjustment: the truth perturbed uniformly.
void perturb(Block& b, SplitMix64& rng)
{
    const auto j = [&rng](double a) { return uniform(rng, -a, a); };
    for (size_t k = 0; k < b.C.size(); ++k)
    {
        cv::Matx33d dR;
        cv::Rodrigues(cv::Vec3d(j(0.005), j(0.005), j(0.005)), dR);
        rs::BlockImage im;
        im.oriented = true;
        im.R = dR * b.R[k];
        im.centre = b.C[k] + cv::Vec3d(j(0.01), j(0.01), j(0.01));
        b.start.push_back(im);
    }
    b.startIds = cv::Mat((int)b.X.size(), 1, CV_32S);
    b.startPoints = cv::Mat((int)b.X.size(), 3, CV_64F);
    for (int p = 0; p < (int)b.X.size(); ++p)
    {
        b.startIds.at<int>(p) = p;
        for (int i = 0; i < 3; ++i)
            b.startPoints.at<double>(p, i) = b.X[(size_t)p][i] + j(0.005);
    }
}

rs::InteriorOrientation nominalInterior()
{
    rs::BlockCamera cam;
    cam.imageSize = cv::Size(kSide, kSide);
    cam.principalDistance = kNominalC;
    return rs::interiorFromBlockCamera(cam);
}

Block makeBlock(BlockSize size)
{
    SplitMix64 rng(kSeed + 7919u * static_cast<std::uint64_t>(size.photos) +
                   static_cast<std::uint64_t>(size.points));
    Block b;
    b.size = size;
    const int rows = std::max(1, (int)std::lround(std::sqrt((double)size.photos)));
    const int columns = (size.photos + rows - 1) / rows;
    for (int k = 0; k < size.photos; ++k)
        addStation(b, k, columns, rng);
    std::vector<double> obs;
    addPoints(b, columns, (size.photos + columns - 1) / columns, rng, obs);
    b.observations = cv::Mat((int)obs.size() / 4, 4, CV_64F, obs.data()).clone();
    perturb(b, rng);
    rs::InteriorOrientation truth = nominalInterior();
    truth.c = kTruth.c, truth.x0 = kTruth.x0, truth.y0 = kTruth.y0;
    truth.K1 = kTruth.K1, truth.K2 = kTruth.K2, truth.P1 = kTruth.P1, truth.P2 = kTruth.P2;
    cv::Mat K;
    rs::interiorToOpenCV(truth, K, b.dist);
    b.K = cv::Matx33d(K);
    return b;
}

std::string sizeName(BlockSize s)
{
    return "photos:" + std::to_string(s.photos) + "/points:" + std::to_string(s.points);
}

// 0 quick (default), 1 full: from RESECTION_PERF_BUNDLE_SWEEP or --bundle_sweep=, which is taken
// out of argv (Google Benchmark rejects flags it does not know).
int sweepOf(int& argc, char** argv)
{
    int sweep = 0;
    if (const char* e = std::getenv("RESECTION_PERF_BUNDLE_SWEEP"))
        sweep = std::strcmp(e, "full") == 0;
    const char* flag = "--bundle_sweep=";
    int out = 1;
    for (int i = 1; i < argc; ++i)
    {
        if (std::strncmp(argv[i], flag, std::strlen(flag)) == 0)
            sweep = std::strcmp(argv[i] + std::strlen(flag), "full") == 0;
        else
            argv[out++] = argv[i];
    }
    argc = out;
    return sweep;
}

std::map<std::pair<int, int>, std::unique_ptr<Block>>& blocks()
{
    static std::map<std::pair<int, int>, std::unique_ptr<Block>> b;
    return b;
}

const Block& blockOf(BlockSize s) { return *blocks().at({s.photos, s.points}); }

//! What the table needs beyond Google Benchmark's CPU time: wall times and the adjustment's figures.
struct Record
{
    std::vector<double> wall;  //!< seconds per call
    int iterations = 0, observations = 0, unknowns = 0;
    double sigma0 = 0, rms = 0, cError = 0;
    bool converged = false, precisions = false;
};

std::map<std::string, Record>& records()
{
    static std::map<std::string, Record> r;
    return r;
}

double medianWall(const std::string& name)
{
    const auto it = records().find(name);
    if (it == records().end() || it->second.wall.empty())
        return -1;
    std::vector<double> w = it->second.wall;
    std::sort(w.begin(), w.end());
    const size_t h = w.size() / 2;
    return w.size() % 2 ? w[h] : 0.5 * (w[h - 1] + w[h]);
}

double secondsSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Variant
{
    const char* name;
    int solver, threads;
    bool precisions;
};

const Variant kVariants[] = {{"sparse_t1", rs::BUNDLE_SOLVER_SPARSE_SCHUR, 1, false},
                             {"sparse_t2", rs::BUNDLE_SOLVER_SPARSE_SCHUR, 2, false},
                             {"dense_t1", rs::BUNDLE_SOLVER_DENSE_SCHUR, 1, false},
                             {"dense_t2", rs::BUNDLE_SOLVER_DENSE_SCHUR, 2, false},
                             {"sparse_t1_cov", rs::BUNDLE_SOLVER_SPARSE_SCHUR, 1, true}};

bool feasible(const Variant& v, BlockSize s)
{
    if (v.solver == rs::BUNDLE_SOLVER_DENSE_SCHUR && s.photos > kMaxDensePhotos)
        return false;
    return !v.precisions || s.points <= kMaxCovPoints;
}

void benchmarkOurs(benchmark::State& state, BlockSize size, const Variant& v,
                   const std::string& name)
{
    const Block& b = blockOf(size);
    rs::BundleOptions o;
    o.calibrate = rs::INTERIOR_PAPER;
    o.datum = rs::BUNDLE_DATUM_MINIMAL;
    o.linearSolver = v.solver;
    o.threads = v.threads;
    o.precisions = v.precisions;
    std::vector<rs::InteriorOrientation> cal;
    std::vector<rs::BundleImage> images;
    cv::Mat ids, X, sigmas;
    rs::BundleReport rep;
    Record& rec = records()[name];
    for (auto _ : state)
    {
        const auto t0 = std::chrono::steady_clock::now();
        try
        {
            rs::adjustBundle(b.observations, {nominalInterior()}, cv::noArray(), b.start,
                             b.startIds, b.startPoints, cal, images, ids, X, sigmas, rep, o);
        }
        catch (const cv::Exception& e)
        {
            state.SkipWithError(e.what());
            return;
        }
        rec.wall.push_back(secondsSince(t0));
        benchmark::ClobberMemory();
    }
    rec.iterations = rep.iterations, rec.observations = rep.observations;
    rec.unknowns = rep.unknowns, rec.sigma0 = rep.sigma0, rec.rms = rep.rmsError;
    rec.converged = rep.converged, rec.precisions = rep.precisionsComputed;
    rec.cError = cal.empty() ? 0 : cal[0].c - kTruth.c;
    state.counters["iters"] = rep.iterations;
    state.counters["obs"] = rep.observations;
    state.counters["sigma0_px"] = rep.sigma0;
    state.counters["dc_px"] = rec.cError;
    if (v.precisions)
        state.counters["sd_c_px"] = rep.cameraSigmas.empty() ? 0 : rep.cameraSigmas[0].c;
}

//! One cv::projectPoints pass over every observation: one evaluation of the residuals.
void benchmarkProject(benchmark::State& state, BlockSize size)
{
    const Block& b = blockOf(size);
    std::vector<std::vector<cv::Point3d>> object(b.R.size());
    std::vector<cv::Vec3d> rvec(b.R.size()), tvec(b.R.size());
    for (size_t k = 0; k < b.R.size(); ++k)
    {
        for (int p : b.seen[k])
            object[k].emplace_back(b.X[(size_t)p]);
        cv::Rodrigues(b.R[k], rvec[k]);
        tvec[k] = -(b.R[k] * b.C[k]);
    }
    std::vector<cv::Point2d> uv;
    for (auto _ : state)
        for (size_t k = 0; k < b.R.size(); ++k)
        {
            cv::projectPoints(object[k], rvec[k], tvec[k], b.K, b.dist, uv);
            benchmark::DoNotOptimize(uv.data());
        }
    state.counters["obs"] = b.observations.rows;
}

//! cv::solvePnPRefineLM once per photograph, from the perturbed pose, on its true points.
void benchmarkRefine(benchmark::State& state, BlockSize size)
{
    const Block& b = blockOf(size);
    std::vector<std::vector<cv::Point3d>> object(b.R.size());
    std::vector<cv::Vec3d> rvec0(b.R.size()), tvec0(b.R.size());
    for (size_t k = 0; k < b.R.size(); ++k)
    {
        for (int p : b.seen[k])
            object[k].emplace_back(b.X[(size_t)p]);
        cv::Rodrigues(b.start[k].R, rvec0[k]);
        tvec0[k] = -(b.start[k].R * b.start[k].centre);
    }
    cv::Mat rvec, tvec;
    for (auto _ : state)
        for (size_t k = 0; k < b.R.size(); ++k)
        {
            rvec = cv::Mat(rvec0[k]).clone(), tvec = cv::Mat(tvec0[k]).clone();
            cv::solvePnPRefineLM(object[k], b.pixels[k], b.K, b.dist, rvec, tvec);
            benchmark::ClobberMemory();
        }
    state.counters["photos"] = size.photos;
}

std::string realBlockPath()
{
    return std::string(RESECTION_TEST_DATA_DIR) +
           "/../../../shared/data/dbat_camcal/camcal_observations.yml";
}

//! The DBAT block as test_bundle.cpp's calibrateRealBlock (control weighted 1 mm).
void benchmarkRealBlock(benchmark::State& state)
{
    cv::Mat obs, control;
    std::vector<rs::BlockCamera> cams;
    std::vector<cv::String> names;
    rs::BlockOptions bo;
    rs::readBlock(realBlockPath(), obs, cams, control, names, bo);
    rs::BundleOptions o;
    o.calibrate = rs::INTERIOR_ALL;
    o.controlSigma = 0.001;
    std::vector<rs::BlockImage> approx;
    cv::Mat ids, X, rays, outIds, outX, outS;
    rs::BlockReport br;
    std::vector<rs::InteriorOrientation> cal;
    std::vector<rs::BundleImage> images;
    rs::BundleReport rep;
    Record& rec = records()["dbat/orient_adjust_cov"];
    int oriented = 0;
    for (auto _ : state)
    {
        const auto t0 = std::chrono::steady_clock::now();
        try
        {
            oriented = rs::orientBlock(obs, cams, control, approx, ids, X, rays, br, bo);
            rs::adjustBundle(obs, {rs::interiorFromBlockCamera(cams[0])}, control, approx, ids, X,
                             cal, images, outIds, outX, outS, rep, o);
        }
        catch (const cv::Exception& e)
        {
            state.SkipWithError(e.what());
            return;
        }
        rec.wall.push_back(secondsSince(t0));
        benchmark::ClobberMemory();
    }
    rec.iterations = rep.iterations, rec.observations = rep.observations;
    rec.sigma0 = rep.sigma0, rec.rms = rep.rmsError, rec.precisions = rep.precisionsComputed;
    state.counters["oriented"] = oriented;
    state.counters["obs"] = rep.observations;
    state.counters["iters"] = rep.iterations;
    state.counters["sigma0_px"] = rep.sigma0;
    state.counters["bundle_s"] = rep.seconds;
}

std::string wallText(double s)
{
    return s > 0 ? resection_perf::formatTime(s * 1e9) : std::string("-");
}

std::string ratioText(double a, double b)
{
    char buf[16] = "-";
    if (a > 0 && b > 0)
        std::snprintf(buf, sizeof buf, "%.2f", a / b);
    return buf;
}

//! One line of the growth table; returns the wall time of sparse_t1 (or -1).
double printRow(const resection_perf::RatioReporter& r, BlockSize s, double prevObs, double prevT)
{
    const std::string n = sizeName(s) + "/";
    const double t1 = medianWall(n + "sparse_t1"), t2 = medianWall(n + "sparse_t2"),
                 d1 = medianWall(n + "dense_t1"), cov = medianWall(n + "sparse_t1_cov");
    const double proj = r.nanoseconds(n + "cv_project") * 1e-9;
    if (t1 <= 0)
        return -1;
    const Record& rec = records()[n + "sparse_t1"];
    char a[16] = "", perIt[32] = "-";
    if (prevT > 0)
        std::snprintf(a, sizeof a, "%.2f",
                      std::log(t1 / prevT) / std::log(rec.observations / prevObs));
    if (rec.iterations > 0)
        std::snprintf(perIt, sizeof perIt, "%s", wallText(t1 / rec.iterations).c_str());
    std::printf("%6d %6d %8d %8d %5d %11s %10s %11s %6s %11s %6s %11s %7s %7.0f %5s\n", s.photos,
                s.points, rec.observations, rec.unknowns, rec.iterations, wallText(t1).c_str(),
                perIt, wallText(t2).c_str(), ratioText(t1, t2).c_str(), wallText(d1).c_str(),
                ratioText(d1, t1).c_str(), wallText(cov > 0 ? cov - t1 : -1).c_str(),
                ratioText(cov, t1).c_str(), proj > 0 ? t1 / proj : 0.0, a);
    return t1;
}

//! The growth table of the sweep and the least-squares exponent of time ~ observations^a.
void printGrowth(const resection_perf::RatioReporter& r, const std::vector<BlockSize>& sizes)
{
    std::printf(
        "\ngrowth (wall time, median over the repetitions; sparse = SPARSE_SCHUR 1 thread, "
        "precisions off; cov = precisions on - off; proj = one cv::projectPoints pass):\n");
    std::printf("%6s %6s %8s %8s %5s %11s %10s %11s %6s %11s %6s %11s %7s %7s %5s\n", "photos",
                "points", "obs", "unknowns", "iters", "sparse", "per iter", "sparse_t2", "t1/t2",
                "dense", "d/s", "cov", "cov+/-", "/proj", "a");
    std::vector<double> lx, ly;
    double prevObs = 0, prevT = 0;
    for (const BlockSize& s : sizes)
    {
        const double t = printRow(r, s, prevObs, prevT);
        if (t <= 0)
            continue;
        prevObs = records()[sizeName(s) + "/sparse_t1"].observations, prevT = t;
        lx.push_back(std::log(prevObs)), ly.push_back(std::log(t));
    }
    if (lx.size() < 2)
        return;
    std::printf("least-squares exponent over the sweep: time ~ observations^%.2f\n",
                resection_perf::logLogSlope(lx, ly));
}

void printAccuracy(const std::vector<BlockSize>& sizes)
{
    std::printf("\nper block (sparse_t1): converged, sigma0 (px), RMS (px), c - truth (px):\n");
    for (const BlockSize& s : sizes)
    {
        const auto it = records().find(sizeName(s) + "/sparse_t1");
        if (it != records().end() && !it->second.wall.empty())
            std::printf("  %-24s %d %.3f %.3f %+.3f\n", sizeName(s).c_str(), it->second.converged,
                        it->second.sigma0, it->second.rms, it->second.cError);
    }
    const auto dbat = records().find("dbat/orient_adjust_cov");
    if (dbat != records().end() && !dbat->second.wall.empty())
        std::printf(
            "  DBAT block: %s per orientBlock + adjustBundle + covariance, %d observations, "
            "%d iterations, sigma0 %.3f px\n",
            wallText(medianWall("dbat/orient_adjust_cov")).c_str(), dbat->second.observations,
            dbat->second.iterations, dbat->second.sigma0);
}

void registerSize(BlockSize s)
{
    for (const Variant& v : kVariants)
    {
        if (!feasible(v, s))
            continue;
        const std::string name = sizeName(s) + "/" + v.name;
        benchmark::RegisterBenchmark(
            name.c_str(), [s, v, name](benchmark::State& st) { benchmarkOurs(st, s, v, name); })
            ->Unit(benchmark::kMillisecond)
            ->MeasureProcessCPUTime();
    }
    benchmark::RegisterBenchmark((sizeName(s) + "/cv_project").c_str(), [s](benchmark::State& st) {
        benchmarkProject(st, s);
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((sizeName(s) + "/cv_refineLM").c_str(), [s](benchmark::State& st) {
        benchmarkRefine(st, s);
    })->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv)
{
    const bool full = sweepOf(argc, argv) > 0;
    const std::vector<BlockSize> sizes =
        full ? std::vector<BlockSize>(std::begin(kSweep), std::end(kSweep))
             : std::vector<BlockSize>(std::begin(kQuick), std::end(kQuick));
    const bool real = std::ifstream(realBlockPath()).good();
    const auto prepare = [&sizes, real] {
        cv::setNumThreads(1);
        for (const BlockSize& s : sizes)
            blocks()[{s.photos, s.points}] = std::make_unique<Block>(makeBlock(s));
        for (const BlockSize& s : sizes)
            registerSize(s);
        if (real)
            benchmark::RegisterBenchmark("dbat/orient_adjust_cov", benchmarkRealBlock)
                ->Unit(benchmark::kMillisecond)
                ->MeasureProcessCPUTime();
    };
    const auto after = [full, real, &sizes](const resection_perf::RatioReporter& r) {
        std::printf(
            "blocks: %d x %d px, c = %.1f px, %.1f px noise, INTERIOR_PAPER, minimal datum, "
            "perturbed truth as the start; %s sweep (RESECTION_PERF_BUNDLE_SWEEP=full)%s\n",
            kSide, kSide, kTruth.c, kNoise, full ? "full" : "quick",
            real ? "" : "; DBAT block absent: skipped");
        printAccuracy(sizes);
        if (full)
            printGrowth(r, sizes);
    };
    return resection_perf::runMain(argc, argv, "perf_bundle", prepare, after);
}
