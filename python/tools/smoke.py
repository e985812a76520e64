# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
"""Smoke check of the extension: the Aachen example of Zeng & Wang (1992), as samples/aachen_resection
prints it. Usage: /usr/bin/python3 python/tools/smoke.py [test/data/zeng_wang_1992_examples.json]"""
import json, os, sys
import numpy as np
import cv2  # noqa: F401  (imported first: resection.error then derives from cv2.error)
import resection as rs

path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "../../test/data/zeng_wang_1992_examples.json")
a = json.load(open(path))["aachen"]
X, x, f = np.array(a["object_points_m"], float), np.array(a["image_points_mm"], float), a["principal_distance_mm"]
n, sols = rs.spaceResection(X, x, f)
print("resection", rs.__version__, rs.cpp_build_info()["opencv_runtime"], "cv2", cv2.__version__, "solutions", n)
for i, s in enumerate(sols):
    print("  %d: station %s pope %s n %.6f 4th-point %.4f mm" % (i + 1, np.round(s.station, 4), np.round(s.pope, 6), s.n, s.fourthPointError))
rvec, tvec = rs.exteriorOrientationToRvecTvec(sols[0])
print("  rvec", rvec.ravel().round(6), "tvec", tvec.ravel().round(4), rvec.shape, rvec.dtype)
C = rs.criticalConic(sols[0], sols[1], 0.1 * f); s = C[0, 0]
print("  eq.66: y^2 %+.6f xy %+.4f x %+.5f y %+.5f 1 %+.4f" % (C[1, 1] / s, 2 * C[0, 1] / s, 2 * C[0, 2] / s, 2 * C[1, 2] / s, C[2, 2] / s))
assert n == 2 and abs(sols[0].station[0] - 95.5683) < 1e-3 and sols[0].fourthPointError < 0.01
try:
    rs.spaceResection(X[:2], x[:2], f)
except rs.error as e:
    print("  error ok:", isinstance(e, cv2.error), e.code, e.func, repr(e.msg)[:70])
