// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The bindings of bundle.hpp and bundle_io.hpp: InteriorOrientation, BundleOptions, BundleImage,
// BundleReport; the interior-orientation conversions, adjustBundle and the result files. The enum
// constants (INTERIOR_*, BUNDLE_DATUM_*, BUNDLE_LOSS_*, BUNDLE_SOLVER_*) come from the generated
// table.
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

const char* const kBlockCamera = "cv::resection::BlockCamera";
const char* const kInterior = "cv::resection::InteriorOrientation";
const char* const kBundleOptions = "cv::resection::BundleOptions";
const char* const kBundleReport = "cv::resection::BundleReport";

void bindStructs(py::module_& m)
{
    bindStruct<rs::InteriorOrientation>(m, "InteriorOrientation")
        .size("imageSize", &rs::InteriorOrientation::imageSize)
        .vec("pixelSize", &rs::InteriorOrientation::pixelSize)
        .dbl("c", &rs::InteriorOrientation::c)
        .dbl("x0", &rs::InteriorOrientation::x0)
        .dbl("y0", &rs::InteriorOrientation::y0)
        .dbl("K1", &rs::InteriorOrientation::K1)
        .dbl("K2", &rs::InteriorOrientation::K2)
        .dbl("K3", &rs::InteriorOrientation::K3)
        .dbl("P1", &rs::InteriorOrientation::P1)
        .dbl("P2", &rs::InteriorOrientation::P2)
        .dbl("B1", &rs::InteriorOrientation::B1)
        .dbl("B2", &rs::InteriorOrientation::B2)
        .finish();

    bindStruct<rs::BundleOptions>(m, "BundleOptions")
        .i32("calibrate", &rs::BundleOptions::calibrate)
        .veci("imageCameras", &rs::BundleOptions::imageCameras)
        .i32("datum", &rs::BundleOptions::datum)
        .vec("minimalPoints", &rs::BundleOptions::minimalPoints)
        .dbl("controlSigma", &rs::BundleOptions::controlSigma)
        .dbl("imageSigma", &rs::BundleOptions::imageSigma)
        .i32("loss", &rs::BundleOptions::loss)
        .dbl("lossScale", &rs::BundleOptions::lossScale)
        .dbl("outlierSigmas", &rs::BundleOptions::outlierSigmas)
        .i32("minRays", &rs::BundleOptions::minRays)
        .i32("maxIterations", &rs::BundleOptions::maxIterations)
        .dbl("functionTolerance", &rs::BundleOptions::functionTolerance)
        .i32("linearSolver", &rs::BundleOptions::linearSolver)
        .i32("threads", &rs::BundleOptions::threads)
        .boolean("precisions", &rs::BundleOptions::precisions)
        .dbl("correlationLimit", &rs::BundleOptions::correlationLimit)
        .i32("angleOrder", &rs::BundleOptions::angleOrder)
        .boolean("verbose", &rs::BundleOptions::verbose)
        .finish();

    bindStruct<rs::BundleImage>(m, "BundleImage")
        .boolean("adjusted", &rs::BundleImage::adjusted)
        .i32("camera", &rs::BundleImage::camera)
        .matx("R", &rs::BundleImage::R)
        .vec("centre", &rs::BundleImage::centre)
        .vec("angles", &rs::BundleImage::angles)
        .i32("angleOrder", &rs::BundleImage::angleOrder)
        .vec("anglesSigma", &rs::BundleImage::anglesSigma)
        .vec("centreSigma", &rs::BundleImage::centreSigma)
        .dbl("rmsError", &rs::BundleImage::rmsError)
        .i32("observations", &rs::BundleImage::observations)
        .i32("outliers", &rs::BundleImage::outliers)
        .finish();

    bindStruct<rs::BundleReport>(m, "BundleReport")
        .boolean("converged", &rs::BundleReport::converged)
        .str("message", &rs::BundleReport::message)
        .i32("iterations", &rs::BundleReport::iterations)
        .i32("datum", &rs::BundleReport::datum)
        .str("linearSolver", &rs::BundleReport::linearSolver)
        .dbl("sigma0", &rs::BundleReport::sigma0)
        .dbl("rmsError", &rs::BundleReport::rmsError)
        .dbl("initialRmsError", &rs::BundleReport::initialRmsError)
        .i32("observations", &rs::BundleReport::observations)
        .i32("unknowns", &rs::BundleReport::unknowns)
        .i32("redundancy", &rs::BundleReport::redundancy)
        .structs("cameraSigmas", &rs::BundleReport::cameraSigmas)
        .strs("correlations", &rs::BundleReport::correlations)
        .veci("outliers", &rs::BundleReport::outliers)
        .veci("pointRays", &rs::BundleReport::pointRays)
        .vecd("pointRms", &rs::BundleReport::pointRms)
        .veci("weakPoints", &rs::BundleReport::weakPoints)
        .dbl("controlRms", &rs::BundleReport::controlRms)
        .boolean("precisionsComputed", &rs::BundleReport::precisionsComputed)
        .dbl("seconds", &rs::BundleReport::seconds)
        .finish();
}

void addInterior(ImplMap& f)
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
}

void addAdjustBundle(ImplMap& f)
{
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
}

void addBundleIo(ImplMap& f)
{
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

}  // namespace

void registerBundle(py::module_& m, ImplMap& f)
{
    bindStructs(m);
    addInterior(f);
    addAdjustBundle(f);
    addBundleIo(f);
}

}  // namespace resection_py
