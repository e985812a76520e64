// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The bindings of absolute_orientation.hpp: SimilarityReport; estimateSimilarity3D (with and
// without the report) and estimateSimilarity3DRansac (both overloads).
#include <opencv2/core.hpp>
#include <opencv2/resection.hpp>

#include "bindings.hpp"
#include "call.hpp"
#include "convert.hpp"
#include "structs.hpp"

namespace rs = cv::resection;

namespace resection_py {

namespace {

const char* const kRansacParams = "cv::resection::RansacParams";

// The similarity outputs R, t, scale of absolute_orientation.hpp.
void setSimilarity(Call& c, bool ok, const cv::Matx33d& R, const cv::Vec3d& t, double scale)
{
    c.set("retval", py::bool_(ok));
    c.set("R", matxToPy(R));
    c.set("t", vecToTuple(t));
    c.set("scale", py::float_(scale));
}

void addSimilarity(ImplMap& f)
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

}  // namespace

void registerAbsoluteOrientation(py::module_& m, ImplMap& f)
{
    bindStruct<rs::SimilarityReport>(m, "SimilarityReport")
        .dbl("rmsError", &rs::SimilarityReport::rmsError)
        .boolean("reflection", &rs::SimilarityReport::reflection)
        .dbl("reflectionRmsError", &rs::SimilarityReport::reflectionRmsError)
        .vecd("residuals", &rs::SimilarityReport::residuals)
        .finish();
    addSimilarity(f);
}

}  // namespace resection_py
