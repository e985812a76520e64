# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
"""Hostile inputs for every function of the module, run in child processes (issue 11).

    /usr/bin/python3 hostile_inputs.py MODULE I,J,K-L,...   (MODULE: resection | cv2.resection)

runs the cases with those indices in order and prints one JSON line before ("start") and one after
each case ("returned": whether every number in the result is finite; "raised": the exception's
type and which of the accepted classes it belongs to), then {"done": true}. Before each case it
also writes "@@hostile-case I" to stderr, so that a sanitizer report in stderr names its case.
test_hostile.py runs the batches, and names the culprit when a child dies or hangs.

The cases are generated from the module itself: every public function (its cv2-style signature
lines in __doc__, one per overload) with the C++ type of every argument from the headers. For each
overload a valid call (VALID below) is spoiled in one argument at a time with the values of that
argument's kind (arrays: every dtype, 0-d, wrong lengths and dimensions, empty, non-contiguous,
read-only, unaligned, huge zero-stride views, NaN/Inf, sequences and scalars; outputs: wrong
dtypes, shapes and layouts; numbers: NaN/Inf, overflowing ints, wrong types; structs: wrong types
and hostile field values). The struct classes' setters get the same treatment. A function without
a valid call, or an argument whose C++ type has no hostile values, becomes a case that fails.
"""

import atexit
import faulthandler
import json
import math
import os
import re
import shutil
import sys
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np
from numpy.lib.stride_tricks import as_strided

sys.path.insert(0, str(Path(__file__).resolve().parent))

import support  # noqa: E402

NAN, INF = float("nan"), float("inf")
INT_MAX, INT_MIN = 2**31 - 1, -2**31
HUGE = 2**31  # one more row than a cv::Mat (int sizes) can have

# Struct fields that two identical calls fill differently: not compared by "same-as-valid".
UNCOMPARED = {("BlockReport", "seconds"), ("BundleReport", "seconds")}

# adjustBundle's standard deviations (Ceres' covariance: sparse QR, or dense SVD for a free network)
# differ between two identical calls in one process in the last bits (~1e-12 relative; the
# factorisation's rounding is not reproducible from call to call): these struct fields and outputs
# (by index) are compared to a relative 1e-9, everything else bit for bit.
ROUNDED_FIELDS = {"anglesSigma", "centreSigma", "cameraSigmas"}
ROUNDED_OUTPUTS = {"adjustBundle": (5,)}  # pointSigmas
ROUNDING_RTOL = 1e-9


def _close(a, b):
    """True when two canonical values agree to ROUNDING_RTOL (same structure)."""
    if isinstance(a, np.ndarray) and isinstance(b, np.ndarray):
        return a.shape == b.shape and np.allclose(a, b, rtol=ROUNDING_RTOL, atol=0, equal_nan=True)
    if isinstance(a, dict) and isinstance(b, dict):
        return set(a) == set(b) and all(_close(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_close(u, v) for u, v in zip(a, b))
    return a == b


def absorb_rounding(out, valid, function):
    """`out` with the rounded fields and outputs that agree with `valid` to ROUNDING_RTOL replaced
    by valid's (so that the exact comparison then ignores only their last bits)."""
    def walk(a, b):
        if isinstance(a, dict) and isinstance(b, dict):
            return {k: (b[k] if k in ROUNDED_FIELDS and k in b and _close(v, b[k])
                        else walk(v, b.get(k))) for k, v in a.items()}
        if isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
            return [walk(u, v) for u, v in zip(a, b)]
        return a
    out = walk(out, valid)
    if isinstance(out, list) and isinstance(valid, list) and len(out) == len(valid):
        for k in ROUNDED_OUTPUTS.get(function, ()):
            if k < len(out) and _close(out[k], valid[k]):
                out[k] = valid[k]
    return out

# Functions of the module that are not in the headers (no C++ counterpart to spoil).
EXTRA_FUNCTIONS = ("cpp_build_info",)

def sanitized():
    """Whether a sanitizer runtime is preloaded (scripts/test.sh --sanitize)."""
    return any(s in os.environ.get("LD_PRELOAD", "") for s in ("asan", "ubsan", "tsan"))


# Big-array cases: the point-set arguments of each function, tiled from the valid data (the counts
# stay consistent), at each number of points of SCALES (default DEFAULT_SCALES). 10^6 points where
# a call takes about a second at most; 10^5 for the relative orientation (its refinement costs
# ~3 us per point); 10^7 (240 MB per array) only where the library refuses the count at once, as
# 10^7 points take 4-50 s in the solvers (barycentric coordinates 4.5 s, RANSAC 6 s, relative
# orientation 36-53 s on the 2-core machine).
SCALE_ARGS = {
    "spaceResection": ["objectPoints", "imageCoordinates"],
    "solveP3P": ["objectPoints", "imagePoints"],
    "solvePnPRansac": ["objectPoints", "imagePoints"],
    "knownPointDistances": ["knownPoints", "imagePoints"],
    "intersectTwinP4P": ["pixelsLeft", "pixelsRight"],
    "intersectBarycentric": ["imageLeft", "imageRight"],
    "intersectTwinP4PTheodolite": ["directionsLeft", "directionsRight"],
    "barycentricCoordinates": ["points"],
    "relativeOrientation": ["points1", "points2"],
    "relativeOrientationWithReport": ["points1", "points2"],
    "relativeOrientationPhotogrammetric": ["imageCoordinates1", "imageCoordinates2"],
    "findRelativeOrientation": ["points1", "points2"],
    "estimateSimilarity3D": ["modelPoints", "objectPoints", "weights"],
    "estimateSimilarity3DWithReport": ["modelPoints", "objectPoints", "weights"],
    "estimateSimilarity3DRansac": ["modelPoints", "objectPoints"],
}
SCALES = {"estimateSimilarity3DRansac": [10**5],
          "relativeOrientation": [10**5], "relativeOrientationWithReport": [10**5],
          "relativeOrientationPhotogrammetric": [10**5], "findRelativeOrientation": [10**5],
          "solveP3P": [10**6, 10**7], "spaceResection": [10**6, 10**7],
          "knownPointDistances": [10**6, 10**7]}
DEFAULT_SCALES = [10**6]


def scales(fname):
    """The numbers of points of the big-input cases of a function; a twentieth (at least 5000)
    under a sanitizer, where the solvers run 20-40 times slower (the case ids say which)."""
    if fname not in SCALE_ARGS:
        return []
    base = SCALES.get(fname, DEFAULT_SCALES)
    return [max(5000, n // 20) for n in base] if sanitized() else base


# ---- the valid calls ---------------------------------------------------------------------------

class Context:
    """Seeded valid inputs of every function (built once per child, with the module)."""

    def __init__(self, rs):
        self.rs = rs
        rng = np.random.default_rng(20240611)
        self.p3 = support.pose_scene(rng, 3)
        self.p4 = support.pose_scene(rng, 4)
        self.xy4, self.f4 = support.photogrammetric(self.p4.uv, self.p4.K)
        self.pn = support.pose_scene(rng, 30, noise=0.3, outlier_frac=0.2)
        self.st = support.stereo_scene(rng, 20, noise=0.2)
        self.x1, self.c = support.photogrammetric(self.st.uv1, self.st.K1)
        self.x2, _ = support.photogrammetric(self.st.uv2, self.st.K1)
        self.so = support.stereo_scene(rng, 40, noise=0.2, outlier_frac=0.1)
        self.tw = tw = support.twin_scene(rng, 5)
        self.kxl, self.fl = support.photogrammetric(tw.known_uv_l, tw.KL)
        self.kxr, self.fr = support.photogrammetric(tw.known_uv_r, tw.KR)
        self.xl, _ = support.photogrammetric(tw.uv_l, tw.KL)
        self.xr, _ = support.photogrammetric(tw.uv_r, tw.KR)
        self.dist = np.array([-0.05, 0.01, 0.001, -0.0005, 0.0])
        p4 = self.p4
        self.rvec1, self.tvec1 = p4.rvec.reshape(3, 1), p4.t.reshape(3, 1)
        self.rvec2, self.tvec2 = self.rvec1 + 0.05, self.tvec1 + [[0.1], [0.0], [0.0]]
        self.eo1 = rs.exteriorOrientationFromRvecTvec(self.rvec1, self.tvec1)
        self.eo2 = rs.exteriorOrientationFromRvecTvec(self.rvec2, self.tvec2)
        self.ro = rs.relativeOrientationFromAngles(0.01, 0.02, 0.03, -0.02, 0.01)
        # photogrammetric image coordinates of the twin scene: the known distances by step one
        self.dl = np.array(rs.knownPointDistances(tw.known, tw.known_uv_l, tw.KL, None))
        self.dr = np.array(rs.knownPointDistances(tw.known, tw.known_uv_r, tw.KR, None))
        # absolute orientation: a similarity of 12 points, weights as a column (tiled by rows)
        self.sim_model = rng.uniform(-3, 3, (12, 3))
        self.sim_obj = 2.5 * self.sim_model @ support.random_rotation(rng).T + [10.0, -4.0, 7.0]
        self.sim_obj[5] += 3.0  # one blunder for the RANSAC
        self.sim_w = rng.uniform(0.5, 2.0, (12, 1))
        # the block stage: a small synthetic block, its result, and its files in a private
        # directory (every file a case writes goes there; removed when the child exits)
        self.tmp = tempfile.mkdtemp(prefix="resection-hostile-")
        atexit.register(shutil.rmtree, self.tmp, True)
        self.bk = bk = support.block_scene(rng, cameras=6, points=24)
        self.cam = rs.make("BlockCamera", imageSize=bk.size, principalDistance=float(bk.K[0, 0]))
        self.control = np.column_stack([bk.ids[:5], bk.X[:5]])
        self.names = [f"img_{i}.jpg" for i in range(6)]
        _, self.images, self.ids, self.X, self.rays, self.report = rs.orientBlock(
            bk.observations, [self.cam], self.control)
        self.block_file = self.path("block.yml")
        self.result_file = self.path("result.yml")
        rs.writeBlock(self.block_file, bk.observations, [self.cam], self.control, self.names)
        rs.writeBlockResult(self.result_file, self.names, self.images, self.ids, self.X, self.rays,
                            self.report)
        # the bundle adjustment: the block's camera as an interior orientation (pixels), and a
        # consumer camera with distortion (mm) for the conversions to and from OpenCV's model
        self.interior = rs.interiorFromBlockCamera(self.cam)
        self.consumer = rs.make("InteriorOrientation", imageSize=(2272, 1704),
                                pixelSize=(0.0031925, 0.0031925), c=7.3, x0=0.04, y0=-0.03,
                                K1=3e-3, K2=-1e-4, P1=1e-5, P2=-1e-5)
        _, self.consumer_K, self.consumer_d = rs.interiorToOpenCV(self.consumer)
        opts = rs.make("BundleOptions", calibrate=rs.INTERIOR_C)
        self.bundle = rs.adjustBundle(bk.observations, [self.interior], self.control, self.images,
                                      self.ids, self.X, options=opts)

    def path(self, name):
        return os.path.join(self.tmp, name)

    def fresh(self, name, content):
        """A file of the private directory with this content, written anew for each case."""
        p = self.path(name)
        with open(p, "wb") as f:
            f.write(content)
        return p

    def struct(self, name, **fields):
        return self.rs.make(name, **fields)


def _valid_calls():
    """name -> function(ctx) -> {argument: valid value} (optional arguments included when set)."""
    def ransac(c, **kw):  # few iterations: a spoiled call that finds no model ends soon
        return c.struct("RansacParams", seed=3, maxIterations=500, **kw)

    def twin_common(c):
        return dict(knownPoints=c.tw.known)
    return {
        "spaceResection": lambda c: dict(objectPoints=c.p4.X, imageCoordinates=c.xy4,
                                         principalDistance=c.f4,
                                         params=c.struct("P3PParams", approximate=True)),
        "solveP3P": lambda c: dict(objectPoints=c.p3.X, imagePoints=c.p3.uv, cameraMatrix=c.p3.K,
                                   distCoeffs=c.dist,
                                   params=c.struct("P3PParams", approximate=True)),
        "popeToRotationMatrix": lambda c: dict(pope=np.array([0.5, 0.5, -0.5, 0.5])),
        "rotationMatrixToPope": lambda c: dict(R=c.p4.R),
        "exteriorOrientationToRvecTvec": lambda c: dict(eo=c.eo1),
        "exteriorOrientationFromRvecTvec": lambda c: dict(rvec=c.rvec1, tvec=c.tvec1),
        "criticalConic": lambda c: dict(first=c.eo1, second=c.eo2, principalDistance=c.f4),
        "criticalCurveAngle": lambda c: dict(first=c.eo1, second=c.eo2, imagePoint=(1.0, 2.0),
                                             principalDistance=c.f4),
        "criticalConicPixels": lambda c: dict(rvec1=c.rvec1, tvec1=c.tvec1, rvec2=c.rvec2,
                                              tvec2=c.tvec2, cameraMatrix=c.p4.K),
        "criticalCurveAnglePixels": lambda c: dict(rvec1=c.rvec1, tvec1=c.tvec1, rvec2=c.rvec2,
                                                   tvec2=c.tvec2, cameraMatrix=c.p4.K,
                                                   distCoeffs=c.dist, imagePoint=(320.0, 240.0)),
        "solvePnPRansac": lambda c: dict(objectPoints=c.pn.X, imagePoints=c.pn.uv,
                                         cameraMatrix=c.pn.K, distCoeffs=np.zeros(5),
                                         params=ransac(c)),
        "knownPointDistances": lambda c: dict(knownPoints=c.tw.known, imagePoints=c.tw.known_uv_l,
                                              cameraMatrix=c.tw.KL, distCoeffs=np.zeros(4),
                                              refine=True),
        "intersectTwinP4P": lambda c: dict(
            twin_common(c), knownPixelsLeft=c.tw.known_uv_l, knownPixelsRight=c.tw.known_uv_r,
            pixelsLeft=c.tw.uv_l, pixelsRight=c.tw.uv_r, cameraMatrixLeft=c.tw.KL,
            distCoeffsLeft=np.zeros(5), cameraMatrixRight=c.tw.KR, distCoeffsRight=np.zeros(5),
            method=c.rs.TWIN_P4P_VIRTUAL_BASIS, refineDistances=True),
        "intersectBarycentric": lambda c: dict(
            twin_common(c), knownImageLeft=c.kxl, knownImageRight=c.kxr, imageLeft=c.xl,
            imageRight=c.xr, principalDistanceLeft=c.fl, principalDistanceRight=c.fr,
            method=c.rs.TWIN_P4P_LEAST_SQUARES, distancesLeft=c.dl, distancesRight=c.dr,
            refineDistances=True),
        "intersectTwinP4PTheodolite": lambda c: dict(
            twin_common(c), knownDirectionsLeft=c.tw.known_dir_l,
            knownDirectionsRight=c.tw.known_dir_r, directionsLeft=c.tw.dir_l,
            directionsRight=c.tw.dir_r, method=c.rs.TWIN_P4P_VIRTUAL_BASIS, refineDistances=True),
        "barycentricCoordinates": lambda c: dict(points=c.tw.unknown, tetrahedron=c.tw.known),
        "relativeOrientation": lambda c: dict(
            points1=c.st.uv1, points2=c.st.uv2, cameraMatrix1=c.st.K1, distCoeffs1=np.zeros(5),
            cameraMatrix2=c.st.K2, distCoeffs2=np.zeros(5),
            params=c.struct("RelativeOrientationParams")),
        "relativeOrientationWithReport": lambda c: dict(
            points1=c.st.uv1, points2=c.st.uv2, cameraMatrix1=c.st.K1, distCoeffs1=np.zeros(5),
            cameraMatrix2=c.st.K2, distCoeffs2=np.zeros(5),
            params=c.struct("RelativeOrientationParams")),
        "relativeOrientationPhotogrammetric": lambda c: dict(
            imageCoordinates1=c.x1, imageCoordinates2=c.x2, principalDistance=c.c,
            params=c.struct("RelativeOrientationParams")),
        "findRelativeOrientation": lambda c: dict(
            points1=c.so.uv1, points2=c.so.uv2, cameraMatrix1=c.so.K1, distCoeffs1=np.zeros(5),
            cameraMatrix2=c.so.K2, distCoeffs2=np.zeros(5), params=ransac(c, threshold=1.5),
            roParams=c.struct("RelativeOrientationParams")),
        "relativeOrientationToRt": lambda c: dict(orientation=c.ro),
        "relativeOrientationFromRt": lambda c: dict(R=c.st.R, t=c.st.t),
        "relativeOrientationFromAngles": lambda c: dict(phi1=0.01, kappa1=0.02, omega2=0.03,
                                                        phi2=-0.02, kappa2=0.01),
        "estimateSimilarity3D": lambda c: dict(modelPoints=c.sim_model, objectPoints=c.sim_obj,
                                               weights=c.sim_w, scaleMethod=0),
        "estimateSimilarity3DWithReport": lambda c: dict(
            modelPoints=c.sim_model, objectPoints=c.sim_obj, weights=c.sim_w, scaleMethod=1),
        "estimateSimilarity3DRansac": lambda c: dict(
            modelPoints=c.sim_model, objectPoints=c.sim_obj, params=ransac(c, threshold=0.05),
            scaleMethod=0),
        "rotationToAngles": lambda c: dict(M=c.p4.R, order=c.rs.ANGLE_ORDER_ADAPTIVE),
        "rotationToAnglesCv": lambda c: dict(R=c.p4.R, order=c.rs.ANGLE_ORDER_ADAPTIVE),
        "anglesToRotation": lambda c: dict(angles=np.array([0.1, -0.2, 2.5]), order=1),
        "anglesToRotationCv": lambda c: dict(angles=np.array([0.1, -0.2, 2.5]), order=2),
        "orientBlock": lambda c: dict(
            observations=c.bk.observations, cameras=[c.cam], controlPoints=c.control,
            options=c.struct("BlockOptions", seed=5)),
        "readBlock": lambda c: dict(filename=c.block_file),
        "writeBlock": lambda c: dict(
            filename=c.path("out.yml"), observations=c.bk.observations, cameras=[c.cam],
            controlPoints=c.control, imageNames=c.names, options=c.struct("BlockOptions", seed=5)),
        "writeBlockResult": lambda c: dict(
            filename=c.path("result_out.yml"), imageNames=c.names, images=c.images,
            pointIds=c.ids, points=c.X, rays=c.rays, report=c.report),
        "readBlockResult": lambda c: dict(filename=c.result_file),
        "writeColmapModel": lambda c: dict(
            directory=c.path("colmap"), observations=c.bk.observations, cameras=[c.cam],
            imageNames=c.names, images=c.images, pointIds=c.ids, points=c.X,
            inlierThreshold=2.0),
        "interiorFromBlockCamera": lambda c: dict(camera=c.cam),
        "interiorToOpenCV": lambda c: dict(io=c.consumer),
        "interiorFromOpenCV": lambda c: dict(
            cameraMatrix=c.consumer_K, distCoeffs=c.consumer_d, imageSize=(2272, 1704),
            pixelSize=(0.0031925, 0.0031925)),
        "adjustBundle": lambda c: dict(
            observations=c.bk.observations, cameras=[c.interior], controlPoints=c.control,
            approximations=c.images, pointIds=c.ids, points=c.X,
            options=c.struct("BundleOptions", calibrate=c.rs.INTERIOR_C)),
        "writeBundleResult": lambda c: dict(
            filename=c.path("bundle.yml"), imageNames=c.names, calibrated=c.bundle[1],
            images=c.bundle[2], pointIds=c.bundle[3], points=c.bundle[4], pointSigmas=c.bundle[5],
            report=c.bundle[6]),
        "writeBundleColmap": lambda c: dict(
            directory=c.path("colmap_bundle"), observations=c.bk.observations,
            calibrated=c.bundle[1], imageNames=c.names, images=c.bundle[2], pointIds=c.bundle[3],
            points=c.bundle[4], inlierThreshold=2.0),
        "cpp_build_info": lambda c: dict(),
    }


VALID = _valid_calls()


# ---- hostile values by kind -------------------------------------------------------------------
# Each value is (name, make, flags): make(valid, ctx) -> the argument; flags: "overflow" (an int
# beyond a C long: OverflowError is then accepted too, as cv2 raises it).

def _arr(v):
    return np.zeros((4, 1)) if v is None else np.asarray(v, dtype=np.float64)


def _with(v, value, index=0):
    a = _arr(v).copy()
    a.flat[index] = value
    return a


def _readonly(a):
    a = np.array(a)
    a.flags.writeable = False
    return a


def _unaligned(v, writeable):
    a = _arr(v)
    buf = bytearray(a.nbytes + 1) if writeable else bytes(a.nbytes + 1)
    u = np.frombuffer(buf, dtype=np.float64, count=a.size, offset=1).reshape(a.shape)
    if writeable:
        u[...] = a
        return u
    b = bytearray(buf)
    u = np.frombuffer(b, dtype=np.float64, count=a.size, offset=1).reshape(a.shape)
    u[...] = a
    u.flags.writeable = False
    return u


def _field_view(v):
    # a float64 field of a packed record: row step 12 bytes, not a multiple of 8
    a = _arr(v)
    rec = np.zeros(a.shape[:1], dtype=np.dtype([("x", "<f8", a.shape[1:]), ("pad", "<i4")],
                                              align=False))
    rec["x"] = a
    return rec["x"]


def _neg_stride_size1(v):
    # an (N, 1) view with a negative row stride and a more negative stride on the size-1 axis
    a = _arr(v).ravel()
    base = np.ascontiguousarray(a[::-1])
    end = base[-1:]
    return as_strided(end, shape=(a.size, 1), strides=(-8, -16), writeable=False)


def _datetime(v):
    return (_arr(v) * 1000).astype(np.int64).astype("datetime64[s]")


def _timedelta(v):
    return (_arr(v) * 1000).astype(np.int64).astype("timedelta64[ms]")


def _object_rows(v):
    a = _arr(v)
    o = np.empty(a.shape[0], dtype=object)
    for i in range(a.shape[0]):
        o[i] = a[i]
    return o


def _strided(v):
    a = _arr(v)
    big = np.zeros((a.shape[0] * 2,) + tuple(s * 3 for s in a.shape[1:]))
    idx = (slice(None, None, 2),) + tuple(slice(None, None, 3) for _ in a.shape[1:])
    big[idx] = a
    return big[idx]


def _cols(v):
    a = _arr(v)
    return a.reshape(a.shape[0], -1) if a.ndim > 1 else a.reshape(-1, 1)


def _huge_rows(v, ndim3=False, writeable=False):
    a = _cols(v)
    row = np.ascontiguousarray(a[0])
    shape = (HUGE, 1, row.size) if ndim3 else (HUGE, row.size)
    strides = (0, 0, row.itemsize) if ndim3 else (0, row.itemsize)
    return as_strided(row, shape=shape, strides=strides, writeable=writeable)


class _BadLen:
    """A sequence whose len() raises."""

    def __len__(self):
        raise RuntimeError("hostile __len__")

    def __getitem__(self, i):
        raise RuntimeError("hostile __getitem__")


class _BadItems:
    """A sequence of length 2 whose items raise."""

    def __len__(self):
        return 2

    def __getitem__(self, i):
        raise ZeroDivisionError("hostile item")


def _dtype_values():
    out = []
    for name, dt in [("bool", np.bool_), ("int8", np.int8), ("uint8", np.uint8), ("int16", np.int16),
                     ("uint16", np.uint16), ("int32", np.int32), ("uint32", np.uint32),
                     ("int64", np.int64), ("uint64", np.uint64), ("float16", np.float16),
                     ("float32", np.float32), ("float64", np.float64),
                     ("longdouble", np.longdouble), ("complex64", np.complex64),
                     ("complex128", np.complex128), ("clongdouble", np.clongdouble),
                     ("object", object), ("str", np.str_), ("bytes", np.bytes_)]:
        out.append(("dtype-" + name, lambda v, c, dt=dt: _arr(v).astype(dt), ()))
    out += [
        ("dtype-datetime64", lambda v, c: _datetime(v), ()),
        ("dtype-timedelta64", lambda v, c: _timedelta(v), ()),
        ("dtype-void", lambda v, c: np.zeros(_arr(v).shape, dtype="V8"), ()),
        ("dtype-record", lambda v, c: np.zeros(_arr(v).shape, dtype=[("a", "<f8")]), ()),
        ("dtype-float64-bigendian", lambda v, c: _arr(v).astype(">f8"), ("same-as-valid",)),
        ("dtype-int32-bigendian", lambda v, c: _arr(v).astype(">i4"), ()),
        ("dtype-float32-bigendian", lambda v, c: _arr(v).astype(">f4"), ()),
        ("dtype-object-rows", lambda v, c: _object_rows(_cols(v)), ()),
        ("dtype-object-None", lambda v, c: np.full(_arr(v).shape, None, dtype=object), ()),
        ("dtype-int64-beyond-int32", lambda v, c: np.full(_arr(v).shape, 2**40, dtype=np.int64), ()),
        ("dtype-uint64-max", lambda v, c: np.full(_arr(v).shape, 2**64 - 1, dtype=np.uint64), ()),
        ("dtype-int32-min", lambda v, c: np.full(_arr(v).shape, INT_MIN, dtype=np.int32), ()),
        ("dtype-float32-max", lambda v, c: _with(v, 3.4e38).astype(np.float32), ()),
        ("dtype-float32-overflow", lambda v, c: _arr(v).astype(np.float32) * np.float32(1e38), ()),
        ("matrix-subclass", lambda v, c: np.asmatrix(_cols(v)), ("same-as-valid",)),
        ("masked-subclass", lambda v, c: np.ma.masked_array(_arr(v), mask=False), ("same-as-valid",)),
    ]
    return out


def _shape_values():
    return [
        ("0d-float", lambda v, c: np.array(_arr(v).flat[0]), ()),
        ("0d-int", lambda v, c: np.array(3), ()),
        ("0d-nan", lambda v, c: np.array(NAN), ()),
        ("0d-object", lambda v, c: np.array(None, dtype=object), ()),
        ("0d-str", lambda v, c: np.array("abc"), ()),
        ("1d-len1", lambda v, c: np.array([1.0]), ()),
        ("1d-len2", lambda v, c: np.array([1.0, 2.0]), ()),
        ("1d-len7", lambda v, c: np.arange(7.0), ()),
        ("1d-flat", lambda v, c: _arr(v).ravel(), ()),
        ("1d-flat-plus-one", lambda v, c: np.append(_arr(v).ravel(), 1.0), ()),
        ("0-elements-1d", lambda v, c: np.zeros(0), ()),
        ("0-rows", lambda v, c: np.zeros((0,) + _cols(v).shape[1:]), ()),
        ("0-cols", lambda v, c: np.zeros((_cols(v).shape[0], 0)), ()),
        ("0x0", lambda v, c: np.zeros((0, 0)), ()),
        ("0-rows-3d", lambda v, c: np.zeros((0, 1, _cols(v).shape[1])), ()),
        ("0-channels-3d", lambda v, c: np.zeros((_cols(v).shape[0], 1, 0)), ()),
        ("0-elements-4d", lambda v, c: np.zeros((2, 0, 3, 1)), ()),
        ("3d-Nx1xC", lambda v, c: _cols(v)[:, None, :].copy(), ()),
        ("3d-1xNxC", lambda v, c: _cols(v)[None, :, :].copy(), ()),
        ("3d-NxCx1", lambda v, c: _cols(v)[:, :, None].copy(), ()),
        ("3d-2x3x4", lambda v, c: np.ones((2, 3, 4)), ()),
        ("3d-513-channels", lambda v, c: np.ones((2, 1, 513)), ()),
        ("4d", lambda v, c: _cols(v)[:, None, None, :].copy(), ()),
        ("4d-ones", lambda v, c: np.ones((2, 2, 2, 2)), ()),
        ("5d", lambda v, c: np.ones((1, 2, 1, 2, 3)), ()),
        ("31d", lambda v, c: np.ones((1,) * 30 + (3,)), ()),
        ("32d", lambda v, c: np.ones((1,) * 31 + (3,)), ()),
        ("extra-column", lambda v, c: np.column_stack([_cols(v), _cols(v)[:, :1]]), ()),
        ("one-column", lambda v, c: _cols(v)[:, :1].copy(), ()),
        ("one-row", lambda v, c: _cols(v)[:1].copy(), ()),
        ("extra-row", lambda v, c: np.vstack([_cols(v), _cols(v)[:1] + 0.5]), ()),
        ("transposed-copy", lambda v, c: _cols(v).T.copy(), ()),
    ]


def _layout_values():
    return [
        ("transposed-view", lambda v, c: _cols(v).T, ()),
        ("fortran", lambda v, c: np.asfortranarray(_cols(v)), ("same-as-valid",)),
        ("reversed-rows", lambda v, c: _cols(v)[::-1], ()),
        ("reversed-cols", lambda v, c: _cols(v)[:, ::-1], ()),
        ("reversed-both", lambda v, c: _cols(v)[::-1, ::-1], ()),
        ("reversed-restored", lambda v, c: np.ascontiguousarray(_cols(v)[::-1])[::-1], ("same-as-valid",)),
        ("strided", lambda v, c: _strided(_cols(v)), ("same-as-valid",)),
        ("strided-3d", lambda v, c: np.ascontiguousarray(
            _cols(v)[:, None, :].transpose(2, 1, 0)).transpose(2, 1, 0), ()),
        ("overlapping-rows", lambda v, c: as_strided(_cols(v).copy(), shape=_cols(v).shape,
                                                     strides=(8, 8), writeable=False), ()),
        ("zero-stride-rows", lambda v, c: np.broadcast_to(_cols(v)[0], _cols(v).shape), ()),
        ("zero-stride-all", lambda v, c: np.broadcast_to(np.float64(1.0), _cols(v).shape), ()),
        ("neg-stride-size1-axis", lambda v, c: _neg_stride_size1(v), ()),
        ("unaligned", lambda v, c: _unaligned(v, False), ("same-as-valid",)),
        ("unaligned-writeable", lambda v, c: _unaligned(v, True), ("same-as-valid",)),
        ("record-field-view", lambda v, c: _field_view(_cols(v)), ("same-as-valid",)),
        ("readonly", lambda v, c: _readonly(_arr(v)), ("same-as-valid",)),
        ("readonly-float32", lambda v, c: _readonly(_arr(v).astype(np.float32)), ()),
    ]


def _sequence_values():
    return [
        ("None", lambda v, c: None, ()),
        ("list-nested", lambda v, c: _arr(v).tolist(), ()),
        ("list-flat", lambda v, c: _arr(v).ravel().tolist(), ()),
        ("list-of-arrays", lambda v, c: list(_cols(v)), ()),
        ("list-str", lambda v, c: ["a", "b", "c"], ()),
        ("list-mixed", lambda v, c: [1, "a", None], ()),
        ("list-empty", lambda v, c: [], ()),
        ("tuple-flat", lambda v, c: tuple(_arr(v).ravel().tolist()), ()),
        ("tuple-of-tuples", lambda v, c: tuple(tuple(r) for r in _cols(v).tolist()), ()),
        ("tuple-empty", lambda v, c: (), ()),
        ("tuple-str", lambda v, c: ("a", "b"), ()),
        ("tuple-None", lambda v, c: (None, None), ()),
        ("tuple-bool", lambda v, c: (True, False, True), ()),
        ("tuple-bigint", lambda v, c: (2**70, 1.0, 2.0), ()),
        ("tuple-int-beyond-int32", lambda v, c: (2**40, 1, 2), ()),
        ("tuple-nan", lambda v, c: (NAN, NAN, NAN), ()),
        ("tuple-numpy-scalars", lambda v, c: tuple(np.float64(x) for x in _arr(v).ravel()), ()),
        ("tuple-numpy-ints", lambda v, c: tuple(np.int64(x) for x in _arr(v).ravel()), ()),
        ("tuple-long", lambda v, c: tuple(float(i) for i in range(10**5)), ()),
        ("range", lambda v, c: range(3), ()),
        ("generator", lambda v, c: (x for x in _arr(v).ravel()), ()),
        ("dict", lambda v, c: {"a": 1}, ()),
        ("set", lambda v, c: {1.0, 2.0}, ()),
        ("bad-len-sequence", lambda v, c: _BadLen(), ("own-exception",)),
        ("bad-item-sequence", lambda v, c: _BadItems(), ("own-exception",)),
    ]


def _scalar_values():
    return [
        ("int-0", lambda v, c: 0, ()),
        ("int-1", lambda v, c: 1, ()),
        ("int-neg", lambda v, c: -1, ()),
        ("int-2**40", lambda v, c: 2**40, ()),
        ("int-2**70", lambda v, c: 2**70, ()),
        ("bool", lambda v, c: True, ()),
        ("float", lambda v, c: 1.5, ()),
        ("float-nan", lambda v, c: NAN, ()),
        ("float-inf", lambda v, c: INF, ()),
        ("complex", lambda v, c: 1j, ()),
        ("np-float64", lambda v, c: np.float64(2.5), ()),
        ("np-float32", lambda v, c: np.float32(2.5), ()),
        ("np-int32", lambda v, c: np.int32(3), ()),
        ("np-bool", lambda v, c: np.bool_(True), ()),
        ("str", lambda v, c: "points", ()),
        ("bytes", lambda v, c: b"\x00" * 24, ()),
        ("bytearray", lambda v, c: bytearray(24), ()),
        ("memoryview", lambda v, c: memoryview(np.ascontiguousarray(_arr(v))), ()),
        ("object", lambda v, c: object(), ()),
        ("type", lambda v, c: float, ()),
        ("function", lambda v, c: len, ()),
        ("struct", lambda v, c: c.struct("RansacParams"), ()),
    ]


def _value_values():
    return [
        ("nan-one", lambda v, c: _with(v, NAN), ()),
        ("nan-last", lambda v, c: _with(v, NAN, -1), ()),
        ("nan-all", lambda v, c: np.full(_arr(v).shape, NAN), ()),
        ("inf-one", lambda v, c: _with(v, INF), ()),
        ("neg-inf-one", lambda v, c: _with(v, -INF, -1), ()),
        ("nan-float32", lambda v, c: _with(v, NAN).astype(np.float32), ()),
        ("inf-float32", lambda v, c: _with(v, INF, -1).astype(np.float32), ()),
        ("zeros", lambda v, c: np.zeros(_arr(v).shape), ()),
        ("ones", lambda v, c: np.ones(_arr(v).shape), ()),
        ("max-double", lambda v, c: np.full(_arr(v).shape, 1.7e308), ()),
        ("scaled-1e300", lambda v, c: _arr(v) * 1e300, ()),
        ("scaled-1e-300", lambda v, c: _arr(v) * 1e-300, ()),
        ("denormal", lambda v, c: np.full(_arr(v).shape, 5e-324), ()),
        ("neg-zero", lambda v, c: np.full(_arr(v).shape, -0.0), ()),
        ("alternating-huge", lambda v, c: np.where(np.arange(_arr(v).size).reshape(_arr(v).shape) % 2,
                                                   1e300, -1e300), ()),
    ]


def _huge_values():
    return [
        ("huge-2**31-rows", lambda v, c: _huge_rows(v), ()),
        ("huge-2**31-rows-3d", lambda v, c: _huge_rows(v, ndim3=True), ()),
        ("huge-2**31-rows-writeable", lambda v, c: _huge_rows(v, writeable=True), ()),
        ("huge-2**31-1d", lambda v, c: np.broadcast_to(np.float64(1.0), (HUGE,)), ()),
        ("huge-2**40-1d", lambda v, c: np.broadcast_to(np.float64(1.0), (2**40,)), ()),
        ("huge-2**30x2**30", lambda v, c: np.broadcast_to(np.float64(1.0), (2**30, 2**30)), ()),
        ("huge-2**16x2**16x3", lambda v, c: np.broadcast_to(np.float64(1.0), (2**16, 2**16, 3)), ()),
        ("huge-2**20x2**20x3x3", lambda v, c: np.broadcast_to(np.float64(1.0), (2**20, 2**20, 3, 3)), ()),
        ("huge-int64-2**31-rows", lambda v, c: _huge_rows(_arr(v).astype(np.int64)), ()),
        ("huge-2**31-cols", lambda v, c: np.broadcast_to(np.float64(1.0), (1, HUGE)), ()),
        ("zero-stride-10**5-rows", lambda v, c: np.broadcast_to(_cols(v)[0], (10**5, _cols(v).shape[1])), ()),
    ]


def in_array_values():
    """Every hostile value of an InputArray (also a Vec/Matx input, which cv2 converts alike)."""
    return (_dtype_values() + _shape_values() + _layout_values() + _sequence_values()
            + _scalar_values() + _value_values() + _huge_values())


def out_array_values():
    z = lambda shape, dt=np.float64: (lambda v, c: np.zeros(shape, dt))  # noqa: E731
    out = [(f"dtype-{np.dtype(dt).name}", z((3, 1), dt), ()) for dt in (
        np.bool_, np.int8, np.uint8, np.int16, np.uint16, np.int32, np.uint32, np.int64,
        np.uint64, np.float16, np.float32, np.float64, np.longdouble, np.complex64,
        np.complex128, object, np.str_)]
    out += [
        ("dtype-datetime64", lambda v, c: np.zeros((3, 1), "datetime64[s]"), ()),
        ("dtype-float64-bigendian", z((3, 1), ">f8"), ()),
        ("dtype-record", z((3, 1), [("a", "<f8")]), ()),
        ("0d", lambda v, c: np.array(0.0), ()),
        ("1d-len3", z((3,)), ()),
        ("empty", z((0,)), ()),
        ("0-rows", z((0, 3)), ()),
        ("shape-1x3", z((1, 3)), ()),
        ("shape-3x3", z((3, 3)), ()),
        ("shape-5x7", z((5, 7)), ()),
        ("shape-4x1x3", z((4, 1, 3)), ()),
        ("shape-3x1x1x1", z((3, 1, 1, 1)), ()),
        ("shape-2x2x2x2x2", z((2, 2, 2, 2, 2)), ()),
        ("shape-0-channels", z((3, 1, 0)), ()),
        ("shape-513-channels", z((3, 1, 513)), ()),
        ("32d", z((1,) * 31 + (3,)), ()),
        ("large-10**6x3", z((10**6, 3)), ()),
        ("transposed", lambda v, c: np.zeros((1, 3)).T, ()),
        ("transposed-3x3", lambda v, c: np.zeros((3, 3)).T, ()),
        ("fortran-5x4", lambda v, c: np.zeros((5, 4), order="F"), ()),
        ("strided", lambda v, c: np.zeros((6, 2))[::2, :1], ()),
        ("reversed", lambda v, c: np.zeros((3, 1))[::-1], ()),
        ("zero-stride-writeable", lambda v, c: as_strided(np.zeros(3), shape=(3, 3), strides=(0, 8)), ()),
        ("huge-2**31-rows-writeable", lambda v, c: _huge_rows(np.zeros((1, 3)), writeable=True), ()),
        ("huge-2**31-rows-readonly", lambda v, c: _huge_rows(np.zeros((1, 3))), ()),
        ("unaligned-writeable", lambda v, c: _unaligned(np.zeros((3, 1)), True), ()),
        ("record-field-view", lambda v, c: _field_view(np.zeros((3, 1))), ()),
        ("readonly", lambda v, c: _readonly(np.zeros((3, 1))), ()),
        ("readonly-3x3", lambda v, c: _readonly(np.zeros((3, 3))), ()),
        ("matrix-subclass", lambda v, c: np.asmatrix(np.zeros((3, 1))), ()),
        ("alias-of-an-input", lambda v, c: c.alias, ()),
        ("list", lambda v, c: [0.0, 0.0, 0.0], ()),
        ("tuple", lambda v, c: (0.0, 0.0, 0.0), ()),
        ("int", lambda v, c: 0, ()),
        ("int-2**70", lambda v, c: 2**70, ()),
        ("float", lambda v, c: 1.5, ()),
        ("str", lambda v, c: "out", ()),
        ("bytearray", lambda v, c: bytearray(24), ()),
        ("object", lambda v, c: object(), ()),
        ("struct", lambda v, c: c.struct("RansacReport"), ()),
        ("None", lambda v, c: None, ()),
    ]
    return out


def out_arrays_values():
    return [
        ("None", lambda v, c: None, ()),
        ("list-empty", lambda v, c: [], ()),
        ("tuple-empty", lambda v, c: (), ()),
        ("list-of-None", lambda v, c: [None] * 4, ()),
        ("list-float64-3x1", lambda v, c: [np.zeros((3, 1)) for _ in range(4)], ()),
        ("list-same-array-x4", lambda v, c: [np.zeros((3, 1))] * 4, ()),
        ("list-one", lambda v, c: [np.zeros((3, 1))], ()),
        ("list-100", lambda v, c: [np.zeros((3, 1)) for _ in range(100)], ()),
        ("list-int8", lambda v, c: [np.zeros((3, 1), np.int8) for _ in range(4)], ()),
        ("list-complex", lambda v, c: [np.zeros((3, 1), np.complex128) for _ in range(4)], ()),
        ("list-object-dtype", lambda v, c: [np.zeros((3, 1), object) for _ in range(4)], ()),
        ("list-0d", lambda v, c: [np.array(0.0) for _ in range(4)], ()),
        ("list-wrong-shape", lambda v, c: [np.zeros((7, 5)) for _ in range(4)], ()),
        ("list-readonly", lambda v, c: [_readonly(np.zeros((3, 1))) for _ in range(4)], ()),
        ("list-strided", lambda v, c: [np.zeros((6, 2))[::2, :1] for _ in range(4)], ()),
        ("list-huge-writeable", lambda v, c: [_huge_rows(np.zeros((1, 3)), writeable=True)], ()),
        ("list-numbers", lambda v, c: [1.0, 2.0], ()),
        ("list-str", lambda v, c: ["a", "b"], ()),
        ("list-mixed", lambda v, c: [np.zeros((3, 1)), "x", None], ()),
        ("list-of-lists", lambda v, c: [[0.0, 0.0, 0.0]], ()),
        ("tuple-of-arrays", lambda v, c: tuple(np.zeros((3, 1)) for _ in range(4)), ()),
        ("array-2d", lambda v, c: np.zeros((4, 3)), ()),
        ("array-3d", lambda v, c: np.zeros((4, 3, 1)), ()),
        ("array-0d", lambda v, c: np.array(0.0), ()),
        ("str", lambda v, c: "abc", ()),
        ("bytes", lambda v, c: b"abc", ()),
        ("int", lambda v, c: 4, ()),
        ("float", lambda v, c: 1.5, ()),
        ("dict", lambda v, c: {0: np.zeros((3, 1))}, ()),
        ("set", lambda v, c: {1, 2}, ()),
        ("generator", lambda v, c: (np.zeros((3, 1)) for _ in range(4)), ()),
        ("range-2**40", lambda v, c: range(2**40), ()),
        ("range-2**20-plus-1", lambda v, c: range(2**20 + 1), ()),
        ("list-10**5-None", lambda v, c: [None] * 10**5, ()),
        ("array-huge-2d-writeable", lambda v, c: _huge_rows(np.zeros((1, 3)), writeable=True), ()),
        ("array-huge-2d-readonly", lambda v, c: _huge_rows(np.zeros((1, 3))), ()),
        ("bad-len-sequence", lambda v, c: _BadLen(), ("own-exception",)),
        ("bad-item-sequence", lambda v, c: _BadItems(), ("own-exception",)),
        ("struct", lambda v, c: c.struct("RansacReport"), ()),
    ]


def _number_wrong_types():
    return [
        ("None", lambda v, c: None, ()),
        ("str", lambda v, c: "1", ()),
        ("bytes", lambda v, c: b"1", ()),
        ("complex", lambda v, c: 1 + 0j, ()),
        ("list", lambda v, c: [1], ()),
        ("tuple", lambda v, c: (1,), ()),
        ("dict", lambda v, c: {}, ()),
        ("object", lambda v, c: object(), ()),
        ("array-1d", lambda v, c: np.array([1.0]), ()),
        ("array-2x2", lambda v, c: np.ones((2, 2)), ()),
        ("array-0d-float", lambda v, c: np.array(1.0), ()),
        ("array-0d-int", lambda v, c: np.array(1), ()),
        ("array-0d-bool", lambda v, c: np.array(True), ()),
        ("array-0d-complex", lambda v, c: np.array(1j), ()),
        ("array-0d-object", lambda v, c: np.array(None, dtype=object), ()),
        ("array-0d-str", lambda v, c: np.array("1"), ()),
        ("huge-broadcast", lambda v, c: np.broadcast_to(np.float64(1.0), (HUGE,)), ()),
        ("np-complex", lambda v, c: np.complex128(1), ()),
        ("np-datetime", lambda v, c: np.datetime64(1, "s"), ()),
        ("struct", lambda v, c: c.struct("RansacParams"), ()),
    ]


def double_values():
    return [
        ("nan", lambda v, c: NAN, ()),
        ("inf", lambda v, c: INF, ()),
        ("neg-inf", lambda v, c: -INF, ()),
        ("zero", lambda v, c: 0.0, ()),
        ("neg-zero", lambda v, c: -0.0, ()),
        ("negative", lambda v, c: -1.0, ()),
        ("max-double", lambda v, c: 1.7e308, ()),
        ("denormal", lambda v, c: 5e-324, ()),
        ("tiny", lambda v, c: 1e-300, ()),
        ("huge", lambda v, c: 1e300, ()),
        ("int", lambda v, c: 1000, ()),
        ("int-2**40", lambda v, c: 2**40, ()),
        ("int-2**70", lambda v, c: 2**70, ()),
        ("int-2**1100", lambda v, c: 2**1100, ()),
        ("bool", lambda v, c: True, ()),
        ("np-float32", lambda v, c: np.float32(1000.0), ()),
        ("np-float16", lambda v, c: np.float16(1000.0), ()),
        ("np-longdouble", lambda v, c: np.longdouble(1000.0), ()),
        ("np-longdouble-huge", lambda v, c: np.longdouble("1e4000"), ()),
        ("np-int64", lambda v, c: np.int64(1000), ()),
        ("np-uint64-max", lambda v, c: np.uint64(2**64 - 1), ()),
        ("np-bool", lambda v, c: np.bool_(True), ()),
        ("np-nan", lambda v, c: np.float64("nan"), ()),
        ("array-0d-nan", lambda v, c: np.array(NAN), ()),
    ] + _number_wrong_types()


def int_values():
    return [
        ("zero", lambda v, c: 0, ()),
        ("negative", lambda v, c: -1, ()),
        ("99", lambda v, c: 99, ()),
        ("int-max", lambda v, c: INT_MAX, ()),
        ("int-min", lambda v, c: INT_MIN, ()),
        ("2**31", lambda v, c: 2**31, ()),
        ("-2**31-1", lambda v, c: -2**31 - 1, ()),
        ("2**40", lambda v, c: 2**40, ()),
        ("-2**40", lambda v, c: -2**40, ()),
        ("2**63", lambda v, c: 2**63, ("overflow",)),
        ("-2**63-1", lambda v, c: -2**63 - 1, ("overflow",)),
        ("2**70", lambda v, c: 2**70, ("overflow",)),
        ("np-int64-2**40", lambda v, c: np.int64(2**40), ()),
        ("np-uint64-max", lambda v, c: np.uint64(2**64 - 1), ("overflow",)),
        ("np-int8", lambda v, c: np.int8(-1), ()),
        ("np-uint32-max", lambda v, c: np.uint32(2**32 - 1), ()),
        ("bool", lambda v, c: True, ()),
        ("np-bool", lambda v, c: np.bool_(False), ()),
        ("float", lambda v, c: 1.0, ()),
        ("float-nan", lambda v, c: NAN, ()),
        ("float-inf", lambda v, c: INF, ()),
        ("np-float64", lambda v, c: np.float64(1.0), ()),
    ] + _number_wrong_types()


def bool_values():
    return [
        ("false", lambda v, c: False, ()),
        ("int-0", lambda v, c: 0, ()),
        ("int-2", lambda v, c: 2, ()),
        ("int-neg", lambda v, c: -1, ()),
        ("int-2**70", lambda v, c: 2**70, ()),
        ("np-bool", lambda v, c: np.bool_(False), ()),
        ("np-int64", lambda v, c: np.int64(5), ()),
        ("np-uint64-max", lambda v, c: np.uint64(2**64 - 1), ()),
        ("float", lambda v, c: 1.0, ()),
        ("float-nan", lambda v, c: NAN, ()),
    ] + _number_wrong_types()


def point_values():
    return [
        ("nan", lambda v, c: (NAN, NAN), ()),
        ("inf", lambda v, c: (INF, -INF), ()),
        ("max-double", lambda v, c: (1.7e308, -1.7e308), ()),
        ("zero", lambda v, c: (0.0, 0.0), ()),
        ("denormal", lambda v, c: (5e-324, 5e-324), ()),
        ("ints", lambda v, c: (1, 2), ()),
        ("int-2**1100", lambda v, c: (2**1100, 0.0), ()),
        ("bools", lambda v, c: (True, False), ()),
        ("len-0", lambda v, c: (), ()),
        ("len-1", lambda v, c: (1.0,), ()),
        ("len-3", lambda v, c: (1.0, 2.0, 3.0), ()),
        ("list", lambda v, c: [1.0, 2.0], ()),
        ("list-wrong", lambda v, c: [1.0, "a"], ()),
        ("list-None", lambda v, c: [None, None], ()),
        ("array", lambda v, c: np.array([1.0, 2.0]), ()),
        ("array-int8", lambda v, c: np.array([1, 2], np.int8), ()),
        ("array-complex", lambda v, c: np.array([1, 2], np.complex128), ()),
        ("array-object", lambda v, c: np.array([1.0, None], dtype=object), ()),
        ("array-2x1", lambda v, c: np.zeros((2, 1)), ()),
        ("array-2x2", lambda v, c: np.zeros((2, 2)), ()),
        ("array-0d", lambda v, c: np.array(1.0), ()),
        ("array-huge", lambda v, c: np.broadcast_to(np.float64(1.0), (HUGE,)), ()),
        ("nested", lambda v, c: ((1.0, 2.0), (3.0, 4.0)), ()),
        ("str-2", lambda v, c: "xy", ()),
        ("str", lambda v, c: "x", ()),
        ("bytes-2", lambda v, c: b"xy", ()),
        ("range", lambda v, c: range(2), ()),
        ("dict", lambda v, c: {0: 1.0, 1: 2.0}, ()),
        ("float", lambda v, c: 1.5, ()),
        ("int", lambda v, c: 1, ()),
        ("None", lambda v, c: None, ()),
        ("object", lambda v, c: object(), ()),
        ("bad-len-sequence", lambda v, c: _BadLen(), ("own-exception",)),
        ("bad-item-sequence", lambda v, c: _BadItems(), ("own-exception",)),
        ("struct", lambda v, c: c.struct("RansacParams"), ()),
    ]


def size_values():
    """cv::Size arguments (cv2: a sequence of exactly two integers)."""
    return [
        ("zero", lambda v, c: (0, 0), ()),
        ("negative", lambda v, c: (-1, 5), ()),
        ("one", lambda v, c: (1, 1), ()),
        ("int-max", lambda v, c: (INT_MAX, INT_MAX), ()),
        ("int-min", lambda v, c: (INT_MIN, 3), ()),
        ("beyond-int", lambda v, c: (2**31, 1), ()),
        ("int-2**70", lambda v, c: (2**70, 1), ()),
        ("floats", lambda v, c: (2272.0, 1704.0), ()),
        ("float-fraction", lambda v, c: (2272.5, 1704.0), ()),
        ("nan", lambda v, c: (NAN, NAN), ()),
        ("bools", lambda v, c: (True, True), ()),
        ("np-ints", lambda v, c: (np.int64(2272), np.int32(1704)), ()),
        ("len-0", lambda v, c: (), ()),
        ("len-1", lambda v, c: (2272,), ()),
        ("len-3", lambda v, c: (2272, 1704, 1), ()),
        ("list", lambda v, c: [2272, 1704], ()),
        ("list-wrong", lambda v, c: [2272, "a"], ()),
        ("array", lambda v, c: np.array([2272, 1704]), ()),
        ("array-float", lambda v, c: np.array([2272.0, 1704.0]), ()),
        ("array-2x1", lambda v, c: np.array([[2272], [1704]]), ()),
        ("array-0d", lambda v, c: np.array(5), ()),
        ("array-huge", lambda v, c: np.broadcast_to(np.int32(1), (HUGE,)), ()),
        ("str-2", lambda v, c: "xy", ()),
        ("bytes-2", lambda v, c: b"xy", ()),
        ("range", lambda v, c: range(2), ()),
        ("dict", lambda v, c: {0: 1, 1: 2}, ()),
        ("int", lambda v, c: 1, ()),
        ("float", lambda v, c: 1.5, ()),
        ("None", lambda v, c: None, ()),
        ("object", lambda v, c: object(), ()),
        ("bad-len-sequence", lambda v, c: _BadLen(), ("own-exception",)),
        ("bad-item-sequence", lambda v, c: _BadItems(), ("own-exception",)),
        ("struct", lambda v, c: c.struct("RansacParams"), ()),
    ]


def string_values(reader):
    """File and directory names. Every name a writer may create lies in the child's private
    directory; readers also get files of hostile content (written anew for each case)."""
    out = [
        ("empty", lambda v, c: "", ()),
        ("the-directory", lambda v, c: c.tmp, ()),
        ("missing-directory", lambda v, c: c.path("no-such-dir/x.yml"), ()),
        ("under-a-file", lambda v, c: os.path.join(c.block_file, "x.yml"), ()),
        ("json", lambda v, c: c.path("hostile.json"), ()),
        ("xml", lambda v, c: c.path("hostile.xml"), ()),
        ("gz", lambda v, c: c.path("hostile.yml.gz"), ()),
        ("no-extension", lambda v, c: c.path("hostile"), ()),
        ("unicode", lambda v, c: c.path("hostile-\u00e4\u00df\u6f22.yml"), ()),
        ("spaces-newline", lambda v, c: c.path("hostile name\n.yml"), ()),
        ("name-too-long", lambda v, c: c.path("x" * 300 + ".yml"), ()),
        ("path-too-long", lambda v, c: c.path("y" * 5000), ()),
        ("embedded-nul", lambda v, c: c.path("hostile.yml") + "\0tail", ()),
        ("lone-surrogate", lambda v, c: c.path("\ud800.yml"), ()),
        ("np-str", lambda v, c: np.str_(c.path("hostile-np.yml")), ()),
        ("bytes", lambda v, c: c.path("hostile-b.yml").encode(), ()),
        ("bytearray", lambda v, c: bytearray(c.path("hostile-ba.yml").encode()), ()),
        ("pathlib", lambda v, c: Path(c.path("hostile-p.yml")), ()),
        ("array-0d-str", lambda v, c: np.array(c.path("hostile-a.yml")), ()),
        ("list-str", lambda v, c: [c.path("hostile-l.yml")], ()),
        ("int", lambda v, c: 0, ()),
        ("float", lambda v, c: 1.5, ()),
        ("None", lambda v, c: None, ()),
        ("object", lambda v, c: object(), ()),
        ("struct", lambda v, c: c.struct("BlockOptions"), ()),
    ]
    if reader:
        huge = (b"%YAML:1.0\n---\ncamera: { image_size: [ 10, 10 ], principal_distance_px: 5 }\n"
                b"images: [ 'a' ]\nobservations: !!opencv-matrix\n  rows: 1000000000\n"
                b"  cols: 4\n  dt: d\n  data: [ 0, 1, 2, 3 ]\n")
        out += [
            ("the-block-file", lambda v, c: c.block_file, ()),
            ("the-result-file", lambda v, c: c.result_file, ()),
            ("file-empty", lambda v, c: c.fresh("hostile-empty.yml", b""), ()),
            ("file-garbage", lambda v, c: c.fresh("hostile-garbage.yml", bytes(range(256)) * 8), ()),
            ("file-yaml-scalar", lambda v, c: c.fresh("hostile-scalar.yml", b"%YAML:1.0\n---\nx: 1\n"), ()),
            ("file-json-array", lambda v, c: c.fresh("hostile-array.json", b"[1, 2, 3]"), ()),
            ("file-huge-matrix-header", lambda v, c: c.fresh("hostile-huge.yml", huge), ()),
            ("dev-null", lambda v, c: "/dev/null", ()),
        ]
    return out


def strings_values():
    """std::vector<String> (one name per photograph in the valid call)."""
    def n(v):
        return len(v) if v is not None else 1
    return [
        ("None", lambda v, c: None, ()),
        ("list-empty", lambda v, c: [], ()),
        ("tuple", lambda v, c: tuple(v), ("same-as-valid",)),
        ("one-more", lambda v, c: list(v) + ["extra"], ()),
        ("one-less", lambda v, c: list(v)[:-1], ()),
        ("a-str", lambda v, c: "abcdef"[: n(v)], ()),
        ("duplicates", lambda v, c: ["same"] * n(v), ()),
        ("empty-names", lambda v, c: [""] * n(v), ()),
        ("None-items", lambda v, c: [None] * n(v), ()),
        ("spaces", lambda v, c: [f"a b {i}" for i in range(n(v))], ()),
        ("unicode", lambda v, c: [f"\u00e4\u6f22{i}" for i in range(n(v))], ()),
        ("lone-surrogate", lambda v, c: ["\ud800"] * n(v), ()),
        ("embedded-nul", lambda v, c: [f"a\0{i}" for i in range(n(v))], ()),
        ("long-names", lambda v, c: [f"{i}" + "x" * 10**5 for i in range(n(v))], ()),
        ("bytes", lambda v, c: [f"b{i}".encode() for i in range(n(v))], ()),
        ("ints", lambda v, c: list(range(n(v))), ()),
        ("mixed", lambda v, c: ["a"] + [1] * (n(v) - 1), ()),
        ("np-array-str", lambda v, c: np.array([f"n{i}" for i in range(n(v))]), ()),
        ("np-array-2d", lambda v, c: np.array([[f"n{i}" for i in range(n(v))]]), ()),
        ("np-array-float", lambda v, c: np.zeros(n(v)), ()),
        ("10**5-names", lambda v, c: [f"n{i}" for i in range(10**5)], ()),
        ("range-2**40", lambda v, c: range(2**40), ()),
        ("generator", lambda v, c: (f"g{i}" for i in range(n(v))), ()),
        ("dict", lambda v, c: {"a": 1}, ()),
        ("int", lambda v, c: 3, ()),
        ("object", lambda v, c: object(), ()),
        ("bad-len-sequence", lambda v, c: _BadLen(), ("own-exception",)),
        ("bad-item-sequence", lambda v, c: _BadItems(), ("own-exception",)),
    ]


def structs_values(struct_name, struct_names):
    """std::vector<Struct> (cv2: any sequence of that struct)."""
    def first(v, c):
        return list(v)[0] if v else c.struct(struct_name)
    out = [
        ("None", lambda v, c: None, ()),
        ("list-empty", lambda v, c: [], ()),
        ("tuple", lambda v, c: tuple(v), ("same-as-valid",)),
        ("bare-struct", lambda v, c: first(v, c), ()),
        ("default-structs", lambda v, c: [c.struct(struct_name) for _ in v], ()),
        ("one", lambda v, c: [first(v, c)], ()),
        ("one-more", lambda v, c: list(v) + [first(v, c)], ()),
        ("1000", lambda v, c: [first(v, c)] * 1000, ()),
        ("None-items", lambda v, c: [None] * len(v), ()),
        ("mixed", lambda v, c: [first(v, c), 1.0], ()),
        ("str", lambda v, c: struct_name, ()),
        ("array", lambda v, c: np.zeros(3), ()),
        ("dict", lambda v, c: {0: first(v, c)}, ()),
        ("generator", lambda v, c: (x for x in v), ()),
        ("range-2**40", lambda v, c: range(2**40), ()),
        ("int", lambda v, c: 0, ()),
        ("bad-len-sequence", lambda v, c: _BadLen(), ("own-exception",)),
        ("bad-item-sequence", lambda v, c: _BadItems(), ("own-exception",)),
    ]
    for other in struct_names:
        if other != struct_name:
            out.append((f"list-of-{other}", lambda v, c, o=other: [c.struct(o)] * len(v), ()))
    return out


def struct_values(struct_name, struct_names):
    out = [
        ("None", lambda v, c: None, ()),
        ("int", lambda v, c: 0, ()),
        ("str", lambda v, c: struct_name, ()),
        ("dict", lambda v, c: {}, ()),
        ("tuple", lambda v, c: (1.0, 2.0), ()),
        ("array", lambda v, c: np.zeros(3), ()),
        ("object", lambda v, c: object(), ()),
        ("the-class", lambda v, c: c.rs.struct_class(struct_name), ()),
    ]
    for other in struct_names:
        if other != struct_name:
            out.append((f"a-{other}", lambda v, c, o=other: c.struct(o), ()))
    return out


# Values of the struct fields, by C++ type: the ones a setter accepts (used in function calls) and
# the wrong types (for the setters themselves).
def field_values(ctype):
    t = ctype.strip()
    if t == "double":
        return [(n, (lambda x: lambda: x)(x), ()) for n, x in [
            ("nan", NAN), ("inf", INF), ("neg-inf", -INF), ("zero", 0.0), ("negative", -1.0),
            ("max-double", 1.7e308), ("denormal", 5e-324), ("neg-zero", -0.0)]]
    if t == "int":
        return [(n, (lambda x: lambda: x)(x), ()) for n, x in [
            ("zero", 0), ("negative", -1), ("99", 99), ("int-max", INT_MAX), ("int-min", INT_MIN)]]
    if t == "int64":
        return [(n, (lambda x: lambda: x)(x), ()) for n, x in [
            ("negative", -1), ("int64-max", 2**63 - 1), ("int64-min", -2**63), ("2**40", 2**40)]]
    if t == "bool":
        return [("false", lambda: False, ()), ("true", lambda: True, ())]
    m = re.fullmatch(r"Vec(\d)d", t)
    if m:
        k = int(m.group(1))
        return [("nan", lambda: (NAN,) * k, ()), ("inf", lambda: (INF,) * k, ()),
                ("zeros", lambda: (0.0,) * k, ()), ("huge", lambda: (1.7e308,) * k, ()),
                ("denormal", lambda: (5e-324,) * k, ())]
    m = re.fullmatch(r"Matx(\d)(\d)d", t)
    if m:
        shape = (int(m.group(1)), int(m.group(2)))
        return [("nan", lambda: np.full(shape, NAN), ()), ("inf", lambda: np.full(shape, INF), ()),
                ("zeros", lambda: np.zeros(shape), ()), ("ones", lambda: np.ones(shape), ()),
                ("huge", lambda: np.full(shape, 1.7e308), ()),
                ("reflection", lambda: -np.eye(*shape), ())]
    if t == "Size":
        return [(n, (lambda x: lambda: x)(x), ()) for n, x in [
            ("zero", (0, 0)), ("negative", (-1, 5)), ("one", (1, 1)), ("int-max", (INT_MAX, INT_MAX)),
            ("int-min", (INT_MIN, 3))]]
    if t == "Vec2i":
        return [(n, (lambda x: lambda: x)(x), ()) for n, x in [
            ("zeros", (0, 0)), ("negative", (-1, -5)), ("same", (1, 1)),
            ("int-max", (INT_MAX, INT_MIN)), ("99", (99, 0))]]
    if t == "Vec3i":
        return [(n, (lambda x: lambda: x)(x), ()) for n, x in [
            ("zeros", (0, 0, 0)), ("negative", (-1, -5, -7)), ("same", (1, 1, 1)),
            ("int-max", (INT_MAX, INT_MIN, INT_MAX)), ("99", (99, 0, 1))]]
    if t == "Point2d":
        return [(n, (lambda x: lambda: x)(x), ()) for n, x in [
            ("nan", (NAN, NAN)), ("inf", (INF, -INF)), ("huge", (1.7e308, 0.0)),
            ("centre-marker", (-1.0, -1.0)), ("zero", (0.0, 0.0)), ("denormal", (5e-324, 5e-324)),
            ("1e9", (1e9, -1e9))]]
    if t == "std::string":
        return [(n, (lambda x: lambda: x)(x), ()) for n, x in [
            ("empty", ""), ("long", "x" * 10**5), ("unicode", "\u00e4\u6f22\u2028"),
            ("embedded-nul", "a\0b"), ("lone-surrogate", "\ud800"), ("yaml", "a\nb: [c, {d")]]
    if t == "std::vector<double>":
        return [("empty", lambda: [], ()), ("nan", lambda: [NAN], ()),
                ("1000", lambda: [1.0] * 1000, ())]
    if t == "std::vector<int>":
        return [("empty", lambda: [], ()), ("negative", lambda: [-1, -5], ()),
                ("int-max", lambda: [INT_MAX], ())]
    if t == "std::vector<std::string>":
        return [("empty", lambda: (), ()), ("one", lambda: ("camera 0: K1 K3 -0.973",), ()),
                ("unicode", lambda: ("\u00e4\u6f22", ""), ()),
                ("embedded-nul", lambda: ("a\0b",), ()),
                ("long", lambda: ("x" * 10**5,) * 3, ())]
    m = re.fullmatch(r"std::vector<(\w+)>", t)
    if m:
        return [("empty", lambda: (), ()), ("three", lambda n=m.group(1): "STRUCTS:" + n, ())]
    return None


def setter_wrong_values(ctype):
    """Wrong-type values for a setter of a field of type ctype (on top of field_values)."""
    common = [
        ("None", lambda: None, ()), ("str", lambda: "x", ()), ("object", lambda: object(), ()),
        ("dict", lambda: {}, ()), ("complex", lambda: 1j, ()),
        ("int-2**70", lambda: 2**70, ("overflow",)), ("int-2**40", lambda: 2**40, ()),
        ("int-2**63", lambda: 2**63, ("overflow",)), ("float", lambda: 1.5, ()),
        ("bool", lambda: True, ()), ("np-float32", lambda: np.float32(2), ()),
        ("np-int64", lambda: np.int64(2), ()), ("np-uint64-max", lambda: np.uint64(2**64 - 1), ("overflow",)),
        ("array-0d", lambda: np.array(1.0), ()), ("array-0d-object", lambda: np.array(None, object), ()),
        ("array-1d", lambda: np.ones(3), ()), ("array-4", lambda: np.ones(4), ()),
        ("array-3x3", lambda: np.eye(3), ()), ("array-3x3-int8", lambda: np.eye(3, dtype=np.int8), ()),
        ("array-3x3-float32", lambda: np.eye(3, dtype=np.float32), ()),
        ("array-3x3-complex", lambda: np.eye(3, dtype=np.complex128), ()),
        ("array-3x3-object", lambda: np.eye(3).astype(object), ()),
        ("array-3x3-bigendian", lambda: np.eye(3).astype(">f8"), ()),
        ("array-3x3-transposed", lambda: np.arange(9.0).reshape(3, 3).T, ()),
        ("array-3x3-strided", lambda: np.eye(6)[::2, ::2], ()),
        ("array-9", lambda: np.ones(9), ()), ("array-3x1x3", lambda: np.ones((3, 1, 3)), ()),
        ("array-empty", lambda: np.zeros(0), ()), ("array-0x3", lambda: np.zeros((0, 3)), ()),
        ("array-huge", lambda: np.broadcast_to(np.float64(1.0), (HUGE,)), ()),
        ("array-huge-2d", lambda: np.broadcast_to(np.float64(1.0), (HUGE, 3)), ()),
        ("array-huge-3x3-rows", lambda: np.broadcast_to(np.float64(1.0), (3, HUGE)), ()),
        ("list-3", lambda: [1.0, 2.0, 3.0], ()), ("list-str", lambda: ["a"], ()),
        ("list-None", lambda: [None], ()), ("list-bigint", lambda: [2**70], ("overflow",)),
        ("list-2**40", lambda: [2**40], ()),
        ("tuple-3", lambda: (1.0, 2.0, 3.0), ()), ("tuple-4", lambda: (1.0, 2.0, 3.0, 4.0), ()),
        ("tuple-2", lambda: (1.0, 2.0), ()), ("tuple-str", lambda: ("a", "b", "c"), ()),
        ("tuple-bigint", lambda: (2**70, 0.0, 0.0), ()),
        ("tuple-nested", lambda: ((1.0,), (2.0,), (3.0,)), ()),
        ("tuple-long", lambda: tuple(range(10**5)), ()),
        ("bad-len-sequence", lambda: _BadLen(), ("own-exception",)),
        ("bad-item-sequence", lambda: _BadItems(), ("own-exception",)),
        ("generator", lambda: (x for x in range(3)), ()),
        ("range-2**31", lambda: range(HUGE), ()),
        ("range-2**40", lambda: range(2**40), ()),
    ]
    return common


# ---- signatures and argument kinds --------------------------------------------------------------

_SIG = re.compile(r"^(\w+)\((.*)\)\s*->\s*(.*)$")


def signatures(fn, name):
    """The cv2-style signature lines of a function's __doc__: [(required, optional, outputs)]."""
    out = []
    for line in (getattr(fn, "__doc__", None) or "").splitlines():
        m = _SIG.match(line.strip())
        if not m or m.group(1) != name:
            continue
        args = m.group(2)
        req_part, _, opt_part = args.partition("[")
        req = [a.strip() for a in req_part.split(",") if a.strip()]
        opt = [a.strip(" ,[]") for a in ("[" + opt_part).split("[")] if opt_part else []
        opt = [a for a in opt if a]
        outs = [o.strip() for o in m.group(3).split(",") if o.strip() and o.strip() != "None"]
        out.append((req, opt, outs))
    return out


def module_functions(mod):
    """The public functions of the module (not classes, not the error class)."""
    names = []
    for n in sorted(dir(mod)):
        if n.startswith("_"):
            continue
        o = getattr(mod, n)
        if callable(o) and not isinstance(o, type):
            names.append(n)
    return names


def _param(text):
    t = text.split("=")[0].strip()
    m = re.match(r"(.*?)(\w+)$", t)
    return m.group(1).strip(), m.group(2)


def argument_types(functions):
    """{python function name: {argument: C++ type}} from the parsed headers (all overloads)."""
    types = {}
    for f in functions:
        d = types.setdefault(f.py_name, {})
        for p in f.params:
            ctype, name = _param(p)
            d[name] = ctype
    return types


def kind_of(ctype, struct_names):
    t = ctype.replace("CV_OUT", "").replace("const", "").replace("&", "").strip()
    t = t.replace("cv::", "").replace("resection::", "")
    if "CV_OUT" in ctype:
        return "out_array" if t == "Mat" else "cv_out"  # a CV_OUT Mat& is an argument in cv2
    if t == "String":
        return "string"
    if t == "std::vector<String>":
        return "strings"
    m = re.fullmatch(r"std::vector<(\w+)>", t)
    if m and m.group(1) in struct_names:
        return "structs:" + m.group(1)
    if t == "InputArray" or re.fullmatch(r"Vec\dd|Matx\d\dd", t):
        return "in_array"
    if t == "OutputArray":
        return "out_array"
    if t == "OutputArrayOfArrays":
        return "out_arrays"
    if t in ("double", "int", "bool"):
        return t
    if t == "Point2d":
        return "point"
    if t == "Size":
        return "size"
    if t in struct_names:
        return "struct:" + t
    return None


# ---- the cases ----------------------------------------------------------------------------------

class Case:
    __slots__ = ("id", "run", "flags")

    def __init__(self, cid, run, flags=()):
        self.id, self.run, self.flags = cid, run, tuple(flags)


def _fail(msg):
    def run(rs, ctx):
        raise AssertionError(msg)
    return run


def _call_case(fname, req, opt, spoil=None, extra_pos=0, extra_kw=None):
    """A call of one overload: the valid arguments with `spoil` = (arg, make) applied."""
    def run(rs, ctx):
        vals = dict(ctx.valid[fname])
        ctx.alias = None
        for v in vals.values():  # an input array an output may alias
            if isinstance(v, np.ndarray) and v.dtype == np.float64 and v.flags.writeable:
                ctx.alias = v
                break
        if spoil is not None:
            arg, make = spoil
            vals[arg] = make(vals.get(arg), ctx)
        pos = [vals[a] for a in req]
        kw = {a: vals[a] for a in opt if a in vals}
        pos += [None] * extra_pos
        if extra_kw:
            kw.update(extra_kw)
        return getattr(rs.mod, fname)(*pos, **kw)
    return run


def _struct_field_spoil(struct_name, field, make_value):
    """A make() for a struct argument: the valid struct (or a default one) with one field set."""
    def make(valid, ctx):
        obj = ctx.rs.struct_class(struct_name)() if valid is None else type(valid)()
        if valid is not None:
            for f in ctx.struct_fields[struct_name]:
                setattr(obj, f, getattr(valid, f))
        value = make_value()
        if isinstance(value, str) and value.startswith("STRUCTS:"):
            value = tuple(ctx.struct(value[len("STRUCTS:"):]) for _ in range(3))
        setattr(obj, field, value)
        return obj
    return make


def _first_item_spoil(struct_name, field, make_value):
    """A make() for a sequence-of-structs argument: the valid items, the first with one field set."""
    spoil = _struct_field_spoil(struct_name, field, make_value)

    def make(valid, ctx):
        items = list(valid) if valid else [None]
        return [spoil(items[0], ctx)] + items[1:]
    return make


def _scale_case(fname, req, opt, args, npoints):
    def run(rs, ctx):
        vals = dict(ctx.valid[fname])
        for a in args:
            v = np.asarray(vals[a])
            reps = -(-npoints // len(v))
            vals[a] = np.tile(v, (reps, 1))[:npoints]
        pos = [vals[a] for a in req]
        kw = {a: vals[a] for a in opt if a in vals}
        return getattr(rs.mod, fname)(*pos, **kw)
    return run


def _setter_case(struct_name, field, make_value):
    def run(rs, ctx):
        obj = rs.struct_class(struct_name)()
        value = make_value()
        if isinstance(value, str) and value.startswith("STRUCTS:"):
            value = tuple(ctx.struct(value[len("STRUCTS:"):]) for _ in range(3))
        setattr(obj, field, value)
        return SetterResult(getattr(obj, field), repr(obj))
    return run


class SetterResult:
    """A setter case's outcome: the value read back (may hold the NaN that was set) and repr()."""

    def __init__(self, value, text):
        self.value, self.text = value, text

    def __repr__(self):
        return f"SetterResult({self.value!r})"


def build_cases(mod, header_api=None):
    """Every case for the functions and struct classes of `mod` (deterministic order)."""
    functions, structs, _ = header_api or support.parse_headers()
    struct_names = sorted(structs)
    types = argument_types(functions)
    cases = []

    def add(cid, run, flags=()):
        cases.append(Case(cid, run, flags))

    for fname in module_functions(mod):
        fn = getattr(mod, fname)
        sigs = signatures(fn, fname)
        if fname not in VALID:
            add(f"{fname}/valid", _fail(f"{fname} has no valid call in hostile_inputs.VALID"))
            continue
        if not sigs and fname not in EXTRA_FUNCTIONS:
            add(f"{fname}/valid", _fail(f"{fname}.__doc__ has no signature line"))
            continue
        if not sigs:
            sigs = [([], [], [])]
        for k, (req, opt, _outs) in enumerate(sigs):
            prefix = fname if len(sigs) == 1 else f"{fname}#{k + 1}"
            add(f"{prefix}/valid", _call_case(fname, req, opt))
            # arity and keywords
            add(f"{prefix}/extra-positional",
                _call_case(fname, req, opt, extra_pos=len(req) + len(opt) + 1))
            add(f"{prefix}/unknown-keyword", _call_case(fname, req, opt, extra_kw={"hostile": 1}))
            add(f"{prefix}/no-arguments", lambda rs, ctx, f=fname: getattr(rs.mod, f)())
            for n in scales(fname):
                exp = round(math.log10(n))
                add(f"{prefix}/scale-{'10**%d' % exp if n == 10**exp else n}-points",
                    _scale_case(fname, req, opt, SCALE_ARGS[fname], n), ("slow",))
            for arg in req + opt:
                ctype = types.get(fname, {}).get(arg)
                kind = kind_of(ctype, struct_names) if ctype else None
                if kind is None:
                    add(f"{prefix}/{arg}/no-hostile-values",
                        _fail(f"{fname}: no hostile values for argument {arg} (C++ type {ctype!r})"))
                    continue
                if kind == "in_array":
                    values = in_array_values()
                elif kind == "out_array":
                    values = out_array_values()
                elif kind == "out_arrays":
                    values = out_arrays_values()
                elif kind == "double":
                    values = double_values()
                elif kind == "int":
                    values = int_values()
                elif kind == "bool":
                    values = bool_values()
                elif kind == "point":
                    values = point_values()
                elif kind == "size":
                    values = size_values()
                elif kind == "string":
                    values = string_values(fname.startswith("read"))
                elif kind == "strings":
                    values = strings_values()
                elif kind.startswith("structs:"):
                    sname = kind.split(":", 1)[1]
                    values = structs_values(sname, struct_names)
                    for ftype, field in structs[sname].fields:  # the first item spoiled
                        fv = field_values(ftype)
                        if fv is None:
                            add(f"{prefix}/{arg}[0].{field}/no-hostile-values",
                                _fail(f"no hostile values for field type {ftype!r}"))
                            continue
                        for vname, make_value, flags in fv:
                            add(f"{prefix}/{arg}[0].{field}={vname}",
                                _call_case(fname, req, opt,
                                           (arg, _first_item_spoil(sname, field, make_value))),
                                flags)
                elif kind.startswith("struct:"):
                    sname = kind.split(":", 1)[1]
                    values = struct_values(sname, struct_names)
                    for ftype, field in structs[sname].fields:
                        fv = field_values(ftype)
                        if fv is None:
                            add(f"{prefix}/{arg}.{field}/no-hostile-values",
                                _fail(f"no hostile values for field type {ftype!r}"))
                            continue
                        for vname, make_value, flags in fv:
                            add(f"{prefix}/{arg}.{field}={vname}",
                                _call_case(fname, req, opt,
                                           (arg, _struct_field_spoil(sname, field, make_value))),
                                flags)
                else:
                    raise AssertionError(kind)
                for vname, make, flags in values:
                    if kind.startswith("out_") and vname not in ("alias-of-an-input",
                                                                 "list-same-array-x4"):
                        flags = flags + ("same-as-valid",)  # outputs only: the valid results
                    add(f"{prefix}/{arg}/{vname}", _call_case(fname, req, opt, (arg, make)), flags)

    for sname in struct_names:
        for ftype, field in structs[sname].fields:
            fv = field_values(ftype)
            if fv is None:
                add(f"{sname}.{field}/no-hostile-values", _fail(f"no hostile values for {ftype!r}"))
                continue
            for vname, make_value, flags in fv + setter_wrong_values(ftype):
                add(f"{sname}.{field}={vname}", _setter_case(sname, field, make_value), flags)
    ids = [c.id for c in cases]
    dup = {i for i in ids if ids.count(i) > 1} if len(set(ids)) != len(ids) else set()
    if dup:
        raise AssertionError(f"duplicate case ids: {sorted(dup)[:5]}")
    return cases


# ---- the child ---------------------------------------------------------------------------------

def finite(x, mod, depth=0):
    """Whether every float in a result is finite (arrays, tuples, structs of the module)."""
    if depth > 6 or x is None or isinstance(x, (bool, int, str, np.bool_, np.integer)):
        return True
    if isinstance(x, SetterResult):
        return True  # a setter may keep the NaN it was given
    if isinstance(x, (float, np.floating)):
        return math.isfinite(float(x))
    if isinstance(x, np.ndarray):
        if x.dtype == object:
            return all(finite(v, mod, depth + 1) for v in x.ravel())
        if x.dtype.kind in "fc":
            return bool(np.isfinite(x).all())
        return True
    if isinstance(x, (tuple, list)):
        return all(finite(v, mod, depth + 1) for v in x)
    cls = type(x)
    if getattr(cls, "__module__", "").split(".")[0] in ("resection", "cv2"):
        props = [n for n in dir(cls) if isinstance(getattr(cls, n, None), property)]
        return all(finite(getattr(x, n), mod, depth + 1) for n in props)
    return True


_PROTOCOL = None  # the child's JSON lines: the original stdout (main() moves fd 1 to stderr)


def _emit(obj):
    out = _PROTOCOL or sys.stdout
    out.write(json.dumps(obj) + "\n")
    out.flush()


def _protect_protocol():
    """Keeps the JSON protocol on the original stdout and sends everything else written to fd 1
    (a C++ library printing progress, e.g. Ceres with BundleOptions::verbose) to stderr."""
    global _PROTOCOL
    sys.stdout.flush()
    _PROTOCOL = os.fdopen(os.dup(1), "w")
    os.dup2(2, 1)


def parse_indices(text):
    out = []
    for part in text.split(","):
        if "-" in part:
            a, b = part.split("-")
            out.extend(range(int(a), int(b) + 1))
        elif part:
            out.append(int(part))
    return out


def limit_memory():
    """A safety net on a shared machine: an accidental copy of a huge view fails (MemoryError,
    a failed case) instead of filling the memory. Not under a sanitizer (its shadow memory is a
    huge reservation). RESECTION_HOSTILE_MEMORY_MB, default 4096; 0: no limit."""
    mb = int(os.environ.get("RESECTION_HOSTILE_MEMORY_MB", "4096"))
    if mb > 0 and not sanitized():
        import resource
        resource.setrlimit(resource.RLIMIT_AS, (mb << 20, mb << 20))


def main(argv):
    warnings.simplefilter("ignore")  # numpy's casting warnings are not findings
    _protect_protocol()
    faulthandler.enable()  # a crash prints the Python stack of its case to stderr
    limit_memory()
    name, indices = argv[1], parse_indices(argv[2])
    mod, why = support.import_module(name)
    if mod is None:
        _emit({"fatal": why})
        return 3
    rs = support.Api(name, mod)
    header_api = support.parse_headers()
    cases = build_cases(mod, header_api)
    ctx = Context(rs)
    ctx.valid = {f: make(ctx) for f, make in VALID.items()}
    ctx.struct_fields = {n: [f for _, f in s.fields] for n, s in header_api[1].items()}
    ctx.alias = None
    accepted = (rs.error, TypeError, ValueError)
    by_id = {c.id: c for c in cases}
    valid_results = {}

    def plain(x):  # ndarray subclasses (np.matrix given as an output) as plain arrays
        if isinstance(x, np.ndarray):
            return np.asarray(x)
        return type(x)(plain(v) for v in x) if isinstance(x, (tuple, list)) else x

    # the fields that differ between two identical calls (a wall time) are not compared
    compared = {n: support.CppStruct(n, [f for f in st.fields if (n, f[1]) not in UNCOMPARED])
                for n, st in header_api[1].items()}

    def same_as_valid(cid, out):
        """None when `out` is exactly the result of the valid call of the same overload."""
        vid = cid.split("/")[0] + "/valid"
        if vid not in valid_results:
            valid_results[vid] = support.canon(by_id[vid].run(rs, ctx), compared)
        mine = absorb_rounding(support.canon(plain(out), compared), valid_results[vid],
                               cid.split("/")[0])
        return support.exact_diff(mine, valid_results[vid])

    for i in indices:
        case = cases[i]
        os.write(2, f"\n@@hostile-case {i}\n".encode())
        _emit({"i": i, "id": case.id, "status": "start"})
        out = None
        t0 = time.perf_counter()
        try:
            out = case.run(rs, ctx)
        except BaseException as e:  # noqa: B902 - report everything, SystemError included
            _emit({"i": i, "id": case.id, "status": "raised", "type": type(e).__qualname__,
                   "module": type(e).__module__, "accepted": isinstance(e, accepted),
                   "overflow": isinstance(e, OverflowError), "msg": str(e)[:1500],
                   "seconds": time.perf_counter() - t0})
        else:
            seconds = time.perf_counter() - t0
            ok = finite(out, mod)
            diff = same_as_valid(case.id, out) if "same-as-valid" in case.flags else None
            _emit({"i": i, "id": case.id, "status": "returned", "finite": ok, "differs": diff,
                   "repr": repr(out)[:600], "seconds": seconds})
        del out  # free big results before the next case
    os.write(2, b"\n@@hostile-done\n")
    _emit({"done": True})
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
