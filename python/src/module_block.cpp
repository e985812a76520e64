// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The functions of the block stage (absolute_orientation.hpp, angles.hpp, block.hpp, block_io.hpp), bound as
// module.cpp binds the others: each overload converts its arguments in C++ declaration order (as
// cv2 does), calls the C++ function without the GIL and stores its outputs by name; the order of
// the returned tuple and the Python argument order come from the generated tables.
#include <opencv2/core.hpp>
#include <opencv2/resection.hpp>

#include <vector>

#include "call.hpp"
#include "convert.hpp"

namespace rs = cv::resection;

namespace resection_py {

namespace {

const char* const kRansacParams = "cv::resection::RansacParams";
const char* const kBlockOptions = "cv::resection::BlockOptions";
const char* const kBlockReport = "cv::resection::BlockReport";

// The similarity outputs R, t, scale of absolute_orientation.hpp.
void setSimilarity(Call& c, bool ok, const cv::Matx33d& R, const cv::Vec3d& t, double scale)
{
    c.set("retval", py::bool_(ok));
    c.set("R", matxToPy(R));
    c.set("t", vecToTuple(t));
    c.set("scale", py::float_(scale));
}

void addAbsolute(ImplMap& f)
{
    f["estimateSimilarity3D"] = {[](Call& c) {
        cv::Mat model = c.in("modelPoints"), object = c.in("objectPoints"),
                weights = c.in("weights");
        int method = c.i32("scaleMethod", rs::SIMILARITY_SCALE_LEAST_SQUARES);
        cv::Matx33d R;
        cv::Vec3d t;
        double scale = 0;
        bool r = callCv(
            [&] { return rs::estimateSimilarity3D(model, object, R, t, scale, weights, method); });
        setSimilarity(c, r, R, t, scale);
    }};
    // the report overload, CV_EXPORTS_AS(estimateSimilarity3DWithReport) in the header
    f["estimateSimilarity3DWithReport"] = {[](Call& c) {
        cv::Mat model = c.in("modelPoints"), object = c.in("objectPoints"),
                weights = c.in("weights");
        int method = c.i32("scaleMethod");
        cv::Matx33d R;
        cv::Vec3d t;
        double scale = 0;
        rs::SimilarityReport report;
        bool r = callCv([&] {
            return rs::estimateSimilarity3D(model, object, R, t, scale, weights, method, report);
        });
        setSimilarity(c, r, R, t, scale);
        c.set("report", py::cast(report));
    }};
    auto ransac = [](Call& c, bool withReports) {
        cv::Mat model = c.in("modelPoints"), object = c.in("objectPoints");
        OutMat inliers = c.out("inliers");
        auto params = c.obj<rs::RansacParams>("params", kRansacParams);
        int method = c.i32("scaleMethod", rs::SIMILARITY_SCALE_LEAST_SQUARES);
        cv::Matx33d R;
        cv::Vec3d t;
        double scale = 0;
        rs::SimilarityReport report;
        rs::RansacReport ransacReport;
        bool r = callCv([&] {
            if (withReports)
                return rs::estimateSimilarity3DRansac(model, object, R, t, scale, inliers.mat,
                                                      params, method, report, ransacReport);
            return rs::estimateSimilarity3DRansac(model, object, R, t, scale, inliers.mat, params,
                                                  method);
        });
        setSimilarity(c, r, R, t, scale);
        RS_SET_OUT(c, inliers);
        if (withReports)
        {
            c.set("report", py::cast(report));
            c.set("ransacReport", py::cast(ransacReport));
        }
    };
    f["estimateSimilarity3DRansac"] = {[ransac](Call& c) { ransac(c, false); },
                                       [ransac](Call& c) { ransac(c, true); }};
}

void addAngles(ImplMap& f)
{
    auto toAngles = [](Call& c, bool opencv) {
        cv::Mat M = c.in(opencv ? "R" : "M");
        int order = c.i32("order", rs::ANGLE_ORDER_ADAPTIVE);
        cv::Vec3d angles;
        int r = callCv([&] {
            return opencv ? rs::rotationToAnglesCv(M, angles, order)
                          : rs::rotationToAngles(M, angles, order);
        });
        c.set("retval", py::int_(r));
        c.set("angles", vecToTuple(angles));
    };
    auto toRotation = [](Call& c, bool opencv) {
        cv::Matx31d a = toMatx(c.arg("angles"), "angles", cv::Matx31d());
        cv::Vec3d angles(a.val);
        int order = c.i32("order");
        cv::Matx33d R = callCv([&] {
            return opencv ? rs::anglesToRotationCv(angles, order)
                          : rs::anglesToRotation(angles, order);
        });
        c.set("retval", matxToPy(R));
    };
    f["rotationToAngles"] = {[toAngles](Call& c) { toAngles(c, false); }};
    f["rotationToAnglesCv"] = {[toAngles](Call& c) { toAngles(c, true); }};
    f["anglesToRotation"] = {[toRotation](Call& c) { toRotation(c, false); }};
    f["anglesToRotationCv"] = {[toRotation](Call& c) { toRotation(c, true); }};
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

void addBlockStageImpls(ImplMap& f)
{
    addAbsolute(f);
    addAngles(f);
    addBlock(f);
    addBlockIo(f);
}

}  // namespace resection_py
