// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The standalone driver (resection_fuzz_random): seeded tapes or tape files, a forked runner with
// a watchdog thread, the supervisor that restarts it after a crash or a hang, and the statistics.
#ifndef RESECTION_FUZZ_DRIVER_HPP
#define RESECTION_FUZZ_DRIVER_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_oracle.hpp"

namespace rfuzz {

//! Bytes of a seeded tape (far more than any generator reads).
constexpr size_t kTapeBytes = 1024;

//! The calls of one run: (entry, call index) pairs from a seed, or tape files.
struct JobSource
{
    uint64_t seed = 1;
    std::vector<int> entries;        //!< entries to fuzz, calls each, in this order
    uint64_t calls = 1000;           //!< calls per entry
    uint64_t firstCall = 0;          //!< index of the first call of each entry
    std::vector<std::string> files;  //!< tape files (replay): when set, these are the jobs

    size_t size() const;
    //! The tape of job j: splitmix64(seed, entry, index) bytes with byte 0 = entry, or the file.
    std::vector<uint8_t> tape(size_t j) const;
    //! Entry index of job j (from byte 0 of the tape for files).
    int entry(size_t j) const;
    //! Call index of job j within its entry (file index for files).
    uint64_t index(size_t j) const;
    //! One-line reproducer of job j: the command that runs it alone.
    std::string reproducer(size_t j) const;
};

//! Options of the runner and supervisor.
struct DriverOptions
{
    int timeoutMs = 1000;   //!< per-call wall-clock limit
    bool fork = true;       //!< run the calls in a supervised child process
    bool verbose = false;   //!< print every call
    std::string dumpDir;    //!< write finding tapes here (first 3 per entry and kind; "": none)
    bool classify = false;  //!< at the end, one "CLASSIFY <reproducer> <entry> <kinds>" per job
};

//! Counts of one entry point.
struct EntryStats
{
    uint64_t calls = 0, returned = 0, cvException = 0, positive = 0;
    uint64_t findings[kKinds] = {};
};

/** Runs jobs [0, source.size()) in supervised children (or in-process with fork = false);
prints a line per finding; returns the statistics per entry index. */
std::vector<EntryStats> runJobs(const JobSource& source, const DriverOptions& options);

//! Writes the tape of every job to dir (a seed corpus for libFuzzer); returns the count.
size_t writeTapes(const JobSource& source, const std::string& dir);

//! Runs job j in this process and prints its description, outcome and findings; 0 if clean.
int runOneVerbose(const JobSource& source, size_t j, const DriverOptions& options);

//! Prints the table of counts; returns the total number of findings.
uint64_t printTable(const std::vector<EntryStats>& stats);

}  // namespace rfuzz

#endif
