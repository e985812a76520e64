// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The functions of the bundle adjustment (bundle.hpp, bundle_io.hpp), bound as module.cpp and module_block.cpp
// bind the others: each overload converts its arguments in C++ declaration order (as cv2 does),
// calls the C++ function without the GIL and stores its outputs by name; the order of the
// returned tuple and the Python argument order come from the generated tables. The structs
// (InteriorOrientation, BundleOptions, BundleImage, BundleReport) are bound in module.cpp with
// the others, and the enum constants (INTERIOR_*, BUNDLE_DATUM_*, BUNDLE_LOSS_*, BUNDLE_SOLVER_*)
// come from the generated table.
#include <opencv2/core.hpp>
#include <opencv2/resection.hpp>

#include <vector>

#include "call.hpp"
#include "convert.hpp"

namespace rs = cv::resection;

namespace resection_py {

namespace {

const char* const kBlockCamera = "cv::resection::BlockCamera";
const char* const kInterior = "cv::resection::InteriorOrientation";
const char* const kBundleOptions = "cv::resection::BundleOptions";
const char* const kBundleReport = "cv::resection::BundleReport";

}  // namespace

void addBundleImpls(ImplMap& f)
{
    f["interiorFromBlockCamera"] = {[](Call& c) {
        auto camera = c.obj<rs::BlockCamera>("camera", kBlockCamera);
        rs::InteriorOrientation io = callCv([&] { return rs::interiorFromBlockCamera(camera); });
        c.set("retval", py::cast(io));
    }};
    f["interiorToOpenCV"] = {[](Call& c) {
        auto io = c.obj<rs::InteriorOrientation>("io", kInterior);
        OutMat cameraMatrix = c.out("cameraMatrix"), distCoeffs = c.out("distCoeffs");
        double r =
            callCv([&] { return rs::interiorToOpenCV(io, cameraMatrix.mat, distCoeffs.mat); });
        c.set("retval", py::float_(r));
        RS_SET_OUT(c, cameraMatrix);
        RS_SET_OUT(c, distCoeffs);
    }};
    f["interiorFromOpenCV"] = {[](Call& c) {
        cv::Mat K = c.in("cameraMatrix"), d = c.in("distCoeffs");
        cv::Size imageSize = toSize(c.arg("imageSize"), "imageSize", cv::Size());
        cv::Matx21d p = toMatx(c.arg("pixelSize"), "pixelSize", cv::Matx21d());
        cv::Vec2d pixelSize(p.val);
        rs::InteriorOrientation io;
        double r = callCv([&] { return rs::interiorFromOpenCV(K, d, imageSize, pixelSize, io); });
        c.set("retval", py::float_(r));
        c.set("io", py::cast(io));
    }};
    f["adjustBundle"] = {[](Call& c) {
        cv::Mat obs = c.in("observations");
        std::vector<rs::InteriorOrientation> cameras =
            c.structs<rs::InteriorOrientation>("cameras");
        cv::Mat control = c.in("controlPoints");
        std::vector<rs::BlockImage> approximations = c.structs<rs::BlockImage>("approximations");
        cv::Mat ids = c.in("pointIds"), points = c.in("points");
        OutMat adjustedPointIds = c.out("adjustedPointIds"),
               adjustedPoints = c.out("adjustedPoints"), pointSigmas = c.out("pointSigmas");
        auto options = c.obj<rs::BundleOptions>("options", kBundleOptions);
        std::vector<rs::InteriorOrientation> calibrated;
        std::vector<rs::BundleImage> images;
        rs::BundleReport report;
        double r = callCv([&] {
            return rs::adjustBundle(obs, cameras, control, approximations, ids, points, calibrated,
                                    images, adjustedPointIds.mat, adjustedPoints.mat,
                                    pointSigmas.mat, report, options);
        });
        c.set("retval", py::float_(r));
        c.set("calibrated", structsToTuple(calibrated));
        c.set("images", structsToTuple(images));
        RS_SET_OUT(c, adjustedPointIds);
        RS_SET_OUT(c, adjustedPoints);
        RS_SET_OUT(c, pointSigmas);
        c.set("report", py::cast(report));
    }};
    f["writeBundleResult"] = {[](Call& c) {
        std::string filename = c.str("filename");
        std::vector<cv::String> names = c.strings("imageNames");
        std::vector<rs::InteriorOrientation> calibrated =
            c.structs<rs::InteriorOrientation>("calibrated");
        std::vector<rs::BundleImage> images = c.structs<rs::BundleImage>("images");
        cv::Mat ids = c.in("pointIds"), points = c.in("points"), sigmas = c.in("pointSigmas");
        auto report = c.obj<rs::BundleReport>("report", kBundleReport);
        callCv([&] {
            rs::writeBundleResult(filename, names, calibrated, images, ids, points, sigmas, report);
        });
    }};
    f["writeBundleColmap"] = {[](Call& c) {
        std::string directory = c.str("directory");
        cv::Mat obs = c.in("observations");
        std::vector<rs::InteriorOrientation> calibrated =
            c.structs<rs::InteriorOrientation>("calibrated");
        std::vector<cv::String> names = c.strings("imageNames");
        std::vector<rs::BundleImage> images = c.structs<rs::BundleImage>("images");
        cv::Mat ids = c.in("pointIds"), points = c.in("points");
        double threshold = c.dbl("inlierThreshold", 0.0);
        callCv([&] {
            rs::writeBundleColmap(directory, obs, calibrated, names, images, ids, points,
                                  threshold);
        });
    }};
}

}  // namespace resection_py
