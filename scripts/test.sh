#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# Installs what is needed, builds everything and runs every test; exits non-zero on any failure.
#   scripts/test.sh              Release build in build/, all tests (unit, packaging, sample, perf smoke),
#                                the pytest suite, and the suite in a fresh venv after `pip install .`
#   scripts/test.sh --sanitize   (or RESECTION_SANITIZE=1) ASan+UBSan RelWithDebInfo build in
#                                build-sanitize/, without perf and samples; pytest with libasan preloaded
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

sanitize=${RESECTION_SANITIZE:-0}
for arg in "$@"; do
    case "$arg" in
        --sanitize) sanitize=1 ;;
        -h|--help) sed -n '2,6p' "${BASH_SOURCE[0]}"; exit 0 ;;
        *) echo "test.sh: unknown argument $arg" >&2; exit 2 ;;
    esac
done
case "${sanitize,,}" in 0 | off | no | false | "") sanitize=0 ;; *) sanitize=1 ;; esac

bash scripts/bootstrap.sh

if [[ $sanitize == 1 ]]; then
    build_dir=build-sanitize
    # GCC's warnings change under the sanitizers (false positives): not errors in this build.
    bash scripts/build.sh "$build_dir" \
        -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRESECTION_SANITIZE=ON \
        -DRESECTION_BUILD_TESTS=ON -DRESECTION_BUILD_PERF=OFF -DRESECTION_BUILD_SAMPLES=OFF \
        -DRESECTION_WARNINGS_AS_ERRORS=OFF
    export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
    export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
else
    build_dir=build
    bash scripts/build.sh "$build_dir"
fi

# 1. C++: GoogleTest suite, installed-package consumer, sample and perf smoke runs.
ctest --test-dir "$build_dir" --output-on-failure --no-tests=error --parallel "${JOBS:-2}"

# 2. Python: the pytest suite of test/python/ with Debian's /usr/bin/python3 (numpy 1.24 +
#    python3-opencv 4.6), against the module built into "$build_dir" (test_resection.py also runs
#    against cv2.resection when the cv2 on the path has it; skipped otherwise) and compared bit for
#    bit with that build's resection_cpp_reference. The sanitizer build runs it too, with libasan and
#    libubsan preloaded into the (uninstrumented) interpreter and leak detection off (CPython keeps
#    its objects at exit). Any pytest failure fails this script; exit code 5 (no tests) too.
#    Release only: a fresh virtual environment, `pip install .` from the repository root (ccache via
#    CMAKE_ARGS, a fresh CMake tree in "$build_dir/pip-build"), and the suite again from outside the
#    source tree against the installed package.
python=${RESECTION_PYTHON:-/usr/bin/python3}
run_pytest() {  # run_pytest <label> <command...>: explains exit code 5, passes any failure on
    local label=$1 rc=0
    shift
    "$@" || rc=$?
    if [[ $rc == 5 ]]; then
        echo "test.sh: pytest ($label) collected no tests" >&2
    elif [[ $rc != 0 ]]; then
        echo "test.sh: pytest ($label) failed (exit $rc)" >&2
    fi
    return $rc
}
py_module="$root/$build_dir/python"
cpp_reference="$root/$build_dir/test/resection_cpp_reference"
if [[ ! -f "$py_module/resection/__init__.py" || ! -x "$cpp_reference" ]]; then
    echo "test.sh: $build_dir has no Python module or resection_cpp_reference (RESECTION_BUILD_PYTHON=OFF?)" >&2
    exit 1
fi
py_env=(RESECTION_CPP_REFERENCE="$cpp_reference" RESECTION_PYTEST_REQUIRE=resection,cpp_reference)
pytest_args=(-m pytest -q -p no:cacheprovider -rfEsxX "$root/test/python")
if [[ $sanitize == 1 ]]; then
    preload="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libubsan.so)"
    run_pytest "sanitizers, $build_dir" env "${py_env[@]}" PYTHONPATH="$py_module" \
        LD_PRELOAD="$preload" ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
        UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 "$python" "${pytest_args[@]}"
else
    run_pytest "$build_dir" env "${py_env[@]}" PYTHONPATH="$py_module" "$python" "${pytest_args[@]}"

    venv="$root/$build_dir/venv"
    rm -rf "$venv" "$root/$build_dir/pip-build"
    "$python" -m venv --system-site-packages "$venv"
    launcher=()
    command -v ccache >/dev/null 2>&1 && launcher=(CMAKE_ARGS="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
    env "${launcher[@]}" "$venv/bin/pip" install --quiet --disable-pip-version-check \
        --config-settings=build-dir="$root/$build_dir/pip-build" "$root"
    outside=$(mktemp -d)
    (cd "$outside" && run_pytest "pip install . in $venv" env -u PYTHONPATH "${py_env[@]}" \
        RESECTION_PYTEST_MODULE_PREFIX="$venv" "$venv/bin/python" "${pytest_args[@]}")
    rm -rf "$outside"
fi
