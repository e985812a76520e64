# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
"""Overhead of the Python binding: resection.solveP3P from Python against the C++ call and against
cv2.solveP3P from Python, on the same instances, in the same run (a benchmark, not a test).

    /usr/bin/python3 perf/bench_python.py [--build build] [--rounds 7] [--min-time 0.3]

The instances are those perf_p3p times (test/common/p3p_instances.hpp, Family::General, seed
20240611, 1000 instances), written by <build>/test/resection_cpp_reference --p3p-instances, so the
three timings speak of the same problems. The C++ side is perf_p3p's BM_Entry_ResectionSolveP3P
(cv::resection::solveP3P with std::vector inputs) and BM_OpenCV_SolveP3P_P3P/_AP3P, run between
the Python rounds. All times are CPU time per call (Google Benchmark's cpu_time; Python's
process_time over a pass through all instances), medians over the rounds; the machine is shared,
so only the ratios within one run mean something. Prints a table and the ratios; --json FILE
writes them. When the cv2 on the path has cv2.resection (PYTHONPATH/LD_LIBRARY_PATH of
scripts/build-opencv-with-resection.sh), cv2.resection.solveP3P is timed too.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SEED, COUNT = 20240611, 1000  # perf_p3p.cpp: kSeed, kInstances


def load_instances(reference, cv2, np):
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "p3p.yml"
        subprocess.run([str(reference), "--p3p-instances", str(COUNT), str(SEED), str(path)],
                       check=True)
        fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)
        node = fs.getNode("instances")
        out = []
        for i in range(node.size()):
            n = node.at(i)
            out.append((np.ascontiguousarray(n.getNode("objectPoints").mat()),
                        np.ascontiguousarray(n.getNode("imagePoints").mat()),
                        np.ascontiguousarray(n.getNode("cameraMatrix").mat())))
        fs.release()
    return out


def time_pass(fn, instances):
    """CPU and wall ns per call over one pass; the solutions returned in total."""
    total = 0
    c0, w0 = time.process_time_ns(), time.perf_counter_ns()
    for X, x, K in instances:
        total += fn(X, x, K)[0]
    c1, w1 = time.process_time_ns(), time.perf_counter_ns()
    return (c1 - c0) / len(instances), (w1 - w0) / len(instances), total


def run_cpp(perf_p3p, min_time):
    proc = subprocess.run([str(perf_p3p),
                           "--benchmark_filter=BM_Entry_ResectionSolveP3P|BM_OpenCV_SolveP3P_(P3P|AP3P)",
                           "--benchmark_format=json", f"--benchmark_min_time={min_time}"],
                          capture_output=True, text=True, check=True)
    # perf_p3p prints its ratio lines after the JSON document on stdout: take the JSON object only
    text = proc.stdout
    doc, _ = json.JSONDecoder().raw_decode(text[text.index("{"):])
    return {b["name"]: b for b in doc["benchmarks"] if b.get("run_type", "iteration") == "iteration"}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=str(REPO / "build"), help="build directory (default build/)")
    ap.add_argument("--rounds", type=int, default=7, help="Python passes per solver (median)")
    ap.add_argument("--min-time", type=float, default=0.3, help="--benchmark_min_time of perf_p3p")
    ap.add_argument("--json", help="write the results here")
    args = ap.parse_args(argv)

    build = Path(args.build).resolve()
    sys.path.insert(0, str(build / "python"))
    import numpy as np
    import cv2
    import resection

    reference = build / "test" / "resection_cpp_reference"
    perf_p3p = build / "perf" / "perf_p3p"
    for p in (reference, perf_p3p):
        if not p.is_file():
            sys.exit(f"bench_python.py: {p} not built (scripts/build.sh {build})")
    instances = load_instances(reference, cv2, np)

    solvers = {
        "py resection.solveP3P": lambda X, x, K: resection.solveP3P(X, x, K, None),
        "py cv2.solveP3P P3P": lambda X, x, K: cv2.solveP3P(X, x, K, None, flags=cv2.SOLVEPNP_P3P),
        "py cv2.solveP3P AP3P": lambda X, x, K: cv2.solveP3P(X, x, K, None, flags=cv2.SOLVEPNP_AP3P),
    }
    if hasattr(cv2, "resection"):  # an OpenCV built with this module (build-opencv-with-resection.sh)
        solvers["py cv2.resection.solveP3P"] = lambda X, x, K: cv2.resection.solveP3P(X, x, K, None)
    for fn in solvers.values():  # warm up
        time_pass(fn, instances[:100])
    cpu = {k: [] for k in solvers}
    wall = {k: [] for k in solvers}
    solutions = {}
    cpp_runs = []
    for r in range(args.rounds):
        for name, fn in solvers.items():  # interleaved, so load changes hit all alike
            c, w, total = time_pass(fn, instances)
            cpu[name].append(c)
            wall[name].append(w)
            solutions[name] = total / len(instances)
        if r in (0, args.rounds // 2, args.rounds - 1):
            cpp_runs.append(run_cpp(perf_p3p, args.min_time))

    def cpp_median(name, key="cpu_time"):
        return statistics.median(run[name][key] for run in cpp_runs)

    t = {k: statistics.median(v) for k, v in cpu.items()}
    t["C++ cv::resection::solveP3P"] = cpp_median("BM_Entry_ResectionSolveP3P")
    t["C++ cv::solveP3P P3P"] = cpp_median("BM_OpenCV_SolveP3P_P3P")
    t["C++ cv::solveP3P AP3P"] = cpp_median("BM_OpenCV_SolveP3P_AP3P")
    sol_cpp = cpp_runs[-1]["BM_Entry_ResectionSolveP3P"].get("solutions")

    print(f"resection {getattr(resection, '__version__', '?')} from {resection.__file__}")
    print(f"cv2 {cv2.__version__}, numpy {np.__version__}; {COUNT} instances (seed {SEED}); "
          f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs")
    print(f"{'call':32s} {'CPU ns/call':>12s} {'spread':>8s} {'wall ns/call':>13s} {'solutions':>10s}")
    for name in solvers:
        spread = (max(cpu[name]) - min(cpu[name])) / t[name]
        print(f"{name:32s} {t[name]:12.0f} {spread:8.1%} {statistics.median(wall[name]):13.0f} "
              f"{solutions[name]:10.4f}")
    for name in ("C++ cv::resection::solveP3P", "C++ cv::solveP3P P3P", "C++ cv::solveP3P AP3P"):
        print(f"{name:32s} {t[name]:12.0f} {'':8s} {'':13s} {'':10s}")
    print(f"(mean solutions per instance: Python {solutions['py resection.solveP3P']:.4f}, "
          f"perf_p3p {sol_cpp:.4f} over its own iteration count)")
    ratios = {
        "py resection / C++ resection (binding overhead)":
            t["py resection.solveP3P"] / t["C++ cv::resection::solveP3P"],
        "py resection / py cv2 P3P": t["py resection.solveP3P"] / t["py cv2.solveP3P P3P"],
        "py resection / py cv2 AP3P": t["py resection.solveP3P"] / t["py cv2.solveP3P AP3P"],
        "py cv2 P3P / C++ cv::solveP3P P3P (cv2's own overhead)":
            t["py cv2.solveP3P P3P"] / t["C++ cv::solveP3P P3P"],
        "C++ resection / C++ cv::solveP3P P3P": t["C++ cv::resection::solveP3P"] / t["C++ cv::solveP3P P3P"],
        "py overhead per call, ns (py - C++ resection)":
            t["py resection.solveP3P"] - t["C++ cv::resection::solveP3P"],
    }
    if "py cv2.resection.solveP3P" in t:
        ratios["py resection / py cv2.resection (pybind11 vs OpenCV's generator)"] = \
            t["py resection.solveP3P"] / t["py cv2.resection.solveP3P"]
    print("ratios (CPU time, same run):")
    for k, v in ratios.items():
        print(f"  {k:56s} {v:10.3f}")
    if args.json:
        Path(args.json).write_text(json.dumps({"ns_per_call": t, "ratios": ratios,
                                               "rounds": args.rounds}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
