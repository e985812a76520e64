// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// orientBlock on the blocks of fuzz_block.cpp and the checks of its results: the photographs, the
// report, the points, and for clean noise-free blocks the relative geometry of the truth.
#include <algorithm>
#include <cmath>

#include "fuzz_block.hpp"

namespace rfuzz {

namespace r = cv::resection;

namespace {

const cv::Matx33d kF(1, 0, 0, 0, -1, 0, 0, 0, -1);

const unsigned kBlockThrows = kBadInputs | BAD_COUNT | BAD_MISMATCH | BAD_PARAM | BAD_ENUM;

//! One photograph's result.
void checkImage(Call& c, const BlockCase& b, const r::BlockImage& im, int i, int observed)
{
    const std::string name = "images[" + std::to_string(i) + "]";
    c.contract(im.observations == observed,
               name + ".observations = " + std::to_string(im.observations) + ", rows " +
                   std::to_string(observed));
    if (!im.oriented)
    {
        c.contract(im.R == cv::Matx33d::zeros() && im.centre == cv::Vec3d(0, 0, 0) &&
                       im.angles == cv::Vec3d(0, 0, 0),
                   name + " not oriented but R, centre, angles not zero");
        c.contract(!im.reason.empty(), name + " not oriented without a reason");
        c.contract(im.route == r::BLOCK_ROUTE_NONE,
                   name + " not oriented with route " + std::to_string(im.route));
        return;
    }
    if (!c.finite(name + ".R", im.R.val, 9) || !c.finite(name + ".centre", im.centre.val, 3) ||
        !c.finite(name + ".angles", im.angles.val, 3) || !c.finite(name + ".rmsError", im.rmsError))
        return;
    c.contract(isRotation(im.R.val, 1e-9), name + ".R is not a rotation");
    c.contract(im.reason.empty(), name + " oriented with reason '" + im.reason + "'");
    c.contract(im.route >= 1 && im.route <= 3, name + ".route = " + std::to_string(im.route));
    c.contract(im.inliers >= 0 && im.inliers <= im.observations,
               name + ".inliers = " + std::to_string(im.inliers));
    c.contract(im.rmsError >= 0, name + ".rmsError = " + num(im.rmsError));
    const int order = b.options.angleOrder;
    c.contract(im.angleOrder >= 0 && im.angleOrder <= 2 && (order < 0 || im.angleOrder == order),
               name + ".angleOrder = " + std::to_string(im.angleOrder));
    if (im.angleOrder >= 0 && im.angleOrder <= 2)
    {
        // angles of M = R^T F (angles.hpp): R = F M^T.
        const cv::Matx33d R = kF * referenceRotation(im.angles, im.angleOrder).t();
        c.contract(cv::norm(R - im.R, cv::NORM_INF) <= 1e-9,
                   name + ".angles do not give R back: " + num(cv::norm(R - im.R, cv::NORM_INF)));
    }
}

//! Relative geometry against the truth (clean, noise-free blocks in the model datum).
void checkTruth(Call& c, const BlockCase& b, const std::vector<r::BlockImage>& images,
                const r::BlockReport& rep)
{
    const int a = rep.referencePair[0], e = rep.referencePair[1];
    if (a < 0 || e < 0 || a >= b.images || e >= b.images || !images[a].oriented ||
        !images[e].oriented)
        return;
    const double base = cv::norm(images[a].centre - images[e].centre);
    const double base0 = cv::norm(b.C[a] - b.C[e]);
    for (int i = 0; i < b.images; ++i)
    {
        if (!images[i].oriented)
            continue;
        const double d = cv::norm(images[i].centre - images[a].centre) / base;
        const double d0 = cv::norm(b.C[i] - b.C[a]) / base0;
        const double dR =
            cv::norm(images[i].R * images[a].R.t() - b.R[i] * b.R[a].t(), cv::NORM_INF);
        if (std::abs(d - d0) > 1e-4 * (1 + d0) || dR > 1e-4)
        {
            c.find(K_CONTRACT, "noise-free block: photograph " + std::to_string(i) + " (route " +
                                   std::to_string(images[i].route) +
                                   ") off the truth: " + "|C - C_ref| / base " + num(d) + " vs " +
                                   num(d0) + ", relative rotation off by " + num(dR));
            return;
        }
    }
}

void checkReport(Call& c, const BlockCase& b, const std::vector<r::BlockImage>& images,
                 const r::BlockReport& rep, int oriented)
{
    std::vector<int> unoriented;
    for (int i = 0; i < static_cast<int>(images.size()); ++i)
        if (!images[i].oriented)
            unoriented.push_back(i);
    c.contract(rep.unoriented == unoriented, "report.unoriented differs from the images");
    c.contract(rep.order.size() == rep.connectionRms.size(),
               "report.order and report.connectionRms differ in size");
    for (size_t k = 0; k < rep.order.size() && k < rep.connectionRms.size(); ++k)
    {
        const int j = rep.order[k];
        if (j < 0 || j >= static_cast<int>(images.size()))
            return c.find(K_CONTRACT,
                          "report.order[" + std::to_string(k) + "] = " + std::to_string(j));
        const double rms = rep.connectionRms[k];
        if (images[j].route == r::BLOCK_ROUTE_RESECTION)
            c.contract(rms == -1, "connectionRms of the resection of photograph " +
                                      std::to_string(j) + " = " + num(rms) + " (-1 documented)");
        if (images[j].route == r::BLOCK_ROUTE_MODEL_CONNECTION)
            c.contract(std::isfinite(rms) && rms >= 0,
                       "connectionRms of photograph " + std::to_string(j) + " = " + num(rms));
    }
    c.contract(static_cast<int>(images.size() - unoriented.size()) == oriented,
               "returned " + std::to_string(oriented) + ", oriented images " +
                   std::to_string(images.size() - unoriented.size()));
    c.finite("report.imageRms", rep.imageRms);
    c.finite("report.inlierThreshold", rep.inlierThreshold);
    c.contract(rep.inlierThreshold > 0, "report.inlierThreshold = " + num(rep.inlierThreshold));
    if (b.options.inlierThreshold > 0)
        c.contract(rep.inlierThreshold == b.options.inlierThreshold,
                   "report.inlierThreshold is not options.inlierThreshold");
    c.contract(rep.imageRms >= 0 && rep.seconds >= 0, "negative imageRms or seconds");
    for (const r::BlockImage& im : images)
        if (im.oriented && std::isfinite(im.rmsError) && im.inliers > 0)
            c.contract(im.rmsError <= rep.inlierThreshold * (1 + 1e-12),
                       "an image's RMS over its inliers " + num(im.rmsError) +
                           " exceeds the inlier threshold " + num(rep.inlierThreshold));
    if (rep.datum == r::BLOCK_DATUM_CONTROL)
        c.contract(rep.controlPoints >= 3 && rep.controlScale > 0 &&
                       std::isfinite(rep.controlScale) && std::isfinite(rep.controlRms),
                   "control datum with " + std::to_string(rep.controlPoints) + " points, scale " +
                       num(rep.controlScale));
    const int a = rep.referencePair[0], e = rep.referencePair[1];
    if (a < 0 || e < 0 || a >= static_cast<int>(images.size()) ||
        e >= static_cast<int>(images.size()) || a == e)
        return c.find(K_CONTRACT, "report.referencePair (" + std::to_string(a) + ", " +
                                      std::to_string(e) + ")");
    c.contract(images[a].route == r::BLOCK_ROUTE_REFERENCE &&
                   images[e].route == r::BLOCK_ROUTE_REFERENCE && images[a].partner == e &&
                   images[e].partner == a,
               "the reference pair's routes/partners");
    if (rep.datum == r::BLOCK_DATUM_MODEL && images[a].oriented && images[e].oriented)
    {
        const double base = cv::norm(images[a].centre - images[e].centre);
        const bool left =
            cv::norm(images[a].centre) <= 1e-9 && cv::norm(images[a].R - kF, cv::NORM_INF) <= 1e-9;
        c.contract(left && std::abs(base - 1) <= 1e-9,
                   "model datum: left photograph at " + num(cv::norm(images[a].centre)) +
                       ", |R - F| " + num(cv::norm(images[a].R - kF, cv::NORM_INF)) + ", base " +
                       num(base) + " (0, 0, 1 documented)");
    }
}

void checkPoints(Call& c, const BlockCase& b, const std::vector<cv::Mat>& ids,
                 const std::vector<cv::Mat>& pts, const std::vector<cv::Mat>& rays)
{
    if (ids.size() != 1 || pts.size() != 1 || rays.size() != 1)
        return;
    const cv::Mat &I = ids[0], &P = pts[0], &Y = rays[0];
    const int n = static_cast<int>(I.total());
    c.contract(static_cast<int>(P.total()) == 3 * n && static_cast<int>(Y.total()) == n,
               "pointIds " + std::to_string(n) + ", points " + std::to_string(P.total()) +
                   " values, rays " + std::to_string(Y.total()));
    for (int i = 1; i < n; ++i)
        if (!(I.ptr<double>()[i] > I.ptr<double>()[i - 1]))
            return c.find(K_CONTRACT, "pointIds not ascending at " + std::to_string(i));
    for (int i = 0; i < static_cast<int>(Y.total()); ++i)
        if (!(Y.ptr<double>()[i] >= 0 && Y.ptr<double>()[i] <= b.images))
            return c.find(K_CONTRACT,
                          "rays[" + std::to_string(i) + "] = " + num(Y.ptr<double>()[i]));
}

}  // namespace

void fuzzOrientBlock(Tape& t, Call& c)
{
    BlockCase b;
    pickBlock(t, c, b);
    OutputArg ids(t, c, "pointIds", b.points, 1, true), pts(t, c, "points", b.points, 3);
    OutputArg rays(t, c, "rays", b.points, 1, true);
    std::vector<r::BlockImage> images(1);
    images[0].reason = "junk";
    r::BlockReport rep;
    rep.order = {7, 7, 7};
    int oriented = -7;
    if (!c.run([&] {
            oriented = r::orientBlock(b.obs.in(), b.cameras, b.control.in(), images, ids.out(),
                                      pts.out(), rays.out(), rep, b.options);
        }))
        return;
    c.expectRejected(kBlockThrows);
    const std::vector<cv::Mat> vi = ids.check(c, true), vp = pts.check(c, true),
                               vr = rays.check(c, true);
    if (b.seenRows < 0 || (c.badMask() & kBlockThrows))
        return;  // accepted bad input is reported already; its rows are not indices
    int count = b.cameras.size() > 1 ? static_cast<int>(b.cameras.size()) : 0;
    std::vector<int> observed;
    for (int r = 0; r < b.seenRows; ++r)
    {
        const int j = static_cast<int>(b.seen[4 * static_cast<size_t>(r)]);
        count = std::max(count, j + 1);
        if (j >= static_cast<int>(observed.size()))
            observed.resize(j + 1, 0);
        ++observed[j];
    }
    observed.resize(count, 0);
    if (static_cast<int>(images.size()) != count)
        return c.find(K_CONTRACT, std::to_string(images.size()) + " images for " +
                                      std::to_string(count) + " photographs");
    for (int i = 0; i < count; ++i)
        checkImage(c, b, images[i], i, observed[i]);
    checkReport(c, b, images, rep, oriented);
    checkPoints(c, b, vi, vp, vr);
    if (exactBlock(b))
        checkTruth(c, b, images, rep);
}

}  // namespace rfuzz
