# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
"""Bad-input cases of the Python suite, run in a child process (so a crash is a failed case).

    /usr/bin/python3 bad_inputs.py MODULE FIRST   (MODULE: resection | cv2.resection)

runs cases FIRST, FIRST+1, ... in order and prints one JSON line before ("start") and one after
each case ("raised" with the exception's type and message, or "returned"). test_resection.py
reads the lines; when the child dies, the case it had started is recorded as a crash and a new
child continues with the next case.

Each case is (id, kind, call): kind "value" (the C++ checks must reject it: the module's error
class, cv::Exception's message) or "type" (the argument cannot be converted: the module's error
class or TypeError, as cv2 raises cv2.error for what it cannot convert).
"""

import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

import support  # noqa: E402


def _valid():
    """Valid inputs each case spoils in one way."""
    rng = np.random.default_rng(4242)
    p3 = support.pose_scene(rng, 3)
    p4 = support.pose_scene(rng, 4)
    pn = support.pose_scene(rng, 30, noise=0.3, outlier_frac=0.2)
    st = support.stereo_scene(rng, 20, noise=0.2)
    tw = support.twin_scene(rng, 5)
    return dict(p3=p3, p4=p4, pn=pn, st=st, tw=tw)


def cases():
    nan, inf = float("nan"), float("inf")

    def with_value(a, idx, v):
        a = np.array(a, dtype=float)
        a[idx] = v
        return a

    def p3p(X=None, x=None, K=None, d=None):
        def run(rs, v):
            s = v["p3"]
            return rs.solveP3P(s.X if X is None else X(s), s.uv if x is None else x(s),
                               s.K if K is None else K(s), d)
        return run

    def pnp(X=None, x=None, K=None, params=None):
        def run(rs, v):
            s = v["pn"]
            kw = {}
            if params is not None:
                kw["params"] = params(rs)
            return rs.solvePnPRansac(s.X if X is None else X(s), s.uv if x is None else x(s),
                                     s.K if K is None else K(s), None, **kw)
        return run

    def space(X=None, x=None, f=None):
        def run(rs, v):
            s = v["p4"]
            xy, f0 = support.photogrammetric(s.uv, s.K)
            return rs.spaceResection(s.X if X is None else X(s), xy if x is None else x(xy),
                                     f0 if f is None else f)
        return run

    def ro(p1=None, p2=None, K1=None):
        def run(rs, v):
            s = v["st"]
            return rs.relativeOrientation(s.uv1 if p1 is None else p1(s), s.uv2 if p2 is None else p2(s),
                                          s.K1 if K1 is None else K1(s), None, s.K2, None)
        return run

    def fro(p1=None, p2=None, params=None):
        def run(rs, v):
            s = v["st"]
            kw = {} if params is None else {"params": params(rs)}
            return rs.findRelativeOrientation(s.uv1 if p1 is None else p1(s),
                                              s.uv2 if p2 is None else p2(s), s.K1, None, s.K2, None, **kw)
        return run

    def twin(known=None, kl=None, ul=None, ur=None, method=None):
        def run(rs, v):
            s = v["tw"]
            kw = {} if method is None else {"method": method}
            return rs.intersectTwinP4P(s.known if known is None else known(s),
                                       s.known_uv_l if kl is None else kl(s), s.known_uv_r,
                                       s.uv_l if ul is None else ul(s), s.uv_r if ur is None else ur(s),
                                       s.KL, None, s.KR, None, **kw)
        return run

    def kpd(known=None, img=None):
        def run(rs, v):
            s = v["tw"]
            return rs.knownPointDistances(s.known if known is None else known(s),
                                          s.known_uv_l if img is None else img(s), s.KL, None)
        return run

    def coplanar(s):
        k = s.known.copy()
        k[:, 2] = 0.5
        return k

    def bad_params(**fields):
        return lambda rs: rs.make("RansacParams", **fields)

    yield "solveP3P/too_few_points", "value", p3p(X=lambda s: s.X[:2], x=lambda s: s.uv[:2])
    yield "solveP3P/five_points", "value", p3p(X=lambda s: np.vstack([s.X, s.X[:2] + 1]),
                                             x=lambda s: np.vstack([s.uv, s.uv[:2] + 1]))
    yield "solveP3P/empty", "value", p3p(X=lambda s: np.zeros((0, 3)), x=lambda s: np.zeros((0, 2)))
    yield "solveP3P/mismatched_counts", "value", p3p(x=lambda s: np.vstack([s.uv, s.uv[:1]]))
    yield "solveP3P/Nx4_object", "value", p3p(X=lambda s: np.column_stack([s.X, np.ones(3)]))
    yield "solveP3P/Nx3_image", "value", p3p(x=lambda s: np.column_stack([s.uv, np.ones(3)]))
    yield "solveP3P/int32", "type", p3p(X=lambda s: s.X.astype(np.int32), x=lambda s: s.uv.astype(np.int32))
    yield "solveP3P/complex", "type", p3p(X=lambda s: s.X.astype(np.complex128))
    yield "solveP3P/object_dtype", "type", p3p(X=lambda s: s.X.astype(object))
    yield "solveP3P/bool_dtype", "type", p3p(X=lambda s: s.X > 0)
    yield "solveP3P/string", "type", p3p(X=lambda s: "three points")
    yield "solveP3P/list_of_str", "type", p3p(X=lambda s: ["a", "b", "c"])
    yield "solveP3P/nan_object", "value", p3p(X=lambda s: with_value(s.X, (1, 2), nan))
    yield "solveP3P/inf_image", "value", p3p(x=lambda s: with_value(s.uv, (0, 0), inf))
    yield "solveP3P/K_2x2", "value", p3p(K=lambda s: s.K[:2, :2].copy())
    yield "solveP3P/K_3x4", "value", p3p(K=lambda s: np.column_stack([s.K, np.zeros(3)]))
    yield "solveP3P/K_nan", "value", p3p(K=lambda s: with_value(s.K, (0, 0), nan))
    yield "solveP3P/K_string", "type", p3p(K=lambda s: "K")
    yield "solveP3P/dist_7", "value", p3p(d=np.zeros(7))
    yield "solveP3P/collinear", "value", p3p(X=lambda s: np.array([[0, 0, 5.0], [1, 0, 5], [2, 0, 5]]),
                                           x=lambda s: np.array([[320, 240.0], [400, 240], [480, 240]]))
    yield "solveP3P/3d_wrong", "value", p3p(X=lambda s: np.zeros((3, 2, 3)))

    yield "spaceResection/f_zero", "value", space(f=0.0)
    yield "spaceResection/f_negative", "value", space(f=-10.0)
    yield "spaceResection/f_nan", "value", space(f=nan)
    yield "spaceResection/f_string", "type", space(f="f")
    yield "spaceResection/two_points", "value", space(X=lambda s: s.X[:2], x=lambda xy: xy[:2])
    yield "spaceResection/nan", "value", space(x=lambda xy: with_value(xy, (2, 1), nan))

    yield "solvePnPRansac/three_points", "value", pnp(X=lambda s: s.X[:3], x=lambda s: s.uv[:3])
    yield "solvePnPRansac/mismatched", "value", pnp(x=lambda s: s.uv[:-1])
    yield "solvePnPRansac/nan", "value", pnp(X=lambda s: with_value(s.X, (5, 0), nan))
    yield "solvePnPRansac/threshold_zero", "value", pnp(params=bad_params(threshold=0.0))
    yield "solvePnPRansac/confidence_1.5", "value", pnp(params=bad_params(confidence=1.5))
    yield "solvePnPRansac/maxIterations_0", "value", pnp(params=bad_params(maxIterations=0))
    yield "solvePnPRansac/params_dict", "type", pnp(params=lambda rs: {"threshold": 2.0})
    yield "solvePnPRansac/params_string", "type", pnp(params=lambda rs: "params")
    yield "solvePnPRansac/K_none", "type", pnp(K=lambda s: None)

    yield "relativeOrientation/seven_points", "value", ro(p1=lambda s: s.uv1[:7], p2=lambda s: s.uv2[:7])
    yield "relativeOrientation/mismatched", "value", ro(p2=lambda s: s.uv2[:-1])
    yield "relativeOrientation/nan", "value", ro(p1=lambda s: with_value(s.uv1, (3, 1), nan))
    yield "relativeOrientation/identical_points", "value", ro(p1=lambda s: np.tile(s.uv1[:1], (len(s.uv1), 1)))
    yield "relativeOrientation/K_2x3", "value", ro(K1=lambda s: s.K1[:2].copy())
    yield "relativeOrientation/Nx3", "value", ro(p1=lambda s: np.column_stack([s.uv1, np.ones(len(s.uv1))]))
    yield "relativeOrientation/complex", "type", ro(p1=lambda s: s.uv1.astype(np.complex64))
    yield "findRelativeOrientation/seven_points", "value", fro(p1=lambda s: s.uv1[:7], p2=lambda s: s.uv2[:7])
    yield "findRelativeOrientation/threshold_neg", "value", fro(params=bad_params(threshold=-1.0))
    yield "findRelativeOrientation/empty", "value", fro(p1=lambda s: np.zeros((0, 2)), p2=lambda s: np.zeros((0, 2)))

    yield "knownPointDistances/three_points", "value", kpd(known=lambda s: s.known[:3], img=lambda s: s.known_uv_l[:3])
    yield "knownPointDistances/five_points", "value", kpd(known=lambda s: np.vstack([s.known, s.known[:1] + 1]),
                                                        img=lambda s: np.vstack([s.known_uv_l, s.known_uv_l[:1] + 1]))
    yield "knownPointDistances/coincident", "value", kpd(known=lambda s: np.vstack([s.known[:3], s.known[:1]]))
    yield "intersectTwinP4P/three_known", "value", twin(known=lambda s: s.known[:3], kl=lambda s: s.known_uv_l[:3])
    yield "intersectTwinP4P/mismatched_unknowns", "value", twin(ur=lambda s: s.uv_r[:-1])
    yield "intersectTwinP4P/nan_unknown", "value", twin(ul=lambda s: with_value(s.uv_l, (0, 0), nan))
    yield "intersectTwinP4P/paper_coplanar", "value", twin(known=coplanar, method=2)
    yield "intersectTwinP4P/method_7", "value", twin(method=7)
    yield "intersectTwinP4P/method_string", "type", twin(method="paper")

    yield "barycentricCoordinates/flat", "value", \
        lambda rs, v: rs.barycentricCoordinates(np.zeros((2, 3)), coplanar(v["tw"]))
    yield "barycentricCoordinates/three_vertices", "value", \
        lambda rs, v: rs.barycentricCoordinates(np.zeros((2, 3)), v["tw"].known[:3])
    yield "barycentricCoordinates/nan", "value", \
        lambda rs, v: rs.barycentricCoordinates(np.full((2, 3), nan), v["tw"].known)
    yield "popeToRotationMatrix/zero", "value", lambda rs, v: rs.popeToRotationMatrix((0.0, 0.0, 0.0, 0.0))
    yield "popeToRotationMatrix/nan", "value", lambda rs, v: rs.popeToRotationMatrix((nan, 0.0, 0.0, 1.0))
    yield "popeToRotationMatrix/three", "type", lambda rs, v: rs.popeToRotationMatrix((1.0, 0.0, 0.0))
    yield "popeToRotationMatrix/string", "type", lambda rs, v: rs.popeToRotationMatrix("dabc")
    yield "rotationMatrixToPope/not_rotation", "value", lambda rs, v: rs.rotationMatrixToPope(2 * np.eye(3))
    yield "rotationMatrixToPope/reflection", "value", lambda rs, v: rs.rotationMatrixToPope(np.diag([1.0, 1, -1]))
    yield "rotationMatrixToPope/2x2", "type", lambda rs, v: rs.rotationMatrixToPope(np.eye(2))
    yield "exteriorOrientationFromRvecTvec/rvec_4", "value", \
        lambda rs, v: rs.exteriorOrientationFromRvecTvec(np.zeros((4, 1)), np.zeros((3, 1)))
    yield "exteriorOrientationFromRvecTvec/nan", "value", \
        lambda rs, v: rs.exteriorOrientationFromRvecTvec(np.full((3, 1), nan), np.zeros((3, 1)))
    yield "relativeOrientationFromRt/not_rotation", "value", \
        lambda rs, v: rs.relativeOrientationFromRt(np.ones((3, 3)), np.array([1.0, 0, 0]))
    yield "relativeOrientationFromRt/zero_t", "value", \
        lambda rs, v: rs.relativeOrientationFromRt(np.eye(3), np.zeros(3))
    yield "criticalConic/f_zero", "value", \
        lambda rs, v: rs.criticalConic(rs.make("ExteriorOrientation"), rs.make("ExteriorOrientation"), 0.0)
    yield "criticalCurveAngle/point_string", "type", \
        lambda rs, v: rs.criticalCurveAngle(rs.make("ExteriorOrientation"), rs.make("ExteriorOrientation"), "xy", 1.0)
    yield "struct/field_wrong_type", "type", lambda rs, v: rs.make("RansacParams", threshold="two")
    yield "struct/vec_field_wrong_length", "type", lambda rs, v: rs.make("ExteriorOrientation", station=(1.0, 2.0))
    yield "struct/matx_field_wrong_shape", "type", lambda rs, v: rs.make("ExteriorOrientation", R=np.eye(2))
    yield "function/missing_argument", "type", lambda rs, v: rs.solveP3P(v["p3"].X, v["p3"].uv)
    yield "function/unknown_keyword", "type", \
        lambda rs, v: rs.solveP3P(v["p3"].X, v["p3"].uv, v["p3"].K, None, flags=1)


CASES = list(cases())
CASE_IDS = [c[0] for c in CASES]


def _emit(obj):
    sys.stdout.write(json.dumps(obj) + "\n")
    sys.stdout.flush()


def _finite(x):
    """Whether a returned value is free of NaN (a bad input that returns must not give garbage)."""
    try:
        c = support.canon(x, STRUCTS)
    except TypeError:
        return True
    stack = [c]
    while stack:
        v = stack.pop()
        if isinstance(v, np.ndarray):
            if np.isnan(v).any():
                return False
        elif isinstance(v, dict):
            stack.extend(v.values())
        elif isinstance(v, list):
            stack.extend(v)
    return True


STRUCTS = {}


def main(argv):
    global STRUCTS
    name, first = argv[1], int(argv[2])
    mod, why = support.import_module(name)
    if mod is None:
        _emit({"fatal": why})
        return 3
    rs = support.Api(name, mod)
    STRUCTS = support.parse_headers()[1]
    valid = _valid()
    for i in range(first, len(CASES)):
        cid, kind, call = CASES[i]
        _emit({"i": i, "id": cid, "status": "start"})
        try:
            out = call(rs, valid)
        except BaseException as e:  # noqa: B902 - report everything, including SystemError
            _emit({"i": i, "id": cid, "status": "raised", "type": type(e).__qualname__,
                   "module": type(e).__module__, "is_error": isinstance(e, rs.error),
                   "is_type_error": isinstance(e, TypeError), "msg": str(e)[:2000]})
        else:
            _emit({"i": i, "id": cid, "status": "returned", "repr": repr(out)[:500],
                   "finite": _finite(out)})
    _emit({"done": True})
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
