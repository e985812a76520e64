// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Bit-for-bit comparison of results (determinism across runs and threads).
#ifndef RESECTION_TEST_BITWISE_EQUAL_HPP
#define RESECTION_TEST_BITWISE_EQUAL_HPP

#include <opencv2/core.hpp>
#include <opencv2/resection.hpp>

#include <cstring>

namespace resection_test {

//! Same size, type and bytes (continuous or not).
inline bool bitwiseEqual(const cv::Mat& a, const cv::Mat& b)
{
    if (a.size() != b.size() || a.type() != b.type())
        return false;
    if (a.empty())
        return true;
    const cv::Mat ca = a.isContinuous() ? a : a.clone(), cb = b.isContinuous() ? b : b.clone();
    return std::memcmp(ca.data, cb.data, ca.total() * ca.elemSize()) == 0;
}

//! Every field equal, the RMS error to the bit.
inline bool bitwiseEqual(const cv::resection::RansacReport& a, const cv::resection::RansacReport& b)
{
    return a.iterations == b.iterations && a.degenerateSamples == b.degenerateSamples &&
           a.modelsScored == b.modelsScored && a.localOptimizations == b.localOptimizations &&
           a.inlierCount == b.inlierCount && a.success == b.success &&
           a.stopReason == b.stopReason && a.minimumSupport == b.minimumSupport &&
           std::memcmp(&a.rmsError, &b.rmsError, sizeof(double)) == 0;
}

}  // namespace resection_test

#endif
