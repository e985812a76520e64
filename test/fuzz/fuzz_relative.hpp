// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Helpers shared by the relative-orientation generators (fuzz_relative*.cpp).
#ifndef RESECTION_FUZZ_RELATIVE_HPP
#define RESECTION_FUZZ_RELATIVE_HPP

#include <opencv2/resection/relative_orientation.hpp>

#include <string>

#include "fuzz_oracle.hpp"
#include "fuzz_tape.hpp"

namespace rfuzz {

//! RelativeOrientationParams from the tape (defaults for zero bytes); marks BAD_PARAM, BAD_ENUM.
cv::resection::RelativeOrientationParams pickRelativeParams(Tape& t, Call& c);

/** Checks the documented results of a RelativeOrientation: finite fields, m and n rotations,
baseDirection the unit first row of m, and (canonical) the angle ranges, m23 = 0, m33 >= 0.
n: the number of points used (-1: unknown; pointsInFront must not exceed it); tol: of the
rotation and unit-vector tests (looser for float inputs). */
void checkRelativeOrientation(Call& c, const cv::resection::RelativeOrientation& ro,
                              const std::string& name, int n, bool canonical = true,
                              double tol = 1e-9);

//! Checks a RelativeOrientationReport of a call that returned `solutions`.
void checkRelativeReport(Call& c, const cv::resection::RelativeOrientationReport& rep,
                         int solutions);

}  // namespace rfuzz

#endif
