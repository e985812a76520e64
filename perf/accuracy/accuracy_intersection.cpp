// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
//
// Intersection: the Grafarend-Shan twin P4P (cv::resection::intersectTwinP4P, its three methods)
// beside cv::triangulatePoints on the SAME scenes of test/common/twin_p4p_scenes.hpp (close-range
// and aerial, 20 unknown points per scene), per noise level. The twin P4P sees only the four known
// points and the pixels; its peer with the same information is "resect, then triangulate": each
// camera's pose from the four known points by cv::solvePnP (SOLVEPNP_AP3P, then
// SOLVEPNP_ITERATIVE from it), then cv::triangulatePoints. cv::triangulatePoints with the TRUE
// poses is the oracle (a lower bound no method without the poses can reach).
//
//  Error of a point: |X - X*| / scale (scale: the largest distance between two scene points).
//  Success: error < 1e-6 + k sigma / f (k = 100, f the mean focal length of the two cameras).
//  Time: wall time of the calls alone per scene (20 points), inputs prepared beforehand; ratio to
//  resect + triangulatePoints of the same row.
//
// Usage: accuracy_intersection [--out DIR] [--scenes N] [--threads T] [--seed S] [--smoke]
// Under AddressSanitizer: see perf/perf_p3p.cpp for the allocator switch (before any Eigen include).
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <opencv2/calib3d.hpp>
#include <opencv2/resection.hpp>

#include <cstdint>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "accuracy_common.hpp"
#include "twin_p4p_scenes.hpp"

namespace {

using namespace resection_accuracy;
using namespace resection_test;

constexpr double kFactor = 100.0;
constexpr size_t kChunk = 32;
constexpr int kUnknowns = 20;

struct Input
{
    TwinScene scene;
    std::vector<cv::Point3d> known;
    std::vector<cv::Point2d> knownPx[2], px[2];
    cv::Matx33d K[2];
    cv::Matx34d Ptrue[2];
};

// Up to kUnknowns points per call; ok = false when the method threw or returned nothing usable.
struct Out
{
    bool ok = false;
    Eigen::Matrix3Xd X;
};

void fromMat(const cv::Mat& m, Out& out)
{
    cv::Mat d;
    m.reshape(1, static_cast<int>(m.total() * m.channels() / 3)).convertTo(d, CV_64F);
    out.X.resize(3, d.rows);
    for (int i = 0; i < d.rows; ++i)
        out.X.col(i) = Eigen::Vector3d(d.at<double>(i, 0), d.at<double>(i, 1), d.at<double>(i, 2));
    out.ok = out.X.allFinite() && d.rows == kUnknowns;
}

void fromHomogeneous(const cv::Mat& X4, Out& out)
{
    cv::Mat d;
    X4.convertTo(d, CV_64F);
    out.X.resize(3, d.cols);
    for (int i = 0; i < d.cols; ++i)
        out.X.col(i) = Eigen::Vector3d(d.at<double>(0, i), d.at<double>(1, i), d.at<double>(2, i)) /
                       d.at<double>(3, i);
    out.ok = out.X.allFinite() && d.cols == kUnknowns;
}

struct SolverDef
{
    std::string name, key;
    std::function<void(const Input&, Out&)> solve;
};

std::vector<SolverDef> solvers()
{
    std::vector<SolverDef> s;
    const auto twin = [](int method) {
        return [method](const Input& in, Out& out) {
            try
            {
                cv::Mat X;
                cv::resection::intersectTwinP4P(in.known, in.knownPx[0], in.knownPx[1], in.px[0],
                                                in.px[1], in.K[0], cv::noArray(), in.K[1],
                                                cv::noArray(), X, method);
                fromMat(X, out);
            }
            catch (const cv::Exception&)
            {
                out.ok = false;
            }
        };
    };
    s.push_back({"intersectTwinP4P VIRTUAL_BASIS", "twin_virtual_basis",
                 twin(cv::resection::TWIN_P4P_VIRTUAL_BASIS)});
    s.push_back({"intersectTwinP4P LEAST_SQUARES", "twin_least_squares",
                 twin(cv::resection::TWIN_P4P_LEAST_SQUARES)});
    s.push_back({"intersectTwinP4P PAPER", "twin_paper", twin(cv::resection::TWIN_P4P_PAPER)});
    s.push_back({"solvePnP (AP3P + ITERATIVE) + triangulatePoints", "cv_resect_triangulate",
                 [](const Input& in, Out& out) {
                     cv::Matx34d P[2];
                     try
                     {
                         for (int c = 0; c < 2; ++c)
                         {
                             cv::Mat rvec, tvec, R;
                             if (!cv::solvePnP(in.known, in.knownPx[c], in.K[c], cv::noArray(),
                                               rvec, tvec, false, cv::SOLVEPNP_AP3P))
                                 return;
                             cv::solvePnP(in.known, in.knownPx[c], in.K[c], cv::noArray(), rvec,
                                          tvec, true, cv::SOLVEPNP_ITERATIVE);
                             cv::Rodrigues(rvec, R);
                             cv::Matx34d Rt;
                             for (int r = 0; r < 3; ++r)
                             {
                                 for (int q = 0; q < 3; ++q)
                                     Rt(r, q) = R.at<double>(r, q);
                                 Rt(r, 3) = tvec.at<double>(r);
                             }
                             P[c] = in.K[c] * Rt;
                         }
                         cv::Mat X4;
                         cv::triangulatePoints(P[0], P[1], in.px[0], in.px[1], X4);
                         fromHomogeneous(X4, out);
                     }
                     catch (const cv::Exception&)
                     {
                         out.ok = false;
                     }
                 }});
    s.push_back({"triangulatePoints, true poses (oracle)", "cv_triangulate_true_poses",
                 [](const Input& in, Out& out) {
                     cv::Mat X4;
                     cv::triangulatePoints(in.Ptrue[0], in.Ptrue[1], in.px[0], in.px[1], X4);
                     fromHomogeneous(X4, out);
                 }});
    return s;
}

struct Row
{
    std::vector<float> err;  // per point (inf when the call failed)
    std::uint64_t failedCalls = 0;
    Timing time;
};

std::vector<Row> runSet(TwinGeometry geometry, double sigma, const std::vector<SolverDef>& defs,
                        size_t count, std::uint64_t seed, int threads, double& meanF)
{
    const size_t S = defs.size();
    std::vector<Row> rows(S);
    for (auto& r : rows)
        r.err.assign(count * kUnknowns, 0.0f);
    std::vector<std::vector<std::uint8_t>> failed(S, std::vector<std::uint8_t>(count, 0));
    std::vector<double> fs(count, 0.0);
    ThreadTimings timings(threads, S);
    forEachChunk(count, kChunk, threads, [&](size_t tid, ChunkQueue& queue) {
        std::vector<Input> inputs(kChunk);
        std::vector<Out> outs(kChunk * S);
        TwinSceneOptions o;
        o.unknowns = kUnknowns;
        o.noise = sigma;
        for (Chunk ch; queue.pop(ch);)
        {
            const size_t begin = ch.begin, m = ch.size;
            for (size_t j = 0; j < m; ++j)
            {
                Input& in = inputs[j];
                in.scene = makeTwinScene(geometry, seed, begin + j, o);
                in.known = knownPointsCv(in.scene);
                for (int k = 0; k < 2; ++k)
                {
                    in.knownPx[k] = observationsCv(in.scene, k, true);
                    in.px[k] = observationsCv(in.scene, k, false);
                    in.K[k] = cameraMatrixCv(in.scene, k);
                    in.Ptrue[k] = projectionMatrixCv(in.scene.K[k], in.scene.R[k], in.scene.t(k));
                }
                fs[begin + j] = 0.5 * (in.scene.K[0](0, 0) + in.scene.K[1](0, 0));
            }
            solveInTurn(ch, timings, tid, [&](size_t s, size_t j) {
                outs[s * kChunk + j].ok = false;
                defs[s].solve(inputs[j], outs[s * kChunk + j]);
            });
            for (size_t j = 0; j < m; ++j)
                for (size_t s = 0; s < S; ++s)
                {
                    const Out& out = outs[s * kChunk + j];
                    const TwinScene& sc = inputs[j].scene;
                    failed[s][begin + j] = out.ok ? 0 : 1;
                    for (int k = 0; k < kUnknowns; ++k)
                        rows[s].err[(begin + j) * kUnknowns + static_cast<size_t>(k)] =
                            out.ok ? static_cast<float>((out.X.col(k) - sc.unknown.col(k)).norm() /
                                                        sc.scale)
                                   : static_cast<float>(kInf);
                }
        }
    });
    double fsum = 0.0;
    for (double f : fs)
        fsum += f;
    meanF = count ? fsum / static_cast<double>(count) : 1.0;
    for (size_t s = 0; s < S; ++s)
    {
        for (size_t i = 0; i < count; ++i)
            rows[s].failedCalls += failed[s][i];
        rows[s].time = timings.total(s);
    }
    return rows;
}

int run(int argc, char** argv)
{
    CommonOptions opt;
    opt.seed = 19970101u;
    const size_t scenes =
        parseSetCommandLine(argc, argv, "accuracy_intersection", "--scenes", 2000, 20, opt);
    const int threads = opt.threads;
    const std::uint64_t seed = opt.seed;
    const std::vector<SolverDef> defs = solvers();
    std::ofstream csv = openOutput(opt.out, "intersection_accuracy.csv"),
                  md = openOutput(opt.out, "intersection_tables.md");
    csv << "geometry,noise_px,method,scenes,points,tolerance,success_rate,median_err_rel,"
           "p99_err_rel,failed_calls,us_per_call,time_ratio_vs_resect_triangulate\n";
    md << "### Intersection (" << scenes << " scenes of " << kUnknowns
       << " unknown points per row, the same scenes for every method)\n\n"
       << "| geometry | noise px | method | success % | median error (rel) | p99 error (rel) |"
          " failed calls | us/call | time vs resect + triangulate |\n"
       << "|---|---:|---|---:|---:|---:|---:|---:|---:|\n";
    const Stopwatch watch;
    for (TwinGeometry g : {TwinGeometry::CloseRange, TwinGeometry::Aerial})
        for (double sigma : {0.0, 0.5, 1.0})
        {
            double meanF = 1.0;
            std::vector<Row> rows = runSet(g, sigma, defs, scenes, seed, threads, meanF);
            const size_t ref = indexOfKey(defs, "cv_resect_triangulate");
            const double refNs = ref < rows.size() ? rows[ref].time.nsPerCall() : kNaN;
            const double tau = tolerance(sigma, meanF, kFactor);
            for (size_t s = 0; s < defs.size(); ++s)
            {
                const Row& r = rows[s];
                size_t ok = 0;
                for (float e : r.err)
                    ok += e < tau ? 1u : 0u;
                const double n = static_cast<double>(r.err.size());
                const double ns = r.time.nsPerCall();
                const double med = quantile(r.err, 0.5), p99 = quantile(r.err, 0.99);
                csv << twinGeometryName(g) << "," << sigma << "," << defs[s].key << "," << scenes
                    << "," << r.err.size() << "," << fmtG(tau) << "," << ok / n << "," << fmtG(med)
                    << "," << fmtG(p99) << "," << r.failedCalls << "," << fmtFixed(ns / 1000.0, 1)
                    << "," << fmtFixed(ns / refNs, 3) << "\n";
                md << "| " << twinGeometryName(g) << " | " << sigma << " | " << defs[s].name
                   << " | " << fmtFixed(100.0 * ok / n, 2) << " | " << fmtG(med) << " | "
                   << fmtG(p99) << " | " << r.failedCalls << " | " << fmtFixed(ns / 1000.0, 1)
                   << " | " << fmtFixed(ns / refNs, 2) << " |\n";
            }
            csv.flush();
            std::cerr << twinGeometryName(g) << " sigma=" << sigma << " done\n";
        }
    md << "\n(" << fmtFixed(watch.seconds(), 1) << " s, " << threads << " thread(s), seed " << seed
       << "; success: error / scale < 1e-6 + " << kFactor << " sigma / f)\n\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return guardedMain("accuracy_intersection", [&] { return run(argc, argv); });
}
