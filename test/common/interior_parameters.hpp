// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Shared test helper: the ten parameters of cv::resection::InteriorOrientation by name, so that a
// test compares, prints and selects them by name instead of by position in a list of values.
#ifndef RESECTION_TEST_INTERIOR_PARAMETERS_HPP
#define RESECTION_TEST_INTERIOR_PARAMETERS_HPP

#include <opencv2/resection/bundle.hpp>

namespace resection_test {

using cv::resection::InteriorOrientation;

struct InteriorParameter
{
    const char* name;
    double InteriorOrientation::*value;
    //! The power of the image radius by which the parameter's effect on an image point grows
    //! (c, x0, y0: 0; K1: 3; K2: 5; K3: 7; P1, P2: 2; B1, B2: 1).
    int radiusPower;
};

inline constexpr InteriorParameter kInteriorParameters[] = {
    {"c", &InteriorOrientation::c, 0},   {"x0", &InteriorOrientation::x0, 0},
    {"y0", &InteriorOrientation::y0, 0}, {"K1", &InteriorOrientation::K1, 3},
    {"K2", &InteriorOrientation::K2, 5}, {"K3", &InteriorOrientation::K3, 7},
    {"P1", &InteriorOrientation::P1, 2}, {"P2", &InteriorOrientation::P2, 2},
    {"B1", &InteriorOrientation::B1, 1}, {"B2", &InteriorOrientation::B2, 1},
};

}  // namespace resection_test

#endif  // RESECTION_TEST_INTERIOR_PARAMETERS_HPP
