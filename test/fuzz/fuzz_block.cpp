// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The blocks of orientBlock and writeBlock/readBlock: small real blocks (cameras on a ring looking
// at a point cloud, cv::projectPoints) and their hostile variants (layouts, depths, special values,
// duplicate rows, bad indices and ids, degenerate geometry, camera lists of the wrong size, bad
// options and control points). The call and its checks: fuzz_orient_block.cpp.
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

bool exactBlock(const BlockCase& b)
{
    return b.clean && b.noise == 0 && b.control.mat.empty() &&
           (b.shape == B_GENERAL || b.shape == B_PLANE || b.shape == B_HUGE) &&
           b.obs.mat.depth() == CV_64F;
}

}  // namespace rfuzz
