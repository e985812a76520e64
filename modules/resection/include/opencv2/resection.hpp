// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
#ifndef OPENCV_RESECTION_HPP
#define OPENCV_RESECTION_HPP

/** @defgroup resection Closed-form photogrammetric orientation

Closed-form space resection (Zeng & Wang 1992, @cite ZengWang1992), with OpenCV's rvec/tvec
interface and in the photogrammetric form of the paper.

Rules for every function (doc/robustness.md), stated once:
- Inputs: CV_32F or CV_64F; finite; every coordinate, camera-matrix entry, station and rvec/tvec
  element at most 1e150 in magnitude; focal lengths and principal distances in [1e-150, 1e150],
  fy / fx in [1e-6, 1e6];
  normalised image coordinates (ray slopes x/z, y/z) at most 1e8. Pope parameters may have any
  finite non-zero magnitude (they are normalised without overflow). Of an ExteriorOrientation
  argument only pope and station are read (R, n and fourthPointError are outputs of the
  resection, not checked). Within this range the results do not depend on the
  scale of the object coordinates (they are centred and scaled internally). Beyond it, or for NaN,
  Inf, wrong layouts or types, a cv::Exception (StsBadArg, StsBadSize or StsUnsupportedFormat) names
  the argument, the offending value and the rule; a scale problem is called a scale problem.
- Outputs: CV_64F unless the caller fixed the type (Mat_<float>, Vec3f, std::vector<Point3f>):
  CV_32F or CV_64F only (CV_32S for index outputs), anything else is rejected by name. A fixed-size
  output (Matx, Vec) must have the result's shape (or its transpose, for a vector). A pre-allocated
  output of the result's size and type, a region of interest of a bigger Mat included, is written in
  place. No output of a call that returns normally holds NaN or Inf, except where a field documents
  +infinity as a value (ExteriorOrientation::fourthPointError).

@{
    @defgroup resection_p3p Space resection (P3P) and the critical curve
    @defgroup resection_robust Robust pose (RANSAC)
    @defgroup resection_intersection Twin P4P intersection (Grafarend-Shan)
    @defgroup resection_relative Relative orientation (Hattori-Seki)
    @defgroup resection_absolute Absolute orientation: 3D similarity (Hattori-Seki 4.(2))
    @defgroup resection_angles Rotation angles with an adaptive order (Hattori-Seki 4.(3))
    @defgroup resection_block Block orientation without approximate values (Hattori-Seki 4)
    @defgroup resection_bundle Self-calibrating bundle adjustment (Hattori-Seki 5.(2), Brown eq. 36)
@}
*/

#include "opencv2/resection/absolute_orientation.hpp"
#include "opencv2/resection/angles.hpp"
#include "opencv2/resection/block.hpp"
#include "opencv2/resection/block_io.hpp"
#include "opencv2/resection/bundle.hpp"
#include "opencv2/resection/bundle_io.hpp"
#include "opencv2/resection/p3p.hpp"
#include "opencv2/resection/pnp_ransac.hpp"
#include "opencv2/resection/ransac.hpp"
#include "opencv2/resection/relative_orientation.hpp"
#include "opencv2/resection/twin_p4p.hpp"

#endif
