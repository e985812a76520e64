// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The synthetic camera-calibration block of Hattori & Seki 5.(2) (test/common/calibration_block.hpp,
// doc/calibration_block.md): the generator against independent computations.
//  - projection: noise-free, no distortion: every observation equals cv::projectPoints of the truth
//    with K = [c / pixel, 0, cx0 + x0 / pixel; 0, c / pixel, cy0 - y0 / pixel; 0, 0, 1];
//  - eq. 36: with distortion, the correction added to the measured coordinates gives the ideal ones
//    (from cv::projectPoints) to 1e-9 mm; the inversion round-trips over the whole format; the
//    distortion magnitude lies within the bounds Table 2's coefficients imply;
//  - geometry (Fig. 1): points per image, kappa steps of 90 degrees, convergence of 1-5 and 10-6,
//    station distances, the Fig. 5 connection;
//  - noise: sample sigma and mean over seeds, the 1-sigma fraction, identical rows for one seed,
//    the portable Gaussian against values computed independently in Python.
// Figures are printed as "[ stats    ]" lines.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <map>
#include <set>
#include <vector>

#include "calibration_block.hpp"
#include "random.hpp"

namespace {

using resection_test::CalibrationBlock;
using resection_test::makeCalibrationBlock;
namespace detail = resection_test::calibration_detail;

const double kDeg = 180.0 / CV_PI;

//! World point of an id (the test's own lookup).
cv::Vec3d pointOf(const CalibrationBlock& b, int id)
{
    const auto it = std::find(b.pointIds.begin(), b.pointIds.end(), id);
    EXPECT_NE(it, b.pointIds.end()) << "id " << id;
    return b.points[static_cast<std::size_t>(it - b.pointIds.begin())];
}

//! cv::projectPoints of one point in image k with the distortion-free K built here from the fields.
cv::Point2d projectCv(const CalibrationBlock& b, int k, const cv::Vec3d& X)
{
    const double f = b.c / b.pixelSizeMm;
    const cv::Matx33d K(f, 0, b.fiducialCentrePx.x + b.x0 / b.pixelSizeMm, 0, f,
                        b.fiducialCentrePx.y - b.y0 / b.pixelSizeMm, 0, 0, 1);
    cv::Vec3d rvec;
    cv::Rodrigues(b.R[k], rvec);
    const cv::Vec3d tvec = -(b.R[k] * b.centres[k]);
    std::vector<cv::Point3d> object{cv::Point3d(X[0], X[1], X[2])};
    std::vector<cv::Point2d> image;
    cv::projectPoints(object, rvec, tvec, K, cv::noArray(), image);
    return image[0];
}

//! Optical axis (OpenCV +z) of image k in the world frame.
cv::Vec3d axisOf(const CalibrationBlock& b, int k)
{
    return cv::Vec3d(b.R[k](2, 0), b.R[k](2, 1), b.R[k](2, 2));
}

double angleDeg(const cv::Vec3d& a, const cv::Vec3d& b)
{
    return std::atan2(cv::norm(a.cross(b)), a.dot(b)) * kDeg;
}

//! Rx(omega) Ry(phi) Rz(kappa), right-handed elementary rotations, angles in degrees.
cv::Matx33d elementary(double omegaDeg, double phiDeg, double kappaDeg)
{
    const double w = omegaDeg / kDeg, p = phiDeg / kDeg, q = kappaDeg / kDeg;
    const cv::Matx33d X(1, 0, 0, 0, std::cos(w), -std::sin(w), 0, std::sin(w), std::cos(w));
    const cv::Matx33d Y(std::cos(p), 0, std::sin(p), 0, 1, 0, -std::sin(p), 0, std::cos(p));
    const cv::Matx33d Z(std::cos(q), -std::sin(q), 0, std::sin(q), std::cos(q), 0, 0, 0, 1);
    return X * Y * Z;
}

//! Angle of the rotation A B^T, degrees.
double rotationAngleDeg(const cv::Matx33d& A, const cv::Matx33d& B)
{
    const double c = 0.5 * (cv::trace(A * B.t()) - 1.0);
    return std::acos(std::max(-1.0, std::min(1.0, c))) * kDeg;
}

TEST(CalibrationBlock, LayoutOfTheBlock)
{
    const CalibrationBlock b = makeCalibrationBlock(0.0, true, 1);
    ASSERT_EQ(b.images(), 10);
    ASSERT_EQ(b.points.size(), 63u);
    ASSERT_EQ(b.pointIds.size(), 63u);
    EXPECT_EQ(std::set<int>(b.pointIds.begin(), b.pointIds.end()).size(), 63u);
    EXPECT_EQ(b.imageSize, cv::Size(23000, 23000));
    EXPECT_DOUBLE_EQ(b.pixelSizeMm * b.imageSize.width, 2.0 * b.formatHalfMm);
    ASSERT_EQ(b.observations.type(), CV_64F);
    ASSERT_EQ(b.observations.cols, 4);
    std::set<std::pair<int, int>> seen;
    double lastKey = -1.0;
    for (int r = 0; r < b.observations.rows; ++r)
    {
        const double* o = b.observations.ptr<double>(r);
        const int k = static_cast<int>(o[0]), id = static_cast<int>(o[1]);
        ASSERT_TRUE(k >= 0 && k < 10 && o[0] == k) << "row " << r;
        EXPECT_TRUE(seen.insert({k, id}).second) << "duplicate (" << k << ", " << id << ")";
        EXPECT_GT(k * 1000.0 + id, lastKey) << "rows image-major, ids ascending";
        lastKey = k * 1000.0 + id;
        pointOf(b, id);
        EXPECT_TRUE(o[2] >= 0.0 && o[2] <= b.imageSize.width - 1.0) << "row " << r;
        EXPECT_TRUE(o[3] >= 0.0 && o[3] <= b.imageSize.height - 1.0) << "row " << r;
    }
    // The field: 5 m x 4 m x 2 m, the targets spread over all of it.
    cv::Vec3d lo(1e9, 1e9, 1e9), hi(-1e9, -1e9, -1e9);
    for (const cv::Vec3d& p : b.points)
        for (int i = 0; i < 3; ++i)
        {
            lo[i] = std::min(lo[i], p[i]);
            hi[i] = std::max(hi[i], p[i]);
        }
    EXPECT_NEAR(hi[0] - lo[0], 5.0, 0.1);
    EXPECT_NEAR(hi[1] - lo[1], 4.0, 0.1);
    EXPECT_NEAR(hi[2] - lo[2], 2.0, 0.1);
    std::cout << "[ stats    ] field extent " << hi - lo << " m, " << b.observations.rows
              << " observations" << std::endl;
}

TEST(CalibrationBlock, NoiseFreeWithoutDistortionIsProjectPoints)
{
    const CalibrationBlock b = makeCalibrationBlock(0.0, false, 7);
    EXPECT_EQ(b.K1, 0.0);
    EXPECT_EQ(b.P2, 0.0);
    EXPECT_EQ(b.x0, -0.076);  // the principal point and c stay
    const cv::Matx33d K = b.cameraMatrix();
    EXPECT_DOUBLE_EQ(K(0, 0), 24957.5);
    EXPECT_DOUBLE_EQ(K(0, 2), 11499.5 - 7.6);
    EXPECT_DOUBLE_EQ(K(1, 2), 11499.5 + 34.1);
    double worst = 0.0;
    for (int r = 0; r < b.observations.rows; ++r)
    {
        const double* o = b.observations.ptr<double>(r);
        const int k = static_cast<int>(o[0]);
        const cv::Point2d p = projectCv(b, k, pointOf(b, static_cast<int>(o[1])));
        worst = std::max(worst, std::hypot(p.x - o[2], p.y - o[3]));
    }
    std::cout << "[ stats    ] no distortion: max |observation - projectPoints| = " << worst
              << " px" << std::endl;
    EXPECT_LT(worst, 1e-9);
}

TEST(CalibrationBlock, Eq36CorrectionOfTheMeasuredGivesTheIdeal)
{
    const CalibrationBlock b = makeCalibrationBlock(0.0, true, 7);
    const resection_test::BrownInterior io = b.interior();
    // Table 2's coefficients at radius r: radial R(r) = |K1 r^3 + K2 r^5|, tangential at most
    // T(r) = 3 |P| r^2 (the matrix r^2 I + 2 (u, v)(u, v)^T has eigenvalues r^2 and 3 r^2), so the
    // distortion d of each point lies in [R - T, R + T]; over the block, max d within the bounds
    // at the largest radius, RMS d within RMS R +- RMS T (Minkowski).
    const double P = std::hypot(b.P1, b.P2);
    double worst = 0.0, sum2 = 0.0, maxDist = 0.0, maxR = 0.0, sumR2 = 0.0, sumT2 = 0.0;
    for (int r = 0; r < b.observations.rows; ++r)
    {
        const double* o = b.observations.ptr<double>(r);
        const int k = static_cast<int>(o[0]);
        const cv::Point2d p = projectCv(b, k, pointOf(b, static_cast<int>(o[1])));
        // Ideal about the principal point from OpenCV's distortion-free projection.
        const cv::Vec2d ideal = b.pixelToMm(p) - cv::Vec2d(b.x0, b.y0);
        const cv::Vec2d measured = b.pixelToMm(cv::Point2d(o[2], o[3]));
        const cv::Vec2d corrected = resection_test::idealFromMeasured(io, measured);
        worst = std::max(worst, cv::norm(corrected - ideal));
        // Distortion alone (radial + tangential): measured - principal point - ideal, pixels.
        const double d = cv::norm(measured - cv::Vec2d(b.x0, b.y0) - ideal) / b.pixelSizeMm;
        maxDist = std::max(maxDist, d);
        sum2 += d * d;
        const double rad = cv::norm(measured - cv::Vec2d(b.x0, b.y0));
        maxR = std::max(maxR, rad);
        const double R = std::abs(b.K1 * std::pow(rad, 3) + b.K2 * std::pow(rad, 5));
        const double T = 3.0 * P * rad * rad;
        sumR2 += R * R;
        sumT2 += T * T;
    }
    const double n = b.observations.rows;
    const double rms = std::sqrt(sum2 / n);
    std::cout << "[ stats    ] eq. 36: max |corrected - ideal| = " << worst << " mm; distortion "
              << "max " << maxDist << " px, RMS " << rms << " px over " << n
              << " observations, largest radius " << maxR << " mm" << std::endl;
    EXPECT_LT(worst, 1e-9);
    const double radial = std::abs(b.K1 * std::pow(maxR, 3) + b.K2 * std::pow(maxR, 5));
    const double tangential = 3.0 * P * maxR * maxR;
    const double rmsR = std::sqrt(sumR2 / n) / b.pixelSizeMm,
                 rmsT = std::sqrt(sumT2 / n) / b.pixelSizeMm;
    std::cout << "[ stats    ] Table 2 at r = " << maxR << " mm: radial " << radial / b.pixelSizeMm
              << " px, tangential <= " << tangential / b.pixelSizeMm << " px; RMS radial " << rmsR
              << " px, RMS tangential bound " << rmsT << " px; principal point offset "
              << std::hypot(b.x0, b.y0) / b.pixelSizeMm << " px" << std::endl;
    EXPECT_GE(maxDist * b.pixelSizeMm, radial - tangential);
    EXPECT_LE(maxDist * b.pixelSizeMm, radial + tangential);
    EXPECT_GE(rms, rmsR - rmsT);
    EXPECT_LE(rms, rmsR + rmsT);
}

TEST(CalibrationBlock, Eq36InversionRoundTripsOverTheFormat)
{
    const CalibrationBlock b = makeCalibrationBlock(0.0, true, 1);
    const resection_test::BrownInterior io = b.interior();
    double worst = 0.0;
    for (double x = -120.0; x <= 120.0; x += 7.5)
        for (double y = -120.0; y <= 120.0; y += 7.5)
        {
            const cv::Vec2d ideal(x, y);
            const cv::Vec2d m = resection_test::measuredFromIdeal(io, ideal);
            worst = std::max(worst, cv::norm(resection_test::idealFromMeasured(io, m) - ideal));
        }
    EXPECT_LT(worst, 2e-12);
    // eq. 36 as written: at the principal point the correction is (-x0, -y0) exactly.
    const cv::Vec2d d0 = resection_test::correctionEq36(io, cv::Vec2d(io.x0, io.y0));
    EXPECT_EQ(d0, cv::Vec2d(-io.x0, -io.y0));
    // K1 < 0: the measured point lies farther out than the ideal one (the correction pulls in).
    const cv::Vec2d m = resection_test::measuredFromIdeal(io, cv::Vec2d(100.0, 0.0));
    EXPECT_GT(m[0] - io.x0, 100.0);
}

TEST(CalibrationBlock, EveryPhotographSeesMostPoints)
{
    const CalibrationBlock b = makeCalibrationBlock(0.0, true, 1);
    std::vector<int> perImage(10, 0);
    std::map<int, int> perPoint;
    for (int r = 0; r < b.observations.rows; ++r)
    {
        ++perImage[static_cast<int>(b.observations.at<double>(r, 0))];
        ++perPoint[static_cast<int>(b.observations.at<double>(r, 1))];
    }
    std::cout << "[ stats    ] points per image:";
    for (int k = 0; k < 10; ++k)
        std::cout << ' ' << perImage[k];
    int minPerPoint = 10;
    for (const int id : b.pointIds)
        minPerPoint = std::min(minPerPoint, perPoint[id]);
    std::cout << " of 63; every point in >= " << minPerPoint << " images" << std::endl;
    for (int k = 0; k < 10; ++k)
        EXPECT_GE(perImage[k], 54) << "photograph " << k + 1;  // "almost every point"
    EXPECT_GE(minPerPoint, 5);
}

TEST(CalibrationBlock, Figure1Geometry)
{
    const CalibrationBlock b = makeCalibrationBlock(0.0, true, 1);
    const cv::Vec3d centre(0.0, 0.0, 0.0);
    for (int k = 0; k < 10; ++k)
    {
        EXPECT_NEAR(cv::norm(b.centres[k] - centre), 6.0, 1e-12) << "photograph " << k + 1;
        EXPECT_LT(angleDeg(axisOf(b, k), centre - b.centres[k]), 1e-9) << "aims at the centre";
        const cv::Matx33d I = b.R[k] * b.R[k].t();
        EXPECT_LT(cv::norm(I - cv::Matx33d::eye()), 1e-14);
        EXPECT_NEAR(cv::determinant(b.R[k]), 1.0, 1e-14);
        if (k < 5)
        {
            EXPECT_GT(b.centres[k][1], 0.0) << "1-5 from slightly above";
            EXPECT_NEAR(cv::norm(b.centres[k] - b.centres[k + 5]), 2.0, 1e-12) << "2 m apart";
        }
        else
            EXPECT_LT(b.centres[k][1], 0.0) << "6-10 from slightly below";
    }
    // Kappa: the roll of the image x axis (R row 0) about the optical axis, from the horizontal
    // direction Y x (-axis), measured independently of the generator's construction.
    std::vector<double> roll(10);
    for (int k = 0; k < 10; ++k)
    {
        const cv::Vec3d z = axisOf(b, k), xImg(b.R[k](0, 0), b.R[k](0, 1), b.R[k](0, 2));
        const cv::Vec3d h = cv::normalize(cv::Vec3d(0, 1, 0).cross(-z));  // upright x
        const cv::Vec3d up = (-z).cross(h);                               // upright y (up)
        // eq. 13 [kappa]: x_image = h cos(kappa) - up sin(kappa).
        roll[k] = std::atan2(-xImg.dot(up), xImg.dot(h)) * kDeg;
    }
    std::cout << "[ stats    ] kappa (deg):";
    for (int k = 0; k < 10; ++k)
        std::cout << ' ' << std::lround(roll[k]);
    std::cout << std::endl;
    for (int k = 0; k + 1 < 10; ++k)
    {
        const double step = std::remainder(roll[k + 1] - roll[k], 360.0);
        EXPECT_NEAR(std::abs(step), 90.0, 1e-9) << "photographs " << k + 1 << ", " << k + 2;
    }
    const double c15 = angleDeg(axisOf(b, 0), axisOf(b, 4));
    const double c106 = angleDeg(axisOf(b, 9), axisOf(b, 5));
    const double c38 = angleDeg(axisOf(b, 2), axisOf(b, 7));
    const double c13 = angleDeg(axisOf(b, 0), axisOf(b, 2));
    std::cout << "[ stats    ] convergence 1-5 " << c15 << " deg, 10-6 " << c106 << " deg, 3-8 "
              << c38 << " deg (base " << cv::norm(b.centres[2] - b.centres[7]) << " m), 1-3 " << c13
              << " deg" << std::endl;
    EXPECT_NEAR(c15, 90.0, 3.0);
    EXPECT_NEAR(c106, 90.0, 3.0);
    EXPECT_LT(c38, 25.0);  // the frontal reference pair
    EXPECT_NEAR(b.centres[2][0], 0.0, 1e-12);
    EXPECT_NEAR(b.centres[7][0], 0.0, 1e-12);
}

TEST(CalibrationBlock, Figure5ConnectionIsATreeFromTheReferenceModel)
{
    const CalibrationBlock b = makeCalibrationBlock(0.0, true, 1);
    ASSERT_FALSE(b.connection.empty());
    EXPECT_EQ(b.connection[0], cv::Vec2i(2, 7));  // photographs 3 and 8
    std::set<int> joined{b.connection[0][0], b.connection[0][1]};
    for (std::size_t m = 1; m < b.connection.size(); ++m)
    {
        EXPECT_EQ(joined.count(b.connection[m][0]), 1u) << "model " << m;
        EXPECT_TRUE(joined.insert(b.connection[m][1]).second) << "model " << m;
    }
    EXPECT_EQ(joined.size(), 10u);
    // Every model has enough common points for a relative orientation (>= 8 of eq. 3).
    for (const cv::Vec2i& m : b.connection)
    {
        std::set<int> a, c;
        for (int r = 0; r < b.observations.rows; ++r)
        {
            const int k = static_cast<int>(b.observations.at<double>(r, 0));
            const int id = static_cast<int>(b.observations.at<double>(r, 1));
            if (k == m[0])
                a.insert(id);
            if (k == m[1])
                c.insert(id);
        }
        std::vector<int> common;
        std::set_intersection(a.begin(), a.end(), c.begin(), c.end(), std::back_inserter(common));
        EXPECT_GE(common.size(), 50u) << "model " << m;
    }
}

TEST(CalibrationBlock, UnifiedModelFrameOfThePaper)
{
    const CalibrationBlock b = makeCalibrationBlock(0.0, true, 1);
    const resection_test::ModelOrientation o3 = resection_test::unifiedModelOrientation(b, 2);
    EXPECT_LT(cv::norm(o3.centre), 1e-12);
    EXPECT_LT(cv::norm(o3.rotation - cv::Matx33d::eye()), 1e-14);
    EXPECT_NEAR(cv::norm(resection_test::unifiedModelOrientation(b, 7).centre), 1.0, 1e-12);
    for (int k = 0; k < 10; ++k)
    {
        const resection_test::ModelOrientation o = resection_test::unifiedModelOrientation(b, k);
        EXPECT_LT(cv::norm(elementary(o.omegaDeg, o.phiDeg, o.kappaDeg) - o.rotation), 1e-12)
            << "photograph " << k + 1;
        // the model point of the centre of projection: the model -> camera transform maps it to 0
        EXPECT_LT(cv::norm(resection_test::toUnifiedModel(b, b.centres[k]) - o.centre), 1e-12);
    }
    // Table 2 (mpv.) of photographs 1 and 10: Omega, Phi, K (deg), X0, Y0, Z0 (model units).
    const double table2[2][6] = {{-14.952, -0.182, -88.379, 0.959, -0.255, -0.255},
                                 {-47.327, -15.588, -97.966, 1.960, 0.489, -1.121}};
    for (int n = 0; n < 2; ++n)
    {
        const int k = n == 0 ? 0 : 9;
        const resection_test::ModelOrientation o = resection_test::unifiedModelOrientation(b, k);
        const cv::Matx33d paper = elementary(table2[n][0], table2[n][1], table2[n][2]);
        const double dAngle = rotationAngleDeg(paper, o.rotation);
        const double dCentre =
            cv::norm(o.centre - cv::Vec3d(table2[n][3], table2[n][4], table2[n][5]));
        std::cout << "[ stats    ] unified model, photograph " << k + 1 << ": Omega " << o.omegaDeg
                  << ", Phi " << o.phiDeg << ", K " << o.kappaDeg << " deg, (X0, Y0, Z0) "
                  << o.centre << "; Table 2: rotation " << dAngle << " deg, centre " << dCentre
                  << " units away" << std::endl;
        // Photograph 10 is where the paper's geometry and this block's agree (the text's
        // stations); photograph 1 of Table 2 lies about 20 degrees from photograph 3, not 45
        // (doc/calibration_block.md): printed only.
        if (k == 9)
        {
            EXPECT_LT(dAngle, 3.0);
            EXPECT_LT(dCentre, 0.5);
        }
    }
}

TEST(CalibrationBlock, NoiseHasTheRequestedSigma)
{
    const double sigma = 0.7;
    std::vector<double> e;
    for (std::uint64_t seed = 1; seed <= 10; ++seed)
    {
        const CalibrationBlock noisy = makeCalibrationBlock(sigma, true, seed);
        const CalibrationBlock clean = makeCalibrationBlock(0.0, true, seed);
        ASSERT_EQ(noisy.observations.rows, clean.observations.rows);
        for (int r = 0; r < noisy.observations.rows; ++r)
            for (int j = 2; j < 4; ++j)
                e.push_back(noisy.observations.at<double>(r, j) -
                            clean.observations.at<double>(r, j));
        EXPECT_EQ(cv::norm(noisy.observations.colRange(0, 2), clean.observations.colRange(0, 2),
                           cv::NORM_INF),
                  0.0);
    }
    double mean = 0.0, var = 0.0;
    for (const double v : e)
        mean += v;
    mean /= e.size();
    for (const double v : e)
        var += (v - mean) * (v - mean);
    const double sd = std::sqrt(var / (e.size() - 1));
    const double within =
        std::count_if(e.begin(), e.end(), [&](double v) { return std::abs(v) <= sigma; }) /
        static_cast<double>(e.size());
    std::cout << "[ stats    ] noise " << sigma << " px: sample sd " << sd << ", mean " << mean
              << ", within 1 sigma " << within << " over " << e.size() << " coordinates"
              << std::endl;
    EXPECT_NEAR(sd / sigma, 1.0, 0.03);                            // ~4.6 standard errors
    EXPECT_LT(std::abs(mean), 4.0 * sigma / std::sqrt(e.size()));  // 4 standard errors
    EXPECT_NEAR(within, 0.6827, 0.02);                             // ~4.6 standard errors
}

TEST(CalibrationBlock, SameSeedSameObservations)
{
    const CalibrationBlock a = makeCalibrationBlock(0.5, true, 42);
    const CalibrationBlock b = makeCalibrationBlock(0.5, true, 42);
    const CalibrationBlock c = makeCalibrationBlock(0.5, true, 43);
    ASSERT_EQ(a.observations.size(), b.observations.size());
    EXPECT_EQ(0, std::memcmp(a.observations.data, b.observations.data,
                             a.observations.total() * a.observations.elemSize()));
    EXPECT_GT(cv::norm(a.observations, c.observations, cv::NORM_INF), 0.0);
    EXPECT_THROW(makeCalibrationBlock(-1.0, true, 1), std::invalid_argument);
}

TEST(CalibrationBlock, PortableGaussianMatchesTheReference)
{
    // Our SplitMix64 copy is the library's.
    detail::SplitMix64 ours(20240601);
    cv::resection::core::SplitMix64 lib(20240601);
    for (int i = 0; i < 100; ++i)
        EXPECT_EQ(ours.next(), lib.next());
    // First three polar pairs for seeds 0 and 20240601, computed in Python from the definitions
    // (doc/calibration_block.md gives the script): Python floats are IEEE doubles, no contraction.
    const double ref0[3][2] = {{0.9845279121083984, -0.17586928586197706},
                               {-0.7120661562402929, -0.31234458525050773},
                               {-0.6223807147869015, 0.5182112468766095}};
    const double ref1[3][2] = {{-0.22722997595279182, 0.06421314739314093},
                               {-1.009405129274634, -0.9017473085875332},
                               {0.692260934163004, -0.5158554573465108}};
    detail::SplitMix64 g0(0), g1(20240601);
    for (int i = 0; i < 3; ++i)
    {
        double a = 0.0, b = 0.0;
        detail::gaussianPair(g0, a, b);
        EXPECT_EQ(a, ref0[i][0]) << std::setprecision(17) << "seed 0, pair " << i;
        EXPECT_EQ(b, ref0[i][1]) << std::setprecision(17) << "seed 0, pair " << i;
        detail::gaussianPair(g1, a, b);
        EXPECT_EQ(a, ref1[i][0]) << std::setprecision(17) << "seed 20240601, pair " << i;
        EXPECT_EQ(b, ref1[i][1]) << std::setprecision(17) << "seed 20240601, pair " << i;
    }
    // The logarithm against std::log over many decades (accuracy, not identity).
    detail::SplitMix64 u(5);
    double worst = 0.0;
    for (int i = 0; i < 100000; ++i)
    {
        const double s = (u.unit() + 0x1.0p-60) * std::pow(10.0, -300.0 * u.unit());
        const double l = std::log(s);
        if (std::abs(l) > 1e-3)
            worst = std::max(worst, std::abs(detail::portableLog(s) - l) / std::abs(l));
    }
    EXPECT_LT(worst, 1e-15);
}

}  // namespace
