// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Result files (opencv2/resection/block_io.hpp, doc/block_io.md) round trip through YAML and JSON;
// bad results, XML file names and names in matching quotes are refused by name.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "block_io_checks.hpp"
#include "opencv2/resection/block.hpp"
#include "opencv2/resection/block_io.hpp"

namespace {

using namespace blockiotest;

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

// A result file whose matrices were edited is refused naming the key: a `cols` that is not a number
// (which cv::read() takes for INT_MAX) or a row count beyond the data before anything is allocated,
// a NaN or an infinity among the elements of an R (JSON as YAML).
TEST(BlockIo, ResultFileWithDamagedMatricesIsRefusedByKey)
{
    TempDir dir;
    const Block b = makeBlock(3, 7, 6, false);  // 7 x 5 points
    const std::string good = dir.file("good.yml");
    rs::writeBlockResult(good, b.names, b.images, b.ids, b.points, cv::noArray(),
                         rs::BlockReport());
    std::string text = slurp(good), ext = ".yml";
    // readBlockResult() of the text with [at, at + size) replaced by `to`: the message.
    const auto damagedAt = [&](size_t at, size_t size, const std::string& to) {
        std::string t = text;
        t.replace(at, size, to);
        std::ofstream(dir.file("bad" + ext)) << t;
        try
        {
            std::vector<cv::String> names;
            std::vector<rs::BlockImage> images;
            cv::Mat ids, points, rays;
            rs::BlockReport r;
            rs::readBlockResult(dir.file("bad" + ext), names, images, ids, points, rays, r);
        }
        catch (const cv::Exception& e)
        {
            EXPECT_EQ(e.code, cv::Error::StsBadArg);
            return e.msg;
        }
        return std::string("no exception");
    };
    // The same of the nth (from 0) occurrence of `from`.
    const auto damaged = [&](const std::string& from, const std::string& to, size_t nth) {
        size_t at = text.find(from);
        for (size_t k = 0; k < nth && at != std::string::npos; ++k)
            at = text.find(from, at + 1);
        EXPECT_NE(at, std::string::npos) << from;
        return at == std::string::npos ? std::string("not found") : damagedAt(at, from.size(), to);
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
    // The first element of the second image's R replaced by a NaN, an infinity.
    const std::string json = dir.file("good.json");
    rs::writeBlockResult(json, b.names, b.images, b.ids, b.points, cv::noArray(),
                         rs::BlockReport());
    for (const std::string& format : {std::string(".yml"), std::string(".json")})
    {
        text = slurp(format == ".yml" ? good : json), ext = format;
        const size_t data = text.find("data", text.find("IMG_0001.JPG"));
        const size_t first = text.find_first_of("-0123456789", data);
        ASSERT_NE(first, std::string::npos) << format;
        const size_t size = text.find_first_of(", ]", first) - first;
        for (const char* value : {".nan", ".inf", "-.inf"})
        {
            m = damagedAt(first, size, value);
            EXPECT_NE(m.find("'images[1].R'"), std::string::npos)
                << format << " " << value << ": " << m;
            EXPECT_NE(m.find("element 0 is"), std::string::npos) << m;
            EXPECT_NE(m.find("NaN or Inf is not accepted"), std::string::npos) << m;
        }
    }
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

}  // namespace
