# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
"""The Python test suite of the resection module (issue 6).

One file for both bindings: every test takes the `rs` fixture (conftest.py), which is the
standalone pybind11 package `resection` or OpenCV's generated `cv2.resection`, whichever is
importable (the other is skipped with its reason). The calls below use cv2's calling
convention only (positional required inputs, keyword optional ones, the tuple cv2 returns).

Sections: API surface; the Aachen example of Zeng & Wang (1992); layouts and dtypes; outputs
as cv2 returns them; bit-for-bit equality with the C++ API (test/python/cpp_reference.cpp);
agreement with cv2.solveP3P; bad input (in child processes); the GIL; documentation and stubs.
"""

import ast
import json
import math
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import support
import bad_inputs

cv2 = pytest.importorskip("cv2")

HERE = Path(__file__).resolve().parent


# =============================================================================================
# API surface
# =============================================================================================

def test_every_public_function_is_exposed(rs, api_decl):
    functions, _, _ = api_decl
    missing = [f.py_name for f in functions if not callable(getattr(rs.mod, f.py_name, None))]
    assert not missing, f"{rs.name} lacks {missing}"


def test_enum_constants_match_the_headers(rs, api_decl):
    _, _, enums = api_decl
    assert enums, "no enum parsed from the headers"
    for name, value in enums.items():
        assert getattr(rs.mod, name) == value, name


def test_structs_have_the_cpp_fields(rs, api_decl):
    _, structs, _ = api_decl
    for name, s in structs.items():
        obj = rs.struct_class(name)()
        for ctype, field in s.fields:
            assert hasattr(obj, field), f"{name}.{field}"
            value = getattr(obj, field)
            # write a new value of the field's type and read it back
            if ctype == "double":
                new = 0.125 if value != 0.125 else 0.25
                setattr(obj, field, new)
                assert getattr(obj, field) == new
                assert isinstance(getattr(obj, field), float)
            elif ctype in ("int", "int64"):
                new = 7 if value != 7 else 8
                setattr(obj, field, new)
                assert getattr(obj, field) == new
                assert isinstance(getattr(obj, field), int)
            elif ctype == "bool":
                setattr(obj, field, not value)
                assert getattr(obj, field) is (not value)
            elif ctype in ("Vec3d", "Vec4d"):
                n = int(ctype[3])
                new = tuple(float(k) + 0.5 for k in range(n))
                setattr(obj, field, new)
                assert np.array_equal(np.asarray(getattr(obj, field), float).ravel(), new)
            elif ctype == "Matx33d":
                new = np.arange(9.0).reshape(3, 3)
                setattr(obj, field, new)
                assert np.array_equal(np.asarray(getattr(obj, field), float), new)


def test_struct_repr_is_useful(rs, api_decl):
    if rs.is_cv2:
        pytest.skip("cv2's generator gives structs the default repr")
    _, structs, _ = api_decl
    for name, s in structs.items():
        text = repr(rs.struct_class(name)())
        assert name in text and s.fields[0][1] in text, text


def test_error_is_cv2_error_like(rs):
    with pytest.raises(rs.error) as info:
        rs.solveP3P(np.zeros((2, 3)), np.zeros((2, 2)), np.eye(3), None)
    e = info.value
    assert "OpenCV" in str(e) and "error: (" in str(e), str(e)
    for attr in ("code", "msg", "func", "file", "line", "err"):
        assert hasattr(e, attr), attr
    assert isinstance(e.code, int) and e.code < 0


# =============================================================================================
# The Aachen example (Zeng & Wang 1992, Tables 1-4, eq. 66)
# =============================================================================================

@pytest.fixture(scope="module")
def aachen():
    d = json.loads((support.DATA_DIR / "zeng_wang_1992_examples.json").read_text())["aachen"]
    return dict(X=np.array(d["object_points_m"]), x=np.array(d["image_points_mm"]),
                f=d["principal_distance_mm"], ref=d["computed_reference"],
                p1=d["published_solution_1"], p2=d["published_solution_2"], truth=d["true_pose"],
                eq66=d["critical_curve_eq66"])


def _by_n(solutions):
    return sorted(solutions, key=lambda s: -s.n)


def test_aachen_two_solutions_match_the_paper(rs, aachen):
    n, sol = rs.spaceResection(aachen["X"][:3], aachen["x"][:3], aachen["f"])
    assert n == 2 and len(sol) == 2
    s1, s2 = _by_n(sol)
    ref = aachen["ref"]
    assert s1.n == pytest.approx(ref["solution_1"]["n"], abs=1e-9)
    assert s2.n == pytest.approx(ref["solution_2"]["n"], abs=1e-9)
    assert s1.n == pytest.approx(aachen["p1"]["n"], abs=1e-4)
    assert s2.n == pytest.approx(aachen["p2"]["n"], abs=1e-4)
    assert np.linalg.norm(np.subtract(s1.station, ref["solution_1"]["station_m"])) < 1e-8
    assert np.linalg.norm(np.subtract(s2.station, ref["solution_2"]["station_m"])) < 1e-8
    assert np.max(np.abs(np.subtract(s1.station, aachen["p1"]["station_m"]))) < 1e-3
    assert np.max(np.abs(np.subtract(s2.station, aachen["p2"]["station_m"]))) < 5e-3
    assert np.linalg.norm(np.subtract(s1.pope, ref["solution_1"]["pope_dabc"])) < 1e-9
    assert np.linalg.norm(np.subtract(s2.pope, ref["solution_2"]["pope_dabc"])) < 1e-9
    assert np.max(np.abs(np.subtract(s1.pope, aachen["p1"]["pope_dabc"]))) < 5e-6
    assert np.max(np.abs(np.subtract(s2.pope, aachen["p2"]["pope_dabc_sign_resolved"]))) < 2e-4
    # R is the Pope matrix and reproduces the three image points
    for s in (s1, s2):
        R = np.asarray(s.R)
        assert np.abs(R - np.asarray(rs.popeToRotationMatrix(s.pope))).max() < 1e-14
        Xc = (aachen["X"][:3] - np.asarray(s.station)) @ R.T
        assert (Xc[:, 2] < 0).all()
        xy = -aachen["f"] * Xc[:, :2] / Xc[:, 2:3]
        assert np.abs(xy - aachen["x"][:3]).max() < 1e-9


def test_aachen_fourth_point_selects_solution_one(rs, aachen):
    n, sol = rs.spaceResection(aachen["X"], aachen["x"], aachen["f"])
    assert n == 2
    assert sol[0].n == pytest.approx(aachen["ref"]["solution_1"]["n"], abs=1e-9)
    assert sol[0].fourthPointError == pytest.approx(0.006, abs=0.001)
    assert sol[1].fourthPointError == pytest.approx(9.23, abs=0.01)
    # as close to the published true pose as the printed solution 1 is (to its rounding)
    S, q = np.array(aachen["truth"]["station_m"]), np.array(aachen["truth"]["pope_dabc"])
    assert np.linalg.norm(np.subtract(sol[0].station, S)) < \
        np.linalg.norm(np.subtract(aachen["p1"]["station_m"], S)) + 1e-3
    assert np.linalg.norm(np.subtract(sol[0].pope, q)) < \
        np.linalg.norm(np.subtract(aachen["p1"]["pope_dabc"], q)) + 1e-5


def test_aachen_opencv_form_agrees(rs, aachen):
    f = aachen["f"]
    uv = aachen["x"] * [1, -1]
    K = np.array([[f, 0, 0], [0, f, 0], [0, 0, 1.0]])
    n, rvecs, tvecs = rs.solveP3P(aachen["X"], uv, K, None)
    assert n == 2
    _, sol = rs.spaceResection(aachen["X"], aachen["x"], f)
    for i in range(2):
        eo = rs.exteriorOrientationFromRvecTvec(rvecs[i], tvecs[i])
        assert np.linalg.norm(np.subtract(eo.station, sol[i].station)) < 1e-9
        assert np.linalg.norm(np.subtract(eo.pope, sol[i].pope)) < 1e-12
        # and cv2 agrees that this pose reprojects the points
        proj, _ = cv2.projectPoints(aachen["X"], rvecs[i], tvecs[i], K, None)
        assert np.abs(proj.reshape(-1, 2)[:3] - uv[:3]).max() < 1e-9


def test_aachen_critical_hyperbola_eq66(rs, aachen):
    _, sol = rs.spaceResection(aachen["X"], aachen["x"], aachen["f"])
    fcm = 0.1 * aachen["f"]
    C = np.asarray(rs.criticalConic(sol[0], sol[1], fcm))
    assert C.shape == (3, 3) and np.abs(C - C.T).max() < 1e-15
    s = C[0, 0]
    got = [1.0, C[1, 1] / s, 2 * C[0, 1] / s, 2 * C[0, 2] / s, 2 * C[1, 2] / s, C[2, 2] / s]
    recomputed = aachen["eq66"]["computed_coefficients_x2_y2_xy_x_y_1"]
    printed = aachen["eq66"]["coefficients_x2_y2_xy_x_y_1"]
    for k in range(6):
        assert got[k] == pytest.approx(recomputed[k], rel=1e-6)
        assert got[k] == pytest.approx(printed[k], rel=0.03)
    assert C[0, 0] * C[1, 1] - C[0, 1] ** 2 < 0  # a hyperbola
    for i in range(3):
        assert rs.criticalCurveAngle(sol[0], sol[1], tuple(0.1 * aachen["x"][i]), fcm) < 1e-9
    a4 = rs.criticalCurveAngle(sol[0], sol[1], tuple(0.1 * aachen["x"][3]), fcm)
    assert a4 > 1e-3
    assert rs.criticalCurveAngle(sol[0], sol[1], tuple(aachen["x"][3]), aachen["f"]) == \
        pytest.approx(a4, rel=1e-9)


# =============================================================================================
# Layouts and dtypes: every layout cv2 accepts gives exactly the result of the plain one
# =============================================================================================

def _layout_problems():
    """(id, function of (rs, {arg: array}) -> result, {arg: (N, C) float64 array}, point args)."""
    rng = np.random.default_rng(7)
    p4 = support.pose_scene(rng, 4)
    xy4, f4 = support.photogrammetric(p4.uv, p4.K)
    pn = support.pose_scene(rng, 40, noise=0.5, outlier_frac=0.2)
    st = support.stereo_scene(rng, 24, noise=0.3, same_camera=True)
    so = support.stereo_scene(rng, 60, noise=0.3, outlier_frac=0.2)
    tw = support.twin_scene(rng, 6)
    xl, fl = support.photogrammetric(tw.uv_l, tw.KL)
    xr, fr = support.photogrammetric(tw.uv_r, tw.KR)
    kxl, _ = support.photogrammetric(tw.known_uv_l, tw.KL)
    kxr, _ = support.photogrammetric(tw.known_uv_r, tw.KR)
    x1, c = support.photogrammetric(st.uv1, st.K1)
    x2, _ = support.photogrammetric(st.uv2, st.K1)
    dist = np.array([-0.05, 0.01, 0.001, -0.0005, 0.0])

    def P(rs, seed=3, **kw):
        return rs.make("RansacParams", seed=seed, **kw)

    return [
        ("spaceResection", lambda rs, a: rs.spaceResection(a["X"], a["x"], f4),
         dict(X=p4.X, x=xy4)),
        ("solveP3P", lambda rs, a: rs.solveP3P(a["X"], a["x"], p4.K, None), dict(X=p4.X, x=p4.uv)),
        ("solveP3P_dist", lambda rs, a: rs.solveP3P(a["X"], a["x"], p4.K, dist), dict(X=p4.X, x=p4.uv)),
        ("solvePnPRansac", lambda rs, a: rs.solvePnPRansac(a["X"], a["x"], pn.K, None, params=P(rs)),
         dict(X=pn.X, x=pn.uv)),
        ("knownPointDistances", lambda rs, a: rs.knownPointDistances(a["k"], a["u"], tw.KL, None),
         dict(k=tw.known, u=tw.known_uv_l)),
        ("intersectTwinP4P", lambda rs, a: rs.intersectTwinP4P(
            a["k"], a["kl"], a["kr"], a["ul"], a["ur"], tw.KL, None, tw.KR, None),
         dict(k=tw.known, kl=tw.known_uv_l, kr=tw.known_uv_r, ul=tw.uv_l, ur=tw.uv_r)),
        ("intersectBarycentric", lambda rs, a: rs.intersectBarycentric(
            a["k"], a["kl"], a["kr"], a["ul"], a["ur"], fl, fr, method=rs.mod.TWIN_P4P_LEAST_SQUARES),
         dict(k=tw.known, kl=kxl, kr=kxr, ul=xl, ur=xr)),
        ("intersectTwinP4PTheodolite", lambda rs, a: rs.intersectTwinP4PTheodolite(
            a["k"], a["kl"], a["kr"], a["ul"], a["ur"]),
         dict(k=tw.known, kl=tw.known_dir_l, kr=tw.known_dir_r, ul=tw.dir_l, ur=tw.dir_r)),
        ("barycentricCoordinates", lambda rs, a: rs.barycentricCoordinates(a["p"], a["t"]),
         dict(p=tw.unknown, t=tw.known)),
        ("relativeOrientation", lambda rs, a: rs.relativeOrientation(
            a["p1"], a["p2"], st.K1, None, st.K2, None), dict(p1=st.uv1, p2=st.uv2)),
        ("relativeOrientationPhotogrammetric", lambda rs, a: rs.relativeOrientationPhotogrammetric(
            a["p1"], a["p2"], c, rs.make("RelativeOrientationParams")), dict(p1=x1, p2=x2)),
        ("findRelativeOrientation", lambda rs, a: rs.findRelativeOrientation(
            a["p1"], a["p2"], so.K1, None, so.K2, None, params=P(rs, threshold=1.5)),
         dict(p1=so.uv1, p2=so.uv2)),
    ]


LAYOUT_PROBLEMS = _layout_problems()
LAYOUT_NAMES = ["Nx1xC", "1xNxC", "fortran", "Nx1xC_strided", "slice", "reversed"]


def _layout(a, name):
    c = a.shape[1]
    return support.layouts(a)[name.replace("C", str(c))]


@pytest.mark.parametrize("problem", LAYOUT_PROBLEMS, ids=[p[0] for p in LAYOUT_PROBLEMS])
def test_layouts_and_dtypes_give_identical_results(rs, api_decl, problem):
    _, structs, _ = api_decl
    _, call, args = problem
    base = support.canon(call(rs, args), structs)
    base32 = support.canon(call(rs, {k: v.astype(np.float32) for k, v in args.items()}), structs)
    base32as64 = support.canon(call(rs, {k: v.astype(np.float32).astype(np.float64)
                                         for k, v in args.items()}), structs)
    for dtype in (np.float64, np.float32):
        for name in LAYOUT_NAMES:
            # one argument at a time in the layout, and all of them at once
            for arg in list(args) + ["*all*"]:
                a = {k: (_layout(v.astype(dtype), name) if arg in (k, "*all*") else v.astype(dtype))
                     for k, v in args.items()}
                got = support.canon(call(rs, a), structs)
                want = base if dtype == np.float64 else base32
                d = support.exact_diff(got, want)
                assert d is None, f"{problem[0]} {np.dtype(dtype).name} {name} ({arg}): {d}"
    # float32 inputs are converted to double before any arithmetic: the same result as the
    # float64 array holding the same (rounded) values
    d = support.exact_diff(base32, base32as64)
    assert d is None, f"{problem[0]}: float32 vs float64 of the same values: {d}"


def test_vector_inputs_in_cv2_layouts(rs):
    """rvec/tvec as (3,1), (1,3), (3,), float32; R as float32; Pope parameters as tuple/array."""
    rng = np.random.default_rng(11)
    r, t = rng.normal(size=3) * 0.7, rng.normal(size=3)
    base = rs.exteriorOrientationFromRvecTvec(r.reshape(3, 1), t.reshape(3, 1))
    for rr, tt in [(r.reshape(1, 3), t.reshape(1, 3)), (r, t), (r.reshape(3, 1)[::1], t[::-1][::-1])]:
        eo = rs.exteriorOrientationFromRvecTvec(rr, tt)
        assert np.array_equal(np.asarray(eo.station), np.asarray(base.station))
        assert np.array_equal(np.asarray(eo.R), np.asarray(base.R))
    q = rng.normal(size=4)
    R1 = np.asarray(rs.popeToRotationMatrix(tuple(q)))
    R2 = np.asarray(rs.popeToRotationMatrix(q))
    assert np.array_equal(R1, R2)
    assert np.array_equal(np.asarray(rs.rotationMatrixToPope(R1)),
                          np.asarray(rs.rotationMatrixToPope(np.asfortranarray(R1))))


def _from_umat(x):
    if isinstance(x, cv2.UMat):
        return x.get()
    if isinstance(x, (tuple, list)):
        return type(x)(_from_umat(v) for v in x)
    return x


@pytest.mark.parametrize("problem", [p for p in LAYOUT_PROBLEMS if p[0] in (
    "solveP3P", "solveP3P_dist", "solvePnPRansac", "intersectTwinP4P", "barycentricCoordinates",
    "relativeOrientation", "findRelativeOrientation")], ids=lambda p: p[0])
def test_umat_inputs_give_the_numpy_results(rs, api_decl, problem):
    """cv2.UMat inputs (cv2 has a UMat variant of every function with arrays) give the values of
    the numpy call; cv2 returns its outputs as UMat then, the standalone module as numpy."""
    _, structs, _ = api_decl
    name, call, args = problem
    want = support.canon(call(rs, args), structs)
    got = _from_umat(call(rs, {k: cv2.UMat(np.ascontiguousarray(v)) for k, v in args.items()}))
    d = support.exact_diff(support.canon(got, structs), want)
    assert d is None, f"{name}: {d}"


# =============================================================================================
# Outputs as cv2 returns them
# =============================================================================================

def _is_f64(a, shape):
    return isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == shape


def test_output_types_follow_cv2(rs):
    rng = np.random.default_rng(5)
    p = support.pose_scene(rng, 4)
    ret = rs.solveP3P(p.X, p.uv, p.K, None)
    ref = cv2.solveP3P(p.X[:3], p.uv[:3], p.K, None, flags=cv2.SOLVEPNP_P3P)
    assert isinstance(ret, tuple) and len(ret) == 3
    n, rvecs, tvecs = ret
    assert type(n) is int and n >= 1
    assert type(rvecs) is type(ref[1]) and type(tvecs) is type(ref[2])  # as cv2.solveP3P
    assert len(rvecs) == len(tvecs) == n
    assert all(_is_f64(v, (3, 1)) for v in list(rvecs) + list(tvecs))

    pn = support.pose_scene(rng, 30, noise=0.3)
    ok, rvec, tvec, inl = rs.solvePnPRansac(pn.X, pn.uv, pn.K, None)
    assert type(ok) is bool and ok
    assert _is_f64(rvec, (3, 1)) and _is_f64(tvec, (3, 1))
    assert inl.dtype == np.int32 and inl.shape == (30, 1)

    R = rs.popeToRotationMatrix((0.5, 0.5, 0.5, 0.5))
    assert _is_f64(R, (3, 3))
    q = rs.rotationMatrixToPope(R)
    assert isinstance(q, tuple) and len(q) == 4 and all(type(v) is float for v in q)

    xy, f = support.photogrammetric(p.uv, p.K)
    n, sol = rs.spaceResection(p.X, xy, f)
    assert type(sol) is tuple and len(sol) == n
    eo = sol[0]
    assert isinstance(eo.station, tuple) and len(eo.station) == 3
    assert isinstance(eo.pope, tuple) and len(eo.pope) == 4
    assert _is_f64(eo.R, (3, 3))
    assert type(eo.n) is float and type(eo.fourthPointError) is float
    rv, tv = rs.exteriorOrientationToRvecTvec(eo)
    assert _is_f64(rv, (3, 1)) and _is_f64(tv, (3, 1))
    other = rs.exteriorOrientationFromRvecTvec(rv + 0.01, tv)
    assert type(rs.criticalCurveAngle(sol[0], other, (1.0, 2.0), f)) is float

    tw = support.twin_scene(rng, 5)
    d = rs.knownPointDistances(tw.known, tw.known_uv_l, tw.KL, None)
    assert isinstance(d, tuple) and len(d) == 4 and all(type(v) is float for v in d)
    X, qual, res = rs.intersectTwinP4P(tw.known, tw.known_uv_l, tw.known_uv_r, tw.uv_l, tw.uv_r,
                                       tw.KL, None, tw.KR, None)
    assert _is_f64(X, (5, 3)) and _is_f64(qual, (5, 1)) and _is_f64(res, (5, 1))
    assert _is_f64(rs.barycentricCoordinates(tw.unknown, tw.known), (5, 4))

    st = support.stereo_scene(rng, 40, noise=0.2, outlier_frac=0.1)
    out = rs.findRelativeOrientation(st.uv1, st.uv2, st.K1, None, st.K2, None)
    assert len(out) == 5
    ok, R, t, o, inl = out
    assert type(ok) is bool and ok
    assert _is_f64(R, (3, 3)) and _is_f64(t, (3, 1))
    assert inl.dtype == np.int32 and inl.ndim == 2 and inl.shape[1] == 1
    assert isinstance(o.baseDirection, tuple) and _is_f64(o.m, (3, 3))
    # std::vector<double>: a float64 array, () when empty (cv2's vector converter)
    assert o.approximation == () or (isinstance(o.approximation, np.ndarray)
                                     and o.approximation.dtype == np.float64)
    R2, t2 = rs.relativeOrientationToRt(o)
    assert _is_f64(R2, (3, 3)) and _is_f64(t2, (3, 1))
    n, sols, rep = rs.relativeOrientationWithReport(st.uv1[inl.ravel()], st.uv2[inl.ravel()],
                                                    st.K1, None, st.K2, None,
                                                    rs.make("RelativeOrientationParams"))
    assert type(sols) is tuple and len(sols) == n and n >= 1
    assert np.asarray(rep.eigenvalues).size == 9
    assert type(rep.approximations) is tuple
    assert len(np.asarray(rep.approximationSolution).ravel()) == len(rep.approximations)


def test_failure_returns_empty_outputs_as_cv2(rs):
    """A RANSAC without a model: retval False and the empty Mats as cv2 returns them (None)."""
    rng = np.random.default_rng(9)
    X = rng.uniform(-1, 1, (30, 3)) + [0, 0, 6]
    uv = rng.uniform(0, 640, (30, 2))  # no pose explains these
    K = np.array([[800, 0, 320], [0, 800, 240], [0, 0, 1.0]])
    ok, rvec, tvec, inl = rs.solvePnPRansac(X, uv, K, None, params=rs.make("RansacParams", threshold=0.5))
    assert ok is False
    assert rvec is None and tvec is None and inl is None


def test_overloads_reachable_as_in_cv2(rs):
    """cv2 tries overloads in header order: keyword params -> the plain overload; params given
    positionally -> the one with the report (cv2_api.md)."""
    rng = np.random.default_rng(13)
    p = support.pose_scene(rng, 30, noise=0.3, outlier_frac=0.2)
    P = rs.make("RansacParams", seed=5)
    plain = rs.solvePnPRansac(p.X, p.uv, p.K, None, params=P)
    withrep = rs.solvePnPRansac(p.X, p.uv, p.K, None, P)
    assert len(plain) == 4 and len(withrep) == 5
    rep = withrep[4]
    assert rep.success is True and rep.inlierCount == len(withrep[3]) and rep.iterations >= 1
    for a, b in zip(plain, withrep[:4]):
        assert np.array_equal(np.asarray(a), np.asarray(b))

    st = support.stereo_scene(rng, 40, noise=0.2, outlier_frac=0.1)
    RP = rs.make("RelativeOrientationParams")
    plain = rs.findRelativeOrientation(st.uv1, st.uv2, st.K1, None, st.K2, None, params=P, roParams=RP)
    withrep = rs.findRelativeOrientation(st.uv1, st.uv2, st.K1, None, st.K2, None, P, RP)
    assert len(plain) == 5 and len(withrep) == 6
    assert withrep[5].success is True and withrep[5].inlierCount == len(withrep[4])
    assert np.array_equal(plain[1], withrep[1])


# =============================================================================================
# Bit for bit: the same inputs through the C++ API (cpp_reference) and through Python
# =============================================================================================

class S:
    """A struct argument: its class name and fields."""

    def __init__(self, cls, **fields):
        self.cls, self.fields = cls, fields

    def build(self, rs):
        return rs.make(self.cls, **self.fields)


def _hamilton_transposed(q):
    d, a, b, c = np.asarray(q, float) / np.linalg.norm(q)
    H = np.array([[d * d + a * a - b * b - c * c, 2 * (a * b - d * c), 2 * (a * c + d * b)],
                  [2 * (a * b + d * c), d * d - a * a + b * b - c * c, 2 * (b * c - d * a)],
                  [2 * (a * c - d * b), 2 * (b * c + d * a), d * d - a * a - b * b + c * c]])
    return H.T  # doc/p3p.md: eq. 38 is the transpose of the Hamilton matrix


def _eo(station, pope, n=0.0, err=-1.0):
    return S("ExteriorOrientation", station=tuple(float(v) for v in station),
             R=_hamilton_transposed(pope), pope=tuple(float(v) for v in pope), n=float(n),
             fourthPointError=float(err))


def _ro_angles(rng):
    return dict(phi1=rng.uniform(-0.3, 0.3), kappa1=rng.uniform(-0.3, 0.3),
                omega2=rng.uniform(-0.3, 0.3), phi2=rng.uniform(-0.3, 0.3), kappa2=rng.uniform(-0.3, 0.3))


def build_cases():
    """[(id, cpp function key, ordered args {name: value})]: float64 and float32, several layouts."""
    rng = np.random.default_rng(20261213)
    d = json.loads((support.DATA_DIR / "zeng_wang_1992_examples.json").read_text())["aachen"]
    AX, Ax, Af = np.array(d["object_points_m"]), np.array(d["image_points_mm"]), d["principal_distance_mm"]
    cases = []

    def add(cid, func, **args):
        cases.append((cid, func, args))

    # the serialisation itself: awkward doubles and float32 values survive the round trip
    awkward = np.array([0.1, 1 / 3, -2 / 3, 1e-300, 5e-324, 2.2250738585072014e-308, -0.0, 1e300,
                        np.nextafter(1.0, 2.0), math.pi, -math.e, 123456789.123456789])
    add("echo", "echo", values=[awkward.reshape(-1, 1), rng.normal(size=(7, 3)),
                                rng.normal(size=(5, 1, 3)), rng.normal(size=(4, 2)).astype(np.float32),
                                0.1, 1 / 3, 5e-324])

    for dt in ("f64", "f32"):
        cast = (lambda a: a) if dt == "f64" else (lambda a: a.astype(np.float32))
        add(f"spaceResection/aachen3/{dt}", "spaceResection", objectPoints=cast(AX[:3]),
            imageCoordinates=cast(Ax[:3]), principalDistance=Af)
        add(f"spaceResection/aachen4/{dt}/Nx1xC", "spaceResection",
            objectPoints=cast(AX).reshape(4, 1, 3), imageCoordinates=cast(Ax).reshape(4, 1, 2),
            principalDistance=Af)
        for k in range(3):
            p = support.pose_scene(rng, 3 + (k % 2))
            dist = np.array([-0.1, 0.02, 0.001, -0.001, 0.003]) if k == 2 else np.zeros(0)
            add(f"solveP3P/{k}/{dt}", "solveP3P", objectPoints=cast(p.X), imagePoints=cast(p.uv),
                cameraMatrix=p.K, distCoeffs=dist)
        p = support.pose_scene(rng, 4)
        add(f"solveP3P/1xNxC/{dt}", "solveP3P", objectPoints=cast(p.X).reshape(1, 4, 3),
            imagePoints=cast(p.uv).reshape(1, 4, 2), cameraMatrix=cast(p.K), distCoeffs=np.zeros(0))

        pn = support.pose_scene(rng, 80, noise=0.5, outlier_frac=0.3, square=False)
        add(f"solvePnPRansac/default/{dt}", "solvePnPRansac", objectPoints=cast(pn.X),
            imagePoints=cast(pn.uv), cameraMatrix=pn.K, distCoeffs=np.zeros(0),
            params=S("RansacParams", seed=11))
        add(f"solvePnPRansac/count/{dt}", "solvePnPRansac", objectPoints=cast(pn.X),
            imagePoints=cast(pn.uv).reshape(-1, 1, 2), cameraMatrix=pn.K,
            distCoeffs=np.array([0.01, -0.002, 0.0, 0.0]),
            params=S("RansacParams", seed=12, score=1, localOptimization=False, threshold=1.5,
                     fourthPointCheck=False))
        add(f"solvePnPRansacReport/{dt}", "solvePnPRansacReport", objectPoints=cast(pn.X),
            imagePoints=cast(pn.uv), cameraMatrix=pn.K, distCoeffs=np.zeros(0),
            params=S("RansacParams", seed=13, refine=False))

        tw = support.twin_scene(rng, 8)
        add(f"knownPointDistances/refine/{dt}", "knownPointDistances", knownPoints=cast(tw.known),
            imagePoints=cast(tw.known_uv_l), cameraMatrix=tw.KL, distCoeffs=np.zeros(0), refine=1)
        add(f"knownPointDistances/literal/{dt}", "knownPointDistances", knownPoints=cast(tw.known),
            imagePoints=cast(tw.known_uv_r), cameraMatrix=tw.KR, distCoeffs=np.zeros(0), refine=0)
        for method in (0, 1, 2):
            add(f"intersectTwinP4P/m{method}/{dt}", "intersectTwinP4P", knownPoints=cast(tw.known),
                knownPixelsLeft=cast(tw.known_uv_l), knownPixelsRight=cast(tw.known_uv_r),
                pixelsLeft=cast(tw.uv_l), pixelsRight=cast(tw.uv_r), cameraMatrixLeft=tw.KL,
                distCoeffsLeft=np.zeros(0), cameraMatrixRight=tw.KR, distCoeffsRight=np.zeros(0),
                method=method, refineDistances=int(method != 1))
        xl, fl = support.photogrammetric(tw.uv_l, tw.KL)
        xr, fr = support.photogrammetric(tw.uv_r, tw.KR)
        kxl, _ = support.photogrammetric(tw.known_uv_l, tw.KL)
        kxr, _ = support.photogrammetric(tw.known_uv_r, tw.KR)
        add(f"intersectBarycentric/{dt}", "intersectBarycentric", knownPoints=cast(tw.known),
            knownImageLeft=cast(kxl), knownImageRight=cast(kxr), imageLeft=cast(xl),
            imageRight=cast(xr), principalDistanceLeft=fl, principalDistanceRight=fr, method=1,
            distancesLeft=np.zeros(0), distancesRight=np.zeros(0), refineDistances=1)
        DL = np.linalg.norm(tw.known - tw.known.mean(0), axis=1) + 10.0  # any positive distances
        add(f"intersectBarycentric/distances/{dt}", "intersectBarycentric", knownPoints=cast(tw.known),
            knownImageLeft=cast(kxl), knownImageRight=cast(kxr), imageLeft=cast(xl),
            imageRight=cast(xr), principalDistanceLeft=fl, principalDistanceRight=fr, method=0,
            distancesLeft=cast(DL), distancesRight=cast(DL + 1.0), refineDistances=1)
        add(f"intersectTwinP4PTheodolite/{dt}", "intersectTwinP4PTheodolite",
            knownPoints=cast(tw.known), knownDirectionsLeft=cast(tw.known_dir_l),
            knownDirectionsRight=cast(tw.known_dir_r), directionsLeft=cast(tw.dir_l),
            directionsRight=cast(tw.dir_r), method=0, refineDistances=1)
        add(f"barycentricCoordinates/{dt}", "barycentricCoordinates", points=cast(tw.unknown),
            tetrahedron=cast(tw.known).reshape(4, 1, 3))

        st = support.stereo_scene(rng, 16, noise=0.3)
        add(f"relativeOrientation/{dt}", "relativeOrientation", points1=cast(st.uv1),
            points2=cast(st.uv2), cameraMatrix1=st.K1, distCoeffs1=np.zeros(0), cameraMatrix2=st.K2,
            distCoeffs2=np.array([0.02, -0.01, 0.0, 0.0, 0.001]),
            params=S("RelativeOrientationParams"))
        add(f"relativeOrientationReport/{dt}", "relativeOrientationReport", points1=cast(st.uv1),
            points2=cast(st.uv2), cameraMatrix1=st.K1, distCoeffs1=np.zeros(0), cameraMatrix2=st.K2,
            distCoeffs2=np.zeros(0),
            params=S("RelativeOrientationParams", residual=1, hartleyNormalization=False))
        sc = support.stereo_scene(rng, 12, noise=0.2, same_camera=True)
        x1, c = support.photogrammetric(sc.uv1, sc.K1)
        x2, _ = support.photogrammetric(sc.uv2, sc.K1)
        add(f"relativeOrientationPhotogrammetric/{dt}", "relativeOrientationPhotogrammetric",
            imageCoordinates1=cast(x1 * 0.01), imageCoordinates2=cast(x2 * 0.01),
            principalDistance=c * 0.01, params=S("RelativeOrientationParams", svd=False))
        so = support.stereo_scene(rng, 70, noise=0.4, outlier_frac=0.25)
        add(f"findRelativeOrientation/{dt}", "findRelativeOrientation", points1=cast(so.uv1),
            points2=cast(so.uv2), cameraMatrix1=so.K1, distCoeffs1=np.zeros(0), cameraMatrix2=so.K2,
            distCoeffs2=np.zeros(0), params=S("RansacParams", seed=21, threshold=1.5),
            roParams=S("RelativeOrientationParams"))
        add(f"findRelativeOrientationReport/{dt}", "findRelativeOrientationReport",
            points1=cast(so.uv1).reshape(-1, 1, 2), points2=cast(so.uv2), cameraMatrix1=so.K1,
            distCoeffs1=np.zeros(0), cameraMatrix2=so.K2, distCoeffs2=np.zeros(0),
            params=S("RansacParams", seed=22, score=1),
            roParams=S("RelativeOrientationParams", residual=1))

        r, t = rng.normal(size=(3, 1)), rng.normal(size=(3, 1))
        add(f"exteriorOrientationFromRvecTvec/{dt}", "exteriorOrientationFromRvecTvec",
            rvec=cast(r), tvec=cast(t).reshape(1, 3))
        Rr = support.random_rotation(rng)
        add(f"relativeOrientationFromRt/{dt}", "relativeOrientationFromRt", R=cast(Rr),
            t=cast(rng.normal(size=(3, 1))))
        r2, t2 = r + 0.05 * rng.normal(size=(3, 1)), t + 0.3 * rng.normal(size=(3, 1))
        K = support.camera_matrix(rng)
        add(f"criticalConicPixels/{dt}", "criticalConicPixels", rvec1=cast(r), tvec1=cast(t),
            rvec2=cast(r2), tvec2=cast(t2), cameraMatrix=cast(K))
        add(f"criticalCurveAnglePixels/{dt}", "criticalCurveAnglePixels", rvec1=cast(r),
            tvec1=cast(t), rvec2=cast(r2), tvec2=cast(t2), cameraMatrix=K,
            distCoeffs=np.array([-0.1, 0.01, 0.0, 0.0]), imagePoint=(310.5, 250.25))

    ref = d["computed_reference"]
    e1 = _eo(ref["solution_1"]["station_m"], ref["solution_1"]["pope_dabc"], ref["solution_1"]["n"], 0.006)
    e2 = _eo(ref["solution_2"]["station_m"], ref["solution_2"]["pope_dabc"], ref["solution_2"]["n"], 9.2)
    add("criticalConic/aachen", "criticalConic", first=e1, second=e2, principalDistance=0.1 * Af)
    add("criticalCurveAngle/aachen", "criticalCurveAngle", first=e1, second=e2,
        imagePoint=tuple(Ax[3]), principalDistance=Af)
    add("exteriorOrientationToRvecTvec/aachen", "exteriorOrientationToRvecTvec", eo=e2)
    for k in range(3):
        q = rng.normal(size=4)
        add(f"popeToRotationMatrix/{k}", "popeToRotationMatrix", pope=tuple(q))
        add(f"rotationMatrixToPope/{k}", "rotationMatrixToPope", R=support.random_rotation(rng))
    add("rotationMatrixToPope/near180", "rotationMatrixToPope",
        R=support.rodrigues(np.array([1.0, 2.0, -0.5]) / np.linalg.norm([1.0, 2.0, -0.5]) * (math.pi - 1e-9)))
    ang = _ro_angles(rng)
    add("relativeOrientationFromAngles", "relativeOrientationFromAngles", **ang)
    ro = dict(ang)
    ro.update(approximation=np.array(list(ang.values())))
    add("relativeOrientationToRt", "relativeOrientationToRt", orientation=S("RelativeOrientation", **ro))
    add("defaults", "defaults")  # default-constructed structs equal the C++ defaults
    # errors: the same exception message
    add("error/solveP3P_two_points", "solveP3P", objectPoints=AX[:2], imagePoints=Ax[:2],
        cameraMatrix=np.eye(3), distCoeffs=np.zeros(0))
    add("error/spaceResection_f0", "spaceResection", objectPoints=AX, imageCoordinates=Ax,
        principalDistance=0.0)
    add("error/relativeOrientation_7", "relativeOrientation", points1=st.uv1[:7], points2=st.uv2[:7],
        cameraMatrix1=st.K1, distCoeffs1=np.zeros(0), cameraMatrix2=st.K2, distCoeffs2=np.zeros(0),
        params=S("RelativeOrientationParams"))
    return cases


CASES = build_cases()


def _py_call(rs, func, a):
    """The Python call of a case, in cv2's calling convention."""
    v = {k: (x.build(rs) if isinstance(x, S) else x) for k, x in a.items()}
    opt = lambda x: None if isinstance(x, np.ndarray) and x.size == 0 else x  # noqa: E731
    if func == "defaults":
        return tuple(rs.make(n) for n in ("RansacParams", "RansacReport", "RelativeOrientationParams",
                                          "RelativeOrientation", "RelativeOrientationReport",
                                          "ExteriorOrientation"))
    if func == "spaceResection":
        return rs.spaceResection(v["objectPoints"], v["imageCoordinates"], v["principalDistance"])
    if func == "solveP3P":
        return rs.solveP3P(v["objectPoints"], v["imagePoints"], v["cameraMatrix"], opt(v["distCoeffs"]))
    if func == "popeToRotationMatrix":
        return rs.popeToRotationMatrix(v["pope"])
    if func == "rotationMatrixToPope":
        return rs.rotationMatrixToPope(v["R"])
    if func == "exteriorOrientationToRvecTvec":
        return rs.exteriorOrientationToRvecTvec(v["eo"])
    if func == "exteriorOrientationFromRvecTvec":
        return rs.exteriorOrientationFromRvecTvec(v["rvec"], v["tvec"])
    if func == "criticalConic":
        return rs.criticalConic(v["first"], v["second"], v["principalDistance"])
    if func == "criticalCurveAngle":
        return rs.criticalCurveAngle(v["first"], v["second"], v["imagePoint"], v["principalDistance"])
    if func == "criticalConicPixels":
        return rs.criticalConicPixels(v["rvec1"], v["tvec1"], v["rvec2"], v["tvec2"], v["cameraMatrix"])
    if func == "criticalCurveAnglePixels":
        return rs.criticalCurveAnglePixels(v["rvec1"], v["tvec1"], v["rvec2"], v["tvec2"],
                                           v["cameraMatrix"], opt(v["distCoeffs"]), v["imagePoint"])
    if func == "solvePnPRansac":
        return rs.solvePnPRansac(v["objectPoints"], v["imagePoints"], v["cameraMatrix"],
                                 opt(v["distCoeffs"]), params=v["params"])
    if func == "solvePnPRansacReport":
        return rs.solvePnPRansac(v["objectPoints"], v["imagePoints"], v["cameraMatrix"],
                                 opt(v["distCoeffs"]), v["params"])
    if func == "knownPointDistances":
        return rs.knownPointDistances(v["knownPoints"], v["imagePoints"], v["cameraMatrix"],
                                      opt(v["distCoeffs"]), refine=bool(v["refine"]))
    if func == "intersectTwinP4P":
        return rs.intersectTwinP4P(v["knownPoints"], v["knownPixelsLeft"], v["knownPixelsRight"],
                                   v["pixelsLeft"], v["pixelsRight"], v["cameraMatrixLeft"],
                                   opt(v["distCoeffsLeft"]), v["cameraMatrixRight"],
                                   opt(v["distCoeffsRight"]), method=v["method"],
                                   refineDistances=bool(v["refineDistances"]))
    if func == "intersectBarycentric":
        return rs.intersectBarycentric(v["knownPoints"], v["knownImageLeft"], v["knownImageRight"],
                                       v["imageLeft"], v["imageRight"], v["principalDistanceLeft"],
                                       v["principalDistanceRight"], method=v["method"],
                                       distancesLeft=opt(v["distancesLeft"]),
                                       distancesRight=opt(v["distancesRight"]),
                                       refineDistances=bool(v["refineDistances"]))
    if func == "intersectTwinP4PTheodolite":
        return rs.intersectTwinP4PTheodolite(v["knownPoints"], v["knownDirectionsLeft"],
                                             v["knownDirectionsRight"], v["directionsLeft"],
                                             v["directionsRight"], method=v["method"],
                                             refineDistances=bool(v["refineDistances"]))
    if func == "barycentricCoordinates":
        return rs.barycentricCoordinates(v["points"], v["tetrahedron"])
    if func == "relativeOrientation":
        return rs.relativeOrientation(v["points1"], v["points2"], v["cameraMatrix1"],
                                      opt(v["distCoeffs1"]), v["cameraMatrix2"],
                                      opt(v["distCoeffs2"]), params=v["params"])
    if func == "relativeOrientationReport":
        return rs.relativeOrientationWithReport(v["points1"], v["points2"], v["cameraMatrix1"],
                                                opt(v["distCoeffs1"]), v["cameraMatrix2"],
                                                opt(v["distCoeffs2"]), v["params"])
    if func == "relativeOrientationPhotogrammetric":
        return rs.relativeOrientationPhotogrammetric(v["imageCoordinates1"], v["imageCoordinates2"],
                                                     v["principalDistance"], v["params"])
    if func == "findRelativeOrientation":
        return rs.findRelativeOrientation(v["points1"], v["points2"], v["cameraMatrix1"],
                                          opt(v["distCoeffs1"]), v["cameraMatrix2"],
                                          opt(v["distCoeffs2"]), params=v["params"],
                                          roParams=v["roParams"])
    if func == "findRelativeOrientationReport":
        return rs.findRelativeOrientation(v["points1"], v["points2"], v["cameraMatrix1"],
                                          opt(v["distCoeffs1"]), v["cameraMatrix2"],
                                          opt(v["distCoeffs2"]), v["params"], v["roParams"])
    if func == "relativeOrientationToRt":
        return rs.relativeOrientationToRt(v["orientation"])
    if func == "relativeOrientationFromRt":
        return rs.relativeOrientationFromRt(v["R"], v["t"])
    if func == "relativeOrientationFromAngles":
        return rs.relativeOrientationFromAngles(v["phi1"], v["kappa1"], v["omega2"], v["phi2"], v["kappa2"])
    raise KeyError(func)


def _write_value(fs, name, value):
    if isinstance(value, S):
        fs.startWriteStruct(name, cv2.FILE_NODE_MAP)
        for k, x in value.fields.items():
            _write_value(fs, k, x)
        fs.endWriteStruct()
    elif isinstance(value, list):
        fs.startWriteStruct(name, cv2.FILE_NODE_SEQ)
        for x in value:
            _write_value(fs, "", x)
        fs.endWriteStruct()
    elif isinstance(value, tuple):
        fs.write(name, np.array(value, dtype=np.float64).reshape(-1, 1))
    elif isinstance(value, np.ndarray):
        if value.size == 0:
            fs.startWriteStruct(name, cv2.FILE_NODE_SEQ)  # an empty Mat: noArray()
            fs.endWriteStruct()
        else:
            fs.write(name, value)
    elif isinstance(value, (bool, int, np.integer)):
        fs.write(name, int(value))
    else:
        fs.write(name, float(value))


@pytest.fixture(scope="session")
def cpp_results(cpp_reference, tmp_path_factory):
    d = tmp_path_factory.mktemp("cpp_reference")
    calls, results = d / "calls.yml", d / "results.yml"
    fs = cv2.FileStorage(str(calls), cv2.FILE_STORAGE_WRITE)
    fs.startWriteStruct("cases", cv2.FILE_NODE_SEQ)
    for cid, func, args in CASES:
        fs.startWriteStruct("", cv2.FILE_NODE_MAP)
        fs.write("id", cid)
        fs.write("func", func)
        fs.startWriteStruct("args", cv2.FILE_NODE_MAP)
        for k, v in args.items():
            _write_value(fs, k, v)
        fs.endWriteStruct()
        fs.endWriteStruct()
    fs.endWriteStruct()
    fs.release()
    proc = subprocess.run([str(cpp_reference), str(calls), str(results)], capture_output=True,
                          text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    fs = cv2.FileStorage(str(results), cv2.FILE_STORAGE_READ)
    node = fs.getNode("results")
    out = {}
    for i in range(node.size()):
        c = node.at(i)
        cid = c.getNode("id").string()
        if not c.getNode("error").empty():
            out[cid] = c.getNode("error").string()
        else:
            outs, k = [], 0
            while not c.getNode(f"out{k}").empty():
                outs.append(support.canon_node(c.getNode(f"out{k}")))
                k += 1
            out[cid] = outs
    fs.release()
    assert len(out) == len(CASES)
    return out


def test_serialisation_round_trips_exactly(cpp_results):
    """Python -> YAML -> C++ -> YAML -> Python is the identity on doubles (17 significant digits)."""
    args = dict((c[0], c[2]) for c in CASES)["echo"]["values"]
    got = cpp_results["echo"]
    assert len(got) == len(args)
    for i, (a, b) in enumerate(zip(args, got)):
        a = np.asarray(a, np.float64).ravel()
        assert a.shape == b.shape and np.array_equal(a, b), f"value {i}"
        # and bit for bit except the sign of zero: OpenCV's YAML writer prints -0.0 as "0."
        # (the one value the text form does not carry; -0 == 0 in every comparison here)
        zero = a == 0
        assert a[~zero].tobytes() == b[~zero].tobytes(), f"value {i} (bits)"


@pytest.mark.parametrize("case", [c for c in CASES if c[0] != "echo"], ids=lambda c: c[0])
def test_bit_for_bit_equal_to_cpp(rs, api_decl, cpp_results, case):
    cid, func, args = case
    _, structs, _ = api_decl
    want = cpp_results[cid]
    assert cid.startswith("error/") == isinstance(want, str), f"C++: {want}"
    if isinstance(want, str):
        with pytest.raises(rs.error) as info:
            _py_call(rs, func, args)
        # the C++ message from "error: (" on (the file path differs for cv2.resection)
        tail = want[want.index("error: ("):].strip()
        assert tail in str(info.value), f"{str(info.value)!r} lacks {tail!r}"
        return
    got = support.as_tuple(_py_call(rs, func, args), len(want))
    assert isinstance(got, tuple) and len(got) == len(want), f"{len(got)} outputs vs {len(want)} from C++"
    d = support.exact_diff([support.canon(g, structs) for g in got], want)
    assert d is None, d


# =============================================================================================
# Agreement with cv2.solveP3P
# =============================================================================================

def _pose_found(rvecs, tvecs, R, t, tol=1e-6):
    for rv, tv in zip(rvecs, tvecs):
        Rs = support.rodrigues(rv)
        if np.abs(Rs - R).max() < tol and np.abs(np.ravel(tv) - t).max() < tol * max(1, np.abs(t).max()):
            return True
    return False


def test_solveP3P_agrees_with_cv2(rs):
    rng = np.random.default_rng(19920301)
    trials, ours_missed, cv2_missed, cv2_ap3p_missed, both = 300, [], 0, 0, 0
    for i in range(trials):
        p = support.pose_scene(rng, 3)
        n, rvecs, tvecs = rs.solveP3P(p.X, p.uv, p.K, None)
        found = _pose_found(rvecs, tvecs, p.R, p.t)
        if not found:
            ours_missed.append(i)
        m, rv2, tv2 = cv2.solveP3P(p.X, p.uv, p.K, None, flags=cv2.SOLVEPNP_P3P)
        cv2_found = _pose_found(rv2, tv2, p.R, p.t)
        cv2_missed += not cv2_found
        m, rv3, tv3 = cv2.solveP3P(p.X, p.uv, p.K, None, flags=cv2.SOLVEPNP_AP3P)
        cv2_ap3p_missed += not _pose_found(rv3, tv3, p.R, p.t)
        if found and cv2_found:
            both += 1
            # every cv2 solution that reprojects exactly is one of ours too
            for r2, t2 in zip(rv2, tv2):
                proj, _ = cv2.projectPoints(p.X, r2, t2, p.K, None)
                if np.abs(proj.reshape(-1, 2) - p.uv).max() < 1e-6:
                    assert _pose_found(rvecs, tvecs, support.rodrigues(r2), np.ravel(t2), 1e-5), i
    print(f"\n{rs.name}: true pose found in {trials - len(ours_missed)}/{trials}; "
          f"cv2 SOLVEPNP_P3P {trials - cv2_missed}/{trials}, SOLVEPNP_AP3P "
          f"{trials - cv2_ap3p_missed}/{trials}")
    assert not ours_missed, f"true pose missed in instances {ours_missed}"
    assert both > 0.9 * trials  # the comparison compared something


# =============================================================================================
# Bad input raises, never crashes (each case in a child process)
# =============================================================================================

_BAD_RESULTS = {}


def _run_bad_inputs(name):
    if name in _BAD_RESULTS:
        return _BAD_RESULTS[name]
    results, first = {}, 0
    env = dict(os.environ)
    while first < len(bad_inputs.CASES):
        proc = subprocess.run([sys.executable, str(HERE / "bad_inputs.py"), name, str(first)],
                              capture_output=True, text=True, timeout=600, env=env)
        started = None
        for line in proc.stdout.splitlines():
            msg = json.loads(line)
            if "fatal" in msg:
                raise AssertionError(msg["fatal"])
            if msg.get("status") == "start":
                started = msg["i"]
            elif "i" in msg:
                results[msg["id"]] = msg
                started = None
        if proc.returncode == 0:
            break
        if started is None:
            raise AssertionError(f"bad_inputs.py died outside a case: {proc.returncode}\n{proc.stderr[-2000:]}")
        results[bad_inputs.CASES[started][0]] = {"status": "crashed", "returncode": proc.returncode,
                                                 "stderr": proc.stderr[-2000:]}
        first = started + 1
    _BAD_RESULTS[name] = results
    return results


@pytest.mark.parametrize("case", bad_inputs.CASES, ids=[c[0] for c in bad_inputs.CASES])
def test_bad_input_raises(rs, case):
    cid, kind, _ = case
    r = _run_bad_inputs(rs.name)[cid]
    assert r["status"] != "crashed", f"the process died (exit {r['returncode']}):\n{r['stderr']}"
    assert r["status"] == "raised", f"returned instead of raising: {r['repr']} (finite: {r['finite']})"
    if kind == "value":
        assert r["is_error"], f"{r['module']}.{r['type']} instead of {rs.name}'s error: {r['msg']}"
        assert "OpenCV" in r["msg"] and "error: (" in r["msg"], r["msg"]
    else:
        assert r["is_error"] or r["is_type_error"], f"{r['module']}.{r['type']}: {r['msg']}"
        assert r["type"] not in ("SystemError",), r["msg"]


# =============================================================================================
# The GIL is released inside the solvers
# =============================================================================================

def test_threads_give_the_serial_results(rs, api_decl):
    _, structs, _ = api_decl
    rng = np.random.default_rng(31)
    scenes = [support.pose_scene(rng, 150, noise=0.5, outlier_frac=0.4) for _ in range(8)]
    pairs = [support.stereo_scene(rng, 120, noise=0.4, outlier_frac=0.3) for _ in range(4)]

    def job(k):
        if k < len(scenes):
            s = scenes[k]
            return rs.solvePnPRansac(s.X, s.uv, s.K, None, params=rs.make("RansacParams", seed=k))
        s = pairs[k - len(scenes)]
        return rs.findRelativeOrientation(s.uv1, s.uv2, s.K1, None, s.K2, None,
                                          params=rs.make("RansacParams", seed=k, threshold=1.5))

    jobs = list(range(len(scenes) + len(pairs)))
    serial = [support.canon(job(k), structs) for k in jobs]
    results = {}

    def worker(ks):
        for _ in range(3):
            for k in ks:
                results.setdefault(k, []).append(support.canon(job(k), structs))

    threads = [threading.Thread(target=worker, args=(jobs[i::4],)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for k in jobs:
        assert len(results[k]) == 3
        for r in results[k]:
            d = support.exact_diff(r, serial[k])
            assert d is None, f"job {k}: {d}"


def test_python_thread_runs_during_a_long_call(rs):
    """While one long solver call runs, a pure-Python thread keeps counting: it must tick in the
    middle half of the call (impossible if the call held the GIL). No timing threshold."""
    rng = np.random.default_rng(37)
    s = support.stereo_scene(rng, 3000, noise=0.5, outlier_frac=0.6)
    P = rs.make("RansacParams", seed=1, threshold=1.0, confidence=0.999999, maxIterations=3000)
    stop, ticks, started = threading.Event(), [], threading.Event()

    def spin():
        started.set()
        while not stop.is_set():
            ticks.append(time.perf_counter())

    old = sys.getswitchinterval()
    sys.setswitchinterval(0.001)
    try:
        th = threading.Thread(target=spin)
        th.start()
        started.wait()
        t0 = time.perf_counter()
        ok = rs.findRelativeOrientation(s.uv1, s.uv2, s.K1, None, s.K2, None, params=P)[0]
        t1 = time.perf_counter()
        stop.set()
        th.join()
    finally:
        sys.setswitchinterval(old)
    assert ok
    lo, hi = t0 + 0.25 * (t1 - t0), t0 + 0.75 * (t1 - t0)
    inside = sum(lo < t < hi for t in ticks)
    assert inside > 0, f"no Python tick during the middle of a {t1 - t0:.3f} s call"


# =============================================================================================
# Documentation: docstrings carry the Doxygen @brief, the .pyi stub exists and parses
# =============================================================================================

def _doc_cases():
    """(python name, the @brief its docstring must carry): the declaration's own @brief, or for an
    @overload block under the same Python name the brief of the first declaration (cv2 joins the
    docs of overloads in one docstring)."""
    functions, _, _ = support.parse_headers()
    out = {}
    for f in functions:
        if f.own_brief:
            out.setdefault(f.py_name, f.own_brief)
    for f in functions:
        out.setdefault(f.py_name, "")  # a renamed @overload without a brief: fails below
    return sorted(out.items())


@pytest.mark.parametrize("name,brief", _doc_cases(), ids=[n for n, _ in _doc_cases()])
def test_docstring_carries_the_doxygen_brief(rs, name, brief):
    doc = getattr(rs.mod, name).__doc__ or ""
    assert brief, f"{name}: its header block has no @brief (a renamed @overload needs its own)"
    assert support.contains_words(doc, brief), f"{name}: docstring lacks {brief!r}:\n{doc[:400]}"


def test_help_shows_the_cpp_docs(rs):
    import pydoc
    text = pydoc.render_doc(rs.mod.solveP3P, renderer=pydoc.plaintext)
    assert support.contains_words(text, "Perspective-three-point pose by the Zeng-Wang closed form")
    assert "objectPoints" in text and "rvecs" in text


def _stub_path(mod):
    f = Path(mod.__file__)
    candidates = [f.with_name("__init__.pyi")] if f.name.startswith("__init__") else []
    candidates += [f.with_suffix(".pyi"), f.parent / (f.name.split(".")[0] + ".pyi")]
    for c in candidates:
        if c.is_file():
            return c
    return None


def test_stub_exists_and_parses(rs, api_decl):
    if rs.is_cv2:
        pytest.skip("OpenCV 4.6's generator writes no .pyi stubs")
    functions, structs, enums = api_decl
    stub = _stub_path(rs.mod)
    assert stub is not None, f"no .pyi next to {rs.mod.__file__}"
    tree = ast.parse(stub.read_text(), filename=str(stub))
    defs, classes, names = set(), {}, set()
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef):
            defs.add(node.name)
        elif isinstance(node, ast.ClassDef):
            classes[node.name] = {n.target.id for n in node.body
                                  if isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name)}
            classes[node.name] |= {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
        elif isinstance(node, ast.Assign):
            names |= {t.id for t in node.targets if isinstance(t, ast.Name)}
    missing = [f.py_name for f in functions if f.py_name not in defs]
    assert not missing, f"{stub}: no def for {missing}"
    for name, s in structs.items():
        assert name in classes, f"{stub}: no class {name}"
        lacking = [fld for _, fld in s.fields if fld not in classes[name]]
        assert not lacking, f"{stub}: {name} lacks {lacking}"
    assert not [e for e in enums if e not in names], "enum constants missing from the stub"
