// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
//
// Relative orientation: cv::resection::relativeOrientation (Hattori-Seki eight-point coplanarity,
// refined, cheirality selection) beside OpenGV eightpt, cv::findFundamentalMat FM_8POINT and
// cv::findEssentialMat (RANSAC, 5-point) each followed by cv::recoverPose, on the SAME stereo pairs
// of test/common/stereo_pairs.hpp (45 mm camera, 4500 px focal length, 5600 x 4200 px format,
// rotations +-30 deg, no outliers), per scene, point count and noise level. Smaller sets than the
// P3P suite (default 2,000 pairs per row); doc/accuracy.md defines the columns:
//
//  Errors of the returned pose (the first solution of relativeOrientation, the one pose of the
//  others): rotation error = angle of R R*^T; base error = angle between t and t* (unit base).
//  Success: rotation error < tauR = 1e-6 + 50 sigma / f and base error < tauB = 1e-6 + 200 sigma / f
//  (radians; sigma in px, f = 4500 px: at 1 px tauR = 0.64 deg, tauB = 2.5 deg).
//  "any": relativeOrientation only, some returned solution succeeds (planar scenes have several).
//  Time: wall time of the calls alone (inputs prepared beforehand), per call; ratio to
//  findEssentialMat + recoverPose of the same rows.
//  cv::setRNGSeed(pair index) before findEssentialMat: deterministic, independent of the threads.
//
// Usage: accuracy_relative [--out DIR] [--pairs N] [--threads T] [--seed S] [--smoke]
// Under AddressSanitizer: see perf/perf_p3p.cpp for the allocator switch (before any Eigen include).
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <Eigen/Core>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>  // after Eigen (OpenCV requires it)
#include <opencv2/resection.hpp>

#ifdef RESECTION_HAVE_OPENGV
#include <opengv/relative_pose/CentralRelativeAdapter.hpp>
#include <opengv/relative_pose/methods.hpp>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "accuracy_common.hpp"
#include "stereo_pairs.hpp"

namespace {

using namespace resection_accuracy;
using namespace resection_test;
using namespace resection_test::stereo;

constexpr double kRotFactor = 50.0, kBaseFactor = 200.0;
constexpr size_t kChunk = 32;

struct Pose
{
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    bool ok = false;
};

struct Input
{
    StereoPair pair;
    std::vector<cv::Point2d> p1, p2;
    cv::Matx33d K;
#ifdef RESECTION_HAVE_OPENGV
    opengv::bearingVectors_t b1, b2;
#endif
};

// Up to 4 poses per call (relativeOrientation may return several for planar scenes).
struct Out
{
    int count = 0;
    Pose pose[4];
};

Pose poseOf(const cv::Mat& R, const cv::Mat& t)
{
    Pose p;
    if (R.rows != 3 || R.cols != 3 || t.total() != 3)
        return p;
    cv::Mat Rd, td;
    R.convertTo(Rd, CV_64F);
    t.reshape(1, 3).convertTo(td, CV_64F);
    cv::cv2eigen(Rd, p.R);
    p.t = Eigen::Vector3d(td.at<double>(0), td.at<double>(1), td.at<double>(2));
    p.ok = p.R.allFinite() && p.t.allFinite() && p.t.norm() > 0.0;
    return p;
}

// recoverPose on an essential matrix in normalised coordinates (x2^T E x1 = 0) and the pixels.
void recover(const cv::Mat& E, const Input& in, Out& out)
{
    if (E.rows < 3 || E.cols != 3)
        return;
    cv::Mat R, t;
    cv::recoverPose(E.rowRange(0, 3), in.p1, in.p2, cv::Mat(in.K), R, t);
    out.pose[0] = poseOf(R, t);
    out.count = out.pose[0].ok ? 1 : 0;
}

struct SolverDef
{
    std::string name, key;
    std::function<void(const Input&, Out&)> solve;
};

std::vector<SolverDef> solvers()
{
    std::vector<SolverDef> s;
    s.push_back({"resection::relativeOrientation", "resection_ro", [](const Input& in, Out& out) {
                     std::vector<cv::resection::RelativeOrientation> sols;
                     try
                     {
                         cv::resection::relativeOrientation(in.p1, in.p2, in.K, cv::noArray(), in.K,
                                                            cv::noArray(), sols);
                     }
                     catch (const cv::Exception&)
                     {
                         return;
                     }
                     out.count = static_cast<int>(std::min<size_t>(sols.size(), 4));
                     for (int k = 0; k < out.count; ++k)
                     {
                         cv::Mat R, t;
                         cv::resection::relativeOrientationToRt(sols[static_cast<size_t>(k)], R, t);
                         out.pose[k] = poseOf(R, t);
                     }
                 }});
#ifdef RESECTION_HAVE_OPENGV
    s.push_back({"OpenGV eightpt + recoverPose", "opengv_eightpt", [](const Input& in, Out& out) {
                     opengv::relative_pose::CentralRelativeAdapter adapter(in.b1, in.b2);
                     const opengv::essential_t Egv = opengv::relative_pose::eightpt(adapter);
                     // f1^T E_gv f2 = 0 (OpenCV-frame bearings): E_cv = E_gv^T.
                     cv::Mat E;
                     cv::eigen2cv(Eigen::Matrix3d(Egv.transpose()), E);
                     recover(E, in, out);
                 }});
#endif
    s.push_back(
        {"findFundamentalMat 8POINT + recoverPose", "cv_fm8", [](const Input& in, Out& out) {
             const cv::Mat F = cv::findFundamentalMat(in.p1, in.p2, cv::FM_8POINT);
             if (F.rows != 3)
                 return;
             cv::Mat Fd;
             F.convertTo(Fd, CV_64F);
             const cv::Mat K(in.K);
             const cv::Mat E = K.t() * Fd * K;
             recover(E, in, out);
         }});
    s.push_back({"findEssentialMat + recoverPose", "cv_essential", [](const Input& in, Out& out) {
                     cv::setRNGSeed(static_cast<int>(in.pair.index & 0x7fffffff));
                     cv::Mat mask;
                     const cv::Mat E = cv::findEssentialMat(in.p1, in.p2, cv::Mat(in.K), cv::RANSAC,
                                                            0.999, 1.0, mask);
                     recover(E, in, out);
                 }});
    return s;
}

struct SetSpec
{
    Scene scene;
    int points;
    double sigma;
};

struct Row
{
    std::uint64_t pairs = 0, found = 0, anyFound = 0, noPose = 0;
    std::vector<float> rot, base;
    Timing time;
};

std::vector<Row> runSet(const SetSpec& spec, const std::vector<SolverDef>& defs, size_t count,
                        std::uint64_t seed, int threads)
{
    const size_t S = defs.size();
    std::vector<Row> rows(S);
    for (auto& r : rows)
    {
        r.rot.assign(count, 0.0f);
        r.base.assign(count, 0.0f);
    }
    ThreadTimings timings(threads, S);
    std::vector<std::vector<std::uint8_t>> found(S, std::vector<std::uint8_t>(count, 0)),
        anyFound(S, std::vector<std::uint8_t>(count, 0)),
        noPose(S, std::vector<std::uint8_t>(count, 0));
    const double f = 45.0 / kPixel;
    const double tauR = tolerance(spec.sigma, f, kRotFactor),
                 tauB = tolerance(spec.sigma, f, kBaseFactor);

    forEachChunk(count, kChunk, threads, [&](size_t tid, ChunkQueue& queue) {
        std::vector<Input> inputs(kChunk);
        std::vector<Out> outs(kChunk * S);
        for (Chunk ch; queue.pop(ch);)
        {
            const size_t begin = ch.begin, m = ch.size;
            PairOptions o;
            o.scene = spec.scene;
            o.points = spec.points;
            o.noisePx = spec.sigma;
            for (size_t j = 0; j < m; ++j)
            {
                Input& in = inputs[j];
                in.pair = makePair(o, seed, begin + j);
                in.p1 = in.pair.pixels1();
                in.p2 = in.pair.pixels2();
                in.K = in.pair.K();
#ifdef RESECTION_HAVE_OPENGV
                const std::vector<Eigen::Vector3d> f1 = in.pair.bearings(1),
                                                   f2 = in.pair.bearings(2);
                in.b1.assign(f1.begin(), f1.end());
                in.b2.assign(f2.begin(), f2.end());
#endif
            }
            solveInTurn(ch, timings, tid, [&](size_t s, size_t j) {
                outs[s * kChunk + j].count = 0;
                outs[s * kChunk + j].pose[0].ok = false;
                defs[s].solve(inputs[j], outs[s * kChunk + j]);
            });
            for (size_t j = 0; j < m; ++j)
                for (size_t s = 0; s < S; ++s)
                {
                    const Out& out = outs[s * kChunk + j];
                    const size_t i = begin + j;
                    double rot = kInf, base = kInf;
                    bool any = false;
                    for (int k = 0; k < out.count; ++k)
                    {
                        const Pose& p = out.pose[k];
                        if (!p.ok)
                            continue;
                        const double er = rotationError(inputs[j].pair, p.R);
                        const double eb = baseError(inputs[j].pair, p.t);
                        if (k == 0)
                        {
                            rot = er;
                            base = eb;
                        }
                        any = any || (er < tauR && eb < tauB);
                    }
                    rows[s].rot[i] = static_cast<float>(rot);
                    rows[s].base[i] = static_cast<float>(base);
                    found[s][i] = rot < tauR && base < tauB;
                    anyFound[s][i] = any;
                    noPose[s][i] = out.count == 0 || !out.pose[0].ok;
                }
        }
    });
    for (size_t s = 0; s < S; ++s)
    {
        rows[s].pairs = count;
        for (size_t i = 0; i < count; ++i)
        {
            rows[s].found += found[s][i];
            rows[s].anyFound += anyFound[s][i];
            rows[s].noPose += noPose[s][i];
        }
        rows[s].time = timings.total(s);
    }
    return rows;
}

int run(int argc, char** argv)
{
    CommonOptions opt;
    opt.seed = 19930622u;  // the tests' seed, rotest::kSeed
    const size_t pairs =
        parseSetCommandLine(argc, argv, "accuracy_relative", "--pairs", 2000, 10, opt);
    const int threads = opt.threads;
    const std::uint64_t seed = opt.seed;
    const std::vector<SolverDef> defs = solvers();
    std::ofstream csv = openOutput(opt.out, "relative_accuracy.csv"),
                  md = openOutput(opt.out, "relative_tables.md");
    csv << "scene,points,noise_px,solver,pairs,tol_rot_rad,tol_base_rad,success_rate,any_solution_"
           "rate,"
           "median_rot_rad,p99_rot_rad,median_base_rad,p99_base_rad,no_pose,ns_per_call,"
           "time_ratio_vs_findEssentialMat\n";
    md << "### Relative orientation (" << pairs
       << " pairs per row, the same pairs for every method)\n\n"
       << "| scene | N | noise px | method | success % | median rot (deg) | p99 rot (deg) |"
          " median base (deg) | p99 base (deg) | no pose | us/call | time vs findEssentialMat |\n"
       << "|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    const double deg = 180.0 / M_PI;
    const Stopwatch watch;
    for (Scene scene : {Scene::Volume, Scene::Flat, Scene::NearPlanar, Scene::Planar})
        for (int points : {8, 12, 50})
            for (double sigma : {0.0, 0.5, 1.0})
            {
                const SetSpec spec{scene, points, sigma};
                std::vector<Row> rows = runSet(spec, defs, pairs, seed, threads);
                const size_t ref = indexOfKey(defs, "cv_essential");
                const double refNs = ref < rows.size() ? rows[ref].time.nsPerCall() : kNaN;
                const double f = 45.0 / kPixel;
                for (size_t s = 0; s < defs.size(); ++s)
                {
                    const Row& r = rows[s];
                    const double ns = r.time.nsPerCall();
                    const double n = static_cast<double>(r.pairs);
                    const double mr = quantile(r.rot, 0.5), pr = quantile(r.rot, 0.99);
                    const double mb = quantile(r.base, 0.5), pb = quantile(r.base, 0.99);
                    csv << sceneName(scene) << "," << points << "," << sigma << "," << defs[s].key
                        << "," << r.pairs << "," << fmtG(tolerance(sigma, f, kRotFactor)) << ","
                        << fmtG(tolerance(sigma, f, kBaseFactor)) << "," << r.found / n << ","
                        << r.anyFound / n << "," << fmtG(mr) << "," << fmtG(pr) << "," << fmtG(mb)
                        << "," << fmtG(pb) << "," << r.noPose << "," << fmtFixed(ns, 0) << ","
                        << fmtFixed(ns / refNs, 3) << "\n";
                    md << "| " << sceneName(scene) << " | " << points << " | " << sigma << " | "
                       << defs[s].name << " | " << fmtFixed(100.0 * r.found / n, 2);
                    if (defs[s].key == "resection_ro" && r.anyFound != r.found)
                        md << " (any " << fmtFixed(100.0 * r.anyFound / n, 2) << ")";
                    md << " | " << fmtG(mr * deg) << " | " << fmtG(pr * deg) << " | "
                       << fmtG(mb * deg) << " | " << fmtG(pb * deg) << " | " << r.noPose << " | "
                       << fmtFixed(ns / 1000.0, 1) << " | " << fmtFixed(ns / refNs, 2) << " |\n";
                }
                csv.flush();
                std::cerr << sceneName(scene) << " N=" << points << " sigma=" << sigma << " done\n";
            }
    md << "\n(" << fmtFixed(watch.seconds(), 1) << " s, " << threads << " thread(s), seed " << seed
       << ")\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return guardedMain("accuracy_relative", [&] { return run(argc, argv); });
}
