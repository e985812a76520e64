// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Runner (child side: calls, watchdog, records) and supervisor (parent side: statistics, crash and
// hang attribution, restarts) of resection_fuzz_random.
#include "fuzz_driver.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <opencv2/core.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "fuzz_entries.hpp"
#include "fuzz_files.hpp"

namespace rfuzz {

// ---- jobs ---------------------------------------------------------------------------------------

size_t JobSource::size() const
{
    return files.empty() ? entries.size() * static_cast<size_t>(calls) : files.size();
}

std::vector<uint8_t> JobSource::tape(size_t j) const
{
    if (!files.empty())
    {
        std::ifstream in(files[j], std::ios::binary);
        return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
    }
    uint64_t state = seed;
    state ^= splitmix64(state) + static_cast<uint64_t>(entry(j)) * 0x100000001B3ull;
    state ^= splitmix64(state) + index(j);
    std::vector<uint8_t> t(kTapeBytes);
    for (size_t i = 0; i < t.size(); i += 8)
    {
        const uint64_t v = splitmix64(state);
        for (size_t k = 0; k < 8 && i + k < t.size(); ++k)
            t[i + k] = static_cast<uint8_t>(v >> (8 * k));
    }
    t[0] = static_cast<uint8_t>(entry(j));
    return t;
}

int JobSource::entry(size_t j) const
{
    if (files.empty())
        return entries[j / calls];
    const std::vector<uint8_t> t = tape(j);
    return (t.empty() ? 0 : t[0]) % static_cast<int>(rfuzz::entries().size());
}

uint64_t JobSource::index(size_t j) const { return files.empty() ? firstCall + j % calls : j; }

std::string JobSource::reproducer(size_t j) const
{
    if (!files.empty())
        return "resection_fuzz_random --replay " + files[j];
    return "resection_fuzz_random --seed " + std::to_string(seed) + " --entry " +
           rfuzz::entries()[entry(j)].name + " --call " + std::to_string(index(j));
}

// ---- the runner (child) -------------------------------------------------------------------------

namespace {

using Sink = std::function<void(const std::string&)>;

int64_t nowMs()
{
    using namespace std::chrono;
    return duration_cast<milliseconds>(steady_clock::now().time_since_epoch()).count();
}

std::string oneLine(std::string s)
{
    for (char& ch : s)
        if (ch == '\n' || ch == '\r')
            ch = ' ';
    return s;
}

//! Watches the running call; past the limit it reports the hang and ends the process.
class Watchdog
{
public:
    Watchdog(const Sink& sink, int limitMs, std::function<void()> onHang)
        : sink_(sink), limitMs_(limitMs), onHang_(std::move(onHang)), thread_([this] { loop(); })
    {
    }
    ~Watchdog()
    {
        stop_ = true;
        thread_.join();
    }
    void arm(size_t job)
    {
        job_ = job;
        start_ = nowMs();
    }
    void disarm() { start_ = -1; }

private:
    void loop()
    {
        while (!stop_)
        {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            const int64_t start = start_;
            if (start >= 0 && nowMs() - start > limitMs_)
            {
                sink_("H " + std::to_string(job_.load()) + " " + std::to_string(nowMs() - start) +
                      "\n");
                onHang_();
                _exit(3);
            }
        }
    }

    const Sink& sink_;
    const int limitMs_;
    std::function<void()> onHang_;
    std::atomic<int64_t> start_{-1};
    std::atomic<size_t> job_{0};
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

//! Runs jobs [start, size) and reports each through sink (B, D, F, E records; X at the end).
void runRange(const JobSource& src, size_t start, const Sink& sink, const DriverOptions& opt,
              std::function<void()> onHang)
{
    cv::setNumThreads(0);
    Watchdog dog(sink, opt.timeoutMs, std::move(onHang));
    for (size_t j = start; j < src.size(); ++j)
    {
        sink("B " + std::to_string(j) + "\n");
        const std::vector<uint8_t> tape = src.tape(j);
        Call call;
        call.beforeRun = [&](const Call& c) {
            sink("D " + std::to_string(j) + " " + std::to_string(c.tape ? c.tape->used() : 0) +
                 " " + oneLine(c.description()) + "\n");
            dog.arm(j);
        };
        dog.arm(j);
        try
        {
            runTape(tape.data(), tape.size(), call);
        }
        catch (const std::exception& e)  // outside Call::run: a bug of the fuzzer itself
        {
            sink("G " + std::to_string(j) + " " + oneLine(e.what()) + "\n");
            _exit(2);
        }
        dog.disarm();
        for (const Finding& f : call.findings())
            sink("F " + std::to_string(j) + " " + std::to_string(f.kind) + " " + oneLine(f.what) +
                 "\n");
        sink("E " + std::to_string(j) + " " + std::to_string(static_cast<int>(call.result())) +
             " " + std::to_string(call.positive() ? 1 : 0) + " " + oneLine(call.error()) + "\n");
    }
    sink("X\n");
}

// ---- the supervisor (parent) --------------------------------------------------------------------

//! Turns the records of a runner into statistics and finding lines.
class Aggregator
{
public:
    Aggregator(const JobSource& src, const DriverOptions& opt)
        : src_(src), opt_(opt), stats_(rfuzz::entries().size())
    {
    }

    void onLine(const std::string& line)
    {
        std::istringstream in(line);
        char tag = 0;
        size_t j = 0;
        in >> tag;
        if (tag == 'X')
        {
            done_ = true;
            return;
        }
        in >> j;
        if (tag == 'B')
            begin(j);
        else if (tag == 'D')
        {
            in >> used_, std::getline(in >> std::ws, desc_);
            if (opt_.classify)
                descs_[j] = desc_;
        }
        else if (tag == 'F')
        {
            int kind = 0;
            std::string what;
            in >> kind;
            std::getline(in >> std::ws, what);
            finding(j, kind, what);
        }
        else if (tag == 'E')
            end(j, in);
        else if (tag == 'G')
        {
            std::string what;
            std::getline(in >> std::ws, what);
            std::fprintf(stderr,
                         "resection_fuzz_random: generator error (a fuzzer bug) in %s: %s\n",
                         src_.reproducer(j).c_str(), what.c_str());
            std::exit(2);
        }
        else if (tag == 'H')
        {
            long ms = 0;
            in >> ms;
            finding(j, K_HANG, "call still running after " + std::to_string(ms) + " ms");
            hung_ = true;
        }
    }

    //! The child ended: attributes a crash to the job it was running; returns the restart job.
    size_t childEnded(int status, size_t from)
    {
        if (done_)
            return src_.size();
        if (current_ < 0)
            return from;  // died between jobs (should not happen): go on
        const size_t j = static_cast<size_t>(current_);
        if (!hung_)
        {
            std::string how = WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                                                  : "exit " + std::to_string(WEXITSTATUS(status));
            finding(j, K_CRASH, "the process died (" + how + "; sanitizer/valgrind report above)");
        }
        current_ = -1;
        hung_ = false;
        return j + 1;
    }
    void killedAfterSilence(size_t j)
    {
        finding(j, K_HANG, "no progress; killed by the supervisor");
        hung_ = true;
    }
    long current() const { return current_; }
    std::vector<EntryStats>& stats() { return stats_; }
    //! The CLASSIFY lines of --classify: the kinds found per job.
    void printClassification() const
    {
        for (size_t j = 0; j < src_.size(); ++j)
        {
            const auto it = kinds_.find(j);
            std::string kinds;
            for (int k = 0; k < kKinds; ++k)
                if (it != kinds_.end() && (it->second & (1u << k)))
                    kinds += (kinds.empty() ? "" : ",") + std::string(kindName(k));
            const auto d = descs_.find(j);
            std::printf("CLASSIFY %s %s %s | %s\n",
                        src_.files.empty() ? src_.reproducer(j).c_str() : src_.files[j].c_str(),
                        rfuzz::entries()[src_.entry(j)].name,
                        kinds.empty() ? "clean" : kinds.c_str(),
                        d == descs_.end() ? "" : d->second.c_str());
        }
    }

private:
    void begin(size_t j)
    {
        current_ = static_cast<long>(j);
        desc_.clear();
        used_ = 0;
        ++stats_[src_.entry(j)].calls;
        if (opt_.verbose)
            std::printf("call %zu %s\n", j, src_.reproducer(j).c_str());
    }
    void end(size_t j, std::istringstream& in)
    {
        int result = 0, positive = 0;
        in >> result >> positive;
        EntryStats& s = stats_[src_.entry(j)];
        if (opt_.verbose)
        {
            std::string error;
            std::getline(in >> std::ws, error);
            static const char* const results[3] = {"returned", "cv::Exception", "other"};
            std::printf("  %s %s%s | args: %s\n", results[result % 3], positive ? "" : "(false) ",
                        error.c_str(), desc_.c_str());
        }
        s.returned += result == static_cast<int>(Result::Returned);
        s.cvException += result == static_cast<int>(Result::CvException);
        s.positive += result == static_cast<int>(Result::Returned) && positive;
        current_ = -1;
    }
    void finding(size_t j, int kind, const std::string& what)
    {
        kinds_[j] |= 1u << kind;
        ++stats_[src_.entry(j)].findings[kind];
        const std::string where = src_.files.empty() ? "seed=" + std::to_string(src_.seed) +
                                                           " call=" + std::to_string(src_.index(j))
                                                     : "tape=" + src_.files[j];
        std::printf("FINDING %s %s %s: %s | args: %s | rerun: %s\n", kindName(kind),
                    rfuzz::entries()[src_.entry(j)].name, where.c_str(), what.c_str(),
                    desc_.c_str(), src_.reproducer(j).c_str());
        std::fflush(stdout);
        if (!opt_.dumpDir.empty() && stats_[src_.entry(j)].findings[kind] <= 3)
            dump(j, kind);  // the first three of each entry point and kind
    }
    void dump(size_t j, int kind) const
    {
        std::vector<uint8_t> tape = src_.tape(j);
        if (used_ > 0 && used_ < tape.size() && kind != K_CRASH)
            tape.resize(used_);  // bytes past `used` were never read: zeros are equivalent
        const std::string path = opt_.dumpDir + "/" + rfuzz::entries()[src_.entry(j)].name + "-" +
                                 kindName(kind) + "-s" + std::to_string(src_.seed) + "-c" +
                                 std::to_string(src_.index(j)) + ".tape";
        std::ofstream(path, std::ios::binary)
            .write(reinterpret_cast<const char*>(tape.data()),
                   static_cast<std::streamsize>(tape.size()));
    }

    const JobSource& src_;
    const DriverOptions& opt_;
    std::vector<EntryStats> stats_;
    long current_ = -1;
    std::string desc_;
    size_t used_ = 0;
    bool done_ = false, hung_ = false;
    std::map<size_t, unsigned> kinds_;
    std::map<size_t, std::string> descs_;  // --classify: the description of each job
};

//! Reads the records of one child until it ends; returns the job to restart from.
size_t superviseChild(pid_t pid, int fd, size_t from, Aggregator& agg, const DriverOptions& opt)
{
    std::string buffer;
    char chunk[65536];
    const int silenceMs = 10 * opt.timeoutMs + 10000;
    for (;;)
    {
        pollfd p{fd, POLLIN, 0};
        if (poll(&p, 1, silenceMs) == 0)
        {
            kill(pid, SIGKILL);
            if (agg.current() >= 0)
                agg.killedAfterSilence(static_cast<size_t>(agg.current()));
            break;
        }
        const ssize_t n = read(fd, chunk, sizeof chunk);
        if (n <= 0)
            break;
        buffer.append(chunk, static_cast<size_t>(n));
        size_t eol;
        while ((eol = buffer.find('\n')) != std::string::npos)
        {
            agg.onLine(buffer.substr(0, eol));
            buffer.erase(0, eol + 1);
        }
    }
    close(fd);
    int status = 0;
    waitpid(pid, &status, 0);
    return agg.childEnded(status, from);
}

}  // namespace

std::vector<EntryStats> runJobs(const JobSource& source, const DriverOptions& options)
{
    Aggregator agg(source, options);
    if (!options.fork)
    {
        std::mutex m;
        const Sink sink = [&](const std::string& line) {
            std::lock_guard<std::mutex> lock(m);
            agg.onLine(line.substr(0, line.size() - 1));
        };
        runRange(source, 0, sink, options, [&] { printTable(agg.stats()); });
        if (options.classify)
            agg.printClassification();
        return agg.stats();
    }
    scratchDir();  // one for the runners (they end with _exit): removed when this process exits
    size_t start = 0;
    while (start < source.size())
    {
        int fds[2];
        if (pipe(fds) != 0)
            throw std::runtime_error("pipe failed");
        std::fflush(stdout);
        const pid_t pid = fork();
        if (pid == 0)
        {
            close(fds[0]);
            const Sink sink = [fd = fds[1]](const std::string& line) {
                for (size_t off = 0; off < line.size();)
                {
                    const ssize_t n = write(fd, line.data() + off, line.size() - off);
                    if (n <= 0)
                        _exit(4);
                    off += static_cast<size_t>(n);
                }
            };
            runRange(source, start, sink, options, [] {});
            _exit(0);
        }
        close(fds[1]);
        start = superviseChild(pid, fds[0], start, agg, options);
    }
    if (options.classify)
        agg.printClassification();
    return agg.stats();
}

size_t writeTapes(const JobSource& source, const std::string& dir)
{
    for (size_t j = 0; j < source.size(); ++j)
    {
        const std::vector<uint8_t> tape = source.tape(j);
        const std::string path = dir + "/" + rfuzz::entries()[source.entry(j)].name + "-s" +
                                 std::to_string(source.seed) + "-c" +
                                 std::to_string(source.index(j)) + ".tape";
        std::ofstream(path, std::ios::binary)
            .write(reinterpret_cast<const char*>(tape.data()),
                   static_cast<std::streamsize>(tape.size()));
    }
    return source.size();
}

int runOneVerbose(const JobSource& source, size_t j, const DriverOptions& options)
{
    const std::vector<uint8_t> tape = source.tape(j);
    Call call;
    const int entry = runTape(tape.data(), tape.size(), call);
    (void)options;
    static const char* const results[3] = {"returned", "cv::Exception", "other exception"};
    std::printf("entry: %s\nargs: %s\noutcome: %s%s%s%s%s\n", rfuzz::entries()[entry].name,
                call.description().c_str(), results[static_cast<int>(call.result())],
                call.positive() ? "" : " (false)", call.error().empty() ? "" : " (",
                call.error().c_str(), call.error().empty() ? "" : ")");
    for (const Finding& f : call.findings())
        std::printf("FINDING %s: %s\n", kindName(f.kind), f.what.c_str());
    return call.findings().empty() ? 0 : 1;
}

uint64_t printTable(const std::vector<EntryStats>& stats)
{
    std::printf("\n%-35s %7s %7s %7s %7s", "entry point", "calls", "return", "cv::Exc", "pos");
    for (int k = 0; k < kKinds; ++k)
        std::printf(" %*s", k == K_ACCEPTED_BAD ? 12 : 9, kindName(k));
    std::printf("\n");
    uint64_t total = 0;
    EntryStats sum;
    for (size_t e = 0; e < stats.size(); ++e)
    {
        const EntryStats& s = stats[e];
        if (s.calls == 0)
            continue;
        std::printf("%-35s %7llu %7llu %7llu %7llu", rfuzz::entries()[e].name,
                    static_cast<unsigned long long>(s.calls),
                    static_cast<unsigned long long>(s.returned),
                    static_cast<unsigned long long>(s.cvException),
                    static_cast<unsigned long long>(s.positive));
        sum.calls += s.calls, sum.returned += s.returned, sum.cvException += s.cvException;
        sum.positive += s.positive;
        for (int k = 0; k < kKinds; ++k)
        {
            std::printf(" %*llu", k == K_ACCEPTED_BAD ? 12 : 9,
                        static_cast<unsigned long long>(s.findings[k]));
            total += s.findings[k];
            sum.findings[k] += s.findings[k];
        }
        std::printf("\n");
    }
    std::printf("%-35s %7llu %7llu %7llu %7llu", "total",
                static_cast<unsigned long long>(sum.calls),
                static_cast<unsigned long long>(sum.returned),
                static_cast<unsigned long long>(sum.cvException),
                static_cast<unsigned long long>(sum.positive));
    for (int k = 0; k < kKinds; ++k)
        std::printf(" %*llu", k == K_ACCEPTED_BAD ? 12 : 9,
                    static_cast<unsigned long long>(sum.findings[k]));
    std::printf("\nfindings: %llu\n", static_cast<unsigned long long>(total));
    std::fflush(stdout);
    return total;
}

}  // namespace rfuzz
