// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The command-line program resection_block end to end on a synthetic block (truth known) and on the
// real DBAT calibration block (../shared/data/dbat_camcal, skipped when absent).
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "block_io_checks.hpp"
#include "opencv2/resection/block.hpp"
#include "opencv2/resection/block_io.hpp"

namespace {

using namespace blockiotest;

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
