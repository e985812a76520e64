// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Twin P4P input: layouts and types, distortion, bad input and the paper's form at its singular
// configuration; cv::resection::barycentricCoordinates.
#include <gtest/gtest.h>

#include "expect_throws.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/resection/twin_p4p.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "twin_p4p_checks.hpp"
#include "twin_p4p_scenes.hpp"

namespace {

using namespace resection_test;
using namespace twintest;

// ================================================================================================
// Input layouts, types, distortion and bad input
// ================================================================================================

TEST(TwinP4PInput, LayoutsAndTypes)
{
    TwinSceneOptions o;
    o.unknowns = 7;
    const TwinScene s = makeTwinScene(TwinGeometry::CloseRange, kSeed + 9, 0, o);
    const TwinRun ref = runPixels(s, cv::resection::TWIN_P4P_VIRTUAL_BASIS, false);
    ASSERT_LT(maxOf(errors(ref.X, s)), 1e-9 * s.scale);

    auto asMat = [](const std::vector<cv::Point2d>& p, int type) {  // Nx2 1-channel
        cv::Mat m(static_cast<int>(p.size()), 2, CV_64F, const_cast<cv::Point2d*>(p.data()));
        cv::Mat out;
        m.convertTo(out, type);
        return out;
    };
    const std::vector<cv::Point3d> X = knownPointsCv(s);
    std::vector<cv::Point3f> Xf(X.begin(), X.end());
    const cv::Mat X13 = cv::Mat(X).reshape(3, 1);  // 1x4 3-channel
    const cv::Mat Xn3 = cv::Mat(X).reshape(1, 4);  // 4x3 1-channel
    const std::vector<cv::Point2d> kl = observationsCv(s, 0, true, false),
                                   kr = observationsCv(s, 1, true, false),
                                   ul = observationsCv(s, 0, false, false),
                                   ur = observationsCv(s, 1, false, false);
    std::vector<cv::Point2f> klf(kl.begin(), kl.end()), ulf(ul.begin(), ul.end());
    const cv::Mat K0 = cv::Mat(cameraMatrixCv(s, 0)), K1f = [&] {
        cv::Mat k;
        cv::Mat(cameraMatrixCv(s, 1)).convertTo(k, CV_32F);
        return k;
    }();

    // Float inputs lose the digits of float: compare at float precision.
    std::vector<cv::Point3d> outD;
    cv::resection::intersectTwinP4P(Xf, klf, asMat(kr, CV_32F), ulf,
                                    asMat(ur, CV_64F).reshape(2, 1), K0, cv::noArray(), K1f,
                                    cv::noArray(), outD);
    ASSERT_EQ(outD.size(), ul.size());
    for (size_t i = 0; i < ul.size(); ++i)
        EXPECT_LT(cv::norm(cv::Vec3d(outD[i]) - cv::Vec3d(ref.X(0, i), ref.X(1, i), ref.X(2, i))),
                  1e-4 * s.scale);

    // Double inputs in every layout: the same answer to rounding; outputs as Point3f, Mat_<float>.
    std::vector<cv::Point3f> outF;
    cv::resection::intersectTwinP4P(X13, asMat(kl, CV_64F), cv::Mat(kr).reshape(2, 4), cv::Mat(ul),
                                    asMat(ur, CV_64F), K0, cv::Mat(), cv::Mat(cameraMatrixCv(s, 1)),
                                    cv::Mat(), outF);
    ASSERT_EQ(outF.size(), ul.size());
    cv::Mat_<double> outM;
    cv::Mat quality, residuals;
    cv::resection::intersectTwinP4P(Xn3, kl, kr, ul, ur, K0, cv::noArray(), cameraMatrixCv(s, 1),
                                    cv::noArray(), outM, cv::resection::TWIN_P4P_VIRTUAL_BASIS,
                                    quality, residuals);
    ASSERT_EQ(outM.rows, static_cast<int>(ul.size()));
    ASSERT_EQ(outM.cols, 3);
    ASSERT_EQ(quality.rows, static_cast<int>(ul.size()));
    ASSERT_EQ(quality.type(), CV_64F);
    ASSERT_EQ(residuals.rows, static_cast<int>(ul.size()));
    for (size_t i = 0; i < ul.size(); ++i)
    {
        const cv::Vec3d r(ref.X(0, i), ref.X(1, i), ref.X(2, i));
        EXPECT_LT(cv::norm(cv::Vec3d(outF[i].x, outF[i].y, outF[i].z) - r), 1e-6 * s.scale);
        EXPECT_LT(cv::norm(cv::Vec3d(outM(static_cast<int>(i), 0), outM(static_cast<int>(i), 1),
                                     outM(static_cast<int>(i), 2)) -
                           r),
                  1e-12 * s.scale);
        EXPECT_GT(quality.at<double>(static_cast<int>(i)), 0.0);
        EXPECT_LT(residuals.at<double>(static_cast<int>(i)), 1e-9 * s.scale);
    }
    // No unknown points: an empty 0x3 result.
    cv::Mat empty;
    cv::resection::intersectTwinP4P(X, kl, kr, cv::noArray(), cv::noArray(), K0, cv::noArray(), K0,
                                    cv::noArray(), empty);
    EXPECT_EQ(empty.rows, 0);
}

TEST(TwinP4PInput, DistortionIsUndistortedFirst)
{
    TwinSceneOptions o;
    o.unknowns = 20;
    double worst = 0.0;
    for (int k = 0; k < trials(20); ++k)
    {
        const TwinScene s = makeTwinScene(TwinGeometry::CloseRange, kSeed + 10, k, o);
        const cv::Mat dist = (cv::Mat_<double>(1, 5) << -0.12, 0.05, 0.001, -0.0005, 0.0);
        std::vector<cv::Point2d> px[2][2];
        for (int c = 0; c < 2; ++c)
        {
            const Eigen::Matrix3d R = s.R[c];
            cv::Mat Rm(3, 3, CV_64F), rvec;
            for (int r = 0; r < 3; ++r)
                for (int q = 0; q < 3; ++q)
                    Rm.at<double>(r, q) = R(r, q);
            cv::Rodrigues(Rm, rvec);
            const Eigen::Vector3d t = s.t(c);
            const cv::Vec3d tvec(t.x(), t.y(), t.z());
            std::vector<cv::Point3d> unk;
            for (int i = 0; i < s.unknown.cols(); ++i)
                unk.emplace_back(s.unknown(0, i), s.unknown(1, i), s.unknown(2, i));
            cv::projectPoints(knownPointsCv(s), rvec, tvec, cameraMatrixCv(s, c), dist, px[c][0]);
            cv::projectPoints(unk, rvec, tvec, cameraMatrixCv(s, c), dist, px[c][1]);
        }
        cv::Mat P;
        cv::resection::intersectTwinP4P(knownPointsCv(s), px[0][0], px[1][0], px[0][1], px[1][1],
                                        cameraMatrixCv(s, 0), dist, cameraMatrixCv(s, 1), dist, P);
        worst = std::max(worst, maxOf(errors(pointsFromMat(P), s)) / s.scale);
    }
    // cv::undistortPoints iterates a fixed number of times: its residual, not the method, sets the
    // level here.
    stats("with distortion (k1 = -0.12): worst relative error " + fmt(worst) +
          " (cv::undistortPoints' fixed iterations)");
    EXPECT_LT(worst, 1e-5);
}

using resection_test::expectThrows;

TEST(TwinP4PInput, BadInputThrowsClearErrors)
{
    TwinSceneOptions o;
    o.unknowns = 5;
    const TwinScene s = makeTwinScene(TwinGeometry::CloseRange, kSeed + 11, 0, o);
    const std::vector<cv::Point3d> X = knownPointsCv(s);
    const std::vector<cv::Point2d> kl = observationsCv(s, 0, true), kr = observationsCv(s, 1, true),
                                   ul = observationsCv(s, 0, false),
                                   ur = observationsCv(s, 1, false);
    const cv::Matx33d K0 = cameraMatrixCv(s, 0), K1 = cameraMatrixCv(s, 1);
    auto run = [&](const std::vector<cv::Point3d>& Xk, const std::vector<cv::Point2d>& a,
                   const std::vector<cv::Point2d>& b, const std::vector<cv::Point2d>& c,
                   const std::vector<cv::Point2d>& d,
                   int method = cv::resection::TWIN_P4P_VIRTUAL_BASIS) {
        cv::Mat P;
        cv::resection::intersectTwinP4P(Xk, a, b, c, d, K0, cv::noArray(), K1, cv::noArray(), P,
                                        method);
    };
    std::vector<cv::Point3d> three(X.begin(), X.begin() + 3), five = X;
    five.push_back(X[0] + cv::Point3d(1, 2, 3));
    expectThrows([&] { run(three, kl, kr, ul, ur); }, cv::Error::StsBadSize, "exactly 4",
                 "three known points");
    expectThrows([&] { run(five, kl, kr, ul, ur); }, cv::Error::StsBadSize, "exactly 4",
                 "five known points");
    std::vector<cv::Point2d> kl3(kl.begin(), kl.begin() + 3), ul4(ul.begin(), ul.begin() + 4);
    expectThrows([&] { run(X, kl3, kr, ul, ur); }, cv::Error::StsBadSize, "knownPixelsLeft",
                 "three known pixels");
    expectThrows([&] { run(X, kl, kr, ul4, ur); }, cv::Error::StsBadSize, "pixelsRight",
                 "mismatched unknowns");
    std::vector<cv::Point3d> nanX = X;
    nanX[2].y = std::nan("");
    expectThrows([&] { run(nanX, kl, kr, ul, ur); }, cv::Error::StsBadArg, "NaN",
                 "NaN known point");
    std::vector<cv::Point2d> nanU = ul;
    nanU[1].x = std::numeric_limits<double>::infinity();
    expectThrows([&] { run(X, kl, kr, nanU, ur); }, cv::Error::StsBadArg, "NaN", "Inf pixel");
    std::vector<cv::Point3d> same = X;
    same[3] = same[1];
    expectThrows([&] { run(same, kl, kr, ul, ur); }, cv::Error::StsBadArg, "coincide",
                 "coincident known points");
    std::vector<cv::Point3d> line = X;
    for (int k = 0; k < 4; ++k)
        line[k] = X[0] + (k + 1.0) * (X[1] - X[0]);
    expectThrows([&] { run(line, kl, kr, ul, ur); }, cv::Error::StsBadArg, "collinear",
                 "collinear known points");
    // Coplanar known points: the tetrahedron methods refuse, the default works.
    TwinSceneOptions flat = o;
    flat.thickness = 0.0;
    const TwinScene c = makeTwinScene(TwinGeometry::CloseRange, kSeed + 11, 1, flat);
    for (const int m : {cv::resection::TWIN_P4P_PAPER, cv::resection::TWIN_P4P_LEAST_SQUARES})
        expectThrows([&] { runPixels(c, m, false); }, cv::Error::StsBadArg, "coplanar",
                     methodName(m));
    EXPECT_LT(maxOf(errors(runPixels(c, cv::resection::TWIN_P4P_VIRTUAL_BASIS, false).X, c)),
              1e-9 * c.scale);
    expectThrows([&] { run(X, kl, kr, ul, ur, 7); }, cv::Error::StsBadArg,
                 "unknown twin P4P method", "method 7");
    // Types, camera matrices, principal distances, distances.
    expectThrows(
        [&] {
            cv::Mat P;
            cv::Mat X8(4, 3, CV_8U, cv::Scalar(1));
            cv::resection::intersectTwinP4P(X8, kl, kr, ul, ur, K0, cv::noArray(), K1,
                                            cv::noArray(), P);
        },
        cv::Error::StsUnsupportedFormat, "CV_32F or CV_64F", "CV_8U known points");
    expectThrows(
        [&] {
            cv::Mat P;
            cv::resection::intersectTwinP4P(X, kl, kr, ul, ur,
                                            cv::Matx33d(0, 0, 0, 0, 1, 0, 0, 0, 1), cv::noArray(),
                                            K1, cv::noArray(), P);
        },
        cv::Error::StsBadArg, "focal", "zero focal length");
    expectThrows(
        [&] {
            cv::Mat P;
            cv::resection::intersectBarycentric(X, kl, kr, ul, ur, 0.0, 1.0, P);
        },
        cv::Error::StsBadArg, "principalDistanceLeft", "f = 0");
    expectThrows(
        [&] {
            cv::Mat P;
            cv::resection::intersectBarycentric(
                X, kl, kr, ul, ur, 1.0, 1.0, P, cv::resection::TWIN_P4P_PAPER, cv::noArray(),
                cv::noArray(), cv::Vec4d(1, 2, -3, 4), cv::Vec4d(1, 2, 3, 4));
        },
        cv::Error::StsBadArg, "distancesLeft", "negative distance");
    std::vector<cv::Point2d> nanDir = ul;
    nanDir[0].y = std::nan("");
    expectThrows(
        [&] {
            cv::Mat P;
            cv::resection::intersectTwinP4PTheodolite(X, kl, kr, nanDir, ur, P);
        },
        cv::Error::StsBadArg, "NaN", "NaN direction");
    // Degenerate rays of the known points (all four image points on a line): no distances.
    std::vector<cv::Point2d> onLine;
    for (int k = 0; k < 4; ++k)
        onLine.emplace_back(100.0 + 50.0 * k, 200.0 + 20.0 * k);
    expectThrows([&] { run(X, onLine, kr, ul, ur); }, cv::Error::StsBadArg, "collinear",
                 "collinear image points");
}

// No NaN ever: the paper's form exactly at its singular configuration (noise-free points in the
// plane through the base and P3 P4) returns finite points flagged by quality.
TEST(TwinP4PInput, SingularPapersFormIsFlaggedNotNaN)
{
    TwinSceneOptions o;
    o.epipolarOffset = 0.0;
    o.unknowns = 20;
    double worstQ = 0.0;
    int flagged = 0, total = 0;
    for (int k = 0; k < trials(20); ++k)
    {
        const TwinScene s = makeTwinScene(TwinGeometry::CloseRange, kSeed + 12, k, o);
        const TwinRun r = runPixels(s, cv::resection::TWIN_P4P_PAPER, false);
        const TwinRun v = runPixels(s, cv::resection::TWIN_P4P_VIRTUAL_BASIS, false);
        for (int i = 0; i < r.X.cols(); ++i)
        {
            ASSERT_TRUE(r.X.col(i).allFinite());
            ASSERT_TRUE(std::isfinite(r.quality[i]) && std::isfinite(r.residual[i]));
            worstQ = std::max(worstQ, r.quality[i]);
            flagged += r.quality[i] < 1e-6;
            ++total;
        }
        EXPECT_LT(maxOf(errors(v.X, s)), 1e-9 * s.scale);  // the default does not care
    }
    stats("paper's form in its singular plane: " + std::to_string(flagged) + " of " +
          std::to_string(total) + " points with quality < 1e-6, largest quality " + fmt(worstQ));
    EXPECT_LT(worstQ, 1e-6);
}

// ================================================================================================
// Barycentric coordinates (eqs. 1.6-1.12)
// ================================================================================================

TEST(BarycentricCoordinates, ReproducePointsAndVertices)
{
    Rng rng(kSeed);
    double worstSum = 0.0, worstX = 0.0, worstSolve = 0.0;
    for (int k = 0; k < trials(500); ++k)
    {
        // Random tetrahedra, including UTM-like offsets.
        const Eigen::Vector3d offset =
            k % 4 == 3 ? Eigen::Vector3d(5e5, 5.3e6, 300) : Eigen::Vector3d::Zero();
        const Eigen::Matrix<double, 3, 4> T =
            twin_detail::wellShapedTetrahedron(rng, offset, Eigen::Vector3d(50, 50, 50), 0.05);
        std::vector<cv::Point3d> tet, pts;
        for (int j = 0; j < 4; ++j)
            tet.emplace_back(T(0, j), T(1, j), T(2, j));
        for (int j = 0; j < 4; ++j)
            pts.push_back(tet[j]);
        for (int i = 0; i < 10; ++i)
            pts.emplace_back(offset.x() + rng.uniform(-200, 200),
                             offset.y() + rng.uniform(-200, 200),
                             offset.z() + rng.uniform(-200, 200));
        cv::Mat L;
        cv::resection::barycentricCoordinates(pts, tet, L);
        ASSERT_EQ(L.rows, static_cast<int>(pts.size()));
        ASSERT_EQ(L.cols, 4);
        // Eq. 1.6 by a general solver (in coordinates reduced to the first vertex).
        cv::Matx44d M;
        for (int j = 0; j < 4; ++j)
        {
            const cv::Point3d d = tet[j] - tet[0];
            M(0, j) = d.x, M(1, j) = d.y, M(2, j) = d.z, M(3, j) = 1.0;
        }
        for (int i = 0; i < L.rows; ++i)
        {
            double sum = 0.0;
            cv::Point3d X(0, 0, 0);
            for (int j = 0; j < 4; ++j)
            {
                sum += L.at<double>(i, j);
                X += L.at<double>(i, j) * (tet[j] - tet[0]);
            }
            worstSum = std::max(worstSum, std::abs(sum - 1.0));
            worstX = std::max(worstX, cv::norm(X - (pts[i] - tet[0])) / 400.0);
            const cv::Point3d d = pts[i] - tet[0];
            const cv::Vec4d ref = M.solve(cv::Vec4d(d.x, d.y, d.z, 1.0), cv::DECOMP_LU);
            for (int j = 0; j < 4; ++j)
                worstSolve = std::max(
                    worstSolve, std::abs(L.at<double>(i, j) - ref[j]) / (1.0 + std::abs(ref[j])));
            if (i < 4)
            {
                for (int j = 0; j < 4; ++j)
                    EXPECT_NEAR(L.at<double>(i, j), i == j ? 1.0 : 0.0, 1e-10);
            }
        }
    }
    stats("barycentricCoordinates: worst |sum - 1| " + fmt(worstSum) +
          ", worst relative |sum Lambda X - X| " + fmt(worstX) +
          ", worst difference to a 4x4 LU solve of eq. 1.6 " + fmt(worstSolve));
    EXPECT_LT(worstSum, 1e-12);
    EXPECT_LT(worstX, 1e-12);
    EXPECT_LT(worstSolve, 1e-9);
}

TEST(BarycentricCoordinates, BadInput)
{
    const std::vector<cv::Point3d> flat = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    const std::vector<cv::Point3d> tet = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const std::vector<cv::Point3d> p = {{0.2, 0.2, 0.2}};
    cv::Mat L;
    expectThrows([&] { cv::resection::barycentricCoordinates(p, flat, L); }, cv::Error::StsBadArg,
                 "flat", "flat");
    expectThrows(
        [&] {
            cv::resection::barycentricCoordinates(
                p, std::vector<cv::Point3d>(tet.begin(), tet.begin() + 3), L);
        },
        cv::Error::StsBadSize, "4 vertices", "three vertices");
    const std::vector<cv::Point3d> bad = {{0.2, std::nan(""), 0.2}};
    expectThrows([&] { cv::resection::barycentricCoordinates(bad, tet, L); }, cv::Error::StsBadArg,
                 "NaN", "NaN point");
    cv::resection::barycentricCoordinates(p, tet, L);
    EXPECT_NEAR(L.at<double>(0, 0), 0.4, 1e-15);
    EXPECT_NEAR(L.at<double>(0, 3), 0.2, 1e-15);
    cv::resection::barycentricCoordinates(cv::noArray(), tet, L);
    EXPECT_EQ(L.rows, 0);
}

}  // namespace
