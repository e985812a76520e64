#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# Configure and build the standalone project.
#   scripts/build.sh [BUILD_DIR] [extra cmake -D options...]
# BUILD_DIR defaults to $BUILD_DIR or build/ (relative to the repository root). Uses Ninja and
# ccache when present; JOBS (default 2) parallel jobs; BUILD_TARGETS="a b" builds only those.
# Warnings are errors unless -DRESECTION_WARNINGS_AS_ERRORS=OFF is passed.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

build_dir=${BUILD_DIR:-build}
if [[ $# -gt 0 && "$1" != -* ]]; then
    build_dir=$1
    shift
fi

args=(-S "$root" -B "$build_dir" -DRESECTION_WARNINGS_AS_ERRORS=ON)
if [[ ! -f "$build_dir/CMakeCache.txt" ]] && command -v ninja >/dev/null 2>&1; then
    args+=(-G Ninja)  # the generator of an existing build folder cannot change
fi
if command -v ccache >/dev/null 2>&1; then
    args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
else
    args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=)
fi

# The Python extension is built for Debian's interpreter (numpy 1.24, cv2 4.6), not for whatever
# `python3` comes first on PATH; PYTHON=/path/to/python3 or -DPython_EXECUTABLE=... override it.
if [[ " $* " != *" -DPython_EXECUTABLE="* ]]; then
    python=${PYTHON:-/usr/bin/python3}
    [[ -x "$python" ]] && args+=("-DPython_EXECUTABLE=$python")
fi

cmake "${args[@]}" "$@"

build_args=(--build "$build_dir" --parallel "${JOBS:-2}")
if [[ -n "${BUILD_TARGETS:-}" ]]; then
    read -r -a targets <<<"$BUILD_TARGETS"
    build_args+=(--target "${targets[@]}")
fi
cmake "${build_args[@]}"
