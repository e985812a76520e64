// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Generators of relative_orientation.hpp: relativeOrientation (both overloads), its photogrammetric form,
// and findRelativeOrientation (both overloads).
#include <climits>
#include <cmath>
#include <limits>

#include "fuzz_entries.hpp"
#include "fuzz_relative.hpp"

namespace rfuzz {

namespace r = cv::resection;

namespace {

//! 8-34 (most), 30-100, 120-370, 400-1000, and the bad counts 0, 7, 1.
const int kRelativeCounts[16] = {-8, -8, -8, -8, -8, -8, 8, 9, 12, -30, -120, -400, 0, 7, 1, 8};

//! relativeOrientation documents: fewer than 8 points, mismatched sizes, NaN/Inf, all points of
//! an image identical, bad parameters or camera matrices, other depths.
const unsigned kRelativeThrows = kBadInputs | BAD_COUNT | BAD_MISMATCH | BAD_IDENTICAL | BAD_PARAM |
                                 BAD_ENUM | BAD_CAMERA | BAD_FOCAL | BAD_DIST;
//! findRelativeOrientation: the same without the camera matrices.
const unsigned kFindThrows =
    kBadInputs | BAD_COUNT | BAD_MISMATCH | BAD_IDENTICAL | BAD_PARAM | BAD_ENUM;

//! Both images' points and cameras of a pair, built from the tape.
struct PairCase
{
    InputArg p1, p2, K1, K2, d1, d2;
    int n = 0;
};

//! "an image unit (the mean focal length) outside [1e-75, 1e75]" is rejected by relativeOrientation
//! (with its camera matrices: BAD_CAMERA, which findRelativeOrientation does not document).
void markImageUnit(Call& c, double unit)
{
    if (unit > 0 && std::isfinite(unit) && (unit < 1e-75 || unit > 1e75))
        c.bad(BAD_CAMERA, "image unit " + num(unit));
}

void identicalCheck(Call& c, const InputArg& a, const InputArg& b)
{
    if ((a.count >= 2 && allIdentical(a.values, 2)) || (b.count >= 2 && allIdentical(b.values, 2)))
        c.bad(BAD_IDENTICAL, "all points of an image identical");
}

void buildPair(Tape& t, Call& c, PairCase& p)
{
    const int n = pickCount(t, kRelativeCounts, 12);
    cv::Matx33d Kp[2], K[2];
    K[0] = pickCamera(t, c, "K1", Kp[0]);
    K[1] = K[0], Kp[1] = Kp[0];
    if (t.pick(2) == 1)
        K[1] = pickCamera(t, c, "K2", Kp[1]);
    std::vector<double> distProject[2];
    pickDistortion(t, c, "dist1", distProject[0], p.d1);
    pickDistortion(t, c, "dist2", distProject[1], p.d2);
    const Scene s = makeScene(t, c, n, 2, Kp, distProject);
    std::vector<double> a = s.pixelCoords(0), b = s.pixelCoords(1);
    injectSpecials(t, c, a, "points1");
    injectSpecials(t, c, b, "points2");
    maybeMismatch(t, c, b, 2);
    p.p1 = pointsArg(t, c, "points1", a, 2);
    p.p2 = pointsArg(t, c, "points2", b, 2);
    p.K1 = cameraArg(t, c, "cameraMatrix1", K[0]);
    p.K2 = cameraArg(t, c, "cameraMatrix2", K[1]);
    classifyCounts(c, p.p1, p.p2, 8, 1 << 30);
    identicalCheck(c, p.p1, p.p2);
    markSlopes(c, p.p1, p.K1, p.d1, "points1");
    markSlopes(c, p.p2, p.K2, p.d2, "points2");
    if (p.K1.values.size() == 9 && p.K2.values.size() == 9)
        markImageUnit(c, (p.K1.values[0] + p.K1.values[4] + p.K2.values[0] + p.K2.values[4]) / 4);
    p.n = p.p1.count;
}

std::vector<r::RelativeOrientation> junkSolutions(Tape& t)
{
    std::vector<r::RelativeOrientation> v(t.pick(4));
    for (r::RelativeOrientation& ro : v)
        ro.rmsError = 321.0;
    return v;
}

//! Checks of the outputs of relativeOrientation / relativeOrientationPhotogrammetric.
void checkSolutions(Call& c, int ret, const std::vector<r::RelativeOrientation>& solutions, int n)
{
    c.contract(ret == static_cast<int>(solutions.size()),
               "returned " + std::to_string(ret) + " with " + std::to_string(solutions.size()) +
                   " solutions");
    for (size_t i = 0; i < solutions.size(); ++i)
        checkRelativeOrientation(c, solutions[i], "solutions[" + std::to_string(i) + "]", n);
}

}  // namespace

r::RelativeOrientationParams pickRelativeParams(Tape& t, Call& c)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    static const double thresholds[6] = {1e300, 1e-300, -5.0, nan, inf, 0.5};
    static const int iterations[6] = {1, 0, -5, INT_MAX, 1000, INT_MIN};
    static const double tolerances[6] = {0.0, -1.0, nan, 1e300, 1e-300, inf};
    r::RelativeOrientationParams p;
    const int th = t.choose(16, 10), it = t.choose(16, 10), tol = t.choose(16, 10);
    if (th >= 10)
        p.yParallaxThreshold = thresholds[th - 10];
    if (it >= 10)
        p.maxIterations = iterations[it - 10];
    if (tol >= 10)
        p.consistencyTolerance = tolerances[tol - 10];
    static const int residuals[8] = {0, 0, 0, 0, 0, 0, 1, 5};
    static const int selections[8] = {0, 0, 0, 0, 0, 0, 1, -3};
    p.residual = residuals[t.choose(8, 7)];
    p.selection = selections[t.choose(8, 7)];
    const int flags = t.u8();
    p.hartleyNormalization = (flags & 1) ? !p.hartleyNormalization : p.hartleyNormalization;
    p.svd = (flags & 2) ? !p.svd : p.svd;
    p.refine = (flags & 4) ? !p.refine : p.refine;
    c.note("ro{yPar=" + num(p.yParallaxThreshold) + " maxIt=" + std::to_string(p.maxIterations) +
           " tol=" + num(p.consistencyTolerance) + " residual=" + std::to_string(p.residual) +
           " selection=" + std::to_string(p.selection) +
           " hartley/svd/refine^=" + std::to_string(flags & 7) + "}");
    // Beyond the principal distance (45 degrees of y-parallax) is rejected: 1e300 is, for any.
    if (!std::isfinite(p.yParallaxThreshold) || p.yParallaxThreshold > kMaxFocal)
        c.bad(BAD_PARAM, "yParallaxThreshold");
    if (p.maxIterations <= 0)
        c.bad(BAD_PARAM, "maxIterations");
    if (!(p.consistencyTolerance > 0) || std::isinf(p.consistencyTolerance))
        c.bad(BAD_PARAM, "consistencyTolerance");
    if (p.residual != 0 && p.residual != 1)
        c.bad(BAD_ENUM, "residual");
    if (p.selection != 0 && p.selection != 1)
        c.bad(BAD_ENUM, "selection");
    return p;
}

void checkRelativeReport(Call& c, const r::RelativeOrientationReport& rep, int solutions)
{
    c.contract(rep.eigenvalues.size() == 9,
               std::to_string(rep.eigenvalues.size()) + " eigenvalues in the report");
    c.finite("report.eigenvalues", rep.eigenvalues.data(), rep.eigenvalues.size());
    for (size_t i = 1; i < rep.eigenvalues.size(); ++i)
        c.contract(!(rep.eigenvalues[i] < rep.eigenvalues[i - 1]),
                   "report.eigenvalues not ascending");
    c.finite("report.threshold", rep.threshold);
    c.contract(rep.approximationSolution.size() == rep.approximations.size(),
               "report.approximationSolution and approximations differ in size");
    for (size_t i = 0; i < rep.approximations.size(); ++i)
    {
        const r::RelativeOrientation& a = rep.approximations[i];
        const double v[7] = {a.phi1,   a.kappa1,     a.omega2,      a.phi2,
                             a.kappa2, a.eigenvalue, a.yParallaxRms};
        c.finite("report.approximations[" + std::to_string(i) + "]", v, 7);
        c.finite("report.approximations.rmsError", a.rmsError);
    }
    for (int s : rep.approximationSolution)
        c.contract(s >= -1 && s < solutions, "approximationSolution " + std::to_string(s));
}

void fuzzRelativeOrientation(Tape& t, Call& c)
{
    PairCase p;
    buildPair(t, c, p);
    const r::RelativeOrientationParams params = pickRelativeParams(t, c);
    std::vector<r::RelativeOrientation> solutions = junkSolutions(t);
    int ret = -1;
    if (!c.run([&] {
            ret = r::relativeOrientation(p.p1.in(), p.p2.in(), p.K1.in(), p.d1.in(), p.K2.in(),
                                         p.d2.in(), solutions, params);
        }))
        return;
    c.expectRejected(kRelativeThrows);
    checkSolutions(c, ret, solutions, p.n);
}

void fuzzRelativeOrientationReport(Tape& t, Call& c)
{
    PairCase p;
    buildPair(t, c, p);
    const r::RelativeOrientationParams params = pickRelativeParams(t, c);
    std::vector<r::RelativeOrientation> solutions = junkSolutions(t);
    r::RelativeOrientationReport report;
    report.approximationSolution.assign(t.pick(3), 77);
    int ret = -1;
    if (!c.run([&] {
            ret = r::relativeOrientation(p.p1.in(), p.p2.in(), p.K1.in(), p.d1.in(), p.K2.in(),
                                         p.d2.in(), solutions, params, report);
        }))
        return;
    c.expectRejected(kRelativeThrows);
    checkSolutions(c, ret, solutions, p.n);
    checkRelativeReport(c, report, ret);
}

void fuzzRelativeOrientationPhotogrammetric(Tape& t, Call& c)
{
    const int n = pickCount(t, kRelativeCounts, 12);
    double cProject = 1;
    const double pd = pickPrincipalDistance(t, c, "c", cProject);
    const cv::Matx33d K[2] = {cv::Matx33d(cProject, 0, 0, 0, cProject, 0, 0, 0, 1),
                              cv::Matx33d(cProject, 0, 0, 0, cProject, 0, 0, 0, 1)};
    const std::vector<double> noDist[2];
    const Scene s = makeScene(t, c, n, 2, K, noDist);
    std::vector<double> a = photoCoords(s, 0), b = photoCoords(s, 1);
    injectSpecials(t, c, a, "coords1");
    injectSpecials(t, c, b, "coords2");
    maybeMismatch(t, c, b, 2);
    const InputArg p1 = pointsArg(t, c, "imageCoordinates1", a, 2);
    const InputArg p2 = pointsArg(t, c, "imageCoordinates2", b, 2);
    classifyCounts(c, p1, p2, 8, 1 << 30);
    identicalCheck(c, p1, p2);
    markSlopes(c, p1, pd, "imageCoordinates1");
    markSlopes(c, p2, pd, "imageCoordinates2");
    markImageUnit(c, pd);
    const r::RelativeOrientationParams params = pickRelativeParams(t, c);
    std::vector<r::RelativeOrientation> solutions = junkSolutions(t);
    r::RelativeOrientationReport report;
    int ret = -1;
    if (!c.run([&] {
            ret = r::relativeOrientationPhotogrammetric(p1.in(), p2.in(), pd, solutions, params,
                                                        report);
        }))
        return;
    c.expectRejected(kRelativeThrows);  // "relativeOrientation in the paper's form"
    checkSolutions(c, ret, solutions, p1.count);
    checkRelativeReport(c, report, ret);
}

namespace {

//! The outputs of findRelativeOrientation and their checks.
struct FindOutputs
{
    FindOutputs(Tape& t, Call& c, int n)
        : R(t, c, "R", 3, 3), tv(t, c, "t", 3, 1), inliers(t, c, "inliers", std::max(n, 0), 1, true)
    {
    }
    OutputArg R, tv, inliers;
    r::RelativeOrientation orientation;

    //! Returns the number of inliers (-1 if unknown).
    int check(Call& c, bool ok, int n)
    {
        c.setPositive(ok);
        c.expectRejected(kFindThrows);
        const std::vector<cv::Mat> Rs = R.check(c, ok), ts = tv.check(c, ok);
        const std::vector<cv::Mat> in = inliers.check(c, ok);
        if (!ok)
        {
            for (const OutputArg* o : {&R, &tv, &inliers})
                c.contract(o->fixedSize() || o->empty(), "an output is not empty after false");
            return -1;
        }
        if (Rs.size() == 1 && Rs[0].total() == 9)
            c.contract(isRotation(Rs[0].ptr<double>(), 1e-6), "R is not a rotation");
        if (ts.size() == 1 && ts[0].total() == 3)
            c.contract(std::abs(cv::norm(ts[0]) - 1) < 1e-6, "|t| = " + num(cv::norm(ts[0])));
        checkRelativeOrientation(c, orientation, "orientation", n);
        return inliers.none() ? -1 : checkInliers(c, in, n, 8);
    }
};

}  // namespace

void fuzzFindRelativeOrientation(Tape& t, Call& c)
{
    PairCase p;
    buildPair(t, c, p);
    const r::RansacParams params = pickRansacParams(t, c);
    const r::RelativeOrientationParams ro = pickRelativeParams(t, c);
    FindOutputs out(t, c, p.n);
    bool ok = false;
    if (!c.run([&] {
            ok = r::findRelativeOrientation(p.p1.in(), p.p2.in(), p.K1.in(), p.d1.in(), p.K2.in(),
                                            p.d2.in(), out.R.out(), out.tv.out(), out.orientation,
                                            out.inliers.out(), params, ro);
        }))
        return;
    out.check(c, ok, p.n);
}

void fuzzFindRelativeOrientationReport(Tape& t, Call& c)
{
    PairCase p;
    buildPair(t, c, p);
    const r::RansacParams params = pickRansacParams(t, c);
    const r::RelativeOrientationParams ro = pickRelativeParams(t, c);
    FindOutputs out(t, c, p.n);
    r::RansacReport report;
    bool ok = false;
    if (!c.run([&] {
            ok = r::findRelativeOrientation(p.p1.in(), p.p2.in(), p.K1.in(), p.d1.in(), p.K2.in(),
                                            p.d2.in(), out.R.out(), out.tv.out(), out.orientation,
                                            out.inliers.out(), params, ro, report);
        }))
        return;
    const int count = out.check(c, ok, p.n);
    checkRansacReport(c, report, ok, count);
}

}  // namespace rfuzz
