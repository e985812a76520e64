// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Shared test helpers of test_twin_p4p*.cpp: the seed, the trial counts, the three methods, small
// statistics and the "[ stats    ]" lines, and cv::resection::intersectTwinP4P run on a TwinScene.
#ifndef RESECTION_TEST_TWIN_P4P_CHECKS_HPP
#define RESECTION_TEST_TWIN_P4P_CHECKS_HPP

#include <Eigen/Core>

#include <opencv2/core.hpp>
#include <opencv2/resection/twin_p4p.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "twin_p4p_scenes.hpp"

namespace twintest {

using resection_test::cameraMatrixCv;
using resection_test::knownPointsCv;
using resection_test::observationsCv;
using resection_test::TwinScene;

inline constexpr std::uint64_t kSeed = 19970301u;

// kTrialNote: printed with the scene counts of the pass/fail loops (trials() below).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr int kTrialDivisor = 5;  // AddressSanitizer: a fifth of the random scenes
inline constexpr const char* kTrialNote = " (AddressSanitizer build: 1/5 of the trials)";
#else
inline constexpr int kTrialDivisor = 1;
inline constexpr const char* kTrialNote = "";
#endif

// Pass/fail loops (every scene is checked on its own) run fewer scenes under AddressSanitizer; the
// statistical comparisons (medians, RMS) keep their full sample, which is what their bounds were
// measured on (they take a second or two even there).
inline int trials(int n) { return std::max(4, n / kTrialDivisor); }

inline constexpr int kMethods[3] = {cv::resection::TWIN_P4P_VIRTUAL_BASIS,
                                    cv::resection::TWIN_P4P_LEAST_SQUARES,
                                    cv::resection::TWIN_P4P_PAPER};

inline const char* methodName(int m)
{
    switch (m)
    {
    case cv::resection::TWIN_P4P_VIRTUAL_BASIS: return "virtual-basis";
    case cv::resection::TWIN_P4P_LEAST_SQUARES: return "least-squares";
    case cv::resection::TWIN_P4P_PAPER: return "paper";
    }
    return "?";
}

// ---- small statistics --------------------------------------------------------------------------

inline double quantile(std::vector<double> v, double q)
{
    if (v.empty())
        return std::nan("");
    std::sort(v.begin(), v.end());
    const size_t i =
        std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
    return v[i];
}
inline double median(const std::vector<double>& v) { return quantile(v, 0.5); }
inline double maxOf(const std::vector<double>& v)
{
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

inline void stats(const std::string& line) { std::cout << "[ stats    ] " << line << std::endl; }

inline std::string fmt(double v, int precision = 3)
{
    std::ostringstream os;
    os << std::setprecision(precision) << v;
    return os.str();
}

// ---- running the module on a scene -------------------------------------------------------------

struct TwinRun
{
    Eigen::Matrix3Xd X;
    std::vector<double> quality, residual;
};

inline Eigen::Matrix3Xd pointsFromMat(const cv::Mat& m)
{
    cv::Mat d;
    m.convertTo(d, CV_64F);
    d = d.reshape(1, static_cast<int>(d.total() * d.channels() / 3));
    Eigen::Matrix3Xd X(3, d.rows);
    for (int i = 0; i < d.rows; ++i)
        X.col(i) = Eigen::Vector3d(d.at<double>(i, 0), d.at<double>(i, 1), d.at<double>(i, 2));
    return X;
}

inline std::vector<double> column(const cv::Mat& m)
{
    std::vector<double> v;
    for (int i = 0; i < m.rows; ++i)
        v.push_back(m.at<double>(i, 0));
    return v;
}

// cv::resection::intersectTwinP4P on the pixels of a camera scene (no distortion).
inline TwinRun runPixels(const TwinScene& s, int method, bool noisy = true, bool refine = true)
{
    cv::Mat P, Q, G;
    cv::resection::intersectTwinP4P(
        knownPointsCv(s), observationsCv(s, 0, true, noisy), observationsCv(s, 1, true, noisy),
        observationsCv(s, 0, false, noisy), observationsCv(s, 1, false, noisy),
        cameraMatrixCv(s, 0), cv::noArray(), cameraMatrixCv(s, 1), cv::noArray(), P, method, Q, G,
        refine);
    return {pointsFromMat(P), column(Q), column(G)};
}

inline std::vector<double> errors(const Eigen::Matrix3Xd& X, const TwinScene& s)
{
    std::vector<double> e;
    for (int i = 0; i < s.unknown.cols(); ++i)
        e.push_back((X.col(i) - s.unknown.col(i)).norm());
    return e;
}

}  // namespace twintest

#endif  // RESECTION_TEST_TWIN_P4P_CHECKS_HPP
