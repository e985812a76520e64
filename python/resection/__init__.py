# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
"""resection: closed-form photogrammetric orientation (cv::resection) for Python.

Zeng-Wang P3P, its RANSAC PnP, Hattori-Seki relative orientation, the Grafarend-Shan twin P4P and
the Hattori-Seki block stage (absolute orientation, adaptive angles, orientBlock, block files), with
the calling convention of OpenCV's own bindings: the same code runs with ``resection`` and with
``cv2.resection`` (an OpenCV built with this module). numpy arrays in, a tuple ``retval,
outputs...`` back; errors raise :class:`resection.error` (OpenCV's message).
See doc/python.md of the repository.
"""

from ._resection import *  # noqa: F401,F403  (functions, structs, constants)
from ._resection import __version__, cpp_build_info, error  # noqa: F401
