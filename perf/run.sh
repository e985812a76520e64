#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# Runs every perf program (Google Benchmark) into JSON, for perf/compare.py.
#   perf/run.sh [options]
#     -b, --build DIR        build folder (default: $BUILD_DIR or build/); configured and built
#                            with scripts/build.sh when it has no CMakeCache.txt, else brought up
#                            to date with `cmake --build` (the perf programs only)
#         --no-build         use the programs in the build folder as they are
#     -o, --out DIR          output folder (default: perf-results/<UTC date-time>/ in the build folder)
#     -r, --repetitions N    --benchmark_repetitions (default 10; at least 10 for compare.py's medians)
#     -f, --filter REGEX     --benchmark_filter, applied to every program
#     -m, --min-time SEC     --benchmark_min_time per repetition (default: Google Benchmark's 0.5)
#     -p, --programs LIST    comma-separated program names (default: every perf_* in <build>/perf)
#     -c, --compare FILE     afterwards run perf/compare.py FILE <out> and exit with its status
# Writes <out>/<program>.json (Google Benchmark JSON, every repetition), <out>/<program>.txt (the
# console table and the peer ratios), and <out>/run.json (all programs merged, the format of
# perf/baselines/*.json). Repetitions are randomly interleaved (less drift between a benchmark and
# its peer on a loaded machine); CPU time is what compare.py compares.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

build_dir=${BUILD_DIR:-build}
out_dir=""
reps=10
filter=""
min_time=""
programs=""
baseline=""
build=1

usage() { sed -n '2,19p' "${BASH_SOURCE[0]}"; }
need() { [[ $# -ge 2 && -n "$2" ]] || { echo "run.sh: $1 needs a value" >&2; exit 2; }; }
while [[ $# -gt 0 ]]; do
    case "$1" in
        -b|--build) need "$@"; build_dir=$2; shift 2 ;;
        --no-build) build=0; shift ;;
        -o|--out) need "$@"; out_dir=$2; shift 2 ;;
        -r|--repetitions) need "$@"; reps=$2; shift 2 ;;
        -f|--filter) need "$@"; filter=$2; shift 2 ;;
        -m|--min-time) need "$@"; min_time=$2; shift 2 ;;
        -p|--programs) need "$@"; programs=$2; shift 2 ;;
        -c|--compare) need "$@"; baseline=$2; shift 2 ;;
        -h|--help) usage; exit 0 ;;
        *) echo "run.sh: unknown argument $1" >&2; usage >&2; exit 2 ;;
    esac
done
[[ "$reps" =~ ^[0-9]+$ && "$reps" -ge 1 ]] || { echo "run.sh: --repetitions must be a positive integer" >&2; exit 2; }
if [[ -n "$min_time" && ! "$min_time" =~ ^[0-9]*\.?[0-9]+$ ]]; then
    echo "run.sh: --min-time takes seconds as a plain number (Google Benchmark 1.7)" >&2; exit 2
fi

# Debian's interpreter first (the python3 on PATH may be another one); compare.py needs only the
# standard library, so any Python 3 works.
python=/usr/bin/python3
[[ -x "$python" ]] || python=$(command -v python3)

[[ "$build_dir" = /* ]] || build_dir="$root/$build_dir"
if [[ $build == 1 ]]; then
    if [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
        bash "$root/scripts/build.sh" "$build_dir"
    else
        targets=$(cd "$root/perf" && ls perf_*.cpp | sed 's/\.cpp$//' | tr '\n' ' ')
        # shellcheck disable=SC2086
        cmake --build "$build_dir" --parallel "${JOBS:-2}" --target $targets
    fi
fi

if [[ -z "$programs" ]]; then
    list=()
    for exe in "$build_dir"/perf/perf_*; do
        [[ -f "$exe" && -x "$exe" ]] && list+=("$(basename "$exe")")
    done
else
    IFS=, read -r -a list <<<"$programs"
fi
[[ ${#list[@]} -gt 0 ]] || { echo "run.sh: no perf programs in $build_dir/perf (build with RESECTION_BUILD_PERF=ON)" >&2; exit 2; }

[[ -n "$out_dir" ]] || out_dir="$build_dir/perf-results/$(date -u +%Y%m%dT%H%M%SZ)"
mkdir -p "$out_dir"

args=(--benchmark_repetitions="$reps" --benchmark_enable_random_interleaving=true
      --benchmark_out_format=json)
[[ -z "$filter" ]] || args+=(--benchmark_filter="$filter")
[[ -z "$min_time" ]] || args+=(--benchmark_min_time="$min_time")

for name in "${list[@]}"; do
    exe="$build_dir/perf/$name"
    [[ -x "$exe" ]] || { echo "run.sh: $exe not found" >&2; exit 2; }
    echo "== $name $(date -u +%H:%M:%S) ${args[*]}"
    "$exe" "${args[@]}" --benchmark_out="$out_dir/$name.json" | tee "$out_dir/$name.txt"
    # A filter that matches nothing of a program leaves an empty run: drop it.
    if [[ -f "$out_dir/$name.json" ]] &&
        ! "$python" -c 'import json,sys; sys.exit(0 if json.load(open(sys.argv[1])).get("benchmarks") else 1)' \
            "$out_dir/$name.json"; then
        rm -f "$out_dir/$name.json"
    fi
done

"$python" "$root/perf/compare.py" --merge "$out_dir/run.json" "$out_dir"
echo "results in $out_dir (run.json: all programs merged)"
if [[ -n "$baseline" ]]; then
    exec "$python" "$root/perf/compare.py" "$baseline" "$out_dir"
fi
