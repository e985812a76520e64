// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Block files (opencv2/resection/block_io.hpp, doc/block_io.md): the block file and the result file
// round trip through YAML and JSON; bad files are rejected naming the file, the key and the value;
// the COLMAP text model parses back (a small parser here) with consistent ids, quaternions that give
// the input R back, centres -R^T t, and ERROR equal to the RMS of cv::projectPoints over each track;
// the command-line program end to end on a synthetic block (truth known) and on the real DBAT
// calibration block (../shared/data/dbat_camcal, skipped when absent).
//
// The synthetic block: cameras on an arc about 10 units from a 3D point cloud of radius 3, looking at
// its centre with random roll; observations are exact projections (pixel origin at the top-left
// image corner, principal point at the image centre, as block.hpp states).
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "opencv2/resection/angles.hpp"
#include "opencv2/resection/block.hpp"
#include "opencv2/resection/block_io.hpp"
#include "test_files.hpp"

namespace {

namespace rs = cv::resection;
namespace fs = std::filesystem;

// ---- fixtures -----------------------------------------------------------------------------------

using resection_test::slurp;
using resection_test::spit;
using resection_test::TempDir;

int countOf(const std::string& text, const std::string& needle)
{
    int n = 0;
    for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1))
        ++n;
    return n;
}

struct Block
{
    std::vector<rs::BlockCamera> cameras;
    std::vector<cv::String> names;
    std::vector<rs::BlockImage> images;  // the truth, as orientBlock would report it
    std::vector<int> ids;
    cv::Mat points;        // N x 3
    cv::Mat observations;  // rows (image, id, x, y)
    cv::Mat control;       // rows (id, X, Y, Z)
};

cv::Matx33d lookAt(const cv::Vec3d& C, const cv::Vec3d& target, double roll)
{
    const cv::Vec3d z = cv::normalize(target - C);
    const cv::Vec3d x = cv::normalize(z.cross(cv::Vec3d(0, 0, 1)));
    const cv::Vec3d y = z.cross(x);
    const cv::Matx33d R0(x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2]);
    const cv::Matx33d Rz(std::cos(roll), -std::sin(roll), 0, std::sin(roll), std::cos(roll), 0, 0,
                         0, 1);
    return Rz * R0;
}

cv::Matx33d cameraMatrix(const rs::BlockCamera& cam)
{
    const double fx =
        cam.pixelSize[0] > 0 ? cam.principalDistance / cam.pixelSize[0] : cam.principalDistance;
    const double fy =
        cam.pixelSize[1] > 0 ? cam.principalDistance / cam.pixelSize[1] : cam.principalDistance;
    const bool centre = cam.principalPoint == cv::Point2d(-1, -1);
    const double cx = centre ? 0.5 * cam.imageSize.width : cam.principalPoint.x;
    const double cy = centre ? 0.5 * cam.imageSize.height : cam.principalPoint.y;
    return cv::Matx33d(fx, 0, cx, 0, fy, cy, 0, 0, 1);
}

// cv::projectPoints of world points through image i of the block.
std::vector<cv::Point2d> project(const Block& b, int i, const std::vector<cv::Point3d>& X)
{
    const rs::BlockImage& im = b.images[i];
    cv::Mat rvec;
    cv::Rodrigues(cv::Mat(im.R), rvec);
    const cv::Vec3d t = -(im.R * im.centre);
    std::vector<cv::Point2d> x;
    cv::projectPoints(X, rvec, cv::Mat(t),
                      cv::Mat(cameraMatrix(b.cameras[b.cameras.size() == 1 ? 0 : i])),
                      cv::noArray(), x);
    return x;
}

Block makeBlock(int imageCount, int pointCount, uint64_t seed, bool twoCameras)
{
    cv::RNG rng(seed);
    Block b;
    rs::BlockCamera cam;
    cam.imageSize = cv::Size(1000, 800);
    cam.pixelSize = cv::Vec2d(0.005, 0.0051);  // PINHOLE: fx != fy
    cam.principalDistance = 4.5;
    cam.principalPoint = cv::Point2d(512.25, 391.625);  // known, off the centre (500, 400)
    b.cameras.push_back(cam);
    if (twoCameras)
    {
        rs::BlockCamera other;
        other.imageSize = cv::Size(1200, 900);
        other.pixelSize = cv::Vec2d(0, 0);
        other.principalDistance = 1100.0;  // pixels: SIMPLE_PINHOLE; principal point: centre
        b.cameras.assign(imageCount, cam);
        for (int i = 1; i < imageCount; i += 2)
            b.cameras[i] = other;
    }
    b.points.create(pointCount, 3, CV_64F);
    for (int k = 0; k < pointCount; ++k)
    {
        b.ids.push_back(10 + 3 * k);
        for (int j = 0; j < 3; ++j)
            b.points.at<double>(k, j) = rng.uniform(-3.0, 3.0);
    }
    const cv::Mat packed = b.points.reshape(3);
    const std::vector<cv::Point3d> X(packed.begin<cv::Point3d>(), packed.end<cv::Point3d>());
    std::vector<double> rows;
    for (int i = 0; i < imageCount; ++i)
    {
        const double a = 2.0 * CV_PI * i / imageCount;
        rs::BlockImage im;
        im.oriented = true;
        im.centre = cv::Vec3d(10 * std::cos(a), 10 * std::sin(a), rng.uniform(2.0, 5.0));
        im.R = lookAt(im.centre, cv::Vec3d(rng.uniform(-0.5, 0.5), 0, 0), rng.uniform(-3.0, 3.0));
        im.route = i < 2 ? rs::BLOCK_ROUTE_REFERENCE : rs::BLOCK_ROUTE_RESECTION;
        im.partner = i == 0 ? 1 : (i == 1 ? 0 : -1);
        im.angleOrder = i % 3;
        im.angles =
            cv::Vec3d(rng.uniform(-3.0, 3.0), rng.uniform(-1.5, 1.5), rng.uniform(-3.0, 3.0));
        im.rmsError = rng.uniform(0.0, 2.0);
        im.observations = pointCount;
        im.inliers = pointCount - i % 2;
        b.images.push_back(im);
        b.names.push_back(cv::format("IMG_%04d.JPG", i));
        const std::vector<cv::Point2d> x = project(b, i, X);
        for (int k = 0; k < pointCount; ++k)
            rows.insert(rows.end(), {double(i), double(b.ids[k]), x[k].x, x[k].y});
    }
    b.observations = cv::Mat(rows, true).reshape(1, static_cast<int>(rows.size() / 4));
    b.control.create(5, 4, CV_64F);  // five distinct points spread over the ids (pointCount >= 5)
    for (int k = 0; k < 5; ++k)
    {
        const int p = k * pointCount / 5;
        b.control.at<double>(k, 0) = b.ids[p];
        for (int j = 0; j < 3; ++j)
            b.control.at<double>(k, j + 1) = b.points.at<double>(p, j);
    }
    return b;
}

rs::BlockOptions unusualOptions()
{
    rs::BlockOptions o;
    o.referencePair = cv::Vec2i(2, 0);
    o.order = {1, 3};
    o.routes = rs::BLOCK_ROUTE_RESECTION;
    o.minCommonPoints = 11;
    o.minModelPoints = 7;
    o.ransacIterations = 321;
    o.maxConvergenceDeg = 61.25;
    o.minIntersectionAngleDeg = 2.5;
    o.inlierThreshold = 3.125;
    o.seed = 1234567890123ll;  // beyond 32 bits: written as a string
    o.refinementRounds = 5;
    o.angleOrder = rs::ANGLE_ORDER_KAPPA_OMEGA_PHI;
    o.verbose = true;
    return o;
}

void expectSameOptions(const rs::BlockOptions& a, const rs::BlockOptions& b)
{
    EXPECT_EQ(a.referencePair, b.referencePair);
    EXPECT_EQ(a.order, b.order);
    EXPECT_EQ(a.routes, b.routes);
    EXPECT_EQ(a.minCommonPoints, b.minCommonPoints);
    EXPECT_EQ(a.minModelPoints, b.minModelPoints);
    EXPECT_EQ(a.ransacIterations, b.ransacIterations);
    EXPECT_EQ(a.maxConvergenceDeg, b.maxConvergenceDeg);
    EXPECT_EQ(a.minIntersectionAngleDeg, b.minIntersectionAngleDeg);
    EXPECT_EQ(a.inlierThreshold, b.inlierThreshold);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.refinementRounds, b.refinementRounds);
    EXPECT_EQ(a.angleOrder, b.angleOrder);
    EXPECT_EQ(a.verbose, b.verbose);
}

bool sameMat(const cv::Mat& a, const cv::Mat& b)
{
    return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

// ---- the block file ----------------------------------------------------------------------------

TEST(BlockIo, BlockFileRoundTripsThroughYamlAndJson)
{
    TempDir dir;
    for (const bool twoCameras : {false, true})
        for (const char* ext : {".yml", ".json"})
        {
            SCOPED_TRACE(std::string(ext) + (twoCameras ? " two cameras" : " one camera"));
            const Block b = makeBlock(4, 12, 7, twoCameras);
            const rs::BlockOptions o = unusualOptions();
            const std::string path = dir.file(std::string("block") + ext);
            rs::writeBlock(path, b.observations, b.cameras, b.control, b.names, o);
            cv::Mat obs, control;
            std::vector<rs::BlockCamera> cams;
            std::vector<cv::String> names;
            rs::BlockOptions read;
            rs::readBlock(path, obs, cams, control, names, read);
            EXPECT_TRUE(sameMat(obs, b.observations));
            EXPECT_TRUE(sameMat(control, b.control));
            EXPECT_EQ(names, b.names);
            ASSERT_EQ(cams.size(), b.cameras.size());
            for (size_t i = 0; i < cams.size(); ++i)
            {
                EXPECT_EQ(cams[i].imageSize, b.cameras[i].imageSize);
                EXPECT_EQ(cams[i].pixelSize, b.cameras[i].pixelSize);
                EXPECT_EQ(cams[i].principalDistance, b.cameras[i].principalDistance);
                EXPECT_EQ(cams[i].principalPoint, b.cameras[i].principalPoint);
            }
            expectSameOptions(read, o);
        }
}

TEST(BlockIo, PrincipalPointIsWrittenWhenKnownAndTellsCamerasApart)
{
    TempDir dir;
    Block b = makeBlock(3, 6, 11, false);
    rs::BlockCamera centre = b.cameras[0];
    centre.principalPoint = cv::Point2d(-1, -1);
    // Two cameras that differ only by the principal point are two cameras of the file.
    const std::vector<rs::BlockCamera> cameras = {b.cameras[0], centre, b.cameras[0]};
    for (const char* ext : {".yml", ".json"})
    {
        SCOPED_TRACE(ext);
        const std::string path = dir.file(std::string("pp") + ext);
        rs::writeBlock(path, b.observations, cameras, cv::noArray(), b.names);
        const std::string text = slurp(path);
        EXPECT_EQ(countOf(text, "principal_point_px"), 1) << text;  // not for the centre
        cv::Mat obs, control;
        std::vector<rs::BlockCamera> cams;
        std::vector<cv::String> names;
        rs::BlockOptions o;
        rs::readBlock(path, obs, cams, control, names, o);
        ASSERT_EQ(cams.size(), 3u);
        for (size_t i = 0; i < cams.size(); ++i)
            EXPECT_EQ(cams[i].principalPoint, cameras[i].principalPoint) << "image " << i;
    }
    // Hand-written: [x, y] in pixels of the observations' convention.
    spit(dir.file("h.json"),
         R"({"camera": {"image_size": [640, 480], "principal_distance_px": 500,
                        "principal_point_px": [321.5, 238.25]},
             "images": ["a", "b"], "observations": [[0, 1, 10, 20], [1, 1, 30, 40]]})");
    cv::Mat obs, control;
    std::vector<rs::BlockCamera> cams;
    std::vector<cv::String> names;
    rs::BlockOptions o;
    rs::readBlock(dir.file("h.json"), obs, cams, control, names, o);
    ASSERT_EQ(cams.size(), 1u);
    EXPECT_EQ(cams[0].principalPoint, cv::Point2d(321.5, 238.25));
    // A principal point that no file can hold is rejected by name.
    std::vector<rs::BlockCamera> bad = cameras;
    bad[1].principalPoint.y = std::numeric_limits<double>::quiet_NaN();
    try
    {
        rs::writeBlock(dir.file("bad.yml"), b.observations, bad, cv::noArray(), b.names);
        FAIL() << "no exception";
    }
    catch (const cv::Exception& e)
    {
        EXPECT_NE(e.msg.find("'cameras[1].principalPoint'"), std::string::npos) << e.msg;
    }
}

TEST(BlockIo, HandWrittenFilesUseDefaultsAndEveryCameraForm)
{
    TempDir dir;
    // JSON with nested lists, a principal distance in pixels, no options: the defaults.
    spit(dir.file("a.json"),
         R"({"camera": {"image_size": [640, 480], "principal_distance_px": 500},
             "images": ["a", "b"],
             "observations": [[0, 1, 10.5, 20.25], [1, 1, 30, 40]]})");
    cv::Mat obs, control;
    std::vector<rs::BlockCamera> cams;
    std::vector<cv::String> names;
    rs::BlockOptions o;
    rs::readBlock(dir.file("a.json"), obs, cams, control, names, o);
    ASSERT_EQ(obs.rows, 2);
    EXPECT_EQ(obs.at<double>(0, 3), 20.25);
    EXPECT_TRUE(control.empty());
    ASSERT_EQ(cams.size(), 1u);
    EXPECT_EQ(cams[0].pixelSize, cv::Vec2d(0, 0));
    EXPECT_EQ(cams[0].principalDistance, 500.0);
    expectSameOptions(o, rs::BlockOptions());
    // YAML: sensor size instead of pixel size, options by name and as strings.
    spit(dir.file("b.yml"),
         "%YAML:1.0\n---\ncamera:\n  image_size: [ 2000, 1000 ]\n"
         "  sensor_size_mm: [ 10.0, 5.2 ]\n  nominal_focal_length_mm: 8\n"
         "images: [ 'x', 'y' ]\noptions:\n  angle_order: kappa-phi-omega\n"
         "  routes: model_connection\n"
         "  verbose: 'true'\n  seed: '-9000000000000000000'\n"
         "observations: !!opencv-matrix\n  rows: 1\n  cols: 4\n  dt: f\n"
         "  data: [ 1, 5, 1.5, 2.5 ]\n");
    rs::readBlock(dir.file("b.yml"), obs, cams, control, names, o);
    EXPECT_EQ(obs.type(), CV_64FC1);
    EXPECT_EQ(cams[0].pixelSize, cv::Vec2d(10.0 / 2000, 5.2 / 1000));
    EXPECT_EQ(cams[0].principalDistance, 8.0);
    EXPECT_EQ(o.angleOrder, rs::ANGLE_ORDER_KAPPA_PHI_OMEGA);
    EXPECT_EQ(o.routes, rs::BLOCK_ROUTE_MODEL_CONNECTION);
    EXPECT_TRUE(o.verbose);
    EXPECT_EQ(o.seed, -9000000000000000000ll);
}

// The message of the cv::Exception of readBlock on `text`, or "" when none is thrown.
std::string readError(const TempDir& dir, const std::string& name, const std::string& text)
{
    spit(dir.file(name), text);
    cv::Mat obs, control;
    std::vector<rs::BlockCamera> cams;
    std::vector<cv::String> names;
    rs::BlockOptions o;
    try
    {
        rs::readBlock(dir.file(name), obs, cams, control, names, o);
    }
    catch (const cv::Exception& e)
    {
        return e.msg;
    }
    return "";
}

TEST(BlockIo, BadFilesNameTheFileTheKeyAndTheValue)
{
    TempDir dir;
    const std::string head =
        "%YAML:1.0\n---\ncamera:\n  image_size: [ 100, 80 ]\n"
        "  principal_distance_px: 90\nimages: [ 'p', 'q' ]\n";
    const auto matrix = [](int rows, int cols, const std::string& data) {
        return cv::format(
            "observations: !!opencv-matrix\n  rows: %d\n  cols: %d\n  dt: d\n"
            "  data: [ %s ]\n",
            rows, cols, data.c_str());
    };
    struct Case
    {
        const char* label;
        std::string text;
        std::vector<std::string> needles;  // besides the file name
    };
    const std::vector<Case> cases = {
        {"missing observations", head, {"'observations'", "missing"}},
        {"three columns", head + matrix(2, 3, "0, 1, 2, 1, 1, 3"), {"'observations'", "2 x 3"}},
        {"NaN", head + matrix(1, 4, "0, 1, .Nan, 3"), {"'observations'", "row 0, column 2", "nan"}},
        {"index out of range",
         head + matrix(2, 4, "0, 1, 2, 3, 2, 1, 2, 3"),
         {"'observations'", "row 1", "image index 2", "2 images"}},
        {"negative index", head + matrix(1, 4, "-1, 1, 2, 3"), {"image index -1"}},
        {"fractional id", head + matrix(1, 4, "0, 1.5, 2, 3"), {"column 1 (point id)", "1.5"}},
        {"duplicate",
         head + matrix(2, 4, "1, 7, 2, 3, 1, 7, 5, 6"),
         {"rows 0 and 1", "point 7 in image 1"}},
        {"no camera",
         "%YAML:1.0\n---\nimages: [ 'p' ]\n" + matrix(1, 4, "0, 1, 2, 3"),
         {"'camera'", "missing"}},
        {"mm without pixel size",
         "%YAML:1.0\n---\ncamera:\n  image_size: [ 100, 80 ]\n  nominal_focal_length_mm: 7.3\n"
         "images: [ 'p' ]\n" +
             matrix(1, 4, "0, 1, 2, 3"),
         {"'camera.nominal_focal_length_mm'", "pixel_size_mm"}},
        {"image size a string",
         "%YAML:1.0\n---\ncamera:\n  image_size: 'big'\n  principal_distance_px: 9\n"
         "images: [ 'p' ]\n" +
             matrix(1, 4, "0, 1, 2, 3"),
         {"'camera.image_size'", "\"big\""}},
        {"unknown option",
         head + matrix(1, 4, "0, 1, 2, 3") + "options:\n  sed: 3\n",
         {"'options.sed'", "unknown option"}},
        {"reference out of range",
         head + matrix(1, 4, "0, 1, 2, 3") + "options:\n  reference_pair: [ 0, 5 ]\n",
         {"'options.reference_pair[1]'", "image index 5"}},
        {"bad routes",
         head + matrix(1, 4, "0, 1, 2, 3") + "options:\n  routes: 1\n",
         {"'options.routes'", "the integer 1"}},
        {"principal point of one number",
         "%YAML:1.0\n---\ncamera:\n  image_size: [ 100, 80 ]\n  principal_distance_px: 90\n"
         "  principal_point_px: [ 50 ]\nimages: [ 'p' ]\n" +
             matrix(1, 4, "0, 1, 2, 3"),
         {"'camera.principal_point_px'", "2 numbers"}},
        {"principal point far away",
         "%YAML:1.0\n---\ncamera:\n  image_size: [ 100, 80 ]\n  principal_distance_px: 90\n"
         "  principal_point_px: [ 50, 1e12 ]\nimages: [ 'p' ]\n" +
             matrix(1, 4, "0, 1, 2, 3"),
         {"'camera.principal_point_px'", "1e9"}},
        {"not YAML", "%YAML:1.0\n---\ncamera: [ 1, 2\n", {"not a valid cv::FileStorage"}},
        // cv::read() takes a `cols` that is not a number for INT_MAX and allocates that many
        {"columns a map",
         head + "observations: !!opencv-matrix\n  rows: 2\n  cols: { a: 1 }\n  dt: d\n"
                "  data: [ 0, 1, 2, 3, 1, 1, 2, 3 ]\n",
         {"'observations'", "cols a map"}},
        {"rows a string",
         head + "observations: !!opencv-matrix\n  rows: 'many'\n  cols: 4\n  dt: d\n"
                "  data: [ 0, 1, 2, 3 ]\n",
         {"'observations'", "rows the string \"many\""}},
    };
    for (const Case& c : cases)
    {
        SCOPED_TRACE(c.label);
        const std::string name = std::string("bad_") + std::to_string(&c - &cases[0]) + ".yml";
        const std::string msg = readError(dir, name, c.text);
        ASSERT_FALSE(msg.empty()) << "no exception";
        EXPECT_NE(msg.find(dir.file(name)), std::string::npos) << msg;
        for (const std::string& n : c.needles)
            EXPECT_NE(msg.find(n), std::string::npos) << "'" << n << "' not in: " << msg;
    }
    cv::Mat obs, control;
    std::vector<rs::BlockCamera> cams;
    std::vector<cv::String> names;
    rs::BlockOptions o;
    EXPECT_THROW(rs::readBlock(dir.file("x.yml"), obs, cams, control, names, o), cv::Exception);
}

TEST(BlockIo, WriteBlockRejectsBadArgumentsByName)
{
    TempDir dir;
    const Block b = makeBlock(3, 5, 1, false);
    cv::Mat bad = b.observations.clone();
    bad.at<double>(4, 0) = 3;  // image index 3 of 3 images
    try
    {
        rs::writeBlock(dir.file("w.yml"), bad, b.cameras, b.control, b.names);
        FAIL() << "no exception";
    }
    catch (const cv::Exception& e)
    {
        EXPECT_NE(e.msg.find("'observations'"), std::string::npos) << e.msg;
        EXPECT_NE(e.msg.find("row 4"), std::string::npos) << e.msg;
    }
    std::vector<cv::String> names = b.names;
    names[2] = names[0];
    EXPECT_THROW(rs::writeBlock(dir.file("w.yml"), b.observations, b.cameras, b.control, names),
                 cv::Exception);
    const std::vector<rs::BlockCamera> twoCameras(2, b.cameras[0]);
    EXPECT_THROW(rs::writeBlock(dir.file("w.yml"), b.observations, twoCameras, b.control, b.names),
                 cv::Exception);
}

// writeBlock refuses every camera that readBlock refuses (one check, blockio::checkCamera), naming
// the camera and the field; readBlock refuses the same values in a file, naming the key.
TEST(BlockIo, WriteBlockRefusesTheCamerasReadBlockRefuses)
{
    TempDir dir;
    const Block b = makeBlock(3, 5, 1, false);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    struct Case
    {
        const char* label;
        void (*spoil)(rs::BlockCamera&, double);
        const char* field;
    };
    const std::vector<Case> cases = {
        {"principal distance 0", [](rs::BlockCamera& k, double) { k.principalDistance = 0; },
         "principalDistance"},
        {"principal distance < 0", [](rs::BlockCamera& k, double) { k.principalDistance = -4.5; },
         "principalDistance"},
        {"principal distance 1e300",
         [](rs::BlockCamera& k, double) { k.principalDistance = 1e300; }, "principalDistance"},
        {"principal distance NaN", [](rs::BlockCamera& k, double v) { k.principalDistance = v; },
         "principalDistance"},
        {"image size 0", [](rs::BlockCamera& k, double) { k.imageSize = cv::Size(0, 0); },
         "imageSize"},
        {"image size < 0", [](rs::BlockCamera& k, double) { k.imageSize = cv::Size(-5, 800); },
         "imageSize"},
        {"pixel size (0, 0.005)",
         [](rs::BlockCamera& k, double) { k.pixelSize = cv::Vec2d(0, 0.005); }, "pixelSize"},
        {"pixel size NaN", [](rs::BlockCamera& k, double v) { k.pixelSize = cv::Vec2d(v, v); },
         "pixelSize"},
        {"principal point NaN", [](rs::BlockCamera& k, double v) { k.principalPoint.x = v; },
         "principalPoint"},
    };
    for (const Case& c : cases)
    {
        SCOPED_TRACE(c.label);
        std::vector<rs::BlockCamera> cams(3, b.cameras[0]);
        c.spoil(cams[2], nan);
        const std::string path = dir.file("w.yml");
        std::remove(path.c_str());
        try
        {
            rs::writeBlock(path, b.observations, cams, b.control, b.names);
            ADD_FAILURE() << "no exception";
        }
        catch (const cv::Exception& e)
        {
            EXPECT_EQ(e.code, cv::Error::StsBadArg);
            EXPECT_NE(e.msg.find(std::string("'cameras[2].") + c.field + "'"), std::string::npos)
                << e.msg;
        }
        EXPECT_FALSE(fs::exists(path)) << "a file was written";
    }
    // The reader's side of the same check, on hand-written files.
    const std::string tail = "images: [ 'p' ]\nobservations: [ [ 0, 1, 2, 3 ] ]\n";
    const std::vector<std::pair<std::string, std::string>> files = {
        {"  image_size: [ 100, 80 ]\n  principal_distance_px: 1e300\n",
         "'camera.principal_distance_px'"},
        {"  image_size: [ 100, 80 ]\n  principal_distance_px: 0\n",
         "'camera.principal_distance_px'"},
        {"  image_size: [ 0, 80 ]\n  principal_distance_px: 90\n", "'camera.image_size'"},
        {"  image_size: [ 100, 80 ]\n  pixel_size_mm: [ 1e300, 1e300 ]\n"
         "  principal_distance_mm: 4.5\n",
         "'camera.pixel_size_mm'"},
    };
    for (const auto& f : files)
    {
        SCOPED_TRACE(f.first);
        const std::string msg =
            readError(dir, "camera.yml", "%YAML:1.0\n---\ncamera:\n" + f.first + tail);
        EXPECT_NE(msg.find(f.second), std::string::npos) << msg;
    }
}

// ---- the result file ---------------------------------------------------------------------------

TEST(BlockIo, ResultFileRoundTripsThroughYamlAndJson)
{
    TempDir dir;
    Block b = makeBlock(5, 9, 3, false);
    b.images[3] = rs::BlockImage();
    b.images[3].reason = "fewer than 4 model points: 2";
    b.images[3].observations = 2;
    b.images[4].route = rs::BLOCK_ROUTE_MODEL_CONNECTION;
    rs::BlockReport r;
    r.datum = rs::BLOCK_DATUM_CONTROL;
    r.referencePair = cv::Vec2i(0, 1);
    r.order = {0, 1, 2, 4};
    r.connectionRms = {-1, 0.125, 1e-300};
    r.imageRms = 0.75;
    r.inlierThreshold = 12.8;
    r.controlScale = 3.25;
    r.controlRms = 1e-3;
    r.controlPoints = 5;
    r.controlReflection = true;
    r.unoriented = {3};
    r.unplacedPoints = {};
    r.seconds = 0.0625;
    const std::vector<int> rays = {2, 3, 4, 5, 2, 3, 4, 5, 4};
    for (const char* ext : {".yml", ".json"})
    {
        SCOPED_TRACE(ext);
        const std::string path = dir.file(std::string("result") + ext);
        rs::writeBlockResult(path, b.names, b.images, b.ids, b.points, rays, r);
        std::vector<cv::String> names;
        std::vector<rs::BlockImage> images;
        std::vector<int> ids, raysRead;
        cv::Mat points;
        rs::BlockReport rr;
        rs::readBlockResult(path, names, images, ids, points, raysRead, rr);
        EXPECT_EQ(names, b.names);
        EXPECT_EQ(ids, b.ids);
        EXPECT_EQ(raysRead, rays);
        EXPECT_TRUE(sameMat(points, b.points));
        ASSERT_EQ(images.size(), b.images.size());
        for (size_t i = 0; i < images.size(); ++i)
        {
            const rs::BlockImage &x = images[i], &y = b.images[i];
            EXPECT_EQ(x.oriented, y.oriented);
            EXPECT_EQ(cv::norm(x.R - y.R, cv::NORM_INF), 0.0);
            EXPECT_EQ(x.centre, y.centre);
            EXPECT_LE(cv::norm(x.angles - y.angles, cv::NORM_INF), 1e-15);  // via degrees
            EXPECT_EQ(x.angleOrder, y.angleOrder);
            EXPECT_EQ(x.route, y.route);
            EXPECT_EQ(x.partner, y.partner);
            EXPECT_EQ(x.rmsError, y.rmsError);
            EXPECT_EQ(x.observations, y.observations);
            EXPECT_EQ(x.inliers, y.inliers);
            EXPECT_EQ(x.reason, y.reason);
        }
        EXPECT_EQ(rr.datum, r.datum);
        EXPECT_EQ(rr.referencePair, r.referencePair);
        EXPECT_EQ(rr.order, r.order);
        EXPECT_EQ(rr.connectionRms, r.connectionRms);
        EXPECT_EQ(rr.imageRms, r.imageRms);
        EXPECT_EQ(rr.inlierThreshold, r.inlierThreshold);
        EXPECT_EQ(rr.controlScale, r.controlScale);
        EXPECT_EQ(rr.controlRms, r.controlRms);
        EXPECT_EQ(rr.controlPoints, r.controlPoints);
        EXPECT_EQ(rr.controlReflection, r.controlReflection);
        EXPECT_EQ(rr.unoriented, r.unoriented);
        EXPECT_EQ(rr.unplacedPoints, r.unplacedPoints);
        EXPECT_EQ(rr.seconds, r.seconds);
    }
    // The readable names are in the file.
    const std::string text = slurp(dir.file("result.yml"));
    for (const char* word : {"route: resection", "route: model_connection", "route: none",
                             "angle_order: kappa-omega-phi", "datum: control"})
        EXPECT_NE(text.find(word), std::string::npos) << word;
}

// A result without placed points (writeBlockResult writes `points: []`) reads back: no ids, no
// points, no rays, in every output kind.
TEST(BlockIo, ResultFileWithoutPointsRoundTrips)
{
    TempDir dir;
    const Block b = makeBlock(3, 5, 4, false);
    rs::BlockReport r;
    r.unplacedPoints = {10, 13};
    for (const char* ext : {".yml", ".json"})
    {
        SCOPED_TRACE(ext);
        const std::string path = dir.file(std::string("empty") + ext);
        rs::writeBlockResult(path, b.names, b.images, cv::noArray(), cv::noArray(), cv::noArray(),
                             r);
        std::vector<cv::String> names;
        std::vector<rs::BlockImage> images;
        std::vector<int> ids = {7}, rays = {7};
        cv::Mat points(2, 2, CV_8U);
        rs::BlockReport rr;
        rs::readBlockResult(path, names, images, ids, points, rays, rr);
        EXPECT_EQ(names, b.names);
        ASSERT_EQ(images.size(), b.images.size());
        for (size_t i = 0; i < images.size(); ++i)
        {
            EXPECT_EQ(cv::norm(images[i].R - b.images[i].R, cv::NORM_INF), 0.0);
            EXPECT_EQ(images[i].centre, b.images[i].centre);
        }
        EXPECT_TRUE(ids.empty());
        EXPECT_TRUE(rays.empty());
        EXPECT_TRUE(points.empty());
        EXPECT_EQ(rr.unplacedPoints, r.unplacedPoints);
        cv::Mat idsMat, pointsMat, raysMat;
        rs::readBlockResult(path, names, images, idsMat, pointsMat, raysMat, rr);
        EXPECT_TRUE(idsMat.empty());
        EXPECT_TRUE(pointsMat.empty());
        EXPECT_TRUE(raysMat.empty());
    }
}

// A result file whose matrix headers were edited is refused naming the key before anything is
// allocated: a `cols` that is not a number (which cv::read() takes for INT_MAX), a row count beyond
// the data.
TEST(BlockIo, ResultFileWithDamagedMatrixHeadersIsRefusedByKey)
{
    TempDir dir;
    const Block b = makeBlock(3, 7, 6, false);  // 7 x 5 points
    const std::string good = dir.file("good.yml");
    rs::writeBlockResult(good, b.names, b.images, b.ids, b.points, cv::noArray(),
                         rs::BlockReport());
    const std::string text = slurp(good);
    const auto damaged = [&](const std::string& from, const std::string& to, size_t nth) {
        size_t at = text.find(from);
        for (size_t k = 0; k < nth && at != std::string::npos; ++k)
            at = text.find(from, at + 1);
        EXPECT_NE(at, std::string::npos) << from;
        std::string t = text;
        if (at != std::string::npos)
            t.replace(at, from.size(), to);
        std::ofstream(dir.file("bad.yml")) << t;
        try
        {
            std::vector<cv::String> names;
            std::vector<rs::BlockImage> images;
            cv::Mat ids, points, rays;
            rs::BlockReport r;
            rs::readBlockResult(dir.file("bad.yml"), names, images, ids, points, rays, r);
        }
        catch (const cv::Exception& e)
        {
            EXPECT_EQ(e.code, cv::Error::StsBadArg);
            return e.msg;
        }
        return std::string("no exception");
    };
    std::string m = damaged("cols: 3", "cols: { a: 1 }", 1);  // R of the second image
    EXPECT_NE(m.find("'images[1].R'"), std::string::npos) << m;
    EXPECT_NE(m.find("cols a map"), std::string::npos) << m;
    m = damaged("cols: 5", "cols: [ 5 ]", 0);  // the points table
    EXPECT_NE(m.find("'points'"), std::string::npos) << m;
    EXPECT_NE(m.find("cols a sequence"), std::string::npos) << m;
    m = damaged("rows: 7", "rows: 1000000000", 0);
    EXPECT_NE(m.find("'points'"), std::string::npos) << m;
    EXPECT_NE(m.find("1000000000 x 5"), std::string::npos) << m;
}

// writeBlockResult refuses what readBlockResult refuses: a NaN or infinite value of an image (R,
// centre, angles, rmsError) or of the report, naming the image and the field.
TEST(BlockIo, WriteBlockResultRefusesNonFiniteValues)
{
    TempDir dir;
    const Block b = makeBlock(3, 5, 5, false);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const std::string path = dir.file("bad.yml");
    const auto message = [&](const std::vector<rs::BlockImage>& images, const rs::BlockReport& r) {
        std::remove(path.c_str());
        try
        {
            rs::writeBlockResult(path, b.names, images, b.ids, b.points, cv::noArray(), r);
        }
        catch (const cv::Exception& e)
        {
            EXPECT_EQ(e.code, cv::Error::StsBadArg);
            EXPECT_FALSE(fs::exists(path)) << "a file was written";
            return e.msg;
        }
        return std::string("no exception");
    };
    std::vector<rs::BlockImage> images = b.images;
    images[1].R(2, 1) = nan;
    std::string m = message(images, rs::BlockReport());
    EXPECT_NE(m.find("'images[1].R'"), std::string::npos) << m;
    EXPECT_NE(m.find("IMG_0001.JPG"), std::string::npos) << m;
    EXPECT_NE(m.find("nan"), std::string::npos) << m;
    images = b.images;
    images[2].centre[0] = -inf;
    m = message(images, rs::BlockReport());
    EXPECT_NE(m.find("'images[2].centre'"), std::string::npos) << m;
    EXPECT_NE(m.find("IMG_0002.JPG"), std::string::npos) << m;
    EXPECT_NE(m.find("-inf"), std::string::npos) << m;
    images = b.images;
    images[0].angles[2] = inf;
    EXPECT_NE(message(images, rs::BlockReport()).find("'images[0].angles'"), std::string::npos);
    images = b.images;
    images[0].rmsError = nan;
    EXPECT_NE(message(images, rs::BlockReport()).find("'images[0].rmsError'"), std::string::npos);
    rs::BlockReport r;
    r.imageRms = nan;
    EXPECT_NE(message(b.images, r).find("'report.imageRms'"), std::string::npos);
    r = rs::BlockReport();
    r.connectionRms = {-1, 0.5, inf};
    EXPECT_NE(message(b.images, r).find("'report.connectionRms'"), std::string::npos);
}

// cv::FileStorage writes XML to a .xml name, which the readers cannot read back: every reader and
// writer refuses such a name (and the readers a file of XML content) with StsBadArg naming it.
TEST(BlockIo, XmlFileNamesAreRefusedByName)
{
    TempDir dir;
    const Block b = makeBlock(3, 5, 6, false);
    cv::Mat obs, control, ids, points, rays;
    std::vector<rs::BlockCamera> cams;
    std::vector<cv::String> names;
    std::vector<rs::BlockImage> images;
    rs::BlockOptions o;
    rs::BlockReport r;
    for (const char* name : {"b.xml", "b.XML", "b.xml.gz", "b.Xml.GZ"})
    {
        SCOPED_TRACE(name);
        const std::string path = dir.file(name);
        const std::vector<std::function<void()>> calls = {
            [&] { rs::writeBlock(path, b.observations, b.cameras, b.control, b.names); },
            [&] {
                rs::writeBlockResult(path, b.names, b.images, b.ids, b.points, cv::noArray(), r);
            },
            [&] { rs::readBlock(path, obs, cams, control, names, o); },
            [&] { rs::readBlockResult(path, names, images, ids, points, rays, r); },
        };
        for (const auto& call : calls)
        {
            try
            {
                call();
                ADD_FAILURE() << "no exception";
            }
            catch (const cv::Exception& e)
            {
                EXPECT_EQ(e.code, cv::Error::StsBadArg) << e.msg;
                EXPECT_NE(e.msg.find("'filename'"), std::string::npos) << e.msg;
                EXPECT_NE(e.msg.find(path), std::string::npos) << e.msg;
                EXPECT_NE(e.msg.find("is not supported: use .yml, .yaml or .json"),
                          std::string::npos)
                    << e.msg;
            }
            EXPECT_FALSE(fs::exists(path)) << "a file was written";
        }
    }
    // XML content under a YAML name: refused by the readers, naming the file.
    const std::string path = dir.file("xml-inside.yml");
    {
        cv::FileStorage f(path, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_XML);
        f << "images"
          << "["
          << "p"
          << "]";
    }
    ASSERT_NE(slurp(path).find("<?xml"), std::string::npos);
    for (int k = 0; k < 2; ++k)
    {
        try
        {
            if (k == 0)
                rs::readBlock(path, obs, cams, control, names, o);
            else
                rs::readBlockResult(path, names, images, ids, points, rays, r);
            ADD_FAILURE() << "no exception";
        }
        catch (const cv::Exception& e)
        {
            EXPECT_EQ(e.code, cv::Error::StsBadArg) << e.msg;
            EXPECT_NE(e.msg.find(path), std::string::npos) << e.msg;
            EXPECT_NE(e.msg.find("XML"), std::string::npos) << e.msg;
        }
    }
}

// ---- the COLMAP model --------------------------------------------------------------------------

// Non-comment lines of a file; images.txt keeps its (possibly empty) POINTS2D lines.
std::vector<std::string> dataLines(const std::string& path)
{
    std::ifstream f(path);
    std::vector<std::string> lines;
    std::string line;
    while (std::getline(f, line))
        if (line.empty() || line[0] != '#')
            lines.push_back(line);
    return lines;
}

struct ColmapImage
{
    cv::Vec4d q;
    cv::Vec3d t;
    int camera;
    std::string name;
    std::vector<cv::Point2d> xy;
    std::vector<long long> point3D;
};

struct ColmapPoint
{
    cv::Vec3d X;
    double error;
    std::vector<std::pair<int, int>> track;
};

struct ColmapModel
{
    std::map<int, std::vector<double>> cameras;  // id -> (model 0/1, w, h, params...)
    std::map<int, ColmapImage> images;
    std::map<long long, ColmapPoint> points;
};

ColmapModel parseColmap(const std::string& dir)
{
    ColmapModel m;
    for (const std::string& line : dataLines(dir + "/cameras.txt"))
    {
        std::istringstream s(line);
        int id, w, h;
        std::string model;
        s >> id >> model >> w >> h;
        std::vector<double> v = {model == "PINHOLE" ? 1.0 : 0.0, double(w), double(h)};
        double p;
        while (s >> p)
            v.push_back(p);
        EXPECT_TRUE(model == "PINHOLE" || model == "SIMPLE_PINHOLE") << model;
        EXPECT_EQ(v.size(), model == "PINHOLE" ? 7u : 6u) << line;
        EXPECT_TRUE(m.cameras.emplace(id, v).second) << "camera id twice: " << id;
    }
    const std::vector<std::string> lines = dataLines(dir + "/images.txt");
    EXPECT_EQ(lines.size() % 2, 0u);
    for (size_t k = 0; k + 1 < lines.size(); k += 2)
    {
        std::istringstream s(lines[k]), p(lines[k + 1]);
        int id;
        ColmapImage im;
        s >> id >> im.q[0] >> im.q[1] >> im.q[2] >> im.q[3] >> im.t[0] >> im.t[1] >> im.t[2] >>
            im.camera >> im.name;
        double x, y;
        long long pid;
        while (p >> x >> y >> pid)
            im.xy.emplace_back(x, y), im.point3D.push_back(pid);
        EXPECT_TRUE(m.images.emplace(id, im).second) << "image id twice: " << id;
    }
    for (const std::string& line : dataLines(dir + "/points3D.txt"))
    {
        std::istringstream s(line);
        long long id;
        int r, g, b;
        ColmapPoint pt;
        s >> id >> pt.X[0] >> pt.X[1] >> pt.X[2] >> r >> g >> b >> pt.error;
        EXPECT_TRUE(r == 128 && g == 128 && b == 128) << line;
        int image, index;
        while (s >> image >> index)
            pt.track.emplace_back(image, index);
        EXPECT_TRUE(m.points.emplace(id, pt).second) << "point id twice: " << id;
    }
    return m;
}

cv::Matx33d quaternionToRotation(const cv::Vec4d& q)
{
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    return cv::Matx33d(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                       2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                       2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y));
}

// The model of `dir` against the block: ids, poses, observations and tracks, ERROR against
// cv::projectPoints. `threshold` as given to writeColmapModel; ids offset by `idOffset`.
void checkColmap(const std::string& dir, const Block& b, double threshold, long long idOffset)
{
    const ColmapModel m = parseColmap(dir);
    int oriented = 0;
    for (size_t i = 0; i < b.images.size(); ++i)
    {
        const int id = static_cast<int>(i) + 1;
        if (!b.images[i].oriented)
        {
            EXPECT_EQ(m.images.count(id), 0u) << "unoriented image " << i << " exported";
            continue;
        }
        ++oriented;
        ASSERT_EQ(m.images.count(id), 1u) << "image " << i << " missing";
        const ColmapImage& im = m.images.at(id);
        EXPECT_EQ(im.name, b.names[i]);
        ASSERT_EQ(m.cameras.count(im.camera), 1u);
        const rs::BlockCamera& cam = b.cameras[b.cameras.size() == 1 ? 0 : i];
        const std::vector<double>& cp = m.cameras.at(im.camera);
        const cv::Matx33d K = cameraMatrix(cam);
        EXPECT_EQ(cp[1], cam.imageSize.width);
        EXPECT_EQ(cp[2], cam.imageSize.height);
        EXPECT_NEAR(cp[3], K(0, 0), 1e-12 * K(0, 0));
        EXPECT_NEAR(cp[cp.size() - 2], K(0, 2), 0.0);
        EXPECT_NEAR(cp[cp.size() - 1], K(1, 2), 0.0);
        EXPECT_NEAR(cv::norm(im.q), 1.0, 1e-15);
        EXPECT_LE(cv::norm(quaternionToRotation(im.q) - b.images[i].R, cv::NORM_INF), 1e-12);
        const cv::Vec3d C = -(b.images[i].R.t() * im.t);
        EXPECT_LE(cv::norm(C - b.images[i].centre), 1e-12 * cv::norm(b.images[i].centre));
        // POINTS2D: every observation of the image, in file order, coordinates unchanged.
        std::vector<int> rows;
        for (int r = 0; r < b.observations.rows; ++r)
            if (b.observations.at<double>(r, 0) == static_cast<double>(i))
                rows.push_back(r);
        ASSERT_EQ(im.xy.size(), rows.size());
        for (size_t j = 0; j < rows.size(); ++j)
        {
            EXPECT_EQ(im.xy[j].x, b.observations.at<double>(rows[j], 2));
            EXPECT_EQ(im.xy[j].y, b.observations.at<double>(rows[j], 3));
            const long long pid = im.point3D[j];
            if (pid == -1)
                continue;
            EXPECT_EQ(pid,
                      static_cast<long long>(b.observations.at<double>(rows[j], 1)) + idOffset);
            ASSERT_EQ(m.points.count(pid), 1u) << "point " << pid << " not in points3D.txt";
            const std::vector<std::pair<int, int>>& tr = m.points.at(pid).track;
            EXPECT_NE(std::find(tr.begin(), tr.end(), std::make_pair(id, int(j))), tr.end());
        }
    }
    EXPECT_EQ(static_cast<int>(m.images.size()), oriented);
    // points3D: coordinates, tracks pointing back, ERROR = RMS of cv::projectPoints residuals.
    for (const auto& [pid, pt] : m.points)
    {
        const auto it = std::find(b.ids.begin(), b.ids.end(), pid - idOffset);
        ASSERT_NE(it, b.ids.end()) << pid;
        const int k = static_cast<int>(it - b.ids.begin());
        EXPECT_EQ(pt.X, cv::Vec3d(b.points.at<double>(k, 0), b.points.at<double>(k, 1),
                                  b.points.at<double>(k, 2)));
        ASSERT_FALSE(pt.track.empty());
        double sum = 0;
        for (const auto& [image, index] : pt.track)
        {
            ASSERT_EQ(m.images.count(image), 1u);
            const ColmapImage& im = m.images.at(image);
            ASSERT_LT(index, static_cast<int>(im.point3D.size()));
            EXPECT_EQ(im.point3D[index], pid);
            const cv::Point2d x = project(b, image - 1, {cv::Point3d(pt.X)})[0];
            const double e2 = (x.x - im.xy[index].x) * (x.x - im.xy[index].x) +
                              (x.y - im.xy[index].y) * (x.y - im.xy[index].y);
            if (threshold > 0)
            {
                EXPECT_LE(std::sqrt(e2), threshold);
            }
            sum += e2;
        }
        EXPECT_NEAR(pt.error, std::sqrt(sum / pt.track.size()), 1e-9);
    }
}

TEST(BlockIo, ColmapModelParsesBackConsistently)
{
    TempDir dir;
    for (const bool twoCameras : {false, true})
    {
        SCOPED_TRACE(twoCameras ? "two cameras" : "one camera");
        Block b = makeBlock(6, 30, 11, twoCameras);
        b.images[2].oriented = false;  // not exported, its observations neither
        // Outliers: three observations moved 40 px, beyond the threshold of 10 px.
        for (const int r : {5, 40, 100})
            b.observations.at<double>(r, 2) += 40.0;
        // Unplaced points: the last two are not in the outputs.
        const std::vector<int> ids(b.ids.begin(), b.ids.end() - 2);
        const cv::Mat points = b.points.rowRange(0, b.points.rows - 2);
        const std::string out = dir.file(twoCameras ? "m2" : "m1");
        rs::writeColmapModel(out, b.observations, b.cameras, b.names, b.images, ids, points, 10.0);
        checkColmap(out, b, 10.0, 0);
        const ColmapModel m = parseColmap(out);
        EXPECT_EQ(m.cameras.size(), twoCameras ? 2u : 1u);
        EXPECT_EQ(m.points.size(), ids.size());
        int minus = 0;
        for (const auto& [id, im] : m.images)
            minus += static_cast<int>(std::count(im.point3D.begin(), im.point3D.end(), -1ll));
        // 2 unplaced points in 5 exported images, plus the outliers of exported images.
        EXPECT_EQ(minus, 2 * 5 + 3 - (b.observations.at<double>(100, 0) == 2 ? 1 : 0) -
                             (b.observations.at<double>(40, 0) == 2 ? 1 : 0));
        // Without a threshold every observation of a placed point is in a track.
        rs::writeColmapModel(out, b.observations, b.cameras, b.names, b.images, ids, points, 0.0);
        checkColmap(out, b, 0.0, 0);
    }
}

TEST(BlockIo, ColmapQuaternionsOfEveryBranchAndIdOffset)
{
    TempDir dir;
    Block b = makeBlock(8, 10, 5, false);
    // Rotations whose quaternion takes each branch of Shepperd's method (w, x, y, z largest) and
    // the half-turns, where w = 0.
    const std::vector<cv::Vec3d> rvecs = {{0.1, 0.2, 0.3}, {3.0, 0.1, 0.2}, {0.1, 3.0, 0.2},
                                          {0.2, 0.1, 3.0}, {CV_PI, 0, 0},   {0, CV_PI, 0},
                                          {0, 0, CV_PI},   {2.0, -2.0, 1.0}};
    for (size_t i = 0; i < rvecs.size(); ++i)
    {
        cv::Mat R;
        cv::Rodrigues(rvecs[i], R);
        b.images[i].R = cv::Matx33d(R);
    }
    // Ids 0 and negative: POINT3D_ID = id + 1 - smallest id.
    std::vector<int> ids = b.ids;
    ids[0] = -4;
    ids[1] = 0;
    for (int r = 0; r < b.observations.rows; ++r)
    {
        double& id = b.observations.at<double>(r, 1);
        id = id == b.ids[0] ? -4 : (id == b.ids[1] ? 0 : id);
    }
    b.ids = ids;
    const std::string out = dir.file("q");
    rs::writeColmapModel(out, b.observations, b.cameras, {}, b.images, ids, b.points);
    for (size_t i = 0; i < b.names.size(); ++i)
        b.names[i] = cv::format("image_%d", static_cast<int>(i));
    // Poses arbitrary: some points behind cameras get -1 and drop out of the tracks.
    checkColmap(out, b, 0.0, 5);
    EXPECT_NE(slurp(out + "/points3D.txt").find("POINT3D_ID = point id + 5"), std::string::npos);
}

TEST(BlockIo, ColmapRejectsNamesWithSpacesAndNonRotations)
{
    TempDir dir;
    Block b = makeBlock(3, 6, 2, false);
    std::vector<cv::String> names = b.names;
    names[1] = "my photo.jpg";
    EXPECT_THROW(rs::writeColmapModel(dir.file("s"), b.observations, b.cameras, names, b.images,
                                      b.ids, b.points),
                 cv::Exception);
    b.images[0].R(0, 0) *= 1.01;
    try
    {
        rs::writeColmapModel(dir.file("s"), b.observations, b.cameras, b.names, b.images, b.ids,
                             b.points);
        FAIL() << "no exception";
    }
    catch (const cv::Exception& e)
    {
        EXPECT_NE(e.msg.find("'images[0].R'"), std::string::npos) << e.msg;
    }
}

// writeBlock refuses the options readBlock refuses (one check, checkOptionValues in block_io.cpp):
// a real-valued option NaN, infinite or beyond the supported magnitude 1e150, naming the field and
// the value; readBlock refuses the same values in a file, naming the key (fuzz writeBlock call 964).
TEST(BlockIo, WriteBlockRefusesTheOptionsReadBlockRefuses)
{
    TempDir dir;
    const Block b = makeBlock(3, 5, 6, false);
    const std::string path = dir.file("o.yml");
    const auto message = [&](const rs::BlockOptions& o) {
        std::remove(path.c_str());
        try
        {
            rs::writeBlock(path, b.observations, b.cameras, b.control, b.names, o);
        }
        catch (const cv::Exception& e)
        {
            EXPECT_EQ(e.code, cv::Error::StsBadArg);
            EXPECT_FALSE(fs::exists(path)) << "a file was written";
            return e.msg;
        }
        return std::string("no exception");
    };
    rs::BlockOptions o;
    o.inlierThreshold = 1e300;
    std::string m = message(o);
    EXPECT_NE(m.find("'options.inlierThreshold'"), std::string::npos) << m;
    EXPECT_NE(m.find("e+300"), std::string::npos) << m;
    o = rs::BlockOptions();
    o.maxConvergenceDeg = std::numeric_limits<double>::quiet_NaN();
    m = message(o);
    EXPECT_NE(m.find("'options.maxConvergenceDeg'"), std::string::npos) << m;
    EXPECT_NE(m.find("nan"), std::string::npos) << m;
    o = rs::BlockOptions();
    o.minIntersectionAngleDeg = -std::numeric_limits<double>::infinity();
    EXPECT_NE(message(o).find("'options.minIntersectionAngleDeg'"), std::string::npos);
    o = rs::BlockOptions();
    o.inlierThreshold = -1e150;  // at the limit: written and read back
    EXPECT_EQ(message(o), "no exception");
    const std::string head =
        "%YAML:1.0\n---\ncamera:\n  image_size: [ 100, 80 ]\n"
        "  principal_distance_px: 90\nimages: [ 'p', 'q' ]\n"
        "observations: [ [ 0, 1, 10, 20 ], [ 1, 1, 30, 40 ] ]\n";
    m = readError(dir, "o1.yml", head + "options:\n  inlier_threshold_px: 1.0e300\n");
    EXPECT_NE(m.find("'options.inlier_threshold_px'"), std::string::npos) << m;
    EXPECT_NE(m.find("e+300"), std::string::npos) << m;
    m = readError(dir, "o2.yml", head + "options:\n  min_intersection_angle_deg: -2.0e200\n");
    EXPECT_NE(m.find("'options.min_intersection_angle_deg'"), std::string::npos) << m;
    EXPECT_EQ(readError(dir, "o3.yml", head + "options:\n  inlier_threshold_px: 1.0e150\n"), "");
}

// cv::FileStorage (OpenCV 4.6) writes a string that begins and ends with the same quote character
// unescaped, as one already quoted, and reads it back without those quotes (or not at all): the
// writers of its files refuse such a name, naming the index and the name; every other name with
// quotes or backslashes reads back unchanged (fuzz writeBlock call 999, writeBlockResult 240, ...).
TEST(BlockIo, NamesInMatchingQuotesAreRefusedOtherQuotesRoundTrip)
{
    TempDir dir;
    const Block b = makeBlock(3, 5, 7, false);
    const Block b4 = makeBlock(4, 5, 7, false);
    for (const char* bad : {"\"IMG_0002.JPG\"", "'IMG_0002.JPG'", "\"", "'", "\"\"", "'q\"x'"})
        for (const char* ext : {".yml", ".json", ".yaml", ".json.gz"})
        {
            SCOPED_TRACE(std::string(bad) + ext);
            std::vector<cv::String> names = b.names;
            names[2] = bad;
            const std::string path = dir.file(std::string("q") + ext);
            std::remove(path.c_str());
            for (int writer = 0; writer < 2; ++writer)
                try
                {
                    if (writer == 0)
                        rs::writeBlock(path, b.observations, b.cameras, b.control, names);
                    else
                        rs::writeBlockResult(path, names, b.images, b.ids, b.points, cv::noArray(),
                                             rs::BlockReport());
                    ADD_FAILURE() << "no exception, writer " << writer;
                }
                catch (const cv::Exception& e)
                {
                    EXPECT_EQ(e.code, cv::Error::StsBadArg);
                    EXPECT_NE(e.msg.find("'imageNames[2]'"), std::string::npos) << e.msg;
                    EXPECT_NE(e.msg.find(std::string("\"") + bad + "\""), std::string::npos)
                        << e.msg;
                    EXPECT_NE(e.msg.find("quote"), std::string::npos) << e.msg;
                    EXPECT_FALSE(fs::exists(path)) << "a file was written";
                }
        }
    std::vector<rs::BlockImage> images = b.images;
    images[1].oriented = false;
    images[1].reason = "'not connected'";
    try
    {
        rs::writeBlockResult(dir.file("r.yml"), b.names, images, b.ids, b.points, cv::noArray(),
                             rs::BlockReport());
        ADD_FAILURE() << "no exception for the reason";
    }
    catch (const cv::Exception& e)
    {
        EXPECT_NE(e.msg.find("'images[1].reason'"), std::string::npos) << e.msg;
    }
    // quotes and backslashes inside a name are escaped and read back
    const std::vector<cv::String> good = {"a \"quoted\" name.jpg", "\"q'IMG_1.JPG", "back\\slash",
                                          "it's.jpg\""};
    for (const char* ext : {".yml", ".json", ".yaml", ".json.gz"})
    {
        SCOPED_TRACE(ext);
        const std::vector<cv::String>& names = good;
        const std::string path = dir.file(std::string("g") + ext);
        rs::writeBlock(path, b4.observations, b4.cameras, b4.control, names);
        cv::Mat obs, control;
        std::vector<rs::BlockCamera> cams;
        std::vector<cv::String> read;
        rs::BlockOptions o;
        rs::readBlock(path, obs, cams, control, read, o);
        EXPECT_EQ(read, names);
        const std::string result = dir.file(std::string("gr") + ext);
        rs::writeBlockResult(result, names, b4.images, b4.ids, b4.points, cv::noArray(),
                             rs::BlockReport());
        std::vector<rs::BlockImage> ims;
        cv::Mat ids, pts, rays;
        rs::BlockReport rr;
        rs::readBlockResult(result, read, ims, ids, pts, rays, rr);
        EXPECT_EQ(read, names);
    }
    // the COLMAP model holds such a name as it is
    std::vector<cv::String> names = b.names;
    names[2] = "\"IMG_0002.JPG\"";
    rs::writeColmapModel(dir.file("c"), b.observations, b.cameras, names, b.images, b.ids,
                         b.points);
    EXPECT_NE(slurp(dir.file("c/images.txt")).find(" \"IMG_0002.JPG\"\n"), std::string::npos);
}

// The observations and control points of the writers are checked as readBlock checks them, in the
// supported range of resection.hpp: a value beyond 1e150 is refused naming the row and the column
// (fuzz writeColmapModel call 665); readBlock refuses it in a file.
TEST(BlockIo, ObservationsBeyondTheSupportedRangeAreRefused)
{
    TempDir dir;
    const Block b = makeBlock(3, 6, 8, false);
    cv::Mat obs = b.observations.clone();
    obs.at<double>(4, 2) = 1e300;
    const auto message = [](const std::function<void()>& f) {
        try
        {
            f();
        }
        catch (const cv::Exception& e)
        {
            EXPECT_EQ(e.code, cv::Error::StsBadArg);
            return e.msg;
        }
        return std::string("no exception");
    };
    for (const std::string& m :
         {message([&] {
              rs::writeColmapModel(dir.file("c"), obs, b.cameras, b.names, b.images, b.ids,
                                   b.points, -1);
          }),
          message([&] { rs::writeBlock(dir.file("b.yml"), obs, b.cameras, b.control, b.names); })})
    {
        EXPECT_NE(m.find("'observations'"), std::string::npos) << m;
        EXPECT_NE(m.find("row 4, column 2 (x)"), std::string::npos) << m;
        EXPECT_NE(m.find("e+300"), std::string::npos) << m;
    }
    cv::Mat control = b.control.clone();
    control.at<double>(1, 3) = -1e200;
    const std::string m = message(
        [&] { rs::writeBlock(dir.file("b.yml"), b.observations, b.cameras, control, b.names); });
    EXPECT_NE(m.find("'controlPoints'"), std::string::npos) << m;
    EXPECT_NE(m.find("row 1, column 3 (Z)"), std::string::npos) << m;
    const std::string r = readError(dir, "big.yml",
                                    "%YAML:1.0\n---\ncamera:\n  image_size: [ 100, 80 ]\n"
                                    "  principal_distance_px: 90\nimages: [ 'p', 'q' ]\n"
                                    "observations: [ [ 0, 1, 10, 20 ], [ 1, 1, 3.0e200, 40 ] ]\n");
    EXPECT_NE(r.find("'observations'"), std::string::npos) << r;
    EXPECT_NE(r.find("e+200"), std::string::npos) << r;
}

// The counts of writeColmapModel's header: names one per photograph or none; pointIds and points
// of one count, which may be 0 (no point placed: no pointIds, no points).
TEST(BlockIo, ColmapCountsOfNamesAndPoints)
{
    TempDir dir;
    const Block b = makeBlock(3, 6, 9, false);
    const std::vector<cv::String> twoNames(b.names.begin(), b.names.begin() + 2);
    EXPECT_THROW(rs::writeColmapModel(dir.file("a"), b.observations, b.cameras, twoNames, b.images,
                                      b.ids, b.points),
                 cv::Exception);
    EXPECT_THROW(rs::writeColmapModel(dir.file("a"), b.observations, b.cameras, b.names, b.images,
                                      cv::noArray(), b.points),
                 cv::Exception);
    rs::writeColmapModel(dir.file("none"), b.observations, b.cameras, {}, b.images, cv::noArray(),
                         cv::Mat());
    EXPECT_NE(slurp(dir.file("none/images.txt")).find(" image_2\n"), std::string::npos);
    EXPECT_EQ(dataLines(dir.file("none/points3D.txt")).size(), 0u);
}

// ---- the command-line program ------------------------------------------------------------------

#ifdef RESECTION_BLOCK_APP
const auto runApp = resection_test::runBlockApp;
#endif

TEST(BlockIoCli, UsageHelpAndBadInput)
{
#ifndef RESECTION_BLOCK_APP
    GTEST_SKIP() << "resection_block not built (RESECTION_BUILD_APPS=OFF)";
#else
    TempDir dir;
    const std::string log = dir.file("log");
    EXPECT_EQ(runApp("--help", log), 0);
    EXPECT_NE(slurp(log + ".out").find("Usage: resection_block"), std::string::npos);
    EXPECT_EQ(runApp("only_one.yml", log), 2);
    EXPECT_NE(slurp(log).find("Usage"), std::string::npos);
    EXPECT_EQ(runApp("a.yml b.yml --seed x", log), 2);
    EXPECT_EQ(runApp("a.yml b.yml --frobnicate", log), 2);
    spit(dir.file("bad.yml"),
         "%YAML:1.0\n---\ncamera:\n  image_size: [ 10, 10 ]\n"
         "  principal_distance_px: 9\nimages: [ 'p' ]\n");
    EXPECT_EQ(runApp("'" + dir.file("bad.yml") + "' '" + dir.file("o.yml") + "'", log), 2);
    const std::string message = slurp(log);
    EXPECT_NE(message.find(dir.file("bad.yml")), std::string::npos) << message;
    EXPECT_NE(message.find("'observations'"), std::string::npos) << message;
#endif
}

TEST(BlockIoCli, SyntheticBlockEndToEnd)
{
#ifndef RESECTION_BLOCK_APP
    GTEST_SKIP() << "resection_block not built (RESECTION_BUILD_APPS=OFF)";
#else
    TempDir dir;
    const Block b = makeBlock(6, 40, 23, false);
    const std::string in = dir.file("block.json"), out = dir.file("result.yml");
    rs::writeBlock(in, b.observations, b.cameras, b.control, b.names);
    const int rc =
        runApp("'" + in + "' '" + out + "' --colmap '" + dir.file("colmap") + "' --seed 5 --quiet",
               dir.file("log"));
    ASSERT_EQ(rc, 0) << slurp(dir.file("log"));
    EXPECT_EQ(slurp(dir.file("log")), "");  // --quiet
    std::vector<cv::String> names;
    std::vector<rs::BlockImage> images;
    std::vector<int> ids, rays;
    cv::Mat points;
    rs::BlockReport report;
    rs::readBlockResult(out, names, images, ids, points, rays, report);
    EXPECT_EQ(names, b.names);
    EXPECT_EQ(report.datum, rs::BLOCK_DATUM_CONTROL);
    ASSERT_EQ(images.size(), b.images.size());
    // Exact observations and 5 control points: the truth, in the control frame.
    for (size_t i = 0; i < images.size(); ++i)
    {
        ASSERT_TRUE(images[i].oriented) << i << ": " << images[i].reason;
        EXPECT_LE(cv::norm(images[i].centre - b.images[i].centre), 1e-6) << i;
        EXPECT_LE(cv::norm(images[i].R - b.images[i].R, cv::NORM_INF), 1e-6) << i;
    }
    EXPECT_EQ(ids, b.ids);
    // The COLMAP model of the result is that of the truth, to the same tolerance.
    Block result = b;
    result.images = images;
    result.points = points;
    checkColmap(dir.file("colmap"), result, report.inlierThreshold, 0);
#endif
}

TEST(BlockIoCli, UnorientedPhotographExitsWithOne)
{
#ifndef RESECTION_BLOCK_APP
    GTEST_SKIP() << "resection_block not built (RESECTION_BUILD_APPS=OFF)";
#else
    TempDir dir;
    Block b = makeBlock(5, 30, 29, false);
    // Image 4 keeps only 2 of its observations: no resection, no model.
    std::vector<double> rows;
    int kept = 0;
    for (int r = 0; r < b.observations.rows; ++r)
        if (b.observations.at<double>(r, 0) != 4 || kept++ < 2)
            for (int j = 0; j < 4; ++j)
                rows.push_back(b.observations.at<double>(r, j));
    const cv::Mat obs = cv::Mat(rows, true).reshape(1, static_cast<int>(rows.size() / 4));
    const std::string in = dir.file("block.yml"), out = dir.file("result.json");
    rs::writeBlock(in, obs, b.cameras, cv::noArray(), b.names);
    ASSERT_EQ(runApp("'" + in + "' '" + out + "'", dir.file("log")), 1) << slurp(dir.file("log"));
    EXPECT_NE(slurp(dir.file("log")).find("image 4 not oriented"), std::string::npos);
    std::vector<cv::String> names;
    std::vector<rs::BlockImage> images;
    std::vector<int> ids, rays;
    cv::Mat points;
    rs::BlockReport report;
    rs::readBlockResult(out, names, images, ids, points, rays, report);
    ASSERT_EQ(images.size(), 5u);
    EXPECT_FALSE(images[4].oriented);
    EXPECT_FALSE(images[4].reason.empty());
    EXPECT_EQ(report.unoriented, std::vector<int>{4});
    EXPECT_EQ(report.datum, rs::BLOCK_DATUM_MODEL);
#endif
}

TEST(BlockIoCli, RealCalibrationBlockEndToEnd)
{
#ifndef RESECTION_BLOCK_APP
    GTEST_SKIP() << "resection_block not built (RESECTION_BUILD_APPS=OFF)";
#else
    // RESECTION_TEST_DATA_DIR is <repository>/test/data; the shared data sits beside the repository.
    const std::string input = std::string(RESECTION_TEST_DATA_DIR) +
                              "/../../../shared/data/dbat_camcal/camcal_observations.yml";
    if (!fs::exists(input))
        GTEST_SKIP() << "the DBAT calibration block is absent: " << input;
    TempDir dir;
    const std::string out = dir.file("camcal_result.yml"), colmap = dir.file("colmap");
    const int rc =
        runApp("'" + input + "' '" + out + "' --colmap '" + colmap + "' --quiet", dir.file("log"));
    ASSERT_TRUE(rc == 0 || rc == 1) << rc << ": " << slurp(dir.file("log"));
    Block b;
    rs::BlockOptions options;
    rs::readBlock(input, b.observations, b.cameras, b.control, b.names, options);
    std::vector<cv::String> names;
    std::vector<int> rays;
    cv::Mat points;
    rs::BlockReport report;
    rs::readBlockResult(out, names, b.images, b.ids, points, rays, report);
    EXPECT_EQ(names, b.names);
    ASSERT_EQ(b.images.size(), 21u);
    b.points = points;
    checkColmap(colmap, b, report.inlierThreshold, 0);
    int oriented = 0;
    for (const rs::BlockImage& im : b.images)
        oriented += im.oriented;
    std::printf(
        "[ stats    ] DBAT camcal: %d of 21 photographs oriented, %d points, image RMS "
        "%.3f px, datum %s\n",
        oriented, points.rows, report.imageRms,
        report.datum == rs::BLOCK_DATUM_CONTROL ? "control" : "model");
    EXPECT_EQ(rc, oriented == 21 ? 0 : 1);
#endif
}

}  // namespace
