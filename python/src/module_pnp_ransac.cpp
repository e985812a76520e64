// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The bindings of ransac.hpp (RansacParams, RansacReport) and pnp_ransac.hpp (solvePnPRansac,
// both overloads).
#include <opencv2/core.hpp>
#include <opencv2/resection.hpp>

#include "bindings.hpp"
#include "call.hpp"
#include "convert.hpp"
#include "structs.hpp"

namespace rs = cv::resection;

namespace resection_py {

namespace {

void bindStructs(py::module_& m)
{
    bindStruct<rs::RansacParams>(m, "RansacParams")
        .dbl("threshold", &rs::RansacParams::threshold)
        .dbl("confidence", &rs::RansacParams::confidence)
        .i32("maxIterations", &rs::RansacParams::maxIterations)
        .i64("seed", &rs::RansacParams::seed)
        .i32("score", &rs::RansacParams::score)
        .boolean("localOptimization", &rs::RansacParams::localOptimization)
        .boolean("refine", &rs::RansacParams::refine)
        .boolean("fourthPointCheck", &rs::RansacParams::fourthPointCheck)
        .finish();

    bindStruct<rs::RansacReport>(m, "RansacReport")
        .i32("iterations", &rs::RansacReport::iterations)
        .i32("degenerateSamples", &rs::RansacReport::degenerateSamples)
        .i32("modelsScored", &rs::RansacReport::modelsScored)
        .i32("localOptimizations", &rs::RansacReport::localOptimizations)
        .i32("inlierCount", &rs::RansacReport::inlierCount)
        .dbl("rmsError", &rs::RansacReport::rmsError)
        .boolean("success", &rs::RansacReport::success)
        .i32("stopReason", &rs::RansacReport::stopReason)
        .i32("minimumSupport", &rs::RansacReport::minimumSupport)
        .finish();
}

void addSolvePnPRansac(ImplMap& f)
{
    auto solve = [](Call& c, bool withReport) {
        cv::Mat obj = c.in("objectPoints"), img = c.in("imagePoints"), K = c.in("cameraMatrix"),
                d = c.in("distCoeffs");
        OutMat rvec = c.out("rvec"), tvec = c.out("tvec"), inliers = c.out("inliers");
        auto params = c.obj<rs::RansacParams>("params", "cv::resection::RansacParams");
        rs::RansacReport report;
        bool r = callCv([&] {
            if (withReport)
                return rs::solvePnPRansac(obj, img, K, d, rvec.mat, tvec.mat, inliers.mat, params,
                                          report);
            return rs::solvePnPRansac(obj, img, K, d, rvec.mat, tvec.mat, inliers.mat, params);
        });
        c.set("retval", py::bool_(r));
        RS_SET_OUT(c, rvec);
        RS_SET_OUT(c, tvec);
        RS_SET_OUT(c, inliers);
        if (withReport)
            c.set("report", py::cast(report));
    };
    f["solvePnPRansac"] = {[solve](Call& c) { solve(c, false); },
                           [solve](Call& c) { solve(c, true); }};
}

}  // namespace

void registerPnPRansac(py::module_& m, ImplMap& f)
{
    bindStructs(m);
    addSolvePnPRansac(f);
}

}  // namespace resection_py
