// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Links the installed opencv_resection and calls one exported function.
#include <opencv2/resection.hpp>

#include <cstdio>

int main()
{
    const cv::Matx33d R = cv::resection::popeToRotationMatrix(cv::Vec4d(1, 0, 0, 0));
    const double error = cv::norm(R - cv::Matx33d::eye(), cv::NORM_INF);
    std::printf("popeToRotationMatrix(1, 0, 0, 0): max |R - I| = %g\n", error);
    return error <= 1e-15 ? 0 : 1;
}
