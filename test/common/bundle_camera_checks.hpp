// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Shared test helper for test/test_bundle_camera*.cpp: the two cameras, eq. 36 of Hattori & Seki
// through the library, the test pixels and the conversion to OpenCV's model with its checks.
#ifndef RESECTION_TEST_BUNDLE_CAMERA_CHECKS_HPP
#define RESECTION_TEST_BUNDLE_CAMERA_CHECKS_HPP

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "bundle_model.hpp"
#include "opencv2/resection/bundle.hpp"

namespace cameratest {

namespace rs = cv::resection;
namespace bundle = cv::resection::bundle;

inline void stats(const std::string& line) { std::cout << "[ stats    ] " << line << std::endl; }

// ---- the cameras ------------------------------------------------------------------------------

//! A consumer camera like DBAT's example (2272 x 1704 px of 3.1925 um, c = 7.3 mm).
inline rs::InteriorOrientation consumerCamera()
{
    rs::InteriorOrientation io;
    io.imageSize = cv::Size(2272, 1704);
    io.pixelSize = cv::Vec2d(0.0031925, 0.0031925);
    io.c = 7.3;
    io.x0 = 0.041;
    io.y0 = -0.027;
    io.K1 = 3e-3;
    io.K2 = -1e-4;
    io.P1 = 1.2e-5;
    io.P2 = -0.8e-5;
    return io;
}

//! The metric camera of Hattori & Seki's Table 2 (23 cm format, here 9200 x 9200 px of 25 um).
inline rs::InteriorOrientation metricCamera()
{
    rs::InteriorOrientation io;
    io.imageSize = cv::Size(9200, 9200);
    io.pixelSize = cv::Vec2d(0.025, 0.025);
    io.c = 249.575;
    io.x0 = -0.076;
    io.y0 = -0.341;
    io.K1 = -0.373e-7;
    io.K2 = -0.136e-12;
    io.P1 = 0.609e-6;
    io.P2 = -0.291e-6;
    return io;
}

// ---- eq. 36, written out here in the public units (independent of the library's packing) ------

inline cv::Vec2d upp(const rs::InteriorOrientation& io)
{
    return io.pixelSize == cv::Vec2d(0, 0) ? cv::Vec2d(1, 1) : io.pixelSize;
}

//! Photogrammetric image coordinates (x right, y up, image centre) of a pixel.
inline cv::Vec2d photo(const rs::InteriorOrientation& io, const cv::Point2d& px)
{
    const cv::Vec2d u = upp(io);
    return cv::Vec2d((px.x - 0.5 * io.imageSize.width) * u[0],
                     -(px.y - 0.5 * io.imageSize.height) * u[1]);
}

//! The ideal point of a measured pixel through the library's correctImagePoint (internal units).
inline cv::Vec2d correctedByLibrary(const rs::InteriorOrientation& io, const cv::Point2d& px)
{
    double p[bundle::kInteriorSize];
    bundle::packInterior(io, p);
    const cv::Vec2d m = photo(io, px);
    double xc = 0, yc = 0;
    bundle::correctImagePoint(p, bundle::normalisingRadius(io), m[0], m[1], xc, yc);
    return cv::Vec2d(xc, yc);
}

//! OpenCV's normalised ideal coordinates (y down) of a measured pixel under eq. 36.
inline cv::Point2d idealNormalised(const rs::InteriorOrientation& io, const cv::Point2d& px)
{
    const cv::Vec2d i = correctedByLibrary(io, px);
    return cv::Point2d(i[0] / io.c, -i[1] / io.c);
}

//! Test pixels: a 57 x 43 grid offset from the conversion grid (41 x 31), corners included.
inline std::vector<cv::Point2d> testPixels(const cv::Size& size)
{
    std::vector<cv::Point2d> px;
    for (int j = 0; j < 43; ++j)
        for (int i = 0; i < 57; ++i)
            px.emplace_back(size.width * (i / 56.0), size.height * (j / 42.0));
    return px;
}

struct Fit
{
    double rms = 0;
    cv::Matx33d K;
    cv::Mat d;  // 1 x 5 (k1, k2, p1, p2, k3)
};

inline Fit toOpenCV(const rs::InteriorOrientation& io)
{
    Fit f;
    cv::Mat K;
    f.rms = rs::interiorToOpenCV(io, K, f.d);
    EXPECT_EQ(K.rows, 3);
    EXPECT_EQ(K.cols, 3);
    EXPECT_EQ(K.type(), CV_64F);
    EXPECT_EQ(f.d.total(), 5u);
    EXPECT_EQ(f.d.type(), CV_64F);
    K.copyTo(f.K);
    return f;
}

inline double coefficient(const Fit& f, int k) { return f.d.at<double>(k); }

//! RMS and maximum of point distances, pixels.
struct Spread
{
    double rms = 0, max = 0;
};

inline Spread spread(const std::vector<cv::Point2d>& a, const std::vector<cv::Point2d>& b)
{
    Spread s;
    for (size_t i = 0; i < a.size(); ++i)
    {
        const double e = cv::norm(a[i] - b[i]);
        s.rms += e * e;
        s.max = std::max(s.max, e);
    }
    s.rms = std::sqrt(s.rms / (double)a.size());
    return s;
}

//! cv::projectPoints of the ideal normalised points (camera at the origin, no rotation).
inline std::vector<cv::Point2d> distortByOpenCV(const std::vector<cv::Point2d>& ideal, const Fit& f)
{
    std::vector<cv::Point3d> rays;
    for (const auto& p : ideal)
        rays.emplace_back(p.x, p.y, 1.0);
    std::vector<cv::Point2d> out;
    cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), f.K, f.d, out);
    return out;
}

}  // namespace cameratest

#endif  // RESECTION_TEST_BUNDLE_CAMERA_CHECKS_HPP
