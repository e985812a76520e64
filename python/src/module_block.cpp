// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The bindings of block.hpp and block_io.hpp: BlockCamera, BlockOptions, BlockImage, BlockReport;
// orientBlock; the block and result files and the COLMAP model. Each overload converts its
// arguments in C++ declaration order (as cv2 does), calls the C++ function without the GIL and
// stores its outputs by name; the tuple order and the Python argument order are generated.
#include <opencv2/core.hpp>
#include <opencv2/resection.hpp>

#include <vector>

#include "bindings.hpp"
#include "call.hpp"
#include "convert.hpp"
#include "structs.hpp"

namespace rs = cv::resection;

namespace resection_py {

namespace {

const char* const kBlockOptions = "cv::resection::BlockOptions";
const char* const kBlockReport = "cv::resection::BlockReport";

void bindStructs(py::module_& m)
{
    bindStruct<rs::BlockCamera>(m, "BlockCamera")
        .size("imageSize", &rs::BlockCamera::imageSize)
        .vec("pixelSize", &rs::BlockCamera::pixelSize)
        .dbl("principalDistance", &rs::BlockCamera::principalDistance)
        .point("principalPoint", &rs::BlockCamera::principalPoint)
        .finish();

    bindStruct<rs::BlockOptions>(m, "BlockOptions")
        .vec("referencePair", &rs::BlockOptions::referencePair)
        .veci("order", &rs::BlockOptions::order)
        .i32("routes", &rs::BlockOptions::routes)
        .i32("minCommonPoints", &rs::BlockOptions::minCommonPoints)
        .i32("minModelPoints", &rs::BlockOptions::minModelPoints)
        .i32("ransacIterations", &rs::BlockOptions::ransacIterations)
        .dbl("maxConvergenceDeg", &rs::BlockOptions::maxConvergenceDeg)
        .dbl("minIntersectionAngleDeg", &rs::BlockOptions::minIntersectionAngleDeg)
        .dbl("inlierThreshold", &rs::BlockOptions::inlierThreshold)
        .i64("seed", &rs::BlockOptions::seed)
        .i32("refinementRounds", &rs::BlockOptions::refinementRounds)
        .i32("angleOrder", &rs::BlockOptions::angleOrder)
        .boolean("verbose", &rs::BlockOptions::verbose)
        .finish();

    bindStruct<rs::BlockImage>(m, "BlockImage")
        .boolean("oriented", &rs::BlockImage::oriented)
        .matx("R", &rs::BlockImage::R)
        .vec("centre", &rs::BlockImage::centre)
        .vec("angles", &rs::BlockImage::angles)
        .i32("angleOrder", &rs::BlockImage::angleOrder)
        .i32("route", &rs::BlockImage::route)
        .i32("partner", &rs::BlockImage::partner)
        .dbl("rmsError", &rs::BlockImage::rmsError)
        .i32("observations", &rs::BlockImage::observations)
        .i32("inliers", &rs::BlockImage::inliers)
        .str("reason", &rs::BlockImage::reason)
        .finish();

    bindStruct<rs::BlockReport>(m, "BlockReport")
        .i32("datum", &rs::BlockReport::datum)
        .vec("referencePair", &rs::BlockReport::referencePair)
        .veci("order", &rs::BlockReport::order)
        .vecd("connectionRms", &rs::BlockReport::connectionRms)
        .dbl("imageRms", &rs::BlockReport::imageRms)
        .dbl("inlierThreshold", &rs::BlockReport::inlierThreshold)
        .dbl("controlScale", &rs::BlockReport::controlScale)
        .dbl("controlRms", &rs::BlockReport::controlRms)
        .i32("controlPoints", &rs::BlockReport::controlPoints)
        .boolean("controlReflection", &rs::BlockReport::controlReflection)
        .veci("unoriented", &rs::BlockReport::unoriented)
        .veci("unplacedPoints", &rs::BlockReport::unplacedPoints)
        .dbl("seconds", &rs::BlockReport::seconds)
        .finish();
}

void addBlock(ImplMap& f)
{
    f["orientBlock"] = {[](Call& c) {
        cv::Mat obs = c.in("observations");
        std::vector<rs::BlockCamera> cameras = c.structs<rs::BlockCamera>("cameras");
        cv::Mat control = c.in("controlPoints");
        OutMat pointIds = c.out("pointIds"), points = c.out("points"), rays = c.out("rays");
        auto options = c.obj<rs::BlockOptions>("options", kBlockOptions);
        std::vector<rs::BlockImage> images;
        rs::BlockReport report;
        int r = callCv([&] {
            return rs::orientBlock(obs, cameras, control, images, pointIds.mat, points.mat,
                                   rays.mat, report, options);
        });
        c.set("retval", py::int_(r));
        c.set("images", structsToTuple(images));
        RS_SET_OUT(c, pointIds);
        RS_SET_OUT(c, points);
        RS_SET_OUT(c, rays);
        c.set("report", py::cast(report));
    }};
}

void addBlockIo(ImplMap& f)
{
    f["readBlock"] = {[](Call& c) {
        std::string filename = c.str("filename");
        OutMat observations = c.out("observations"), controlPoints = c.out("controlPoints");
        std::vector<rs::BlockCamera> cameras;
        std::vector<cv::String> names;
        rs::BlockOptions options;
        callCv([&] {
            rs::readBlock(filename, observations.mat, cameras, controlPoints.mat, names, options);
        });
        RS_SET_OUT(c, observations);
        c.set("cameras", structsToTuple(cameras));
        RS_SET_OUT(c, controlPoints);
        c.set("imageNames", stringsToTuple(names));
        c.set("options", py::cast(options));
    }};
    f["writeBlock"] = {[](Call& c) {
        std::string filename = c.str("filename");
        cv::Mat obs = c.in("observations");
        std::vector<rs::BlockCamera> cameras = c.structs<rs::BlockCamera>("cameras");
        cv::Mat control = c.in("controlPoints");
        std::vector<cv::String> names = c.strings("imageNames");
        auto options = c.obj<rs::BlockOptions>("options", kBlockOptions);
        callCv([&] { rs::writeBlock(filename, obs, cameras, control, names, options); });
    }};
    f["writeBlockResult"] = {[](Call& c) {
        std::string filename = c.str("filename");
        std::vector<cv::String> names = c.strings("imageNames");
        std::vector<rs::BlockImage> images = c.structs<rs::BlockImage>("images");
        cv::Mat ids = c.in("pointIds"), points = c.in("points"), rays = c.in("rays");
        auto report = c.obj<rs::BlockReport>("report", kBlockReport);
        callCv([&] { rs::writeBlockResult(filename, names, images, ids, points, rays, report); });
    }};
    f["readBlockResult"] = {[](Call& c) {
        std::string filename = c.str("filename");
        OutMat pointIds = c.out("pointIds"), points = c.out("points"), rays = c.out("rays");
        std::vector<cv::String> names;
        std::vector<rs::BlockImage> images;
        rs::BlockReport report;
        callCv([&] {
            rs::readBlockResult(filename, names, images, pointIds.mat, points.mat, rays.mat,
                                report);
        });
        c.set("imageNames", stringsToTuple(names));
        c.set("images", structsToTuple(images));
        RS_SET_OUT(c, pointIds);
        RS_SET_OUT(c, points);
        RS_SET_OUT(c, rays);
        c.set("report", py::cast(report));
    }};
    f["writeColmapModel"] = {[](Call& c) {
        std::string directory = c.str("directory");
        cv::Mat obs = c.in("observations");
        std::vector<rs::BlockCamera> cameras = c.structs<rs::BlockCamera>("cameras");
        std::vector<cv::String> names = c.strings("imageNames");
        std::vector<rs::BlockImage> images = c.structs<rs::BlockImage>("images");
        cv::Mat ids = c.in("pointIds"), points = c.in("points");
        double threshold = c.dbl("inlierThreshold", 0.0);
        callCv([&] {
            rs::writeColmapModel(directory, obs, cameras, names, images, ids, points, threshold);
        });
    }};
}

}  // namespace

void registerBlock(py::module_& m, ImplMap& f)
{
    bindStructs(m);
    addBlock(f);
    addBlockIo(f);
}

}  // namespace resection_py
