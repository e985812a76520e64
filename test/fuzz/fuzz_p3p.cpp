// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Generators of p3p.hpp: spaceResection, solveP3P, the Pope conversions and the
// exterior-orientation <-> rvec/tvec conversions.
#include <cmath>
#include <memory>

#include "fuzz_entries.hpp"

namespace rfuzz {

namespace r = cv::resection;

namespace {

const int kP3PCounts[16] = {3, 4, 3, 4, 3, 4, 3, 4, 3, 4, 0, 1, 2, 5, 10, 4};
const double kPi = 3.14159265358979323846;

//! A pre-filled solution vector: the function must replace, not append.
std::vector<r::ExteriorOrientation> junkSolutions(Tape& t)
{
    std::vector<r::ExteriorOrientation> v(t.pick(4));
    for (r::ExteriorOrientation& eo : v)
        eo.n = 123.0;
    return v;
}

//! P3PParams for the overloads that take them (half of the calls), a documented-bad maxRayError in
//! some; nullptr for the plain overload.
const r::P3PParams* pickP3PParams(Tape& t, Call& c, r::P3PParams& params)
{
    if (t.choose(2, 1) == 0)
        return nullptr;
    static const double rayErrors[8] = {4e-3, 1e-6, 0.1, 1.5, 0.0, -1e-3, 2.0, NAN};
    const int pick = t.choose(8, 4);
    params.approximate = t.choose(2, 1) == 1;
    params.maxRayError = rayErrors[pick];
    c.note("params approximate=" + std::to_string(params.approximate) +
           " maxRayError=" + num(params.maxRayError));
    if (!(params.maxRayError > 0.0 && params.maxRayError <= kPi / 2))
        c.bad(BAD_PARAM, "params.maxRayError");
    return &params;
}

//! The quality outputs of solveP3P with P3PParams: one value per solution, conditioning in
//! [0, 1] (a fixed-size output keeps its size), approximate CV_8U 0/1.
void checkConditioning(Call& c, OutputArg& conditioning, const cv::Mat& approximate, int ret)
{
    const std::vector<cv::Mat> arrays = conditioning.check(c, true);
    const int n = arrays.size() == 1 ? static_cast<int>(arrays[0].total()) : 0;
    if (!conditioning.none() && !conditioning.fixedSize() && arrays.size() <= 1)
        c.contract(n == ret, "conditioning holds " + std::to_string(n) + " values for " +
                                 std::to_string(ret) + " solutions");
    if (!conditioning.fixedSize())
        for (int i = 0; i < n && i < ret; ++i)
        {
            const double q = arrays[0].ptr<double>()[i];
            c.contract(q >= 0.0 && q <= 1.0, "conditioning[" + std::to_string(i) + "] = " + num(q));
        }
    c.contract(
        static_cast<int>(approximate.total()) == ret && (ret == 0 || approximate.type() == CV_8U),
        "approximate holds " + std::to_string(approximate.total()) + " values of type " +
            std::to_string(approximate.type()) + " for " + std::to_string(ret) + " solutions");
    for (int i = 0; i < static_cast<int>(approximate.total()) && approximate.type() == CV_8U; ++i)
        c.contract(approximate.at<uchar>(i) <= 1, "approximate[" + std::to_string(i) + "] = " +
                                                      std::to_string(approximate.at<uchar>(i)));
}

}  // namespace

void fuzzSpaceResection(Tape& t, Call& c)
{
    const int n = pickCount(t, kP3PCounts, 10);
    double fProject = 1;
    const double f = pickPrincipalDistance(t, c, "f", fProject);
    const cv::Matx33d K(fProject, 0, 0, 0, fProject, 0, 0, 0, 1);
    const std::vector<double> noDist;
    const Scene s = makeScene(t, c, n, 1, &K, &noDist);
    std::vector<double> obj = s.objectCoords(), img = photoCoords(s, 0);
    injectSpecials(t, c, obj, "obj");
    injectSpecials(t, c, img, "img");
    maybeMismatch(t, c, img, 2);
    const InputArg o = pointsArg(t, c, "objectPoints", obj, 3);
    const InputArg im = pointsArg(t, c, "imageCoordinates", img, 2);
    classifyCounts(c, o, im, 3, 4);
    markSlopes(c, im, f, "imageCoordinates");
    // "coincident or collinear control points or image points", as the callee sees them.
    if (hasDuplicate(o.values, 3, o.count) || hasDuplicate(im.values, 2, im.count))
        c.bad(BAD_DEGENERATE, "coincident points");
    else if (s.exactCollinear && obj == s.objectCoords())
        c.bad(BAD_DEGENERATE, "collinear points");
    std::vector<r::ExteriorOrientation> solutions = junkSolutions(t);
    r::P3PParams params;
    const r::P3PParams* withParams = pickP3PParams(t, c, params);
    int ret = -1;
    if (!c.run([&] {
            ret = withParams ? r::spaceResection(o.in(), im.in(), f, *withParams, solutions)
                             : r::spaceResection(o.in(), im.in(), f, solutions);
        }))
        return;
    c.expectRejected(kBadInputs | BAD_COUNT | BAD_MISMATCH | BAD_FOCAL | BAD_DEGENERATE |
                     BAD_PARAM);
    c.contract(ret >= 0 && ret <= 4 && ret == static_cast<int>(solutions.size()),
               "returned " + std::to_string(ret) + " with " + std::to_string(solutions.size()) +
                   " solutions");
    for (size_t i = 0; i < solutions.size(); ++i)
    {
        checkExteriorOrientation(c, solutions[i], "solutions[" + std::to_string(i) + "]",
                                 o.count == 4);
        if (i > 0 && o.count == 4)
            c.contract(!(solutions[i].fourthPointError < solutions[i - 1].fourthPointError),
                       "solutions not sorted by fourthPointError");
    }
}

void fuzzSolveP3P(Tape& t, Call& c)
{
    const SingleView v = pickSingleView(t, c, kP3PCounts, 10, "objectPoints", "obj");
    const InputArg &o = v.object, &im = v.image, &k = v.camera, &dist = v.distortion;
    classifyCounts(c, o, im, 3, 4);
    markSlopes(c, im, k, dist, "imagePoints");
    OutputArg rvecs(t, c, "rvecs", 3, 1, false, true), tvecs(t, c, "tvecs", 3, 1, false, true);
    r::P3PParams params;
    const r::P3PParams* withParams = pickP3PParams(t, c, params);
    // the conditioning output in every kind (read last: stored tapes keep their meaning)
    std::unique_ptr<OutputArg> conditioning;
    if (withParams)
        conditioning = std::make_unique<OutputArg>(t, c, "conditioning", 4, 1);
    cv::Mat approximate;
    int ret = -1;
    if (!c.run([&] {
            ret = withParams
                      ? r::solveP3P(o.in(), im.in(), k.in(), dist.in(), *withParams, rvecs.out(),
                                    tvecs.out(), conditioning->out(), approximate)
                      : r::solveP3P(o.in(), im.in(), k.in(), dist.in(), rvecs.out(), tvecs.out());
        }))
        return;
    c.contract(ret >= 0 && ret <= 4, "returned " + std::to_string(ret) + " solutions");
    if (withParams)
        checkConditioning(c, *conditioning, approximate, ret);
    for (OutputArg* out : {&rvecs, &tvecs})
    {
        const std::vector<cv::Mat> arrays = out->check(c, true);
        if (out->kind() == OutputArg::O_VEC_MAT)
            c.contract(static_cast<int>(arrays.size()) == ret,
                       std::to_string(arrays.size()) + " arrays for " + std::to_string(ret) +
                           " solutions");
    }
}

void fuzzPopeToRotationMatrix(Tape& t, Call& c)
{
    Rng rng(t.u32());
    const cv::Vec3d r = randomRotationVector(rng, kPi);
    const double theta = cv::norm(r), s = std::sin(theta / 2);
    cv::Vec4d q(std::cos(theta / 2), r[0] / theta * s, r[1] / theta * s, r[2] / theta * s);
    static const double scales[8] = {3.7, 1e150, 1e-150, 1e300, 1e-300, 0.0, 1.0, 1.0};
    const int choice = t.choose(16, 8);
    if (choice >= 8)
    {
        q *= scales[choice - 8];
        if (choice == 14)
            q = cv::Vec4d(1, 0, 0, 0);
        if (choice == 15)
            q = cv::Vec4d(0, 1, 0, 0);
        c.note("pope x" + num(scales[choice - 8]) + (choice >= 14 ? " axis" : ""));
    }
    std::vector<double> v(q.val, q.val + 4);
    injectSpecials(t, c, v, "pope");
    q = cv::Vec4d(v[0], v[1], v[2], v[3]);
    markPope(c, "pope", v);
    c.note("pope=(" + num(q[0]) + "," + num(q[1]) + "," + num(q[2]) + "," + num(q[3]) + ")");
    cv::Matx33d R;
    if (!c.run([&] { R = r::popeToRotationMatrix(q); }))
        return;
    if (c.finite("R", R.val, 9))
        c.contract(isRotation(R.val, 1e-9), "R is not a rotation");
}

void fuzzRotationMatrixToPope(Tape& t, Call& c)
{
    Rng rng(t.u32());
    bool valid = true;
    cv::Matx33d R = pickRotationMatrix(t, c, rng, valid);
    std::vector<double> v(R.val, R.val + 9);
    injectSpecials(t, c, v, "R");
    const bool changed = !std::equal(v.begin(), v.end(), R.val);
    std::copy(v.begin(), v.end(), R.val);
    markValues(c, "R", v);
    cv::Vec4d q;
    if (!c.run([&] { q = r::rotationMatrixToPope(R); }))
        return;
    if (!c.finite("pope", q.val, 4) || !valid || changed)
        return;
    c.contract(std::abs(cv::norm(q) - 1) < 1e-9 && q[0] >= 0, "pope not unit with d >= 0");
    const cv::Matx33d back = r::popeToRotationMatrix(q);
    c.contract(
        cv::norm(back - R, cv::NORM_INF) < 1e-6,
        "popeToRotationMatrix(result) differs from R by " + num(cv::norm(back - R, cv::NORM_INF)));
}

void fuzzExteriorOrientationToRvecTvec(Tape& t, Call& c)
{
    Rng rng(t.u32());
    r::ExteriorOrientation eo = randomExteriorOrientation(rng);
    bool valid = true;
    eo.R = pickRotationMatrix(t, c, rng, valid);
    consistentPope(eo);  // the conversion reads pope (R is documented to equal its matrix)
    eo.station *= pickScale(t);
    std::vector<double> v = eoValues(eo);
    injectSpecials(t, c, v, "eo");
    valid = valid && std::equal(v.begin(), v.end(), eoValues(eo).begin());
    setEoValues(eo, v);
    markExteriorOrientation(c, eo, "eo");
    c.note("station=(" + num(eo.station[0]) + "," + num(eo.station[1]) + "," + num(eo.station[2]) +
           ")");
    OutputArg rvec(t, c, "rvec", 3, 1), tvec(t, c, "tvec", 3, 1);
    if (!c.run([&] { r::exteriorOrientationToRvecTvec(eo, rvec.out(), tvec.out()); }))
        return;
    const std::vector<cv::Mat> rv = rvec.check(c, true), tv = tvec.check(c, true);
    if (!valid || rv.size() != 1 || rv[0].total() != 3 || !c.findings().empty())
        return;
    const cv::Matx33d Rcv = cv::Matx33d(1, 0, 0, 0, -1, 0, 0, 0, -1) * eo.R;
    const cv::Matx33d back = rotationOf(cv::Vec3d(rv[0].ptr<double>()));
    c.contract(
        cv::norm(back - Rcv, cv::NORM_INF) < 1e-6,
        "R(rvec) differs from diag(1,-1,-1) R by " + num(cv::norm(back - Rcv, cv::NORM_INF)));
}

void fuzzExteriorOrientationFromRvecTvec(Tape& t, Call& c)
{
    Rng rng(t.u32());
    static const double lengths[8] = {kPi, 2 * kPi, 1e155, 1e300, 1e-300, 0.0, 1e10, 4.9e-324};
    cv::Vec3d rv = randomRotationVector(rng, kPi);
    const int choice = t.choose(16, 8);
    if (choice >= 8)
    {
        rv = cv::normalize(rv + cv::Vec3d(1e-3, 0, 0)) * lengths[choice - 8];
        c.note("|rvec|=" + num(lengths[choice - 8]));
    }
    cv::Vec3d tv(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(5, 30));
    tv *= pickScale(t);
    std::vector<double> v(rv.val, rv.val + 3);
    v.insert(v.end(), tv.val, tv.val + 3);
    injectSpecials(t, c, v, "rvec|tvec");
    const InputArg a = matrixArg(t, c, "rvec", &v[0], 3, 1);
    const InputArg b = matrixArg(t, c, "tvec", &v[3], 3, 1);
    markShape(c, a, "rvec", 3, 1);
    markShape(c, b, "tvec", 3, 1);
    r::ExteriorOrientation eo;
    if (!c.run([&] { eo = r::exteriorOrientationFromRvecTvec(a.in(), b.in()); }))
        return;
    checkExteriorOrientation(c, eo, "eo", 0);
    c.contract(eo.n == 0, "eo.n = " + num(eo.n) + " (0 documented)");
}

}  // namespace rfuzz
