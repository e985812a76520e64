// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Block orientation (block.hpp): the real DBAT calibration block, with and without its control
// points, and the synthetic calibration block of Hattori & Seki 5.(2).
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/resection.hpp>

#include "calibration_block.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace cv;
using namespace cv::resection;

// The real block of ../shared/data/dbat_camcal (README there): read in place, never copied.
struct RealBlock
{
    Mat observations, control;
    BlockCamera camera;
    int images = 0;
};

std::string realBlockPath()
{
    return std::string(RESECTION_TEST_DATA_DIR) +
           "/../../../shared/data/dbat_camcal/camcal_observations.yml";
}

bool loadRealBlock(RealBlock& b)
{
    const std::string path = realBlockPath();
    if (!std::ifstream(path).good())
        return false;
    FileStorage fs(path, FileStorage::READ);
    const FileNode cam = fs["camera"];
    std::vector<int> size;
    std::vector<double> pixel;
    cam["image_size"] >> size;
    cam["pixel_size_mm"] >> pixel;
    b.camera.imageSize = Size(size.at(0), size.at(1));
    b.camera.pixelSize = Vec2d(pixel.at(0), pixel.at(1));
    b.camera.principalDistance = (double)cam["nominal_focal_length_mm"];
    fs["observations"] >> b.observations;
    fs["control_points"] >> b.control;
    b.images = (int)fs["images"].size();
    return true;
}

double rotationAngleDeg(const Matx33d& A, const Matx33d& B)
{
    // atan2(sin, cos) of the rotation A B^T: exact near 0, where acos(trace) is not.
    const Matx33d D = A * B.t();
    const Vec3d w(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1));
    return std::atan2(0.5 * norm(w), 0.5 * (D(0, 0) + D(1, 1) + D(2, 2) - 1.0)) * 180.0 / CV_PI;
}

// The orientation of the synthetic block, its errors against the truth after the 3D similarity of
// the points onto the truth (datum-free) and in the model frame of the reference model 3-8.
struct SyntheticRun
{
    std::vector<BlockImage> images;
    BlockReport report;
    int oriented = 0;
    double pointRmsAligned = 0, pointRmsModel = 0;  // world metres / model units
    double maxAngleAligned = 0, maxCentreAligned = 0;
    std::vector<double> angleDeg, centreErr;
};

SyntheticRun runSynthetic(const resection_test::CalibrationBlock& b, const BlockCamera& cam,
                          BlockOptions options)
{
    SyntheticRun r;
    Mat ids, points, rays;
    options.referencePair = Vec2i(2, 7);  // photographs 3 and 8 (Fig. 5)
    r.oriented = orientBlock(b.observations, {cam}, noArray(), r.images, ids, points, rays,
                             r.report, options);
    std::vector<Vec3d> est, truth, truthModel;
    for (int k = 0; k < ids.rows; ++k)
    {
        const int id = ids.at<int>(k);
        const int p = id - b.pointIds.front();
        est.emplace_back(points.at<double>(k, 0), points.at<double>(k, 1), points.at<double>(k, 2));
        truth.push_back(b.points[p]);
        truthModel.push_back(resection_test::toUnifiedModel(b, b.points[p]));
    }
    Matx33d R;
    Vec3d t;
    double s = 0;
    EXPECT_TRUE(estimateSimilarity3D(Mat(est).reshape(1), Mat(truth).reshape(1), R, t, s));
    double sa = 0, sm = 0;
    for (size_t k = 0; k < est.size(); ++k)
    {
        sa += std::pow(norm(s * (R * est[k]) + t - truth[k]), 2);
        sm += std::pow(norm(est[k] - truthModel[k]), 2);
    }
    r.pointRmsAligned = std::sqrt(sa / est.size());
    r.pointRmsModel = std::sqrt(sm / est.size());
    for (int k = 0; k < b.images(); ++k)
    {
        if (!r.images[k].oriented)
            continue;
        // estimated world -> camera: R_k' = R_est R^T; centre s R C + t
        const double a = rotationAngleDeg(r.images[k].R * R.t(), b.R[k]);
        const double c = norm(s * (R * r.images[k].centre) + t - b.centres[k]);
        r.angleDeg.push_back(a);
        r.centreErr.push_back(c);
        r.maxAngleAligned = std::max(r.maxAngleAligned, a);
        r.maxCentreAligned = std::max(r.maxCentreAligned, c);
    }
    return r;
}

BlockCamera syntheticCamera(const resection_test::CalibrationBlock& b, bool exact)
{
    BlockCamera cam;
    cam.imageSize = b.imageSize;
    cam.pixelSize = Vec2d(b.pixelSizeMm, b.pixelSizeMm);
    cam.principalDistance = exact ? b.c : b.nominalPrincipalDistanceMm;
    if (exact)
        cam.principalPoint = Point2d(b.cameraMatrix()(0, 2), b.cameraMatrix()(1, 2));
    return cam;
}

constexpr double kFieldSize = 5.0;  // metres, the long side of the target field

TEST(BlockSynthetic, NoiseFreeWithoutDistortionIsExact)
{
    const auto b = resection_test::makeCalibrationBlock(0.0, false, 1);
    for (int routes : {0, (int)BLOCK_ROUTE_MODEL_CONNECTION})
    {
        BlockOptions o;
        o.routes = routes;
        const SyntheticRun r = runSynthetic(b, syntheticCamera(b, true), o);
        std::printf(
            "noise-free, routes %d: points %.2e m, centres %.2e m, angles %.2e deg, "
            "model-frame points %.2e\n",
            routes, r.pointRmsAligned, r.maxCentreAligned, r.maxAngleAligned, r.pointRmsModel);
        EXPECT_EQ(r.oriented, b.images());
        EXPECT_LE(r.pointRmsAligned, 1e-9 * kFieldSize);
        EXPECT_LE(r.maxCentreAligned, 1e-9 * kFieldSize);
        EXPECT_LE(r.maxAngleAligned * CV_PI / 180, 1e-9);
        EXPECT_LE(r.pointRmsModel, 1e-9 * kFieldSize / 2);  // model: base 3-8 (2 m) = 1
    }
}

// The paper's case (5.(2), Table 2): 0.5 px noise, the Table 2 distortion left uncorrected, only
// the nominal principal distance 249.5 mm known, principal point at the image centre.
TEST(BlockSynthetic, PaperCaseUncorrectedDistortion)
{
    const auto b = resection_test::makeCalibrationBlock(0.5, true, 7);
    for (int routes : {0, (int)BLOCK_ROUTE_MODEL_CONNECTION})
    {
        BlockOptions o;
        o.routes = routes;
        const SyntheticRun r = runSynthetic(b, syntheticCamera(b, false), o);
        std::printf(
            "0.5 px + Table 2 distortion, routes %d: %d/%d photographs, points RMS %.1f "
            "mm (%.2f %% of the field), model frame %.1f mm, image RMS %.2f px, %.2f s\n",
            routes, r.oriented, b.images(), 1e3 * r.pointRmsAligned,
            100 * r.pointRmsAligned / kFieldSize, 1e3 * r.pointRmsModel * 2.0, r.report.imageRms,
            r.report.seconds);
        for (int k = 0; k < b.images(); ++k)
        {
            const auto truth = resection_test::unifiedModelOrientation(b, k);
            std::printf(
                "  photo %2d: route %d, rotation error %.3f deg, centre error %.1f mm, "
                "centre model (%.3f %.3f %.3f) truth (%.3f %.3f %.3f)\n",
                k + 1, r.images[k].route, r.angleDeg[k], 1e3 * r.centreErr[k],
                r.images[k].centre[0], r.images[k].centre[1], r.images[k].centre[2],
                truth.centre[0], truth.centre[1], truth.centre[2]);
        }
        EXPECT_EQ(r.oriented, b.images());
        EXPECT_LE(r.pointRmsAligned, 0.01 * kFieldSize);
        EXPECT_LE(r.maxAngleAligned, 0.5);
    }
}

TEST(BlockReal, DbatCalibrationSheetWithControl)
{
    RealBlock b;
    if (!loadRealBlock(b))
        GTEST_SKIP() << "the real block is absent: " << realBlockPath();
    std::vector<BlockImage> images;
    Mat ids, points, rays;
    BlockReport report;
    BlockOptions options;
    const int oriented = orientBlock(b.observations, {b.camera}, b.control, images, ids, points,
                                     rays, report, options);
    std::printf(
        "DBAT with control: %d/%d photographs, %d points, image RMS %.2f px (threshold "
        "%.1f px), control RMS %.4f m over %d points, %.2f s\n",
        oriented, b.images, ids.rows, report.imageRms, report.inlierThreshold, report.controlRms,
        report.controlPoints, report.seconds);
    for (int i = 0; i < (int)images.size(); ++i)
        std::printf("  photo %2d: route %d partner %2d rms %6.2f px inliers %3d/%3d %s\n", i,
                    images[i].route, images[i].partner, images[i].rmsError, images[i].inliers,
                    images[i].observations, images[i].reason.c_str());
    EXPECT_EQ(oriented, b.images);
    EXPECT_EQ(report.datum, BLOCK_DATUM_CONTROL);
    EXPECT_EQ(report.controlPoints, 4);
    // The paper's route alone: every photograph by model connection (the planar sheet included).
    options.routes = BLOCK_ROUTE_MODEL_CONNECTION;
    EXPECT_EQ(orientBlock(b.observations, {b.camera}, b.control, images, ids, points, rays, report,
                          options),
              b.images);
    for (const BlockImage& im : images)
        EXPECT_TRUE(im.route == BLOCK_ROUTE_MODEL_CONNECTION || im.route == BLOCK_ROUTE_REFERENCE);
    std::printf("DBAT with control, model connection only: image RMS %.2f px, control RMS %.4f m\n",
                report.imageRms, report.controlRms);
}

// The paper's case on the real block: no control at all, a planar target (rank-deficient
// eight-point system). Every photograph oriented in the model frame; after a 3D similarity onto
// the run with control, the projection centres agree to the approximations' own quality (the
// image RMS, 2-3 px, is about 1e-3 of the object distance at this scale: pixel / focal length).
TEST(BlockReal, DbatCalibrationSheetWithoutControl)
{
    RealBlock b;
    if (!loadRealBlock(b))
        GTEST_SKIP() << "the real block is absent: " << realBlockPath();
    std::vector<BlockImage> withControl, model;
    Mat ids, points, rays;
    BlockReport report, reportModel;
    ASSERT_EQ(
        orientBlock(b.observations, {b.camera}, b.control, withControl, ids, points, rays, report),
        b.images);
    const int oriented =
        orientBlock(b.observations, {b.camera}, noArray(), model, ids, points, rays, reportModel);
    EXPECT_EQ(oriented, b.images);
    EXPECT_EQ(reportModel.datum, BLOCK_DATUM_MODEL);
    // The model frame of 4.(1): the reference model's left photograph at the origin, its
    // photogrammetric axes (R = F), the reference base 1.
    const BlockImage& left = model[reportModel.referencePair[0]];
    const BlockImage& right = model[reportModel.referencePair[1]];
    EXPECT_LE(norm(left.centre), 1e-12);
    EXPECT_LE(norm(left.R - Matx33d::diag(Vec3d(1, -1, -1))), 1e-12);
    EXPECT_NEAR(norm(right.centre), 1.0, 1e-12);
    std::vector<Vec3d> a, c;
    double distance = 0;
    for (int i = 0; i < b.images; ++i)
    {
        a.push_back(model[i].centre);
        c.push_back(withControl[i].centre);
        distance += norm(withControl[i].centre) / b.images;  // the sheet is about the origin
    }
    Matx33d R;
    Vec3d t;
    double s = 0;
    ASSERT_TRUE(estimateSimilarity3D(Mat(a).reshape(1), Mat(c).reshape(1), R, t, s));
    double sum = 0;
    for (int i = 0; i < b.images; ++i)
        sum += std::pow(norm(s * (R * a[i]) + t - c[i]), 2);
    const double rms = std::sqrt(sum / b.images);
    std::printf(
        "DBAT without control: %d/%d photographs in the model frame, image RMS %.2f px, "
        "%.2f s; centres after a similarity onto the control run: RMS %.2e m (object "
        "distance %.2f m)\n",
        oriented, b.images, reportModel.imageRms, reportModel.seconds, rms, distance);
    EXPECT_LE(rms, 1e-3 * distance);
}

// Bad input: a cv::Exception naming the argument and the offending value, or a photograph
// reported unoriented with its reason; nothing silently dropped.
std::string errorOf(const Mat& obs, const std::vector<BlockCamera>& cams, const Mat& control,
                    const BlockOptions& o = BlockOptions())
{
    std::vector<BlockImage> images;
    Mat ids, points, rays;
    BlockReport report;
    try
    {
        orientBlock(obs, cams, control, images, ids, points, rays, report, o);
    }
    catch (const cv::Exception& e)
    {
        return e.err;
    }
    return "";
}

TEST(BlockBadInput, NamedByArgumentAndValue)
{
    const auto b = resection_test::makeCalibrationBlock(0.0, false, 1);
    const std::vector<BlockCamera> cam{syntheticCamera(b, true)};
    Mat obs = b.observations.clone();
    EXPECT_NE(errorOf(obs.colRange(0, 3), cam, Mat()).find("observations is 601 x 3"),
              std::string::npos);
    Mat nan = obs.clone();
    nan.at<double>(5, 2) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_NE(errorOf(nan, cam, Mat()).find("row 5: x = nan"), std::string::npos);
    Mat dup = obs.clone();
    obs.row(0).copyTo(dup.row(1));
    EXPECT_NE(errorOf(dup, cam, Mat()).find("rows 0 and 1 both measure point 101 in image 0"),
              std::string::npos)
        << errorOf(dup, cam, Mat());
    Mat frac = obs.clone();
    frac.at<double>(3, 1) = 101.5;
    EXPECT_NE(errorOf(frac, cam, Mat()).find("row 3: point id = 101.5"), std::string::npos);
    std::vector<BlockCamera> bad = cam;
    bad[0].principalDistance = -1;
    EXPECT_NE(errorOf(obs, bad, Mat()).find("cameras[0].principalDistance = -1"),
              std::string::npos);
    // Two cameras: two photographs, and the rows of the others are out of range.
    EXPECT_NE(
        errorOf(obs, {cam[0], cam[0]}, Mat()).find("image index = 2 is not an integer in [0, 1]"),
        std::string::npos);
    EXPECT_NE(errorOf(obs, {}, Mat()).find("cameras has 0 entries"), std::string::npos);
    BlockOptions o;
    o.referencePair = Vec2i(3, 3);
    EXPECT_NE(errorOf(obs, cam, Mat(), o).find("referencePair = (3, 3)"), std::string::npos);
    o = BlockOptions();
    o.order = {1, 12};
    EXPECT_NE(errorOf(obs, cam, Mat(), o).find("order[1] = 12"), std::string::npos);
    EXPECT_NE(errorOf(obs, cam, Mat::zeros(4, 3, CV_64F)).find("controlPoints is 4 x 3"),
              std::string::npos);
}

TEST(BlockBadInput, DisconnectedPhotographIsReportedWithItsReason)
{
    // Photograph 10 keeps only 3 of its points: no resection (>= 6), no independent model (>= 8).
    const auto b = resection_test::makeCalibrationBlock(0.0, false, 1);
    std::vector<Mat> rows;
    int kept = 0;
    for (int r = 0; r < b.observations.rows; ++r)
        if (b.observations.at<double>(r, 0) != 9 || kept++ < 3)
            rows.push_back(b.observations.row(r));
    Mat obs;
    vconcat(rows, obs);
    std::vector<BlockImage> images;
    Mat ids, points, rays;
    BlockReport report;
    BlockOptions o;
    o.referencePair = Vec2i(2, 7);
    EXPECT_EQ(orientBlock(obs, {syntheticCamera(b, true)}, noArray(), images, ids, points, rays,
                          report, o),
              9);
    ASSERT_EQ(report.unoriented, std::vector<int>{9});
    EXPECT_FALSE(images[9].oriented);
    EXPECT_NE(images[9].reason.find("sees 3 points of the model, the resection needs 6"),
              std::string::npos)
        << images[9].reason;
    EXPECT_NE(images[9].reason.find("an independent model needs 8"), std::string::npos)
        << images[9].reason;
    // Two disjoint halves: no pair of the other half reaches the block.
    Mat half;
    std::vector<Mat> h;
    for (int r = 0; r < b.observations.rows; ++r)
    {
        Mat row = b.observations.row(r).clone();
        if (row.at<double>(0) >= 5)
            row.at<double>(1) += 1000;  // the lower photographs see other point ids
        h.push_back(row);
    }
    vconcat(h, half);
    o.referencePair = Vec2i(0, 2);
    EXPECT_EQ(orientBlock(half, {syntheticCamera(b, true)}, noArray(), images, ids, points, rays,
                          report, o),
              5);
    EXPECT_EQ(report.unoriented, (std::vector<int>{5, 6, 7, 8, 9}));
    for (int i = 5; i < 10; ++i)
        EXPECT_FALSE(images[i].reason.empty());
}

// Weak links (5.(2): models converging near 90 degrees are unstable) are not used: with model
// connection only, every connected photograph's partner is within the limit (by the truth), and a
// photograph with no such partner says so. At 21 degrees the vertical pairs (19.2 deg) pass and
// the 22.5-degree steps do not, so photographs are refused; at 30 degrees those steps connect.
TEST(BlockSynthetic, WeakLinksAreAvoided)
{
    const auto b = resection_test::makeCalibrationBlock(0.5, true, 3);
    struct Outcome
    {
        int oriented = 0, connected = 0, weak = 0;
    };
    const auto run = [&](double limit) {
        BlockOptions o;
        o.routes = BLOCK_ROUTE_MODEL_CONNECTION;
        o.maxConvergenceDeg = limit;
        const SyntheticRun r = runSynthetic(b, syntheticCamera(b, false), o);
        Outcome out;
        out.oriented = r.oriented;
        for (int k = 0; k < b.images(); ++k)
        {
            const BlockImage& im = r.images[k];
            if (im.oriented && im.route == BLOCK_ROUTE_MODEL_CONNECTION)
            {
                const Matx33d rel = b.R[k] * b.R[im.partner].t();
                EXPECT_LE(std::acos(rel(2, 2)) * 180 / CV_PI, limit + 1.0)
                    << "photo " << k + 1 << ", limit " << limit;
                ++out.connected;
            }
            if (!im.oriented)
            {
                EXPECT_NE(im.reason.find("weak link"), std::string::npos) << im.reason;
                ++out.weak;
            }
        }
        std::printf(
            "weak links at %g deg: %d of %d photographs oriented (%d by model connection), "
            "%d refused as weak links\n",
            limit, r.oriented, b.images(), out.connected, out.weak);
        return out;
    };
    const Outcome strict = run(21.0), loose = run(30.0);
    EXPECT_GE(strict.oriented, 2);  // the reference pair
    EXPECT_GT(strict.weak, 0);
    EXPECT_GT(loose.oriented, strict.oriented);
    EXPECT_GT(loose.connected, 0);
}

}  // namespace
