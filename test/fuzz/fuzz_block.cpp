// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Generator of block.hpp: orientBlock on small real blocks (cameras on a ring looking at a point
// cloud, cv::projectPoints) and their hostile variants (layouts, depths, special values, duplicate
// rows, bad indices and ids, degenerate geometry, camera lists of the wrong size, bad options and
// control points).
#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <set>

#include "fuzz_block.hpp"

namespace rfuzz {

namespace r = cv::resection;

namespace {

const double kPi = 3.14159265358979323846;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const cv::Matx33d kF(1, 0, 0, 0, -1, 0, 0, 0, -1);

//! Photographs: 3-10 (most); hostile 2, 1, 12, 20, 30.
const int kBlockImages[16] = {3, 4, 5, 6, 8, 3, 4, 5, 10, 2, 1, 12, 20, 30, 2, 3};

//! Geometry of the block (Tape::choose(16, 10): 0-8 general, 9 a plane seen from above).
enum BlockShape
{
    B_GENERAL = 0,
    B_PLANE = 9,
    B_PLANE_EDGE_ON = 10,
    B_COLLINEAR = 11,
    B_COINCIDENT = 12,
    B_ZERO_BASE = 13,
    B_TINY_BASE = 14,
    B_HUGE = 15
};

//! The scene: points, ring of cameras, projected rows; notes the choices.
void buildScene(Tape& t, Call& c, BlockCase& b, Rng& rng, cv::Matx33d& K, cv::Size& size)
{
    b.images = kBlockImages[t.choose(16, 9)];
    b.points = t.choose(4, 3) == 3 ? (t.pick(2) ? 5 : 60) : t.between(10, 40);
    b.shape = t.choose(16, 10);
    b.shape = b.shape < 9 ? B_GENERAL : b.shape;
    b.noise = t.choose(4, 2);  // 0 exact, 1 0.5 px, 2 10 % outliers, 3 50 % outliers
    static const double arcs[3] = {2 * kPi, kPi, kPi / 2};
    const double arc = arcs[rng.below(3)], radius = rng.uniform(4, 7);
    double height = rng.uniform(-1, 2);
    if (b.shape == B_PLANE)
        height = rng.uniform(3, 5);
    if (b.shape == B_PLANE_EDGE_ON)
        height = 0;
    const double scale = b.shape == B_HUGE ? 1e6 : 1.0;
    const cv::Vec3d P(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const cv::Vec3d D = cv::normalize(cv::Vec3d(rng.uniform(-1, 1), rng.uniform(-1, 1), 0.3));
    for (int i = 0; i < b.points; ++i)
    {
        cv::Vec3d X(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        if (b.shape == B_PLANE || b.shape == B_PLANE_EDGE_ON)
            X[2] = 0;
        if (b.shape == B_COLLINEAR)
            X = 0.3 * P + rng.uniform(-1, 1) * D;
        if (b.shape == B_COINCIDENT)
            X = 0.3 * P;
        b.X.push_back(X * scale);
    }
    const double f = rng.uniform(600, 1500);
    size = cv::Size(1000, 800);
    K = cv::Matx33d(f, 0, 500, 0, f, 400, 0, 0, 1);
    for (int j = 0; j < b.images; ++j)
    {
        const double a = arc * j / b.images + rng.uniform(-0.05, 0.05);
        cv::Vec3d C(radius * std::cos(a), radius * std::sin(a), height + rng.uniform(-0.2, 0.2));
        if (b.shape == B_ZERO_BASE)
            C = cv::Vec3d(radius, 0, height);
        if (b.shape == B_TINY_BASE)
            C = cv::Vec3d(radius, 0, height) + cv::Vec3d(rng.uniform(-1, 1), 0, 0) * 1e-7;
        const cv::Vec3d look = b.shape == B_ZERO_BASE || b.shape == B_TINY_BASE
                                   ? C + cv::Vec3d(rng.uniform(-.3, .3), rng.uniform(-.3, .3), 0)
                                   : C;
        b.R.push_back(lookAtOrigin(look, rng.uniform(-0.3, 0.3)));
        b.C.push_back(C * scale);
    }
    c.note("block{" + std::to_string(b.images) + " photos, " + std::to_string(b.points) +
           " points, shape " + std::to_string(b.shape) + ", noise " + std::to_string(b.noise) +
           ", f " + num(f) + "}");
}

//! Projects the points (cv::projectPoints), keeps those in front and inside, adds noise/outliers.
void projectRows(Tape& t, Call& c, BlockCase& b, Rng& rng, const cv::Matx33d& K,
                 const cv::Size& size)
{
    static const double offsets[8] = {0, 1000, -500, 7, 100000, 2147483600.0, -2147483647.0, 1};
    const int idChoice = t.choose(8, 5);
    const double idBase = offsets[idChoice], idStep = idChoice == 7 ? 1e6 : 1;
    b.idBase = idBase, b.idStep = idStep;
    const double keep = t.pick(2) ? 0.85 : 1.0;
    for (int j = 0; j < b.images; ++j)
    {
        const cv::Vec3d rvec = rotationVectorOf(b.R[j]), tvec = -(b.R[j] * b.C[j]);
        std::vector<cv::Point2d> px;
        cv::projectPoints(b.X, rvec, tvec, K, cv::noArray(), px);
        for (int i = 0; i < b.points; ++i)
        {
            const cv::Vec3d Xc = b.R[j] * (b.X[i] - b.C[j]);
            if (!(Xc[2] > 1e-3 * cv::norm(b.C[j])) || px[i].x < 0 || px[i].y < 0 ||
                px[i].x >= size.width || px[i].y >= size.height || rng.unit() >= keep)
                continue;
            cv::Point2d p = px[i];
            if (b.noise == 1)
                p += cv::Point2d(rng.uniform(-0.87, 0.87), rng.uniform(-0.87, 0.87));
            if ((b.noise == 2 && rng.unit() < 0.1) || (b.noise == 3 && rng.unit() < 0.5))
                p = cv::Point2d(rng.uniform(0, size.width), rng.uniform(0, size.height));
            b.rows.push_back({double(j), idBase + idStep * i, p.x, p.y});
        }
    }
    if (t.pick(2))
        for (size_t i = b.rows.size(); i > 1; --i)
            std::swap(b.rows[i - 1], b.rows[rng.below(static_cast<int>(i))]);
    c.note(std::to_string(b.rows.size()) + " rows, ids from " + num(idBase) + " step " +
           num(idStep) + (keep < 1 ? ", 15 % dropped" : ""));
}

//! Up to three hostile edits of the rows (level 3: 1/4 of the calls).
void editRows(Tape& t, Call& c, BlockCase& b)
{
    const int count = t.choose(8, 6) >= 6 ? t.pick(3) + 1 : 0;
    static const char* const names[12] = {"x=NaN",   "image=-1",   "image=n",   "image=0.5",
                                          "id=3.5",  "id=3e9",     "duplicate", "image=999999",
                                          "x=1e300", "id=INT_MIN", "x=1e12",    "image=1e300"};
    for (int k = 0; k < count && !b.rows.empty(); ++k)
    {
        const int kind = t.pick(12);
        const size_t at = t.u16() % b.rows.size();
        std::vector<double>& row = b.rows[at];
        switch (kind)
        {
        case 0: row[2] = kNaN; break;
        case 1: row[0] = -1; break;
        case 2: row[0] = b.images; break;
        case 3: row[0] = 0.5; break;
        case 4: row[1] = 3.5; break;
        case 5: row[1] = 3e9; break;
        case 6: b.rows.push_back(b.rows[at]); break;
        case 7: row[0] = 999999; break;
        case 8: row[2] = 1e300; break;
        case 9: row[1] = -2147483648.0; break;
        case 10: row[3] = 1e12; break;
        default: row[0] = 1e300; break;
        }
        c.note(std::string("row ") + std::to_string(at) + ":" + names[kind]);
        b.clean = false;
    }
}

//! The observations in one of 16 layouts (0-7 documented); b.seen gets what the callee sees.
void observationsArg(Tape& t, Call& c, BlockCase& b)
{
    static const char* const names[16] = {"Nx4 64F",   "Nx4 32F",   "Nx1 64FC4", "ROI Nx4 64F",
                                          "Nx1 32FC4", "1xN 64FC4", "Nx4 64F",   "Nx4 64F",
                                          "Nx3",       "4xN",       "Nx4 32S",   "empty",
                                          "Nx5",       "Nx4 16F",   "3-D Mat",   "Nx4 8U"};
    const int n = static_cast<int>(b.rows.size());
    cv::Mat m(n, 4, CV_64F);
    for (int i = 0; i < n; ++i)
        std::copy(b.rows[i].begin(), b.rows[i].end(), m.ptr<double>(i));
    const int layout = t.choose(16, 8);
    c.note(std::string("observations{") + names[layout] + "}");
    InputArg& a = b.obs;
    a.holder = InputArg::H_MAT;
    cv::Mat seen;
    switch (layout)
    {
    case 1: m.convertTo(a.mat, CV_32F), seen = a.mat; break;
    case 2: a.mat = m.reshape(4, n), seen = m; break;
    case 3: {
        cv::Mat big(n + 2, 7, CV_64F, cv::Scalar(3.0));
        m.copyTo(big(cv::Rect(2, 1, 4, n)));
        a.mat = big(cv::Rect(2, 1, 4, n)), seen = a.mat;
        break;
    }
    case 4:
        m.convertTo(a.mat, CV_32F), a.mat = a.mat.reshape(4, n), seen = a.mat.reshape(1, n);
        break;
    case 5: a.mat = m.reshape(4, 1), seen = m; break;
    case 8: a.mat = m.colRange(0, 3).clone(), c.bad(BAD_LAYOUT, "observations Nx3"); break;
    case 9:
        a.mat = m.t();
        if (n != 4)
            c.bad(BAD_LAYOUT, "observations 4xN");
        else
            seen = a.mat;
        break;
    case 10: m.convertTo(a.mat, CV_32S), c.bad(BAD_DEPTH, "observations CV_32S"); break;
    case 11: a.mat = cv::Mat(); break;
    case 12:
        cv::hconcat(m, cv::Mat::ones(n, 1, CV_64F), a.mat);
        c.bad(BAD_LAYOUT, "observations Nx5");
        break;
    case 13: m.convertTo(a.mat, CV_16F), c.bad(BAD_DEPTH, "observations CV_16F"); break;
    case 14: {
        const int sz[3] = {2, std::max(n, 1), 4};
        a.mat = cv::Mat(3, sz, CV_64F, cv::Scalar(1.0));
        c.bad(BAD_LAYOUT, "observations 3-D");
        break;
    }
    case 15: m.convertTo(a.mat, CV_8U), c.bad(BAD_DEPTH, "observations CV_8U"); break;
    default: a.mat = m, seen = m; break;
    }
    if (layout != 0 && layout != 2 && layout != 3 && layout != 5 && layout != 6 && layout != 7)
        b.clean = false;
    if (n == 0 || a.mat.empty())
        c.bad(BAD_COUNT, "no observations");
    if (seen.empty())
        return;
    cv::Mat d;
    seen.convertTo(d, CV_64F);
    d = d.clone();
    b.seenRows = d.rows;
    b.seen.assign(d.ptr<double>(), d.ptr<double>() + d.total());
    markValues(c, "observations", b.seen);
}

//! Classifies the rows as seen: indices, ids, duplicates (BAD_PARAM).
void classifyRows(Call& c, const BlockCase& b)
{
    if (b.seenRows <= 0)
        return;
    const bool perImage = b.cameras.size() > 1;
    std::set<std::pair<double, double>> pairs;
    for (int r = 0; r < b.seenRows; ++r)
    {
        const double* v = &b.seen[4 * static_cast<size_t>(r)];
        const bool index = v[0] >= 0 && v[0] == std::floor(v[0]) &&
                           (!perImage || v[0] < static_cast<double>(b.cameras.size()));
        if (!index)
            return c.bad(BAD_PARAM, "row " + std::to_string(r) + " image index " + num(v[0]));
        if (!(v[1] == std::floor(v[1]) && std::abs(v[1]) <= 2147483647.0))
            return c.bad(BAD_PARAM, "row " + std::to_string(r) + " point id " + num(v[1]));
        if (!pairs.insert({v[0], v[1]}).second)
            return c.bad(BAD_PARAM, "row " + std::to_string(r) + " duplicate");
    }
}

//! Cameras: shared or per photograph, mm or pixels; hostile: n - 1, n + 1, none, bad fields.
void pickCameras(Tape& t, Call& c, BlockCase& b, const cv::Matx33d& K, const cv::Size& size)
{
    r::BlockCamera cam;
    cam.imageSize = size;
    cam.principalDistance = K(0, 0);
    const int list = t.choose(8, 5);
    if (list == 3)
        cam.pixelSize = cv::Vec2d(0.005, 0.005), cam.principalDistance = K(0, 0) * 0.005;
    if (list == 4)
        cam.principalPoint = cv::Point2d(K(0, 2), K(1, 2));
    static const int counts[8] = {1, 0, 1, 0, 1, -1, 1, -2};  // 0: n, -1: n - 1, 1: n + 1 (6)
    int count = counts[list] == 0 ? b.images : counts[list];
    if (list == 5)
        count = b.images - 1;
    if (list == 6)
        count = b.images + 1;
    if (list == 7)
        count = 0;
    b.cameras.assign(static_cast<size_t>(std::max(count, 0)), cam);
    const int field = t.choose(16, 8);
    c.note("cameras{" + std::to_string(b.cameras.size()) + (list == 3 ? " mm" : "") + " field " +
           std::to_string(field) + "}");
    if (b.cameras.empty())
        return c.bad(BAD_COUNT, "cameras empty");
    if (list >= 5)
        b.clean = false;
    if (field < 8)
        return;
    b.clean = false;
    r::BlockCamera& k = b.cameras[b.cameras.size() - 1];
    switch (field)
    {
    case 8: k.principalDistance = 0, c.bad(BAD_FOCAL, "principalDistance 0"); break;
    case 9: k.principalDistance *= -1, c.bad(BAD_FOCAL, "principalDistance < 0"); break;
    case 10: k.principalDistance = kNaN, c.bad(BAD_NONFINITE, "principalDistance NaN"); break;
    case 11: k.principalDistance = 1e300, c.bad(BAD_RANGE, "principalDistance 1e300"); break;
    case 12: k.imageSize = cv::Size(0, 0), c.bad(BAD_PARAM, "imageSize 0x0"); break;
    case 13: k.imageSize = cv::Size(-5, 800), c.bad(BAD_PARAM, "imageSize -5x800"); break;
    case 14: k.pixelSize = cv::Vec2d(0, 0.005), c.bad(BAD_PARAM, "pixelSize (0, 0.005)"); break;
    default: k.principalPoint.x = kNaN, c.bad(BAD_NONFINITE, "principalPoint NaN"); break;
    }
}

//! Options: defaults and valid variants; hostile: one bad field.
void pickOptions(Tape& t, Call& c, BlockCase& b)
{
    r::BlockOptions& o = b.options;
    o.seed = static_cast<int64_t>(t.u64());
    const int n = b.images, choice = t.choose(16, 6), sub = t.u8();
    switch (choice)
    {
    case 1: o.referencePair = cv::Vec2i(0, 1); break;
    case 2:
        for (int j = n - 1; j >= 2; --j)
            o.order.push_back(j);
        break;
    case 3: o.routes = r::BLOCK_ROUTE_MODEL_CONNECTION; break;
    case 4: o.routes = r::BLOCK_ROUTE_RESECTION; break;
    case 5: o.angleOrder = sub % 3, o.inlierThreshold = 2, o.refinementRounds = sub % 4; break;
    case 6: o.referencePair = cv::Vec2i(0, 0); break;
    case 7: o.referencePair = cv::Vec2i(-1, 1); break;
    case 8: o.referencePair = cv::Vec2i(0, n); break;
    case 9: o.order = {n}; break;
    case 10: o.routes = sub % 2 ? 1 : -1; break;
    case 11: o.minCommonPoints = 7; break;
    case 12: o.minModelPoints = 3; break;
    case 13: {
        static const double v[4] = {180, 0, -1, kNaN};
        o.maxConvergenceDeg = v[sub % 4];
        break;
    }
    case 14: {
        static const double v[4] = {kNaN, std::numeric_limits<double>::infinity(), 1e300, -kNaN};
        o.inlierThreshold = v[sub % 4];
        break;
    }
    case 15: {
        switch (sub % 6)
        {
        case 0: o.angleOrder = 5; break;
        case 1: o.refinementRounds = -1; break;
        case 2: o.minIntersectionAngleDeg = -1; break;
        case 3: o.minCommonPoints = INT_MAX; break;  // valid: nothing connects
        case 4: o.minIntersectionAngleDeg = kNaN; break;
        default: o.angleOrder = -2; break;
        }
        break;
    }
    default: break;
    }
    c.note("options:" + std::to_string(choice) + "/" + std::to_string(sub));
    if (choice >= 6)
        b.clean = false;
    // The photographs as orientBlock counts them: one per camera when there are several (a
    // camera list of n + 1 adds a photograph without observations), else the n of the block.
    const int photos = b.cameras.size() > 1 ? static_cast<int>(b.cameras.size()) : n;
    const bool pairBad = o.referencePair != cv::Vec2i(-1, -1) &&
                         (o.referencePair[0] < 0 || o.referencePair[1] < 0 ||
                          o.referencePair[0] == o.referencePair[1] ||
                          o.referencePair[0] >= photos || o.referencePair[1] >= photos);
    bool orderBad = false;
    for (int j : o.order)
        orderBad = orderBad || j < 0 || j >= photos;
    if (pairBad || orderBad || o.minCommonPoints < 8 || o.minModelPoints < 4 ||
        !(o.maxConvergenceDeg > 0 && o.maxConvergenceDeg < 180) || o.refinementRounds < 0 ||
        o.minIntersectionAngleDeg < 0)
        c.bad(BAD_PARAM, "options");
    if (std::isnan(o.inlierThreshold) || std::isinf(o.inlierThreshold) ||
        std::isnan(o.maxConvergenceDeg) || std::isnan(o.minIntersectionAngleDeg))
        c.bad(BAD_NONFINITE, "options");
    if (std::abs(o.inlierThreshold) > kMaxValue && std::isfinite(o.inlierThreshold))
        c.bad(BAD_RANGE, "options.inlierThreshold");
    if ((o.routes != 0 && o.routes != 2 && o.routes != 3) || o.angleOrder < -1 || o.angleOrder > 2)
        c.bad(BAD_ENUM, "options");
}

//! Control points: none, 5 or 2 of the points through a similarity; hostile: Mx3, NaN, CV_32S.
void pickControl(Tape& t, Call& c, BlockCase& b, Rng& rng)
{
    const int choice = t.choose(8, 5);
    c.note("control:" + std::to_string(choice));
    if (choice <= 2 || b.rows.empty())
        return;
    const cv::Matx33d S = rotationOf(randomRotationVector(rng, kPi));
    const int m = choice == 4 ? 2 : std::min(5, b.points);
    cv::Mat cp(m, 4, CV_64F);
    for (int i = 0; i < m; ++i)
    {
        const int p = (i * 7) % b.points;
        const cv::Vec3d Y = 10 * (S * b.X[p]) + cv::Vec3d(1000, 2000, 50);
        cp.at<double>(i, 0) = b.idBase + b.idStep * p;
        cp.at<double>(i, 1) = Y[0], cp.at<double>(i, 2) = Y[1], cp.at<double>(i, 3) = Y[2];
    }
    InputArg& a = b.control;
    a.holder = InputArg::H_MAT;
    a.mat = cp;
    if (choice == 5)
        a.mat = cp.colRange(0, 3).clone(), c.bad(BAD_LAYOUT, "controlPoints Mx3");
    if (choice == 6)
        a.mat.at<double>(0, 2) = kNaN, c.bad(BAD_NONFINITE, "controlPoints NaN");
    if (choice == 7)
        cp.convertTo(a.mat, CV_32S), c.bad(BAD_DEPTH, "controlPoints CV_32S");
    if (choice >= 5)
        b.clean = false;
}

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

cv::Matx33d lookAtOrigin(const cv::Vec3d& C, double roll)
{
    const cv::Vec3d z = cv::normalize(-C);
    cv::Vec3d up(0, 0, 1);
    if (std::abs(z.dot(up)) > 0.95)
        up = cv::Vec3d(0, 1, 0);
    const cv::Vec3d x0 = cv::normalize(z.cross(up)), y0 = z.cross(x0);
    const cv::Vec3d x = std::cos(roll) * x0 + std::sin(roll) * y0, y = z.cross(x);
    return cv::Matx33d(x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2]);
}

void pickBlock(Tape& t, Call& c, BlockCase& b)
{
    Rng rng(t.u32());
    cv::Matx33d K;
    cv::Size size;
    buildScene(t, c, b, rng, K, size);
    projectRows(t, c, b, rng, K, size);
    editRows(t, c, b);
    observationsArg(t, c, b);
    pickCameras(t, c, b, K, size);
    classifyRows(c, b);
    pickOptions(t, c, b);
    pickControl(t, c, b, rng);
}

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
    const bool exact = b.clean && b.noise == 0 && b.control.mat.empty() &&
                       (b.shape == B_GENERAL || b.shape == B_PLANE || b.shape == B_HUGE) &&
                       b.obs.mat.depth() == CV_64F;
    if (exact)
        checkTruth(c, b, images, rep);
}

}  // namespace rfuzz
