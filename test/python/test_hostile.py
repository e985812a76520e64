# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
"""Hostile inputs through numpy never crash the module (issue 11).

For every function of the standalone module `resection` (enumerated from the module itself, each
overload from its signature lines) and every struct class, hostile_inputs.py generates the cases:
each argument of a valid call replaced by every numpy dtype, 0-d / wrong-length / empty / 3-d / 4-d
arrays, non-contiguous, negative-stride, read-only and unaligned views, zero-stride views of 2^31
rows (no memory), NaN/Inf, lists and tuples of numbers and of wrong things, scalars, ints beyond a C
int, wrong struct types and hostile struct fields, pre-allocated outputs of wrong dtype, shape or
layout; big valid inputs (10^5..10^7 points). Each case must end in one of:

- a normal return whose numbers are all finite;
- resection.error, TypeError or ValueError;
- OverflowError only for an integer beyond a C long given for an int (the case is flagged
  "overflow"): cv2 raises OverflowError there (numpy's int conversion) and so does `resection`.

Everything else fails: a crash (signal, abort), a hang (no progress within the timeout), a
sanitizer report on stderr, SystemError, MemoryError, any other exception, NaN/Inf in a result,
more than SLOW_CASE_SECONDS for a case other than the big inputs (an outcome reached by exhausting
the memory limit), or, for a value-preserving layout of an input or a pre-allocated output, a
result other than the valid call's.

The cases run in child processes (hostile_inputs.py), batched per function and argument, two at a
time; when a child dies or hangs, its case is re-run alone, and if it passes alone every earlier
case of the batch is re-run alone, to name the culprit. Children inherit the environment
(LD_PRELOAD, ASAN_OPTIONS, UBSAN_OPTIONS of the sanitizer run of scripts/test.sh).

Findings in the C++ library (modules/resection/src) are not fixed here: they are listed in
LIBRARY_FINDINGS (xfail, strict: the test flips to XPASS -> failure when the library is fixed).

Environment: RESECTION_HOSTILE_JOBS (parallel children, default 2), RESECTION_HOSTILE_TIMEOUT
(seconds without progress before a child counts as hung; default 60, x4 under a sanitizer).
"""

import json
import os
import select
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

import hostile_inputs
import support

HERE = Path(__file__).resolve().parent
MODULE = "resection"  # cv2.resection has its own converters (OpenCV's), not tested here

# case id -> reason: findings in modules/resection/src, not in the bindings (see the report of
# issue 11). strict: a fixed finding turns into a failing XPASS, so the entry is removed then.
# (readPope's denormal Pope parameters, the two entries found here, are fixed: 1 / max|q| overflowed.)
LIBRARY_FINDINGS = {}

SLOW_CASE_SECONDS = 10  # for any case but the big inputs (x4 under a sanitizer)

SANITIZER_MARKERS = ("ERROR: AddressSanitizer", "ERROR: LeakSanitizer", "runtime error:",
                     "WARNING: ThreadSanitizer", "ERROR: UndefinedBehaviorSanitizer")


def _load_cases():
    mod, why = support.import_module(MODULE)
    if mod is None:
        return None, why
    return hostile_inputs.build_cases(mod), None


CASES, _WHY = _load_cases()
CASE_BY_ID = {c.id: (i, c) for i, c in enumerate(CASES or [])}


_sanitized = hostile_inputs.sanitized


def _timeout():
    t = float(os.environ.get("RESECTION_HOSTILE_TIMEOUT", "60"))
    return t * 4 if _sanitized() else t


def _batches(cases, size=400):
    """The slow cases three at a time, then the others in runs of `size` consecutive cases."""
    slow = [i for i, c in enumerate(cases) if "slow" in c.flags]
    rest = [i for i, c in enumerate(cases) if "slow" not in c.flags]
    return ([slow[k:k + 3] for k in range(0, len(slow), 3)]
            + [rest[k:k + size] for k in range(0, len(rest), size)])


def _run_child(indices):
    """Runs the cases in one child: {index: result}, and the index it died in (or None)."""
    results = {}
    with tempfile.TemporaryFile() as err:
        proc = subprocess.Popen(
            [sys.executable, str(HERE / "hostile_inputs.py"), MODULE, ",".join(map(str, indices))],
            stdout=subprocess.PIPE, stderr=err, env=dict(os.environ))
        started, done, hung, buf = None, False, False, b""
        last = time.monotonic()
        fd = proc.stdout.fileno()
        while True:
            ready, _, _ = select.select([fd], [], [], 1.0)
            if ready:
                chunk = os.read(fd, 65536)
                if not chunk:
                    break
                buf += chunk
                while b"\n" in buf:
                    line, buf = buf.split(b"\n", 1)
                    msg = json.loads(line)
                    last = time.monotonic()
                    if "fatal" in msg:
                        proc.kill()
                        raise AssertionError(msg["fatal"])
                    if msg.get("done"):
                        done = True
                    elif msg["status"] == "start":
                        started = msg["i"]
                    else:
                        results[msg["i"]] = msg
                        started = None
            elif time.monotonic() - last > _timeout():
                hung = True
                proc.kill()
                break
        proc.wait()
        err.seek(0)
        stderr = err.read().decode("utf-8", "replace")
    # sanitizer reports (UBSan without halt_on_error continues): attribute them to their case
    segments = stderr.split("\n@@hostile-case ")
    for seg in segments[1:]:
        head, _, body = seg.partition("\n")
        if any(m in body for m in SANITIZER_MARKERS):
            i = int(head)
            results[i] = {"status": "sanitizer", "stderr": body[-4000:]}
    dead = None
    if not done:  # (a non-zero exit after "done", e.g. a leak report at exit, is no case's)
        dead = started if started is not None else -1
        tail = segments[-1] if len(segments) > 1 else stderr
        info = {"status": "hung" if hung else "crashed", "returncode": proc.returncode,
                "stderr": tail[-4000:]}
        if dead is not None and dead >= 0:
            results[dead] = info
    return results, dead


def _run_batch(indices):
    """All cases of a batch; a child that dies is replaced, the culprit named by re-running."""
    results, todo = {}, list(indices)
    while todo:
        got, dead = _run_child(todo)
        results.update(got)
        if dead is None:
            break
        if dead < 0:  # died outside a case (start-up): every remaining case fails with it
            for i in todo:
                results.setdefault(i, {"status": "crashed", "returncode": None,
                                       "stderr": "child died outside a case"})
            break
        alone, _ = _run_child([dead])
        if alone.get(dead, {}).get("status") in ("crashed", "hung", "sanitizer"):
            results[dead] = alone[dead]
        else:  # it passes alone: an earlier case of the batch left the process damaged
            culprit = None
            for j in indices[: indices.index(dead)]:
                r, _ = _run_child([j])
                if r.get(j, {}).get("status") in ("crashed", "hung", "sanitizer"):
                    results[j], culprit = r[j], j
                    break
            results[dead] = dict(results[dead], alone=alone.get(dead),
                                 note=f"died after the earlier cases; alone it passes; culprit: "
                                      f"{CASES[culprit].id if culprit is not None else 'not found'}")
        todo = todo[todo.index(dead) + 1:]
    return results


_RESULTS = {}


def _results():
    if not _RESULTS:
        jobs = max(1, int(os.environ.get("RESECTION_HOSTILE_JOBS", "2")))
        batches = _batches(CASES)  # the slow ones first, so that the children finish together
        t0 = time.monotonic()
        with ThreadPoolExecutor(max_workers=jobs) as pool:
            for r in pool.map(_run_batch, batches):
                _RESULTS.update(r)
        _RESULTS["__elapsed__"] = time.monotonic() - t0
    return _RESULTS


def _params():
    if CASES is None:
        return [pytest.param(None, id="module-not-importable")]
    out = []
    for c in CASES:
        marks = ()
        if c.id in LIBRARY_FINDINGS:
            marks = (pytest.mark.xfail(reason=LIBRARY_FINDINGS[c.id], strict=True),)
        out.append(pytest.param(c.id, id=c.id, marks=marks))
    return out


def _describe(r):
    if r["status"] in ("crashed", "hung", "sanitizer"):
        extra = f" ({r['note']})" if r.get("note") else ""
        return f"{r['status']} (exit {r.get('returncode')}){extra}:\n{r.get('stderr', '')}"
    if r["status"] == "raised":
        return f"raised {r['module']}.{r['type']}: {r['msg']}"
    return f"returned {r['repr']} (finite: {r['finite']})"


@pytest.mark.parametrize("cid", _params())
def test_hostile(cid):
    if cid is None:
        if MODULE in {s.strip() for s in os.environ.get("RESECTION_PYTEST_REQUIRE", "").split(",")}:
            pytest.fail(f"required module missing: {_WHY}")
        pytest.skip(_WHY)
    i, case = CASE_BY_ID[cid]
    r = _results().get(i)
    assert r is not None, "the case did not run"
    ok = (r["status"] == "returned" and r["finite"]) or (
        r["status"] == "raised" and (r["accepted"] or (r["overflow"] and "overflow" in case.flags)
                                     or ("own-exception" in case.flags and "hostile" in r["msg"]
                                         and r["type"] in ("RuntimeError", "ZeroDivisionError"))))
    if cid.endswith("/valid") and cid.split("/")[0] != "cpp_build_info":
        ok = ok and r["status"] == "returned"  # the spoiled calls start from a working one
    assert ok, _describe(r)
    # an accepted outcome reached only by exhausting something (a copy of a huge view, a vector of
    # a billion Mat headers, until the memory limit) is slow: the small cases take milliseconds
    limit = SLOW_CASE_SECONDS * (4 if _sanitized() else 1)
    assert "slow" in case.flags or r.get("seconds", 0) < limit, \
        f"took {r['seconds']:.1f} s (limit {limit:.0f} s): {_describe(r)}"
    if "same-as-valid" in case.flags and r["status"] == "returned":
        # a value-preserving layout of an input, or a pre-allocated output: the valid results
        assert r["differs"] is None, f"differs from the valid call: {r['differs']}"


def test_every_function_and_struct_has_cases():
    """Every public function (each overload and argument) and every struct field has cases."""
    if CASES is None:
        pytest.skip(_WHY)
    mod, _ = support.import_module(MODULE)
    functions, structs, _ = support.parse_headers()
    ids = set(CASE_BY_ID)
    missing = []
    for f in hostile_inputs.module_functions(mod):
        sigs = hostile_inputs.signatures(getattr(mod, f), f)
        for k, (req, opt, _) in enumerate(sigs):
            prefix = f if len(sigs) == 1 else f"{f}#{k + 1}"
            if f"{prefix}/valid" not in ids:
                missing.append(f"{prefix}/valid")
            for a in req + opt:
                if not any(i.startswith(f"{prefix}/{a}/") or i.startswith(f"{prefix}/{a}.")
                           for i in ids):
                    missing.append(f"{prefix}/{a}")
        if not sigs and f"{f}/valid" not in ids:
            missing.append(f)
    for s in structs.values():
        for _, field in s.fields:
            if not any(i.startswith(f"{s.name}.{field}=") for i in ids):
                missing.append(f"{s.name}.{field}")
    assert not missing, f"no hostile cases for {missing}"
    placeholders = [i for i in ids if i.endswith("/no-hostile-values")]
    assert not placeholders, placeholders
    assert set(LIBRARY_FINDINGS) <= ids, sorted(set(LIBRARY_FINDINGS) - ids)


def test_hostile_run_time():
    """The whole file must stay well under two minutes (reported, and bounded generously)."""
    if CASES is None:
        pytest.skip(_WHY)
    elapsed = _results()["__elapsed__"]
    print(f"\n{len(CASES)} hostile cases in {elapsed:.1f} s")
    if not _sanitized():  # 25-50 s on the shared 2-core machine; a bound, not a benchmark
        assert elapsed < 120, f"{elapsed:.1f} s"
