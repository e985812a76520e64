# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
"""The block stage from Python (absolute_orientation.hpp, angles.hpp, block.hpp, block_io.hpp).

Every function is called with cv2's calling convention and checked against a known truth: a
random similarity recovered (and cv2.estimateAffine3D's Umeyama fit), rotations rebuilt from
elementary matrices by numpy, a synthetic block projected by cv2.projectPoints whose orientation
is recovered up to the datum similarity, files read back, the real DBAT calibration block. Bad
input raises the module's error class with the message of the C++ exception.
"""

import math
from pathlib import Path

import numpy as np
import pytest

import support

cv2 = pytest.importorskip("cv2")

DBAT_BLOCK = support.REPO.parent / "shared" / "data" / "dbat_camcal" / "camcal_observations.yml"
F = np.diag([1.0, -1.0, -1.0])


def _similarity(rng, n, scale=2.5):
    R = support.random_rotation(rng)
    t = rng.uniform(-100, 100, 3)
    model = rng.uniform(-3, 3, (n, 3))
    return model, scale * model @ R.T + t, R, t, scale


def _umeyama(src, dst):
    """Least-squares similarity dst ~ s R src + t (numpy, Umeyama 1991)."""
    ms, md = src.mean(0), dst.mean(0)
    a, b = src - ms, dst - md
    U, S, Vt = np.linalg.svd(b.T @ a / len(src))
    D = np.diag([1, 1, np.sign(np.linalg.det(U @ Vt))])
    R = U @ D @ Vt
    s = np.trace(np.diag(S) @ D) / (a ** 2).sum(1).mean()
    return s, R, md - s * R @ ms


# ---- absolute orientation ----------------------------------------------------------------------

def test_estimate_similarity_recovers_a_random_similarity(rs):
    rng = np.random.default_rng(24)
    for _ in range(20):
        model, obj, R, t, s = _similarity(rng, 12, rng.uniform(0.1, 10))
        ok, Re, te, se = rs.estimateSimilarity3D(model, obj)
        assert ok is True
        assert isinstance(Re, np.ndarray) and Re.shape == (3, 3)
        assert isinstance(te, tuple) and len(te) == 3 and isinstance(se, float)
        assert np.abs(Re - R).max() < 1e-12
        assert np.abs(np.array(te) - t).max() < 1e-10 and abs(se - s) < 1e-12 * s
        # CV_32F points too, and cv2's own Umeyama fit of the same sets
        ok32, R32, _, s32 = rs.estimateSimilarity3D(model.astype(np.float32), obj.astype(np.float32))
        assert ok32 and np.abs(R32 - R).max() < 1e-4 and abs(s32 - s) < 1e-4 * s
        T, cs = cv2.estimateAffine3D(model, obj, force_rotation=True)  # T = [R | t]
        assert abs(cs - se) < 1e-9 * s and np.abs(T[:, :3] - Re).max() < 1e-9
        assert np.abs(T[:, 3] - te).max() < 1e-8


def test_similarity_report_and_scale_methods(rs):
    rng = np.random.default_rng(25)
    model, obj, R, t, s = _similarity(rng, 30)
    obj = obj + rng.normal(0, 0.01, obj.shape)
    w = rng.uniform(0.5, 2.0, 30)
    ok, Re, te, se, rep = rs.estimateSimilarity3DWithReport(model, obj, None,
                                                            rs.SIMILARITY_SCALE_LEAST_SQUARES)
    assert ok and type(rep).__name__.endswith("SimilarityReport")
    res = np.linalg.norm(obj - (se * model @ Re.T + np.array(te)), axis=1)
    assert np.abs(np.asarray(rep.residuals) - res).max() < 1e-12
    assert abs(rep.rmsError - math.sqrt((res ** 2).mean())) < 1e-12
    assert not rep.reflection and rep.reflectionRmsError > 10 * rep.rmsError
    su, Ru, tu = _umeyama(model, obj)
    assert abs(se - su) < 1e-12 * su and np.abs(Re - Ru).max() < 1e-12
    # eq. 25 scale: the ratio of the RMS spreads; fixed: 1
    _, _, _, s25 = rs.estimateSimilarity3D(model, obj, scaleMethod=rs.SIMILARITY_SCALE_RMS_RATIO)
    spread = lambda a: math.sqrt(((a - a.mean(0)) ** 2).sum(1).mean())  # noqa: E731
    assert abs(s25 - spread(obj) / spread(model)) < 1e-12 * s25
    assert rs.estimateSimilarity3D(model, obj, scaleMethod=rs.SIMILARITY_SCALE_FIXED)[3] == 1.0
    # weights: the weighted Umeyama fit (a zero weight drops the point)
    w[3] = 0.0
    _, Rw, _, sw = rs.estimateSimilarity3D(model, obj, weights=w)
    _, Rn, _, sn = rs.estimateSimilarity3D(np.delete(model, 3, 0), np.delete(obj, 3, 0),
                                           weights=np.delete(w, 3))
    assert abs(sw - sn) < 1e-12 * sn and np.abs(Rw - Rn).max() < 1e-12
    # a mirrored model is diagnosed
    _, _, _, _, mrep = rs.estimateSimilarity3DWithReport(model * [1, 1, -1], obj, None, 0)
    assert mrep.reflection and mrep.reflectionRmsError < 0.5 * mrep.rmsError


def test_similarity_ransac_finds_the_inliers(rs):
    rng = np.random.default_rng(26)
    model, obj, R, t, s = _similarity(rng, 50)
    bad = rng.choice(50, 10, replace=False)
    obj[bad] += rng.uniform(5, 20, (10, 3)) * rng.choice([-1, 1], (10, 3))
    params = rs.make("RansacParams", threshold=0.01, seed=7)
    ok, Re, te, se, inliers = rs.estimateSimilarity3DRansac(model, obj, params=params)
    assert ok and np.array_equal(np.ravel(inliers), np.setdiff1d(np.arange(50), bad))
    assert np.abs(Re - R).max() < 1e-12 and abs(se - s) < 1e-12 * s
    # the overload with both reports: params and scaleMethod positional (cv2 overload order)
    out = rs.estimateSimilarity3DRansac(model, obj, params, rs.SIMILARITY_SCALE_LEAST_SQUARES)
    assert len(out) == 7
    ok2, R2, _, s2, in2, rep, rrep = out
    assert ok2 and np.array_equal(np.ravel(in2), np.ravel(inliers)) and np.array_equal(R2, Re)
    assert rrep.inlierCount == 40 and rrep.success and len(rep.residuals) == 50
    assert np.all(np.asarray(rep.residuals)[bad] > 1.0)


def test_similarity_bad_input_raises_the_cpp_message(rs):
    with pytest.raises(rs.error) as e:
        rs.estimateSimilarity3D(np.zeros((2, 3)), np.zeros((2, 3)))
    assert "absolute_orientation" in e.value.file and "3 point pairs" in e.value.msg
    assert "2 were given" in e.value.msg and e.value.msg in str(e.value)
    with pytest.raises(rs.error) as e:
        rs.estimateSimilarity3D(np.ones((4, 3)), np.ones((4, 3)), scaleMethod=7)
    assert "scaleMethod" in e.value.msg and "7" in e.value.msg
    # a degenerate set is not an error: false, R = I, t = 0, scale = 0
    ok, R, t, s = rs.estimateSimilarity3D(np.ones((4, 3)), np.ones((4, 3)))
    assert ok is False and np.array_equal(R, np.eye(3)) and t == (0.0, 0.0, 0.0) and s == 0.0


# ---- angles ------------------------------------------------------------------------------------

def _rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _elementary(angles, order):
    """M of angles.hpp: passive elementary matrices [omega] = Rx(-omega), ... in the order."""
    o, p, k = (_rx(-angles[0]), _ry(-angles[1]), _rz(-angles[2]))
    return {0: o @ p @ k, 1: k @ p @ o, 2: k @ o @ p}[order]


def test_angles_round_trip_and_match_elementary_matrices(rs):
    rng = np.random.default_rng(27)
    orders = set()
    for _ in range(300):
        M = support.random_rotation(rng)
        order, angles = rs.rotationToAngles(M)
        orders.add(order)
        assert order in (0, 1, 2) and isinstance(angles, tuple) and len(angles) == 3
        assert np.abs(_elementary(angles, order) - M).max() < 1e-12
        assert np.abs(rs.anglesToRotation(angles, order) - M).max() < 1e-12
        # the adaptive rule of 4.(3): OPK when |M13| <= 0.8, else KPO when |M31| <= 0.8
        want = 0 if abs(M[0, 2]) <= 0.8 else (1 if abs(M[2, 0]) <= 0.8 else 2)
        assert order == want
        # a fixed order: the angles of that order
        fixed, a2 = rs.rotationToAngles(M, order=2)
        assert fixed == 2 and np.abs(_elementary(a2, 2) - M).max() < 1e-12
    assert orders == {0, 1, 2}


def test_opencv_angles_are_those_of_r_transposed_f(rs):
    rng = np.random.default_rng(28)
    for _ in range(50):
        R = support.random_rotation(rng)
        order, angles = rs.rotationToAnglesCv(R)
        assert (order, angles) == rs.rotationToAngles(R.T @ F)
        rvec, _ = cv2.Rodrigues(R)
        o2, a2 = rs.rotationToAnglesCv(rvec)
        assert o2 == order and np.abs(np.array(a2) - angles).max() < 1e-12
        assert np.abs(rs.anglesToRotationCv(angles, order) - R).max() < 1e-12
        assert np.abs(rs.anglesToRotationCv(angles, order) - F @ _elementary(angles, order).T).max() < 1e-12


def test_angles_bad_input_raises_the_cpp_message(rs):
    with pytest.raises(rs.error) as e:
        rs.rotationToAngles(2 * np.eye(3))
    assert "angles" in e.value.file and "rotation" in e.value.msg
    with pytest.raises(rs.error) as e:
        rs.anglesToRotation((0.1, 0.2, 0.3), rs.ANGLE_ORDER_ADAPTIVE)
    assert "order" in e.value.msg


# ---- the block ---------------------------------------------------------------------------------

def _camera(rs, scene):
    cam = rs.make("BlockCamera", imageSize=scene.size, principalDistance=float(scene.K[0, 0]))
    if (scene.K[0, 2], scene.K[1, 2]) != (scene.size[0] / 2, scene.size[1] / 2):
        cam.principalPoint = (scene.K[0, 2], scene.K[1, 2])
    return cam


def _projected_scene(rng, principal_point=None, cameras=7):
    """support.block_scene with the observations of cv2.projectPoints (the independent model)."""
    b = support.block_scene(rng, cameras=cameras, principal_point=principal_point)
    rows = []
    for i, (R, C) in enumerate(zip(b.R, b.C)):
        uv, _ = cv2.projectPoints(b.X, cv2.Rodrigues(R)[0], -R @ C, b.K, None)
        rows += [[i, pid, u, v] for pid, (u, v) in zip(b.ids, uv.reshape(-1, 2))]
    b.observations = np.array(rows)
    return b


@pytest.mark.parametrize("principal_point", [None, (517.25, 388.5)], ids=["centre", "given"])
def test_orient_block_recovers_a_synthetic_block(rs, principal_point):
    rng = np.random.default_rng(29)
    b = _projected_scene(rng, principal_point)
    n, images, ids, X, rays, report = rs.orientBlock(b.observations, [_camera(rs, b)], None)
    assert n == 7 and len(images) == 7 and all(im.oriented for im in images)
    assert report.datum == rs.BLOCK_DATUM_MODEL and len(report.unoriented) == 0
    assert np.array_equal(np.ravel(ids), b.ids) and np.all(np.ravel(rays) == 7)
    assert X.shape == (40, 3) and X.dtype == np.float64
    # the model frame is the truth up to a similarity: points and centres match after it
    s, Rs, ts = _umeyama(X, b.X)
    assert np.abs(s * X @ Rs.T + ts - b.X).max() < 1e-8
    for im, R, C in zip(images, b.R, b.C):
        assert np.abs(s * Rs @ np.array(im.centre) + ts - C).max() < 1e-8
        assert np.abs(np.asarray(im.R) @ Rs.T - R).max() < 1e-8  # world -> camera, truth frame
        assert im.route in (rs.BLOCK_ROUTE_REFERENCE, rs.BLOCK_ROUTE_MODEL_CONNECTION,
                            rs.BLOCK_ROUTE_RESECTION)
        assert im.rmsError < 1e-6 and im.inliers == 40 and im.reason == ""
        # the reported angles are those of M = R^T F (block.hpp)
        order, angles = rs.rotationToAngles(np.asarray(im.R).T @ F, im.angleOrder)
        assert order == im.angleOrder and np.abs(np.array(angles) - im.angles).max() < 1e-12
    assert report.imageRms < 1e-6


def test_orient_block_with_control_points_and_options(rs):
    rng = np.random.default_rng(30)
    b = _projected_scene(rng)
    control = np.column_stack([b.ids[:6], b.X[:6]])
    opts = rs.make("BlockOptions", referencePair=(0, 1), seed=2**40, order=[3, 2, 4, 5, 6],
                   routes=rs.BLOCK_ROUTE_RESECTION)
    n, images, ids, X, rays, report = rs.orientBlock(b.observations, [_camera(rs, b)] * 7,
                                                     control, options=opts)
    assert n == 7 and report.datum == rs.BLOCK_DATUM_CONTROL and report.controlPoints == 6
    assert tuple(report.referencePair) == (0, 1)
    assert list(report.order) == [0, 1, 3, 2, 4, 5, 6]
    assert all(im.route == rs.BLOCK_ROUTE_RESECTION for im in images[2:])
    # the control frame is the truth's; the control scale that of the model frame onto it
    assert np.abs(X - b.X).max() < 1e-8 and report.controlRms < 1e-8
    _, _, _, Xm, _, model = rs.orientBlock(b.observations, [_camera(rs, b)], None, options=opts)
    assert model.datum == rs.BLOCK_DATUM_MODEL
    assert abs(report.controlScale - _umeyama(Xm, b.X)[0]) < 1e-9 * report.controlScale


def test_orient_block_bad_input_raises_the_cpp_message(rs):
    rng = np.random.default_rng(31)
    b = _projected_scene(rng)
    cam = _camera(rs, b)
    with pytest.raises(rs.error) as e:
        rs.orientBlock(b.observations, [cam, cam], None)  # 2 cameras: 2 photographs
    assert e.value.file.endswith("block_tracks.cpp") and "observations row" in e.value.msg
    assert "image index = 2" in e.value.msg and "[0, 1]" in e.value.msg
    bad = rs.make("BlockCamera", imageSize=b.size, principalDistance=-5.0)
    with pytest.raises(rs.error) as e:
        rs.orientBlock(b.observations, [bad], None)
    assert "cameras[0].principalDistance = -5" in e.value.msg
    with pytest.raises(rs.error) as e:
        rs.orientBlock(b.observations[:, :3], [cam], None)
    assert "observations" in e.value.msg
    with pytest.raises((TypeError, rs.error)):
        rs.orientBlock(b.observations, cam, None)  # not a sequence of cameras


# ---- block files -------------------------------------------------------------------------------

def _same_camera(a, b):
    return (tuple(a.imageSize) == tuple(b.imageSize) and tuple(a.pixelSize) == tuple(b.pixelSize)
            and a.principalDistance == b.principalDistance
            and tuple(a.principalPoint) == tuple(b.principalPoint))


@pytest.mark.parametrize("ext", [".yml", ".json"])
def test_block_file_round_trip(rs, tmp_path, ext):
    rng = np.random.default_rng(32)
    b = _projected_scene(rng, (510.5, 401.25), cameras=4)
    cam = _camera(rs, b)
    other = rs.make("BlockCamera", imageSize=(1200, 900), pixelSize=(0.004, 0.0041),
                    principalDistance=4.5)
    cameras = [cam, other, cam, other]
    control = np.column_stack([b.ids[:4], b.X[:4]])
    names = [f"IMG_{i:04d}.JPG" for i in range(4)]
    opts = rs.make("BlockOptions", seed=-12345678901, order=[2, 3], minModelPoints=9,
                   inlierThreshold=2.5, verbose=True, angleOrder=rs.ANGLE_ORDER_KAPPA_PHI_OMEGA)
    path = str(tmp_path / ("block" + ext))
    assert rs.writeBlock(path, b.observations, cameras, control, names, options=opts) is None
    obs, cams, cp, names2, o2 = rs.readBlock(path)
    assert np.array_equal(obs, b.observations) and obs.dtype == np.float64
    assert np.array_equal(cp, control) and names2 == tuple(names)
    assert len(cams) == 4 and all(_same_camera(x, y) for x, y in zip(cams, cameras))
    assert (o2.seed, list(o2.order), o2.minModelPoints, o2.inlierThreshold, o2.verbose,
            o2.angleOrder) == (-12345678901, [2, 3], 9, 2.5, True, rs.ANGLE_ORDER_KAPPA_PHI_OMEGA)
    # one camera for all: written once, read back as one
    rs.writeBlock(path, b.observations, [cam], None, names)
    obs, cams, cp, names2, o3 = rs.readBlock(path)
    assert len(cams) == 1 and _same_camera(cams[0], cam) and cp is None
    assert tuple(cams[0].principalPoint) == (510.5, 401.25)


def test_result_file_round_trip_and_colmap_model(rs, tmp_path):
    rng = np.random.default_rng(33)
    b = _projected_scene(rng)
    cam = _camera(rs, b)
    n, images, ids, X, rays, report = rs.orientBlock(b.observations, [cam], None)
    names = [f"p{i}.jpg" for i in range(7)]
    path = str(tmp_path / "result.yml")
    rs.writeBlockResult(path, names, images, ids, X, rays, report)
    names2, images2, ids2, X2, rays2, report2 = rs.readBlockResult(path)
    assert names2 == tuple(names) and len(images2) == 7
    assert np.array_equal(np.ravel(ids2), np.ravel(ids)) and np.array_equal(X2, X)
    assert np.array_equal(np.ravel(rays2), np.ravel(rays)) and ids2.dtype == np.int32
    for a, c in zip(images, images2):
        assert np.array_equal(a.R, c.R) and a.centre == c.centre and a.route == c.route
        assert np.abs(np.subtract(a.angles, c.angles)).max() <= 1e-15  # degrees in the file
        assert a.reason == c.reason and a.rmsError == c.rmsError
    assert report2.imageRms == report.imageRms and list(report2.order) == list(report.order)
    # COLMAP: cameras.txt carries f and the principal point; every image, every point
    d = tmp_path / "colmap"
    rs.writeColmapModel(str(d), b.observations, [cam], names, images, ids, X, 1.0)
    line = [ln for ln in (d / "cameras.txt").read_text().splitlines() if not ln.startswith("#")]
    assert len(line) == 1
    p = line[0].split()
    assert p[1] == "SIMPLE_PINHOLE" and [float(v) for v in p[2:]] == [1000, 800, 800, 500, 400]
    imgs = [ln for ln in (d / "images.txt").read_text().splitlines() if not ln.startswith("#")]
    assert len(imgs) == 14
    pts = [ln for ln in (d / "points3D.txt").read_text().splitlines() if not ln.startswith("#")]
    assert len(pts) == 40


def test_block_files_bad_input_raises_the_cpp_message(rs, tmp_path):
    missing = str(tmp_path / "none.yml")
    with pytest.raises(rs.error) as e:
        rs.readBlock(missing)
    assert "block_io" in e.value.file and missing in e.value.msg
    bad = tmp_path / "bad.yml"
    bad.write_text("%YAML:1.0\n---\ncamera:\n  image_size: [ 100, 80 ]\n"
                   "  principal_distance_px: 90\n  principal_point_px: [ 50 ]\nimages: [ 'p' ]\n"
                   "observations: [ [ 0, 1, 2, 3 ] ]\n")
    with pytest.raises(rs.error) as e:
        rs.readBlock(str(bad))
    assert "'camera.principal_point_px'" in e.value.msg and str(bad) in e.value.msg
    obs = np.array([[0, 1, 2.0, 3.0]])
    cam = rs.make("BlockCamera", imageSize=(100, 80), principalDistance=90.0)
    with pytest.raises(rs.error) as e:
        rs.writeBlock(str(tmp_path / "w.yml"), obs, [cam], None, ["a", "a"])
    assert "imageNames" in e.value.msg
    with pytest.raises(rs.error) as e:  # cv2: bytes are not str (two variants: cv2.error)
        rs.writeBlock(str(tmp_path / "w.yml"), obs, [cam], None, [b"a"])
    assert "Can't parse 'imageNames'. Sequence item with index 0 has a wrong type" in str(e.value)
    with pytest.raises((TypeError, rs.error)):
        rs.readBlock(Path(missing))  # cv2 takes str only


# ---- the real calibration block (DBAT camcal) ----------------------------------------------------

def test_real_calibration_block(rs):
    if not DBAT_BLOCK.is_file():
        pytest.skip(f"DBAT camcal block not found at {DBAT_BLOCK}")
    obs, cams, control, names, opts = rs.readBlock(str(DBAT_BLOCK))
    assert len(names) == 21 and obs.shape[1] == 4
    n, images, ids, X, rays, report = rs.orientBlock(obs, cams, control, options=opts)
    assert n == 21 and all(im.oriented for im in images), [im.reason for im in images]
    assert report.unoriented == () or len(report.unoriented) == 0
    # the reprojection of the placed points through cv2.projectPoints agrees with the report
    cam = cams[0]
    f = cam.principalDistance / np.asarray(cam.pixelSize) if cam.pixelSize[0] > 0 else \
        np.array([cam.principalDistance] * 2)
    pp = (np.array(cam.imageSize) / 2 if tuple(cam.principalPoint) == (-1.0, -1.0)
          else np.array(cam.principalPoint))
    K = np.array([[f[0], 0, pp[0]], [0, f[1], pp[1]], [0, 0, 1]])
    where = {int(i): k for k, i in enumerate(np.ravel(ids))}
    err = []
    for i, im in enumerate(images):
        rows = obs[(obs[:, 0] == i) & np.isin(obs[:, 1], list(where))]
        P = X[[where[int(p)] for p in rows[:, 1]]]
        R = np.asarray(im.R)
        uv, _ = cv2.projectPoints(P, cv2.Rodrigues(R)[0], -R @ np.array(im.centre), K, None)
        e = np.linalg.norm(uv.reshape(-1, 2) - rows[:, 2:], axis=1)
        err += list(e[e <= report.inlierThreshold])
    assert abs(math.sqrt(np.mean(np.square(err))) - report.imageRms) < 1e-6 * max(1, report.imageRms)
