// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The bundle adjustment's interior orientation: round trips interiorToOpenCV -> interiorFromOpenCV
// and back, interiorFromBlockCamera, scale invariance in the pixel count (1e8 px: no int overflow).
#include <gtest/gtest.h>

#include "bundle_camera_checks.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <cmath>
#include <vector>

#include "opencv2/resection/bundle.hpp"

namespace {

using namespace cameratest;

// ---- round trips --------------------------------------------------------------------------------

//! RMS over the test pixels of the difference of two interior orientations' ideal points, px.
double idealDifference(const rs::InteriorOrientation& a, const rs::InteriorOrientation& b)
{
    double sum = 0;
    const std::vector<cv::Point2d> px = testPixels(a.imageSize);
    const cv::Vec2d u = upp(a);
    for (const auto& p : px)
    {
        const cv::Vec2d e = correctedByLibrary(a, p) - correctedByLibrary(b, p);
        sum += std::pow(e[0] / u[0], 2) + std::pow(e[1] / u[1], 2);
    }
    return std::sqrt(sum / (double)px.size());
}

TEST(BundleCamera, RoundTripToOpenCVAndBack)
{
    struct Case
    {
        const char* name;
        rs::InteriorOrientation io;
    };
    rs::InteriorOrientation pixels = consumerCamera();  // the same camera in pixel units
    {
        const double px = pixels.pixelSize[0];
        pixels.pixelSize = cv::Vec2d(0, 0);
        pixels.c /= px;
        pixels.x0 /= px;
        pixels.y0 /= px;
        pixels.K1 *= px * px;
        pixels.K2 *= std::pow(px, 4);
        pixels.P1 *= px;
        pixels.P2 *= px;
    }
    for (const Case& t : {Case{"consumer", consumerCamera()}, Case{"metric", metricCamera()},
                          Case{"consumer, pixel units", pixels}})
    {
        const rs::InteriorOrientation& io = t.io;
        const Fit f = toOpenCV(io);
        rs::InteriorOrientation back;
        const double rms = rs::interiorFromOpenCV(f.K, f.d, io.imageSize, io.pixelSize, back);
        EXPECT_EQ(back.imageSize, io.imageSize);
        EXPECT_EQ(back.pixelSize, io.pixelSize);
        EXPECT_NEAR(back.c, io.c, 1e-12 * io.c) << t.name;
        EXPECT_NEAR(back.x0, io.x0, 1e-12 * io.c) << t.name;
        EXPECT_NEAR(back.y0, io.y0, 1e-12 * io.c) << t.name;
        EXPECT_NEAR(back.B1, 0.0, 1e-15) << t.name;
        EXPECT_NEAR(back.B2, 0.0, 1e-15) << t.name;
        // eq. 36 of the result against the original: within the two fits' RMS
        const double diff = idealDifference(io, back);
        EXPECT_LT(diff, 3 * (f.rms + rms) + 1e-9) << t.name;
        // and back to OpenCV: the same camera matrix and a model within the fits' RMS
        const Fit f2 = toOpenCV(back);
        EXPECT_LT(cv::norm(cv::Mat(f2.K), cv::Mat(f.K), cv::NORM_INF), 1e-9 * f.K(0, 0));
        std::vector<cv::Point2d> ideal;
        const std::vector<cv::Point2d> px = testPixels(io.imageSize);
        for (const auto& p : px)
            ideal.push_back(idealNormalised(io, p));
        const Spread e = spread(distortByOpenCV(ideal, f2), distortByOpenCV(ideal, f));
        EXPECT_LT(e.rms, 3 * (f.rms + rms + f2.rms) + 1e-9) << t.name;
        stats(cv::format(
            "round trip %s: rms to OpenCV %.3e, back %.3e, again %.3e px; eq. 36 "
            "of the result vs the original: rms %.3e px; OpenCV models: rms %.3e "
            "px; K1 %.6e -> %.6e, K2 %.6e -> %.6e, K3 0 -> %.3e",
            t.name, f.rms, rms, f2.rms, diff, e.rms, io.K1, back.K1, io.K2, back.K2, back.K3));
    }
}

TEST(BundleCamera, RoundTripFromOpenCV)
{
    // An OpenCV calibration (k1, k2, p1, p2, k3 of a wide-angle webcam, in pixels) -> eq. 36 ->
    // OpenCV: the same camera matrix and the same distortion within the fits' RMS.
    const cv::Matx33d K(1180.0, 0, 655.5, 0, 1180.0, 361.25, 0, 0, 1);
    const cv::Mat d = (cv::Mat_<double>(1, 5) << -0.21, 0.09, 4e-4, -2.5e-4, -0.015);
    const cv::Size size(1280, 720);
    for (const cv::Vec2d& pixelSize : {cv::Vec2d(0, 0), cv::Vec2d(0.003, 0.003)})
    {
        rs::InteriorOrientation io;
        const double rms = rs::interiorFromOpenCV(K, d, size, pixelSize, io);
        const double u = pixelSize[0] > 0 ? pixelSize[0] : 1.0;
        EXPECT_NEAR(io.c, 1180.0 * u, 1e-9 * io.c);
        EXPECT_NEAR(io.x0, (655.5 - 640) * u, 1e-9 * io.c);
        EXPECT_NEAR(io.y0, -(361.25 - 360) * u, 1e-9 * io.c);
        // first order: K1 = -k1 / c^2, P1 = -p2 / c, P2 = p1 / c (k1 rn^2 = 0.08 at the corner:
        // 20 % from the higher orders and K2, K3 correlated: only the signs and magnitudes)
        EXPECT_GT(io.K1, 0.0);  // k1 < 0 (barrel): eq. 36 moves the points outwards
        EXPECT_NEAR(io.K1, 0.21 / std::pow(io.c, 2), 0.3 * 0.21 / std::pow(io.c, 2));
        EXPECT_NEAR(io.P1, 2.5e-4 / io.c, 0.3 * 2.5e-4 / io.c);
        EXPECT_NEAR(io.P2, 4e-4 / io.c, 0.3 * 4e-4 / io.c);
        const Fit f = toOpenCV(io);
        EXPECT_LT(cv::norm(cv::Mat(f.K), cv::Mat(K), cv::NORM_INF), 1e-9 * K(0, 0));
        const std::vector<cv::Point2d> px = testPixels(size);
        std::vector<cv::Point2d> n;
        cv::undistortPoints(
            px, n, K, d, cv::noArray(), cv::noArray(),
            cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-15));
        Fit original;
        original.K = K;
        original.d = d;
        const Spread e = spread(distortByOpenCV(n, f), distortByOpenCV(n, original));
        EXPECT_LT(e.rms, 3 * (rms + f.rms)) << pixelSize;
        stats(
            cv::format("from OpenCV (pixel size %g): rms %.3e px, back %.3e px; OpenCV "
                       "models: rms %.3e max %.3e px",
                       pixelSize[0], rms, f.rms, e.rms, e.max));
    }
}

TEST(BundleCamera, InteriorFromBlockCamera)
{
    rs::BlockCamera cam;
    cam.imageSize = cv::Size(2272, 1704);
    cam.pixelSize = cv::Vec2d(0.0031925, 0.0031925);
    cam.principalDistance = 7.3;
    rs::InteriorOrientation io = rs::interiorFromBlockCamera(cam);
    EXPECT_EQ(io.imageSize, cam.imageSize);
    EXPECT_EQ(io.pixelSize, cam.pixelSize);
    EXPECT_EQ(io.c, 7.3);
    const double zero[] = {io.x0, io.y0, io.K1, io.K2, io.K3, io.P1, io.P2, io.B1, io.B2};
    for (double v : zero)
        EXPECT_EQ(v, 0.0);
    cam.principalPoint = cv::Point2d(1150.5, 840.25);  // pixels, y down
    io = rs::interiorFromBlockCamera(cam);
    EXPECT_NEAR(io.x0, (1150.5 - 1136) * 0.0031925, 1e-15);
    EXPECT_NEAR(io.y0, -(840.25 - 852) * 0.0031925, 1e-15);
    const Fit f = toOpenCV(io);
    EXPECT_NEAR(f.K(0, 2), 1150.5, 1e-9);
    EXPECT_NEAR(f.K(1, 2), 840.25, 1e-9);
    EXPECT_NEAR(f.K(0, 0), 7.3 / 0.0031925, 1e-9);
}

// ---- scale invariance in the pixel count ---------------------------------------------------------

TEST(BundleCamera, PixelCountScaleInvariance)
{
    // The same physical camera sampled 5e4 times finer (1.1e8 x 8.5e7 pixels): the distortion
    // coefficients are the same and the RMS (pixels) 5e4 times larger. (The conversion grid must
    // not overflow int: 1.1e8 * 40 > 2^31.)
    const rs::InteriorOrientation io = consumerCamera();
    const int k = 50000;
    rs::InteriorOrientation fine = io;
    fine.imageSize = cv::Size(io.imageSize.width * k, io.imageSize.height * k);
    fine.pixelSize = io.pixelSize / k;
    const Fit a = toOpenCV(io), b = toOpenCV(fine);
    for (int i = 0; i < 5; ++i)
        EXPECT_NEAR(coefficient(b, i), coefficient(a, i), 1e-6 * std::abs(coefficient(a, i)))
            << "coefficient " << i;
    EXPECT_NEAR(b.rms, k * a.rms, 1e-6 * k * a.rms);
    EXPECT_NEAR(b.K(0, 0), k * a.K(0, 0), 1e-9 * k * a.K(0, 0));
    rs::InteriorOrientation back;
    const double rms = rs::interiorFromOpenCV(b.K, b.d, fine.imageSize, fine.pixelSize, back);
    EXPECT_LT(idealDifference(fine, back), 3 * (b.rms + rms));
    stats(cv::format("x%d pixels: rms %.6e px (x1: %.6e px)", k, b.rms, a.rms));
}

}  // namespace
