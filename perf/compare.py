#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
"""Compare a perf run with a baseline: raw times and ratios to the peers of the same run.

    compare.py BASELINE RUN [--tol-raw F] [--tol-ratio F] [--gate ratio|raw|both] [--peers FILE]
    compare.py --show RUN                  the medians and peer ratios of one run
    compare.py --merge OUT INPUT...        merge runs (directories or JSON files) into one file

BASELINE and RUN are each a directory of Google Benchmark JSON files (perf/run.sh writes one
perf_<program>.json per program), one such file, or a merged file (--merge; perf/baselines/*.json).
Only the Python standard library is used.

Per benchmark, the statistic is the median over the repetitions of the CPU time per iteration;
the spread shown is the interquartile range over the median. Two comparisons:

  raw    run median / baseline median - 1 > --tol-raw: the benchmark is named SLOWER. Absolute
         times depend on the machine and its load, so by default this does not fail the gate.
  ratio  for every pair of --peers (perf/peers.json: benchmark `ours` against benchmark `peer` of
         the same program, timed in the same run), the change (ours/peer in the run) / (ours/peer
         in the baseline) - 1. Per benchmark of ours, the median of these changes over its peers
         (at least two each) > --tol-ratio: a REGRESSION. A ratio to peers measured in the same
         run cancels most of the machine's speed and load, so this is the default gate; the
         median over several peers keeps the noise of one peer from failing it.

A benchmark or pair absent from either side (filtered out, a peer not built, e.g. without
OpenGV, a benchmark added since the baseline) is listed as skipped, never a failure.
Exit status: 0 no regression, 1 a regression under --gate, 2 bad input or nothing to compare.
"""

import argparse
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_PEERS = os.path.join(HERE, "peers.json")
# Chosen from the run-to-run spread measured on the 2-core development machine under heavy load
# (three runs back to back, 10 repetitions each, see doc/perf.md): the gate statistic of an
# unchanged build moved by -25 % .. +33 % (raw medians up to 43 %), so 40 % is above the noise and
# an injected 2x (+100 %) stays above it even on top of the largest drop seen.
DEFAULT_TOL_RAW = 0.50
DEFAULT_TOL_RATIO = 0.40
MAX_SKIPPED_SHOWN = 20

UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


class InputError(Exception):
    pass


def median(values):
    v = sorted(values)
    n = len(v)
    if n == 0:
        raise ValueError("median of nothing")
    h = n // 2
    return v[h] if n % 2 else 0.5 * (v[h - 1] + v[h])


def quantile(values, q):
    """Linear interpolation between order statistics (numpy's default)."""
    v = sorted(values)
    if len(v) == 1:
        return v[0]
    pos = q * (len(v) - 1)
    lo = int(pos)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (pos - lo) * (v[hi] - v[lo])


def program_of(doc, fallback):
    exe = doc.get("context", {}).get("executable", "")
    name = os.path.basename(exe) if exe else ""
    return name or fallback


def load_google_benchmark(doc, fallback_name):
    """{run_name: [cpu ns per repetition]} of one Google Benchmark JSON document."""
    if not isinstance(doc, dict) or not isinstance(doc.get("benchmarks"), list):
        raise InputError("not a Google Benchmark JSON document (no 'benchmarks' list)")
    times, medians = {}, {}
    for b in doc["benchmarks"]:
        if b.get("error_occurred"):
            continue
        name = b.get("run_name", b.get("name"))
        unit = UNIT_NS.get(b.get("time_unit", "ns"))
        if name is None or unit is None or "cpu_time" not in b:
            raise InputError("benchmark entry without run_name/cpu_time/known time_unit: %r" % b)
        ns = float(b["cpu_time"]) * unit
        if b.get("run_type", "iteration") == "iteration":
            times.setdefault(name, []).append(ns)
        elif b.get("aggregate_name") == "median":  # --benchmark_report_aggregates_only
            medians[name] = ns
    for name, ns in medians.items():
        times.setdefault(name, [ns])
    return program_of(doc, fallback_name), times


def load_run(path):
    """(contexts {program: context}, times {(program, run_name): [ns, ...]}) of a run."""
    docs = []  # (fallback program name, document)
    if os.path.isdir(path):
        files = sorted(f for f in os.listdir(path) if f.startswith("perf_") and f.endswith(".json"))
        if not files:
            raise InputError("%s: no perf_*.json files" % path)
        for f in files:
            docs.append((f[:-5], read_json(os.path.join(path, f))))
    else:
        doc = read_json(path)
        if isinstance(doc, dict) and isinstance(doc.get("programs"), dict):
            docs.extend(sorted(doc["programs"].items()))
        else:
            docs.append((os.path.splitext(os.path.basename(path))[0], doc))
    contexts, times = {}, {}
    for fallback, doc in docs:
        try:
            program, t = load_google_benchmark(doc, fallback)
        except InputError as e:
            raise InputError("%s (%s): %s" % (path, fallback, e))
        contexts[program] = doc.get("context", {})
        for name, ns in t.items():
            times[(program, name)] = ns
    return contexts, times


def read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise InputError("%s: %s" % (path, e))


def load_peers(path):
    doc = read_json(path)
    pairs = doc.get("pairs") if isinstance(doc, dict) else None
    if not isinstance(pairs, list):
        raise InputError("%s: no 'pairs' list" % path)
    out = []
    for p in pairs:
        if not all(isinstance(p.get(k), str) for k in ("program", "ours", "peer", "label")):
            raise InputError("%s: a pair needs program, ours, peer and label strings: %r" % (path, p))
        out.append(p)
    return out


def stats(ns):
    m = median(ns)
    iqr = quantile(ns, 0.75) - quantile(ns, 0.25)
    return m, (iqr / m if m > 0 else 0.0), len(ns)


def fmt_time(ns):
    if ns < 1e4:
        return "%.1f ns" % ns
    if ns < 1e7:
        return "%.2f us" % (ns * 1e-3)
    return "%.2f ms" % (ns * 1e-6)


def fmt_change(c):
    return "%+.1f%%" % (100.0 * c)


def print_table(header, rows, out):
    widths = [max(len(str(r[i])) for r in [header] + rows) for i in range(len(header))]
    line = "  ".join("%-*s" % (w, h) for w, h in zip(widths, header))
    out.write(line.rstrip() + "\n")
    out.write("  ".join("-" * w for w in widths) + "\n")
    for r in rows:
        out.write("  ".join("%-*s" % (w, c) for w, c in zip(widths, r)).rstrip() + "\n")


def describe_context(label, contexts, out):
    for program, c in sorted(contexts.items()):
        load = c.get("load_avg")
        load = "/".join("%.1f" % x for x in load) if isinstance(load, list) else "?"
        out.write("%s %-26s %s  host %s  %s cpus  load %s\n" % (
            label, program, c.get("date", "?"), c.get("host_name", "?"), c.get("num_cpus", "?"),
            load))


def ratio_rows(peers, times):
    """{(program, label): (ratio, ours, peer)} for the pairs present in times."""
    out = {}
    for p in peers:
        a = times.get((p["program"], p["ours"]))
        b = times.get((p["program"], p["peer"]))
        if a and b and median(a) > 0 and median(b) > 0:
            out[(p["program"], p["label"])] = median(a) / median(b)
    return out


def compare(base_path, run_path, peers_path, tol_raw, tol_ratio, gate, out, verbose=False):
    base_ctx, base = load_run(base_path)
    run_ctx, run = load_run(run_path)
    peers = load_peers(peers_path)
    describe_context("baseline", base_ctx, out)
    describe_context("run     ", run_ctx, out)
    out.write("\n")

    raw_slower, ratio_slower, skipped = [], [], []
    by_ours = {}  # (program, ours) -> [(ratio change, pair)]
    # A program absent from one side is one line, not one per benchmark and pair.
    programs_base = {k[0] for k in base}
    programs_run = {k[0] for k in run}
    absent = {}
    for program in sorted(programs_base ^ programs_run):
        absent[program] = "baseline" if program not in programs_base else "run"
        skipped.append("program %s: absent from the %s, all its benchmarks and ratios"
                       % (program, absent[program]))
    rows = []
    for key in sorted(set(base) | set(run)):
        program, name = key
        if program in absent:
            continue
        if key not in base or key not in run:
            skipped.append("%s:%s (absent from the %s)" % (program, name,
                                                           "baseline" if key not in base else "run"))
            continue
        mb, sb, nb = stats(base[key])
        mr, sr, nr = stats(run[key])
        if mb <= 0 or mr <= 0:
            skipped.append("%s:%s (a zero time)" % (program, name))
            continue
        change = mr / mb - 1.0
        status = "ok"
        if change > tol_raw:
            status = "SLOWER"
            raw_slower.append("%s:%s %s" % (program, name, fmt_change(change)))
        elif change < -tol_raw:
            status = "faster"
        rows.append([program, name, fmt_time(mb), "%.1f%%" % (100 * sb), str(nb), fmt_time(mr),
                     "%.1f%%" % (100 * sr), str(nr), fmt_change(change), status])
    out.write("Raw times: median CPU time per iteration over the repetitions (spread = IQR/median); "
              "tolerance %s%s\n" % (fmt_change(tol_raw), "" if gate in ("raw", "both")
                                    else ", advisory (--gate %s)" % gate))
    print_table(["program", "benchmark", "baseline", "spread", "reps", "run", "spread", "reps",
                 "change", "status"], rows, out)

    rb, rr = ratio_rows(peers, base), ratio_rows(peers, run)
    rows = []
    for p in peers:
        key = (p["program"], p["label"])
        if p["program"] in absent or (p["program"] not in programs_base
                                      and p["program"] not in programs_run):
            continue  # said above, or a program neither side ran
        if key not in rb or key not in rr:
            where = " and ".join(w for w, d in (("baseline", rb), ("run", rr)) if key not in d)
            skipped.append("ratio %s: %s / %s (not in the %s)" % (p["label"], p["ours"], p["peer"],
                                                                  where))
            continue
        change = rr[key] / rb[key] - 1.0
        by_ours.setdefault((p["program"], p["ours"]), []).append((change, p))
        status = "high" if change > tol_ratio else "low" if change < -tol_ratio else ""
        rows.append([p["label"], "%.4f" % rb[key], "%.4f" % rr[key], fmt_change(change), status])
    out.write("\nRatios ours / peer in the same run (< 1: ours is faster), run against baseline\n")
    print_table(["pair", "baseline", "run", "change", ""], rows, out)

    # The gate: per benchmark of ours, the median change of its ratios to all its peers. A change
    # of ours moves all its ratios alike; the noise of one peer moves one of them.
    rows = []
    for (program, ours), changes in sorted(by_ours.items()):
        change = median([c for c, _ in changes])
        status = "ok"
        if change > tol_ratio:
            status = "REGRESSION"
            ratio_slower.append("%s:%s %s against %d peer(s): %s" % (
                program, ours, fmt_change(change), len(changes),
                "; ".join("%s %s" % (p["label"], fmt_change(c)) for c, p in changes)))
        elif change < -tol_ratio:
            status = "better"
        rows.append([program, ours, str(len(changes)), fmt_change(change), status])
    out.write("\nGate: per benchmark of ours, the median change of its ratios to its peers; "
              "tolerance %s%s\n" % (fmt_change(tol_ratio), "" if gate in ("ratio", "both")
                                    else ", advisory (--gate %s)" % gate))
    print_table(["program", "benchmark", "peers", "change", "status"], rows, out)

    if skipped:
        out.write("\nSkipped (absent from one side, not a failure):\n")
        shown = skipped if verbose or len(skipped) <= MAX_SKIPPED_SHOWN else skipped[:MAX_SKIPPED_SHOWN]
        for s in shown:
            out.write("  " + s + "\n")
        if len(shown) < len(skipped):
            out.write("  ... and %d more (--verbose lists them all)\n" % (len(skipped) - len(shown)))
    compared = len(set(base) & set(run))
    if compared == 0:
        out.write("\nnothing to compare: no benchmark is in both the baseline and the run\n")
        return 2
    out.write("\n")
    for s in raw_slower:
        out.write("slower than %s (raw%s): %s\n" % (
            fmt_change(tol_raw), "" if gate in ("raw", "both") else ", advisory", s))
    for s in ratio_slower:
        out.write("ratio regression beyond %s%s: %s\n" % (
            fmt_change(tol_ratio), "" if gate in ("ratio", "both") else " (advisory)", s))
    failed = (gate in ("raw", "both") and raw_slower) or (gate in ("ratio", "both") and ratio_slower)
    out.write("%s: %d benchmarks and %d ratios compared, %d raw slower, %d ratio regressions, "
              "%d skipped (gate: %s)\n" % ("FAIL" if failed else "PASS", compared,
                                          sum(len(v) for v in by_ours.values()), len(raw_slower),
                                          len(ratio_slower), len(skipped), gate))
    return 1 if failed else 0


def show(run_path, peers_path, out):
    ctx, run = load_run(run_path)
    describe_context("run", ctx, out)
    rows = []
    for (program, name), ns in sorted(run.items()):
        m, s, n = stats(ns)
        rows.append([program, name, fmt_time(m), "%.1f%%" % (100 * s), str(n)])
    print_table(["program", "benchmark", "median", "spread", "reps"], rows, out)
    out.write("\n")
    rows = []
    for p in load_peers(peers_path):
        a, b = run.get((p["program"], p["ours"])), run.get((p["program"], p["peer"]))
        if a and b and median(a) > 0 and median(b) > 0:
            r = median(a) / median(b)
            rows.append([p["label"], "%.4f" % r, "%.2fx %s" % (1 / r if r < 1 else r,
                                                              "faster" if r < 1 else "slower")])
        else:
            rows.append([p["label"], "n/a", "not in this run"])
    print_table(["pair", "ours/peer", ""], rows, out)
    return 0


def merge(out_path, inputs):
    programs = {}
    for path in inputs:
        docs = []
        if os.path.isdir(path):
            for f in sorted(os.listdir(path)):
                if f.startswith("perf_") and f.endswith(".json"):
                    docs.append((f[:-5], read_json(os.path.join(path, f))))
        else:
            doc = read_json(path)
            if isinstance(doc, dict) and isinstance(doc.get("programs"), dict):
                docs.extend(doc["programs"].items())
            else:
                docs.append((os.path.splitext(os.path.basename(path))[0], doc))
        for fallback, doc in docs:
            program, _ = load_google_benchmark(doc, fallback)  # validates
            programs[program] = doc
    if not programs:
        raise InputError("nothing to merge")
    # One benchmark entry per line: compact, and a re-recorded baseline diffs line by line.
    with open(out_path, "w", encoding="utf-8") as f:
        f.write('{"programs": {\n')
        for i, (program, doc) in enumerate(sorted(programs.items())):
            rest = {k: v for k, v in doc.items() if k not in ("context", "benchmarks")}
            f.write('%s: {"context": %s,\n' % (json.dumps(program),
                                                json.dumps(doc.get("context", {}), sort_keys=True)))
            for k, v in sorted(rest.items()):
                f.write("%s: %s,\n" % (json.dumps(k), json.dumps(v, sort_keys=True)))
            f.write('"benchmarks": [\n')
            f.write(",\n".join(json.dumps(b, sort_keys=True) for b in doc["benchmarks"]))
            f.write("\n]}%s\n" % ("," if i + 1 < len(programs) else ""))
        f.write("}}\n")
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 epilog="See doc/perf.md.",
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("paths", nargs="*", help="BASELINE RUN (or the inputs of --merge / --show)")
    ap.add_argument("--peers", default=DEFAULT_PEERS, help="peer pairs (default: %(default)s)")
    ap.add_argument("--tol-raw", type=float, default=DEFAULT_TOL_RAW,
                    help="relative slowdown of a median that names a benchmark (default %(default)s)")
    ap.add_argument("--tol-ratio", type=float, default=DEFAULT_TOL_RATIO,
                    help="relative growth of a ratio ours/peer that is a regression "
                         "(default %(default)s)")
    ap.add_argument("--gate", choices=("ratio", "raw", "both"), default="ratio",
                    help="what fails: ratio (default; machine-independent), raw (same machine), both")
    ap.add_argument("--show", action="store_true", help="print one run: medians and ratios")
    ap.add_argument("--verbose", action="store_true", help="list every skipped row")
    ap.add_argument("--merge", metavar="OUT", help="merge the inputs into one JSON file OUT")
    args = ap.parse_args(argv)
    try:
        if args.tol_raw <= 0 or args.tol_ratio <= 0:
            raise InputError("tolerances must be positive")
        if args.merge:
            if not args.paths:
                raise InputError("--merge OUT needs at least one input")
            return merge(args.merge, args.paths)
        if args.show:
            if len(args.paths) != 1:
                raise InputError("--show takes one run")
            return show(args.paths[0], args.peers, sys.stdout)
        if len(args.paths) != 2:
            ap.print_usage(sys.stderr)
            raise InputError("expected BASELINE RUN")
        return compare(args.paths[0], args.paths[1], args.peers, args.tol_raw, args.tol_ratio,
                       args.gate, sys.stdout, args.verbose)
    except InputError as e:
        sys.stderr.write("compare.py: error: %s\n" % e)
        return 2


if __name__ == "__main__":
    try:
        sys.exit(main())
    except BrokenPipeError:  # output piped into head & co.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        sys.exit(1)
