// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The bindings of p3p.hpp: ExteriorOrientation and P3PParams; spaceResection and solveP3P (both
// overloads), the Pope and rvec/tvec conversions, the critical curve.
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

const char* const kExteriorOrientation = "cv::resection::ExteriorOrientation";
const char* const kP3PParams = "cv::resection::P3PParams";

void bindStructs(py::module_& m)
{
    bindStruct<rs::ExteriorOrientation>(m, "ExteriorOrientation")
        .vec("station", &rs::ExteriorOrientation::station)
        .matx("R", &rs::ExteriorOrientation::R)
        .vec("pope", &rs::ExteriorOrientation::pope)
        .dbl("n", &rs::ExteriorOrientation::n)
        .dbl("fourthPointError", &rs::ExteriorOrientation::fourthPointError)
        .dbl("conditioning", &rs::ExteriorOrientation::conditioning)
        .boolean("approximate", &rs::ExteriorOrientation::approximate)
        .dbl("rayError", &rs::ExteriorOrientation::rayError)
        .finish();

    bindStruct<rs::P3PParams>(m, "P3PParams")
        .boolean("approximate", &rs::P3PParams::approximate)
        .dbl("maxRayError", &rs::P3PParams::maxRayError)
        .finish();
}

void addSolvers(ImplMap& f)
{
    f["spaceResection"] = {
        [](Call& c) {
            cv::Mat obj = c.in("objectPoints"), img = c.in("imageCoordinates");
            double pd = c.dbl("principalDistance");
            std::vector<rs::ExteriorOrientation> sol;
            int r = callCv([&] { return rs::spaceResection(obj, img, pd, sol); });
            c.set("retval", py::int_(r));
            c.set("solutions", structsToTuple(sol));
        },
        [](Call& c) {
            cv::Mat obj = c.in("objectPoints"), img = c.in("imageCoordinates");
            double pd = c.dbl("principalDistance");
            auto params = c.obj<rs::P3PParams>("params", kP3PParams);
            std::vector<rs::ExteriorOrientation> sol;
            int r = callCv([&] { return rs::spaceResection(obj, img, pd, params, sol); });
            c.set("retval", py::int_(r));
            c.set("solutions", structsToTuple(sol));
        }};
    f["solveP3P"] = {
        [](Call& c) {
            cv::Mat obj = c.in("objectPoints"), img = c.in("imagePoints"), K = c.in("cameraMatrix"),
                    d = c.in("distCoeffs");
            OutMats rvecs = c.outs("rvecs"), tvecs = c.outs("tvecs");
            int r = callCv([&] { return rs::solveP3P(obj, img, K, d, rvecs.mats, tvecs.mats); });
            c.set("retval", py::int_(r));
            RS_SET_OUT(c, rvecs);
            RS_SET_OUT(c, tvecs);
        },
        [](Call& c) {
            cv::Mat obj = c.in("objectPoints"), img = c.in("imagePoints"), K = c.in("cameraMatrix"),
                    d = c.in("distCoeffs");
            auto params = c.obj<rs::P3PParams>("params", kP3PParams);
            OutMats rvecs = c.outs("rvecs"), tvecs = c.outs("tvecs");
            OutMat conditioning = c.out("conditioning"), approximate = c.out("approximate");
            int r = callCv([&] {
                return rs::solveP3P(obj, img, K, d, params, rvecs.mats, tvecs.mats,
                                    conditioning.mat, approximate.mat);
            });
            c.set("retval", py::int_(r));
            RS_SET_OUT(c, rvecs);
            RS_SET_OUT(c, tvecs);
            RS_SET_OUT(c, conditioning);
            RS_SET_OUT(c, approximate);
        }};
}

void addConversions(ImplMap& f)
{
    f["popeToRotationMatrix"] = {[](Call& c) {
        cv::Matx<double, 4, 1> p = toMatx(c.arg("pope"), "pope", cv::Matx<double, 4, 1>());
        cv::Vec4d pope(p.val);
        cv::Matx33d R = callCv([&] { return rs::popeToRotationMatrix(pope); });
        c.set("retval", matxToPy(R));
    }};
    f["rotationMatrixToPope"] = {[](Call& c) {
        cv::Matx33d R = toMatx(c.arg("R"), "R", cv::Matx33d());
        cv::Vec4d p = callCv([&] { return rs::rotationMatrixToPope(R); });
        c.set("retval", vecToTuple(p));
    }};
    f["exteriorOrientationToRvecTvec"] = {[](Call& c) {
        auto eo = c.obj<rs::ExteriorOrientation>("eo", kExteriorOrientation);
        OutMat rvec = c.out("rvec"), tvec = c.out("tvec");
        callCv([&] { rs::exteriorOrientationToRvecTvec(eo, rvec.mat, tvec.mat); });
        RS_SET_OUT(c, rvec);
        RS_SET_OUT(c, tvec);
    }};
    f["exteriorOrientationFromRvecTvec"] = {[](Call& c) {
        cv::Mat rvec = c.in("rvec"), tvec = c.in("tvec");
        auto eo = callCv([&] { return rs::exteriorOrientationFromRvecTvec(rvec, tvec); });
        c.set("retval", py::cast(eo));
    }};
}

void addCriticalCurve(ImplMap& f)
{
    f["criticalConic"] = {[](Call& c) {
        auto a = c.obj<rs::ExteriorOrientation>("first", kExteriorOrientation);
        auto b = c.obj<rs::ExteriorOrientation>("second", kExteriorOrientation);
        double pd = c.dbl("principalDistance");
        cv::Matx33d C = callCv([&] { return rs::criticalConic(a, b, pd); });
        c.set("retval", matxToPy(C));
    }};
    f["criticalCurveAngle"] = {[](Call& c) {
        auto a = c.obj<rs::ExteriorOrientation>("first", kExteriorOrientation);
        auto b = c.obj<rs::ExteriorOrientation>("second", kExteriorOrientation);
        cv::Point2d p = c.point("imagePoint");
        double pd = c.dbl("principalDistance");
        double r = callCv([&] { return rs::criticalCurveAngle(a, b, p, pd); });
        c.set("retval", py::float_(r));
    }};
    f["criticalConicPixels"] = {[](Call& c) {
        cv::Mat r1 = c.in("rvec1"), t1 = c.in("tvec1"), r2 = c.in("rvec2"), t2 = c.in("tvec2"),
                K = c.in("cameraMatrix");
        cv::Matx33d C = callCv([&] { return rs::criticalConicPixels(r1, t1, r2, t2, K); });
        c.set("retval", matxToPy(C));
    }};
    f["criticalCurveAnglePixels"] = {[](Call& c) {
        cv::Mat r1 = c.in("rvec1"), t1 = c.in("tvec1"), r2 = c.in("rvec2"), t2 = c.in("tvec2"),
                K = c.in("cameraMatrix"), d = c.in("distCoeffs");
        cv::Point2d p = c.point("imagePoint");
        double r = callCv([&] { return rs::criticalCurveAnglePixels(r1, t1, r2, t2, K, d, p); });
        c.set("retval", py::float_(r));
    }};
}

}  // namespace

void registerP3P(py::module_& m, ImplMap& f)
{
    bindStructs(m);
    addSolvers(f);
    addConversions(f);
    addCriticalCurve(f);
}

}  // namespace resection_py
