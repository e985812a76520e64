// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The examples of Zeng & Wang (1992): the RWTH Aachen resection (Tables 1-4, eq. 66) and the
// tetrahedron of Fig. 5 (Tables 5-6, eqs. 63-65). Golden values: test/data/zeng_wang_1992_examples.json
// ("published_*": the printed digits; "computed_reference": an independent double-precision
// reproduction, see doc/p3p.md, Reproduction of the paper).
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/resection.hpp>

#include <cmath>

#include "json_data.hpp"

namespace {

using cv::resection::ExteriorOrientation;
using namespace resection_test;

struct ZengWangData
{
    cv::FileStorage fs;
    ZengWangData() : fs(dataPath("zeng_wang_1992_examples.json"), cv::FileStorage::READ) {}
    cv::FileNode aachen() const { return fs["aachen"]; }
    cv::FileNode tetrahedron() const { return fs["tetrahedron"]; }
};

cv::Vec3d vec3(const std::vector<double>& v) { return cv::Vec3d(v.at(0), v.at(1), v.at(2)); }
cv::Vec4d vec4(const std::vector<double>& v)
{
    return cv::Vec4d(v.at(0), v.at(1), v.at(2), v.at(3));
}

// Coefficients (x^2, y^2, xy, x, y, 1) of a homogeneous conic matrix, scaled to unit x^2.
std::vector<double> conicCoefficients(const cv::Matx33d& C)
{
    const double s = C(0, 0);
    return {1.0, C(1, 1) / s, 2 * C(0, 1) / s, 2 * C(0, 2) / s, 2 * C(1, 2) / s, C(2, 2) / s};
}

// Solutions of the Aachen points 1-3 (and 4), photogrammetric form, f in mm.
std::vector<ExteriorOrientation> solveAachen(const ZengWangData& d, int points)
{
    std::vector<cv::Point3d> X = readPoints3(d.aachen()["object_points_m"]);
    std::vector<cv::Point2d> x = readPoints2(d.aachen()["image_points_mm"]);
    X.resize(points);
    x.resize(points);
    std::vector<ExteriorOrientation> sol;
    cv::resection::spaceResection(X, x, (double)d.aachen()["principal_distance_mm"], sol);
    return sol;
}

TEST(ZengWangAachen, TwoSolutionsMatchThePaper)
{
    ZengWangData d;
    ASSERT_TRUE(d.fs.isOpened());
    const std::vector<ExteriorOrientation> sol = solveAachen(d, 3);
    ASSERT_EQ(sol.size(), 2u);
    // Order by the root n: solution 1 has n = 1.4589, solution 2 n = 0.8601.
    const ExteriorOrientation& s1 = sol[0].n > sol[1].n ? sol[0] : sol[1];
    const ExteriorOrientation& s2 = sol[0].n > sol[1].n ? sol[1] : sol[0];
    const cv::FileNode ref = d.aachen()["computed_reference"];
    const cv::FileNode p1 = d.aachen()["published_solution_1"];
    const cv::FileNode p2 = d.aachen()["published_solution_2"];

    // Roots: the independent reproduction to 1e-9; the printed digits to 1e-4 (doc/p3p.md,
    // Reproduction: both printed roots are off by the same 5.8e-5).
    EXPECT_NEAR(s1.n, (double)ref["solution_1"]["n"], 1e-9);
    EXPECT_NEAR(s2.n, (double)ref["solution_2"]["n"], 1e-9);
    EXPECT_NEAR(s1.n, (double)p1["n"], 1e-4);
    EXPECT_NEAR(s2.n, (double)p2["n"], 1e-4);

    // Stations: reproduction to 1e-8 m; printed values to their last digit (1 mm) for solution 1,
    // and 5 mm for the ill-conditioned solution 2 (printed X 110.512, its Table 4 implies 110.5154).
    EXPECT_LT(cv::norm(s1.station - vec3(readNumbers(ref["solution_1"]["station_m"]))), 1e-8);
    EXPECT_LT(cv::norm(s2.station - vec3(readNumbers(ref["solution_2"]["station_m"]))), 1e-8);
    EXPECT_LT(cv::norm(s1.station - vec3(readNumbers(p1["station_m"])), cv::NORM_INF), 1e-3);
    EXPECT_LT(cv::norm(s2.station - vec3(readNumbers(p2["station_m"])), cv::NORM_INF), 5e-3);

    // Pope parameters: solution 1 to the printed digits; solution 2 with the sign of eq. 50
    // resolved, to the conditioning of that solution (2e-4).
    EXPECT_LT(cv::norm(s1.pope - vec4(readNumbers(ref["solution_1"]["pope_dabc"]))), 1e-9);
    EXPECT_LT(cv::norm(s2.pope - vec4(readNumbers(ref["solution_2"]["pope_dabc"]))), 1e-9);
    EXPECT_LT(cv::norm(s1.pope - vec4(readNumbers(p1["pope_dabc"])), cv::NORM_INF), 5e-6);
    EXPECT_LT(cv::norm(s2.pope - vec4(readNumbers(p2["pope_dabc_sign_resolved"])), cv::NORM_INF),
              2e-4);

    // R is the Pope matrix of eq. 38 and reproduces the three image points exactly.
    const std::vector<cv::Point3d> X = readPoints3(d.aachen()["object_points_m"]);
    const std::vector<cv::Point2d> x = readPoints2(d.aachen()["image_points_mm"]);
    const double f = d.aachen()["principal_distance_mm"];
    for (const ExteriorOrientation* s : {&s1, &s2})
    {
        EXPECT_LT(cv::norm(s->R - cv::resection::popeToRotationMatrix(s->pope)), 1e-14);
        for (int i = 0; i < 3; ++i)
        {
            const cv::Vec3d Xc = s->R * (cv::Vec3d(X[i]) - s->station);
            ASSERT_LT(Xc[2], 0.0);
            EXPECT_NEAR(-f * Xc[0] / Xc[2], x[i].x, 1e-9);
            EXPECT_NEAR(-f * Xc[1] / Xc[2], x[i].y, 1e-9);
        }
    }
}

TEST(ZengWangAachen, TruePoseIsCloseToSolutionOne)
{
    ZengWangData d;
    const std::vector<ExteriorOrientation> sol = solveAachen(d, 4);
    ASSERT_EQ(sol.size(), 2u);
    const cv::FileNode truth = d.aachen()["true_pose"];
    const cv::FileNode printed = d.aachen()["published_solution_1"];
    // The published true pose comes from more points than three: the paper's own solution 1 is
    // 8 mm from it. Ours is as close as the printed one, to the printed rounding (0.5 mm, 5e-6).
    const cv::Vec3d S = vec3(readNumbers(truth["station_m"]));
    const cv::Vec4d q = vec4(readNumbers(truth["pope_dabc"]));
    EXPECT_LT(cv::norm(sol[0].station - S),
              cv::norm(vec3(readNumbers(printed["station_m"])) - S) + 1e-3);
    EXPECT_LT(cv::norm(sol[0].pope - q),
              cv::norm(vec4(readNumbers(printed["pope_dabc"])) - q) + 1e-5);
}

TEST(ZengWangAachen, FourthPointSelectsSolutionOne)
{
    ZengWangData d;
    const std::vector<ExteriorOrientation> sol = solveAachen(d, 4);
    ASSERT_EQ(sol.size(), 2u);
    // Sorted by the fourth point: solution 1 first, 0.006 mm vs 9.23 mm (doc/p3p.md).
    EXPECT_NEAR(sol[0].n, (double)d.aachen()["computed_reference"]["solution_1"]["n"], 1e-9);
    EXPECT_NEAR(sol[0].fourthPointError, 0.006, 0.001);
    EXPECT_NEAR(sol[1].fourthPointError, 9.23, 0.01);

    // Table 3: for solution 1 the direction numbers (1, dY/dX, dZ/dX) of the fourth image ray in
    // object space equal those of the control point, to one unit of the printed third decimal (the
    // paper's digits come from its roots, which are off by 5.8e-5, and are partly truncated).
    const std::vector<cv::Point3d> X = readPoints3(d.aachen()["object_points_m"]);
    const std::vector<cv::Point2d> x = readPoints2(d.aachen()["image_points_mm"]);
    const double f = d.aachen()["principal_distance_mm"];
    const std::vector<std::vector<double>> t3 =
        readRows(d.aachen()["table3_solution1_direction_numbers"]["image"]);
    for (int i = 0; i < 4; ++i)
    {
        const cv::Vec3d ray = sol[0].R.t() * cv::Vec3d(x[i].x, x[i].y, -f);
        EXPECT_NEAR(ray[1] / ray[0], t3[i][1], 1e-3) << "point " << i + 1;
        EXPECT_NEAR(ray[2] / ray[0], t3[i][2], 1e-3) << "point " << i + 1;
    }
}

TEST(ZengWangAachen, OpenCvFormAgreesWithPhotogrammetricForm)
{
    ZengWangData d;
    const std::vector<cv::Point3d> X = readPoints3(d.aachen()["object_points_m"]);
    const std::vector<cv::Point2d> x = readPoints2(d.aachen()["image_points_mm"]);
    const double f = d.aachen()["principal_distance_mm"];
    // Pixels (u, v) = (x, -y) with K = diag(f, f, 1): the same camera in OpenCV's frame.
    std::vector<cv::Point2d> uv;
    for (const cv::Point2d& p : x)
        uv.emplace_back(p.x, -p.y);
    const cv::Matx33d K(f, 0, 0, 0, f, 0, 0, 0, 1);
    std::vector<cv::Mat> rvecs, tvecs;
    ASSERT_EQ(cv::resection::solveP3P(X, uv, K, cv::noArray(), rvecs, tvecs), 2);
    const std::vector<ExteriorOrientation> sol = solveAachen(d, 4);
    for (int i = 0; i < 2; ++i)
    {
        const ExteriorOrientation eo =
            cv::resection::exteriorOrientationFromRvecTvec(rvecs[i], tvecs[i]);
        EXPECT_LT(cv::norm(eo.station - sol[i].station), 1e-9);
        EXPECT_LT(cv::norm(eo.pope - sol[i].pope), 1e-12);
    }
}

TEST(ZengWangAachen, CriticalHyperbolaEq66)
{
    ZengWangData d;
    const std::vector<ExteriorOrientation> sol = solveAachen(d, 4);
    ASSERT_EQ(sol.size(), 2u);
    const cv::FileNode eq66 = d.aachen()["critical_curve_eq66"];
    // Eq. 66 is in centimetres: f = 6.3874 cm, normalised to a unit x^2 coefficient.
    const double fcm = 0.1 * (double)d.aachen()["principal_distance_mm"];
    const cv::Matx33d C = cv::resection::criticalConic(sol[0], sol[1], fcm);
    EXPECT_LT(cv::norm(C - C.t()), 1e-15);
    const std::vector<double> got = conicCoefficients(C);
    const std::vector<double> recomputed =
        readNumbers(eq66["computed_coefficients_x2_y2_xy_x_y_1"]);
    const std::vector<double> printed = readNumbers(eq66["coefficients_x2_y2_xy_x_y_1"]);
    for (int k = 0; k < 6; ++k)
    {
        EXPECT_NEAR(got[k], recomputed[k], 1e-6 * std::abs(recomputed[k])) << "coefficient " << k;
        // The printed coefficients come from the rounded, ill-conditioned solution 2: 2-3 %.
        EXPECT_NEAR(got[k], printed[k], 0.03 * std::abs(printed[k])) << "coefficient " << k;
    }
    // A hyperbola (indefinite 2x2 part) through the image points 1-3 (they fit both solutions) and
    // not through point 4.
    EXPECT_LT(C(0, 0) * C(1, 1) - C(0, 1) * C(0, 1), 0.0);
    const std::vector<cv::Point2d> x = readPoints2(d.aachen()["image_points_mm"]);
    for (int i = 0; i < 3; ++i)
        EXPECT_LT(cv::resection::criticalCurveAngle(sol[0], sol[1], 0.1 * x[i], fcm), 1e-9);
    const double angle4 = cv::resection::criticalCurveAngle(sol[0], sol[1], 0.1 * x[3], fcm);
    EXPECT_GT(angle4, 1e-3);
    // The angle does not depend on the image unit.
    EXPECT_NEAR(angle4,
                cv::resection::criticalCurveAngle(sol[0], sol[1], x[3],
                                                  (double)d.aachen()["principal_distance_mm"]),
                1e-12);
}

TEST(ZengWangAachen, CriticalConicPixelFormMatchesPhotogrammetricForm)
{
    ZengWangData d;
    const std::vector<ExteriorOrientation> sol = solveAachen(d, 4);
    const double f = d.aachen()["principal_distance_mm"];
    // Pixels with 0.01 mm pitch and the principal point at (2000, 1500).
    const double px = 0.01, cx = 2000, cy = 1500;
    const cv::Matx33d K(f / px, 0, cx, 0, f / px, cy, 0, 0, 1);
    cv::Mat r1, t1, r2, t2;
    cv::resection::exteriorOrientationToRvecTvec(sol[0], r1, t1);
    cv::resection::exteriorOrientationToRvecTvec(sol[1], r2, t2);
    const cv::Matx33d Cpix = cv::resection::criticalConicPixels(r1, t1, r2, t2, K);
    const cv::Matx33d Cpg = cv::resection::criticalConic(sol[0], sol[1], f);
    // (x, y, 1) = A (u, v, 1) with x = px (u - cx), y = -px (v - cy): Cpix ~ A^T Cpg A.
    const cv::Matx33d A(px, 0, -px * cx, 0, -px, px * cy, 0, 0, 1);
    cv::Matx33d expected = A.t() * Cpg * A;
    expected *= 1.0 / cv::norm(expected);
    const double sign = (expected.dot(Cpix) < 0) ? -1.0 : 1.0;
    EXPECT_LT(cv::norm(sign * Cpix - expected), 1e-9);
    const std::vector<cv::Point2d> x = readPoints2(d.aachen()["image_points_mm"]);
    const cv::Point2d uv4(cx + x[3].x / px, cy - x[3].y / px);
    EXPECT_NEAR(cv::resection::criticalCurveAnglePixels(r1, t1, r2, t2, K, cv::noArray(), uv4),
                cv::resection::criticalCurveAngle(sol[0], sol[1], x[3], f), 1e-9);
}

// The tetrahedron of Fig. 5: equilateral base B, C, A (points 1, 2, 3), station (0, 0, 70), R = I.
std::vector<ExteriorOrientation> solveTetrahedron(const std::vector<cv::Point3d>& X, double f)
{
    std::vector<cv::Point2d> x;
    for (const cv::Point3d& P : X)
    {
        const cv::Vec3d Xc = cv::Vec3d(P) - cv::Vec3d(0, 0, 70);
        x.emplace_back(-f * Xc[0] / Xc[2], -f * Xc[1] / Xc[2]);
    }
    std::vector<ExteriorOrientation> sol;
    cv::resection::spaceResection(X, x, f, sol);
    return sol;
}

// Index of the solution whose station is nearest to S.
const ExteriorOrientation& nearest(const std::vector<ExteriorOrientation>& sol, const cv::Vec3d& S)
{
    size_t best = 0;
    for (size_t i = 1; i < sol.size(); ++i)
        if (cv::norm(sol[i].station - S) < cv::norm(sol[best].station - S))
            best = i;
    return sol[best];
}

TEST(ZengWangTetrahedron, FourStationsOfTable6)
{
    ZengWangData d;
    const cv::FileNode t = d.tetrahedron();
    const std::vector<ExteriorOrientation> sol =
        solveTetrahedron(readPoints3(t["control_points_BCA_m"]), t["principal_distance_m"]);
    ASSERT_EQ(sol.size(), 4u);
    const std::vector<std::vector<double>> printed = readRows(t["table6_stations_m"]);
    const std::vector<std::vector<double>> computed = readRows(t["computed_stations_m"]);
    for (int i = 0; i < 4; ++i)
    {
        const ExteriorOrientation& s = nearest(sol, vec3(computed[i]));
        EXPECT_LT(cv::norm(s.station - vec3(computed[i])), 1e-6) << "station " << i + 1;
        // Table 6 is printed to 1 mm (S3's Z 39.477 and S4's Y 45.148 round the other way).
        EXPECT_LT(cv::norm(s.station - vec3(printed[i]), cv::NORM_INF), 2e-3)
            << "station " << i + 1;
    }
    // Four distinct stations.
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
            EXPECT_GT(cv::norm(sol[i].station - sol[j].station), 10.0);
    // The true pose has R = I.
    EXPECT_LT(cv::norm(nearest(sol, cv::Vec3d(0, 0, 70)).pope - cv::Vec4d(1, 0, 0, 0)), 1e-9);
}

TEST(ZengWangTetrahedron, ExactEquilateralDoubleRoot)
{
    // Exact coordinates make n = 1 an exact double root: a plain Ferrari solve returns
    // 1 +- 6.7e-8 i and loses the stations S1 and S2.
    const double h = 25.0 * std::sqrt(3.0);
    const std::vector<cv::Point3d> X = {{-25, -h / 3, 0}, {25, -h / 3, 0}, {0, 2 * h / 3, 0}};
    const std::vector<ExteriorOrientation> sol = solveTetrahedron(X, 0.07);
    ASSERT_EQ(sol.size(), 4u);
    // Stations by symmetry: (0,0,70), and the three images of it, at the same height z, at
    // distance rho from the axis under the three vertices' bisectors.
    const ExteriorOrientation& s1 = nearest(sol, cv::Vec3d(0, 0, 70));
    EXPECT_LT(cv::norm(s1.station - cv::Vec3d(0, 0, 70)), 1e-9);
    int doubleRoots = 0;
    for (const ExteriorOrientation& s : sol)
        doubleRoots += std::abs(s.n - 1.0) < 1e-9;
    EXPECT_EQ(doubleRoots, 2);
    const double z = nearest(sol, cv::Vec3d(0, 45, 39)).station[2];
    for (const ExteriorOrientation& s : sol)
    {
        if (cv::norm(s.station - s1.station) < 1e-6)
            continue;
        EXPECT_NEAR(s.station[2], z, 1e-9);
        EXPECT_NEAR(std::hypot(s.station[0], s.station[1]), 45.147448, 1e-5);
    }
}

// Eq. 61 coefficients (N1 x^2, N2 y^2, N3 z^2, N4 xy, N5 yz, N6 zx) -> conic in (x, y, 1), z = -f.
cv::Matx33d conicOfEq61(const std::vector<double>& N, double f)
{
    const cv::Matx33d Q(N[0], N[3] / 2, N[5] / 2, N[3] / 2, N[1], N[4] / 2, N[5] / 2, N[4] / 2,
                        N[2]);
    const cv::Matx33d D(1, 0, 0, 0, 1, 0, 0, 0, -f);
    cv::Matx33d C = D * Q * D;
    return C * (1.0 / cv::norm(C));
}

TEST(ZengWangTetrahedron, CriticalLinesEq63To65)
{
    ZengWangData d;
    const cv::FileNode t = d.tetrahedron();
    const double f = t["principal_distance_m"];
    const std::vector<ExteriorOrientation> sol =
        solveTetrahedron(readPoints3(t["control_points_BCA_m"]), f);
    ASSERT_EQ(sol.size(), 4u);
    const std::vector<std::vector<double>> st = readRows(t["computed_stations_m"]);
    const ExteriorOrientation& S1 = nearest(sol, vec3(st[0]));
    const ExteriorOrientation& S2 = nearest(sol, vec3(st[1]));
    const ExteriorOrientation& S4 = nearest(sol, vec3(st[3]));
    struct Case
    {
        const ExteriorOrientation *left, *right;
        const char* key;
        double tol;
    };
    // Eq. 63 is printed correctly (40.6989 xy - 8.3919 xz); the reproduction of eqs. 64/65 is in
    // the data file (the printed eq. 64 used a transposed rotation).
    for (const Case& c :
         {Case{&S1, &S4, "eq63_S1_S4_published", 1e-4}, Case{&S1, &S4, "eq63_S1_S4_computed", 1e-6},
          Case{&S1, &S2, "eq64_S1_S2_computed", 1e-5}, Case{&S2, &S4, "eq65_S2_S4_computed", 1e-5}})
    {
        const cv::Matx33d expected = conicOfEq61(readNumbers(t[c.key]), f);
        const cv::Matx33d C = cv::resection::criticalConic(*c.left, *c.right, f);
        const double sign = expected.dot(C) < 0 ? -1.0 : 1.0;
        EXPECT_LT(cv::norm(sign * C - expected), c.tol) << c.key;
    }
    // Eq. 63: x (y - 0.20619 z) = 0, i.e. the lines x = 0 and y = -0.014433 m on the image plane.
    EXPECT_LT(cv::resection::criticalCurveAngle(S1, S4, cv::Point2d(0.0, 0.01), f), 1e-9);
    EXPECT_LT(cv::resection::criticalCurveAngle(S1, S4, cv::Point2d(0.02, -0.0144330), f), 1e-5);
    EXPECT_GT(cv::resection::criticalCurveAngle(S1, S4, cv::Point2d(0.01, 0.01), f), 1e-2);
}

}  // namespace
