// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Generators of the conversions of relative_orientation.hpp (relativeOrientationToRt,
// relativeOrientationFromRt, relativeOrientationFromAngles), and the checks of a
// RelativeOrientation.
#include <cmath>
#include <cstring>
#include <limits>

#include "fuzz_entries.hpp"
#include "fuzz_relative.hpp"

namespace rfuzz {

namespace r = cv::resection;

namespace {

const double kPi = 3.14159265358979323846;

//! Five angles from the tape: canonical random ones (most), huge, gimbal (phi = pi/2), zero, tiny.
std::vector<double> pickAngles(Tape& t, Call& c)
{
    Rng rng(t.u32());
    std::vector<double> a = {rng.uniform(-kPi / 2, kPi / 2), rng.uniform(-kPi, kPi),
                             rng.uniform(-kPi, kPi), rng.uniform(-kPi / 2, kPi / 2),
                             rng.uniform(-kPi, kPi)};
    const int choice = t.choose(16, 12);
    static const char* const names[4] = {"x1e300", "phi=pi/2", "zero", "x1e-300"};
    if (choice >= 12)
        c.note(std::string("angles ") + names[choice - 12]);
    for (size_t i = 0; i < a.size(); ++i)
        if (choice == 12)
            a[i] *= 1e300;
        else if (choice == 13 && (i == 0 || i == 3))
            a[i] = kPi / 2;
        else if (choice == 14)
            a[i] = 0;
        else if (choice == 15)
            a[i] *= 1e-300;
    injectSpecials(t, c, a, "angles");
    for (double x : a)  // scalars: finite, but no range rule
        if (!std::isfinite(x))
            c.bad(BAD_NONFINITE, "angle");
    c.note("angles=(" + num(a[0]) + "," + num(a[1]) + "," + num(a[2]) + "," + num(a[3]) + "," +
           num(a[4]) + ")");
    return a;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

void checkRelativeOrientation(Call& c, const r::RelativeOrientation& ro, const std::string& name,
                              int n, bool canonical, double tol)
{
    const double angles[5] = {ro.phi1, ro.kappa1, ro.omega2, ro.phi2, ro.kappa2};
    const double stats[3] = {ro.yParallaxRms, ro.rmsError, ro.eigenvalue};
    bool ok = c.finite(name + ".angles", angles, 5) && c.finite(name + ".m", ro.m.val, 9) &&
              c.finite(name + ".n", ro.n.val, 9) &&
              c.finite(name + ".baseDirection", ro.baseDirection.val, 3) &&
              c.finite(name + ".yParallaxRms/rmsError/eigenvalue", stats, 3) &&
              c.finite(name + ".approximation", ro.approximation.data(), ro.approximation.size());
    if (!ok)
        return;
    c.contract(isRotation(ro.m.val, tol) && isRotation(ro.n.val, tol),
               name + ".m or .n is not a rotation");
    const cv::Vec3d row0(ro.m(0, 0), ro.m(0, 1), ro.m(0, 2));
    c.contract(cv::norm(ro.baseDirection - row0) < tol,
               name + ".baseDirection is not the first row of m");
    if (n >= 0)
        c.contract(ro.pointsInFront >= 0 && ro.pointsInFront <= n,
                   name + ".pointsInFront = " + std::to_string(ro.pointsInFront));
    if (!canonical)
        return;
    const double eps = 1e-12;
    c.contract(std::abs(ro.phi1) <= kPi / 2 + eps && std::abs(ro.phi2) <= kPi / 2 + eps,
               name + " phi1/phi2 outside [-pi/2, pi/2]: " + num(ro.phi1) + " " + num(ro.phi2));
    for (double a : {ro.kappa1, ro.omega2, ro.kappa2})
        c.contract(a > -kPi - eps && a <= kPi + eps,
                   name + " kappa1/omega2/kappa2 " + num(a) + " outside (-pi, pi]");
    c.contract(std::abs(ro.m(1, 2)) < 1e-12 && ro.m(2, 2) >= -1e-12,
               name + ".m: m23 = " + num(ro.m(1, 2)) + ", m33 = " + num(ro.m(2, 2)));
}

void fuzzRelativeOrientationToRt(Tape& t, Call& c)
{
    const std::vector<double> a = pickAngles(t, c);
    r::RelativeOrientation ro;
    ro.phi1 = a[0], ro.kappa1 = a[1], ro.omega2 = a[2], ro.phi2 = a[3], ro.kappa2 = a[4];
    // m, n and baseDirection are documented as unused (rebuilt from the angles): junk, not marked.
    static const double junk[4] = {0.0, std::numeric_limits<double>::quiet_NaN(), 3.0, 1e300};
    const int j = t.pick(4);
    ro.m = cv::Matx33d::all(junk[j]);
    ro.n = cv::Matx33d::all(junk[j]);
    ro.baseDirection = cv::Vec3d::all(junk[j]);
    c.note("m/n=" + num(junk[j]));
    OutputArg R(t, c, "R", 3, 3), tv(t, c, "t", 3, 1);
    if (!c.run([&] { r::relativeOrientationToRt(ro, R.out(), tv.out()); }))
        return;
    const std::vector<cv::Mat> Rs = R.check(c, true), ts = tv.check(c, true);
    if (!c.findings().empty())
        return;
    if (Rs.size() == 1 && Rs[0].total() == 9)
        c.contract(isRotation(Rs[0].ptr<double>(), R.wroteFloat() ? 1e-6 : 1e-9),
                   "R is not a rotation");
    if (ts.size() == 1 && ts[0].total() == 3)
        c.contract(std::abs(cv::norm(ts[0]) - 1) < 1e-6, "|t| = " + num(cv::norm(ts[0])));
}

void fuzzRelativeOrientationFromRt(Tape& t, Call& c)
{
    Rng rng(t.u32());
    bool valid = true;
    const cv::Matx33d R = pickRotationMatrix(t, c, rng, valid);
    cv::Vec3d tv = cv::normalize(randomRotationVector(rng, 1.0) + cv::Vec3d(1e-3, 0, 0));
    static const char* const names[4] = {"t=0", "t=(1,0,0)", "t=denormal", "t=(0,1e-300,0)"};
    const int choice = t.choose(16, 12);
    if (choice >= 12)
    {
        static const cv::Vec3d special[4] = {
            {0, 0, 0}, {1, 0, 0}, {4.9e-324, 0, 0}, {0, 1e-300, 0}};
        tv = special[choice - 12];
        c.note(names[choice - 12]);
    }
    else
        tv *= pickScale(t);
    std::vector<double> v(R.val, R.val + 9);
    v.insert(v.end(), tv.val, tv.val + 3);
    injectSpecials(t, c, v, "R|t");
    const InputArg Ra = matrixArg(t, c, "R", &v[0], 3, 3), ta = matrixArg(t, c, "t", &v[9], 3, 1);
    markShape(c, Ra, "R", 3, 3);
    markShape(c, ta, "t", 3, 1);
    r::RelativeOrientation ro;
    if (!c.run([&] { ro = r::relativeOrientationFromRt(Ra.in(), ta.in()); }))
        return;
    // R to within 1e-6 (the header's tolerance; float inputs); not a rotation: finite results only.
    checkRelativeOrientation(c, ro, "result", -1, valid, valid ? 1e-6 : 1e300);
    c.contract(
        ro.candidates == 0 && ro.approximation.empty() && ro.rmsError == 0 && ro.yParallaxRms == 0,
        "statistics fields not zero / approximation not empty");
}

void fuzzRelativeOrientationFromAngles(Tape& t, Call& c)
{
    const std::vector<double> a = pickAngles(t, c);
    r::RelativeOrientation ro;
    if (!c.run([&] { ro = r::relativeOrientationFromAngles(a[0], a[1], a[2], a[3], a[4]); }))
        return;
    checkRelativeOrientation(c, ro, "result", -1, false);
    const double back[5] = {ro.phi1, ro.kappa1, ro.omega2, ro.phi2, ro.kappa2};
    for (int i = 0; i < 5; ++i)
        c.contract(sameBits(back[i], a[i]) || (std::isnan(back[i]) && std::isnan(a[i])),
                   "angle " + std::to_string(i) + " not as given: " + num(back[i]));
}

}  // namespace rfuzz
