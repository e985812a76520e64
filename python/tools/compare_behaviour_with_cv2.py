# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
"""Opt-in cross-check: the same calls (mostly bad input) through `resection` and `cv2.resection`
(an OpenCV built with this module on sys.path) must raise the same exception type with the same
message, or return results with the same repr. Exit status 1 on any difference.
Usage: PYTHONPATH=<opencv-build>/lib/python3:<build>/python python3 compare_behaviour_with_cv2.py"""
import sys
import cv2, numpy as np, resection as rs
cr = cv2.resection
K = np.array([[800,0,320],[0,800,240],[0,0,1.]])
rng=np.random.default_rng(0); X = rng.uniform(-1,1,(3,3))+[0,0,6]; img = cv2.projectPoints(X, np.array([0.1,0.2,0.3]), np.array([0.1,0,0.2]), K, None)[0].reshape(-1,2)
eo = rs.spaceResection(X, img*0.001, 0.8)[1][0]; eoc = cr.spaceResection(X, img*0.001, 0.8)[1][0]
E = lambda m: eo if m is rs else eoc
def setf(obj, f, v): setattr(obj, f, v); return getattr(obj, f)
cases = [
 ("solveP3P list", lambda m: m.solveP3P(X.tolist(), img, K, None)),
 ("solveP3P int", lambda m: m.solveP3P(X.astype(np.int32), img, K, None)),
 ("solveP3P bool", lambda m: m.solveP3P(X.astype(bool), img, K, None)),
 ("solveP3P kw", lambda m: m.solveP3P(X, img, K, None, foo=3)),
 ("solveP3P out 5", lambda m: m.solveP3P(X, img, K, None, rvecs=5)),
 ("solveP3P out [5]", lambda m: m.solveP3P(X, img, K, None, rvecs=[5])),
 ("solveP3P out str", lambda m: m.solveP3P(X, img, K, None, rvecs="ab")),
 ("spaceRes bool", lambda m: m.spaceResection(X, img, True)),
 ("spaceRes str", lambda m: m.spaceResection(X, img, "x")),
 ("pope list", lambda m: m.popeToRotationMatrix([1,0,0,0])),
 ("pope 3", lambda m: m.popeToRotationMatrix(np.zeros(3))),
 ("pope f32", lambda m: m.popeToRotationMatrix(np.ones(4, np.float32))),
 ("pope tuple", lambda m: m.popeToRotationMatrix((1, 2, 3, 4))),
 ("R2x2", lambda m: m.rotationMatrixToPope(np.eye(2))),
 ("angles", lambda m: m.relativeOrientationFromAngles(1, 2, 3, 4)),
 ("angles bool", lambda m: m.relativeOrientationFromAngles(1, 2, 3, 4, True)),
 ("conic", lambda m: m.criticalConic(5, 5, 1.0)),
 ("curve pt", lambda m: m.criticalCurveAngle(E(m), E(m), (1,), 1.0)),
 ("curve pt arr", lambda m: m.criticalCurveAngle(E(m), E(m), np.array([1.0, 2.0]), 1.0)),
 ("ransac pos 3", lambda m: m.solvePnPRansac(X, img, K, None, 3)),
 ("ransac few", lambda m: m.solvePnPRansac(X, img, K, None)),
 ("twin method float", lambda m: m.intersectTwinP4P(X, img, img, img, img, K, None, K, None, method=1.5)),
 ("out layout", lambda m: m.exteriorOrientationToRvecTvec(E(m), rvec=np.zeros((3,2))[:, 0])),
 ("set seed big", lambda m: setf(m.RansacParams(), "seed", 2**70)),
 ("set seed float", lambda m: setf(m.RansacParams(), "seed", 1.0)),
 ("set thr bool", lambda m: setf(m.RansacParams(), "threshold", True)),
 ("set station list", lambda m: setf(m.ExteriorOrientation(), "station", [1, 2, 3])),
 ("set station tuple", lambda m: setf(m.ExteriorOrientation(), "station", (1, 2, 3))),
 ("set R int", lambda m: setf(m.ExteriorOrientation(), "R", np.eye(3, dtype=int))),
 ("set approx", lambda m: setf(m.RelativeOrientation(), "approximation", [1, 2.5])),
 ("set approx bad", lambda m: setf(m.RelativeOrientation(), "approximation", [1, "a"])),
 ("set approx 2d", lambda m: setf(m.RelativeOrientation(), "approximation", np.zeros((2, 2)))),
 ("set approxs bad", lambda m: setf(m.RelativeOrientationReport(), "approximations", [1])),
 ("set approxs int", lambda m: setf(m.RelativeOrientationReport(), "approximations", 1)),
 ("set maxIt 2**40", lambda m: setf(m.RansacParams(), "maxIterations", 2**40)),
 ("set maxIt 2**70", lambda m: setf(m.RansacParams(), "maxIterations", 2**70)),
 ("method 2**40", lambda m: m.intersectTwinP4P(X, img, img, img, img, K, None, K, None, method=2**40)),
 ("refine str", lambda m: m.knownPointDistances(X, img, K, None, refine="a")),
 ("get empty", lambda m: (m.RelativeOrientationReport().eigenvalues, m.RelativeOrientation().approximation)),
]
same = 0
for name, f in cases:
    res = []
    for m in (rs, cr):
        try: r = f(m); res.append(("ok", repr(r)[:80]))
        except Exception as e: res.append(("cv2.error" if isinstance(e, cv2.error) else type(e).__name__, str(e)))
    if res[0] == res[1]: same += 1
    else: print("DIFF", name, "\n   rs :", res[0], "\n   cv2:", res[1])
print(same, "of", len(cases), "identical (exception type and message, or repr of the result)")
sys.exit(0 if same == len(cases) else 1)
