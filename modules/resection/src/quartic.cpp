// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
#include "quartic.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace cv {
namespace resection {
namespace core {

namespace {

// Polynomial c[0] x^d + ... + c[d] (d <= 4) and its derivative, by Horner's rule.
inline void evaluate(const double* c, int d, double x, double& f, double& df)
{
    f = c[0];
    df = 0.0;
    for (int i = 1; i <= d; ++i)
    {
        df = df * x + f;
        f = f * x + c[i];
    }
}

// Sum of |c_i| |x|^(d-i): the size of the rounding error of evaluate() is eps times this.
inline double magnitude(const double* c, int d, double x)
{
    double m = std::abs(c[0]);
    for (int i = 1; i <= d; ++i)
        m = m * std::abs(x) + std::abs(c[i]);
    return m;
}

// The root in [a, b] of a polynomial monotone there, f(a) and f(b) of opposite signs: Newton
// steps from the regula-falsi point, replaced by bisection whenever a step would leave the
// shrinking bracket; stops at the rounding level of the evaluation.
double bracketedRoot(const double* c, int d, double a, double b, double fa, double fb)
{
    double x = a + (b - a) * (fa / (fa - fb));
    if (!(x > a && x < b))
        x = 0.5 * (a + b);
    for (int it = 0; it < 100; ++it)
    {
        double f, df;
        evaluate(c, d, x, f, df);
        if (std::abs(f) <= 4e-16 * magnitude(c, d, x))
            return x;
        if ((f < 0.0) == (fa < 0.0))
        {
            a = x;
            fa = f;
        }
        else
            b = x;
        double next = (df != 0.0) ? x - f / df : 0.5 * (a + b);
        if (!(next > a && next < b))
            next = 0.5 * (a + b);
        if (std::abs(next - x) <= 1e-15 * std::abs(x))
            return next;
        x = next;
    }
    return x;
}

// Real cube root by Halley's iteration y <- y (y^3 + 2v) / (2y^3 + v) from a first guess that
// divides the exponent by three in the bit pattern (within 6 %; the iteration then gains a factor
// of three in digits per step): three steps agree with std::cbrt to 7e-16 relative over
// |v| in [1e-300, 1e300] (10^7 samples), at under half of glibc's cost in the P3P kernel's
// profile. Zero, subnormal and non-finite values go to std::cbrt.
double cubeRoot(double v)
{
    const double a = std::abs(v);
    if (!(a >= DBL_MIN && a <= DBL_MAX))
        return std::cbrt(v);
    std::uint64_t bits;
    std::memcpy(&bits, &a, sizeof bits);
    bits = bits / 3 + 0x2a9f7893782da1ceULL;
    double y;
    std::memcpy(&y, &bits, sizeof y);
    for (int i = 0; i < 3; ++i)
    {
        const double y3 = y * y * y;
        y *= (y3 + 2.0 * a) / (2.0 * y3 + a);
    }
    return std::copysign(y, v);
}

// The largest real root of the monic cubic x^3 + a x^2 + b x + c (closed form, eqs. A5-A13 of
// the paper, in trigonometric form when all three roots are real), polished by a Newton step.
double largestCubicRoot(double a, double b, double c)
{
    const double p = b - a * a / 3.0;
    const double q = 2.0 * a * a * a / 27.0 - a * b / 3.0 + c;
    const double disc = 0.25 * q * q + p * p * p / 27.0;  // K of eq. A8
    double x;
    if (disc > 0.0)
    {
        const double u = cubeRoot(-0.5 * q - std::copysign(std::sqrt(disc), q));
        x = (u != 0.0 ? u - p / (3.0 * u) : 0.0) - a / 3.0;
    }
    else
    {
        const double r = std::sqrt(std::max(0.0, -p / 3.0));
        const double cosArg = r > 0.0 ? std::clamp(-0.5 * q / (r * r * r), -1.0, 1.0) : 0.0;
        x = 2.0 * r * std::cos(std::acos(cosArg) / 3.0) - a / 3.0;
    }
    const double f = ((x + a) * x + b) * x + c;
    const double df = (3.0 * x + 2.0 * a) * x + b;
    return df != 0.0 ? x - f / df : x;
}

// Real roots in (lo, hi) of c[0] x^d + ... + c[d] with c[0] != 0, d <= 4, ascending, by the same
// isolation recursively (the general path; the quartic's own path below is specialised).
int rootsInInterval(const double* c, int d, double lo, double hi, double* roots)
{
    if (d == 1)
    {
        const double x = -c[1] / c[0];
        if (x > lo && x < hi)
        {
            roots[0] = x;
            return 1;
        }
        return 0;
    }
    // Interior extrema: the roots of the derivative.
    double dc[4] = {};
    for (int i = 0; i < d; ++i)
        dc[i] = c[i] * (d - i);
    double points[6];
    points[0] = lo;
    const int ncrit = rootsInInterval(dc, d - 1, lo, hi, points + 1);
    points[ncrit + 1] = hi;
    const int npoints = ncrit + 2;
    double values[6];
    for (int i = 0; i < npoints; ++i)
    {
        double df;
        evaluate(c, d, points[i], values[i], df);
    }
    int count = 0;
    for (int i = 0; i + 1 < npoints; ++i)
    {
        const double fa = values[i], fb = values[i + 1];
        if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0))
            roots[count++] = bracketedRoot(c, d, points[i], points[i + 1], fa, fb);
        else if (i > 0 && std::abs(fa) <= 1e-12 * magnitude(c, d, points[i]))
            roots[count++] = points[i];  // an extremum touching zero: a double root
    }
    return count;
}

// Ferrari's solution (the paper's appendix, eqs. A2-A14) of the monic quartic
// x^4 + m1 x^3 + m2 x^2 + m3 x + m4 (m[0] = 1): its positive real roots, each polished by Newton
// steps to the rounding level. Returns false (and the caller isolates the roots instead) whenever
// the result could have lost a root: a degenerate resolvent; a factorisation that does not
// reproduce the quartic to 1e-10 (its backward error); a factor whose two roots, real or complex,
// lie within 2e-4 (1 + |centre|) of each other: a double or clustered pair whose discriminant's
// sign the factorisation's rounding can flip (an exact double root at 1 came out as
// 1 +- 4.6e-7 i); a root that does not polish; or two roots that polished together.
bool ferrariRoots(const double* m, double* x, int& count)
{
    const double a = m[1], b = m[2], c = m[3], d = m[4];
    const double a2 = a * a;
    const double p = b - 0.375 * a2;
    const double q = c - 0.5 * a * b + 0.125 * a2 * a;
    const double r = d - 0.25 * a * c + 0.0625 * a2 * b - 3.0 * a2 * a2 / 256.0;
    // Resolvent cubic s^3 + p s^2 + (p^2/4 - r) s - q^2/8 = 0 (eq. A5, shifted): its largest root
    // s > 0 factors (y^2 + p/2 + s)^2 = (sqrt(2s) y - q / (2 sqrt(2s)))^2 (eq. A14).
    const double s = largestCubicRoot(p, 0.25 * p * p - r, -0.125 * q * q);
    const double size = std::abs(p) + std::sqrt(std::abs(r)) + std::sqrt(std::abs(q));
    if (!(s > 1e-8 * size))
        return false;  // q ~ 0 (biquadratic) or a degenerate factorisation
    const double w = std::sqrt(2.0 * s);
    const double h = 0.5 * q / w;
    const double factors[2][2] = {{-w, 0.5 * p + s + h}, {w, 0.5 * p + s - h}};
    const double B1 = factors[0][0], C1 = factors[0][1], B2 = factors[1][0], C2 = factors[1][1];
    // (y^2 + B1 y + C1)(y^2 + B2 y + C2) = y^4 + (C1 + C2 + B1 B2) y^2 + (B1 C2 + B2 C1) y + C1 C2.
    // Relative errors of the y^2, y and 1 coefficients at most 1e-10, compared without dividing.
    const double sumC = std::abs(C1) + std::abs(C2);
    const bool reproduces =
        std::abs(C1 + C2 + B1 * B2 - p) <= 1e-10 * (sumC + s + std::abs(p)) &&
        std::abs(B1 * C2 + B2 * C1 - q) <= 1e-10 * (w * sumC + std::abs(q)) &&
        std::abs(C1 * C2 - r) <= 1e-10 * (std::abs(C1 * C2) + std::abs(r) + 1e-300);
    if (!reproduces)
        return false;
    count = 0;
    for (const auto& f : factors)
    {
        const double B = f[0], C = f[1];
        // Roots -B/2 +- sqrt(disc)/2: a pair closer than 2e-4 (1 + |centre|), real or complex,
        // may be a double root that the factorisation's rounding split either way.
        const double disc = B * B - 4.0 * C;
        const double centre = -0.5 * B - 0.25 * a;
        if (0.25 * std::abs(disc) <= 1e-8 * (1.0 + std::abs(centre)) * (1.0 + std::abs(centre)))
            return false;
        if (disc < 0.0)
            continue;
        const double y1 = -0.5 * (B + std::copysign(std::sqrt(disc), B));
        const double roots[2] = {y1 - 0.25 * a, (y1 != 0.0 ? C / y1 : 0.0) - 0.25 * a};
        for (double root : roots)
            if (root > 0.0)  // only positive roots are wanted
                x[count++] = root;
    }
    const double am[5] = {1.0, std::abs(a), std::abs(b), std::abs(c), std::abs(d)};
    for (int i = 0; i < count; ++i)
    {
        // Newton to the rounding level of the evaluation (Ferrari's digits need 0-2 steps); the
        // level is magnitude() with the absolute coefficients formed once.
        double f, df;
        for (int it = 0; it < 3; ++it)
        {
            evaluate(m, 4, x[i], f, df);
            const double ax = std::abs(x[i]);
            if (std::abs(f) <= 4e-16 * ((((ax + am[1]) * ax + am[2]) * ax + am[3]) * ax + am[4]))
                break;
            if (it == 2 || df == 0.0)
                return false;  // not converged: isolate instead
            x[i] -= f / df;
        }
    }
    for (int i = 1; i < count; ++i)  // ascending (insertion sort of at most four)
        for (int j = i; j > 0 && x[j - 1] > x[j]; --j)
            std::swap(x[j - 1], x[j]);
    for (int i = 0; i + 1 < count; ++i)
        if (x[i + 1] - x[i] <= 1e-8 * (std::abs(x[i]) + std::abs(x[i + 1])))
            return false;
    return true;
}

// The variable of the solve: x, or w = 1/x when |c[0]| < |c[4]| (the leading coefficient is the
// larger end coefficient, so a vanishing N1 never divides). Writes the monic p (p[0] = 1) and
// returns false for a polynomial without a degree-4 term in either variable or non-finite input.
bool monicQuartic(const double c[5], double p[5], bool& inverted)
{
    inverted = std::abs(c[0]) < std::abs(c[4]);
    const double lead = inverted ? c[4] : c[0];
    if (lead == 0.0)
        return false;
    for (int i = 0; i < 5; ++i)
        p[i] = (inverted ? c[4 - i] : c[i]) / lead;
    return std::isfinite(p[1] + p[2] + p[3] + p[4]);
}

// Real parts of the complex pairs of the monic quartic m (m[0] = 1), from the factorisation of
// ferrariRoots() (eqs. A2-A14) when its backward error is at the rounding level; positive ones
// only. Returns their number (0 to 2).
int complexPairCentres(const double* m, double* centres)
{
    const double a = m[1], b = m[2], c = m[3], d = m[4];
    const double a2 = a * a;
    const double p = b - 0.375 * a2;
    const double q = c - 0.5 * a * b + 0.125 * a2 * a;
    const double r = d - 0.25 * a * c + 0.0625 * a2 * b - 3.0 * a2 * a2 / 256.0;
    const double s = largestCubicRoot(p, 0.25 * p * p - r, -0.125 * q * q);
    if (!(s > 0.0) || !std::isfinite(s))
        return 0;
    const double w = std::sqrt(2.0 * s), h = 0.5 * q / w;
    const double factors[2][2] = {{-w, 0.5 * p + s + h}, {w, 0.5 * p + s - h}};
    const double e4 = std::abs(factors[0][1] * factors[1][1] - r) /
                      (std::abs(factors[0][1] * factors[1][1]) + std::abs(r) + 1e-300);
    if (!(e4 <= 1e-8))
        return 0;
    int count = 0;
    for (const auto& f : factors)
        if (f[0] * f[0] - 4.0 * f[1] < 0.0 && -0.5 * f[0] - 0.25 * a > 0.0)
            centres[count++] = -0.5 * f[0] - 0.25 * a;
    return count;
}

}  // namespace

int positiveQuarticNearRoots(const double c[5], double nearRoots[4])
{
    double m[5];
    bool inverted = false;
    if (!monicQuartic(c, m, inverted))
        return 0;
    double bound = 0.0;
    for (int i = 1; i <= 4; ++i)
        bound = std::max(bound, std::abs(m[i]));
    const double hi = 1.0 + bound;  // Cauchy's bound (also bounds the extrema: Gauss-Lucas)
    // Critical points: the roots of the derivative 4 x^3 + 3 m1 x^2 + 2 m2 x + m3 in (0, hi).
    const double dc[4] = {4.0, 3.0 * m[1], 2.0 * m[2], m[3]};
    double points[5];
    points[0] = 0.0;
    const int ncrit = rootsInInterval(dc, 3, 0.0, hi, points + 1);
    points[ncrit + 1] = hi;
    double values[5];
    for (int i = 0; i < ncrit + 2; ++i)
    {
        double df;
        evaluate(m, 4, points[i], values[i], df);
    }
    int count = 0;
    for (int i = 1; i <= ncrit; ++i)
    {
        const double f = values[i];
        // A local minimum of |f| with no root on either side (the monotone pieces up to the next
        // critical points keep the sign), not one that touches zero (positiveQuarticRoots()
        // reports those as double roots).
        const bool sameSign = (f > 0.0 && values[i - 1] > 0.0 && values[i + 1] > 0.0) ||
                              (f < 0.0 && values[i - 1] < 0.0 && values[i + 1] < 0.0);
        if (sameSign && std::abs(f) <= std::abs(values[i - 1]) &&
            std::abs(f) <= std::abs(values[i + 1]) &&
            std::abs(f) > 1e-12 * magnitude(m, 4, points[i]) && count < 4)
            nearRoots[count++] = points[i];
    }
    // The real parts of the complex pairs: a pair next to a real root (or to another pair) leaves
    // no extremum of its own, and its real part is the only trace of it. Kept unless an extremum
    // already lies within 1e-6 (relative) of it.
    double centres[2];
    const int ncentres = complexPairCentres(m, centres);
    for (int k = 0; k < ncentres; ++k)
    {
        bool near = false;
        for (int i = 0; i < count; ++i)
            near = near || std::abs(nearRoots[i] - centres[k]) <= 1e-6 * (1.0 + centres[k]);
        if (!near && count < 4)  // at most four, as documented (the output holds four)
            nearRoots[count++] = centres[k];
    }
    std::sort(nearRoots, nearRoots + count);
    for (int i = 0; i < count; ++i)
        nearRoots[i] = inverted ? 1.0 / nearRoots[i] : nearRoots[i];
    if (inverted)
        std::reverse(nearRoots, nearRoots + count);
    return count;
}

int positiveQuarticRoots(const double c[5], double roots[4])
{
    // Solve in x or in w = 1/x, whichever has the larger leading coefficient.
    const bool inverted = std::abs(c[0]) < std::abs(c[4]);
    double p[5];
    for (int i = 0; i < 5; ++i)
        p[i] = inverted ? c[4 - i] : c[i];
    int degree = 4;
    int offset = 0;
    while (degree > 0 && p[offset] == 0.0)  // only when c[0] = c[4] = 0, or all vanish
    {
        ++offset;
        --degree;
    }
    if (degree == 0)
        return 0;
    double size = 0.0;
    for (int i = 0; i <= degree; ++i)
        size += std::abs(p[offset + i]);
    if (!std::isfinite(size))
        return 0;
    // Cauchy's bound: every root has |x| < 1 + max |p_i / p_0|.
    double bound = 0.0;
    for (int i = 1; i <= degree; ++i)
        bound = std::max(bound, std::abs(p[offset + i]));
    bound /= std::abs(p[offset]);
    const double hi = 1.0 + bound;
    double x[4];
    int count = 0;
    if (degree < 4)
        count = rootsInInterval(p + offset, degree, 0.0, hi, x);  // only when c[0] = c[4] = 0
    else
    {
        const double m[5] = {1.0, p[1] / p[0], p[2] / p[0], p[3] / p[0], p[4] / p[0]};
        // Ferrari only for moderate coefficients: with |N1| and |N5| both small against N2..N4
        // (an isosceles triangle seen from its symmetry plane) the monic coefficients reach 1e7,
        // and a double root at n = 1 came out as a complex pair with a clear discriminant.
        if (bound > 1e3 || !ferrariRoots(m, x, count))
            count = rootsInInterval(m, 4, 0.0, hi, x);  // isolation: slower, never loses a root
    }
    int out = 0;
    for (int i = 0; i < count; ++i)
        if (x[i] > 0.0)
            roots[out++] = inverted ? 1.0 / x[i] : x[i];
    if (inverted)
        std::reverse(roots, roots + out);
    return out;
}

}  // namespace core
}  // namespace resection
}  // namespace cv
