// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The bindings of twin_p4p.hpp: knownPointDistances, the three intersections (pixels,
// barycentric image coordinates, theodolite directions) and barycentricCoordinates.
#include <opencv2/core.hpp>
#include <opencv2/resection.hpp>

#include "bindings.hpp"
#include "call.hpp"
#include "convert.hpp"

namespace rs = cv::resection;

namespace resection_py {

namespace {

void addKnownPoints(ImplMap& f)
{
    f["knownPointDistances"] = {[](Call& c) {
        cv::Mat P = c.in("knownPoints"), img = c.in("imagePoints"), K = c.in("cameraMatrix"),
                d = c.in("distCoeffs");
        bool refine = c.boolean("refine", true);
        cv::Vec4d r = callCv([&] { return rs::knownPointDistances(P, img, K, d, refine); });
        c.set("retval", vecToTuple(r));
    }};
    f["barycentricCoordinates"] = {[](Call& c) {
        cv::Mat pts = c.in("points"), tet = c.in("tetrahedron");
        OutMat lambdas = c.out("lambdas");
        callCv([&] { rs::barycentricCoordinates(pts, tet, lambdas.mat); });
        RS_SET_OUT(c, lambdas);
    }};
}

//! The outputs points3d, quality, residuals of the intersections.
void setIntersection(Call& c, const OutMat& points3d, const OutMat& quality,
                     const OutMat& residuals)
{
    RS_SET_OUT(c, points3d);
    RS_SET_OUT(c, quality);
    RS_SET_OUT(c, residuals);
}

void addIntersections(ImplMap& f)
{
    f["intersectTwinP4P"] = {[](Call& c) {
        cv::Mat P = c.in("knownPoints"), kl = c.in("knownPixelsLeft"),
                kr = c.in("knownPixelsRight"), pl = c.in("pixelsLeft"), pr = c.in("pixelsRight"),
                Kl = c.in("cameraMatrixLeft"), dl = c.in("distCoeffsLeft"),
                Kr = c.in("cameraMatrixRight"), dr = c.in("distCoeffsRight");
        OutMat points3d = c.out("points3d");
        int method = c.i32("method", rs::TWIN_P4P_VIRTUAL_BASIS);
        OutMat quality = c.out("quality"), residuals = c.out("residuals");
        bool refine = c.boolean("refineDistances", true);
        callCv([&] {
            rs::intersectTwinP4P(P, kl, kr, pl, pr, Kl, dl, Kr, dr, points3d.mat, method,
                                 quality.mat, residuals.mat, refine);
        });
        setIntersection(c, points3d, quality, residuals);
    }};
    f["intersectBarycentric"] = {[](Call& c) {
        cv::Mat P = c.in("knownPoints"), kl = c.in("knownImageLeft"), kr = c.in("knownImageRight"),
                il = c.in("imageLeft"), ir = c.in("imageRight");
        double fl = c.dbl("principalDistanceLeft"), fr = c.dbl("principalDistanceRight");
        OutMat points3d = c.out("points3d");
        int method = c.i32("method", rs::TWIN_P4P_VIRTUAL_BASIS);
        OutMat quality = c.out("quality"), residuals = c.out("residuals");
        cv::Mat dl = c.in("distancesLeft"), dr = c.in("distancesRight");
        bool refine = c.boolean("refineDistances", true);
        callCv([&] {
            rs::intersectBarycentric(P, kl, kr, il, ir, fl, fr, points3d.mat, method, quality.mat,
                                     residuals.mat, dl, dr, refine);
        });
        setIntersection(c, points3d, quality, residuals);
    }};
    f["intersectTwinP4PTheodolite"] = {[](Call& c) {
        cv::Mat P = c.in("knownPoints"), kl = c.in("knownDirectionsLeft"),
                kr = c.in("knownDirectionsRight"), dl = c.in("directionsLeft"),
                dr = c.in("directionsRight");
        OutMat points3d = c.out("points3d");
        int method = c.i32("method", rs::TWIN_P4P_VIRTUAL_BASIS);
        OutMat quality = c.out("quality"), residuals = c.out("residuals");
        bool refine = c.boolean("refineDistances", true);
        callCv([&] {
            rs::intersectTwinP4PTheodolite(P, kl, kr, dl, dr, points3d.mat, method, quality.mat,
                                           residuals.mat, refine);
        });
        setIntersection(c, points3d, quality, residuals);
    }};
}

}  // namespace

void registerTwinP4P(ImplMap& f)
{
    addKnownPoints(f);
    addIntersections(f);
}

}  // namespace resection_py
