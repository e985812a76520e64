// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The COLMAP text model (block_io.hpp) parses back (block_io_checks.hpp) with consistent ids,
// quaternions giving the input R back, centres -R^T t, ERROR = RMS of cv::projectPoints per track.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "block_io_checks.hpp"
#include "opencv2/resection/block.hpp"
#include "opencv2/resection/block_io.hpp"

namespace {

using namespace blockiotest;

// ---- the COLMAP model --------------------------------------------------------------------------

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

}  // namespace
