// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// resection_fuzz: the libFuzzer front end. The input is the tape; any finding aborts, so that
// libFuzzer keeps the input (crash-*), and -timeout covers the hangs.
#include <opencv2/core.hpp>

#include <cstdio>
#include <cstdlib>

#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    cv::setNumThreads(0);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    rfuzz::Call call;
    const int entry = rfuzz::runTape(data, size, call);
    if (call.findings().empty())
        return 0;
    std::fprintf(stderr, "resection_fuzz: %s\n  args: %s\n", rfuzz::entries()[entry].name,
                 call.description().c_str());
    for (const rfuzz::Finding& f : call.findings())
        std::fprintf(stderr, "  FINDING %s: %s\n", rfuzz::kindName(f.kind), f.what.c_str());
    std::fflush(stderr);
    std::abort();
}
