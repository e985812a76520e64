// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The positive real roots of eq. 21's quartic (core::positiveQuarticRoots): quartics built from
// known roots, including the cases where Ferrari's formulas lose roots (double and clustered
// roots, a vanishing leading or trailing coefficient, large coefficient ratios); and its near-roots
// (core::positiveQuarticNearRoots), the extrema left by nearly real complex pairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "quartic.hpp"

namespace {

using cv::resection::core::positiveQuarticRoots;

// Coefficients of lead * prod (x - r_i) for real roots r_i and complex pairs re +- i im.
std::vector<double> fromRoots(double lead, const std::vector<double>& real,
                              const std::vector<std::pair<double, double>>& complex)
{
    std::vector<double> c = {lead};
    auto multiply = [&](const std::vector<double>& f) {
        std::vector<double> out(c.size() + f.size() - 1, 0.0);
        for (size_t i = 0; i < c.size(); ++i)
            for (size_t j = 0; j < f.size(); ++j)
                out[i + j] += c[i] * f[j];
        c = out;
    };
    for (double r : real)
        multiply({1.0, -r});
    for (const auto& z : complex)
        multiply({1.0, -2.0 * z.first, z.first * z.first + z.second * z.second});
    return c;
}

// Every positive root in `expected` must be matched by a returned root within tol (relative),
// and every returned root must be near an expected root or be a genuine near-root (a
// double-root cluster may return one point for two roots, never a spurious far point).
void expectRoots(const std::vector<double>& c, std::vector<double> expected, double tol,
                 const char* what)
{
    ASSERT_EQ(c.size(), 5u);
    double roots[4];
    const int n = positiveQuarticRoots(c.data(), roots);
    ASSERT_GE(n, 0);
    ASSERT_LE(n, 4);
    expected.erase(
        std::remove_if(expected.begin(), expected.end(), [](double r) { return r <= 0; }),
        expected.end());
    for (double r : expected)
    {
        double best = HUGE_VAL;
        for (int i = 0; i < n; ++i)
            best = std::min(best, std::abs(roots[i] - r) / r);
        EXPECT_LE(best, tol) << what << ": root " << r << " missing (" << n << " returned)";
    }
    for (int i = 0; i < n; ++i)
    {
        EXPECT_GT(roots[i], 0.0) << what;
        double best = HUGE_VAL;
        for (double r : expected)
            best = std::min(best, std::abs(roots[i] - r) / r);
        EXPECT_LE(best, tol) << what << ": spurious root " << roots[i];
    }
}

TEST(PositiveQuarticRoots, RandomWellSeparatedRoots)
{
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> root(-5.0, 5.0), lead(0.1, 10.0);
    for (int i = 0; i < 20000; ++i)
    {
        const int nreal = 2 * (i % 3);  // 0, 2 or 4 real roots
        std::vector<double> real;
        for (int k = 0; k < nreal; ++k)
            real.push_back(root(rng));
        std::vector<std::pair<double, double>> complex;
        for (int k = nreal; k < 4; k += 2)
            complex.emplace_back(root(rng), 0.1 + std::abs(root(rng)));
        std::sort(real.begin(), real.end());
        bool separated = true;
        for (size_t k = 1; k < real.size(); ++k)
            separated &= real[k] - real[k - 1] > 1e-3;
        for (double r : real)
            separated &= std::abs(r) > 1e-3;
        if (!separated)
            continue;
        const double s = (i % 2) ? lead(rng) : -lead(rng);
        expectRoots(fromRoots(s, real, complex), real, 1e-10, "random");
    }
}

TEST(PositiveQuarticRoots, DoubleAndClusteredRoots)
{
    // Exact double roots: returned at least once (the caller's eqs. 30/31 carry both solutions).
    expectRoots(fromRoots(1.0, {1.0, 1.0, 0.5, 2.0}, {}), {1.0, 0.5, 2.0}, 1e-7, "double at 1");
    expectRoots(fromRoots(-2.0, {1.0, 1.0}, {{0.3, 2.0}}), {1.0}, 1e-7, "double, complex pair");
    expectRoots(fromRoots(1.0, {1.0, 1.0, 1.0, 1.0}, {}), {1.0}, 1e-3, "quadruple");
    // Clusters 1e-4 .. 1e-7 apart: both returned, or one within the cluster.
    for (double gap : {1e-4, 1e-5, 1e-6, 1e-7})
    {
        expectRoots(fromRoots(1.0, {1.0, 1.0 + gap, 0.7, 1.9}, {}), {1.0, 1.0 + gap, 0.7, 1.9},
                    2 * gap + 1e-9, "cluster");
        // The scale of a failure seen in P3P (three roots near 1, leading coefficient -13345.5).
        // The rounding of these coefficients alone (1e-16 of ~1e5) moves a pair by
        // sqrt(1e-11 / (p''/2)) ~ 2e-7: the roots of the rounded polynomial are the truth.
        expectRoots(fromRoots(-13345.5, {0.990451, 1.00286, 1.00286 + gap, 2.5}, {}),
                    {0.990451, 1.00286, 1.00286 + gap, 2.5}, 2 * gap + 5e-7, "three near 1");
    }
}

TEST(PositiveQuarticRoots, VanishingLeadingOrTrailingCoefficient)
{
    // N1 -> 0: a root runs to infinity (the station on the spindle torus through point 1);
    // N5 -> 0: a root runs to 0. The finite positive roots must survive.
    for (double eps : {1e-3, 1e-6, 1e-9, 1e-12, 0.0})
    {
        // eps x^4 + (x - 0.5)(x - 1.5)(x - 3) : roots near 0.5, 1.5, 3 and -1/eps.
        const std::vector<double> cubic = fromRoots(1.0, {0.5, 1.5, 3.0}, {});
        std::vector<double> c = {eps, cubic[0], cubic[1], cubic[2], cubic[3]};
        expectRoots(c, {0.5, 1.5, 3.0}, 1e-6 + 10 * eps, "N1 -> 0");
        // Reversed: roots near 2, 2/3, 1/3 and -eps.
        std::vector<double> r(c.rbegin(), c.rend());
        expectRoots(r, {2.0, 1.0 / 1.5, 1.0 / 3.0}, 1e-6 + 10 * eps, "N5 -> 0");
    }
    // Both small: 2x(x-1)^2 - eps (x^4 + 1), an isosceles triangle seen from its symmetry plane
    // (the monic coefficients reach 2/eps). Roots near eps/2, 1 -+ sqrt(eps) and 2/eps.
    for (double eps : {1e-6, 1e-7, 1e-9})
    {
        const std::vector<double> c = {-eps, 2.0, -4.0, 2.0, -eps};
        double roots[4];
        const int n = positiveQuarticRoots(c.data(), roots);
        ASSERT_EQ(n, 4) << "eps " << eps;
        EXPECT_NEAR(roots[0], 0.5 * eps, 1e-3 * eps);
        EXPECT_NEAR(roots[1], 1.0 - std::sqrt(eps), 0.1 * std::sqrt(eps));
        EXPECT_NEAR(roots[2], 1.0 + std::sqrt(eps), 0.1 * std::sqrt(eps));
        EXPECT_NEAR(roots[3], 2.0 / eps, 1e-3 * 2.0 / eps);
        for (int i = 0; i < n; ++i)
        {
            const double x = roots[i];
            const double f = (((c[0] * x + c[1]) * x + c[2]) * x + c[3]) * x + c[4];
            const double size = (((std::abs(c[0]) * x + 2) * x + 4) * x + 2) * x + eps;
            EXPECT_LE(std::abs(f), 1e-13 * size) << "root " << x;
        }
    }
}

TEST(PositiveQuarticRoots, DegenerateInput)
{
    double roots[4];
    const double zero[5] = {0, 0, 0, 0, 0};
    EXPECT_EQ(positiveQuarticRoots(zero, roots), 0);
    const double nan[5] = {1, std::nan(""), 0, 0, -1};
    EXPECT_EQ(positiveQuarticRoots(nan, roots), 0);
    const double inf[5] = {HUGE_VAL, 1, 0, 0, -1};
    EXPECT_EQ(positiveQuarticRoots(inf, roots), 0);
    // x (x - 2)(x^2 + 1): the zero root is not positive.
    expectRoots(fromRoots(1.0, {0.0, 2.0}, {{0.0, 1.0}}), {2.0}, 1e-12, "zero root");
    // c0 = c4 = 0: x (x - 1)(x - 3), the degree drops to a cubic with a zero root.
    expectRoots({0.0, 1.0, -4.0, 3.0, 0.0}, {1.0, 3.0}, 1e-12, "c0 = c4 = 0");
}

}  // namespace

// ---- near-roots (positiveQuarticNearRoots): the real parts of nearly real complex pairs --------

std::vector<double> nearRootsOf(const std::vector<double>& c)
{
    double near[4];  // the documented capacity
    const int n = cv::resection::core::positiveQuarticNearRoots(c.data(), near);
    return std::vector<double>(near, near + n);
}

TEST(PositiveQuarticNearRoots, AComplexPairNearTheRealAxisGivesItsRealPart)
{
    // (x - 3)(x - 5)((x - re)^2 + im^2): the extremum next to re lies within O(im^2) of it (here
    // 2.4 im^2: the quartic is solved in 1/x, whose extremum differs), and so does the pair's real
    // part of the factorisation (the same point when they agree to 1e-6); the real roots 3 and 5
    // are not near-roots.
    for (double im : {1e-1, 1e-3, 1e-5})
        for (double lead : {1.0, -2.5, 1e-6})
        {
            const std::vector<double> near = nearRootsOf(fromRoots(lead, {3.0, 5.0}, {{1.0, im}}));
            ASSERT_GE(near.size(), 1u) << "im " << im << " lead " << lead;
            ASSERT_LE(near.size(), 2u) << "im " << im << " lead " << lead;
            for (double x : near)
                EXPECT_NEAR(x, 1.0, 3.0 * im * im + 1e-9) << "im " << im;
        }
    // Two pairs, no real root; in the inverted variable too (|c0| < |c4|): every near-root near
    // one of the pairs, each pair found.
    auto check = [](const std::vector<double>& near, const std::vector<double>& centres,
                    double tol) {
        for (double x : near)
        {
            double d = 1e300;
            for (double c : centres)
                d = std::min(d, std::abs(x - c) / c);
            EXPECT_LE(d, tol) << x;
        }
        for (double c : centres)
            EXPECT_TRUE(std::any_of(near.begin(), near.end(), [&](double x) {
                return std::abs(x - c) <= tol * c;
            })) << c;
    };
    check(nearRootsOf(fromRoots(1.0, {}, {{0.5, 1e-3}, {4.0, 1e-2}})), {0.5, 4.0}, 1e-3);
    check(nearRootsOf(fromRoots(1e-3, {}, {{20.0, 0.1}, {40.0, 0.5}})), {20.0, 40.0}, 5e-3);
    // A pair right next to a real root leaves no extremum: its real part is still reported.
    check(nearRootsOf(fromRoots(1.0, {1.0, 6.0}, {{1.001, 0.01}})), {1.001}, 1e-3);
}

TEST(PositiveQuarticNearRoots, RealRootsAndNegativePairsAreNotNearRoots)
{
    // Four real roots (the extrema between them cross zero), a real double root (touches zero: a
    // root, not a near-root), a pair with a negative real part.
    EXPECT_TRUE(nearRootsOf(fromRoots(1.0, {0.5, 1.0, 2.0, 3.0}, {})).empty());
    EXPECT_TRUE(nearRootsOf(fromRoots(1.0, {1.0, 1.0, 2.0, 3.0}, {})).empty());
    EXPECT_TRUE(nearRootsOf(fromRoots(1.0, {2.0, 3.0}, {{-1.0, 1e-3}})).empty());
    const double zero[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
    double out[3];
    EXPECT_EQ(cv::resection::core::positiveQuarticNearRoots(zero, out), 0);
}
