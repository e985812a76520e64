// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Generators of absolute_orientation.hpp: estimateSimilarity3D and estimateSimilarity3DRansac, both
// overloads each (angles.hpp is in fuzz_angles.cpp).
#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>

#include "fuzz_block.hpp"

namespace rfuzz {

namespace r = cv::resection;

namespace {

const double kPi = 3.14159265358979323846;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

//! 3-19 (most), 3, 4, 5, 10, 30-100; hostile: 0, 1, 2, 100-310.
const int kSimCounts[16] = {-3, -3, -3, -3, -3, -3, 3, 4, 5, 10, -30, 3, 0, 1, 2, -100};

//! Shapes of the model set (Tape::choose(16, 8): 0-7 general).
enum SimShape
{
    SIM_GENERAL = 0,
    SIM_COPLANAR = 8,
    SIM_COLLINEAR = 9,
    SIM_COINCIDENT = 10,
    SIM_DUP_SOME = 11,
    SIM_TINY = 12,
    SIM_UTM = 13,
    SIM_NEAR_COLLINEAR = 14,
    SIM_MIRROR = 15
};

//! One case of estimateSimilarity3D[Ransac], built from the tape.
struct SimCase
{
    InputArg model, object, weights;
    int method = 0, n = 0, shape = 0, noise = 0;
    cv::Matx33d R;  // truth
    cv::Vec3d tvec;
    double scale = 1, spread = 1;  // spread: RMS extent of the object set, object units
    bool exact = false;            // noise-free, outlier-free, no specials, CV_64F as built
    bool degenerate = false;       // the points of positive weight are coincident or collinear
    // weight ratio 1e300: the rounding of the heavy point's centring outweighs the scatter of
    // the others (rank 1 in double): no truth expected
    bool extremeWeights = false;
    std::vector<double> w;  // weights as the callee sees them (empty: all 1)
};

//! Model points of a shape, unscaled (box [-4, 4]^3).
std::vector<cv::Vec3d> simModel(Rng& rng, int n, int shape)
{
    std::vector<cv::Vec3d> m(n);
    const cv::Vec3d P(rng.below(5) - 2, rng.below(5) - 2, rng.below(5) - 2);
    cv::Vec3d D(rng.below(5) - 2, rng.below(5) - 2, rng.below(3) - 1);
    if (D == cv::Vec3d(0, 0, 0))
        D = cv::Vec3d(1, 0, 0);
    for (int i = 0; i < n; ++i)
    {
        m[i] = cv::Vec3d(rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4, 4));
        if (shape == SIM_COPLANAR)
            m[i][2] = 0;
        else if (shape == SIM_COLLINEAR || shape == SIM_NEAR_COLLINEAR)
            m[i] = P + std::ldexp(i - n / 2, -7) * D;  // exactly representable
        else if (shape == SIM_COINCIDENT)
            m[i] = P;
        else if (shape == SIM_TINY)
            m[i] *= 1e-9;
        if (shape == SIM_NEAR_COLLINEAR)
            m[i][2] += 1e-12 * rng.uniform(-1, 1);
    }
    if (shape == SIM_DUP_SOME && n >= 4)
        m[n - 1] = m[0];
    return m;
}

/** Weights (Tape::choose(16, 5)): none, ones, random (Mat 1xN 64F, Nx1 32F), some zero; hostile:
all zero, a negative, NaN, N + 1, all zero but two, +inf, 2xN, CV_32S, 1e300, denormal, 1e-300.
Sets s.w and s.degenerate (fewer than 3 or degenerate positive-weight points). */
void pickWeights(Tape& t, Call& c, SimCase& s, Rng& rng)
{
    const int n = s.n, choice = t.choose(16, 5);
    c.note("weights:" + std::to_string(choice));
    if (choice == 0 || n <= 0)
        return;
    std::vector<double> w(n, 1.0);
    for (double& x : w)
        x = choice == 1 ? 1.0 : rng.uniform(0.1, 2.0);
    if (choice == 4)
        std::fill(w.begin(), w.begin() + std::max(0, n - 3) / 2, 0.0);
    if (choice == 5 || choice == 9)
        std::fill(w.begin(), w.end() - (choice == 9 ? std::min(n, 2) : 0), 0.0);
    const int at = rng.below(n);
    if (choice == 6)
        w[at] = -0.5;
    if (choice == 7)
        w[at] = kNaN;
    if (choice == 8)
        w.push_back(1.0);
    if (choice == 10)
        w[at] = kInf;
    if (choice == 13)
        w[at] = 1e300;
    if (choice == 14)
        std::fill(w.begin(), w.end(), std::numeric_limits<double>::denorm_min());
    if (choice == 15)
        std::fill(w.begin(), w.end() - 1, 1e-300), s.extremeWeights = true;
    InputArg& a = s.weights;
    a.holder = InputArg::H_MAT;
    if (choice == 1)
        a.vd = w, a.holder = InputArg::H_VD;
    else if (choice == 3)
        cv::Mat(w).convertTo(a.mat, CV_32F);
    else if (choice == 11)
        a.mat = cv::repeat(cv::Mat(w).t(), 2, 1), c.bad(BAD_LAYOUT, "weights 2xN");
    else if (choice == 12)
        cv::Mat(w).convertTo(a.mat, CV_32S), c.bad(BAD_DEPTH, "weights CV_32S");
    else
        a.mat = cv::Mat(w).t();
    cv::Mat seen;
    (choice == 1 ? cv::Mat(a.vd) : a.mat).convertTo(seen, CV_64F);
    s.w.assign(seen.ptr<double>(), seen.ptr<double>() + seen.total());
    if (choice == 11)
        s.w.resize(static_cast<size_t>(n));
    markValues(c, "weights", s.w);
    if (static_cast<int>(s.w.size()) != n)
        c.bad(BAD_MISMATCH, "weights " + std::to_string(s.w.size()) + " vs " + std::to_string(n));
    bool negative = false, positive = false;
    int count = 0;
    for (double x : s.w)
        negative = negative || x < 0, positive = positive || x > 0, count += x > 0;
    if (negative || !positive)
        c.bad(BAD_PARAM, negative ? "negative weight" : "all weights zero");
    if (choice != 11 && choice != 12 && count < 3)
        s.degenerate = true;
}

void buildSimCase(Tape& t, Call& c, SimCase& s, bool withWeights)
{
    s.n = pickCount(t, kSimCounts, 12);
    Rng rng(t.u32());
    s.shape = t.choose(16, 8);
    s.shape = s.shape < 8 ? SIM_GENERAL : s.shape;
    const double factor = pickScale(t);
    s.noise = t.choose(4, 2);  // 0 exact, 1 noise 1e-3, 2 10-40 % outliers, 3 all outliers
    c.note("n=" + std::to_string(s.n) + " shape=" + std::to_string(s.shape) + " x" + num(factor) +
           " noise=" + std::to_string(s.noise));
    s.R = rotationOf(randomRotationVector(rng, kPi));
    s.scale = std::exp(rng.uniform(-3, 3));
    s.tvec = cv::Vec3d(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)) * factor;
    if (s.shape == SIM_UTM)
        s.tvec += cv::Vec3d(5e5, 4e6, 100) * factor;
    if (s.shape == SIM_TINY)
        s.tvec *= 1e-9;
    const std::vector<cv::Vec3d> m = simModel(rng, s.n, s.shape);
    const double outlierShare = s.noise == 2 ? rng.uniform(0.1, 0.4) : (s.noise == 3 ? 1.0 : 0.0);
    std::vector<double> model, object;
    for (int i = 0; i < s.n; ++i)
    {
        cv::Vec3d mi = m[i] * factor, mm = mi;
        if (s.shape == SIM_MIRROR)
            mm[2] = -mm[2];
        cv::Vec3d oi = s.scale * (s.R * mm) + s.tvec;
        if (s.noise == 1)
            oi += cv::Vec3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) * 1e-3 *
                  s.scale * factor;
        if (rng.unit() < outlierShare)
            oi = s.tvec +
                 cv::Vec3d(rng.uniform(-40, 40), rng.uniform(-40, 40), rng.uniform(-40, 40)) *
                     s.scale * factor;
        model.insert(model.end(), mi.val, mi.val + 3);
        object.insert(object.end(), oi.val, oi.val + 3);
    }
    s.spread = 4 * s.scale * factor * (s.shape == SIM_TINY ? 1e-9 : 1.0);
    const std::vector<double> model0 = model, object0 = object;
    injectSpecials(t, c, model, "model");
    injectSpecials(t, c, object, "object");
    maybeMismatch(t, c, object, 3);
    s.model = pointsArg(t, c, "modelPoints", model, 3);
    s.object = pointsArg(t, c, "objectPoints", object, 3);
    classifyCounts(c, s.model, s.object, 3, INT_MAX);
    if (withWeights)
        pickWeights(t, c, s, rng);
    static const int methods[8] = {0, 1, 2, 0, 1, 2, -1, INT_MAX};
    s.method = methods[t.choose(8, 6)];
    c.note("scaleMethod=" + std::to_string(s.method));
    if (s.method < 0 || s.method > 2)
        c.bad(BAD_ENUM, "scaleMethod " + std::to_string(s.method));
    const bool untouched = s.model.values == model0 && s.object.values == object0;
    if (untouched && (s.shape == SIM_COLLINEAR || s.shape == SIM_COINCIDENT))
        s.degenerate = true;
    s.exact = untouched && !s.degenerate && !s.extremeWeights && s.n >= 3 &&
              s.shape != SIM_NEAR_COLLINEAR && factor <= 1e140 && factor >= 1e-140;
    if (s.exact)
        c.note("[exact]");
    if (s.degenerate)
        c.note("[degenerate]");
}

//! |v| without underflow or overflow of the squares (sets of 1e-300 or 1e150).
double norm3(const cv::Vec3d& v)
{
    const double m = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
    return m > 0 && std::isfinite(m) ? m * cv::norm(v / m) : std::abs(m);
}

//! Residuals |object - (scale R model + t)| of the values as the callee saw them.
std::vector<double> simResiduals(const SimCase& s, const cv::Matx33d& R, const cv::Vec3d& t,
                                 double scale)
{
    std::vector<double> out;
    const std::vector<double>&m = s.model.values, &o = s.object.values;
    for (size_t i = 0; 3 * i + 2 < m.size() && 3 * i + 2 < o.size(); ++i)
    {
        const cv::Vec3d mi(&m[3 * i]), oi(&o[3 * i]);
        out.push_back(norm3(oi - (scale * (R * mi) + t)));
    }
    return out;
}

//! The documented answer of a false return: R = I, t = 0, scale = 0.
void checkFalse(Call& c, const cv::Matx33d& R, const cv::Vec3d& t, double scale)
{
    c.contract(R == cv::Matx33d::eye() && t == cv::Vec3d(0, 0, 0) && scale == 0,
               "false returned without R = I, t = 0, scale = 0 (scale " + num(scale) + ")");
}

//! Checks of a true return; the truth is compared for noise-free sets (RANSAC: also with outliers).
void checkTrue(Call& c, const SimCase& s, const cv::Matx33d& R, const cv::Vec3d& t, double scale,
               bool ransac)
{
    if (!c.finite("R", R.val, 9) || !c.finite("t", t.val, 3) || !c.finite("scale", scale))
        return;
    c.contract(isRotation(R.val, 1e-9),
               "R is not a rotation (det " + num(cv::determinant(R)) + ")");
    c.contract(scale > 0, "scale = " + num(scale) + " (> 0 documented)");
    if (s.method == r::SIMILARITY_SCALE_FIXED)
        c.contract(scale == 1, "scale = " + num(scale) + " with SIMILARITY_SCALE_FIXED");
    if (!s.exact || (s.noise != 0 && !(ransac && s.noise == 2)) || !(scale > 0))
        return;
    if (s.shape == SIM_MIRROR)
        return;  // the best proper rotation of a mirrored set is not the truth
    // SIMILARITY_SCALE_FIXED: the rigid motion of sets of different scale; only R is the truth.
    const bool fixed = s.method == r::SIMILARITY_SCALE_FIXED;
    const double dR = cv::norm(R - s.R, cv::NORM_INF);
    const double ds = fixed ? 0.0 : std::abs(scale / s.scale - 1);
    const double dt = fixed ? 0.0 : cv::norm(t - s.tvec) / (cv::norm(s.tvec) + s.spread);
    c.contract(dR < 1e-6 && ds < 1e-6 && dt < 1e-6,
               "noise-free set not recovered: |R - R0| = " + num(dR) +
                   ", scale/scale0 - 1 = " + num(ds) + ", |t - t0| rel = " + num(dt));
}

//! The report of a true return (plain variant: rmsError over all points, weighted).
void checkReport(Call& c, const SimCase& s, const r::SimilarityReport& rep, const cv::Matx33d& R,
                 const cv::Vec3d& t, double scale, bool ransac)
{
    if (!c.finite("report.rmsError", rep.rmsError) ||
        !c.finite("report.reflectionRmsError", rep.reflectionRmsError) ||
        !c.finite("report.residuals", rep.residuals.data(), rep.residuals.size()))
        return;
    c.contract(rep.rmsError >= 0 && rep.reflectionRmsError >= 0, "negative RMS in the report");
    c.contract(static_cast<int>(rep.residuals.size()) == s.n,
               "report.residuals has " + std::to_string(rep.residuals.size()) + " for " +
                   std::to_string(s.n) + " points");
    if (rep.reflection)
        c.contract(rep.reflectionRmsError < 0.5 * rep.rmsError,
                   "reflection set with reflectionRmsError " + num(rep.reflectionRmsError) +
                       " >= rmsError / 2 = " + num(rep.rmsError / 2));
    // (with SIMILARITY_SCALE_FIXED neither fit is exact for a scale != 1: no expectation)
    if (s.exact && s.noise == 0 && s.shape == SIM_MIRROR && s.n >= 4 &&
        s.method != r::SIMILARITY_SCALE_FIXED)
        c.contract(rep.reflection, "mirrored noise-free set without the reflection diagnosis");
    if (s.exact && s.noise == 0 && s.shape != SIM_MIRROR && s.shape != SIM_COPLANAR)
        c.contract(!rep.reflection, "noise-free proper set diagnosed as a reflection");
    const std::vector<double> res = simResiduals(s, R, t, scale);
    if (res.size() != rep.residuals.size())
        return;
    double num2 = 0, den = 0, extent = 0, wmax = 0, rmax = 0;
    for (double x : s.w)
        wmax = std::max(wmax, x);
    for (double x : res)
        rmax = std::max(rmax, x);
    const double unit = rmax > 0 ? rmax : 1.0;  // residuals of 1e-300: no underflow of squares
    for (size_t i = 0; i < res.size(); ++i)
    {
        const double tol = 1e-9 * (norm3(cv::Vec3d(&s.object.values[3 * i])) + norm3(t) +
                                   scale * norm3(cv::Vec3d(&s.model.values[3 * i])));
        extent = std::max(extent, tol);
        if (!std::isfinite(res[i]) || !std::isfinite(tol))
            return;  // the harness' own recomputation overflowed
        if (!(std::abs(res[i] - rep.residuals[i]) <= tol + 1e-300))
        {
            c.find(K_CONTRACT, "report.residuals[" + std::to_string(i) +
                                   "] = " + num(rep.residuals[i]) +
                                   ", |object - (sRm + t)| = " + num(res[i]));
            return;
        }
        const double wi = s.w.empty() ? 1.0 : s.w[i] / wmax;  // denormal weights: no underflow
        num2 += wi * (res[i] / unit) * (res[i] / unit);
        den += wi;
    }
    if (ransac || !(den > 0) || !std::isfinite(num2 / den))
        return;
    const double rms = unit * std::sqrt(num2 / den);
    c.contract(
        std::abs(rms - rep.rmsError) <= 1e-6 * rms + 10 * extent,
        "report.rmsError = " + num(rep.rmsError) + ", weighted RMS of the residuals " + num(rms));
}

const unsigned kSimThrows = kBadInputs | BAD_COUNT | BAD_MISMATCH | BAD_PARAM | BAD_ENUM;

void runSimilarity(Tape& t, Call& c, bool withReport)
{
    SimCase s;
    buildSimCase(t, c, s, true);
    cv::Matx33d R(7, 7, 7, 7, 7, 7, 7, 7, 7);
    cv::Vec3d tv(7, 7, 7);
    double scale = 7;
    r::SimilarityReport rep;
    rep.rmsError = rep.reflectionRmsError = -7;
    rep.residuals.assign(2, 7.0);
    bool ok = false;
    if (!c.run([&] {
            ok = withReport ? r::estimateSimilarity3D(s.model.in(), s.object.in(), R, tv, scale,
                                                      s.weights.in(), s.method, rep)
                            : r::estimateSimilarity3D(s.model.in(), s.object.in(), R, tv, scale,
                                                      s.weights.in(), s.method);
        }))
        return;
    c.expectRejected(kSimThrows);
    c.setPositive(ok);
    if (!ok)
    {
        checkFalse(c, R, tv, scale);
        if (withReport)
            c.contract(rep.rmsError == 0 && rep.reflectionRmsError == 0 && !rep.reflection &&
                           rep.residuals.empty(),
                       "false returned without a zero report and empty residuals");
        c.contract(!(s.exact && s.noise == 0),
                   "false returned for a non-degenerate noise-free set");
        return;
    }
    c.contract(!s.degenerate, "true returned for a degenerate (coincident/collinear) set");
    checkTrue(c, s, R, tv, scale, false);
    if (withReport)
        checkReport(c, s, rep, R, tv, scale, false);
}

void runSimilarityRansac(Tape& t, Call& c, bool withReport)
{
    SimCase s;
    buildSimCase(t, c, s, false);
    r::RansacParams p = pickRansacParams(t, c);
    if (p.threshold == r::RansacParams().threshold)  // the tape's ordinary choice: object units
    {
        p.threshold = (s.noise == 1 ? 5e-3 : 1e-6) * s.spread;
        c.note("threshold=" + num(p.threshold));
        if (!(p.threshold > 0) || !std::isfinite(p.threshold))
            c.bad(BAD_PARAM, "threshold");
    }
    OutputArg inliers(t, c, "inliers", std::max(s.n, 0), 1, true);
    cv::Matx33d R(7, 7, 7, 7, 7, 7, 7, 7, 7);
    cv::Vec3d tv(7, 7, 7);
    double scale = 7;
    r::SimilarityReport rep;
    r::RansacReport rr;
    bool ok = false;
    if (!c.run([&] {
            ok = withReport
                     ? r::estimateSimilarity3DRansac(s.model.in(), s.object.in(), R, tv, scale,
                                                     inliers.out(), p, s.method, rep, rr)
                     : r::estimateSimilarity3DRansac(s.model.in(), s.object.in(), R, tv, scale,
                                                     inliers.out(), p, s.method);
        }))
        return;
    c.expectRejected(kSimThrows);
    c.setPositive(ok);
    const std::vector<cv::Mat> in = inliers.check(c, ok);
    if (!ok)
    {
        checkFalse(c, R, tv, scale);
        c.contract(inliers.fixedSize() || inliers.empty(), "inliers not empty after false");
        if (withReport)
        {
            checkRansacReport(c, rr, ok, -1);
            if (s.degenerate && s.w.empty())
                c.contract(rr.stopReason == r::RANSAC_STOP_DEGENERATE,
                           "degenerate set stopped with reason " + std::to_string(rr.stopReason));
        }
        return;
    }
    c.contract(!s.degenerate || !s.w.empty(), "true returned for a degenerate set");
    checkTrue(c, s, R, tv, scale, true);
    const int count = inliers.none() ? -1 : checkInliers(c, in, s.n, 3);
    // "ascending indices of the pairs within params.threshold of the returned similarity"
    const std::vector<double> res = simResiduals(s, R, tv, scale);
    if (count >= 0 && static_cast<int>(res.size()) == s.n && in.size() == 1)
    {
        std::vector<char> isIn(s.n, 0);
        for (int i = 0; i < count; ++i)
            if (in[0].ptr<double>()[i] >= 0 && in[0].ptr<double>()[i] < s.n)
                isIn[static_cast<int>(in[0].ptr<double>()[i])] = 1;
        for (int i = 0; i < s.n; ++i)
        {
            const double slack = 1e-9 * (s.spread + cv::norm(tv)) + 1e-9 * p.threshold;
            if ((isIn[i] && res[i] > p.threshold + slack) ||
                (!isIn[i] && res[i] < p.threshold - slack))
            {
                c.find(K_CONTRACT, "point " + std::to_string(i) + (isIn[i] ? " in" : " not in") +
                                       " the inliers at distance " + num(res[i]) + ", threshold " +
                                       num(p.threshold));
                break;
            }
        }
    }
    if (!withReport)
        return;
    checkRansacReport(c, rr, ok, count);
    c.contract(rr.minimumSupport >= 3 && rr.inlierCount >= rr.minimumSupport,
               "inlierCount " + std::to_string(rr.inlierCount) + " below minimumSupport " +
                   std::to_string(rr.minimumSupport) + " (>= 3) on success");
    checkReport(c, s, rep, R, tv, scale, true);
}

}  // namespace

void fuzzEstimateSimilarity3D(Tape& t, Call& c) { runSimilarity(t, c, false); }
void fuzzEstimateSimilarity3DReport(Tape& t, Call& c) { runSimilarity(t, c, true); }
void fuzzEstimateSimilarity3DRansac(Tape& t, Call& c) { runSimilarityRansac(t, c, false); }
void fuzzEstimateSimilarity3DRansacReport(Tape& t, Call& c) { runSimilarityRansac(t, c, true); }

}  // namespace rfuzz
