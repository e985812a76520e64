// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Generators of the critical-curve functions of p3p.hpp.
#include <cmath>

#include "fuzz_entries.hpp"

namespace rfuzz {

namespace r = cv::resection;

namespace {

const double kPi = 3.14159265358979323846;

//! Two exterior orientations: independent, identical, one station, scaled stations, specials.
void pickPair(Tape& t, Call& c, r::ExteriorOrientation& a, r::ExteriorOrientation& b,
              bool specials = true)
{
    Rng rng(t.u32());
    a = randomExteriorOrientation(rng);
    b = randomExteriorOrientation(rng);
    static const char* const names[8] = {"identical",       "same station",     "same rotation",
                                         "stations x1e300", "stations x1e-300", "stations x1e150",
                                         "base 1e-12",      "R x1e300"};
    const int choice = t.choose(16, 8);
    if (choice >= 8)
        c.note(std::string("pair:") + names[choice - 8]);
    switch (choice)
    {
    case 8: b = a; break;
    case 9: b.station = a.station; break;
    case 10: b.R = a.R; break;
    case 11: a.station *= 1e300, b.station *= 1e300; break;
    case 12: a.station *= 1e-300, b.station *= 1e-300; break;
    case 13: a.station *= 1e150, b.station *= 1e150; break;
    case 14: b = a, b.station[0] += 1e-12; break;
    case 15: b.R = b.R * 1e300; break;
    default: break;
    }
    if (!specials)
        return;
    std::vector<double> v = eoValues(a), w = eoValues(b);
    v.insert(v.end(), w.begin(), w.end());
    injectSpecials(t, c, v, "eo1|eo2");
    setEoValues(a, std::vector<double>(v.begin(), v.begin() + 18));
    setEoValues(b, std::vector<double>(v.begin() + 18, v.end()));
    markExteriorOrientation(c, a, "eo1");
    markExteriorOrientation(c, b, "eo2");
}

//! Four 3-vectors (rvec1, tvec1, rvec2, tvec2) of two OpenCV poses as input arguments.
void pickPosePair(Tape& t, Call& c, InputArg (&args)[4])
{
    r::ExteriorOrientation a, b;
    pickPair(t, c, a, b, false);
    std::vector<double> v;
    for (const r::ExteriorOrientation* eo : {&a, &b})
    {
        const cv::Matx33d Rcv = cv::Matx33d(1, 0, 0, 0, -1, 0, 0, 0, -1) * eo->R;
        const cv::Vec3d rv = rotationVectorOf(Rcv), tv = -(Rcv * eo->station);
        v.insert(v.end(), rv.val, rv.val + 3);
        v.insert(v.end(), tv.val, tv.val + 3);
    }
    injectSpecials(t, c, v, "rvec1|tvec1|rvec2|tvec2");
    static const char* const names[4] = {"rvec1", "tvec1", "rvec2", "tvec2"};
    for (int i = 0; i < 4; ++i)
    {
        args[i] = matrixArg(t, c, names[i], &v[3 * i], 3, 1);
        markShape(c, args[i], names[i], 3, 1);
    }
}

//! The conic contract: finite, symmetric, unit Frobenius norm.
void checkConic(Call& c, const cv::Matx33d& C)
{
    if (!c.finite("C", C.val, 9))
        return;
    const double norm = cv::norm(C);
    c.contract(std::abs(norm - 1) < 1e-9, "C has Frobenius norm " + num(norm));
    c.contract(cv::norm(C - C.t(), cv::NORM_INF) <= 1e-12, "C is not symmetric");
}

//! An image point within 0.7 f of `centre` (or special values); returned as a 1-point argument
//! for the checks of its values and ray slope.
InputArg pickImagePoint(Tape& t, Call& c, double f, cv::Point2d centre, cv::Point2d& p)
{
    p = centre + cv::Point2d(t.uniform(-0.7, 0.7) * f, t.uniform(-0.7, 0.7) * f);
    std::vector<double> v = {p.x, p.y};
    injectSpecials(t, c, v, "imagePoint");
    p = cv::Point2d(v[0], v[1]);
    markValues(c, "imagePoint", v);
    InputArg a;
    a.values = v;
    a.count = 1;
    return a;
}

//! f from the tape with the extreme values the conic formulas must survive (1e160, 1e300, ...).
double pickConicDistance(Tape& t, Call& c)
{
    double project = 1;
    if (t.choose(4, 3) == 3)
    {
        static const double extreme[4] = {1e160, 1e155, 1e200, 1e-160};
        const double f = extreme[t.pick(4)];
        c.bad(BAD_RANGE, "f=" + num(f));
        return f;
    }
    return pickPrincipalDistance(t, c, "f", project);
}

}  // namespace

void fuzzCriticalConic(Tape& t, Call& c)
{
    r::ExteriorOrientation a, b;
    pickPair(t, c, a, b);
    const double f = pickConicDistance(t, c);
    cv::Matx33d C;
    if (!c.run([&] { C = r::criticalConic(a, b, f); }))
        return;
    checkConic(c, C);
}

void fuzzCriticalCurveAngle(Tape& t, Call& c)
{
    r::ExteriorOrientation a, b;
    pickPair(t, c, a, b);
    const double f = pickConicDistance(t, c);
    cv::Point2d p;
    const InputArg pa = pickImagePoint(t, c, std::isfinite(f) ? f : 1.0, {0, 0}, p);
    markSlopes(c, pa, f, "imagePoint");
    double angle = 0;
    if (!c.run([&] { angle = r::criticalCurveAngle(a, b, p, f); }))
        return;
    if (c.finite("angle", angle))
        c.contract(angle >= 0 && angle <= kPi / 2, "angle " + num(angle) + " outside [0, pi/2]");
}

void fuzzCriticalConicPixels(Tape& t, Call& c)
{
    InputArg v[4];
    pickPosePair(t, c, v);
    cv::Matx33d Kp;
    const cv::Matx33d K = pickCamera(t, c, "K", Kp);
    const InputArg k = cameraArg(t, c, "cameraMatrix", K);
    cv::Matx33d C;
    if (!c.run([&] {
            C = r::criticalConicPixels(v[0].in(), v[1].in(), v[2].in(), v[3].in(), k.in());
        }))
        return;
    checkConic(c, C);
}

void fuzzCriticalCurveAnglePixels(Tape& t, Call& c)
{
    InputArg v[4];
    pickPosePair(t, c, v);
    cv::Matx33d Kp;
    const cv::Matx33d K = pickCamera(t, c, "K", Kp);
    const InputArg k = cameraArg(t, c, "cameraMatrix", K);
    std::vector<double> distProject;
    InputArg dist;
    pickDistortion(t, c, "dist", distProject, dist);
    cv::Point2d p;
    const InputArg pa = pickImagePoint(t, c, Kp(0, 0), {Kp(0, 2), Kp(1, 2)}, p);
    markSlopes(c, pa, k, dist, "imagePoint");
    double angle = 0;
    if (!c.run([&] {
            angle = r::criticalCurveAnglePixels(v[0].in(), v[1].in(), v[2].in(), v[3].in(), k.in(),
                                                dist.in(), p);
        }))
        return;
    c.finite("angle", angle);
}

}  // namespace rfuzz
