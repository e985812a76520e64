// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Randomised noise-free P3P tests, the families of test/common/p3p_instances.hpp: the generator's
// recipes (every family), then the Zeng-Wang solver on the families of doc/p3p.md's robustness table
// and near the danger cylinder, compared with cv::solveP3P (SOLVEPNP_P3P, SOLVEPNP_AP3P) and OpenGV
// (p3p_kneip, p3p_gao). "found", "residual", "rotation error" and the "[ stats ]" lines: as defined
// in test_p3p_random.cpp; the shared solvers and evaluation: test/common/p3p_random_checks.hpp.
// Under AddressSanitizer, plain malloc for Eigen (p3p_random_checks.hpp calls OpenGV; the reason:
// test_p3p_random.cpp). Must come before the first Eigen include.
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "p3p_instances.hpp"
#include "p3p_random_checks.hpp"

namespace {

using namespace resection_test;
using namespace p3ptest;

// ================================================================================================
// The generator itself (so that a wrong recipe cannot make the family tests vacuous)
// ================================================================================================

TEST(P3PInstances, EveryFamilyIsConsistentAndDeterministic)
{
    for (Family f : allFamilies())
    {
        SCOPED_TRACE(familyName(f));
        for (std::uint64_t i = 0; i < 300; ++i)
        {
            const Instance in = makeInstance(f, kSeed, i);
            const Instance again = makeInstance(f, kSeed, i);
            ASSERT_EQ(in.X, again.X);
            ASSERT_EQ(in.R, again.R);
            ASSERT_EQ(in.uv, again.uv);
            ASSERT_NEAR((in.R.transpose() * in.R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-14);
            ASSERT_NEAR(in.R.determinant(), 1.0, 1e-14);
            ASSERT_NEAR((in.t + in.R * in.C).norm() / in.scale, 0.0,
                        1e-15 * (1.0 + in.C.norm() / in.scale));
            for (int k = 0; k < 4; ++k)
            {
                const Eigen::Vector3d xc = in.R * (in.X.col(k) - in.C);
                ASSERT_GT(xc.z(), 0.0);
                ASSERT_NEAR(in.bearings.col(k).norm(), 1.0, 1e-15);
                ASSERT_LT(angleBetween(xc, in.bearings.col(k)), 1e-15);
                const Eigen::Vector3d p = in.K * (xc / xc.z());
                ASSERT_LT((p.head<2>() - in.uv.col(k)).norm(), 1e-9);
            }
            // The true n = R3 / R1 is a root of the quartic (checks zengWangQuartic too).
            const std::array<double, 5> N = zengWangQuartic(in.objectPoints3(), in.bearings3());
            const double n = (in.X.col(2) - in.C).norm() / (in.X.col(0) - in.C).norm();
            double value = 0.0, magnitude = 0.0, power = 1.0;
            for (int k = 4; k >= 0; --k, power *= n)
            {
                value += N[k] * power;
                magnitude += std::abs(N[k] * power);
            }
            ASSERT_LT(std::abs(value), 1e-11 * magnitude);
        }
    }
    EXPECT_NE(makeInstance(Family::General, kSeed, 0).X,
              makeInstance(Family::General, kSeed + 1, 0).X);
    EXPECT_NE(makeInstance(Family::General, kSeed, 0).X, makeInstance(Family::General, kSeed, 1).X);
}

TEST(P3PInstances, FamiliesHaveTheirDefiningFeature)
{
    const Eigen::Matrix3d F = cvToPhotogrammetric();
    size_t doubleRoots = 0, tetrahedraExact = 0, isoscelesDoubleRoots = 0;
    for (std::uint64_t i = 0; i < 300; ++i)
    {
        {  // vertical plane: the normal of the control triangle is horizontal
            const Instance in = makeInstance(Family::VerticalPlane, kSeed, i);
            const Circumcircle cc = circumcircle(in.X.col(0), in.X.col(1), in.X.col(2));
            EXPECT_LT(std::abs(cc.normal.z()), 1e-12);
            if (in.variant == 0)
            {
                EXPECT_TRUE(in.X(0, 0) == in.X(0, 1) && in.X(0, 1) == in.X(0, 2));
            }
            if (in.variant == 1)
            {
                EXPECT_TRUE(in.X(1, 0) == in.X(1, 1) && in.X(1, 1) == in.X(1, 2));
            }
        }
        for (Family f : {Family::N1Zero, Family::N5Zero})
        {  // the leading (N1) or trailing (N5) coefficient of the quartic vanishes
            const Instance in = makeInstance(f, kSeed, i);
            const std::array<double, 5> N = zengWangQuartic(in.objectPoints3(), in.bearings3());
            const double c = f == Family::N1Zero ? N[0] : N[4];
            const double limit = in.variant == 0 ? 1e-13 : 100.0 * in.param + 1e-13;
            EXPECT_LT(std::abs(c), limit * maxAbs(N)) << familyName(f) << " " << i;
        }
        {  // double root: Q(1) = Q'(1) = 0 for the exact regular tetrahedron
            const Instance in = makeInstance(Family::DoubleRoot, kSeed, i);
            const std::array<double, 5> N = zengWangQuartic(in.objectPoints3(), in.bearings3());
            const double q = N[0] + N[1] + N[2] + N[3] + N[4];
            const double dq = 4 * N[0] + 3 * N[1] + 2 * N[2] + N[3];
            const bool exact = (in.variant & 2) != 0;
            EXPECT_LT(std::abs(q), (exact ? 1e-12 : 100.0 * in.param) * maxAbs(N)) << i;
            if (exact && std::abs(dq) < 1e-10 * maxAbs(N))
                ++((in.variant & 4) ? isoscelesDoubleRoots : doubleRoots);
            if ((in.variant & 7) == 3)  // exact regular tetrahedron
            {
                ++tetrahedraExact;
                EXPECT_LT(std::abs(dq), 1e-10 * maxAbs(N)) << i;
            }
        }
        {  // the rotation axis lies in the plane of two rays (or along one)
            const Instance in = makeInstance(Family::AxisInRayPlane, kSeed, i);
            const int frame = in.variant / 10, pair = in.variant % 10;
            static const int pi_[3] = {0, 1, 0}, pj_[3] = {1, 2, 2};
            const bool pg = (frame & 1) != 0;
            const Eigen::Matrix3d Rk = pg ? Eigen::Matrix3d(F * in.R) : in.R;
            const Eigen::AngleAxisd aa(Rk);
            const Eigen::Vector3d ai = (in.X.col(pi_[pair]) - in.C).normalized();
            const Eigen::Vector3d aj = (in.X.col(pj_[pair]) - in.C).normalized();
            EXPECT_LT(std::abs(aa.axis().dot(ai.cross(aj).normalized())), 1e-12);
            if (frame >= 2)
            {
                EXPECT_LT(aa.axis().cross(ai).norm(), 1e-12);
            }
            EXPECT_NEAR(aa.angle(), in.param, 1e-12);
        }
        {  // rotation angles near 0 and 180 degrees, in the frame the variant says
            const Instance a = makeInstance(Family::RotationNear0, kSeed, i);
            const Eigen::Matrix3d Ra = (a.variant & 1) ? Eigen::Matrix3d(F * a.R) : a.R;
            EXPECT_NEAR(rotationAngle(Ra), a.param, 1e-15);
            if (a.variant < 2)
            {
                EXPECT_EQ(Ra, Eigen::Matrix3d::Identity());
            }
            const Instance b = makeInstance(Family::RotationNear180, kSeed, i);
            const Eigen::Matrix3d Rb = (b.variant & 1) ? Eigen::Matrix3d(F * b.R) : b.R;
            EXPECT_NEAR(M_PI - rotationAngle(Rb), b.param, 1e-12);
        }
        {  // UTM-sized coordinates, scene of 10-100 m
            const Instance in = makeInstance(Family::LargeCoordinates, kSeed, i);
            EXPECT_GT(in.X.row(0).minCoeff(), 9e4);
            EXPECT_GT(in.X.row(1).minCoeff(), 9e4);
            EXPECT_LT(in.scale, 200.0);
        }
        {  // nadir: flat ground (exactly equal Z), R_pg within a few degrees of a kappa rotation
            const Instance in = makeInstance(Family::Nadir, kSeed, i);
            EXPECT_TRUE(in.X(2, 0) == in.X(2, 1) && in.X(2, 1) == in.X(2, 2) &&
                        in.X(2, 2) == in.X(2, 3));
            const Eigen::Matrix3d Rpg = F * in.R;
            EXPECT_GT(Rpg(2, 2), std::cos(10.0 * M_PI / 180.0));
            if (in.param == 0.0 && in.variant == 0)
            {
                EXPECT_EQ(in.R, Eigen::Matrix3d(F));  // R_cv = diag(1, -1, -1) exactly
            }
        }
        {  // danger cylinder: the station sits at the requested distance
            Options o;
            o.cylinderDistance = 1e-4;
            const Instance in = makeInstance(Family::DangerCylinder, kSeed, i, o);
            EXPECT_NEAR(cylinderPosition(in.objectPoints3(), in.C).rho, 1e-4, 1e-12);
            const Instance d = makeInstance(Family::DangerCylinder, kSeed, i);
            EXPECT_NEAR(cylinderPosition(d.objectPoints3(), d.C).rho, d.param, 1e-12);
        }
    }
    EXPECT_GT(tetrahedraExact, 0u);
    EXPECT_GE(doubleRoots, tetrahedraExact);
    EXPECT_GT(isoscelesDoubleRoots, 0u);
    std::cout << "[ stats    ] DoubleRoot: of 300 instances, " << doubleRoots
              << " exact equilateral and " << isoscelesDoubleRoots
              << " exact isosceles ones have Q(1) = Q'(1) = 0" << std::endl;
}

// ================================================================================================
// The families of doc/p3p.md's table "Robustness: what this code does and why", 1,000 instances each
// ================================================================================================

struct FamilyCase
{
    Family family;
    // Tolerance on ||dR||_F + ||dC|| / scale, and why (see kFamilyCases).
    double tolerance;
};

std::ostream& operator<<(std::ostream& os, const FamilyCase& c)
{
    return os << familyName(c.family);
}

/* Tolerances. Every one of these families is built well-conditioned as a P3P problem (triangle
angles >= 15-20 deg, station >= 0.1 r from the danger cylinder and >= 0.2 r off the plane of the
points; see p3p_instances.hpp): the pose is a smooth function of the rays with a moderate
condition number, so a backward-stable solver lands within ~1e-12 (measured: the worst of 1,000
is <= 5e-12 for ours in every one of these families, and OpenGV's p3p_kneip, an independent
solver, passes 1e-9 in 996-1000 of 1,000). The special feature of each family only defeats
particular steps of an algorithm:
 - VerticalPlane, AxisInRayPlane: a wrong pivot / a zero divisor gives NaN or O(1) errors;
 - N1Zero, N5Zero: Ferrari divides by N1 (or 1/n by N5): O(1) errors or lost roots;
 - DoubleRoot: dropped complex-looking roots (O(1)) or the sqrt(eps) ~ 1.5e-8 root error;
 - RotationNear0/180: arccos/sqrt near the end points: 1e-8 (doc/p3p.md, Robustness);
 - Nadir: the same end-point loss (R_pg ~ I, R_cv ~ 180 deg about x) plus a horizontal plane.
1e-9 sits four orders above what a correct solver achieves and below every one of those failure
modes (including the documented 1e-8 of the angle end points). The scale-free measure makes it
meaningful for aerial scenes (scale ~ 300-3000 m).
 - LargeCoordinates: relative to the scene (10-100 m) with coordinates ~1e6 m; the input itself is
   only known to eps * 1e6 ~ 1e-10 m, i.e. 1e-11..1e-12 of the scene, and a naive sphere
   intersection loses everything (10 % missed, doc/p3p.md, Robustness). 1e-8 leaves two to three orders of
   margin over the representation limit (measured worst: 7e-11 ours, 2.6e-9 p3p_kneip). */
const FamilyCase kFamilyCases[] = {
    {Family::VerticalPlane, 1e-9},   {Family::N1Zero, 1e-9},
    {Family::N5Zero, 1e-9},          {Family::DoubleRoot, 1e-9},
    {Family::AxisInRayPlane, 1e-9},  {Family::RotationNear0, 1e-9},
    {Family::RotationNear180, 1e-9}, {Family::LargeCoordinates, 1e-8},
    {Family::Nadir, 1e-9},
};

constexpr size_t kFamilyCount = 1000;

class P3PFamily : public ::testing::TestWithParam<FamilyCase>
{};

TEST_P(P3PFamily, NoMisses)
{
    const FamilyCase fc = GetParam();
    const std::vector<NamedSolver> mine = {oursEntry(), oursCore(), oursSpaceResection()};
    const std::vector<NamedSolver> others = peers();
    std::vector<Stats> st(mine.size()), pst(others.size());
    std::vector<Failures> failures(mine.size());
    std::vector<size_t> lacking(others.size(), 0);  // clean peer solutions our entry lacks
    std::string lackingRepro;
    for (size_t k = 0; k < mine.size(); ++k)
        st[k].name = mine[k].name;
    for (size_t k = 0; k < others.size(); ++k)
        pst[k].name = others[k].name;
    for (size_t i = 0; i < kFamilyCount; ++i)
    {
        const Instance in = makeInstance(fc.family, kSeed, i);
        SolveResult entry;
        for (size_t k = 0; k < mine.size(); ++k)
        {
            const SolveResult r = mine[k].solve(in);
            if (k == 0)
                entry = r;
            const Outcome o = evaluate(in, r, Measure::Relative);
            st[k].add(i, o, fc.tolerance, kResidualLimit);
            noteFailures(failures[k], in, r, o, fc.tolerance, kResidualLimit, true);
        }
        for (size_t k = 0; k < others.size(); ++k)
        {
            const SolveResult theirs = others[k].solve(in);
            pst[k].add(i, evaluate(in, theirs, Measure::Relative), fc.tolerance, kResidualLimit);
            std::string detail;
            const size_t lack = cleanPeerSolutionsWeLack(in, theirs, entry, &detail);
            lacking[k] += lack;
            if (lack && lackingRepro.size() < 8000)
                lackingRepro += others[k].name + " has " + std::to_string(lack) +
                                " clean solution(s) we lack:\n" + reproduction(in, entry) + detail;
        }
    }
    for (size_t k = 0; k < mine.size(); ++k)
    {
        printStats(familyName(fc.family), st[k]);
        const std::string who = mine[k].name + " on " + familyName(fc.family) + ", ";
        EXPECT_EQ(st[k].missed.size(), 0u)
            << who << "tolerance " << fc.tolerance << "; " << failures[k].text("miss");
        EXPECT_EQ(st[k].badResidual, 0u) << who << failures[k].text("residual");
        EXPECT_EQ(st[k].tooMany, 0u) << who << failures[k].text("more than 4 solutions");
        EXPECT_EQ(st[k].duplicated, 0u) << who << failures[k].text("duplicate solutions");
        EXPECT_EQ(st[k].threw, 0u) << who << failures[k].text("exception");
    }
    for (size_t k = 0; k < others.size(); ++k)  // the peers at the same tolerance, for information
    {
        printStats(familyName(fc.family), pst[k]);
        std::cout << "[ stats    ] " << familyName(fc.family) << ": clean solutions of "
                  << others[k].name << " that our entry lacks: " << lacking[k] << std::endl;
        EXPECT_EQ(lacking[k], 0u) << others[k].name << " on " << familyName(fc.family) << "\n"
                                  << lackingRepro;
    }
}

INSTANTIATE_TEST_SUITE_P(RobustnessTable, P3PFamily, ::testing::ValuesIn(kFamilyCases),
                         [](const ::testing::TestParamInfo<FamilyCase>& info) {
                             return std::string(familyName(info.param.family));
                         });

// ================================================================================================
// Near the danger cylinder: misses vs the distance, ours against cv::solveP3P (SOLVEPNP_P3P)
// ================================================================================================

TEST(P3PDangerCylinder, OursMissesNoMoreThanOpenCV)
{
    // The P3P itself degenerates on the cylinder (two solutions merge; the error of any solver grows
    // like eps / rho, ~sqrt(eps) at rho = 0), so misses are expected close to it and the test
    // compares: with the scale-free tolerance 1e-6, ours may miss no more than cv::solveP3P.
    const double tolerance = 1e-6;
    const double distances[] = {1e-1, 1e-2, 1e-3, 1e-4, 1e-6, 1e-8, 0.0};
    const std::vector<NamedSolver> others = peers();
    size_t oursTotal = 0, cvTotal = 0;
    for (double rho : distances)
    {
        Options opt;
        Stats ours;
        ours.name = oursEntry().name;
        std::vector<Stats> pst(others.size());
        for (size_t k = 0; k < others.size(); ++k)
            pst[k].name = others[k].name;
        Failures failures;
        for (size_t i = 0; i < kFamilyCount; ++i)
        {
            // alternate the side of the cylinder: inside and outside
            opt.cylinderDistance = (i & 1) ? rho : -rho;
            const Instance in = makeInstance(Family::DangerCylinder, kSeed, i, opt);
            const SolveResult r = solveOursEntry(in);
            const Outcome o = evaluate(in, r, Measure::Relative);
            ours.add(i, o, tolerance, kResidualLimit);
            // Genuine solutions merge on the cylinder, so duplicates are not checked here.
            noteFailures(failures, in, r, o, tolerance, kResidualLimit, false);
            for (size_t k = 0; k < others.size(); ++k)
                pst[k].add(i, evaluate(in, others[k].solve(in), Measure::Relative), tolerance,
                           kResidualLimit);
        }
        std::ostringstream ctx;
        ctx << "DangerCylinder rho=" << rho;
        printStats(ctx.str(), ours);
        for (const Stats& s : pst)
            printStats(ctx.str(), s);
        oursTotal += ours.missed.size();
        const auto cvP3P = std::find_if(pst.begin(), pst.end(), [](const Stats& s) {
            return s.name == "cv::solveP3P SOLVEPNP_P3P";
        });
        ASSERT_NE(cvP3P, pst.end());
        cvTotal += cvP3P->missed.size();
        EXPECT_EQ(ours.threw, 0u) << ctx.str() << " " << failures.text("exception");
        EXPECT_EQ(ours.tooMany, 0u) << ctx.str() << " " << failures.text("more than 4 solutions");
        EXPECT_EQ(ours.badResidual, 0u) << ctx.str() << " " << failures.text("residual");
        if (rho >= 1e-4)  // far enough for every correct solver: errors ~eps/rho << tolerance
        {
            EXPECT_EQ(ours.missed.size(), 0u) << ctx.str() << " " << failures.text("miss");
        }
    }
    std::cout << "[ stats    ] DangerCylinder total misses: ours " << oursTotal
              << ", cv::solveP3P SOLVEPNP_P3P " << cvTotal << std::endl;
    EXPECT_LE(oursTotal, cvTotal);
}

}  // namespace
