#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# Fuzzes the public API (issue 11): builds build-fuzz/ with clang-14 (library with
# -fsanitize=fuzzer-no-link,address,undefined), runs the libFuzzer target resection_fuzz for a
# bounded time on a corpus seeded from test/fuzz/regressions/, then the standalone seeded driver
# resection_fuzz_random; exits non-zero on any finding. Idempotent (re-runs reuse build and corpus).
#   scripts/fuzz.sh
# Environment:
#   FUZZ_SECONDS     libFuzzer time budget, seconds (default 180; 0 skips libFuzzer)
#   FUZZ_CALLS       standalone calls per entry point (default 4000: about 30 min for the 25 entry
#                    points of issue 11 (45 now) under ASan+UBSan on a loaded 2-core machine, most of it in
#                    findRelativeOrientation; 20000: 2-3 hours; 0 skips the driver)
#   FUZZ_SEED        seed of libFuzzer and of the standalone driver (default 1)
#   FUZZ_TIMEOUT_MS  per-call limit of the standalone driver, ms (default 10000: the 1 s limit of
#                    an uninstrumented build; these solvers run 10-40x slower under ASan+UBSan)
#   FUZZ_LIBFUZZER_TIMEOUT  libFuzzer -timeout, s (default 30: its coverage instrumentation costs
#                    another 2-5x)
#   FUZZ_KEEP        1 (default): copy new crash/hang reproducers into test/fuzz/regressions/
#                    (at most FUZZ_KEEP_MAX per entry point and kind not yet represented there)
#   FUZZ_KEEP_MAX    default 2
#   BUILD_DIR        default build-fuzz;  JOBS  parallel build jobs (default 2)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

seconds=${FUZZ_SECONDS:-180}
calls=${FUZZ_CALLS:-4000}
seed=${FUZZ_SEED:-1}
timeout_ms=${FUZZ_TIMEOUT_MS:-10000}
lf_timeout=${FUZZ_LIBFUZZER_TIMEOUT:-30}
keep=${FUZZ_KEEP:-1}
keep_max=${FUZZ_KEEP_MAX:-2}
build_dir=${BUILD_DIR:-build-fuzz}
regressions=test/fuzz/regressions

# ---- 1. packages: the project's, and clang-14 with its runtimes (libFuzzer, sanitizers) ---------
bash scripts/bootstrap.sh
missing=()
for p in clang-14 libclang-rt-14-dev; do
    status=$(dpkg-query -W -f='${db:Status-Abbrev}' "$p" 2>/dev/null || true)
    [[ "$status" == ii* ]] || missing+=("$p")
done
if [[ ${#missing[@]} -gt 0 ]]; then
    as_root=()
    if [[ $(id -u) -ne 0 ]]; then
        if ! command -v sudo >/dev/null 2>&1; then
            echo "fuzz.sh: need root (or sudo) to install ${missing[*]}" >&2
            exit 1
        fi
        as_root=(sudo)
    fi
    echo "fuzz.sh: installing ${missing[*]}"
    "${as_root[@]}" apt-get update -q
    "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}"
fi

# ---- 2. build -----------------------------------------------------------------------------------
# RESECTION_SANITIZE adds -fsanitize=address,undefined everywhere; test/fuzz/CMakeLists.txt
# compiles the libFuzzer target's own copy of the library with -fsanitize=fuzzer-no-link on top
# (coverage) and links it with -fsanitize=fuzzer; the standalone driver links the shared library.
export CC=clang-14 CXX=clang++-14
BUILD_TARGETS="resection_fuzz resection_fuzz_random" bash scripts/build.sh "$build_dir" \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS= \
    -DRESECTION_SANITIZE=ON -DRESECTION_BUILD_FUZZ=ON -DRESECTION_BUILD_TESTS=OFF \
    -DRESECTION_BUILD_PERF=OFF -DRESECTION_BUILD_SAMPLES=OFF -DRESECTION_BUILD_PYTHON=OFF \
    -DRESECTION_WARNINGS_AS_ERRORS=OFF
fuzz_bin="$build_dir/test/fuzz/resection_fuzz"
driver="$build_dir/test/fuzz/resection_fuzz_random"
out="$build_dir/fuzz-out"
mkdir -p "$out/corpus" "$out/artifacts" "$out/findings"
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

# keep <tape files...>: copies crash/hang reproducers into test/fuzz/regressions/, unless a stored
# tape has the same arguments, or FUZZ_KEEP_MAX of that entry point and kind are there already.
keep_reproducers() {
    [[ $keep == 1 && $# -gt 0 ]] || return 0
    local have line file entry rest kinds args kind n name
    have=$("$driver" --classify --timeout-ms "$timeout_ms" --replay "$regressions" 2>/dev/null |
        grep '^CLASSIFY' | cut -d' ' -f3- || true)
    while read -r line; do
        read -r _ file entry rest <<<"$line"
        kinds=${rest%% | *}
        args=${rest#* | }
        grep -qF -- "| $args" <<<"$have" && continue  # the same call is stored already
        for kind in crash hang; do
            [[ ",$kinds," == *",$kind,"* ]] || continue
            n=$(grep -c -- "^$entry [^|]*$kind" <<<"$have" || true)
            [[ $n -lt $keep_max ]] || continue
            name="$regressions/$entry-$kind-$(sha1sum "$file" | cut -c1-10).tape"
            [[ -e "$name" ]] || { cp "$file" "$name"; echo "fuzz.sh: kept $name"; }
            have+=$'\n'"$entry $kinds | $args"
        done
    done < <("$driver" --classify --timeout-ms "$timeout_ms" --replay "$@" 2>/dev/null |
        grep '^CLASSIFY' || true)
}

status=0
# ---- 3. libFuzzer -------------------------------------------------------------------------------
if [[ $seconds -gt 0 ]]; then
    # Seeds: the stored tapes but the hangs (each would cost the whole -timeout), and 4 seeded
    # tapes per entry point.
    for f in "$regressions"/*.tape; do
        [[ -e "$f" && "$f" != *-hang* ]] && cp -n "$f" "$out/corpus/"
    done
    "$driver" --seed "$seed" --calls 4 --write-tapes "$out/corpus" >/dev/null
    rm -f "$out/artifacts"/*
    # Fork mode with ignore_*: one finding does not end the session; each is kept as an artifact.
    "$fuzz_bin" -seed="$seed" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
        -max_total_time="$seconds" -timeout="$lf_timeout" -rss_limit_mb=4096 \
        -max_len=1024 -print_final_stats=1 -artifact_prefix="$out/artifacts/" "$out/corpus" \
        >"$out/libfuzzer.log" 2>&1 || true
    last=$(grep -E '^#[0-9]+: cov:' "$out/libfuzzer.log" | tail -n 1 || true)
    echo "fuzz.sh: libFuzzer, ${seconds} s: ${last:-no progress line} (log $out/libfuzzer.log)"
    # crash-/timeout-/oom-/leak- files are findings; slow-unit- files (> 10 s) are only noted.
    artifacts=()
    for f in "$out"/artifacts/crash-* "$out"/artifacts/timeout-* "$out"/artifacts/oom-* \
        "$out"/artifacts/leak-*; do
        [[ -e "$f" ]] && artifacts+=("$f")
    done
    echo "fuzz.sh: libFuzzer kept ${#artifacts[@]} crash/timeout/oom/leak inputs in $out/artifacts"
    if [[ ${#artifacts[@]} -gt 0 ]]; then
        status=1
        keep_reproducers "${artifacts[@]}"
    fi
fi

# ---- 4. standalone driver -----------------------------------------------------------------------
if [[ $calls -gt 0 ]]; then
    rm -f "$out/findings"/*
    rc=0
    "$driver" --seed "$seed" --calls "$calls" --timeout-ms "$timeout_ms" --dump "$out/findings" \
        >"$out/random.log" || rc=$?
    grep -v '^FINDING' "$out/random.log" || true
    echo "fuzz.sh: findings by kind and entry point (one line each in $out/random.log):"
    grep '^FINDING' "$out/random.log" | awk '{print "  " $2, $3}' | sort | uniq -c || true
    if [[ $rc != 0 ]]; then
        status=1
        found=("$out"/findings/*-crash-* "$out"/findings/*-hang-*)
        existing=()
        for f in "${found[@]}"; do [[ -e "$f" ]] && existing+=("$f"); done
        keep_reproducers "${existing[@]}"
    fi
fi
exit $status
