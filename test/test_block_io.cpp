// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Block files (opencv2/resection/block_io.hpp, doc/block_io.md): the block file round trips through
// YAML and JSON; bad files are rejected naming the file, the key and the value.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "block_io_checks.hpp"
#include "opencv2/resection/angles.hpp"
#include "opencv2/resection/block.hpp"
#include "opencv2/resection/block_io.hpp"

namespace {

using namespace blockiotest;

// ---- fixtures -----------------------------------------------------------------------------------

int countOf(const std::string& text, const std::string& needle)
{
    int n = 0;
    for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1))
        ++n;
    return n;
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

}  // namespace
