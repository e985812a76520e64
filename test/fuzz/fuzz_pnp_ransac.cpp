// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Generators of pnp_ransac.hpp: both overloads of solvePnPRansac.
#include "fuzz_entries.hpp"

namespace rfuzz {

namespace r = cv::resection;

namespace {

//! 4-22 (most), 30-100, 120-370, 400-1000, and the bad counts 0, 1, 3.
const int kRansacCounts[16] = {-4, -4, -4, -4, -4, -4, 12, 20, 50, -30, -120, -400, 0, 3, 1, 4};

//! Everything solvePnPRansac needs, built from the tape.
struct PnPCase
{
    InputArg obj, img, K, dist;
    r::RansacParams params;
    int n = 0;
};

void buildCase(Tape& t, Call& c, PnPCase& p)
{
    const int n = pickCount(t, kRansacCounts, 12);
    cv::Matx33d Kp;
    const cv::Matx33d K = pickCamera(t, c, "K", Kp);
    std::vector<double> distProject;
    pickDistortion(t, c, "dist", distProject, p.dist);
    const Scene s = makeScene(t, c, n, 1, &Kp, &distProject);
    std::vector<double> obj = s.objectCoords(), img = s.pixelCoords(0);
    injectSpecials(t, c, obj, "obj");
    injectSpecials(t, c, img, "img");
    maybeMismatch(t, c, img, 2);
    p.obj = pointsArg(t, c, "objectPoints", obj, 3);
    p.img = pointsArg(t, c, "imagePoints", img, 2);
    p.K = cameraArg(t, c, "cameraMatrix", K);
    classifyCounts(c, p.obj, p.img, 4, 1 << 30);
    markSlopes(c, p.img, p.K, p.dist, "imagePoints");
    p.params = pickRansacParams(t, c);
    p.n = p.obj.count;
}

//! solvePnPRansac documents: fewer than 4 points, mismatched sizes, NaN/Inf, threshold <= 0,
//! confidence outside (0, 1), maxIterations <= 0 (and the layouts and types of its inputs).
const unsigned kPnPThrows = kBadInputs | BAD_COUNT | BAD_MISMATCH | BAD_PARAM;

//! The checks of a normal return; returns the number of inliers (-1 if unknown).
int checkPnP(Call& c, bool ok, OutputArg& rvec, OutputArg& tvec, OutputArg& inliers, int n)
{
    c.setPositive(ok);
    c.expectRejected(kPnPThrows);
    const std::vector<cv::Mat> rv = rvec.check(c, ok), tv = tvec.check(c, ok);
    const std::vector<cv::Mat> in = inliers.check(c, ok);
    if (!ok)
    {
        for (const OutputArg* o : {&rvec, &tvec, &inliers})
            c.contract(o->fixedSize() || o->empty(), "an output is not empty after false");
        return -1;
    }
    for (const std::vector<cv::Mat>* v : {&rv, &tv})
        if (v->size() == 1)
            c.contract((*v)[0].total() == 3,
                       "rvec/tvec with " + std::to_string((*v)[0].total()) + " elements");
    return inliers.none() ? -1 : checkInliers(c, in, n, 4);
}

}  // namespace

void fuzzSolvePnPRansac(Tape& t, Call& c)
{
    PnPCase p;
    buildCase(t, c, p);
    OutputArg rvec(t, c, "rvec", 3, 1), tvec(t, c, "tvec", 3, 1);
    OutputArg inliers(t, c, "inliers", std::max(p.n, 0), 1, true);
    bool ok = false;
    if (!c.run([&] {
            ok = r::solvePnPRansac(p.obj.in(), p.img.in(), p.K.in(), p.dist.in(), rvec.out(),
                                   tvec.out(), inliers.out(), p.params);
        }))
        return;
    checkPnP(c, ok, rvec, tvec, inliers, p.n);
}

void fuzzSolvePnPRansacReport(Tape& t, Call& c)
{
    PnPCase p;
    buildCase(t, c, p);
    OutputArg rvec(t, c, "rvec", 3, 1), tvec(t, c, "tvec", 3, 1);
    OutputArg inliers(t, c, "inliers", std::max(p.n, 0), 1, true);
    r::RansacReport report;
    report.rmsError = -7;
    bool ok = false;
    if (!c.run([&] {
            ok = r::solvePnPRansac(p.obj.in(), p.img.in(), p.K.in(), p.dist.in(), rvec.out(),
                                   tvec.out(), inliers.out(), p.params, report);
        }))
        return;
    const int count = checkPnP(c, ok, rvec, tvec, inliers, p.n);
    checkRansacReport(c, report, ok, count);
}

}  // namespace rfuzz
