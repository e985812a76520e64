// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// What every perf_*.cpp program shares: a Google Benchmark reporter that remembers each
// benchmark's CPU time per iteration (the median over repetitions), the table of peer pairs
// (perf/peers.json, the same table perf/compare.py gates on) and the common main().
//
// Each program ends in
//     int main(int argc, char** argv) { return resection_perf::runMain(argc, argv, "perf_x", prepare); }
// runMain initialises Google Benchmark, calls `prepare` (generate the instances, register
// benchmarks) before any timing, runs the benchmarks through the RatioReporter (so
// --benchmark_format, --benchmark_out and --benchmark_repetitions work as usual) and then prints,
// for every pair of this program in perf/peers.json, the ratio of the CPU times ours / peer (< 1:
// ours is faster). A pair whose benchmark did not run (filtered out, or a peer that was not built,
// e.g. without OpenGV) prints "n/a".
#ifndef RESECTION_PERF_RATIO_REPORTER_HPP
#define RESECTION_PERF_RATIO_REPORTER_HPP

#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#ifndef RESECTION_PERF_PEERS_FILE
#define RESECTION_PERF_PEERS_FILE ""
#endif

namespace resection_perf {

/** One line of perf/peers.json: benchmark `ours` of `program` timed against benchmark `peer`. */
struct PeerPair
{
    std::string program, ours, peer, label;
};

/** @brief Reads the pairs of one program from a peers file (JSON, {"pairs": [{program, ours, peer,
label}, ...]}).
@param path the file (perf/peers.json); an unreadable file gives no pairs and a warning on stderr.
@param program the program's name, e.g. "perf_p3p"; the pairs of other programs are skipped. */
inline std::vector<PeerPair> readPeerPairs(const std::string& path, const std::string& program)
{
    std::vector<PeerPair> pairs;
    try
    {
        cv::FileStorage fs(path, cv::FileStorage::READ | cv::FileStorage::FORMAT_JSON);
        if (!fs.isOpened())
        {
            std::fprintf(stderr, "peers file '%s' not readable: no ratios printed\n", path.c_str());
            return pairs;
        }
        const cv::FileNode list = fs["pairs"];
        for (const cv::FileNode& n : list)
        {
            PeerPair p;
            p.program = static_cast<std::string>(n["program"]);
            p.ours = static_cast<std::string>(n["ours"]);
            p.peer = static_cast<std::string>(n["peer"]);
            p.label = static_cast<std::string>(n["label"]);
            if (p.program == program)
                pairs.push_back(p);
        }
    }
    catch (const cv::Exception& e)
    {
        std::fprintf(stderr, "peers file '%s' not parsed (%s): no ratios printed\n", path.c_str(),
                     e.what());
        pairs.clear();
    }
    return pairs;
}

// Forwards everything to the reporter chosen by --benchmark_format and remembers, per benchmark
// (its run name, e.g. "BM_Core_LinearStep/8" or "500pts_30out/ours"), the CPU time per iteration
// of every repetition; nanoseconds() gives their median, as perf/compare.py uses.
class RatioReporter : public benchmark::BenchmarkReporter
{
public:
    explicit RatioReporter(benchmark::BenchmarkReporter* display) : display_(display) {}

    bool ReportContext(const Context& context) override { return display_->ReportContext(context); }

    void ReportRuns(const std::vector<Run>& runs) override
    {
        for (const Run& r : runs)
        {
            if (r.error_occurred)
                continue;
            const double ns = r.GetAdjustedCPUTime() * nanosecondsPer(r.time_unit);
            if (r.run_type == Run::RT_Iteration)
                times_[r.run_name.str()].push_back(ns);
            else if (r.aggregate_name == "median")  // with --benchmark_report_aggregates_only
                medians_[r.run_name.str()] = ns;
        }
        display_->ReportRuns(runs);
    }

    void Finalize() override { display_->Finalize(); }

    //! Median CPU time per iteration in ns, or a negative number when the benchmark did not run.
    double nanoseconds(const std::string& name) const
    {
        const auto it = times_.find(name);
        if (it != times_.end() && !it->second.empty())
        {
            std::vector<double> t = it->second;
            std::sort(t.begin(), t.end());
            const size_t h = t.size() / 2;
            return t.size() % 2 ? t[h] : 0.5 * (t[h - 1] + t[h]);
        }
        const auto m = medians_.find(name);
        return m == medians_.end() ? -1.0 : m->second;
    }

private:
    static double nanosecondsPer(benchmark::TimeUnit unit)
    {
        switch (unit)
        {
        case benchmark::kNanosecond: return 1.0;
        case benchmark::kMicrosecond: return 1e3;
        case benchmark::kMillisecond: return 1e6;
        case benchmark::kSecond: return 1e9;
        }
        return 1.0;
    }

    benchmark::BenchmarkReporter* display_;
    std::map<std::string, std::vector<double>> times_;
    std::map<std::string, double> medians_;
};

/** A time in ns as text with a readable unit. */
//! Least-squares slope of ly over lx (the exponent a of y ~ x^a from their logarithms); 0 if fewer
//! than two points.
inline double logLogSlope(const std::vector<double>& lx, const std::vector<double>& ly)
{
    if (lx.size() < 2)
        return 0;
    double mx = 0, my = 0, sxy = 0, sxx = 0;
    for (size_t i = 0; i < lx.size(); ++i)
        mx += lx[i] / lx.size(), my += ly[i] / lx.size();
    for (size_t i = 0; i < lx.size(); ++i)
        sxy += (lx[i] - mx) * (ly[i] - my), sxx += (lx[i] - mx) * (lx[i] - mx);
    return sxy / sxx;
}

inline std::string formatTime(double ns)
{
    char buf[32];
    if (ns < 1e4)
        std::snprintf(buf, sizeof buf, "%.1f ns", ns);
    else if (ns < 1e7)
        std::snprintf(buf, sizeof buf, "%.1f us", ns * 1e-3);
    else
        std::snprintf(buf, sizeof buf, "%.2f ms", ns * 1e-6);
    return buf;
}

/** @brief Prints one line per pair: the ratio of the median CPU times ours / peer.
@param reporter the reporter the benchmarks ran through.
@param pairs the pairs (readPeerPairs). */
inline void printRatios(const RatioReporter& reporter, const std::vector<PeerPair>& pairs)
{
    size_t width = 0;
    for (const PeerPair& p : pairs)
        width = std::max(width, p.label.size());
    for (const PeerPair& p : pairs)
    {
        const double a = reporter.nanoseconds(p.ours), b = reporter.nanoseconds(p.peer);
        if (a > 0.0 && b > 0.0)
            std::printf("ratio %-*s %8.4f  (%s / %s; %.2fx %s)\n", static_cast<int>(width),
                        p.label.c_str(), a / b, formatTime(a).c_str(), formatTime(b).c_str(),
                        a <= b ? b / a : a / b, a <= b ? "faster" : "slower");
        else
            std::printf("ratio %-*s      n/a  (%s did not run: filtered out or not built)\n",
                        static_cast<int>(width), p.label.c_str(),
                        a > 0.0 ? p.peer.c_str() : p.ours.c_str());
    }
}

/** @brief The main() of every perf program (see the top of this file).
@param argc, argv the command line; Google Benchmark's flags are consumed, any other is an error.
@param program the program's name in perf/peers.json.
@param prepare called once after the flags are parsed and before any timing (may be empty).
@param after called after the ratios are printed, with the reporter (may be empty).
@return the process exit code. */
inline int runMain(int argc, char** argv, const char* program, const std::function<void()>& prepare,
                   const std::function<void(const RatioReporter&)>& after = {})
{
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    if (prepare)
        prepare();
    RatioReporter reporter(benchmark::CreateDefaultDisplayReporter());
    benchmark::RunSpecifiedBenchmarks(&reporter);
    std::fflush(stdout);
    printRatios(reporter, readPeerPairs(RESECTION_PERF_PEERS_FILE, program));
    if (after)
        after(reporter);
    std::fflush(stdout);
    benchmark::Shutdown();
    return 0;
}

}  // namespace resection_perf

#endif
