# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
"""The bundle adjustment's camera model from Python (bundle.hpp).

The conversions between the interior orientation (Brown's model of Hattori & Seki eq. 36) and
OpenCV's camera model, called with cv2's calling convention and checked against numpy: eq. 36
written out here, the exact conversion without distortion, the first-order conversion of small
coefficients (k1 = -K1 c^2, k2 = -K2 c^4, p1 = P2 c, p2 = -P1 c; test/test_bundle_camera.cpp
derives it), cv2.projectPoints and cv2.undistortPoints with the fitted model against eq. 36, round
trips, and bad input (the module's error class, the field and the value in the message). The
structs, their fields and the enum constants of the header; adjustBundle's outputs in cv2's order
and its errors on bad input.
"""

import math

import numpy as np
import pytest

import support

cv2 = pytest.importorskip("cv2")

PIXEL = 0.0031925  # mm, the DBAT-like consumer camera


def _consumer(rs, **kw):
    """A consumer camera like DBAT's example: 2272 x 1704 px of 3.1925 um, c = 7.3 mm."""
    fields = dict(imageSize=(2272, 1704), pixelSize=(PIXEL, PIXEL), c=7.3, x0=0.041, y0=-0.027,
                  K1=3e-3, K2=-1e-4, P1=1.2e-5, P2=-0.8e-5)
    fields.update(kw)
    return rs.make("InteriorOrientation", **fields)


def _metric(rs, **kw):
    """The metric camera of Table 2 (23 cm format as 9200 x 9200 px of 25 um)."""
    fields = dict(imageSize=(9200, 9200), pixelSize=(0.025, 0.025), c=249.575, x0=-0.076,
                  y0=-0.341, K1=-0.373e-7, K2=-0.136e-12, P1=0.609e-6, P2=-0.291e-6)
    fields.update(kw)
    return rs.make("InteriorOrientation", **fields)


def _units(io):
    px = np.array(io.pixelSize, float)
    return np.ones(2) if not px.any() else px


def _pixels(size, nx=57, ny=43):
    """A grid of measured pixels over the image, corners included (not the library's 41 x 31)."""
    u, v = np.meshgrid(np.linspace(0, size[0], nx), np.linspace(0, size[1], ny))
    return np.column_stack([u.ravel(), v.ravel()])


def _eq36(io, uv):
    """Eq. 36 (with K3, B1, B2) of measured pixels: the corrected photogrammetric coordinates."""
    px = _units(io)
    x = (uv[:, 0] - io.imageSize[0] / 2) * px[0] - io.x0
    y = -(uv[:, 1] - io.imageSize[1] / 2) * px[1] - io.y0
    r2 = x * x + y * y
    d = io.K1 * r2 + io.K2 * r2 ** 2 + io.K3 * r2 ** 3
    xc = x + x * d + io.P1 * (r2 + 2 * x * x) + 2 * io.P2 * x * y + io.B1 * x + io.B2 * y
    yc = y + y * d + 2 * io.P1 * x * y + io.P2 * (r2 + 2 * y * y)
    return xc, yc


def _ideal_normalised(io, uv):
    """OpenCV's normalised ideal coordinates (y down) of measured pixels under eq. 36."""
    xc, yc = _eq36(io, uv)
    return np.column_stack([xc / io.c, -yc / io.c])


def _project(n, K, d):
    rays = np.column_stack([n, np.ones(len(n))])
    out, _ = cv2.projectPoints(rays, np.zeros(3), np.zeros(3), K, d)
    return out.reshape(-1, 2)


def _through_K(n, K):
    return np.column_stack([K[0, 0] * n[:, 0] + K[0, 1] * n[:, 1] + K[0, 2],
                            K[1, 1] * n[:, 1] + K[1, 2]])


def _half_diagonal(io):
    px = _units(io)
    return 0.5 * math.hypot(io.imageSize[0] * px[0], io.imageSize[1] * px[1])


# ---- the API of the header -----------------------------------------------------------------------

def test_enum_constants(rs):
    bits = [rs.INTERIOR_C, rs.INTERIOR_X0, rs.INTERIOR_Y0, rs.INTERIOR_K1, rs.INTERIOR_K2,
            rs.INTERIOR_K3, rs.INTERIOR_P1, rs.INTERIOR_P2, rs.INTERIOR_B1, rs.INTERIOR_B2]
    assert bits == [1 << k for k in range(10)]
    assert rs.INTERIOR_NONE == 0
    assert rs.INTERIOR_PAPER == (rs.INTERIOR_C | rs.INTERIOR_X0 | rs.INTERIOR_Y0 | rs.INTERIOR_K1
                                 | rs.INTERIOR_K2 | rs.INTERIOR_P1 | rs.INTERIOR_P2)
    assert rs.INTERIOR_ALL == 1023
    assert (rs.BUNDLE_DATUM_AUTO, rs.BUNDLE_DATUM_CONTROL, rs.BUNDLE_DATUM_MINIMAL,
            rs.BUNDLE_DATUM_FREE) == (-1, 0, 1, 2)
    assert (rs.BUNDLE_LOSS_NONE, rs.BUNDLE_LOSS_HUBER, rs.BUNDLE_LOSS_CAUCHY) == (0, 1, 2)
    assert (rs.BUNDLE_SOLVER_AUTO, rs.BUNDLE_SOLVER_DENSE_SCHUR,
            rs.BUNDLE_SOLVER_SPARSE_SCHUR) == (0, 1, 2)


@pytest.mark.parametrize("name", ["InteriorOrientation", "BundleOptions", "BundleImage",
                                  "BundleReport"])
def test_struct_fields_round_trip(rs, api_decl, name):
    """Every field of the header, written and read back with its Python type."""
    _, structs, _ = api_decl
    obj = rs.struct_class(name)()
    values = {"double": 0.375, "int": 7, "bool": True, "Size": (640, 480), "Vec2d": (0.25, 0.5),
              "Vec3d": (1.5, -2.5, 3.5), "Vec3i": (4, -5, 6), "std::string": "a b",
              "std::vector<int>": [3, 1, 2], "std::vector<double>": [0.5, -1.25],
              "std::vector<std::string>": ("x", "y z"),
              "Matx33d": np.arange(9.0).reshape(3, 3)}
    for ctype, field in structs[name].fields:
        assert hasattr(obj, field), f"{name}.{field}"
        if ctype == "std::vector<InteriorOrientation>":
            items = [rs.make("InteriorOrientation", c=k + 1.0) for k in range(3)]
            setattr(obj, field, items)
            back = getattr(obj, field)
            assert isinstance(back, tuple) and [i.c for i in back] == [1.0, 2.0, 3.0]
            continue
        assert ctype in values, f"{name}.{field}: no test value for {ctype}"
        setattr(obj, field, values[ctype])
        back = getattr(obj, field)
        if ctype in ("Matx33d", "std::vector<int>", "std::vector<double>"):
            assert np.array_equal(np.asarray(back), values[ctype]), f"{name}.{field}"
        else:
            assert back == values[ctype], f"{name}.{field}"
            assert type(back) is type(values[ctype]) or isinstance(back, tuple), f"{name}.{field}"
    if not rs.is_cv2:
        text = repr(obj)
        assert all(f"{field}=" in text for _, field in structs[name].fields), text


def test_defaults(rs):
    io = rs.struct_class("InteriorOrientation")()
    assert tuple(io.imageSize) == (0, 0) and tuple(io.pixelSize) == (0.0, 0.0)
    for f in ("c", "x0", "y0", "K1", "K2", "K3", "P1", "P2", "B1", "B2"):
        assert getattr(io, f) == 0.0, f
    o = rs.struct_class("BundleOptions")()
    assert o.datum == rs.BUNDLE_DATUM_AUTO
    assert tuple(o.minimalPoints) == (-1, -1, -1)


# ---- interiorToOpenCV ---------------------------------------------------------------------------

def test_zero_distortion_is_exact(rs):
    for io in (_consumer(rs, K1=0.0, K2=0.0, P1=0.0, P2=0.0),
               _metric(rs, K1=0.0, K2=0.0, P1=0.0, P2=0.0),
               _consumer(rs, K1=0.0, K2=0.0, P1=0.0, P2=0.0, pixelSize=(PIXEL, 0.0033))):
        rms, K, d = rs.interiorToOpenCV(io)
        assert isinstance(rms, float) and rms < 1e-9
        assert isinstance(K, np.ndarray) and K.shape == (3, 3) and K.dtype == np.float64
        assert isinstance(d, np.ndarray) and d.shape == (1, 5) and d.dtype == np.float64
        px = _units(io)
        W, H = io.imageSize
        expect = np.array([[io.c / px[0], 0, W / 2 + io.x0 / px[0]],
                           [0, io.c / px[1], H / 2 - io.y0 / px[1]], [0, 0, 1]])
        assert np.allclose(K, expect, rtol=1e-12, atol=1e-9)
        assert np.abs(d).max() < 1e-12


def test_outputs_into_given_arrays(rs):
    """cv2's output convention: a pre-allocated array of the right size and type is filled."""
    K0, d0 = np.zeros((3, 3)), np.zeros((1, 5))
    rms, K, d = rs.interiorToOpenCV(_consumer(rs), K0, d0)
    assert K is K0 and d is d0
    rms2, K2, d2 = rs.interiorToOpenCV(io=_consumer(rs))
    assert rms == rms2 and np.array_equal(K, K2) and np.array_equal(d, d2)


@pytest.mark.parametrize("camera", ["consumer", "metric"])
def test_small_distortion_first_order(rs, camera):
    """k1 = -K1 c^2, k2 = -K2 c^4, k3 = -K3 c^6, p1 = P2 c, p2 = -P1 c, to a relative error of
    O(eps) (the neglected terms are products of two coefficients): within 10 eps, and ~10x smaller
    for a 10x smaller eps."""
    base = _consumer(rs) if camera == "consumer" else _metric(rs)
    s, c = _half_diagonal(base), base.c
    previous = None
    for eps in (1e-3, 1e-4, 1e-5):
        io = (_consumer if camera == "consumer" else _metric)(
            rs, K1=eps / s ** 2, K2=-0.5 * eps / s ** 4, K3=0.4 * eps / s ** 6, P1=0.3 * eps / s,
            P2=-0.2 * eps / s)
        _, _, d = rs.interiorToOpenCV(io)
        k1, k2, p1, p2, k3 = d.ravel()
        expect = np.array([-io.K1 * c ** 2, -io.K2 * c ** 4, io.P2 * c, -io.P1 * c, -io.K3 * c ** 6])
        rel = np.abs(np.array([k1, k2, p1, p2, k3]) / expect - 1).max()
        assert rel < 10 * eps, (eps, rel)
        if previous is not None:
            assert rel < 0.2 * previous, (eps, rel, previous)
        previous = rel


@pytest.mark.parametrize("camera,max_rms", [("consumer", 0.1), ("metric", 1e-3)])
def test_opencv_functions_follow_eq36(rs, camera, max_rms):
    """Pixels corrected by eq. 36 and distorted by cv2.projectPoints come back to the measured
    pixels within the returned RMS; cv2.undistortPoints gives eq. 36's ideal points."""
    io = _consumer(rs) if camera == "consumer" else _metric(rs)
    rms, K, d = rs.interiorToOpenCV(io)
    assert 0 < rms < max_rms
    uv = _pixels(io.imageSize)
    ideal = _ideal_normalised(io, uv)
    # the misfit is largest in the corners (7-10 times the RMS there: test_bundle_camera.cpp)
    e = np.linalg.norm(_project(ideal, K, d) - uv, axis=1)
    assert math.sqrt((e ** 2).mean()) < 1.5 * rms and e.max() < 15 * rms
    crit = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-15)
    n = cv2.undistortPointsIter(uv.reshape(-1, 1, 2), K, d, None, None, crit).reshape(-1, 2)
    e = np.linalg.norm(_through_K(n, K) - _through_K(ideal, K), axis=1)
    assert math.sqrt((e ** 2).mean()) < 1.5 * rms and e.max() < 15 * rms


def test_round_trip_through_opencv(rs):
    for io in (_consumer(rs), _metric(rs)):
        rms, K, d = rs.interiorToOpenCV(io)
        rms2, back = rs.interiorFromOpenCV(K, d, io.imageSize, io.pixelSize)
        assert isinstance(back, rs.struct_class("InteriorOrientation"))
        assert tuple(back.imageSize) == tuple(io.imageSize)
        assert back.c == pytest.approx(io.c, rel=1e-12)
        assert back.x0 == pytest.approx(io.x0, abs=1e-12 * io.c)
        assert back.y0 == pytest.approx(io.y0, abs=1e-12 * io.c)
        assert abs(back.B1) < 1e-15 and abs(back.B2) < 1e-15
        # eq. 36 of the result against the original, in pixels: within the fits' RMS
        uv = _pixels(io.imageSize)
        a, b = np.column_stack(_eq36(io, uv)), np.column_stack(_eq36(back, uv))
        diff = np.sqrt((((a - b) / _units(io)) ** 2).sum(1).mean())
        assert diff < 3 * (rms + rms2), (diff, rms, rms2)


def test_from_opencv_in_pixels(rs):
    """An OpenCV calibration in pixel units (pixelSize (0, 0)): c in pixels, the signs of the
    first-order conversion."""
    K = np.array([[1180.0, 0, 655.5], [0, 1180.0, 361.25], [0, 0, 1]])
    d = np.array([-0.21, 0.09, 4e-4, -2.5e-4, -0.015])
    rms, io = rs.interiorFromOpenCV(K, d, (1280, 720), (0.0, 0.0))
    assert rms < 0.5
    assert io.c == pytest.approx(1180.0) and io.x0 == pytest.approx(15.5)
    assert io.y0 == pytest.approx(-1.25)
    # K1 = -k1 / c^2 > 0 (a barrel lens: eq. 36 moves the points outwards), P1 = -p2 / c,
    # P2 = p1 / c, to within the higher orders
    assert io.K1 == pytest.approx(0.21 / io.c ** 2, rel=0.3)
    assert io.P1 == pytest.approx(2.5e-4 / io.c, rel=0.3)
    assert io.P2 == pytest.approx(4e-4 / io.c, rel=0.3)
    rms2, K2, d2 = rs.interiorToOpenCV(io)
    assert np.allclose(K2, K, rtol=1e-12, atol=1e-9)
    uv = _pixels((1280, 720))
    crit = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-15)
    n = cv2.undistortPointsIter(uv.reshape(-1, 1, 2), K, d, None, None, crit).reshape(-1, 2)
    e = np.linalg.norm(_project(n, K2, d2) - _project(n, K, d), axis=1)
    assert math.sqrt((e ** 2).mean()) < 3 * (rms + rms2)


def test_interior_from_block_camera(rs):
    cam = rs.make("BlockCamera", imageSize=(2272, 1704), pixelSize=(PIXEL, PIXEL),
                  principalDistance=7.3)
    io = rs.interiorFromBlockCamera(cam)
    assert isinstance(io, rs.struct_class("InteriorOrientation"))
    assert tuple(io.imageSize) == (2272, 1704) and io.c == 7.3 and io.x0 == 0 and io.y0 == 0
    cam.principalPoint = (1150.5, 840.25)
    io = rs.interiorFromBlockCamera(camera=cam)
    assert io.x0 == pytest.approx((1150.5 - 1136) * PIXEL, abs=1e-15)
    assert io.y0 == pytest.approx(-(840.25 - 852) * PIXEL, abs=1e-15)
    _, K, d = rs.interiorToOpenCV(io)
    assert K[0, 2] == pytest.approx(1150.5) and K[1, 2] == pytest.approx(840.25)
    assert np.abs(d).max() < 1e-12  # no distortion, up to the rounding of the fit


# ---- bad input ---------------------------------------------------------------------------------

@pytest.mark.parametrize("field,value,fragment", [
    ("imageSize", (0, 1704), "io.imageSize = 0 x 1704"),
    ("imageSize", (2272, -5), "io.imageSize = 2272 x -5"),
    ("c", 0.0, "io.c = 0"),
    ("c", -7.3, "io.c = -7.3"),
    ("c", math.nan, "io.c = nan"),
    ("x0", math.inf, "io.x0 = inf"),
    ("K1", math.nan, "io.K1 = nan"),
    ("K2", -math.inf, "io.K2 = -inf"),
    ("P2", math.nan, "io.P2 = nan"),
    ("B1", -1.0, "io.B1 = -1"),
    ("pixelSize", (-PIXEL, PIXEL), "io.pixelSize = (-0.0031925, 0.0031925)"),
    ("pixelSize", (0.0, PIXEL), "io.pixelSize = (0, 0.0031925)"),
    ("pixelSize", (math.nan, PIXEL), "io.pixelSize = (nan, 0.0031925)"),
])
def test_bad_interior_names_the_field(rs, field, value, fragment):
    io = _consumer(rs)
    setattr(io, field, value)
    with pytest.raises(rs.error) as info:
        rs.interiorToOpenCV(io)
    assert fragment in str(info.value), str(info.value)
    assert info.value.code == cv2.Error.StsBadArg


def test_bad_opencv_model(rs):
    K = np.array([[2286.6, 0, 1148.8], [0, 2286.6, 860.5], [0, 0, 1]])
    d = np.array([-0.1, 0.05, 1e-4, -1e-4, 0.0])
    with pytest.raises(rs.error, match="imageSize = 0 x 1704"):
        rs.interiorFromOpenCV(K, d, (0, 1704), (PIXEL, PIXEL))
    with pytest.raises(rs.error, match=r"pixelSize = \(-1, 0.003\)"):
        rs.interiorFromOpenCV(K, d, (2272, 1704), (-1.0, 0.003))
    with pytest.raises(rs.error, match="cameraMatrix"):
        rs.interiorFromOpenCV(np.eye(2), d, (2272, 1704), (PIXEL, PIXEL))
    with pytest.raises(rs.error, match="distCoeffs has 3 elements"):
        rs.interiorFromOpenCV(K, d[:3], (2272, 1704), (PIXEL, PIXEL))
    # wrong argument types: cv2's conversion errors (an overload per UMat variant: rs.error)
    with pytest.raises((TypeError, rs.error), match="imageSize"):
        rs.interiorFromOpenCV(K, d, "size", (PIXEL, PIXEL))
    with pytest.raises((TypeError, rs.error), match="InteriorOrientation"):
        rs.interiorToOpenCV(K)  # not an InteriorOrientation


# ---- adjustBundle: the binding ------------------------------------------------------------------

@pytest.fixture(scope="module")
def small_block():
    rng = np.random.default_rng(5)
    return support.block_scene(rng, cameras=6, points=30)


def _block_inputs(rs, b):
    cam = rs.make("BlockCamera", imageSize=b.size, principalDistance=float(b.K[0, 0]))
    _, images, ids, X, _, _ = rs.orientBlock(b.observations, [cam], None)
    return [rs.interiorFromBlockCamera(cam)], images, ids, X


def test_adjust_bundle_bad_input(rs, small_block):
    cameras, images, ids, X = _block_inputs(rs, small_block)
    obs = small_block.observations
    with pytest.raises(rs.error, match="observations"):
        rs.adjustBundle(np.zeros((0, 4)), cameras, None, images, ids, X)
    with pytest.raises(rs.error, match="cameras"):
        rs.adjustBundle(obs, [], None, images, ids, X)
    with pytest.raises(rs.error, match="approximations"):
        rs.adjustBundle(obs, cameras, None, [], ids, X)
    bad = rs.make("InteriorOrientation", imageSize=cameras[0].imageSize, c=0.0)
    with pytest.raises(rs.error, match=r"cameras\[0\].c = 0"):
        rs.adjustBundle(obs, [bad], None, images, ids, X)
    with pytest.raises((TypeError, rs.error), match="cameras"):
        rs.adjustBundle(obs, cameras[0], None, images, ids, X)  # not a sequence of cameras


def test_adjust_bundle_outputs_in_cv2_order(rs, small_block):
    """retval, calibrated, images, adjustedPointIds, adjustedPoints, pointSigmas, report."""
    cameras, images, ids, X = _block_inputs(rs, small_block)
    opts = rs.make("BundleOptions", calibrate=rs.INTERIOR_NONE)
    out = rs.adjustBundle(small_block.observations, cameras, None, images, ids, X, options=opts)
    assert len(out) == 7
    sigma0, calibrated, adjusted, pids, points, sigmas, report = out
    assert isinstance(sigma0, float) and sigma0 == report.sigma0
    assert isinstance(calibrated, tuple) and len(calibrated) == 1
    assert isinstance(calibrated[0], rs.struct_class("InteriorOrientation"))
    assert calibrated[0].c == cameras[0].c  # held fixed
    assert isinstance(adjusted, tuple) and len(adjusted) == 6
    assert all(isinstance(i, rs.struct_class("BundleImage")) for i in adjusted)
    assert isinstance(report, rs.struct_class("BundleReport"))
    assert pids.dtype == np.int32 and points.dtype == np.float64 and sigmas.dtype == np.float64
    assert len(pids.ravel()) == len(points) == len(sigmas) and points.shape[1] == 3
    assert report.rmsError < 1e-3  # a noise-free block


def test_identical_calls_agree(rs, small_block):
    """Two identical calls give the same adjustment bit for bit; the standard deviations (Ceres'
    covariance, whose rounding is not reproducible from call to call) to 1e-9 relative."""
    cameras, images, ids, X = _block_inputs(rs, small_block)
    opts = rs.make("BundleOptions", calibrate=rs.INTERIOR_C)
    a = rs.adjustBundle(small_block.observations, cameras, None, images, ids, X, options=opts)
    b = rs.adjustBundle(small_block.observations, cameras, None, images, ids, X, options=opts)
    assert a[0] == b[0] and a[1][0].c == b[1][0].c
    assert np.array_equal(a[4], b[4]) and np.allclose(a[5], b[5], rtol=1e-9, atol=0)
    for u, v in zip(a[2], b[2]):
        assert np.array_equal(np.asarray(u.R), np.asarray(v.R)) and u.centre == v.centre
        assert np.allclose(u.centreSigma, v.centreSigma, rtol=1e-9, atol=0)
        assert np.allclose(u.anglesSigma, v.anglesSigma, rtol=1e-9, atol=0)


def test_bundle_files(rs, small_block, tmp_path):
    """writeBundleResult: cv2.FileStorage reads back the camera in both forms and the points;
    writeBundleColmap: one OPENCV / FULL_OPENCV camera with interiorToOpenCV's values."""
    cameras, images, ids, X = _block_inputs(rs, small_block)
    opts = rs.make("BundleOptions", calibrate=rs.INTERIOR_C | rs.INTERIOR_K1)
    sigma0, cal, adj, pids, points, sigmas, report = rs.adjustBundle(
        small_block.observations, cameras, None, images, ids, X, options=opts)
    names = [f"p{i}.jpg" for i in range(len(adj))]
    path = str(tmp_path / "bundle.yml")
    rs.writeBundleResult(path, names, cal, adj, pids, points, sigmas, report)
    fs = cv2.FileStorage(path, cv2.FILE_STORAGE_READ)
    cam = fs.getNode("cameras").at(0)
    assert cam.getNode("c").real() == cal[0].c
    _, K, d = rs.interiorToOpenCV(cal[0])
    assert np.array_equal(cam.getNode("camera_matrix").mat(), K)
    assert np.array_equal(cam.getNode("dist_coeffs").mat(), d)
    table = fs.getNode("points").mat()
    assert np.array_equal(table[:, 1:4], points) and np.array_equal(table[:, 4:7], sigmas)
    assert np.array_equal(table[:, 7], report.pointRays)
    assert np.array_equal(table[:, 8], report.pointRms)
    assert fs.getNode("report").getNode("sigma0_px").real() == sigma0
    fs.release()
    rs.writeBundleColmap(str(tmp_path / "colmap"), small_block.observations, cal, names, adj, pids,
                         points)
    lines = [s for s in (tmp_path / "colmap" / "cameras.txt").read_text().splitlines()
             if not s.startswith("#")]
    fields = lines[0].split()
    assert len(lines) == 1 and fields[1] in ("OPENCV", "FULL_OPENCV")
    assert float(fields[4]) == pytest.approx(K[0, 0], rel=1e-15)
    assert float(fields[8]) == pytest.approx(d[0, 0], rel=1e-15, abs=1e-300)


def test_large_free_network_reports_why_no_precisions(rs):
    """A free network above 1500 unknowns: adjusted, but no standard deviations (its dense
    pseudo-inverse grows as the cube of the unknowns), and the report says what to do instead."""
    rng = np.random.default_rng(5)
    b = support.block_scene(rng, cameras=10, points=520)
    cameras, images, ids, X = _block_inputs(rs, b)
    opts = rs.make("BundleOptions", calibrate=rs.INTERIOR_C)
    out = rs.adjustBundle(b.observations, cameras, None, images, ids, X, options=opts)
    report = out[6]
    assert report.datum == rs.BUNDLE_DATUM_FREE and report.unknowns > 1500
    assert report.converged and not report.precisionsComputed
    assert "BUNDLE_DATUM_MINIMAL" in report.message and "1500" in report.message
    assert not np.asarray(out[5]).any()  # point sigmas zero, as documented
    opts.datum = rs.BUNDLE_DATUM_MINIMAL
    assert rs.adjustBundle(b.observations, cameras, None, images, ids, X,
                           options=opts)[6].precisionsComputed
