#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# The accuracy suite in one command: builds accuracy_p3p, accuracy_relative and
# accuracy_intersection, runs them on the full sets (P3P: 10^6 General instances per noise level,
# 10^5 per degenerate family, 2x10^4 per danger-cylinder row; relative orientation: 2,000 pairs per
# row; intersection: 2,000 scenes of 20 points per row), draws the plots and refreshes the
# generated blocks of doc/accuracy.md.
#   perf/accuracy/run.sh [accuracy_p3p options...]     e.g. --threads 2, --instances 100000
# RO_ARGS="--pairs 500" and IX_ARGS="--scenes 500" pass options to accuracy_relative and
# accuracy_intersection. BUILD_DIR (default build-acc) is the build folder; OUT (default
# doc/accuracy) the output folder (doc/accuracy.md is refreshed only for the default).
# Takes several minutes on two cores; times are best with the default --threads 1 on a quiet machine.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root"
build_dir=${BUILD_DIR:-build-acc}
out=${OUT:-doc/accuracy}

# Debian's interpreter has numpy and (python3-matplotlib) matplotlib; pyenv's python3 may not.
python=/usr/bin/python3
[[ -x "$python" ]] || python=$(command -v python3)
"$python" -c "import matplotlib" 2>/dev/null || {
    echo "run.sh: matplotlib missing for $python (Debian: apt-get install python3-matplotlib," \
         "or scripts/bootstrap.sh)" >&2
    exit 1
}

BUILD_TARGETS="accuracy_p3p accuracy_relative accuracy_intersection" bash scripts/build.sh "$build_dir"
mkdir -p "$out"
"$build_dir/perf/accuracy/accuracy_p3p" --out "$out" "$@"
read -r -a ro_args <<<"${RO_ARGS:-}"
"$build_dir/perf/accuracy/accuracy_relative" --out "$out" "${ro_args[@]}"
read -r -a ix_args <<<"${IX_ARGS:-}"
"$build_dir/perf/accuracy/accuracy_intersection" --out "$out" "${ix_args[@]}"
if [[ "$(cd "$out" && pwd)" == "$root/doc/accuracy" ]]; then
    "$python" perf/accuracy/plot_accuracy.py "$out" --doc doc/accuracy.md
    echo "run.sh: tables, CSV and PNGs in $out; doc/accuracy.md refreshed"
else
    # doc/accuracy.md shows doc/accuracy/ only: a run elsewhere (OUT=...) leaves the page alone.
    "$python" perf/accuracy/plot_accuracy.py "$out"
    echo "run.sh: tables, CSV and PNGs in $out (doc/accuracy.md not touched: OUT is not doc/accuracy)"
fi
