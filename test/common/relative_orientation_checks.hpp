// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Helpers shared by the relative orientation tests (test_relative_orientation*.cpp): poses and
// their errors against the synthetic pairs of stereo_pairs.hpp, angle differences, the solver call.
//
// Definitions used throughout:
//  - rotation error: angle of R R_true^T; base error: angle between t and t_true (x2 = R x1 + t).
//  - "success": rotation error < 1 degree and base error < 5 degrees (fixed before measuring).
//  - ours = the first (best) solution of cv::resection::relativeOrientation (all points, default
//    parameters) or the result of findRelativeOrientation.
// Under AddressSanitizer the trial counts are divided by 4 (printed).
#ifndef RESECTION_TEST_RELATIVE_ORIENTATION_CHECKS_HPP
#define RESECTION_TEST_RELATIVE_ORIENTATION_CHECKS_HPP

#include <Eigen/Core>

#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <vector>

#include "opencv2/resection/relative_orientation.hpp"
#include "stereo_pairs.hpp"

namespace rotest {

using namespace resection_test;
using namespace resection_test::stereo;
namespace rs = cv::resection;

inline constexpr double kDeg = M_PI / 180.0;
inline constexpr double kRotationTolerance = 1.0 * kDeg;  // success: rotation error below 1 degree
inline constexpr double kBaseTolerance = 5.0 * kDeg;      // ... and base error below 5 degrees

#if defined(__SANITIZE_ADDRESS__)
inline constexpr int kTrialDivisor = 4;
#else
inline constexpr int kTrialDivisor = 1;
#endif

inline int trials(int n) { return std::max(3, n / kTrialDivisor); }

inline void noteSanitizer()
{
    if (kTrialDivisor > 1)
        std::cout << "[ stats    ] AddressSanitizer build: trial counts divided by "
                  << kTrialDivisor << std::endl;
}

// ---- poses and errors -------------------------------------------------------------------------

struct Pose
{
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    bool valid = false;
};

inline Pose poseOf(const cv::Mat& R, const cv::Mat& t)
{
    Pose p;
    if (R.rows != 3 || R.cols != 3 || t.total() != 3)
        return p;
    cv::Mat R64, t64;
    R.convertTo(R64, CV_64F);
    t.reshape(1, 3).convertTo(t64, CV_64F);
    cv::cv2eigen(R64, p.R);
    cv::cv2eigen(t64, p.t);
    p.valid = p.R.allFinite() && p.t.allFinite();
    return p;
}

inline Pose poseOf(const rs::RelativeOrientation& o)
{
    cv::Mat R, t;
    rs::relativeOrientationToRt(o, R, t);
    return poseOf(R, t);
}

struct Errors
{
    double rotation = M_PI;
    double base = M_PI;
    bool success() const { return rotation < kRotationTolerance && base < kBaseTolerance; }
};

inline Errors errorsOf(const StereoPair& sp, const Pose& p)
{
    Errors e;
    if (p.valid)
    {
        e.rotation = rotationError(sp, p.R);
        e.base = baseError(sp, p.t);
    }
    return e;
}

inline double wrapped(double a) { return std::atan2(std::sin(a), std::cos(a)); }

inline double angleDifference(const rs::RelativeOrientation& o,
                              const Eigen::Matrix<double, 5, 1>& truth)
{
    const double a[5] = {o.phi1, o.kappa1, o.omega2, o.phi2, o.kappa2};
    double d = 0.0;
    for (int k = 0; k < 5; ++k)
        d = std::max(d, std::abs(wrapped(a[k] - truth[k])));
    return d;
}

inline double maxAngleDifference(const rs::RelativeOrientation& o, const std::vector<double>& ref)
{
    Eigen::Matrix<double, 5, 1> r;
    for (int k = 0; k < 5; ++k)
        r[k] = ref.at(k);
    return angleDifference(o, r);
}

// ---- our solver and the seed ------------------------------------------------------------------

inline std::vector<rs::RelativeOrientation> ours(
    const StereoPair& sp,
    const rs::RelativeOrientationParams& params = rs::RelativeOrientationParams())
{
    std::vector<rs::RelativeOrientation> sols;
    rs::relativeOrientation(sp.pixels1(), sp.pixels2(), sp.K(), cv::noArray(), sp.K(),
                            cv::noArray(), sols, params);
    return sols;
}

inline constexpr std::uint64_t kSeed = 19930622u;

}  // namespace rotest

#endif  // RESECTION_TEST_RELATIVE_ORIENTATION_CHECKS_HPP
