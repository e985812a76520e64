// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// adjustBundle() against cv::calibrateCamera on real images: the 13 chessboard views of Debian's
// opencv-doc package (/usr/share/doc/opencv-doc/examples/data/left01.jpg .. left14.jpg; skipped when
// absent), corners by cv::findChessboardCorners + cv::cornerSubPix, the board (9 x 6 corners, unit
// squares) as fixed control. The self-calibration (c, principal point, K1-K3, P1, P2 and the
// affinity B1: the parameters of OpenCV's default model) agrees with calibrateCamera: fx, fy, cx, cy
// within their combined standard deviations and the same reprojection RMS (in the measured image,
// as calibrateCamera's) to 1 %. Printed besides: how far the two calibrations' ideal points lie
// apart at the corners (their intrinsics differ within the standard deviations, and so do they).
#include <gtest/gtest.h>

#ifdef RESECTION_TEST_HAVE_IMGCODECS

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bundle_model.hpp"
#include "opencv2/resection.hpp"

namespace {

using namespace cv;
using namespace cv::resection;

const char* const kDataDir = "/usr/share/doc/opencv-doc/examples/data/";
const Size kBoard(9, 6);

struct Views
{
    Size imageSize;
    std::vector<std::vector<Point2f>> corners;  // per view, kBoard.area() corners in board order
};

Views detectCorners()
{
    Views v;
    for (int k = 1; k <= 14; ++k)
    {
        const Mat gray = imread(format("%sleft%02d.jpg", kDataDir, k), IMREAD_GRAYSCALE);
        if (gray.empty())
            continue;  // left10.jpg is not in the set
        std::vector<Point2f> c;
        if (!findChessboardCorners(gray, kBoard, c))
            continue;
        cornerSubPix(gray, c, Size(11, 11), Size(-1, -1),
                     TermCriteria(TermCriteria::EPS + TermCriteria::COUNT, 30, 0.01));
        v.imageSize = gray.size();
        v.corners.push_back(c);
    }
    return v;
}

std::vector<Point3f> boardPoints()
{
    std::vector<Point3f> p;
    for (int j = 0; j < kBoard.height; ++j)
        for (int i = 0; i < kBoard.width; ++i)
            p.emplace_back(float(i), float(j), 0.f);
    return p;
}

struct OursResult
{
    std::vector<InteriorOrientation> cal;
    std::vector<BundleImage> images;
    BundleReport report;
    int oriented = 0;
};

//! The block stage and the adjustment, with every board corner as fixed control.
OursResult selfCalibrate(const Views& v)
{
    Mat obs(0, 4, CV_64F), control(0, 4, CV_64F);
    const std::vector<Point3f> board = boardPoints();
    for (size_t k = 0; k < board.size(); ++k)
        control.push_back(Mat(Matx14d(double(k), board[k].x, board[k].y, board[k].z)));
    for (size_t i = 0; i < v.corners.size(); ++i)
        for (size_t k = 0; k < v.corners[i].size(); ++k)
            obs.push_back(Mat(Matx14d(double(i), double(k), v.corners[i][k].x, v.corners[i][k].y)));
    BlockCamera cam;
    cam.imageSize = v.imageSize;
    cam.principalDistance = v.imageSize.width;  // a rough prior: a normal lens
    OursResult r;
    std::vector<BlockImage> approx;
    Mat ids, X, rays;
    BlockReport blockReport;
    r.oriented = orientBlock(obs, {cam}, control, approx, ids, X, rays, blockReport);
    BundleOptions o;
    o.calibrate = INTERIOR_ALL & ~INTERIOR_B2;  // OpenCV's model has no skew by default
    Mat outIds, outX, outSigmas;
    adjustBundle(obs, {interiorFromBlockCamera(cam)}, control, approx, ids, X, r.cal, r.images,
                 outIds, outX, outSigmas, r.report, o);
    return r;
}

/** The reprojection RMS in the measured image, as calibrateCamera measures it (the adjustment's
 *  residuals are eq. 36's, in the corrected image): each board corner projected through the
 *  adjusted orientation, eq. 36 inverted by fixed-point iteration, compared with the measured
 *  corner, pixels, every observation. */
double measuredImageRms(const Views& v, const OursResult& r)
{
    const InteriorOrientation& io = r.cal[0];
    double p[bundle::kInteriorSize];
    bundle::packInterior(io, p);
    const double s = bundle::normalisingRadius(io);
    const std::vector<Point3f> board = boardPoints();
    double sum = 0;
    int n = 0;
    for (size_t i = 0; i < v.corners.size(); ++i)
        for (size_t k = 0; k < board.size(); ++k)
        {
            const BundleImage& im = r.images[i];
            const Vec3d Xc = im.R * (Vec3d(board[k].x, board[k].y, board[k].z) - im.centre);
            const Vec2d ideal(io.c * Xc[0] / Xc[2], -io.c * Xc[1] / Xc[2]);  // from the pp
            Vec2d m = ideal + Vec2d(io.x0, io.y0);
            for (int it = 0; it < 50; ++it)
            {
                double xc, yc;
                bundle::correctImagePoint(p, s, m[0], m[1], xc, yc);
                m += ideal - Vec2d(xc, yc);
            }
            const Point2d pixel = bundle::pixelOf(io, m);
            sum += std::pow(norm(pixel - Point2d(v.corners[i][k])), 2);
            ++n;
        }
    return std::sqrt(sum / n);
}

/** The RMS distance between the ideal points of two OpenCV models at the measured corners (where
 *  the calibrations have data; outside it the two models extrapolate differently). */
double modelDifference(const Views& v, const Matx33d& K1, const Mat& d1, const Matx33d& K2,
                       const Mat& d2)
{
    std::vector<Point2d> grid, n1, n2;
    for (const std::vector<Point2f>& c : v.corners)
        grid.insert(grid.end(), c.begin(), c.end());
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-14);
    undistortPoints(grid, n1, K1, d1, noArray(), K1, crit);  // ideal pixels, one camera matrix
    undistortPoints(grid, n2, K2, d2, noArray(), K1, crit);
    double sum = 0;
    for (size_t k = 0; k < grid.size(); ++k)
        sum += std::pow(norm(n1[k] - n2[k]), 2);
    return std::sqrt(sum / grid.size());
}

TEST(BundleChessboard, AgreesWithCalibrateCamera)
{
    const Views v = detectCorners();
    if (v.corners.empty())
        GTEST_SKIP() << "opencv-doc's chessboard images are absent: " << kDataDir;
    ASSERT_EQ(v.corners.size(), 13u);
    // OpenCV
    const std::vector<std::vector<Point3f>> objects(v.corners.size(), boardPoints());
    Mat K, d, stdIntrinsics, stdExtrinsics, perView;
    std::vector<Mat> rvecs, tvecs;
    const double cvRms = calibrateCamera(objects, v.corners, v.imageSize, K, d, rvecs, tvecs,
                                         stdIntrinsics, stdExtrinsics, perView);
    // ours, from nothing but the image points and the board
    const OursResult r = selfCalibrate(v);
    ASSERT_EQ(r.oriented, 13);
    ASSERT_TRUE(r.report.converged) << r.report.message;
    ASSERT_TRUE(r.report.precisionsComputed) << r.report.message;
    Mat Kr, dr;
    const double fitRms = interiorToOpenCV(r.cal[0], Kr, dr);
    const InteriorOrientation& io = r.cal[0];
    const InteriorOrientation& sd = r.report.cameraSigmas[0];
    // pixel units: fx = c / (1 + B1), fy = c, cx = W / 2 + x0, cy = H / 2 - y0
    const double ours[4] = {Kr.at<double>(0, 0), Kr.at<double>(1, 1), Kr.at<double>(0, 2),
                            Kr.at<double>(1, 2)};
    const double oursSd[4] = {std::hypot(sd.c, io.c * sd.B1), sd.c, sd.x0, sd.y0};
    const double theirs[4] = {K.at<double>(0, 0), K.at<double>(1, 1), K.at<double>(0, 2),
                              K.at<double>(1, 2)};
    const char* names[4] = {"fx", "fy", "cx", "cy"};
    for (int k = 0; k < 4; ++k)
    {
        const double combined = std::hypot(oursSd[k], stdIntrinsics.at<double>(k));
        std::printf(
            "[ stats    ] chessboard %s: ours %.3f +- %.3f, calibrateCamera %.3f +- %.3f px "
            "(%.2f combined sigma)\n",
            names[k], ours[k], oursSd[k], theirs[k], stdIntrinsics.at<double>(k),
            (ours[k] - theirs[k]) / combined);
        EXPECT_LT(std::abs(ours[k] - theirs[k]), combined) << names[k];
    }
    const double modelDiff = modelDifference(v, Matx33d(K), d, Matx33d(Kr), dr);
    const double rms = measuredImageRms(v, r);
    std::printf(
        "[ stats    ] chessboard: reprojection RMS ours %.4f px, calibrateCamera %.4f px "
        "(%+.2f %%); eq. 36 residual RMS %.4f px (%zu outliers excluded), sigma0 %.4f px, "
        "%d iterations; the distortion models differ by %.3f px RMS at the corners "
        "(OpenCV fit of eq. 36: %.3f px)\n",
        rms, cvRms, 100 * (rms / cvRms - 1), r.report.rmsError, r.report.outliers.size(),
        r.report.sigma0, r.report.iterations, modelDiff, fitRms);
    EXPECT_NEAR(rms, cvRms, 0.01 * cvRms);
}

}  // namespace

#endif  // RESECTION_TEST_HAVE_IMGCODECS
