#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
"""Tests of perf/compare.py on runs synthesised from a stored baseline (perf/baselines/*.json).

Run: python3 perf/test_compare.py (ctest: perf_compare). Standard library only.
"""

import copy
import glob
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
COMPARE = os.path.join(HERE, "compare.py")
PEERS = os.path.join(HERE, "peers.json")


def baseline_path():
    files = sorted(glob.glob(os.path.join(HERE, "baselines", "*.json")))
    if not files:
        raise RuntimeError("no perf/baselines/*.json to synthesise runs from")
    return files[0]


def scaled(doc, program, run_name, factor):
    """A copy of the merged run `doc` with every entry of one benchmark factor times slower."""
    out = copy.deepcopy(doc)
    hit = 0
    for b in out["programs"][program]["benchmarks"]:
        if b.get("run_name") == run_name and b.get("aggregate_name") not in ("cv", "stddev"):
            b["cpu_time"] *= factor
            b["real_time"] *= factor
            hit += 1
    assert hit, (program, run_name)
    return out


def without(doc, program, run_name):
    out = copy.deepcopy(doc)
    bs = out["programs"][program]["benchmarks"]
    out["programs"][program]["benchmarks"] = [b for b in bs if b.get("run_name") != run_name]
    assert len(out["programs"][program]["benchmarks"]) < len(bs)
    return out


class CompareTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.base_file = baseline_path()
        with open(cls.base_file) as f:
            cls.base = json.load(f)
        with open(PEERS) as f:
            pairs = json.load(f)["pairs"]
        names = {(p, b["run_name"]) for p, d in cls.base["programs"].items() for b in d["benchmarks"]}
        # The first pair of peers.json with both benchmarks in the baseline, and one more pair
        # with another `ours` (to check that only the slowed one is named).
        present = [p for p in pairs
                   if (p["program"], p["ours"]) in names and (p["program"], p["peer"]) in names]
        assert len(present) >= 2, "the baseline holds fewer than two peer pairs"
        cls.pair = present[0]
        cls.other = next(p for p in present if p["ours"] != cls.pair["ours"])
        cls.tmp = tempfile.TemporaryDirectory()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def write(self, doc, name):
        path = os.path.join(self.tmp.name, name)
        with open(path, "w") as f:
            json.dump(doc, f)
        return path

    def run_compare(self, *args):
        r = subprocess.run([sys.executable, COMPARE, "--peers", PEERS] + list(args),
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        return r.returncode, r.stdout + r.stderr

    def test_identical_run_passes(self):
        code, out = self.run_compare(self.base_file, self.write(self.base, "same.json"))
        self.assertEqual(code, 0, out)
        self.assertIn("PASS", out)
        self.assertNotIn("REGRESSION", out)
        self.assertNotIn("SLOWER", out)
        code, out = self.run_compare("--gate", "both", self.base_file, self.base_file)
        self.assertEqual(code, 0, out)

    def test_injected_2x_slowdown_is_flagged_and_named(self):
        p = self.pair
        run = self.write(scaled(self.base, p["program"], p["ours"], 2.0), "slow.json")
        code, out = self.run_compare(self.base_file, run)
        self.assertEqual(code, 1, out)
        regressions = [l for l in out.splitlines() if l.startswith("ratio regression")]
        self.assertTrue(regressions, out)
        self.assertTrue(all(p["ours"] in l for l in regressions), out)
        self.assertTrue(any(p["label"] in l for l in regressions), out)
        # Its ratio doubled (+100 %), and its raw time is named too.
        self.assertTrue(any("+100.0%" in l for l in regressions), out)
        self.assertTrue(any(l.startswith("slower than") and p["ours"] in l
                            for l in out.splitlines()), out)
        # The unchanged pair is not a regression.
        self.assertFalse(any(self.other["label"] in l for l in regressions), out)

    def test_slow_peer_is_raw_slower_not_a_ratio_regression(self):
        p = self.pair
        run = self.write(scaled(self.base, p["program"], p["peer"], 2.0), "slowpeer.json")
        code, out = self.run_compare(self.base_file, run)  # default gate: ratio
        self.assertEqual(code, 0, out)
        self.assertTrue(any(l.startswith("slower than") and p["peer"] in l
                            for l in out.splitlines()), out)
        code, out = self.run_compare("--gate", "raw", self.base_file, run)
        self.assertEqual(code, 1, out)

    def test_uniformly_slower_machine_passes_the_ratio_gate(self):
        doc = copy.deepcopy(self.base)
        for d in doc["programs"].values():
            for b in d["benchmarks"]:
                b["cpu_time"] *= 2.0
                b["real_time"] *= 2.0
        run = self.write(doc, "slowmachine.json")
        code, out = self.run_compare(self.base_file, run)
        self.assertEqual(code, 0, out)
        code, out = self.run_compare("--gate", "both", self.base_file, run)
        self.assertEqual(code, 1, out)

    def test_row_missing_from_one_side_is_skipped(self):
        p = self.pair
        run = self.write(without(self.base, p["program"], p["peer"]), "missing.json")
        for args in ((self.base_file, run), (run, self.base_file)):
            code, out = self.run_compare("--gate", "both", *args)
            self.assertEqual(code, 0, out)
            skipped = out[out.index("Skipped"):]
            self.assertIn(p["peer"], skipped)
            self.assertIn(p["label"], skipped)
        # Missing together with a real regression elsewhere: still flagged.
        doc = without(scaled(self.base, self.other["program"], self.other["ours"], 2.0),
                      p["program"], p["peer"])
        code, out = self.run_compare(self.base_file, self.write(doc, "missing_slow.json"))
        self.assertEqual(code, 1, out)
        self.assertIn(self.other["ours"], out)

    def test_directory_of_program_files_and_aggregates_only(self):
        # The layout perf/run.sh writes: one perf_<program>.json per program.
        d = os.path.join(self.tmp.name, "rundir")
        os.makedirs(d, exist_ok=True)
        for program, doc in self.base["programs"].items():
            with open(os.path.join(d, program + ".json"), "w") as f:
                json.dump(doc, f)
        code, out = self.run_compare(self.base_file, d)
        self.assertEqual(code, 0, out)
        # --benchmark_report_aggregates_only output: only the median aggregate is used.
        agg = copy.deepcopy(self.base)
        for doc in agg["programs"].values():
            doc["benchmarks"] = [b for b in doc["benchmarks"] if b.get("run_type") == "aggregate"]
        if any(doc["benchmarks"] for doc in agg["programs"].values()):
            code, out = self.run_compare(self.base_file, self.write(agg, "agg.json"))
            self.assertEqual(code, 0, out)

    def test_bad_input_is_a_clear_error(self):
        bad = self.write({"no": "benchmarks"}, "bad.json")
        code, out = self.run_compare(self.base_file, bad)
        self.assertEqual(code, 2, out)
        self.assertIn("error", out)
        code, out = self.run_compare(self.base_file, os.path.join(self.tmp.name, "absent.json"))
        self.assertEqual(code, 2, out)
        code, out = self.run_compare(self.base_file)
        self.assertEqual(code, 2, out)


if __name__ == "__main__":
    unittest.main(verbosity=2)
