// This file is part of the resection module accuracy suite (issue 7, "Accuracy suite").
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

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "twin_p4p_scenes.hpp"

namespace {

using namespace resection_test;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kFactor = 100.0, kFloor = 1e-6;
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
    double seconds = 0.0;
    std::uint64_t calls = 0;
};

double quantile(std::vector<float> v, double q)
{
    if (v.empty())
        return kNaN;
    std::sort(v.begin(), v.end());
    const size_t k =
        std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
    return static_cast<double>(v[k]);
}

std::string fmtG(double v)
{
    if (std::isnan(v))
        return "nan";
    if (std::isinf(v))
        return "inf";
    std::ostringstream os;
    os << std::setprecision(3) << std::scientific << v;
    std::string s = os.str();
    const size_t e = s.find('e');
    std::string ex = s.substr(e + 2);
    while (ex.size() > 1 && ex[0] == '0')
        ex = ex.substr(1);
    return s.substr(0, e) + "e" + (s[e + 1] == '-' ? "-" : "") + ex;
}

std::string fmtFixed(double v, int d)
{
    std::ostringstream os;
    os << std::fixed << std::setprecision(d) << v;
    return os.str();
}

std::vector<Row> runSet(TwinGeometry geometry, double sigma, const std::vector<SolverDef>& defs,
                        size_t count, std::uint64_t seed, int threads, double& meanF)
{
    const size_t S = defs.size();
    std::vector<Row> rows(S);
    for (auto& r : rows)
        r.err.assign(count * kUnknowns, 0.0f);
    std::vector<std::vector<std::uint8_t>> failed(S, std::vector<std::uint8_t>(count, 0));
    std::vector<double> fs(count, 0.0);
    std::vector<std::vector<Row>> local(static_cast<size_t>(threads), std::vector<Row>(S));
    const size_t chunks = (count + kChunk - 1) / kChunk;
    std::atomic<size_t> next{0};
    std::vector<std::string> errors(static_cast<size_t>(threads));
    const auto worker = [&](size_t tid) {
        try
        {
            std::vector<Input> inputs(kChunk);
            std::vector<Out> outs(kChunk * S);
            TwinSceneOptions o;
            o.unknowns = kUnknowns;
            o.noise = sigma;
            for (;;)
            {
                const size_t c = next.fetch_add(1);
                if (c >= chunks)
                    break;
                const size_t begin = c * kChunk, end = std::min(count, begin + kChunk),
                             m = end - begin;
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
                        in.Ptrue[k] =
                            projectionMatrixCv(in.scene.K[k], in.scene.R[k], in.scene.t(k));
                    }
                    fs[begin + j] = 0.5 * (in.scene.K[0](0, 0) + in.scene.K[1](0, 0));
                }
                for (size_t r = 0; r < S; ++r)
                {
                    const size_t s = (c + r) % S;
                    const auto t0 = std::chrono::steady_clock::now();
                    for (size_t j = 0; j < m; ++j)
                    {
                        outs[s * kChunk + j].ok = false;
                        defs[s].solve(inputs[j], outs[s * kChunk + j]);
                    }
                    const auto t1 = std::chrono::steady_clock::now();
                    local[tid][s].seconds += std::chrono::duration<double>(t1 - t0).count();
                    local[tid][s].calls += m;
                }
                for (size_t j = 0; j < m; ++j)
                    for (size_t s = 0; s < S; ++s)
                    {
                        const Out& out = outs[s * kChunk + j];
                        const TwinScene& sc = inputs[j].scene;
                        failed[s][begin + j] = out.ok ? 0 : 1;
                        for (int k = 0; k < kUnknowns; ++k)
                            rows[s].err[(begin + j) * kUnknowns + static_cast<size_t>(k)] =
                                out.ok ? static_cast<float>(
                                             (out.X.col(k) - sc.unknown.col(k)).norm() / sc.scale)
                                       : static_cast<float>(kInf);
                    }
            }
        }
        catch (const std::exception& e)
        {
            errors[tid] = e.what();
            next.store(chunks);
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back(worker, static_cast<size_t>(t));
    worker(0);
    for (auto& t : pool)
        t.join();
    for (const auto& e : errors)
        if (!e.empty())
            throw std::runtime_error(e);
    double fsum = 0.0;
    for (double f : fs)
        fsum += f;
    meanF = count ? fsum / static_cast<double>(count) : 1.0;
    for (size_t s = 0; s < S; ++s)
    {
        for (size_t i = 0; i < count; ++i)
            rows[s].failedCalls += failed[s][i];
        for (int t = 0; t < threads; ++t)
        {
            rows[s].seconds += local[static_cast<size_t>(t)][s].seconds;
            rows[s].calls += local[static_cast<size_t>(t)][s].calls;
        }
    }
    return rows;
}

int run(int argc, char** argv)
{
    std::string outDir = ".";
    size_t scenes = 2000;
    int threads = 1;
    std::uint64_t seed = 19970101u;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        const auto value = [&]() -> std::string {
            if (i + 1 >= argc)
                throw std::invalid_argument("missing value after " + a);
            return argv[++i];
        };
        if (a == "--out")
            outDir = value();
        else if (a == "--scenes")
        {
            const long long v = std::atoll(value().c_str());
            if (v <= 0 || v > 10000000)
                throw std::invalid_argument("bad --scenes");
            scenes = static_cast<size_t>(v);
        }
        else if (a == "--threads")
        {
            threads = std::atoi(value().c_str());
            if (threads < 1 || threads > 64)
                throw std::invalid_argument("bad --threads");
        }
        else if (a == "--seed")
            seed = std::strtoull(value().c_str(), nullptr, 10);
        else if (a == "--smoke")
            scenes = 20;
        else
            throw std::invalid_argument("unknown argument " + a +
                                        " (usage: accuracy_intersection [--out DIR] [--scenes N] "
                                        "[--threads T] [--seed S] [--smoke])");
    }
    const std::vector<SolverDef> defs = solvers();
    std::ofstream csv(outDir + "/intersection_accuracy.csv"),
        md(outDir + "/intersection_tables.md");
    if (!csv || !md)
        throw std::runtime_error("cannot write into " + outDir);
    csv << "geometry,noise_px,method,scenes,points,tolerance,success_rate,median_err_rel,"
           "p99_err_rel,failed_calls,us_per_call,time_ratio_vs_resect_triangulate\n";
    md << "### Intersection (" << scenes << " scenes of " << kUnknowns
       << " unknown points per row, the same scenes for every method)\n\n"
       << "| geometry | noise px | method | success % | median error (rel) | p99 error (rel) |"
          " failed calls | us/call | time vs resect + triangulate |\n"
       << "|---|---:|---|---:|---:|---:|---:|---:|---:|\n";
    const auto start = std::chrono::steady_clock::now();
    for (TwinGeometry g : {TwinGeometry::CloseRange, TwinGeometry::Aerial})
        for (double sigma : {0.0, 0.5, 1.0})
        {
            double meanF = 1.0;
            std::vector<Row> rows = runSet(g, sigma, defs, scenes, seed, threads, meanF);
            size_t ref = 0;
            for (size_t s = 0; s < defs.size(); ++s)
                if (defs[s].key == "cv_resect_triangulate")
                    ref = s;
            const double refNs = 1e9 * rows[ref].seconds / static_cast<double>(rows[ref].calls);
            const double tau = kFloor + kFactor * sigma / meanF;
            for (size_t s = 0; s < defs.size(); ++s)
            {
                const Row& r = rows[s];
                size_t ok = 0;
                for (float e : r.err)
                    ok += e < tau ? 1u : 0u;
                const double n = static_cast<double>(r.err.size());
                const double ns = 1e9 * r.seconds / static_cast<double>(r.calls);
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
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    md << "\n(" << fmtFixed(seconds, 1) << " s, " << threads << " thread(s), seed " << seed
       << "; success: error / scale < 1e-6 + " << kFactor << " sigma / f)\n\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    try
    {
        return run(argc, argv);
    }
    catch (const std::exception& e)
    {
        std::cerr << "accuracy_intersection: " << e.what() << "\n";
        return 2;
    }
}
