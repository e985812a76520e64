// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
//
// Helpers shared by accuracy_p3p, accuracy_relative and accuracy_intersection: quantiles, number
// formatting for the tables, the command line options every program takes, output files, wall
// time per solver, and the thread fan-out over chunks of instances. Header only (one program per
// translation unit); no global mutable state.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace resection_accuracy {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// The noise-free part of every success tolerance (as in test_p3p_random.cpp).
constexpr double kToleranceFloor = 1e-6;
/// The most worker threads a program accepts.
constexpr int kMaxThreads = 64;

// ---- statistics ---------------------------------------------------------------------------------

/// @brief Success tolerance 1e-6 + k sigma / f.
/// @param sigma pixel noise (px)
/// @param f focal length (px)
/// @param k factor of the noise term
inline double tolerance(double sigma, double f, double k)
{
    return kToleranceFloor + k * sigma / f;
}

/// @brief Quantile of sorted values: the element at round(q (n - 1)); NaN when empty.
/// @param sorted values in ascending order
/// @param q quantile in [0, 1]
inline double quantileSorted(const std::vector<float>& sorted, double q)
{
    if (sorted.empty())
        return kNaN;
    const double pos = q * static_cast<double>(sorted.size() - 1);
    const size_t k = std::min(sorted.size() - 1, static_cast<size_t>(pos + 0.5));
    return static_cast<double>(sorted[k]);
}

/// @brief Quantile of unsorted values (sorts a copy); see quantileSorted.
/// @param v values in any order
/// @param q quantile in [0, 1]
inline double quantile(std::vector<float> v, double q)
{
    std::sort(v.begin(), v.end());
    return quantileSorted(v, q);
}

/// @brief Wall time (seconds) and number of solver calls it covers.
struct Timing
{
    double seconds = 0.0;
    std::uint64_t calls = 0;

    /// @brief Adds the time of another thread or chunk.
    /// @param o the timing to add
    void merge(const Timing& o)
    {
        seconds += o.seconds;
        calls += o.calls;
    }

    /// @brief Mean time per call in ns; NaN without calls.
    double nsPerCall() const { return calls ? 1e9 * seconds / static_cast<double>(calls) : kNaN; }
};

/// @brief Steady-clock stopwatch started at construction.
struct Stopwatch
{
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

    /// @brief Seconds since construction.
    double seconds() const
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
};

/// @brief Index of the solver definition with the given key; defs.size() when there is none.
/// @param defs solver definitions (anything with a std::string member key)
/// @param key the CSV key looked for
template <class Defs>
size_t indexOfKey(const Defs& defs, const std::string& key)
{
    size_t index = defs.size();
    for (size_t s = 0; s < defs.size(); ++s)
        if (defs[s].key == key)
            index = s;
    return index;
}

// ---- number formatting ------------------------------------------------------------------------

/// @brief Scientific notation with a short exponent: 1.23e-05 -> "1.23e-5"; "nan", "inf", "-inf".
/// @param v the value
/// @param digits digits after the decimal point of the mantissa
inline std::string fmtG(double v, int digits = 2)
{
    if (std::isnan(v))
        return "nan";
    if (std::isinf(v))
        return v > 0 ? "inf" : "-inf";
    std::ostringstream os;
    os << std::setprecision(digits + 1) << std::scientific << v;
    std::string s = os.str();
    const size_t e = s.find('e');
    if (e != std::string::npos)
    {
        std::string mant = s.substr(0, e), ex = s.substr(e + 1);
        const char sign = ex[0];
        ex = ex.substr(1);
        while (ex.size() > 1 && ex[0] == '0')
            ex = ex.substr(1);
        s = mant + "e" + (sign == '-' ? "-" : "") + ex;
    }
    return s;
}

/// @brief Fixed notation with the given number of decimals.
/// @param v the value
/// @param digits decimals
inline std::string fmtFixed(double v, int digits)
{
    std::ostringstream os;
    os << std::fixed << std::setprecision(digits) << v;
    return os.str();
}

// ---- command line and output ------------------------------------------------------------------

/// @brief Strictly parsed positive count ("12x", "0" and values above max throw).
/// @param s the text
/// @param what the option, for the message
/// @param max the largest accepted value
inline size_t parseCount(const std::string& s, const char* what, unsigned long long max)
{
    char* end = nullptr;
    const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
    if (s.empty() || s[0] == '-' || end == s.c_str() || *end != '\0' || v == 0 || v > max)
        throw std::invalid_argument(std::string("bad ") + what + " '" + s + "'");
    return static_cast<size_t>(v);
}

/// @brief Reads argv flag by flag; value() takes the argument after the current flag.
class ArgReader
{
public:
    /// @brief Reader over argv[1..argc).
    /// @param argc argument count
    /// @param argv arguments
    ArgReader(int argc, char** argv) : argc_(argc), argv_(argv) {}

    /// @brief Moves to the next flag; false at the end.
    bool next()
    {
        if (i_ + 1 >= argc_)
            return false;
        flag_ = argv_[++i_];
        return true;
    }

    /// @brief The current flag.
    const std::string& flag() const { return flag_; }

    /// @brief The value after the current flag (consumed); throws when there is none.
    std::string value()
    {
        if (i_ + 1 >= argc_)
            throw std::invalid_argument("missing value after " + flag_);
        return argv_[++i_];
    }

private:
    int argc_;
    char** argv_;
    int i_ = 0;
    std::string flag_;
};

/// @brief The options every accuracy program takes: --out DIR, --threads T, --seed S.
struct CommonOptions
{
    std::string out = ".";
    int threads = 1;
    std::uint64_t seed = 0;

    /// @brief Takes the current flag if it is a common option.
    /// @param args the reader, positioned on a flag
    /// @return true when the flag (and its value) was consumed
    bool parse(ArgReader& args)
    {
        const std::string& a = args.flag();
        if (a == "--out")
            out = args.value();
        else if (a == "--threads")
            threads = static_cast<int>(parseCount(args.value(), "--threads",
                                                  static_cast<unsigned long long>(kMaxThreads)));
        else if (a == "--seed")
            seed = std::strtoull(args.value().c_str(), nullptr, 10);
        else
            return false;
        return true;
    }
};

/// @brief Parses the command line of a program whose own options are one set size and --smoke:
/// [--out DIR] [COUNT_FLAG N] [--threads T] [--seed S] [--smoke]; throws on anything else.
/// @param argc argument count
/// @param argv arguments
/// @param program name for the usage message
/// @param countFlag the set-size option, e.g. "--pairs" (1 to 10,000,000)
/// @param count the default set size
/// @param smokeCount the set size of --smoke
/// @param opt receives the common options (its defaults, e.g. the seed, set beforehand)
/// @return the set size
inline size_t parseSetCommandLine(int argc, char** argv, const std::string& program,
                                  const std::string& countFlag, size_t count, size_t smokeCount,
                                  CommonOptions& opt)
{
    for (ArgReader args(argc, argv); args.next();)
    {
        const std::string& a = args.flag();
        if (opt.parse(args))
            continue;
        if (a == countFlag)
            count = parseCount(args.value(), countFlag.c_str(), 10000000ull);
        else if (a == "--smoke")
            count = smokeCount;
        else
            throw std::invalid_argument("unknown argument " + a + " (usage: " + program +
                                        " [--out DIR] [" + countFlag +
                                        " N] [--threads T] [--seed S] [--smoke])");
    }
    return count;
}

/// @brief Opens dir/name for writing; throws when it cannot.
/// @param dir output folder
/// @param name file name
inline std::ofstream openOutput(const std::string& dir, const std::string& name)
{
    std::ofstream f(dir + "/" + name);
    if (!f)
        throw std::runtime_error("cannot write " + dir + "/" + name);
    return f;
}

/// @brief Runs a program body, reporting an exception as "program: message" with exit code 2.
/// @param program name for the message
/// @param body callable returning the exit code
template <class Body>
int guardedMain(const char* program, Body&& body)
{
    try
    {
        return body();
    }
    catch (const std::exception& e)
    {
        std::cerr << program << ": " << e.what() << "\n";
        return 2;
    }
}

// ---- thread fan-out over chunks ---------------------------------------------------------------

/// @brief A chunk of instances: its number and the index range [begin, begin + size).
struct Chunk
{
    size_t index = 0, begin = 0, size = 0;
};

/// @brief Hands out the chunks of count instances to the workers, each once.
class ChunkQueue
{
public:
    /// @brief Queue over count instances in chunks of chunkSize.
    /// @param count number of instances
    /// @param chunkSize instances per chunk (> 0)
    ChunkQueue(size_t count, size_t chunkSize)
        : count_(count), chunkSize_(chunkSize), chunks_((count + chunkSize - 1) / chunkSize)
    {
    }

    /// @brief Takes the next chunk; false when none is left.
    /// @param chunk receives the chunk
    bool pop(Chunk& chunk)
    {
        const size_t c = next_.fetch_add(1);
        if (c >= chunks_)
            return false;
        chunk.index = c;
        chunk.begin = c * chunkSize_;
        chunk.size = std::min(count_, chunk.begin + chunkSize_) - chunk.begin;
        return true;
    }

    /// @brief No more chunks for anyone (after an error).
    void stop() { next_.store(chunks_); }

private:
    size_t count_, chunkSize_, chunks_;
    std::atomic<size_t> next_{0};
};

/// @brief Runs worker(tid, queue) on threads 0..threads-1 (0 on the calling thread) until the
/// chunks run out. An exception stops the queue; the first (by thread) is rethrown as
/// std::runtime_error(context + message) after all threads are joined.
/// @param count number of instances
/// @param chunkSize instances per chunk
/// @param threads number of threads (>= 1)
/// @param worker callable (size_t tid, ChunkQueue& queue): its own set-up, then pops chunks
/// @param context prefix of a rethrown message
template <class Worker>
void forEachChunk(size_t count, size_t chunkSize, int threads, Worker&& worker,
                  const std::string& context = std::string())
{
    ChunkQueue queue(count, chunkSize);
    std::vector<std::string> errors(static_cast<size_t>(threads));
    const auto guarded = [&](size_t tid) {
        try
        {
            worker(tid, queue);
        }
        catch (const std::exception& e)
        {
            errors[tid] = e.what();
            queue.stop();
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back(guarded, static_cast<size_t>(t));
    guarded(0);
    for (auto& t : pool)
        t.join();
    for (const auto& e : errors)
        if (!e.empty())
            throw std::runtime_error(context + e);
}

/// @brief Wall time per worker thread and solver: each thread adds to its own entries only.
class ThreadTimings
{
public:
    /// @brief Zero times for threads x solvers.
    /// @param threads number of worker threads
    /// @param solvers number of solvers
    ThreadTimings(int threads, size_t solvers)
        : solvers_(solvers), t_(static_cast<size_t>(threads) * solvers)
    {
    }

    /// @brief Number of solvers.
    size_t solvers() const { return solvers_; }

    /// @brief The entry of one thread and solver.
    /// @param tid thread number
    /// @param solver solver index
    Timing& at(size_t tid, size_t solver) { return t_[tid * solvers_ + solver]; }

    /// @brief A solver's time summed over the threads (in thread order).
    /// @param solver solver index
    Timing total(size_t solver) const
    {
        Timing sum;
        for (size_t k = solver; k < t_.size(); k += solvers_)
            sum.merge(t_[k]);
        return sum;
    }

private:
    size_t solvers_;
    std::vector<Timing> t_;
};

/// @brief Times the solvers on one chunk, taking turns: the order rotates with the chunk number.
/// @param chunk the chunk
/// @param timings where the time of each solver is added (entries of thread tid)
/// @param tid the calling thread's number
/// @param solve callable (size_t solver, size_t j): one call on instance chunk.begin + j
template <class Solve>
void solveInTurn(const Chunk& chunk, ThreadTimings& timings, size_t tid, Solve&& solve)
{
    const size_t solvers = timings.solvers();
    for (size_t r = 0; r < solvers; ++r)
    {
        const size_t s = (chunk.index + r) % solvers;
        const Stopwatch watch;
        for (size_t j = 0; j < chunk.size; ++j)
            solve(s, j);
        Timing& t = timings.at(tid, s);
        t.seconds += watch.seconds();
        t.calls += chunk.size;
    }
}

}  // namespace resection_accuracy
