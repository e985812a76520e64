// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// resection_fuzz_random: the standalone, seeded front end of the fuzzer.
//
//   resection_fuzz_random [--seed S] [--calls N] [--entry NAME]... [--timeout-ms T]
//                         [--call I] [--dump DIR] [--no-fork] [--verbose] [--list]
//                         [--write-tapes DIR] [--differential]
//   resection_fuzz_random [--classify] [--timeout-ms T] --replay FILE|DIR...
//
// Fills a tape per call with splitmix64(seed, entry, call index), runs N calls per entry point
// (all of them unless --entry is given), prints a line per finding and the table of counts, and
// exits 1 if anything was found. --call I runs the single call I in-process, verbosely (needs
// exactly one --entry). --replay runs tape files (a directory: every file in it); --classify adds
// a line "CLASSIFY <file> <entry> <kinds|clean> | <arguments>" per file. --write-tapes writes the
// tapes instead of running them (a seed corpus for the libFuzzer target; with --call I just that
// one). --dump DIR keeps the tapes of the first three findings of each entry point and kind.
// --differential runs each call twice, over different stack contents (Call::run). Under
// valgrind (--exit-on-first-error=yes with an --error-exitcode) a memcheck error ends the child
// and is counted as a crash of that call.
// Exit status: 0 clean, 1 findings, 2 usage or generator error.
#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "fuzz_driver.hpp"
#include "fuzz_entries.hpp"

namespace {

void usage()
{
    std::fprintf(
        stderr,
        "usage: resection_fuzz_random [--seed S] [--calls N] [--entry NAME]... "
        "[--timeout-ms T] [--call I] [--dump DIR] [--no-fork] [--verbose] [--list] "
        "[--write-tapes DIR] [--differential]\n"
        "       resection_fuzz_random [--classify] [--timeout-ms T] --replay FILE|DIR...\n");
}

//! Adds a file, or every regular file of a directory (sorted), to the replay list.
void addReplay(const std::string& path, std::vector<std::string>& files)
{
    struct stat st;
    if (stat(path.c_str(), &st) != 0)
    {
        std::fprintf(stderr, "resection_fuzz_random: cannot read %s\n", path.c_str());
        std::exit(2);
    }
    if (!S_ISDIR(st.st_mode))
    {
        files.push_back(path);
        return;
    }
    std::vector<std::string> found;
    if (DIR* d = opendir(path.c_str()))
    {
        while (dirent* e = readdir(d))
        {
            const std::string name = e->d_name;
            const std::string full = path + "/" + name;
            if (name[0] != '.' && name != "README.md" && stat(full.c_str(), &st) == 0 &&
                S_ISREG(st.st_mode))
                found.push_back(full);
        }
        closedir(d);
    }
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
}

struct Args
{
    rfuzz::JobSource source;
    rfuzz::DriverOptions options;
    long long call = -1;
    bool list = false;
    bool replay = false;
    std::string writeTapes;
};

Args parse(int argc, char** argv)
{
    Args a;
    bool replay = false;
    int replayPaths = 0;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        auto value = [&]() -> const char* {
            if (i + 1 >= argc)
            {
                usage();
                std::exit(2);
            }
            return argv[++i];
        };
        if (replay && arg.rfind("--", 0) != 0)
            addReplay(arg, a.source.files), ++replayPaths;
        else if (arg == "--seed")
            a.source.seed = std::strtoull(value(), nullptr, 0);
        else if (arg == "--calls")
            a.source.calls = std::strtoull(value(), nullptr, 0);
        else if (arg == "--entry")
        {
            const char* name = value();
            const int e = rfuzz::entryIndex(name);
            if (e < 0)
            {
                std::fprintf(stderr, "resection_fuzz_random: no entry point %s (--list)\n", name);
                std::exit(2);
            }
            a.source.entries.push_back(e);
        }
        else if (arg == "--timeout-ms")
            a.options.timeoutMs = std::atoi(value());
        else if (arg == "--call")
            a.call = std::atoll(value());
        else if (arg == "--dump")
            a.options.dumpDir = value();
        else if (arg == "--no-fork")
            a.options.fork = false;
        else if (arg == "--verbose")
            a.options.verbose = true;
        else if (arg == "--list")
            a.list = true;
        else if (arg == "--differential")
            rfuzz::Call::differential = true;
        else if (arg == "--classify")
            a.options.classify = true;
        else if (arg == "--write-tapes")
            a.writeTapes = value();
        else if (arg == "--replay")
            replay = true;
        else
        {
            usage();
            std::exit(2);
        }
    }
    if (replay && replayPaths == 0)
    {
        std::fprintf(stderr, "resection_fuzz_random: --replay without files\n");
        std::exit(2);
    }
    a.replay = replay;
    if (a.source.entries.empty())
        for (size_t e = 0; e < rfuzz::entries().size(); ++e)
            a.source.entries.push_back(static_cast<int>(e));
    return a;
}

}  // namespace

int main(int argc, char** argv)
{
    const Args a = parse(argc, argv);
    if (a.list)
    {
        for (const rfuzz::Entry& e : rfuzz::entries())
            std::printf("%s\n", e.name);
        return 0;
    }
    if (!a.writeTapes.empty())
    {
        rfuzz::JobSource tapes = a.source;
        if (a.call >= 0)  // just that call (of the one --entry)
            tapes.calls = 1, tapes.firstCall = static_cast<uint64_t>(a.call);
        std::printf("wrote %zu tapes to %s\n", rfuzz::writeTapes(tapes, a.writeTapes),
                    a.writeTapes.c_str());
        return 0;
    }
    if (a.call >= 0)
    {
        if (a.source.entries.size() != 1)
        {
            std::fprintf(stderr, "resection_fuzz_random: --call needs exactly one --entry\n");
            return 2;
        }
        rfuzz::JobSource one = a.source;
        one.calls = static_cast<uint64_t>(a.call) + 1;
        return rfuzz::runOneVerbose(one, static_cast<size_t>(a.call), a.options);
    }
    if (a.replay && a.source.files.empty())
    {
        std::printf("resection_fuzz_random: no tape files to replay\n");
        return 0;
    }
    if (!a.replay)
        std::printf(
            "resection_fuzz_random: seed %llu, %llu calls per entry point, %zu entry "
            "points, timeout %d ms\n",
            static_cast<unsigned long long>(a.source.seed),
            static_cast<unsigned long long>(a.source.calls), a.source.entries.size(),
            a.options.timeoutMs);
    else
        std::printf("resection_fuzz_random: replaying %zu tape files, timeout %d ms\n",
                    a.source.files.size(), a.options.timeoutMs);
    const std::vector<rfuzz::EntryStats> stats = rfuzz::runJobs(a.source, a.options);
    return rfuzz::printTable(stats) == 0 ? 0 : 1;
}
