// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Randomised noise-free P3P tests, General family: the Zeng-Wang solver (cv::resection::solveP3P,
// spaceResection and the kernel core::solveP3PZengWang) on the General family of
// test/common/p3p_instances.hpp, compared with cv::solveP3P (SOLVEPNP_P3P, SOLVEPNP_AP3P) and OpenGV
// (p3p_kneip, p3p_gao). The generator's own checks and the special families (the robustness table,
// the danger cylinder): test_p3p_families.cpp; the solvers and the evaluation both files use:
// test/common/p3p_random_checks.hpp.
//
// Definitions used throughout:
//  - "found": some returned solution is within the tolerance of the true pose. The error of a
//    solution is either absolute, ||R - R_true||_F + ||t - t_true|| (the General family: its scene
//    is at most ~20 units across, so absolute units are meaningful), or scale-free,
//    ||R - R_true||_F + ||C - C_true|| / scale (the special families: C the station, scale the
//    largest station-to-point distance; needed for aerial and UTM-sized scenes).
//  - "residual" of a returned solution: the largest angle (radians) between the ray R X_i + t to
//    control point i = 1..3 and the observed bearing of point i (resection_test::rayResidual).
//    A noise-free problem has a zero-residual true solution, so any returned solution with a
//    residual above 1e-6 rad is garbage (or a point behind the camera: angle ~ pi).
//  - "rotation error": the angle of R R_true^T of the best solution (radians).
// Every solver's rate and error quantiles are printed ("[ stats ]" lines) and recorded as
// GoogleTest properties.
// Under AddressSanitizer Eigen replaces malloc by its own aligned allocation (Eigen/src/Core/util/
// Memory.h tests __SANITIZE_ADDRESS__), but libopengv was built without it: the std::vector<...,
// Eigen::aligned_allocator> code p3p_random_checks.hpp shares with OpenGV (bearingVectors_t,
// transformations_t) then frees with the wrong function (ASan: bad-free in p3p_kneip). glibc's and
// ASan's malloc already return 16-byte aligned blocks, Eigen's default alignment, so plain malloc is
// correct. Must come before the first Eigen include (test_p3p_families.cpp does the same); no other
// object of these executables emits an out-of-line copy of Eigen's aligned_malloc, so the choice is
// consistent.
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "p3p_core.hpp"
#include "p3p_instances.hpp"
#include "p3p_random_checks.hpp"

namespace {

using namespace resection_test;
using namespace p3ptest;

// The kernel on photogrammetric rays (x, y, -f): not unit, other frame; R_cv = F R_pg.
SolveResult solveOursCorePhotogrammetric(const Instance& in)
{
    SolveResult res;
    const Eigen::Matrix3d F = cvToPhotogrammetric();
    Eigen::Matrix3d rays;
    for (int i = 0; i < 3; ++i)
        rays.col(i) = F * (in.bearings.col(i) / in.bearings(2, i)) * in.K(0, 0);
    std::vector<cv::resection::core::P3PSolution> sols;
    cv::resection::core::solveP3PZengWang(in.objectPoints3(), rays, sols);
    for (const auto& s : sols)
    {
        const Eigen::Matrix3d Rcv = F * s.R;
        res.poses.push_back({Rcv, -Rcv * s.station});
    }
    return res;
}

NamedSolver oursCorePg() { return {"ours core (x,y,-f rays)", solveOursCorePhotogrammetric}; }

constexpr double kPoseTolerance = 1e-6;  // the brief's ||dR||_F + ||dt|| bound
constexpr double kRequiredGeneralRate = 0.99999;

// ================================================================================================
// General family, 100,000 noise-free instances
// ================================================================================================

constexpr size_t kGeneralCount = 100000;

void checkGeneral(const NamedSolver& solver, size_t count)
{
    Stats st;
    st.name = solver.name;
    Failures failures;
    for (size_t i = 0; i < count; ++i)
    {
        const Instance in = makeInstance(Family::General, kSeed, i);
        const SolveResult r = solver.solve(in);
        const Outcome o = evaluate(in, r, Measure::Absolute);
        st.add(i, o, kPoseTolerance, kResidualLimit);
        noteFailures(failures, in, r, o, kPoseTolerance, kResidualLimit, true);
    }
    printStats("General", st);
    const size_t required =
        static_cast<size_t>(std::ceil(kRequiredGeneralRate * static_cast<double>(count)));
    EXPECT_GE(st.found, required) << failures.text("miss");
    EXPECT_EQ(st.badResidual, 0u) << "residual limit " << kResidualLimit << " rad; "
                                  << failures.text("residual");
    EXPECT_EQ(st.tooMany, 0u) << failures.text("more than 4 solutions");
    EXPECT_EQ(st.duplicated, 0u) << failures.text("duplicate solutions");
    EXPECT_EQ(st.threw, 0u) << failures.text("exception");
    EXPECT_LT(quantile(st.angleErrors, 0.5), 1e-13);
    if (!failures.empty())
        std::cout << "[ stats    ] " << solver.name << " on General (seed " << kSeed << "):\n"
                  << failures.all();
}

TEST(P3PRandom, EntryFindsTheTruePoseInGeneralInstances)
{
    checkGeneral(oursEntry(), kGeneralCount);
}

TEST(P3PRandom, CoreFindsTheTruePoseInGeneralInstances) { checkGeneral(oursCore(), kGeneralCount); }

TEST(P3PRandom, CoreOnPhotogrammetricRaysFindsTheTruePose) { checkGeneral(oursCorePg(), 20000); }

TEST(P3PRandom, SpaceResectionFindsTheTruePoseInGeneralInstances)
{
    checkGeneral(oursSpaceResection(), 20000);
}

// Every instance a peer solves is solved by our cv:: entry too, and every clean solution a peer
// returns is among ours.
TEST(P3PRandom, EverythingAPeerSolvesWeSolveToo)
{
    const std::vector<NamedSolver> others = peers();
    Stats ours;
    ours.name = oursEntry().name;
    std::vector<Stats> st(others.size());
    std::vector<size_t> peerOnly(others.size(), 0), lacking(others.size(), 0);
    std::string repro, lackingRepro;
    for (size_t k = 0; k < others.size(); ++k)
        st[k].name = others[k].name;
    for (size_t i = 0; i < kGeneralCount; ++i)
    {
        const Instance in = makeInstance(Family::General, kSeed, i);
        const SolveResult mine = solveOursEntry(in);
        const Outcome om = evaluate(in, mine, Measure::Absolute);
        ours.add(i, om, kPoseTolerance, kResidualLimit);
        for (size_t k = 0; k < others.size(); ++k)
        {
            const SolveResult theirs = others[k].solve(in);
            const Outcome o = evaluate(in, theirs, Measure::Absolute);
            st[k].add(i, o, kPoseTolerance, kResidualLimit);
            std::string detail;
            const size_t lack = cleanPeerSolutionsWeLack(in, theirs, mine, &detail);
            lacking[k] += lack;
            if (lack && lackingRepro.size() < 8000)
                lackingRepro += others[k].name + " has " + std::to_string(lack) +
                                " clean solution(s) we lack:\n" + reproduction(in, mine) + detail;
            if (o.best < kPoseTolerance && !(om.best < kPoseTolerance))
            {
                ++peerOnly[k];
                if (repro.size() < 20000)
                    repro += others[k].name + " solved it:\n" + reproduction(in, mine);
            }
        }
    }
    printStats("General", ours);
    for (size_t k = 0; k < others.size(); ++k)
    {
        printStats("General", st[k]);
        std::cout << "[ stats    ] General: " << others[k].name
                  << " solved, we did not: " << peerOnly[k]
                  << "; its clean solutions that we lack: " << lacking[k] << std::endl;
        EXPECT_EQ(peerOnly[k], 0u) << others[k].name << "\n" << repro;
        EXPECT_EQ(lacking[k], 0u) << others[k].name << "\n" << lackingRepro;
    }
}

}  // namespace
