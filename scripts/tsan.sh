#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# ThreadSanitizer run of the concurrency tests: the robust front ends (solvePnPRansac,
# findRelativeOrientation) on four threads at once with the same seed and data (bit-identical
# results expected), the thread-parallel PnP sweep, and the termination guards (std::async).
#   scripts/tsan.sh [BUILD_DIR]      (default build-tsan; JOBS=2 parallel jobs)
# Idempotent: configures BUILD_DIR once (later runs rebuild what changed), builds resection_test
# only, runs the tests. Exits non-zero on a data race (TSan report), a failed test (a mismatch
# between threads) or a build error.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
build_dir=${1:-build-tsan}

flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo
       -DCMAKE_CXX_FLAGS=-fsanitize=thread
       -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread
       -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=thread
       -DRESECTION_BUILD_PERF=OFF -DRESECTION_BUILD_SAMPLES=OFF -DRESECTION_BUILD_PYTHON=OFF
       -DRESECTION_WARNINGS_AS_ERRORS=OFF)
JOBS=${JOBS:-2} BUILD_TARGETS=resection_test bash scripts/build.sh "$build_dir" "${flags[@]}"

# The tests that run the library on several threads (grep the tests for std::thread/std::async):
filter='PnPRansacDeterminism.FourThreads*:RansacThreads.*:PnPRansacSweep.*:RansacHangs.*'
log="$build_dir/tsan.log"
export TSAN_OPTIONS="halt_on_error=1 exitcode=66 second_deadlock_stack=1 ${TSAN_OPTIONS:-}"
run() { "$@" "$build_dir/test/resection_test" --gtest_filter="$filter" >"$log" 2>&1; }

status=0
run || status=$?
# GCC 12's TSan cannot map its shadow memory under the high ASLR entropy of recent kernels
# ("unexpected memory mapping"): run again without address randomisation.
if grep -q "unexpected memory mapping" "$log" && command -v setarch >/dev/null; then
    echo "tsan.sh: TSan shadow mapping failed under ASLR; rerunning with setarch -R"
    status=0
    run setarch "$(uname -m)" -R || status=$?
fi
grep -E "^\[ (stats|  PASSED|  FAILED) |^\[==========\]" "$log" || true
races=$(grep -c "WARNING: ThreadSanitizer" "$log" || true)
if [[ "$races" -gt 0 ]]; then
    grep -A30 -m1 "WARNING: ThreadSanitizer" "$log"
    echo "tsan.sh: $races ThreadSanitizer report(s); full log in $log" >&2
    exit 1
fi
if [[ "$status" -ne 0 ]]; then
    tail -40 "$log"
    echo "tsan.sh: the tests failed (exit $status); full log in $log" >&2
    exit "$status"
fi
echo "tsan.sh: clean (no ThreadSanitizer report, all tests passed); log in $log"
