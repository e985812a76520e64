// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
#ifndef OPENCV_RESECTION_PRECOMP_HPP
#define OPENCV_RESECTION_PRECOMP_HPP

#include <opencv2/core.hpp>

#include "opencv2/resection.hpp"

#ifdef __OPENCV_BUILD
#include <opencv2/core/private.hpp>
#else
#ifndef CV_INSTRUMENT_REGION
#define CV_INSTRUMENT_REGION()
#endif
#endif

#endif
