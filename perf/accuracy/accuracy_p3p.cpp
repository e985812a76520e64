// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
//
// Every P3P solver of the module beside its peers on the SAME large instance sets of
// test/common/p3p_instances.hpp, in one run; writes CSV + Markdown tables and the data of the
// plots (perf/accuracy/plot_accuracy.py draws them). doc/accuracy.md defines every column; in short:
//
//  Solvers: cv::resection::solveP3P (the cv:: entry: pixels, K, std::vector<Mat> outputs), the
//  kernel core::solveP3PZengWang (unit bearings), the kernel with the approximate solutions of
//  noisy data (core::solveP3PZengWangApproximate, default P3PParams::maxRayError), cv::solveP3P SOLVEPNP_P3P and SOLVEPNP_AP3P
//  (pixels, K), OpenGV p3p_kneip and p3p_gao (unit bearings, adapter built outside the timing).
//
//  Sets: General at each noise level (default 0, 0.5, 1 px; i.i.d. Gaussian on u and v of all four
//  points, the same standard-normal draws scaled by sigma at every level), the degenerate families
//  of doc/p3p.md ("Robustness") at noise 0, and the danger-cylinder sweep (rho fixed per row, both sides).
//
//  Error of a returned pose (R, t): e = ||R - R*||_F + ||C - C*|| / scale (C = -R^T t the station,
//  scale the largest station-to-point distance of points 1-3; scale-free, as in
//  test/test_p3p_random.cpp). The best solution minimises e. Rotation error: angle of R R*^T;
//  translation error: ||C - C*|| / scale.
//  Found: e(best) < tau(sigma) = 1e-6 + k_tau sigma / f (f = fx; k_tau = 100 by default).
//  Strict (noise-free sets only): e(best) < 1e-9.
//  Spurious: a returned pose that is not the true one (e >= tau) and is not a solution of the
//  given data either: a non-finite pose, a point 1-3 behind the camera, or a reprojection error of
//  a point 1-3 above rho_px = 0.01 px against the (noisy) input pixels.
//  4th-point pick: the returned pose with the smallest reprojection error of point 4 is the true
//  one (e < tau) -- what a caller choosing by a fourth point gets.
//  Time: wall time of the solver calls alone (inputs prepared beforehand; the timed loop only
//  copies the raw outputs into a fixed array), per call, summed over chunks of 256 instances in
//  which the solvers take turns (the order rotates per chunk). Ratios are to cv::solveP3P P3P in
//  the same set of the same run.
//
// Determinism: instance i of a set is a pure function of (family, seed, i[, rho]) and its noise of
// (seed, i); results are stored per instance and reduced in index order, so every number except
// the times is identical for any --threads. Times are meaningful with --threads 1 on a quiet
// machine; with more threads they include the contention.
//
// Usage: accuracy_p3p [--out DIR] [--instances N] [--family-instances N] [--cylinder-instances N]
//                     [--noise 0,0.5,1] [--threads T] [--seed S] [--ktau K] [--smoke]
// Under AddressSanitizer: see perf/perf_p3p.cpp for the allocator switch (before any Eigen include).
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <opencv2/calib3d.hpp>
#include <opencv2/resection.hpp>

#ifdef RESECTION_HAVE_OPENGV
#include <opengv/absolute_pose/CentralAbsoluteAdapter.hpp>
#include <opengv/absolute_pose/methods.hpp>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "accuracy_common.hpp"
#include "p3p_core.hpp"
#include "p3p_instances.hpp"

namespace {

using namespace resection_accuracy;
using namespace resection_test;

constexpr double kStrictTolerance = 1e-9;  // noise-free sets: a correct solver lands ~1e-12
constexpr double kSpuriousPx = 0.01;       // reprojection of points 1-3 beyond this: not a solution
constexpr size_t kChunk = 256;             // instances per timed chunk
constexpr int kMaxPoses = 8;               // stored per call (P3P returns at most 4)

// ---- solvers --------------------------------------------------------------------------------------

struct Pose
{
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
};

// What a timed call leaves behind: the solver's raw numbers (decoded after the timing).
struct Raw
{
    int count = 0;  // solutions returned (may exceed kMaxPoses; only the first are kept)
    bool threw = false;
    double v[kMaxPoses][12];
};

// One instance with its (noisy) observations in every solver's input format.
struct Input
{
    Instance truth;
    Eigen::Matrix<double, 2, 4> uv;        // noisy pixels
    Eigen::Matrix<double, 3, 4> bearings;  // unit rays of the noisy pixels (OpenCV frame)
    Eigen::Matrix3d X3, B3;  // points 1-3 and their bearings (columns), for the kernel
    std::vector<cv::Point3d> objectCv;
    std::vector<cv::Point2d> pixelsCv;
    cv::Matx33d K;
#ifdef RESECTION_HAVE_OPENGV
    opengv::bearingVectors_t gvBearings;
    opengv::points_t gvPoints;
    std::unique_ptr<opengv::absolute_pose::CentralAbsoluteAdapter> adapter;
#endif
};

// Per-thread scratch space of the solvers (outputs reused across calls, as a caller would).
struct Workspace
{
    std::vector<cv::Mat> rvecs, tvecs;
    std::vector<cv::resection::core::P3PSolution> solutions;
    Workspace() { solutions.reserve(16); }
};

enum class Decode
{
    RvecTvec,        // v = rvec, tvec
    RStation,        // v = R (row-major), station
    OpenGVTransform  // v = [R_wc | c] (row-major 3x4)
};

struct SolverDef
{
    std::string name;  // table label
    std::string key;   // CSV / file key
    Decode decode;
    std::function<void(const Input&, Raw&, Workspace&)> solve;
};

void copyRvecTvec(const std::vector<cv::Mat>& rvecs, const std::vector<cv::Mat>& tvecs, Raw& raw)
{
    raw.count = static_cast<int>(std::min(rvecs.size(), tvecs.size()));
    const int n = std::min(raw.count, kMaxPoses);
    for (int k = 0; k < n; ++k)
    {
        const cv::Mat& r = rvecs[static_cast<size_t>(k)];
        const cv::Mat& t = tvecs[static_cast<size_t>(k)];
        if (r.depth() == CV_64F && t.depth() == CV_64F && r.isContinuous() && t.isContinuous() &&
            r.total() * r.channels() == 3 && t.total() * t.channels() == 3)
        {
            std::memcpy(raw.v[k], r.ptr<double>(), 3 * sizeof(double));
            std::memcpy(raw.v[k] + 3, t.ptr<double>(), 3 * sizeof(double));
        }
        else
        {
            cv::Mat rd, td;
            r.reshape(1, 3).convertTo(rd, CV_64F);
            t.reshape(1, 3).convertTo(td, CV_64F);
            for (int i = 0; i < 3; ++i)
            {
                raw.v[k][i] = rd.at<double>(i);
                raw.v[k][3 + i] = td.at<double>(i);
            }
        }
    }
}

// The kernel's solutions as raw poses (R row-major, then the station), at most kMaxPoses.
void rawFromKernel(const std::vector<cv::resection::core::P3PSolution>& solutions, Raw& raw)
{
    raw.count = static_cast<int>(solutions.size());
    const int n = std::min(raw.count, kMaxPoses);
    for (int k = 0; k < n; ++k)
    {
        const auto& sol = solutions[static_cast<size_t>(k)];
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                raw.v[k][3 * r + c] = sol.R(r, c);
        for (int i = 0; i < 3; ++i)
            raw.v[k][9 + i] = sol.station[i];
    }
}

std::vector<SolverDef> solvers()
{
    std::vector<SolverDef> s;
    s.push_back({"resection::solveP3P", "resection_solveP3P", Decode::RvecTvec,
                 [](const Input& in, Raw& raw, Workspace& w) {
                     try
                     {
                         cv::resection::solveP3P(in.objectCv, in.pixelsCv, in.K, cv::noArray(),
                                                 w.rvecs, w.tvecs);
                         copyRvecTvec(w.rvecs, w.tvecs, raw);
                     }
                     catch (const cv::Exception&)
                     {
                         raw.threw = true;
                         raw.count = 0;
                     }
                 }});
    s.push_back({"resection core", "resection_core", Decode::RStation,
                 [](const Input& in, Raw& raw, Workspace& w) {
                     w.solutions.clear();
                     cv::resection::core::solveP3PZengWang(in.X3, in.B3, w.solutions);
                     rawFromKernel(w.solutions, raw);
                 }});
    s.push_back({"resection core + approx", "resection_core_approx", Decode::RStation,
                 [](const Input& in, Raw& raw, Workspace& w) {
                     w.solutions.clear();
                     cv::resection::core::solveP3PZengWangApproximate(
                         in.X3, in.B3, cv::resection::P3PParams().maxRayError, w.solutions);
                     rawFromKernel(w.solutions, raw);
                 }});
    const auto opencv = [](int flags) {
        return [flags](const Input& in, Raw& raw, Workspace& w) {
            try
            {
                cv::solveP3P(in.objectCv, in.pixelsCv, in.K, cv::noArray(), w.rvecs, w.tvecs,
                             flags);
                copyRvecTvec(w.rvecs, w.tvecs, raw);
            }
            catch (const cv::Exception&)
            {
                raw.threw = true;
                raw.count = 0;
            }
        };
    };
    s.push_back({"cv::solveP3P P3P", "cv_P3P", Decode::RvecTvec, opencv(cv::SOLVEPNP_P3P)});
    s.push_back({"cv::solveP3P AP3P", "cv_AP3P", Decode::RvecTvec, opencv(cv::SOLVEPNP_AP3P)});
#ifdef RESECTION_HAVE_OPENGV
    const auto opengvSolver = [](bool gao) {
        return [gao](const Input& in, Raw& raw, Workspace&) {
            const opengv::transformations_t T = gao ? opengv::absolute_pose::p3p_gao(*in.adapter)
                                                    : opengv::absolute_pose::p3p_kneip(*in.adapter);
            raw.count = static_cast<int>(T.size());
            const int n = std::min(raw.count, kMaxPoses);
            for (int k = 0; k < n; ++k)
                for (int r = 0; r < 3; ++r)
                    for (int c = 0; c < 4; ++c)
                        raw.v[k][4 * r + c] = T[static_cast<size_t>(k)](r, c);
        };
    };
    s.push_back({"OpenGV p3p_kneip", "opengv_kneip", Decode::OpenGVTransform, opengvSolver(false)});
    s.push_back({"OpenGV p3p_gao", "opengv_gao", Decode::OpenGVTransform, opengvSolver(true)});
#endif
    return s;
}

Pose decodePose(Decode d, const double* v)
{
    Pose p;
    switch (d)
    {
    case Decode::RvecTvec:
        // Rodrigues by Eigen's angle-axis: well conditioned at every angle, 180 deg included.
        p.R = rotationFromRvec(Eigen::Vector3d(v[0], v[1], v[2]));
        p.t = Eigen::Vector3d(v[3], v[4], v[5]);
        break;
    case Decode::RStation: {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                p.R(r, c) = v[3 * r + c];
        p.t = -p.R * Eigen::Vector3d(v[9], v[10], v[11]);
        break;
    }
    case Decode::OpenGVTransform: {
        // OpenGV returns camera-to-world [R_wc | c]: R = R_wc^T, t = -R_wc^T c.
        Eigen::Matrix3d Rwc;
        Eigen::Vector3d c;
        for (int r = 0; r < 3; ++r)
        {
            for (int k = 0; k < 3; ++k)
                Rwc(r, k) = v[4 * r + k];
            c[r] = v[4 * r + 3];
        }
        p.R = Rwc.transpose();
        p.t = -Rwc.transpose() * c;
        break;
    }
    }
    return p;
}

// ---- instances and noise ------------------------------------------------------------------------

using Source = std::function<Instance(std::uint64_t index)>;

void prepare(Input& in, const Instance& truth, double sigma, std::uint64_t seed)
{
    in.truth = truth;
    in.uv = truth.uv;
    in.bearings = truth.bearings;
    if (sigma > 0.0)
    {
        // The same standard-normal draws at every noise level (common random numbers).
        Rng rng(splitmix64(seed ^ splitmix64(truth.index ^ 0x6E6F697365ull)));
        const Eigen::Matrix3d Kinv = truth.K.inverse();
        for (int i = 0; i < 4; ++i)
        {
            const double du = rng.normal(), dv = rng.normal();
            in.uv(0, i) += sigma * du;
            in.uv(1, i) += sigma * dv;
            in.bearings.col(i) =
                (Kinv * Eigen::Vector3d(in.uv(0, i), in.uv(1, i), 1.0)).normalized();
        }
    }
    in.X3 = truth.X.leftCols<3>();
    in.B3 = in.bearings.leftCols<3>();
    in.objectCv.assign(3, cv::Point3d());
    in.pixelsCv.assign(3, cv::Point2d());
    for (int i = 0; i < 3; ++i)
    {
        in.objectCv[static_cast<size_t>(i)] = {truth.X(0, i), truth.X(1, i), truth.X(2, i)};
        in.pixelsCv[static_cast<size_t>(i)] = {in.uv(0, i), in.uv(1, i)};
    }
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            in.K(r, c) = truth.K(r, c);
#ifdef RESECTION_HAVE_OPENGV
    in.gvBearings.resize(3);
    in.gvPoints.resize(3);
    for (int i = 0; i < 3; ++i)
    {
        in.gvBearings[static_cast<size_t>(i)] = in.bearings.col(i);
        in.gvPoints[static_cast<size_t>(i)] = truth.X.col(i);
    }
    // The adapter keeps references to the two vectors above; rebuilt outside the timing.
    in.adapter =
        std::make_unique<opengv::absolute_pose::CentralAbsoluteAdapter>(in.gvBearings, in.gvPoints);
#endif
}

//! Reprojection error (px) of object point i under a pose against the observed pixel; inf behind.
double reprojection(const Input& in, const Pose& p, int i)
{
    const Eigen::Vector3d xc = p.R * in.truth.X.col(i) + p.t;
    if (!(xc.z() > 0.0))
        return kInf;
    const Eigen::Vector3d q = in.truth.K * (xc / xc.z());
    const double e = (q.head<2>() - in.uv.col(i)).norm();
    return std::isfinite(e) ? e : kInf;
}

// ---- evaluation ---------------------------------------------------------------------------------

struct Counts
{
    std::uint64_t instances = 0, found = 0, strict = 0, solutions = 0, spurious = 0,
                  spuriousBehind = 0, withSpurious = 0, noSolution = 0, threw = 0, fourthPick = 0,
                  moreThan4 = 0;
    Timing time;  // of the solver calls (summed by ThreadTimings, not by merge)

    /// @brief Adds the counts (not the time) of another thread.
    void merge(const Counts& o)
    {
        for (std::uint64_t Counts::*m :
             {&Counts::instances, &Counts::found, &Counts::strict, &Counts::solutions,
              &Counts::spurious, &Counts::spuriousBehind, &Counts::withSpurious,
              &Counts::noSolution, &Counts::threw, &Counts::fourthPick, &Counts::moreThan4})
            this->*m += o.*m;
    }
};

struct SetSpec
{
    std::string group;   // "noise", "family", "cylinder"
    std::string family;  // family label
    double sigma = 0.0;  // px
    double rho = kNaN;   // cylinder rows
    size_t count = 0;
    Source source;
};

struct SolverResult
{
    Counts counts;
    std::vector<float> rot, trans, best;  // per instance (best solution; inf when none)
};

struct SetResult
{
    SetSpec spec;
    double tolerance = 0.0;
    std::vector<SolverResult> solver;
};

void evaluate(const Input& in, const Raw& raw, Decode decode, double tau, bool noiseFree, Counts& c,
              float& rot, float& trans, float& best)
{
    ++c.instances;
    c.solutions += static_cast<std::uint64_t>(raw.count);
    c.threw += raw.threw ? 1 : 0;
    c.moreThan4 += raw.count > 4 ? 1 : 0;
    c.noSolution += raw.count == 0 ? 1 : 0;
    double bestErr = kInf, bestRot = kInf, bestTrans = kInf, best4 = kInf;
    bool pick4True = false, picked = false;
    int spurious = 0, behind = 0;
    const int n = std::min(raw.count, kMaxPoses);
    for (int k = 0; k < n; ++k)
    {
        const Pose p = decodePose(decode, raw.v[k]);
        if (!p.R.allFinite() || !p.t.allFinite())
        {
            ++spurious;
            continue;
        }
        const PoseError e = poseError(in.truth, p.R, p.t);
        const double err = e.relative();
        const bool isTrue = err < tau;
        if (err < bestErr)
        {
            bestErr = err;
            bestRot = e.rotationAngle;
            bestTrans = e.stationRelative;
        }
        double res3 = 0.0;
        for (int i = 0; i < 3; ++i)
            res3 = std::max(res3, reprojection(in, p, i));
        if (!isTrue && !(res3 <= kSpuriousPx))
        {
            ++spurious;
            behind += std::isinf(res3) ? 1 : 0;
        }
        const double e4 = reprojection(in, p, 3);
        if (!picked || e4 < best4)
        {
            picked = true;
            best4 = e4;
            pick4True = isTrue;
        }
    }
    c.spurious += static_cast<std::uint64_t>(spurious);
    c.spuriousBehind += static_cast<std::uint64_t>(behind);
    c.withSpurious += spurious > 0 ? 1 : 0;
    c.found += bestErr < tau ? 1 : 0;
    c.strict += (noiseFree && bestErr < kStrictTolerance) ? 1 : 0;
    c.fourthPick += pick4True ? 1 : 0;
    rot = static_cast<float>(bestRot);
    trans = static_cast<float>(bestTrans);
    best = static_cast<float>(bestErr);
}

SetResult runSet(const SetSpec& spec, const std::vector<SolverDef>& defs, std::uint64_t seed,
                 int threads, double kTau)
{
    SetResult result;
    result.spec = spec;
    const size_t S = defs.size();
    result.solver.resize(S);
    for (auto& s : result.solver)
    {
        s.rot.assign(spec.count, 0.0f);
        s.trans.assign(spec.count, 0.0f);
        s.best.assign(spec.count, 0.0f);
    }
    std::vector<std::vector<Counts>> perThread(static_cast<size_t>(threads),
                                               std::vector<Counts>(S));
    ThreadTimings timings(threads, S);
    std::vector<double> tolerances(spec.count, 0.0);

    const auto worker = [&](size_t tid, ChunkQueue& queue) {
        std::vector<Input> inputs(kChunk);
        std::vector<Raw> raws(kChunk * S);
        Workspace ws;
        for (Chunk ch; queue.pop(ch);)
        {
            const size_t begin = ch.begin, m = ch.size;
            for (size_t j = 0; j < m; ++j)
                prepare(inputs[j], spec.source(begin + j), spec.sigma, seed);
            solveInTurn(ch, timings, tid, [&](size_t s, size_t j) {
                Raw& raw = raws[s * kChunk + j];
                raw.count = 0;
                raw.threw = false;
                defs[s].solve(inputs[j], raw, ws);
            });
            for (size_t j = 0; j < m; ++j)
            {
                const Input& in = inputs[j];
                const double tau = tolerance(spec.sigma, in.truth.K(0, 0), kTau);
                tolerances[begin + j] = tau;
                for (size_t s = 0; s < S; ++s)
                {
                    SolverResult& sr = result.solver[s];
                    evaluate(in, raws[s * kChunk + j], defs[s].decode, tau, spec.sigma == 0.0,
                             perThread[tid][s], sr.rot[begin + j], sr.trans[begin + j],
                             sr.best[begin + j]);
                }
            }
        }
    };
    forEachChunk(spec.count, kChunk, threads, worker, "set " + spec.family + ": ");
    for (size_t s = 0; s < S; ++s)
    {
        for (int t = 0; t < threads; ++t)
            result.solver[s].counts.merge(perThread[static_cast<size_t>(t)][s]);
        result.solver[s].counts.time = timings.total(s);
    }
    // One tolerance per set when f is the same for every instance (every family has fixed K).
    result.tolerance = spec.count ? tolerances[0] : 0.0;
    return result;
}

// ---- statistics and output -----------------------------------------------------------------------

struct Summary
{
    double medRot, p99Rot, medTrans, p99Trans, medBest, p99Best;
};

Summary summarise(SolverResult& r)
{
    std::vector<float> a = r.rot, b = r.trans, c = r.best;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    std::sort(c.begin(), c.end());
    return {quantileSorted(a, 0.5),  quantileSorted(a, 0.99), quantileSorted(b, 0.5),
            quantileSorted(b, 0.99), quantileSorted(c, 0.5),  quantileSorted(c, 0.99)};
}

std::string fmtPct(std::uint64_t num, std::uint64_t den, int digits = 3)
{
    if (den == 0)
        return "-";
    std::ostringstream os;
    os << std::fixed << std::setprecision(digits)
       << 100.0 * static_cast<double>(num) / static_cast<double>(den);
    return os.str();
}

struct Outputs
{
    std::ofstream csv, md, cdf, cyl;
};

const char* kCsvHeader =
    "group,family,noise_px,rho,solver,instances,tolerance,success_rate,strict_rate,"
    "median_rot_rad,p99_rot_rad,median_trans_rel,p99_trans_rel,median_err,p99_err,"
    "solutions_per_instance,spurious,spurious_behind,instances_with_spurious,no_solution,threw,"
    "more_than_4,"
    "fourth_point_pick_rate,ns_per_call,time_ratio_vs_cv_p3p";

void writeSet(SetResult& r, const std::vector<SolverDef>& defs, Outputs& out, bool markdownTable,
              bool cdf)
{
    const size_t S = defs.size();
    const size_t ref = indexOfKey(defs, "cv_P3P");
    const double refNs = ref < S ? r.solver[ref].counts.time.nsPerCall() : kNaN;
    const bool noiseFree = r.spec.sigma == 0.0;
    if (markdownTable)
    {
        out.md << "\n**" << r.spec.family << ", noise " << r.spec.sigma << " px** (" << r.spec.count
               << " instances, tau = " << fmtG(r.tolerance) << ")\n\n";
        out.md
            << "| solver | success % |" << (noiseFree ? " strict (1e-9) % |" : "")
            << " median rot (rad) | p99 rot (rad) | median trans (rel) | p99 trans (rel) |"
               " sols/inst | spurious (behind) | inst. w/ spurious | no solution | 4th-pt pick % |"
               " ns/call | time vs cv P3P |\n";
        out.md << "|---|---:|" << (noiseFree ? "---:|" : "")
               << "---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    }
    for (size_t s = 0; s < S; ++s)
    {
        SolverResult& sr = r.solver[s];
        const Counts& c = sr.counts;
        const Summary q = summarise(sr);
        const double ns = c.time.nsPerCall();
        const double ratio = ns / refNs;
        const double inst = static_cast<double>(c.instances);
        out.csv << r.spec.group << "," << r.spec.family << "," << r.spec.sigma << ","
                << (std::isnan(r.spec.rho) ? std::string() : fmtG(r.spec.rho, 3)) << ","
                << defs[s].key << "," << c.instances << "," << fmtG(r.tolerance, 4) << ","
                << static_cast<double>(c.found) / inst << ","
                << (noiseFree ? std::to_string(static_cast<double>(c.strict) / inst)
                              : std::string())
                << "," << fmtG(q.medRot, 4) << "," << fmtG(q.p99Rot, 4) << ","
                << fmtG(q.medTrans, 4) << "," << fmtG(q.p99Trans, 4) << "," << fmtG(q.medBest, 4)
                << "," << fmtG(q.p99Best, 4) << "," << static_cast<double>(c.solutions) / inst
                << "," << c.spurious << "," << c.spuriousBehind << "," << c.withSpurious << ","
                << c.noSolution << "," << c.threw << "," << c.moreThan4 << ","
                << static_cast<double>(c.fourthPick) / inst << "," << fmtFixed(ns, 1) << ","
                << fmtFixed(ratio, 3) << "\n";
        if (markdownTable)
        {
            out.md << "| " << defs[s].name << " | " << fmtPct(c.found, c.instances) << " | ";
            if (noiseFree)
                out.md << fmtPct(c.strict, c.instances) << " | ";
            out.md << fmtG(q.medRot) << " | " << fmtG(q.p99Rot) << " | " << fmtG(q.medTrans)
                   << " | " << fmtG(q.p99Trans) << " | "
                   << fmtFixed(static_cast<double>(c.solutions) / inst, 3) << " | " << c.spurious
                   << " (" << c.spuriousBehind << ") | " << c.withSpurious << " | " << c.noSolution
                   << " | " << fmtPct(c.fourthPick, c.instances, 2) << " | " << fmtFixed(ns, 0)
                   << " | " << fmtFixed(ratio, 2) << " |\n";
        }
        if (cdf)
        {
            // The empirical CDF at fixed quantiles: enough for a smooth plot, small to commit.
            std::vector<float> a = sr.rot, b = sr.trans;
            std::sort(a.begin(), a.end());
            std::sort(b.begin(), b.end());
            std::vector<double> qs;
            for (int k = 1; k < 10; ++k)
                qs.push_back(k / 1000.0);
            for (int k = 1; k < 200; ++k)
                qs.push_back(k / 200.0);
            for (int k = 1; k < 10; ++k)
                qs.push_back(0.995 + k / 2000.0);
            for (double extra : {0.9995, 0.9999, 0.99999})
                qs.push_back(extra);
            for (double qq : qs)
                out.cdf << r.spec.family << "," << r.spec.sigma << "," << defs[s].key << "," << qq
                        << "," << fmtG(quantileSorted(a, qq), 4) << ","
                        << fmtG(quantileSorted(b, qq), 4) << "\n";
        }
    }
    out.csv.flush();
}

// Danger-cylinder sweep: one Markdown table, rows rho, columns the solvers' failure rates.
void writeCylinderTable(std::vector<SetResult>& rows, const std::vector<SolverDef>& defs,
                        double sigma, Outputs& out)
{
    const SetResult* first = nullptr;
    for (const auto& r : rows)
        if (r.spec.sigma == sigma && !first)
            first = &r;
    if (!first)
        return;
    out.md << "\n**Danger cylinder, noise " << sigma
           << " px**: failure rate % (best solution not within tau = " << fmtG(first->tolerance)
           << "; " << first->spec.count
           << " instances per row, half inside, half outside the cylinder)\n\n| rho |";
    for (const auto& d : defs)
        out.md << " " << d.name << " |";
    out.md << "\n|---:|";
    for (size_t s = 0; s < defs.size(); ++s)
        out.md << "---:|";
    out.md << "\n";
    for (auto& r : rows)
    {
        if (r.spec.sigma != sigma)
            continue;
        out.md << "| " << (r.spec.rho == 0.0 ? std::string("0") : fmtG(r.spec.rho, 0)) << " |";
        for (size_t s = 0; s < defs.size(); ++s)
        {
            const Counts& c = r.solver[s].counts;
            out.md << " " << fmtPct(c.instances - c.found, c.instances, 2) << " |";
        }
        out.md << "\n";
    }
}

// ---- command line ---------------------------------------------------------------------------------

struct Config : CommonOptions
{
    size_t instances = 1000000, familyInstances = 100000, cylinderInstances = 20000;
    std::vector<double> noise = {0.0, 0.5, 1.0};
    double kTau = 100.0;

    Config() { seed = 20240611u; }  // the tests' seed, p3ptest::kSeed
};

std::vector<double> parseList(const std::string& s)
{
    std::vector<double> v;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ','))
    {
        char* end = nullptr;
        const double x = std::strtod(item.c_str(), &end);
        if (end == item.c_str() || *end != '\0' || !std::isfinite(x) || x < 0.0)
            throw std::invalid_argument("bad noise level '" + item + "'");
        v.push_back(x);
    }
    if (v.empty())
        throw std::invalid_argument("empty noise list");
    return v;
}

constexpr unsigned long long kMaxInstances = 100000000ull;

Config parse(int argc, char** argv)
{
    Config c;
    for (ArgReader args(argc, argv); args.next();)
    {
        const std::string& a = args.flag();
        if (c.parse(args))
            continue;
        if (a == "--instances")
            c.instances = parseCount(args.value(), "--instances", kMaxInstances);
        else if (a == "--family-instances")
            c.familyInstances = parseCount(args.value(), "--family-instances", kMaxInstances);
        else if (a == "--cylinder-instances")
            c.cylinderInstances = parseCount(args.value(), "--cylinder-instances", kMaxInstances);
        else if (a == "--noise")
            c.noise = parseList(args.value());
        else if (a == "--ktau")
        {
            c.kTau = std::strtod(args.value().c_str(), nullptr);
            if (!(c.kTau >= 0.0) || !std::isfinite(c.kTau))
                throw std::invalid_argument("bad --ktau");
        }
        else if (a == "--smoke")
        {
            c.instances = 2000;
            c.familyInstances = 200;
            c.cylinderInstances = 200;
        }
        else if (a == "--help" || a == "-h")
        {
            std::cout
                << "usage: accuracy_p3p [--out DIR] [--instances N] [--family-instances N]\n"
                   "       [--cylinder-instances N] [--noise 0,0.5,1] [--threads T] [--seed S]\n"
                   "       [--ktau K] [--smoke]\n";
            std::exit(0);
        }
        else
            throw std::invalid_argument("unknown argument " + a);
    }
    return c;
}

std::string cpuModel()
{
    std::ifstream f("/proc/cpuinfo");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind("model name", 0) == 0)
        {
            const size_t p = line.find(':');
            return p == std::string::npos ? line : line.substr(p + 2);
        }
    return "unknown";
}

std::string utcNow()
{
    const std::time_t t = std::time(nullptr);
    char buf[64];
    std::tm tm{};
    gmtime_r(&t, &tm);
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
    return buf;
}

int run(const Config& cfg)
{
    const std::vector<SolverDef> defs = solvers();
    Outputs out;
    out.csv = openOutput(cfg.out, "p3p_accuracy.csv");
    out.md = openOutput(cfg.out, "p3p_tables.md");
    out.cdf = openOutput(cfg.out, "p3p_cdf.csv");
    out.csv << kCsvHeader << "\n";
    out.cdf << "family,noise_px,solver,quantile,rot_rad,trans_rel\n";

    const Stopwatch watch;
    const std::string started = utcNow();
    const std::uint64_t seed = cfg.seed;

    // 1. General at every noise level.
    std::ostringstream general;
    out.md << "### P3P, General family, by noise level\n";
    for (double sigma : cfg.noise)
    {
        SetSpec spec{"noise",
                     "General",
                     sigma,
                     kNaN,
                     cfg.instances,
                     [seed](std::uint64_t i) { return makeInstance(Family::General, seed, i); }};
        SetResult r = runSet(spec, defs, seed, cfg.threads, cfg.kTau);
        writeSet(r, defs, out, true, true);
        std::cerr << "General sigma=" << sigma << " done\n";
    }

    // 2. The degenerate families of doc/p3p.md ("Robustness") (and the danger cylinder at its drawn distances).
    out.md << "\n### P3P, degenerate families (doc/p3p.md, Robustness), noise-free\n";
    for (Family f : allFamilies())
    {
        if (f == Family::General)
            continue;
        SetSpec spec{"family",
                     familyName(f),
                     0.0,
                     kNaN,
                     cfg.familyInstances,
                     [seed, f](std::uint64_t i) { return makeInstance(f, seed, i); }};
        SetResult r = runSet(spec, defs, seed, cfg.threads, cfg.kTau);
        writeSet(r, defs, out, true, false);
        std::cerr << familyName(f) << " done\n";
    }

    // 3. Failure rate vs the distance to the danger cylinder (test_p3p_families.cpp's sweep, finer).
    const double rhos[] = {1e-1, 3e-2, 1e-2, 3e-3, 1e-3,  3e-4, 1e-4,
                           1e-5, 1e-6, 1e-7, 1e-8, 1e-10, 0.0};
    std::vector<double> cylNoise = {0.0};
    const double maxNoise = *std::max_element(cfg.noise.begin(), cfg.noise.end());
    if (maxNoise > 0.0)
        cylNoise.push_back(maxNoise);
    std::vector<SetResult> cylRows;
    for (double sigma : cylNoise)
    {
        for (double rho : rhos)
        {
            SetSpec spec{"cylinder",
                         "DangerCylinder",
                         sigma,
                         rho,
                         cfg.cylinderInstances,
                         [seed, rho](std::uint64_t i) {
                             Options o;
                             o.cylinderDistance = (i & 1) ? rho : -rho;  // both sides alternately
                             return makeInstance(Family::DangerCylinder, seed, i, o);
                         }};
            SetResult r = runSet(spec, defs, seed, cfg.threads, cfg.kTau);
            writeSet(r, defs, out, false, false);
            // keep the counts only (the per-instance arrays are not needed any more)
            for (auto& s : r.solver)
            {
                s.rot.clear();
                s.trans.clear();
                s.best.clear();
            }
            cylRows.push_back(std::move(r));
        }
        std::cerr << "DangerCylinder sweep sigma=" << sigma << " done\n";
    }
    out.md << "\n### P3P, failure rate vs the distance rho to the danger cylinder\n";
    for (double sigma : cylNoise)
        writeCylinderTable(cylRows, defs, sigma, out);

    const double seconds = watch.seconds();
    std::ofstream meta(cfg.out + "/p3p_run.txt");
    meta << "started: " << started << "\nwall time: " << fmtFixed(seconds, 1)
         << " s\nthreads: " << cfg.threads
         << "\nhardware threads: " << std::thread::hardware_concurrency() << "\ncpu: " << cpuModel()
         << "\nseed: " << cfg.seed << "\nGeneral instances per noise level: " << cfg.instances
         << "\nfamily instances: " << cfg.familyInstances
         << "\ncylinder instances per row: " << cfg.cylinderInstances << "\nk_tau: " << cfg.kTau
         << "\nOpenCV: " << CV_VERSION << "\ncompiler: " << __VERSION__ << "\nsolvers:";
    for (const auto& d : defs)
        meta << " " << d.key;
    meta << "\n";
    std::cerr << "accuracy_p3p: " << fmtFixed(seconds, 1) << " s, tables in " << cfg.out << "\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return guardedMain("accuracy_p3p", [&] { return run(parse(argc, argv)); });
}
