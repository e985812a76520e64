#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# Installs what is needed, builds, and runs the space resection of Zeng & Wang (1992) on the
# paper's own Aachen example (test/data/zeng_wang_1992_examples.json), then the block orientation
# of Hattori & Seki on the synthetic calibration block of their Fig. 1 (generated in the sample)
# and its self-calibrating bundle adjustment (Table 2's interior orientation recovered).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

bash scripts/bootstrap.sh
# Same configuration as scripts/test.sh (so the two share build/), but only the sample is built.
BUILD_TARGETS="aachen_resection block_orientation bundle_calibration resection_block" \
    bash scripts/build.sh build
./build/samples/aachen_resection test/data/zeng_wang_1992_examples.json
echo
./build/samples/block_orientation 0.5 1
echo
./build/samples/bundle_calibration 0.1 1
# The real DBAT calibration block, when it sits beside the repository (it is not part of it): from
# its image points alone to a calibrated camera, in one line.
dbat="$root/../shared/data/dbat_camcal/camcal_observations.yml"
if [[ -f "$dbat" ]]; then
    echo
    out=$(mktemp -d)
    { ./build/apps/resection_block "$dbat" "$out/camcal.yml" --adjust --calibrate all 2>&1 || true; } |
        grep -E "^resection_block: (bundle|camera|corr)" || true
    echo "(report: $out/camcal_bundle.yml)"
fi
