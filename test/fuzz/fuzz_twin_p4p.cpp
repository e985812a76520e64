// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Generators of twin_p4p.hpp: knownPointDistances, the three twin P4P forms and
// barycentricCoordinates.
#include <cmath>

#include "fuzz_entries.hpp"

namespace rfuzz {

namespace r = cv::resection;

namespace {

const int kKnownCounts[16] = {4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 3, 5, 0, 1};
//! 1-13 (most), none, 20-70, 100-310, 300-910, a few.
const int kUnknownCounts[16] = {-1, -1, -1, -1, -1, -1, 0, 0, 1, 2, -20, -100, -300, 5, 3, 1};

//! intersectTwinP4P documents: not four known points, mismatched sizes, wrong types or layouts,
//! NaN/Inf, coincident or collinear known points, coplanar ones for PAPER/LEAST_SQUARES, an
//! unknown method. Its photogrammetric and theodolite forms refer to it for their inputs.
const unsigned kTwinThrows =
    kBadInputs | BAD_COUNT | BAD_MISMATCH | BAD_DEGENERATE | BAD_COPLANAR | BAD_ENUM;

//! The split of a scene into four known and N unknown points, and the common parameters.
struct TwinCase
{
    Scene s;
    int known = 4, unknown = 0, method = 0;
    bool refine = true;

    //! Coordinates of points [from, to) of the scene: object (dims 3) or view v (dims 2).
    std::vector<double> slice(const std::vector<double>& all, int dims, bool knownPart) const
    {
        const size_t k = static_cast<size_t>(known) * dims;
        return knownPart ? std::vector<double>(all.begin(), all.begin() + k)
                         : std::vector<double>(all.begin() + k, all.end());
    }
};

void buildTwinScene(Tape& t, Call& c, TwinCase& tc, const cv::Matx33d* Kp,
                    const std::vector<double>* dist)
{
    tc.known = pickCount(t, kKnownCounts, 12);
    tc.unknown = pickCount(t, kUnknownCounts);
    tc.s = makeScene(t, c, tc.known + tc.unknown, 2, Kp, dist, tc.known);
    static const int methods[8] = {0, 0, 0, 0, 0, 1, 2, 7};
    tc.method = methods[t.choose(8, 7)];
    tc.refine = t.pick(2) == 0;
    c.note("known=" + std::to_string(tc.known) + " unknown=" + std::to_string(tc.unknown) +
           " method=" + std::to_string(tc.method) + " refine=" + std::to_string(tc.refine));
    if (tc.method < 0 || tc.method > 2)
        c.bad(BAD_ENUM, "method");
}

/** Marks degenerate known points as the callee sees them: coincident, exactly collinear (the
scene's, untouched by special values), exactly coplanar (z = 0) for PAPER / LEAST_SQUARES. */
void classifyKnown(Call& c, const TwinCase& tc, const InputArg& kp, bool untouched)
{
    if (hasDuplicate(kp.values, 3, kp.count))
        c.bad(BAD_DEGENERATE, "coincident known points");
    else if (kp.count >= 3 && tc.s.exactCollinear && untouched)
        c.bad(BAD_DEGENERATE, "collinear known points");
    if (kp.count >= 4 && allZeroZ(kp.values, kp.count) && (tc.method == 1 || tc.method == 2))
        c.bad(BAD_COPLANAR, "coplanar known points");
}

//! Marks counts: three known-point arrays of 4, two unknown arrays of equal size.
void classifyTwin(Call& c, const InputArg& kp, const InputArg& kl, const InputArg& kr,
                  const InputArg& ul, const InputArg& ur)
{
    classifyCounts(c, kp, kl, 4, 4);
    classifyCounts(c, kp, kr, 4, 4);
    classifyCounts(c, ul, ur, 0, 1 << 30);
}

//! The three outputs of the twin P4P functions and their checks.
struct TwinOutputs
{
    TwinOutputs(Tape& t, Call& c, int n)
        : points(t, c, "points3d", n, 3),
          quality(t, c, "quality", n, 1),
          residuals(t, c, "residuals", n, 1)
    {
    }
    OutputArg points, quality, residuals;

    void check(Call& c, int n)
    {
        c.expectRejected(kTwinThrows);
        const std::vector<cv::Mat> p = points.check(c, true);
        const std::vector<cv::Mat> q = quality.check(c, true);
        residuals.check(c, true);
        if (p.size() == 1 && !points.fixedSize())
            c.contract(static_cast<int>(p[0].total()) == 3 * n,
                       "points3d has " + std::to_string(p[0].total()) + " values for " +
                           std::to_string(n) + " points");
        if (q.size() == 1)
            for (size_t i = 0; i < q[0].total(); ++i)
                if (!(q[0].at<double>(static_cast<int>(i)) >= 0 &&
                      q[0].at<double>(static_cast<int>(i)) <= 1))
                {
                    c.find(K_CONTRACT, "quality[" + std::to_string(i) +
                                           "] = " + num(q[0].at<double>(static_cast<int>(i))));
                    break;
                }
    }
};

//! Distances from view v's centre to the known points: none, true, one negated, three values.
InputArg pickDistances(Tape& t, Call& c, const TwinCase& tc, int v, const char* name)
{
    const int choice = t.choose(8, 6);
    if (choice < 5)
        return noneArg();
    const cv::Matx33d& R = tc.s.view[v].pose.R;
    const cv::Vec3d C = -(R.t() * tc.s.view[v].pose.t);
    std::vector<double> d;
    for (int i = 0; i < tc.known && i < static_cast<int>(tc.s.X.size()); ++i)
        d.push_back(cv::norm(tc.s.X[i] - C));
    d.resize(choice == 7 ? 3 : 4, 1.0);
    if (choice == 6)
        d[0] = -d[0];
    c.note(std::string(name) + (choice == 6 ? " one negative" : " true"));
    InputArg a = matrixArg(t, c, name, d.data(), static_cast<int>(d.size()), 1);
    const size_t total = a.in().total() * a.in().channels();
    if (total != 0 && total != 4)
        c.bad(BAD_COUNT, std::string(name) + " with " + std::to_string(total) + " elements");
    return a;
}

}  // namespace

void fuzzKnownPointDistances(Tape& t, Call& c)
{
    const SingleView v = pickSingleView(t, c, kKnownCounts, 12, "knownPoints", "known");
    const Scene& s = v.scene;
    const std::vector<double>& obj = v.objectCoords;
    const InputArg &o = v.object, &im = v.image, &k = v.camera, &dist = v.distortion;
    const bool refine = t.pick(2) == 0;
    classifyCounts(c, o, im, 4, 4);
    markSlopes(c, im, k, dist, "imagePoints");
    if (hasDuplicate(o.values, 3, o.count))
        c.bad(BAD_DEGENERATE, "coincident known points");
    else if (s.exactCollinear && obj == s.objectCoords())
        c.bad(BAD_DEGENERATE, "collinear known points");
    cv::Vec4d D;
    if (!c.run([&] { D = r::knownPointDistances(o.in(), im.in(), k.in(), dist.in(), refine); }))
        return;
    c.expectRejected(kBadInputs | BAD_COUNT | BAD_MISMATCH | BAD_DEGENERATE);
    if (c.finite("distances", D.val, 4))
        c.contract(D[0] > 0 && D[1] > 0 && D[2] > 0 && D[3] > 0, "a distance is not positive");
}

void fuzzIntersectTwinP4P(Tape& t, Call& c)
{
    cv::Matx33d Kp[2], K[2];
    std::vector<double> distProject[2];
    InputArg dist[2];
    for (int v = 0; v < 2; ++v)
    {
        K[v] = pickCamera(t, c, v ? "KR" : "KL", Kp[v]);
        pickDistortion(t, c, v ? "distR" : "distL", distProject[v], dist[v]);
    }
    TwinCase tc;
    buildTwinScene(t, c, tc, Kp, distProject);
    std::vector<double> obj = tc.s.objectCoords(), pl = tc.s.pixelCoords(0),
                        pr = tc.s.pixelCoords(1);
    injectSpecials(t, c, obj, "obj");
    injectSpecials(t, c, pl, "pixelsL");
    injectSpecials(t, c, pr, "pixelsR");
    std::vector<double> upr = tc.slice(pr, 2, false);
    maybeMismatch(t, c, upr, 2);
    const InputArg kp = pointsArg(t, c, "knownPoints", tc.slice(obj, 3, true), 3);
    const InputArg kl = pointsArg(t, c, "knownPixelsLeft", tc.slice(pl, 2, true), 2);
    const InputArg kr = pointsArg(t, c, "knownPixelsRight", tc.slice(pr, 2, true), 2);
    const InputArg ul = pointsArg(t, c, "pixelsLeft", tc.slice(pl, 2, false), 2);
    const InputArg ur = pointsArg(t, c, "pixelsRight", upr, 2);
    const InputArg kl3 = cameraArg(t, c, "cameraMatrixLeft", K[0]);
    const InputArg kr3 = cameraArg(t, c, "cameraMatrixRight", K[1]);
    classifyTwin(c, kp, kl, kr, ul, ur);
    classifyKnown(c, tc, kp, obj == tc.s.objectCoords());
    markSlopes(c, kl, kl3, dist[0], "knownPixelsLeft");
    markSlopes(c, kr, kr3, dist[1], "knownPixelsRight");
    markSlopes(c, ul, kl3, dist[0], "pixelsLeft");
    markSlopes(c, ur, kr3, dist[1], "pixelsRight");
    TwinOutputs out(t, c, ul.count);
    if (!c.run([&] {
            r::intersectTwinP4P(kp.in(), kl.in(), kr.in(), ul.in(), ur.in(), kl3.in(), dist[0].in(),
                                kr3.in(), dist[1].in(), out.points.out(), tc.method,
                                out.quality.out(), out.residuals.out(), tc.refine);
        }))
        return;
    out.check(c, ul.count);
}

void fuzzIntersectBarycentric(Tape& t, Call& c)
{
    double fp[2] = {1, 1}, f[2];
    f[0] = pickPrincipalDistance(t, c, "fL", fp[0]);
    f[1] = pickPrincipalDistance(t, c, "fR", fp[1]);
    const cv::Matx33d Kp[2] = {cv::Matx33d(fp[0], 0, 0, 0, fp[0], 0, 0, 0, 1),
                               cv::Matx33d(fp[1], 0, 0, 0, fp[1], 0, 0, 0, 1)};
    const std::vector<double> noDist[2];
    TwinCase tc;
    buildTwinScene(t, c, tc, Kp, noDist);
    std::vector<double> obj = tc.s.objectCoords(), pl = photoCoords(tc.s, 0),
                        pr = photoCoords(tc.s, 1);
    injectSpecials(t, c, obj, "obj");
    injectSpecials(t, c, pl, "imageL");
    injectSpecials(t, c, pr, "imageR");
    std::vector<double> upr = tc.slice(pr, 2, false);
    maybeMismatch(t, c, upr, 2);
    const InputArg kp = pointsArg(t, c, "knownPoints", tc.slice(obj, 3, true), 3);
    const InputArg kl = pointsArg(t, c, "knownImageLeft", tc.slice(pl, 2, true), 2);
    const InputArg kr = pointsArg(t, c, "knownImageRight", tc.slice(pr, 2, true), 2);
    const InputArg ul = pointsArg(t, c, "imageLeft", tc.slice(pl, 2, false), 2);
    const InputArg ur = pointsArg(t, c, "imageRight", upr, 2);
    classifyTwin(c, kp, kl, kr, ul, ur);
    classifyKnown(c, tc, kp, obj == tc.s.objectCoords());
    markSlopes(c, kl, f[0], "knownImageLeft");
    markSlopes(c, kr, f[1], "knownImageRight");
    markSlopes(c, ul, f[0], "imageLeft");
    markSlopes(c, ur, f[1], "imageRight");
    const InputArg dl = pickDistances(t, c, tc, 0, "distancesLeft");
    const InputArg dr = pickDistances(t, c, tc, 1, "distancesRight");
    TwinOutputs out(t, c, ul.count);
    if (!c.run([&] {
            r::intersectBarycentric(kp.in(), kl.in(), kr.in(), ul.in(), ur.in(), f[0], f[1],
                                    out.points.out(), tc.method, out.quality.out(),
                                    out.residuals.out(), dl.in(), dr.in(), tc.refine);
        }))
        return;
    out.check(c, ul.count);
}

void fuzzIntersectTwinP4PTheodolite(Tape& t, Call& c)
{
    const cv::Matx33d Kp[2] = {cv::Matx33d::eye(), cv::Matx33d::eye()};
    const std::vector<double> noDist[2];
    TwinCase tc;
    buildTwinScene(t, c, tc, Kp, noDist);
    std::vector<double> dirs[2];
    Rng rng(t.u32());
    for (int v = 0; v < 2; ++v)
        for (size_t i = 0; i < tc.s.X.size(); ++i)
        {
            const cv::Vec3d x = tc.s.cameraPoint(v, static_cast<int>(i));
            const bool out = tc.s.outlier[i];
            dirs[v].push_back(out ? rng.uniform(-3.14, 3.14) : std::atan2(x[1], x[0]));
            dirs[v].push_back(out ? rng.uniform(-1.5, 1.5)
                                  : std::atan2(x[2], std::hypot(x[0], x[1])));
        }
    std::vector<double> obj = tc.s.objectCoords();
    injectSpecials(t, c, obj, "obj");
    injectSpecials(t, c, dirs[0], "directionsL");
    injectSpecials(t, c, dirs[1], "directionsR");
    std::vector<double> udr = tc.slice(dirs[1], 2, false);
    maybeMismatch(t, c, udr, 2);
    const InputArg kp = pointsArg(t, c, "knownPoints", tc.slice(obj, 3, true), 3);
    const InputArg kl = pointsArg(t, c, "knownDirectionsLeft", tc.slice(dirs[0], 2, true), 2);
    const InputArg kr = pointsArg(t, c, "knownDirectionsRight", tc.slice(dirs[1], 2, true), 2);
    const InputArg ul = pointsArg(t, c, "directionsLeft", tc.slice(dirs[0], 2, false), 2);
    const InputArg ur = pointsArg(t, c, "directionsRight", udr, 2);
    classifyTwin(c, kp, kl, kr, ul, ur);
    classifyKnown(c, tc, kp, obj == tc.s.objectCoords());
    TwinOutputs out(t, c, ul.count);
    if (!c.run([&] {
            r::intersectTwinP4PTheodolite(kp.in(), kl.in(), kr.in(), ul.in(), ur.in(),
                                          out.points.out(), tc.method, out.quality.out(),
                                          out.residuals.out(), tc.refine);
        }))
        return;
    out.check(c, ul.count);
}

void fuzzBarycentricCoordinates(Tape& t, Call& c)
{
    static const int pointCounts[16] = {-1, -1, -1, -1, -1, -1, 3, 3, 4, 4, 0, 1, -20, -300, 2, 5};
    static const int vertexCounts[16] = {4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 3, 5, 0, 8};
    const int n = pickCount(t, pointCounts), nv = pickCount(t, vertexCounts, 12);
    Rng rng(t.u32());
    const int shape = t.choose(8, 5);
    const double scale = pickScale(t);
    static const char* const shapes[3] = {"flat", "repeated vertex", "three collinear"};
    if (shape >= 5)
        c.note(std::string("tetrahedron ") + shapes[shape - 5]);
    std::vector<cv::Vec3d> V(nv);
    for (int i = 0; i < nv; ++i)
    {
        V[i] = cv::Vec3d(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
        if (shape == 5)
            V[i][2] = 0;
        if (shape == 7 && i < 3)
            V[i] = cv::Vec3d(1, 2, -1) + std::ldexp(i + 1, -3) * cv::Vec3d(2, -1, 1);
    }
    if (shape == 6 && nv >= 2)
        V[1] = V[0];
    std::vector<double> tet, pts;
    for (const cv::Vec3d& X : V)
        for (int k = 0; k < 3; ++k)
            tet.push_back(X[k] * scale);
    for (int i = 0; i < 3 * n; ++i)
        pts.push_back(rng.uniform(-8, 8) * scale);
    const std::vector<double> tet0 = tet;
    injectSpecials(t, c, tet, "tetrahedron");
    injectSpecials(t, c, pts, "points");
    const InputArg p = pointsArg(t, c, "points", pts, 3);
    const InputArg v = pointsArg(t, c, "tetrahedron", tet, 3);
    if (v.count >= 0 && v.count != 4)
        c.bad(BAD_COUNT, std::to_string(v.count) + " vertices");
    const bool untouched = tet == tet0;  // exactly collinear only without special values
    if (v.count == 4 && (hasDuplicate(v.values, 3, 4) || allZeroZ(v.values, 4) ||
                         (shape == 7 && scale == 1 && untouched)))
        c.bad(BAD_DEGENERATE, "flat tetrahedron");
    OutputArg lambdas(t, c, "lambdas", std::max(p.count, 0), 4);
    if (!c.run([&] { r::barycentricCoordinates(p.in(), v.in(), lambdas.out()); }))
        return;
    c.expectRejected(kBadInputs | BAD_COUNT | BAD_DEGENERATE);
    const std::vector<cv::Mat> l = lambdas.check(c, true);
    if (l.size() == 1 && !lambdas.fixedSize() && p.count >= 0)
        c.contract(static_cast<int>(l[0].total()) == 4 * p.count,
                   "lambdas has " + std::to_string(l[0].total()) + " values for " +
                       std::to_string(p.count) + " points");
}

}  // namespace rfuzz
