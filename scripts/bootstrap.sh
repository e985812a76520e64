#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# Installs every Debian package the build, the tests, the benchmarks and the samples need.
# Idempotent and non-interactive: when everything is installed it only checks (dpkg-query) and
# changes nothing; otherwise it runs `apt-get update` once and installs what is missing.
# Runs as root, or through sudo when available.
set -euo pipefail

packages=(
    # toolchain
    cmake g++ ninja-build ccache pkg-config
    # library
    libopencv-dev libeigen3-dev
    # the bundle adjustment (bundle.hpp)
    libceres-dev
    # tests and benchmarks
    libopengv-dev libgtest-dev libgmock-dev libbenchmark-dev libbenchmark-tools
    # real calibration data of the bundle tests: the chessboard views left01..left14.jpg
    opencv-doc
    # Python bindings and their tests (Debian's python3 + numpy 1.24 + OpenCV 4.6 + pybind11 2.10)
    python3-dev pybind11-dev python3-pybind11 python3-opencv python3-numpy python3-pytest
    # `python3 -m venv` (with pip) for the pip install check; pip fetches scikit-build-core, pybind11
    python3-venv
    # formatting (.clang-format)
    clang-format-14
    # plots of the accuracy suite (perf/accuracy/plot_accuracy.py)
    python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
    status=$(dpkg-query -W -f='${db:Status-Abbrev}' "$p" 2>/dev/null || true)
    [[ "$status" == ii* ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
    echo "bootstrap: all ${#packages[@]} packages are installed"
    exit 0
fi

if [[ $(id -u) -eq 0 ]]; then
    as_root=()
elif command -v sudo >/dev/null 2>&1; then
    as_root=(sudo)
else
    echo "bootstrap: missing packages (${missing[*]}), and neither root nor sudo: install them by hand" >&2
    exit 1
fi

echo "bootstrap: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -q
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y -q "${missing[@]}"
