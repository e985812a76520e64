# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
"""Shared helpers of the Python test suite (test_resection.py) and perf/bench_python.py.

- Which module is under test: the standalone pybind11 package `resection` or OpenCV's generated
  `cv2.resection` (the Api adapter only looks names up; it never changes a call).
- The public API as the C++ headers declare it (functions, @brief texts, structs, fields, enums),
  parsed from modules/resection/include so the tests follow the headers.
- Seeded synthetic problems (numpy only): P3P / PnP scenes, stereo pairs, twin P4P scenes.
- Canonical forms of outputs (Python objects and cv::FileStorage nodes) for exact comparison.
"""

import importlib
import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
HEADER_DIR = REPO / "modules" / "resection" / "include" / "opencv2" / "resection"
DATA_DIR = REPO / "test" / "data"

MODULE_NAMES = ("resection", "cv2.resection")


# ---- the module under test -------------------------------------------------------------------

def import_module(name):
    """(module, None) or (None, reason)."""
    if name == "resection":
        try:
            return importlib.import_module("resection"), None
        except ImportError as e:
            return None, f"standalone package `resection` not importable: {e}"
    try:
        import cv2
    except ImportError as e:
        return None, f"cv2 not importable: {e}"
    mod = getattr(cv2, "resection", None)
    if mod is None:
        return None, (f"cv2 {cv2.__version__} from {getattr(cv2, '__file__', '?')} has no "
                      "`resection` submodule (build OpenCV with scripts/build-opencv-with-resection.sh)")
    return mod, None


class Api:
    """Name lookup in `resection` or `cv2.resection`, the way OpenCV's generator names things."""

    def __init__(self, name, mod):
        self.name = name
        self.mod = mod
        self.is_cv2 = name == "cv2.resection"
        if self.is_cv2:
            import cv2
            self.error = cv2.error
        else:
            self.error = getattr(mod, "error", None)
            if self.error is None:
                raise AssertionError("resection has no `error` exception class")

    def __getattr__(self, item):
        return getattr(self.mod, item)

    def struct_class(self, name):
        cls = getattr(self.mod, name, None)
        if cls is None and self.is_cv2:
            import cv2
            cls = getattr(cv2, "resection_" + name, None)
        if cls is None:
            raise AttributeError(f"{self.name} has no struct class {name}")
        return cls

    def make(self, name, **fields):
        obj = self.struct_class(name)()
        for k, v in fields.items():
            setattr(obj, k, v)
        return obj

    def __repr__(self):
        return f"<Api {self.name}>"


# ---- the public C++ API, from the headers ----------------------------------------------------

@dataclass
class CppFunction:
    name: str  # C++ name
    header: str
    brief: str
    returns: str
    params: list = field(default_factory=list)
    py_name: str = ""  # Python name (CV_EXPORTS_AS renames an overload)
    own_brief: str = ""  # the @brief of this declaration itself (empty for an @overload block)


@dataclass
class CppStruct:
    name: str
    fields: list  # (type, name)


_DOC_FUNC = re.compile(
    r"/\*\*(?P<doc>(?:(?!\*/).)*)\*/\s*(?:CV_EXPORTS_W|CV_EXPORTS_AS\((?P<as>\w+)\))\s+(?P<ret>[\w:<>]+)\s+(?P<name>\w+)\s*\((?P<args>[^;{]*?)\)\s*;",
    re.S)
_STRUCT = re.compile(r"struct\s+CV_EXPORTS_W_SIMPLE\s+(\w+)\s*\{(.*?)\n\};", re.S)
_FIELD = re.compile(r"CV_PROP_RW\s+([\w:<>, ]+?)\s+(\w+)\s*;")
_ENUM = re.compile(r"enum\s+(\w+)\s*\{(.*?)\};", re.S)


def _strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def _brief(doc):
    lines = [re.sub(r"^\s*\*?\s?", "", ln) for ln in doc.splitlines()]
    text = "\n".join(lines).strip()
    m = re.search(r"@brief\s+(.*?)(?:\n\s*\n|@param|@return|@overload|$)", text, re.S)
    if m:
        return " ".join(m.group(1).split())
    return ""


def parse_headers(header_dir=HEADER_DIR):
    """functions (list of CppFunction, overloads separately), structs {name: CppStruct}, enums {NAME: value}."""
    functions, structs, enums = [], {}, {}
    for path in sorted(Path(header_dir).glob("*.hpp")):
        text = path.read_text()
        for m in _DOC_FUNC.finditer(text):
            doc = m.group("doc")
            # a doc comment may belong to a struct/enum in between: take the last /** before the decl
            last = doc.rfind("/**")
            if last >= 0:
                doc = doc[last + 3:]
            args = _strip_comments(m.group("args"))
            params = [a.strip() for a in _split_args(args) if a.strip()]
            functions.append(CppFunction(m.group("name"), path.name, _brief(doc), m.group("ret"),
                                         params, m.group("as") or m.group("name"), _brief(doc)))
        for m in _STRUCT.finditer(text):
            fields = [(f.group(1).strip(), f.group(2)) for f in _FIELD.finditer(m.group(2))]
            structs[m.group(1)] = CppStruct(m.group(1), fields)
        for m in _ENUM.finditer(text):
            value = -1
            for item in _strip_comments(m.group(2)).split(","):
                item = item.strip()
                if not item:
                    continue
                if "=" in item:
                    nm, v = [s.strip() for s in item.split("=")]
                    value = _enum_value(v, enums)
                else:
                    nm, value = item, value + 1
                enums[nm] = value
    # @overload blocks: inherit the brief of the first declaration of that name
    briefs = {}
    for f in functions:
        if f.brief:
            briefs.setdefault(f.name, f.brief)
    for f in functions:
        if not f.brief:
            f.brief = briefs.get(f.name, "")
    return functions, structs, enums


def _enum_value(text, enums):
    """An enumerator's value: an integer, or an expression of earlier enumerators and integers
    with | & ^ ~ + - << >> and parentheses (INTERIOR_PAPER = INTERIOR_C | INTERIOR_X0 | ...)."""
    tokens = re.findall(r"\w+|<<|>>|\S", text)
    out = []
    for t in tokens:
        if re.fullmatch(r"[A-Za-z_]\w*", t):
            if t not in enums:
                raise ValueError(f"enumerator expression {text!r}: unknown name {t}")
            out.append(str(enums[t]))
        elif re.fullmatch(r"\d\w*", t):
            out.append(str(int(t, 0)))
        elif t in ("|", "&", "^", "~", "+", "-", "<<", ">>", "(", ")"):
            out.append(t)
        else:
            raise ValueError(f"enumerator expression {text!r}: cannot evaluate {t!r}")
    return int(eval(" ".join(out), {"__builtins__": {}}, {}))


def _split_args(args):
    out, depth, cur = [], 0, ""
    for ch in args:
        if ch in "<(":
            depth += 1
        elif ch in ">)":
            depth -= 1
        if ch == "," and depth == 0:
            out.append(cur)
            cur = ""
        else:
            cur += ch
    out.append(cur)
    return out


def words(text):
    """Word sequence for comparing documentation text: Doxygen markup, punctuation and case dropped."""
    text = re.sub(r"@(p|a|c|ref|cite)\s+", " ", text)
    text = text.replace("cv::resection::", " ").replace("cv::", " ")
    return re.findall(r"[a-z0-9]+", text.lower())


def contains_words(haystack, needle):
    h, n = words(haystack), words(needle)
    if not n:
        return False
    hs, ns = " " + " ".join(h) + " ", " " + " ".join(n) + " "
    return ns in hs


# ---- geometry (numpy, seeded) ----------------------------------------------------------------

def rodrigues(rvec):
    r = np.asarray(rvec, float).ravel()
    th = np.linalg.norm(r)
    if th < 1e-300:
        return np.eye(3)
    k = r / th
    Kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(th) * Kx + (1 - math.cos(th)) * Kx @ Kx


def random_rotation(rng, max_angle=math.pi):
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    return rodrigues(axis * rng.uniform(0, max_angle))


def look_at(centre, target, rng, roll=0.3):
    """OpenCV rotation (object -> camera, z forward) of a camera at `centre` looking at `target`."""
    z = np.asarray(target, float) - np.asarray(centre, float)
    z /= np.linalg.norm(z)
    up = np.array([0.0, 0.0, 1.0]) if abs(z[2]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(z, up)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R = np.vstack([x, y, z])
    return rodrigues([0, 0, rng.uniform(-roll, roll)]) @ R


def camera_matrix(rng, f=None, square=True):
    fx = f if f is not None else rng.uniform(600, 1400)
    fy = fx if square else fx * rng.uniform(0.95, 1.05)
    return np.array([[fx, 0, rng.uniform(300, 340)], [0, fy, rng.uniform(220, 260)], [0, 0, 1.0]])


def project(K, R, t, X):
    Xc = X @ R.T + np.asarray(t).ravel()
    uv = Xc[:, :2] / Xc[:, 2:3]
    return uv @ K[:2, :2].T + K[:2, 2], Xc


@dataclass
class PoseScene:
    X: np.ndarray
    uv: np.ndarray
    K: np.ndarray
    R: np.ndarray
    t: np.ndarray  # (3,)
    rvec: np.ndarray  # (3,)


def pose_scene(rng, n, noise=0.0, outlier_frac=0.0, square=True):
    """n object points 4-8 units in front of a random camera; pixels with Gaussian noise; outliers."""
    K = camera_matrix(rng, square=square)
    z = rng.uniform(4, 8, n)
    xy = rng.uniform(-0.35, 0.35, (n, 2)) * z[:, None]
    Xc = np.column_stack([xy, z])
    R = random_rotation(rng)
    t = rng.uniform(-2, 2, 3)
    X = (Xc - t) @ R  # R^T (Xc - t)
    uv, _ = project(K, R, t, X)
    uv = uv + rng.normal(0, noise, uv.shape) if noise > 0 else uv
    m = int(round(outlier_frac * n))
    if m:
        idx = rng.choice(n, m, replace=False)
        uv[idx] = rng.uniform([0, 0], [640, 480], (m, 2))
    return PoseScene(X, uv, K, R, t, _rvec_of(R))


def _rvec_of(R):
    # axis-angle of R (angles < pi here)
    c = (np.trace(R) - 1) / 2
    th = math.acos(max(-1.0, min(1.0, c)))
    if th < 1e-12:
        return np.zeros(3)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (2 * math.sin(th))
    return w * th


@dataclass
class StereoScene:
    uv1: np.ndarray
    uv2: np.ndarray
    K1: np.ndarray
    K2: np.ndarray
    R: np.ndarray  # x2 = R x1 + t
    t: np.ndarray  # unit (3,)


def stereo_scene(rng, n, noise=0.0, outlier_frac=0.0, same_camera=False):
    K1 = camera_matrix(rng)
    K2 = K1.copy() if same_camera else camera_matrix(rng)
    C2 = np.array([1.0, rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)])
    R = random_rotation(rng, 0.3)
    t = -R @ C2
    pts = []
    while len(pts) < n:
        z = rng.uniform(4, 9)
        X = np.array([rng.uniform(-0.4, 0.4) * z + 0.5, rng.uniform(-0.3, 0.3) * z, z])
        if (R @ X + t)[2] > 1.0:
            pts.append(X)
    X = np.array(pts)
    uv1, _ = project(K1, np.eye(3), np.zeros(3), X)
    uv2, _ = project(K2, R, t, X)
    if noise > 0:
        uv1 = uv1 + rng.normal(0, noise, uv1.shape)
        uv2 = uv2 + rng.normal(0, noise, uv2.shape)
    m = int(round(outlier_frac * n))
    if m:
        idx = rng.choice(n, m, replace=False)
        uv2[idx] = rng.uniform([0, 0], [640, 480], (m, 2))
    return StereoScene(uv1, uv2, K1, K2, R, t / np.linalg.norm(t))


@dataclass
class TwinScene:
    known: np.ndarray  # (4, 3)
    unknown: np.ndarray  # (N, 3)
    KL: np.ndarray
    KR: np.ndarray
    known_uv_l: np.ndarray
    known_uv_r: np.ndarray
    uv_l: np.ndarray
    uv_r: np.ndarray
    # theodolite directions (alpha, beta) of the same points from two levelled stations
    known_dir_l: np.ndarray
    known_dir_r: np.ndarray
    dir_l: np.ndarray
    dir_r: np.ndarray


def twin_scene(rng, n=10):
    while True:
        known = rng.uniform(-2, 2, (4, 3))
        vol = abs(np.linalg.det(np.column_stack([known[1:] - known[0]])))
        if vol > 4.0:
            break
    unknown = rng.uniform(-2, 2, (n, 3))
    d = rng.uniform(9, 12)
    CL = np.array([-0.25 * d, -d, rng.uniform(1, 3)])
    CR = np.array([0.25 * d, -d, rng.uniform(1, 3)])
    KL = camera_matrix(rng, f=rng.uniform(900, 1200))
    KR = camera_matrix(rng, f=rng.uniform(1300, 1800))
    RL, RR = look_at(CL, [0, 0, 0], rng), look_at(CR, [0, 0, 0], rng)
    kl, _ = project(KL, RL, -RL @ CL, known)
    kr, _ = project(KR, RR, -RR @ CR, known)
    ul, _ = project(KL, RL, -RL @ CL, unknown)
    ur, _ = project(KR, RR, -RR @ CR, unknown)

    def directions(C, az, P):
        Rz = rodrigues([0, 0, az])
        v = (P - C) @ Rz.T
        return np.column_stack([np.arctan2(v[:, 1], v[:, 0]), np.arctan2(v[:, 2], np.hypot(v[:, 0], v[:, 1]))])

    azl, azr = rng.uniform(-math.pi, math.pi, 2)
    return TwinScene(known, unknown, KL, KR, kl, kr, ul, ur,
                     directions(CL, azl, known), directions(CR, azr, known),
                     directions(CL, azl, unknown), directions(CR, azr, unknown))


@dataclass
class BlockScene:
    """A synthetic block: cameras on a circle around a point cloud, every point in every photograph."""
    X: np.ndarray  # (N, 3) points, ids 100, 103, ...
    ids: np.ndarray  # (N,)
    R: list  # per camera, OpenCV world -> camera
    C: list  # per camera, projection centre
    K: np.ndarray  # the one camera matrix
    size: tuple  # (width, height)
    observations: np.ndarray  # (M, 4) rows image index, point id, x, y (pixels)


def block_scene(rng, cameras=7, points=40, radius=6.0, f=800.0, size=(1000, 800),
                principal_point=None, noise=0.0):
    """Seeded BlockScene; principal_point None: the image centre (the BlockCamera default)."""
    X = rng.uniform(-1.5, 1.5, (points, 3))
    ids = 100 + 3 * np.arange(points)
    cx, cy = principal_point if principal_point is not None else (size[0] / 2, size[1] / 2)
    K = np.array([[f, 0, cx], [0, f, cy], [0, 0, 1.0]])
    Rs, Cs, rows = [], [], []
    for i in range(cameras):
        a = 2 * math.pi * i / cameras
        C = np.array([radius * math.cos(a), radius * math.sin(a), rng.uniform(0.5, 2.0)])
        R = look_at(C, rng.uniform(-0.3, 0.3, 3), rng)
        uv, _ = project(K, R, -R @ C, X)
        if noise > 0:
            uv = uv + rng.normal(0, noise, uv.shape)
        rows += [[i, ids[k], uv[k, 0], uv[k, 1]] for k in range(points)]
        Rs.append(R)
        Cs.append(C)
    return BlockScene(X, ids, Rs, Cs, K, size, np.array(rows, dtype=np.float64))


def photogrammetric(uv, K):
    """Image coordinates (x, y) = (u - cx, -(v - cy)) and principal distance f = fx (fx = fy)."""
    return np.column_stack([uv[:, 0] - K[0, 2], -(uv[:, 1] - K[1, 2])]), float(K[0, 0])


# ---- layouts ---------------------------------------------------------------------------------

def layouts(a):
    """The numpy layouts cv2 accepts for an (N, C) point array: name -> array (same values)."""
    a = np.asarray(a)
    n, c = a.shape
    out = {
        "Nx%d" % c: np.ascontiguousarray(a),
        "Nx1x%d" % c: np.ascontiguousarray(a.reshape(n, 1, c)),
        "1xNx%d" % c: np.ascontiguousarray(a.reshape(1, n, c)),
        "fortran": np.asfortranarray(a),
        # an (N, 1, C) view of a (C, 1, N) array: non-contiguous 3-D
        "Nx1x%d_strided" % c: np.ascontiguousarray(a.reshape(n, 1, c).transpose(2, 1, 0)).transpose(2, 1, 0),
    }
    wide = np.zeros((n * 2, c + 2), a.dtype)
    wide[::2, 1:c + 1] = a
    out["slice"] = wide[::2, 1:c + 1]  # non-contiguous rows and columns
    rev = np.ascontiguousarray(a[::-1])
    out["reversed"] = rev[::-1]  # negative row stride
    return out


# ---- canonical values for exact comparison ---------------------------------------------------

def struct_fields(obj, structs):
    for name, s in structs.items():
        if type(obj).__name__ in (name, "resection_" + name) or type(obj).__name__.endswith("." + name):
            return s
    return None


def canon(x, structs):
    """Numbers and numeric sequences -> 1-D float64 arrays; strings as they are; other sequences ->
    lists; structs -> dicts of their CV_PROP_RW fields; None (an empty Mat in cv2) -> an empty
    array."""
    if x is None:
        return np.zeros(0)
    if isinstance(x, str):  # a name (compared as is)
        return x
    if isinstance(x, (bool, int, float, np.number, np.bool_)):
        return np.array([float(x)])
    if isinstance(x, np.ndarray):
        if x.dtype == object:
            return [canon(v, structs) for v in x]
        return x.astype(np.float64).ravel()
    if isinstance(x, (tuple, list)):
        if all(isinstance(v, (bool, int, float, np.number)) for v in x):
            return np.array([float(v) for v in x])
        return [canon(v, structs) for v in x]
    s = struct_fields(x, structs)
    if s is not None:
        return {name: canon(getattr(x, name), structs) for _, name in s.fields}
    raise TypeError(f"no canonical form for {type(x)!r}")


def canon_node(node):
    """The same canonical form for a cv::FileNode written by cpp_reference."""
    if node.empty() or node.isNone():
        return np.zeros(0)
    if node.isInt() or node.isReal():
        return np.array([node.real()])
    if node.isString():
        return node.string()
    if node.isSeq():
        items = [node.at(i) for i in range(node.size())]
        if all(it.isInt() or it.isReal() for it in items):
            return np.array([it.real() for it in items])
        return [canon_node(it) for it in items]
    if node.isMap():
        keys = node.keys()
        if "dt" in keys and "data" in keys:
            m = node.mat()
            return np.zeros(0) if m is None else np.asarray(m, np.float64).ravel()
        return {k: canon_node(node.getNode(k)) for k in keys}
    raise TypeError("unknown FileNode type")


def exact_diff(a, b, path="out"):
    """None when a and b are exactly equal (bit for bit, -0 == 0); else a description."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        if isinstance(a, list) and not a:
            a = np.zeros(0)
        if isinstance(b, list) and not b:
            b = np.zeros(0)
        if not (isinstance(a, np.ndarray) and isinstance(b, np.ndarray)):
            return f"{path}: {type(a).__name__} vs {type(b).__name__}"
        if a.shape != b.shape:
            return f"{path}: {a.size} vs {b.size} elements"
        if not np.array_equal(a, b, equal_nan=True):
            k = int(np.flatnonzero(~((a == b) | (np.isnan(a) & np.isnan(b))))[0])
            return f"{path}[{k}]: {a[k]!r} vs {b[k]!r} (diff {a[k] - b[k]:.3g})"
        return None
    if isinstance(a, dict) and isinstance(b, dict):
        if set(a) != set(b):
            return f"{path}: fields {sorted(set(a) ^ set(b))} differ"
        for k in a:
            d = exact_diff(a[k], b[k], f"{path}.{k}")
            if d:
                return d
        return None
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return f"{path}: {len(a)} vs {len(b)} items"
        for i, (u, v) in enumerate(zip(a, b)):
            d = exact_diff(u, v, f"{path}[{i}]")
            if d:
                return d
        return None
    return None if a == b else f"{path}: {a!r} vs {b!r}"


def as_tuple(result, count):
    """A call's `count` outputs as a tuple (cv2 returns a single output bare, not in a 1-tuple)."""
    return (result,) if count == 1 else result


def find_cpp_reference():
    env = os.environ.get("RESECTION_CPP_REFERENCE")
    if env:
        return Path(env) if Path(env).is_file() else None
    for build in ("build", "build-pyt", "build-py"):
        p = REPO / build / "test" / "resection_cpp_reference"
        if p.is_file():
            return p
    return None
