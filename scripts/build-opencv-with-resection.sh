#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# Opt-in (not run by scripts/test.sh): builds a minimal OpenCV of the installed version (Debian's
# source package of libopencv-dev, 4.6.0) with this repository's module as an extra module, so that
# OpenCV's own Python generator makes cv2.resection, then runs the Python suite test/python/
# against that cv2. Exits non-zero when the fetch, the build, the smoke check or the tests fail.
#   scripts/build-opencv-with-resection.sh [--clean] [--no-tests] [-- extra pytest args]
#     --clean     remove the build folder first (ccache keeps the objects: a warm rebuild)
#     --no-tests  stop after the build and the smoke check
# Environment:
#   RESECTION_OPENCV_WORK      work folder (default /var/tmp/resection-opencv): download/ (the
#                              cached source package), src/, build/ (fixed path, so ccache hits),
#                              ccache/, logs/
#   RESECTION_OPENCV_SOURCE    use this OpenCV 4.x source tree instead of fetching (e.g. the opencv/
#                              folder of the opencv-python-headless sdist)
#   RESECTION_OPENCV_JOBS      parallel jobs (default 2); the build runs under nice -n 10
#   RESECTION_OPENCV_CPU_DISPATCH  CPU_DISPATCH of OpenCV (default empty: baseline SSE3 only,
#                              fewer objects; e.g. "SSE4_1;SSE4_2;AVX;FP16;AVX2" for OpenCV's default)
#   RESECTION_OPENCV_CCACHE_DIR  ccache folder (default $RESECTION_OPENCV_WORK/ccache, 3 GB)
#   RESECTION_PYTHON           interpreter (default /usr/bin/python3: Debian's, with numpy 1.24)
# Network is used only to fetch the source package (apt-get source; a deb-src entry for the
# configured Debian suites is added under /etc/apt/sources.list.d/ when none exists, which needs
# root). The configure step fails if OpenCV's CMake would download anything (IPP, ADE, ...).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

clean=0
run_tests=1
pytest_extra=()
while [[ $# -gt 0 ]]; do
    case "$1" in
        --clean) clean=1 ;;
        --no-tests) run_tests=0 ;;
        --) shift; pytest_extra=("$@"); break ;;
        -h|--help) sed -n '2,22p' "${BASH_SOURCE[0]}"; exit 0 ;;
        *) echo "build-opencv-with-resection.sh: unknown argument $1" >&2; exit 2 ;;
    esac
    shift
done

work=${RESECTION_OPENCV_WORK:-/var/tmp/resection-opencv}
jobs=${RESECTION_OPENCV_JOBS:-2}
py=${RESECTION_PYTHON:-/usr/bin/python3}
build=$work/build
logs=$work/logs
mkdir -p "$work" "$logs"
export CCACHE_DIR=${RESECTION_OPENCV_CCACHE_DIR:-$work/ccache}

say() { printf '[build-opencv-with-resection] %s\n' "$*"; }
die() { printf '[build-opencv-with-resection] ERROR: %s\n' "$*" >&2; exit 1; }
now() { date +%s; }
t_script=$(now)

# ---- 0. tools ---------------------------------------------------------------------------------
need_pkgs=()
command -v cmake >/dev/null || need_pkgs+=(cmake)
command -v ninja >/dev/null || need_pkgs+=(ninja-build)
command -v ccache >/dev/null || need_pkgs+=(ccache)
command -v g++ >/dev/null || need_pkgs+=(g++)
command -v dpkg-source >/dev/null || need_pkgs+=(dpkg-dev)
[[ -f /usr/include/python3.11/Python.h ]] || need_pkgs+=(python3-dev)
[[ -f /usr/include/zlib.h ]] || need_pkgs+=(zlib1g-dev)
[[ -d /usr/include/eigen3 ]] || need_pkgs+=(libeigen3-dev)
"$py" -c 'import numpy' 2>/dev/null || need_pkgs+=(python3-numpy)
"$py" -c 'import pytest' 2>/dev/null || need_pkgs+=(python3-pytest)
if [[ ${#need_pkgs[@]} -gt 0 ]]; then
    [[ $(id -u) == 0 ]] || die "missing Debian packages: ${need_pkgs[*]} (install them as root)"
    say "installing ${need_pkgs[*]}"
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${need_pkgs[@]}"
fi
py_inc=$("$py" -c 'import sysconfig; print(sysconfig.get_paths()["include"])')
py_lib=$("$py" -c 'import sysconfig, os; print(os.path.join(sysconfig.get_config_var("LIBDIR"), sysconfig.get_config_var("LDLIBRARY")))')
np_inc=$("$py" -c 'import numpy; print(numpy.get_include())')

# ---- 1. source: Debian's source package of the installed libopencv-dev ------------------------
t0=$(now)
if [[ -n "${RESECTION_OPENCV_SOURCE:-}" ]]; then
    src=$RESECTION_OPENCV_SOURCE
    [[ -f "$src/CMakeLists.txt" && -d "$src/modules/python/src2" ]] ||
        die "RESECTION_OPENCV_SOURCE=$src is not an OpenCV source tree"
    say "using the OpenCV source tree $src"
else
    read -r src_pkg src_ver < <(dpkg-query -W -f='${source:Package} ${source:Version}\n' libopencv-dev 2>/dev/null) ||
        die "libopencv-dev is not installed (run scripts/bootstrap.sh)"
    src=$work/src
    stamp=$src/.resection-source
    if [[ -f "$stamp" && "$(cat "$stamp")" == "$src_pkg $src_ver" ]]; then
        say "source $src_pkg $src_ver: already unpacked in $src"
    else
        dl=$work/download
        mkdir -p "$dl"
        dsc=$dl/${src_pkg}_${src_ver#*:}.dsc
        if [[ ! -f "$dsc" ]]; then
            if ! apt-cache showsrc "$src_pkg" 2>/dev/null | grep -qx "Version: $src_ver"; then
                [[ $(id -u) == 0 ]] || die "no deb-src entry for $src_pkg $src_ver; add one (as root) or set RESECTION_OPENCV_SOURCE"
                list=/etc/apt/sources.list.d/resection-deb-src.sources
                if [[ ! -f $list ]]; then
                    say "adding $list (deb-src of the configured Debian suites)"
                    # Same URIs/suites as the binary entries of this machine, as deb-src.
                    "$py" - "$list" <<'PY'
import glob, sys
out = []
for path in sorted(glob.glob("/etc/apt/sources.list.d/*.sources")):
    stanza = []
    for line in open(path, encoding="utf-8").read().splitlines() + [""]:
        if line.strip() == "":
            fields = dict(l.split(":", 1) for l in stanza if ":" in l and not l.startswith("#"))
            if fields.get("Types", "").split() == ["deb"]:
                fields["Types"] = " deb-src"
                out.append("\n".join(f"{k}:{v}" for k, v in fields.items()))
            stanza = []
        else:
            stanza.append(line)
if not out:
    sys.exit("no deb822 'Types: deb' entry found in /etc/apt/sources.list.d")
with open(sys.argv[1], "w", encoding="utf-8") as f:
    f.write("# Added by resection scripts/build-opencv-with-resection.sh (apt-get source opencv)\n")
    f.write("\n\n".join(out) + "\n")
PY
                fi
                apt-get update -o Dir::Etc::sourcelist="$list" -o Dir::Etc::sourceparts=- \
                    -o APT::Get::List-Cleanup=0 >"$logs/apt-update.log" 2>&1 ||
                    die "apt-get update failed (see $logs/apt-update.log)"
            fi
            say "fetching the source package $src_pkg=$src_ver into $dl"
            (cd "$dl" && apt-get source --download-only "$src_pkg=$src_ver") >"$logs/fetch.log" 2>&1 ||
                die "apt-get source failed (see $logs/fetch.log)"
        else
            say "source package cached in $dl"
        fi
        rm -rf "$src" "$src.tmp"
        say "unpacking (dpkg-source -x: checksums checked, Debian patches applied)"
        dpkg-source -x "$dsc" "$src.tmp" >"$logs/unpack.log" 2>&1 || die "dpkg-source failed (see $logs/unpack.log)"
        mv "$src.tmp" "$src"
        echo "$src_pkg $src_ver" >"$stamp"
    fi
fi
t_fetch=$(($(now) - t0))

# ---- 2. configure: core imgproc calib3d features2d flann python3 + resection, nothing downloaded
t0=$(now)
if [[ $clean == 1 ]]; then
    say "removing $build (ccache in $CCACHE_DIR is kept)"
    rm -rf "$build"
fi
ccache -M 3G >/dev/null
ccache -z >/dev/null
cfg=(
    -G Ninja -S "$src" -B "$build"
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$work/install"
    -DOPENCV_EXTRA_MODULES_PATH="$root/modules"
    -DBUILD_LIST=core,imgproc,calib3d,features2d,flann,python3,resection
    -DOPENCV_DOWNLOAD_PATH="$work/opencv-download-cache"
    -DENABLE_CCACHE=ON -DCPU_DISPATCH="${RESECTION_OPENCV_CPU_DISPATCH:-}"
    # Everything that downloads (IPP, ADE) or needs the 3rdparty/ folder that Debian's source lacks.
    -DWITH_IPP=OFF -DWITH_ADE=OFF -DWITH_ITT=OFF -DWITH_OPENCL=OFF -DWITH_CAROTENE=OFF
    -DWITH_PROTOBUF=OFF -DWITH_QUIRC=OFF -DWITH_OPENVX=OFF -DBUILD_ZLIB=OFF
    # Nothing of video, GUI, image I/O or extra math libraries.
    -DWITH_LAPACK=OFF -DWITH_EIGEN=ON -DWITH_TBB=OFF
    -DWITH_GTK=OFF -DWITH_QT=OFF -DWITH_VTK=OFF -DWITH_FFMPEG=OFF -DWITH_GSTREAMER=OFF
    -DWITH_V4L=OFF -DWITH_1394=OFF -DWITH_VA=OFF -DWITH_VA_INTEL=OFF -DWITH_GDAL=OFF -DWITH_GDCM=OFF
    -DWITH_OPENEXR=OFF -DWITH_JPEG=OFF -DWITH_PNG=OFF -DWITH_TIFF=OFF -DWITH_WEBP=OFF
    -DWITH_OPENJPEG=OFF -DWITH_JASPER=OFF -DWITH_IMGCODEC_HDR=OFF -DWITH_IMGCODEC_SUNRASTER=OFF
    -DWITH_IMGCODEC_PXM=OFF -DWITH_IMGCODEC_PFM=OFF
    -DBUILD_TESTS=OFF -DBUILD_PERF_TESTS=OFF -DBUILD_EXAMPLES=OFF -DBUILD_DOCS=OFF -DBUILD_JAVA=OFF
    -DBUILD_opencv_apps=OFF -DOPENCV_GENERATE_PKGCONFIG=OFF
    -DBUILD_opencv_python2=OFF -DBUILD_opencv_python3=ON
    -DPYTHON_DEFAULT_EXECUTABLE="$py" -DPYTHON3_EXECUTABLE="$py"
    -DPYTHON3_INCLUDE_DIR="$py_inc" -DPYTHON3_LIBRARY="$py_lib" -DPYTHON3_NUMPY_INCLUDE_DIRS="$np_inc"
)
say "configuring $build (log: $logs/configure.log)"
cmake "${cfg[@]}" >"$logs/configure.log" 2>&1 || { tail -30 "$logs/configure.log" >&2; die "configure failed"; }
built=$(grep -m1 'To be built:' "$logs/configure.log" || true)
say "${built#--}"
for m in core imgproc calib3d features2d flann python3 resection; do
    grep -qw "$m" <<<"$built" || die "module $m is not going to be built (see $logs/configure.log)"
done
# OpenCV logs every download attempt (do_copy / do_unpack / download) in CMakeDownloadLog.txt.
if grep -v '^#use_cache' "$build/CMakeDownloadLog.txt" | grep -q .; then
    cat "$build/CMakeDownloadLog.txt" >&2
    die "OpenCV's CMake wanted to download something (above); switch that component off"
fi
t_configure=$(($(now) - t0))

# ---- 3. build ---------------------------------------------------------------------------------
t0=$(now)
say "building with -j$jobs under nice -n 10 (log: $logs/build.log)"
if ! nice -n 10 cmake --build "$build" --parallel "$jobs" >"$logs/build.log" 2>&1; then
    grep -m20 -E 'error|FAILED' "$logs/build.log" >&2 || tail -30 "$logs/build.log" >&2
    die "build failed (see $logs/build.log)"
fi
t_build=$(($(now) - t0))
ccache_stats=$(ccache --print-stats 2>/dev/null | awk -F'\t' '$1=="direct_cache_hit"||$1=="preprocessed_cache_hit"{h+=$2} $1=="cache_miss"{m=$2} END{printf "%d hits, %d misses", h, m}')
say "build: ${t_build} s (ccache: $ccache_stats)"

cv2_so=$(find "$build/lib/python3" -maxdepth 1 -name 'cv2*.so' | head -1)
[[ -n "$cv2_so" ]] || die "no cv2*.so under $build/lib/python3"
export PYTHONPATH="$build/lib/python3${PYTHONPATH:+:$PYTHONPATH}"
export LD_LIBRARY_PATH="$build/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"

# ---- 4. smoke check: the built cv2 (not Debian's) with cv2.resection, a P3P with known truth ----
say "smoke check of cv2.resection"
if ! (cd "$work" && "$py" - "$build") <<'PY'
import os, sys
import numpy as np
import cv2

build = os.path.realpath(sys.argv[1])
assert os.path.realpath(cv2.__file__).startswith(build), f"wrong cv2: {cv2.__file__}"
assert cv2.__version__.startswith("4.6"), cv2.__version__
r = cv2.resection
rng = np.random.default_rng(7)
K = np.array([[800.0, 0, 320], [0, 800, 240], [0, 0, 1]])
rvec = rng.normal(size=(3, 1)) * 0.5
tvec = np.array([[0.1], [-0.2], [6.0]])
obj = rng.uniform(-1, 1, size=(3, 3))
img, _ = cv2.projectPoints(obj, rvec, tvec, K, None)
n, rvecs, tvecs = r.solveP3P(obj, img, K, None)
assert n == len(rvecs) == len(tvecs) >= 1, (n, rvecs)
err = min(np.linalg.norm(a - rvec) + np.linalg.norm(b - tvec) for a, b in zip(rvecs, tvecs))
assert err < 1e-6, err
try:
    r.solveP3P(obj[:2], img[:2], K, None)
    raise SystemExit("no exception for two points")
except cv2.error as e:
    assert "resection" in (e.file or "") or "solveP3P" in (e.func or ""), (e.func, e.file)
assert r.RansacParams().threshold > 0 and cv2.resection_RansacParams is r.RansacParams
print(f"smoke: cv2 {cv2.__version__} from {cv2.__file__}; solveP3P {n} solutions, "
      f"true pose to {err:.1e}; cv2.error on bad input")
PY
then
    die "smoke check failed"
fi

# ---- 5. the Python suite against cv2.resection --------------------------------------------------
t_tests=0
if [[ $run_tests == 1 ]]; then
    t0=$(now)
    if compgen -G "$root/test/python/test_*.py" >/dev/null; then
        say "pytest test/python against cv2.resection (PYTHONPATH=$build/lib/python3)"
        junit=$logs/pytest-cv2.xml
        set +e
        (cd "$root" && RESECTION_PYTEST_REQUIRE=cv2.resection "$py" -m pytest -p no:cacheprovider -q -rs \
            --junitxml="$junit" test/python "${pytest_extra[@]}")
        rc=$?
        set -e
        [[ $rc == 0 ]] || die "pytest failed (exit $rc; 5 = no tests collected)"
        "$py" - "$junit" <<'PY'
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
s = root if root.tag == "testsuite" else root.find("testsuite")
tests, fail, err, skip = (int(s.get(k, 0)) for k in ("tests", "failures", "errors", "skipped"))
passed = tests - fail - err - skip
print(f"[build-opencv-with-resection] pytest: {passed} passed, {skip} skipped, {fail + err} failed")
cv2_cases = [c for c in s.iter("testcase") if "cv2" in c.get("name", "") and c.find("skipped") is None]
if passed == 0 or not cv2_cases:
    sys.exit("no test ran against cv2.resection")
PY
    else
        say "test/python/test_*.py not found: only the smoke check ran"
    fi
    t_tests=$(($(now) - t0))
fi

say "done in $(($(now) - t_script)) s: fetch ${t_fetch} s, configure ${t_configure} s, build ${t_build} s, tests ${t_tests} s"
say "use it: PYTHONPATH=$build/lib/python3 LD_LIBRARY_PATH=$build/lib $py -c 'import cv2; print(cv2.resection)'"
