// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The bindings of relative_orientation.hpp: its parameter, result and report structs; the
// eight-point solvers (pixels with or without the report, image coordinates), the RANSAC
// estimation findRelativeOrientation (both overloads) and the R/t and angle conversions.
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

const char* const kParams = "cv::resection::RelativeOrientationParams";

void bindStructs(py::module_& m)
{
    bindStruct<rs::RelativeOrientationParams>(m, "RelativeOrientationParams")
        .dbl("yParallaxThreshold", &rs::RelativeOrientationParams::yParallaxThreshold)
        .boolean("hartleyNormalization", &rs::RelativeOrientationParams::hartleyNormalization)
        .boolean("svd", &rs::RelativeOrientationParams::svd)
        .i32("residual", &rs::RelativeOrientationParams::residual)
        .i32("selection", &rs::RelativeOrientationParams::selection)
        .boolean("refine", &rs::RelativeOrientationParams::refine)
        .i32("maxIterations", &rs::RelativeOrientationParams::maxIterations)
        .dbl("consistencyTolerance", &rs::RelativeOrientationParams::consistencyTolerance)
        .finish();

    bindStruct<rs::RelativeOrientation>(m, "RelativeOrientation")
        .dbl("phi1", &rs::RelativeOrientation::phi1)
        .dbl("kappa1", &rs::RelativeOrientation::kappa1)
        .dbl("omega2", &rs::RelativeOrientation::omega2)
        .dbl("phi2", &rs::RelativeOrientation::phi2)
        .dbl("kappa2", &rs::RelativeOrientation::kappa2)
        .matx("m", &rs::RelativeOrientation::m)
        .matx("n", &rs::RelativeOrientation::n)
        .vec("baseDirection", &rs::RelativeOrientation::baseDirection)
        .dbl("yParallaxRms", &rs::RelativeOrientation::yParallaxRms)
        .dbl("rmsError", &rs::RelativeOrientation::rmsError)
        .i32("candidates", &rs::RelativeOrientation::candidates)
        .i32("eigenvectorIndex", &rs::RelativeOrientation::eigenvectorIndex)
        .dbl("eigenvalue", &rs::RelativeOrientation::eigenvalue)
        .i32("rankDeficiency", &rs::RelativeOrientation::rankDeficiency)
        .i32("pointsInFront", &rs::RelativeOrientation::pointsInFront)
        .vecd("approximation", &rs::RelativeOrientation::approximation)
        .finish();

    bindStruct<rs::RelativeOrientationReport>(m, "RelativeOrientationReport")
        .vecd("eigenvalues", &rs::RelativeOrientationReport::eigenvalues)
        .dbl("threshold", &rs::RelativeOrientationReport::threshold)
        .structs("approximations", &rs::RelativeOrientationReport::approximations)
        .veci("approximationSolution", &rs::RelativeOrientationReport::approximationSolution)
        .finish();
}

void addSolvers(ImplMap& f)
{
    // relativeOrientation and the report overload, CV_EXPORTS_AS(relativeOrientationWithReport)
    auto solve = [](Call& c, bool withReport) {
        cv::Mat p1 = c.in("points1"), p2 = c.in("points2"), K1 = c.in("cameraMatrix1"),
                d1 = c.in("distCoeffs1"), K2 = c.in("cameraMatrix2"), d2 = c.in("distCoeffs2");
        auto params = c.obj<rs::RelativeOrientationParams>("params", kParams);
        std::vector<rs::RelativeOrientation> sol;
        rs::RelativeOrientationReport report;
        int r = callCv([&] {
            if (withReport)
                return rs::relativeOrientation(p1, p2, K1, d1, K2, d2, sol, params, report);
            return rs::relativeOrientation(p1, p2, K1, d1, K2, d2, sol, params);
        });
        c.set("retval", py::int_(r));
        c.set("solutions", structsToTuple(sol));
        if (withReport)
            c.set("report", py::cast(report));
    };
    f["relativeOrientation"] = {[solve](Call& c) { solve(c, false); }};
    f["relativeOrientationWithReport"] = {[solve](Call& c) { solve(c, true); }};
    f["relativeOrientationPhotogrammetric"] = {[](Call& c) {
        cv::Mat i1 = c.in("imageCoordinates1"), i2 = c.in("imageCoordinates2");
        double pd = c.dbl("principalDistance");
        auto params = c.obj<rs::RelativeOrientationParams>("params", kParams);
        std::vector<rs::RelativeOrientation> sol;
        rs::RelativeOrientationReport report;
        int r = callCv([&] {
            return rs::relativeOrientationPhotogrammetric(i1, i2, pd, sol, params, report);
        });
        c.set("retval", py::int_(r));
        c.set("solutions", structsToTuple(sol));
        c.set("report", py::cast(report));
    }};
}

void addFindRelativeOrientation(ImplMap& f)
{
    auto findRO = [](Call& c, bool withReport) {
        cv::Mat p1 = c.in("points1"), p2 = c.in("points2"), K1 = c.in("cameraMatrix1"),
                d1 = c.in("distCoeffs1"), K2 = c.in("cameraMatrix2"), d2 = c.in("distCoeffs2");
        OutMat R = c.out("R"), t = c.out("t"), inliers = c.out("inliers");
        auto params = c.obj<rs::RansacParams>("params", "cv::resection::RansacParams");
        auto roParams = c.obj<rs::RelativeOrientationParams>("roParams", kParams);
        rs::RelativeOrientation orientation;
        rs::RansacReport report;
        bool r = callCv([&] {
            if (withReport)
                return rs::findRelativeOrientation(p1, p2, K1, d1, K2, d2, R.mat, t.mat,
                                                   orientation, inliers.mat, params, roParams,
                                                   report);
            return rs::findRelativeOrientation(p1, p2, K1, d1, K2, d2, R.mat, t.mat, orientation,
                                               inliers.mat, params, roParams);
        });
        c.set("retval", py::bool_(r));
        RS_SET_OUT(c, R);
        RS_SET_OUT(c, t);
        c.set("orientation", py::cast(orientation));
        RS_SET_OUT(c, inliers);
        if (withReport)
            c.set("report", py::cast(report));
    };
    f["findRelativeOrientation"] = {[findRO](Call& c) { findRO(c, false); },
                                    [findRO](Call& c) { findRO(c, true); }};
}

void addConversions(ImplMap& f)
{
    f["relativeOrientationToRt"] = {[](Call& c) {
        auto o =
            c.obj<rs::RelativeOrientation>("orientation", "cv::resection::RelativeOrientation");
        OutMat R = c.out("R"), t = c.out("t");
        callCv([&] { rs::relativeOrientationToRt(o, R.mat, t.mat); });
        RS_SET_OUT(c, R);
        RS_SET_OUT(c, t);
    }};
    f["relativeOrientationFromRt"] = {[](Call& c) {
        cv::Mat R = c.in("R"), t = c.in("t");
        auto o = callCv([&] { return rs::relativeOrientationFromRt(R, t); });
        c.set("retval", py::cast(o));
    }};
    f["relativeOrientationFromAngles"] = {[](Call& c) {
        double a = c.dbl("phi1"), b = c.dbl("kappa1"), o = c.dbl("omega2"), p = c.dbl("phi2"),
               k = c.dbl("kappa2");
        auto r = callCv([&] { return rs::relativeOrientationFromAngles(a, b, o, p, k); });
        c.set("retval", py::cast(r));
    }};
}

}  // namespace

void registerRelativeOrientation(py::module_& m, ImplMap& f)
{
    bindStructs(m);
    addSolvers(f);
    addFindRelativeOrientation(f);
    addConversions(f);
}

}  // namespace resection_py
