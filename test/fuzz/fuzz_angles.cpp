// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Generators of angles.hpp: rotationToAngles, anglesToRotation and their OpenCV forms, checked
// against an independent product of the elementary matrices (referenceRotation).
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
const double kInf = std::numeric_limits<double>::infinity();

const cv::Matx33d kF(1, 0, 0, 0, -1, 0, 0, 0, -1);

//! Orthonormality error max |M M^T - I| and |det M - 1|; +inf if not finite.
double rotationError(const cv::Matx33d& M)
{
    double e = std::abs(cv::determinant(M) - 1);
    for (double v : (M * M.t() - cv::Matx33d::eye()).val)
        e = std::max(e, std::abs(v));
    return std::isfinite(e) ? e : kInf;
}

//! An order argument: mostly ANGLE_ORDER_ADAPTIVE (or fixed ones with `fixedOnly`); hostile
//! values -2, 3, INT_MIN, INT_MAX (and -1 when fixedOnly). Marks BAD_ENUM.
int pickOrder(Tape& t, Call& c, bool fixedOnly)
{
    static const int ordinary[8] = {-1, -1, -1, 0, 1, 2, 0, -1};
    static const int hostile[8] = {-2, 3, INT_MIN, INT_MAX, -1, 4, -1, 100};
    const int choice = t.choose(16, 8);
    int order = choice < 8 ? ordinary[choice] : hostile[choice - 8];
    if (fixedOnly && choice < 8 && order == -1)
        order = choice % 3;
    c.note("order=" + std::to_string(order));
    if (order < (fixedOnly ? 0 : -1) || order > 2)
        c.bad(BAD_ENUM, "order " + std::to_string(order));
    return order;
}

//! Middle slot of an order (Phi for 0 and 1, Omega for 2) and its left factor's slot.
int middleSlot(int order) { return order == 2 ? 0 : 1; }
int leftSlot(int order) { return order == 0 ? 0 : 2; }

/** A rotation M for rotationToAngles: pickRotationMatrix (random, 180 degrees, identity, ...,
reflection, random matrix, x1e300) or, from a second byte, the gimbal locks (|M13|, |M31| or |M32|
exactly 1) and the switch points of the adaptive rule (|M13| or |M31| exactly 0.8 or 0.8 +- 1 ulp).
*/
cv::Matx33d pickAnglesRotation(Tape& t, Call& c, Rng& rng)
{
    bool valid = true;
    cv::Matx33d M = pickRotationMatrix(t, c, rng, valid);
    const int special = t.choose(16, 10);
    if (special < 10)
        return M;
    const double a = rng.uniform(-kPi, kPi), b = rng.uniform(-kPi, kPi);
    static const double sines[3] = {0.8, 0.8000000000000002, 0.7999999999999999};
    const double sn = special <= 12 ? 1.0 : sines[special - 13];
    const double sign = (rng.below(2) ? 1.0 : -1.0);
    const double cs = std::sqrt(std::max(0.0, 1 - sn * sn));
    // M = [w][p][k] with sin p = sign * sn built from exact factors: M13 = -sin p.
    const int order = special <= 12 ? special - 10 : rng.below(2);
    const cv::Vec3d ang(a, std::atan2(sign * sn, cs), b);
    const cv::Vec3d angO(std::atan2(sign * sn, cs), a, b);  // order 2: the middle is Omega
    M = referenceRotation(order == 2 ? angO : ang, order);
    if (special <= 12)  // an exact lock: cos(pi/2) = 6e-17 made 0 (still a rotation to 1e-16)
        for (double& x : M.val)
            x = std::abs(x) < 1e-15 ? 0.0 : x;
    c.note("M:special " + std::to_string(special) + " order " + std::to_string(order));
    return M;
}

struct AnglesInput
{
    InputArg arg;
    bool rvec = false;
    cv::Matx33d M;          // the photogrammetric rotation the callee should see (R: converted)
    double error = kInf;    // its orthonormality error (kInf: not a readable 3x3)
    double slack = 0;       // rounding of the caller's conversion (Rodrigues of a long rvec)
    bool readable = false;  // a 3x3 (or 3-vector) of finite values was passed
};

//! Marks BAD_PARAM when the values seen are not a rotation to 1e-5 (clearly beyond 1e-6).
void classifyRotation(Call& c, AnglesInput& in, const std::vector<double>& v)
{
    if (v.size() != 9)
        return;
    const cv::Matx33d m(v.data());
    in.M = m;
    in.error = rotationError(m);
    in.readable = true;
    bool finite = true;
    for (double x : v)
        finite = finite && std::isfinite(x);
    if (finite && in.error > 1e-5)
        c.bad(BAD_PARAM, "not a rotation: error " + num(in.error));
}

void checkAngles(Call& c, const AnglesInput& in, int order, int used, const cv::Vec3d& a)
{
    if (!c.finite("angles", a.val, 3))
        return;
    c.contract(used >= 0 && used <= 2, "returned order " + std::to_string(used));
    if (used < 0 || used > 2)
        return;
    if (order >= 0)
        c.contract(used == order, "returned order " + std::to_string(used) + " for fixed order " +
                                      std::to_string(order));
    const cv::Matx33d& M = in.M;
    if (!in.readable || in.error > 1e-7)
        return;
    if (order == -1)
    {
        const int rule = std::abs(M(0, 2)) <= 0.8 ? 0 : (std::abs(M(2, 0)) <= 0.8 ? 1 : 2);
        c.contract(used == rule, "adaptive order " + std::to_string(used) + ", the rule of 4.(3) " +
                                     "gives " + std::to_string(rule) + " (M13 " + num(M(0, 2)) +
                                     ", M31 " + num(M(2, 0)) + ")");
    }
    const int mid = middleSlot(used);
    for (int k = 0; k < 3; ++k)
    {
        const bool ok = k == mid ? std::abs(a[k]) <= kPi / 2 : (a[k] > -kPi && a[k] <= kPi);
        if (!ok)
            c.find(K_CONTRACT, "angles[" + std::to_string(k) + "] = " + num(a[k]) +
                                   " outside its range for order " + std::to_string(used));
    }
    if (order == -1)
        c.contract(std::abs(std::cos(a[mid])) >= 0.6 - 1e-12,
                   "adaptive order with |cos middle| = " + num(std::abs(std::cos(a[mid]))));
    // cos of the middle angle exactly 0: the two entries that carry it are zero
    const bool lock = used == 0   ? M(1, 2) == 0 && M(2, 2) == 0
                      : used == 1 ? M(1, 0) == 0 && M(0, 0) == 0
                                  : M(0, 1) == 0 && M(1, 1) == 0;
    if (lock)
        c.contract(a[leftSlot(used)] == 0, "gimbal lock with the left factor's angle " +
                                               num(a[leftSlot(used)]) + " (0 documented)");
    const cv::Matx33d back = referenceRotation(a, used);
    const double d = cv::norm(back - M, cv::NORM_INF);
    c.contract(d <= 1e-12 + 4 * in.error + in.slack,
               "anglesToRotation(angles, order) differs from M by " + num(d));
}

//! Angles from the tape: random in (-pi, pi]^3 or beyond (1e3, 1e10, 1e300, any finite size),
//! then special values.
cv::Vec3d pickAngles(Tape& t, Call& c, Rng& rng)
{
    cv::Vec3d a(rng.uniform(-kPi, kPi), rng.uniform(-kPi / 2, kPi / 2), rng.uniform(-kPi, kPi));
    static const double factors[8] = {1e3, 1e10, 1e300, 1e-300, 0.0, 1e150, 1e16, 2.0};
    const int choice = t.choose(16, 8);
    if (choice >= 8)
    {
        a *= factors[choice - 8];
        c.note("angles x" + num(factors[choice - 8]));
    }
    std::vector<double> v(a.val, a.val + 3);
    injectSpecials(t, c, v, "angles");
    for (double x : v)
        if (!std::isfinite(x))
        {
            c.bad(BAD_NONFINITE, "angles");
            break;
        }
    return cv::Vec3d(v[0], v[1], v[2]);
}

//! Checks of anglesToRotation[Cv]: finite, rotation, the reference product, the round trip.
void checkRotationOf(Call& c, const cv::Vec3d& a, int order, const cv::Matx33d& M)
{
    if (!c.finite("M", M.val, 9))
        return;
    c.contract(rotationError(M) <= 1e-12,
               "result is not a rotation: error " + num(rotationError(M)));
    if (order < 0 || order > 2)
        return;
    const cv::Matx33d ref = referenceRotation(a, order);
    const double d = cv::norm(ref - M, cv::NORM_INF);
    c.contract(d <= 1e-12, "M differs from the product of the elementary matrices by " + num(d));
    cv::Vec3d back;
    const int used = r::rotationToAngles(M, back, order);
    const double d2 = cv::norm(referenceRotation(back, used) - M, cv::NORM_INF);
    c.contract(d2 <= 1e-12, "rotationToAngles(M) does not give M back: " + num(d2));
    const int mid = middleSlot(order);
    bool principal = std::abs(a[mid]) < kPi / 2 - 1e-3;
    for (int k = 0; k < 3; ++k)
        principal = principal && (k == mid || std::abs(a[k]) < kPi - 1e-9);
    if (principal)
        c.contract(cv::norm(back - a, cv::NORM_INF) <= 1e-9,
                   "rotationToAngles(anglesToRotation(a)) != a in the principal ranges: " +
                       num(cv::norm(back - a, cv::NORM_INF)));
}

}  // namespace

cv::Matx33d referenceRotation(const cv::Vec3d& a, int order)
{
    auto rx = [](double x) {
        return cv::Matx33d(1, 0, 0, 0, std::cos(x), -std::sin(x), 0, std::sin(x), std::cos(x));
    };
    auto ry = [](double x) {
        return cv::Matx33d(std::cos(x), 0, std::sin(x), 0, 1, 0, -std::sin(x), 0, std::cos(x));
    };
    auto rz = [](double x) {
        return cv::Matx33d(std::cos(x), -std::sin(x), 0, std::sin(x), std::cos(x), 0, 0, 0, 1);
    };
    const cv::Matx33d W = rx(-a[0]), P = ry(-a[1]), K = rz(-a[2]);
    if (order == 0)
        return W * P * K;
    if (order == 1)
        return K * P * W;
    return K * W * P;
}

void fuzzRotationToAngles(Tape& t, Call& c)
{
    Rng rng(t.u32());
    cv::Matx33d M = pickAnglesRotation(t, c, rng);
    std::vector<double> v(M.val, M.val + 9);
    injectSpecials(t, c, v, "M");
    AnglesInput in;
    in.arg = matrixArg(t, c, "M", v.data(), 3, 3);
    markShape(c, in.arg, "M", 3, 3);
    classifyRotation(c, in, in.arg.values);
    const int order = pickOrder(t, c, false);
    cv::Vec3d a(7, 7, 7);
    int used = -7;
    if (!c.run([&] { used = r::rotationToAngles(in.arg.in(), a, order); }))
        return;
    c.expectRejected(kBadInputs | BAD_PARAM | BAD_ENUM);
    checkAngles(c, in, order, used, a);
}

void fuzzAnglesToRotation(Tape& t, Call& c)
{
    Rng rng(t.u32());
    const cv::Vec3d a = pickAngles(t, c, rng);
    const int order = pickOrder(t, c, true);
    cv::Matx33d M;
    if (!c.run([&] { M = r::anglesToRotation(a, order); }))
        return;
    c.expectRejected(BAD_NONFINITE | BAD_ENUM);
    checkRotationOf(c, a, order, M);
}

void fuzzRotationToAnglesCv(Tape& t, Call& c)
{
    Rng rng(t.u32());
    AnglesInput in;
    in.rvec = t.pick(2) == 1;
    const int order = [&] {
        if (!in.rvec)
        {
            const cv::Matx33d M = pickAnglesRotation(t, c, rng);
            const cv::Matx33d Rcv = kF * M.t();  // R = F M^T, so R^T F = M
            std::vector<double> v(Rcv.val, Rcv.val + 9);
            injectSpecials(t, c, v, "R");
            in.arg = matrixArg(t, c, "R", v.data(), 3, 3);
            markShape(c, in.arg, "R", 3, 3);
            std::vector<double> seen = in.arg.values;
            if (seen.size() == 9)
            {
                const cv::Matx33d m = cv::Matx33d(seen.data()).t() * kF;  // M = R^T F
                seen.assign(m.val, m.val + 9);
            }
            classifyRotation(c, in, seen);
        }
        else
        {
            static const double lengths[8] = {1.0, 3.14159, kPi, 2 * kPi, 1e10, 1e155, 1e-300, 0};
            const int choice = t.choose(16, 8);
            cv::Vec3d rv = randomRotationVector(rng, kPi);
            if (choice >= 8)
                rv = cv::normalize(rv + cv::Vec3d(1e-3, 0, 0)) * lengths[choice - 8];
            c.note("|rvec|=" + num(cv::norm(rv)));
            std::vector<double> v(rv.val, rv.val + 3);
            injectSpecials(t, c, v, "rvec");
            if (t.pick(8) == 7)
            {
                in.arg.holder = InputArg::H_MAT;
                in.arg.mat = cv::Mat(1, 1, CV_64FC3, v.data()).clone();
                in.arg.values = v;
                in.arg.count = 1;
                c.note("rvec{1x1 64FC3}");
                markValues(c, "rvec", v);
            }
            else
                in.arg = matrixArg(t, c, "rvec", v.data(), 3, 1);
            markShape(c, in.arg, "rvec", 3, 1);
            if (in.arg.values.size() == 3)
            {
                bool finite = true;
                for (double x : in.arg.values)
                    finite = finite && std::isfinite(x) && std::abs(x) <= kMaxValue;
                if (finite &&
                    cv::norm(cv::Vec3d(in.arg.values.data())) <= 1e6)  // beyond: angle mod 2 pi
                {
                    cv::Matx33d Rcv;
                    cv::Rodrigues(cv::Vec3d(in.arg.values.data()), Rcv);
                    const cv::Matx33d m = Rcv.t() * kF;
                    classifyRotation(c, in, std::vector<double>(m.val, m.val + 9));
                    // 1 ulp of the angle |rvec| (mod 2 pi) in the two Rodrigues formulas
                    in.slack = 1e-15 * cv::norm(cv::Vec3d(in.arg.values.data()));
                }
            }
        }
        return pickOrder(t, c, false);
    }();
    cv::Vec3d a(7, 7, 7);
    int used = -7;
    if (!c.run([&] { used = r::rotationToAnglesCv(in.arg.in(), a, order); }))
        return;
    c.expectRejected(kBadInputs | BAD_PARAM | BAD_ENUM);
    checkAngles(c, in, order, used, a);
}

void fuzzAnglesToRotationCv(Tape& t, Call& c)
{
    Rng rng(t.u32());
    const cv::Vec3d a = pickAngles(t, c, rng);
    const int order = pickOrder(t, c, true);
    cv::Matx33d R;
    if (!c.run([&] { R = r::anglesToRotationCv(a, order); }))
        return;
    c.expectRejected(BAD_NONFINITE | BAD_ENUM);
    if (!c.finite("R", R.val, 9) || order < 0 || order > 2)
        return;
    // R = F M^T
    checkRotationOf(c, a, order, (kF * R).t());
}

}  // namespace rfuzz
