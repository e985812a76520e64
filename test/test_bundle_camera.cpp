// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The interior orientation of the bundle adjustment (opencv2/resection/bundle.hpp,
// src/bundle_camera.cpp, src/bundle_model.hpp): Brown's model of Hattori & Seki eq. 36 and its
// conversion to and from OpenCV's camera model.
//
// - zero distortion: interiorToOpenCV() is exact (fx = c / px, fy = c / py, cx = W / 2 + x0 / px,
//   cy = H / 2 - y0 / py, zero coefficients, RMS ~ 0);
// - small distortion: the fitted OpenCV coefficients agree with the first-order inversion of
//   eq. 36 (derived below), with an error that is second order in the distortion;
// - behaviour on two real cameras (a DBAT-like consumer camera and the metric camera of Table 2):
//   pixels corrected by eq. 36 and distorted again by cv::projectPoints with the fitted model come
//   back to the measured pixels within the returned RMS, and cv::undistortPoints reproduces the
//   ideal points of eq. 36;
// - bad input: cv::Exception naming the field and the value.
//
// First-order inversion of eq. 36 (x, y photogrammetric, y up, image units; OpenCV's normalised
// coordinates xn = x / c, yn = -y / c, y down). Eq. 36 corrects the measured point m into the
// ideal one i: x_i = x_m (1 + K1 r^2 + K2 r^4 + K3 r^6) + P1 (r^2 + 2 x^2) + 2 P2 x y, and
// y_i = y_m (1 + ...) + 2 P1 x y + P2 (r^2 + 2 y^2). OpenCV distorts the ideal point into the
// measured one. To first order in the coefficients, m = i - (the correction at i); with
// x = c xn, y = -c yn, r^2 = c^2 rn^2:
//   xn_m = xn (1 - K1 c^2 rn^2 - K2 c^4 rn^4 - K3 c^6 rn^6) - P1 c (rn^2 + 2 xn^2) + 2 P2 c xn yn
//   yn_m = yn (1 - ...) - 2 P1 c xn yn + P2 c (rn^2 + 2 yn^2)
// and OpenCV's x_d = xn (1 + k1 rn^2 + k2 rn^4 + k3 rn^6) + 2 p1 xn yn + p2 (rn^2 + 2 xn^2),
// y_d = yn (...) + p1 (rn^2 + 2 yn^2) + 2 p2 xn yn give
//   k1 = -K1 c^2, k2 = -K2 c^4, k3 = -K3 c^6, p1 = P2 c, p2 = -P1 c
// (c in image units: OpenCV's coefficients are dimensionless, eq. 36's in image units^-n), i.e.
// K1 = -k1 / c^2, K2 = -k2 / c^4, P1 = -p2 / c, P2 = p1 / c. The neglected terms are products of
// two coefficients (e.g. 3 K1^2 r^4 in the inversion of the radial term): with eps the largest
// displacement of one term at the image corner relative to the radius (K1 s^2, P1 s, ...), the
// relative error of each fitted coefficient is O(eps).
//
// The round trips interiorToOpenCV -> interiorFromOpenCV and back, interiorFromBlockCamera and the
// scale invariance in the pixel count: test_bundle_camera_roundtrip.cpp; the shared helpers:
// common/bundle_camera_checks.hpp.
//
// Every comparison prints a "[ stats    ]" line.
#include <gtest/gtest.h>

#include "bundle_camera_checks.hpp"
#include "expect_throws.hpp"
#include "interior_parameters.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bundle_model.hpp"
#include "opencv2/resection/bundle.hpp"

namespace {

using namespace cameratest;
using resection_test::expectThrows;

// ---- the cameras ------------------------------------------------------------------------------

rs::InteriorOrientation withoutDistortion(rs::InteriorOrientation io)
{
    io.K1 = io.K2 = io.K3 = io.P1 = io.P2 = 0;
    return io;
}

// ---- eq. 36, written out here in the public units (independent of the library's packing) ------

//! Eq. 36 (with K3, B1, B2) of a measured point, public coefficients.
cv::Vec2d eq36(const rs::InteriorOrientation& io, const cv::Vec2d& m)
{
    const double xb = m[0] - io.x0, yb = m[1] - io.y0, r2 = xb * xb + yb * yb;
    const double d = io.K1 * r2 + io.K2 * r2 * r2 + io.K3 * r2 * r2 * r2;
    return cv::Vec2d(
        xb + xb * d + io.P1 * (r2 + 2 * xb * xb) + 2 * io.P2 * xb * yb + io.B1 * xb + io.B2 * yb,
        yb + yb * d + 2 * io.P1 * xb * yb + io.P2 * (r2 + 2 * yb * yb));
}

double halfDiagonal(const rs::InteriorOrientation& io)
{
    const cv::Vec2d u = upp(io);
    return 0.5 * std::hypot(io.imageSize.width * u[0], io.imageSize.height * u[1]);
}

//! Normalised points -> pixels through K (no distortion).
std::vector<cv::Point2d> throughK(const std::vector<cv::Point2d>& n, const cv::Matx33d& K)
{
    std::vector<cv::Point2d> out;
    for (const auto& p : n)
        out.emplace_back(K(0, 0) * p.x + K(0, 1) * p.y + K(0, 2), K(1, 1) * p.y + K(1, 2));
    return out;
}

// ---- eq. 36 itself ------------------------------------------------------------------------------

TEST(BundleCamera, CorrectImagePointIsEq36InThePublicUnits)
{
    // packInterior scales the coefficients by the normalising radius; correctImagePoint must still
    // be eq. 36 of the public coefficients (K3, B1, B2 included).
    for (rs::InteriorOrientation io : {consumerCamera(), metricCamera()})
    {
        const double s = halfDiagonal(io);
        EXPECT_NEAR(bundle::normalisingRadius(io), s, 1e-12 * s);
        io.K3 = 0.02 / std::pow(s, 6);
        io.B1 = 3e-4;
        io.B2 = -2e-4;
        double worst = 0;
        for (const auto& px : testPixels(io.imageSize))
        {
            const cv::Vec2d expect = eq36(io, photo(io, px));
            worst = std::max(worst, cv::norm(correctedByLibrary(io, px) - expect) / s);
        }
        EXPECT_LT(worst, 1e-14);
        // and packInterior / unpackInterior are inverse to each other
        double p[bundle::kInteriorSize];
        bundle::packInterior(io, p);
        rs::InteriorOrientation back;
        back.imageSize = io.imageSize;
        back.pixelSize = io.pixelSize;
        bundle::unpackInterior(p, back);
        for (const resection_test::InteriorParameter& q : resection_test::kInteriorParameters)
            EXPECT_NEAR(back.*q.value, io.*q.value, 1e-14 * std::abs(io.*q.value)) << q.name;
        stats(
            cv::format("eq. 36 through correctImagePoint vs written out: max |difference| / s "
                       "= %.3g",
                       worst));
    }
}

// ---- zero distortion: exact ---------------------------------------------------------------------

TEST(BundleCamera, ZeroDistortionIsExact)
{
    rs::InteriorOrientation nonSquare = withoutDistortion(consumerCamera());
    nonSquare.pixelSize = cv::Vec2d(0.0031925, 0.0033);
    rs::InteriorOrientation pixels;  // image units: pixels
    pixels.imageSize = cv::Size(640, 480);
    pixels.c = 812.5;
    pixels.x0 = 3.25;
    pixels.y0 = -7.5;
    for (const rs::InteriorOrientation& io : {withoutDistortion(consumerCamera()),
                                              withoutDistortion(metricCamera()), nonSquare, pixels})
    {
        const Fit f = toOpenCV(io);
        const cv::Vec2d u = upp(io);
        const double W = io.imageSize.width, H = io.imageSize.height;
        const double fx = io.c / u[0], fy = io.c / u[1];
        EXPECT_NEAR(f.K(0, 0), fx, 1e-12 * fx);
        EXPECT_NEAR(f.K(1, 1), fy, 1e-12 * fy);
        EXPECT_NEAR(f.K(0, 2), W / 2 + io.x0 / u[0], 1e-12 * W);
        EXPECT_NEAR(f.K(1, 2), H / 2 - io.y0 / u[1], 1e-12 * H);
        EXPECT_EQ(f.K(0, 1), 0.0);
        EXPECT_EQ(f.K(1, 0), 0.0);
        EXPECT_EQ(f.K(2, 0), 0.0);
        EXPECT_EQ(f.K(2, 1), 0.0);
        EXPECT_EQ(f.K(2, 2), 1.0);
        for (int k = 0; k < 5; ++k)
            EXPECT_LT(std::abs(coefficient(f, k)), 1e-12) << "coefficient " << k;
        EXPECT_LT(f.rms, 1e-9);
        stats(cv::format(
            "zero distortion %d x %d px: rms = %.3g px, coefficients (%g, %g, %g, %g, %g)",
            io.imageSize.width, io.imageSize.height, f.rms, coefficient(f, 0), coefficient(f, 1),
            coefficient(f, 2), coefficient(f, 3), coefficient(f, 4)));
    }
}

TEST(BundleCamera, AffinityAndShearGoIntoTheCameraMatrix)
{
    // bundle.hpp: fx = c / ((1 + B1) px), skew fx B2; without distortion the fit stays exact.
    rs::InteriorOrientation io = withoutDistortion(consumerCamera());
    io.B1 = 2e-3;
    io.B2 = -1e-3;
    const Fit f = toOpenCV(io);
    const double fx = io.c / ((1 + io.B1) * io.pixelSize[0]);
    EXPECT_NEAR(f.K(0, 0), fx, 1e-12 * fx);
    EXPECT_NEAR(f.K(0, 1), fx * io.B2, 1e-12 * fx);
    EXPECT_NEAR(f.K(1, 1), io.c / io.pixelSize[1], 1e-12 * fx);
    EXPECT_LT(f.rms, 1e-9);
    // the pixel of an ideal point through that K is the measured pixel (eq. 36 with B1, B2)
    std::vector<cv::Point2d> px = testPixels(io.imageSize), ideal;
    for (const auto& p : px)
        ideal.push_back(idealNormalised(io, p));
    const Spread e = spread(throughK(ideal, f.K), px);
    EXPECT_LT(e.max, 1e-9);
    // and interiorFromOpenCV takes B1 from fy / fx and B2 from the skew
    rs::InteriorOrientation back;
    interiorFromOpenCV(f.K, f.d, io.imageSize, io.pixelSize, back);
    EXPECT_NEAR(back.c, io.c, 1e-12 * io.c);
    EXPECT_NEAR(back.B1, io.B1, 1e-12);
    EXPECT_NEAR(back.B2, io.B2, 1e-12);
}

// ---- small distortion: the first-order conversion -----------------------------------------------

struct FirstOrderError
{
    double worst = 0;  // largest relative error of k1, k2, k3, p1, p2
    double k3Corner = 0;
};

FirstOrderError firstOrder(rs::InteriorOrientation io, double eps, bool withK3, bool print)
{
    const double s = halfDiagonal(io), c = io.c;
    io.K1 = eps / (s * s);
    io.K2 = -0.5 * eps / std::pow(s, 4);
    io.K3 = withK3 ? 0.4 * eps / std::pow(s, 6) : 0.0;
    io.P1 = 0.3 * eps / s;
    io.P2 = -0.2 * eps / s;
    const Fit f = toOpenCV(io);
    const double expect[5] = {-io.K1 * c * c, -io.K2 * std::pow(c, 4), io.P2 * c, -io.P1 * c,
                              -io.K3 * std::pow(c, 6)};
    const char* names[5] = {"k1", "k2", "p1", "p2", "k3"};
    FirstOrderError r;
    std::string line = cv::format("eps %.0e%s: relative errors", eps, withK3 ? " (K3)" : "");
    for (int k = 0; k < 5; ++k)
    {
        if (expect[k] == 0)
            continue;
        const double rel = std::abs(coefficient(f, k) / expect[k] - 1);
        r.worst = std::max(r.worst, rel);
        line += cv::format(" %s %.2e", names[k], rel);
    }
    // k3 when eq. 36 has no K3: its displacement at the corner (rn = s / c) is second order
    const double rn = s / c;
    r.k3Corner = std::abs(coefficient(f, 4)) * std::pow(rn, 6);
    if (!withK3)
        line += cv::format("; |k3| rn^6 at the corner %.2e", r.k3Corner);
    line += cv::format("; fit rms %.2e px", f.rms);
    if (print)
        stats(line);
    return r;
}

TEST(BundleCamera, SmallDistortionFollowsTheFirstOrderConversion)
{
    // The relative error of each coefficient is O(eps) (products of two coefficients neglected;
    // e.g. k2 picks up 3 K1^2 c^4 from the inversion of the radial term, 6 eps relative here):
    // measured 1 eps .. 7.7 eps for these two geometries, and 10x smaller for 10x smaller eps (the
    // error is second order, not a sign or scale mistake, which would stay O(1)). The bound 20 eps
    // leaves a margin of 2.6 over the worst measured value.
    for (const rs::InteriorOrientation& io : {consumerCamera(), metricCamera()})
    {
        for (bool withK3 : {false, true})
        {
            double previous = 0;
            for (double eps : {1e-3, 1e-4, 1e-5})
            {
                const FirstOrderError e = firstOrder(io, eps, withK3, true);
                EXPECT_LT(e.worst, 20 * eps) << "eps " << eps;
                if (!withK3)
                {
                    EXPECT_LT(e.k3Corner, 10 * eps * eps) << "eps " << eps;
                }
                if (previous > 0)  // second order: 10x smaller eps, ~10x smaller relative error
                {
                    EXPECT_LT(e.worst, 0.2 * previous) << "eps " << eps;
                }
                previous = e.worst;
            }
        }
    }
}

TEST(BundleCamera, FirstOrderSignsOnTheImage)
{
    // The signs, seen on the image. Positive K1: eq. 36 moves the measured point outwards to
    // correct it, so the measured point lies inside the ideal one (OpenCV's k1 < 0, barrel).
    // Positive P1: on the x axis eq. 36 adds 3 P1 x^2 to x, so the measured point lies at -x of
    // the ideal one. Positive P2: on the y axis (up) it adds 3 P2 y^2 to y, so the measured point
    // lies below the ideal one (larger v).
    rs::InteriorOrientation io = withoutDistortion(metricCamera());
    const cv::Point2d onX(0.3, 0), up(0, -0.3);  // ideal normalised points (OpenCV: y down)
    auto pixel = [](const Fit& f, const cv::Point2d& n) { return throughK({n}, f.K)[0]; };
    io.K1 = 1e-8;
    Fit f = toOpenCV(io);
    EXPECT_LT(coefficient(f, 0), 0.0);
    EXPECT_LT(distortByOpenCV({onX}, f)[0].x, pixel(f, onX).x);
    io.K1 = 0;
    io.P1 = 1e-6;
    f = toOpenCV(io);
    EXPECT_LT(coefficient(f, 3), 0.0);  // p2 = -P1 c
    EXPECT_LT(distortByOpenCV({onX}, f)[0].x, pixel(f, onX).x);
    EXPECT_NEAR(distortByOpenCV({onX}, f)[0].y, pixel(f, onX).y, 1e-6);
    io.P1 = 0;
    io.P2 = 1e-6;
    f = toOpenCV(io);
    EXPECT_GT(coefficient(f, 2), 0.0);  // p1 = P2 c
    EXPECT_GT(distortByOpenCV({up}, f)[0].y, pixel(f, up).y);
    EXPECT_NEAR(distortByOpenCV({up}, f)[0].x, pixel(f, up).x, 1e-6);
}

// ---- behaviour: OpenCV's functions with the fitted model ----------------------------------------

struct Behaviour
{
    double fitRms = 0;
    Spread reprojection, undistortDefault, undistortIterated;
};

Behaviour behaviour(const rs::InteriorOrientation& io)
{
    Behaviour b;
    const Fit f = toOpenCV(io);
    b.fitRms = f.rms;
    const std::vector<cv::Point2d> measured = testPixels(io.imageSize);
    std::vector<cv::Point2d> ideal;
    for (const auto& px : measured)
        ideal.push_back(idealNormalised(io, px));
    // eq. 36 corrects, OpenCV's model distorts back
    b.reprojection = spread(distortByOpenCV(ideal, f), measured);
    // cv::undistortPoints on the measured pixels: eq. 36's ideal points (compared in pixels,
    // through K), with OpenCV's default iterations and iterated to convergence
    std::vector<cv::Point2d> und, undIter;
    cv::undistortPoints(measured, und, f.K, f.d);
    cv::undistortPoints(
        measured, undIter, f.K, f.d, cv::noArray(), cv::noArray(),
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-15));
    b.undistortDefault = spread(throughK(und, f.K), throughK(ideal, f.K));
    b.undistortIterated = spread(throughK(undIter, f.K), throughK(ideal, f.K));
    return b;
}

void checkBehaviour(const char* name, const rs::InteriorOrientation& io, double maxRms)
{
    const Behaviour b = behaviour(io);
    stats(
        cv::format("%s: fit rms %.3e px; eq. 36 then projectPoints: rms %.3e max %.3e px; "
                   "undistortPoints vs eq. 36: rms %.3e max %.3e px (default iterations), "
                   "rms %.3e max %.3e px (iterated)",
                   name, b.fitRms, b.reprojection.rms, b.reprojection.max, b.undistortDefault.rms,
                   b.undistortDefault.max, b.undistortIterated.rms, b.undistortIterated.max));
    EXPECT_LT(b.fitRms, maxRms) << name;
    // The test pixels are another grid over the same image: their RMS is the fit's within a few
    // per cent; the worst pixel (a corner) a few times it.
    EXPECT_LT(b.reprojection.rms, 1.5 * b.fitRms + 1e-9) << name;
    EXPECT_LT(b.undistortIterated.rms, 1.5 * b.fitRms + 1e-9) << name;
    // The misfit of the two models is largest in the image corners (the r^8 and higher terms of
    // the inverted series that OpenCV's k1, k2, k3 cannot follow): there 7-10 times the RMS.
    EXPECT_LT(b.reprojection.max, 15 * b.fitRms + 1e-9) << name;
    EXPECT_LT(b.undistortIterated.max, 15 * b.fitRms + 1e-9) << name;
    // OpenCV's default undistortPoints (5 fixed-point iterations) suffices for these cameras
    EXPECT_LT(b.undistortDefault.rms, 1.5 * b.fitRms + 1e-9) << name;
}

TEST(BundleCamera, ConsumerCameraThroughOpenCV)
{
    // K1 s^2 = 0.06, K2 s^4 = -0.04: eq. 36 and OpenCV's model differ by a few hundredths of a
    // pixel (measured 0.039 px RMS, 0.4 px in the corners).
    checkBehaviour("consumer camera (DBAT-like)", consumerCamera(), 0.1);
}

TEST(BundleCamera, MetricCameraThroughOpenCV)
{
    // Table 2: 6 px of radial distortion at the corner; the two models agree to ~1e-3 px RMS
    // (measured 8e-4 px, 6e-3 px in the corners).
    checkBehaviour("metric camera (Table 2)", metricCamera(), 1e-3);
}

TEST(BundleCamera, MetricCameraTable2FirstOrder)
{
    // The paper's own coefficients are small (K1 s^2 = -1e-3, K2 s^4 = -1e-4, P1 s = 1e-4): the
    // first-order conversion holds, each term's displacement at the corner (rn = s / c) to a few
    // eps^2 of the radius. K2 is so small that 3 K1^2 c^4, the second-order term of the inverted
    // radial series x_m = x_i (1 - K1 r^2 + (3 K1^2 - K2) r^4 - ...), is 3 % of k2: with it, k2
    // agrees to 0.1 %.
    const rs::InteriorOrientation io = metricCamera();
    const Fit f = toOpenCV(io);
    const double c = io.c, s = halfDiagonal(io), rn = s / c;
    const double eps = std::abs(io.K1) * s * s;
    const double expect[5] = {-io.K1 * c * c, -io.K2 * std::pow(c, 4), io.P2 * c, -io.P1 * c, 0};
    const int power[5] = {2, 4, 1, 1, 6};  // displacement of each term / radius: coefficient rn^n
    std::string line = "Table 2 camera: fitted (first order):";
    for (int k = 0; k < 5; ++k)
    {
        EXPECT_LT(std::abs(coefficient(f, k) - expect[k]) * std::pow(rn, power[k]), 5 * eps * eps)
            << "coefficient " << k;
        line += cv::format(" %.6e (%.6e)", coefficient(f, k), expect[k]);
    }
    const double k2second = (3 * io.K1 * io.K1 - io.K2) * std::pow(c, 4);
    EXPECT_NEAR(coefficient(f, 1), k2second, 2e-3 * k2second);
    stats(line + cv::format("; k2 to second order %.6e (%.2e relative)", k2second,
                            coefficient(f, 1) / k2second - 1));
}

// ---- bad input ----------------------------------------------------------------------------------

TEST(BundleCamera, BadInteriorOrientationNamesTheFieldAndTheValue)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    struct Bad
    {
        const char* what;
        rs::InteriorOrientation io;
        const char* fragment;
    };
    std::vector<Bad> bad;
    auto add = [&](const char* what, auto spoil, const char* fragment) {
        rs::InteriorOrientation io = consumerCamera();
        spoil(io);
        bad.push_back({what, io, fragment});
    };
    using IO = rs::InteriorOrientation;
    add(
        "zero width", [](IO& io) { io.imageSize = cv::Size(0, 1704); }, "imageSize = 0 x 1704");
    add(
        "negative height", [](IO& io) { io.imageSize = cv::Size(2272, -5); },
        "imageSize = 2272 x -5");
    add(
        "empty size", [](IO& io) { io.imageSize = cv::Size(); }, "imageSize = 0 x 0");
    add(
        "c = 0", [](IO& io) { io.c = 0; }, "c = 0");
    add(
        "c < 0", [](IO& io) { io.c = -7.3; }, "c = -7.3");
    add(
        "c NaN", [&](IO& io) { io.c = nan; }, "c = nan");
    add(
        "x0 inf", [&](IO& io) { io.x0 = inf; }, "x0 = inf");
    add(
        "y0 NaN", [&](IO& io) { io.y0 = nan; }, "y0 = nan");
    add(
        "K1 NaN", [&](IO& io) { io.K1 = nan; }, "K1 = nan");
    add(
        "K2 -inf", [&](IO& io) { io.K2 = -inf; }, "K2 = -inf");
    add(
        "K3 NaN", [&](IO& io) { io.K3 = nan; }, "K3 = nan");
    add(
        "P1 NaN", [&](IO& io) { io.P1 = nan; }, "P1 = nan");
    add(
        "P2 inf", [&](IO& io) { io.P2 = inf; }, "P2 = inf");
    add(
        "B1 NaN", [&](IO& io) { io.B1 = nan; }, "B1 = nan");
    add(
        "B2 NaN", [&](IO& io) { io.B2 = nan; }, "B2 = nan");
    add(
        "B1 -1", [](IO& io) { io.B1 = -1; }, "B1 = -1");
    add(
        "pixel size negative", [](IO& io) { io.pixelSize = cv::Vec2d(-0.0031925, 0.0031925); },
        "pixelSize = (-0.0031925, 0.0031925)");
    add(
        "pixel size half zero", [](IO& io) { io.pixelSize = cv::Vec2d(0, 0.0031925); },
        "pixelSize = (0, 0.0031925)");
    add(
        "pixel size NaN", [&](IO& io) { io.pixelSize = cv::Vec2d(nan, 0.0031925); },
        "pixelSize = (nan, 0.0031925)");
    add(
        "pixel size inf", [&](IO& io) { io.pixelSize = cv::Vec2d(0.0031925, inf); },
        "pixelSize = (0.0031925, inf)");
    for (const Bad& b : bad)
    {
        cv::Mat K, d;
        expectThrows([&] { rs::interiorToOpenCV(b.io, K, d); }, cv::Error::StsBadArg,
                     std::string("io.") + b.fragment, b.what);
    }
}

TEST(BundleCamera, BadBlockCameraNamesTheFieldAndTheValue)
{
    rs::BlockCamera cam;
    cam.imageSize = cv::Size(2272, 1704);
    cam.pixelSize = cv::Vec2d(0.0031925, 0.0031925);
    cam.principalDistance = 7.3;
    rs::BlockCamera c = cam;
    c.principalDistance = 0;
    expectThrows([&] { rs::interiorFromBlockCamera(c); }, cv::Error::StsBadArg, "= 0",
                 "principalDistance 0");
    c = cam;
    c.imageSize = cv::Size(-1, 10);
    expectThrows([&] { rs::interiorFromBlockCamera(c); }, cv::Error::StsBadArg,
                 "imageSize = -1 x 10", "negative image width");
    c = cam;
    c.pixelSize = cv::Vec2d(-1, -1);
    expectThrows([&] { rs::interiorFromBlockCamera(c); }, cv::Error::StsBadArg,
                 "pixelSize = (-1, -1)", "negative pixel size");
    c = cam;
    c.principalPoint = cv::Point2d(std::numeric_limits<double>::quiet_NaN(), 3);
    expectThrows([&] { rs::interiorFromBlockCamera(c); }, cv::Error::StsBadArg, "nan",
                 "NaN principal point");
}

TEST(BundleCamera, BadOpenCVModelNamesTheArgumentAndTheValue)
{
    const cv::Matx33d K(2286.6, 0, 1148.8, 0, 2286.6, 860.5, 0, 0, 1);
    const cv::Mat d = (cv::Mat_<double>(1, 5) << -0.1, 0.05, 1e-4, -1e-4, 0);
    const cv::Size size(2272, 1704);
    const cv::Vec2d px(0.0031925, 0.0031925);
    rs::InteriorOrientation io;
    expectThrows([&] { rs::interiorFromOpenCV(K, d, cv::Size(0, 1704), px, io); },
                 cv::Error::StsBadArg, "imageSize = 0 x 1704", "zero image width");
    expectThrows([&] { rs::interiorFromOpenCV(K, d, size, cv::Vec2d(-1, 0.003), io); },
                 cv::Error::StsBadArg, "pixelSize = (-1, 0.003)", "negative pixel size");
    expectThrows([&] { rs::interiorFromOpenCV(K, d, size, cv::Vec2d(0.003, NAN), io); },
                 cv::Error::StsBadArg, "pixelSize = (0.003, nan)", "NaN pixel size");
    cv::Matx33d bad = K;
    bad(0, 0) = -5;
    expectThrows([&] { rs::interiorFromOpenCV(bad, d, size, px, io); }, cv::Error::StsBadArg,
                 "cameraMatrix: fx", "negative fx");
    bad = K;
    bad(1, 2) = NAN;
    expectThrows([&] { rs::interiorFromOpenCV(bad, d, size, px, io); }, cv::Error::StsBadArg,
                 "cameraMatrix", "NaN cy");
    expectThrows([&] { rs::interiorFromOpenCV(cv::Mat::eye(2, 2, CV_64F), d, size, px, io); },
                 cv::Error::StsBadSize, "cameraMatrix is 2x2", "2x2 camera matrix");
    expectThrows([&] { rs::interiorFromOpenCV(K, cv::Mat::zeros(1, 3, CV_64F), size, px, io); },
                 cv::Error::StsBadSize, "distCoeffs has 3 elements", "3 coefficients");
    cv::Mat dn = d.clone();
    dn.at<double>(2) = NAN;
    expectThrows([&] { rs::interiorFromOpenCV(K, dn, size, px, io); }, cv::Error::StsBadArg,
                 "distCoeffs", "NaN coefficient");
    // an empty distCoeffs is no distortion (up to rounding: each term < 1e-12 of the radius)
    EXPECT_LT(rs::interiorFromOpenCV(K, cv::noArray(), size, px, io), 1e-9);
    const double s = halfDiagonal(io);
    EXPECT_LT(std::abs(io.K1) * s * s, 1e-12);
    EXPECT_LT(std::abs(io.K2) * std::pow(s, 4), 1e-12);
    EXPECT_LT(std::abs(io.K3) * std::pow(s, 6), 1e-12);
    EXPECT_LT(std::abs(io.P1) * s, 1e-12);
    EXPECT_LT(std::abs(io.P2) * s, 1e-12);
}

}  // namespace
