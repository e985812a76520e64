// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The Grafarend-Shan twin P4P (opencv2/resection/twin_p4p.hpp): the corrected Box 2.3-2.5
// against the definitions and an independent literal implementation, and the golden cases of
// test/data/examples_ro_p4p.json. In test_twin_p4p_accuracy.cpp: noise-free random scenes of
// test/common/twin_p4p_scenes.hpp (close range, aerial, flattened and coplanar tetrahedra,
// theodolite stations above, below and across the horizon), accuracy at 0.5 px against
// cv::triangulatePoints with the true poses and with poses from cv::resection::solveP3P, and the
// synthetic analogue of the paper's Table 2; in test_twin_p4p_input.cpp: input layouts and types,
// distortion, bad input, and cv::resection::barycentricCoordinates. Shared helpers:
// test/common/twin_p4p_checks.hpp.
//
// Error measures: the distance between a returned point and the truth, in object units; "relative"
// divides by the scene size (TwinScene::scale, the largest extent of all points). Every figure the
// tests measure is printed on a "[ stats    ]" line.
#include <gtest/gtest.h>

#include <opencv2/resection/twin_p4p.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "json_data.hpp"
#include "twin_p4p_checks.hpp"
#include "twin_p4p_core.hpp"
#include "twin_p4p_scenes.hpp"

namespace {

using namespace resection_test;
using namespace twintest;
namespace core = cv::resection::core;

// ---- an independent, literal implementation of the corrected Box 2.4 and eqs. 2.24-2.27 ---------
// In photogrammetric image coordinates (x, y) with the principal distances f_l, f_r and the
// distances D_j; area elements a{ijk} = 1/2 det[[xi xj xk], [yi yj yk], [1 1 1]] (Box 3.1).

struct ImagePt
{
    double x, y;
};

double area(const ImagePt& i, const ImagePt& j, const ImagePt& k)
{
    return 0.5 * ((j.x - i.x) * (k.y - i.y) - (k.x - i.x) * (j.y - i.y));
}

Eigen::Vector3d literalPaper(const Eigen::Matrix<double, 3, 4>& Xk, const ImagePt kl[4],
                             const ImagePt kr[4], double fl, double fr, const double Dl[4],
                             const double Dr[4], const ImagePt& pl, const ImagePt& pr,
                             bool withFocalLengths)
{
    double s[4], t[4];
    for (int j = 0; j < 4; ++j)
    {
        s[j] = Dl[j] / std::sqrt(kl[j].x * kl[j].x + kl[j].y * kl[j].y + fl * fl);  // eq. 2.8
        t[j] = Dr[j] / std::sqrt(kr[j].x * kr[j].x + kr[j].y * kr[j].y + fr * fr);
    }
    const double FL = withFocalLengths ? fl : 1.0, FR = withFocalLengths ? fr : 1.0;
    // Box 2.4 (eqs. 2.16-2.23) with f_l, f_r restored and the index errors of 2.22-2.23 fixed.
    const double a11 =
        FL * (s[2] * s[3] * area(pl, kl[2], kl[3]) - s[1] * s[3] * area(pl, kl[1], kl[3]) +
              s[1] * s[2] * area(pl, kl[1], kl[2]));
    const double a12 =
        -FR * (t[2] * t[3] * area(pr, kr[2], kr[3]) - t[1] * t[3] * area(pr, kr[1], kr[3]) +
               t[1] * t[2] * area(pr, kr[1], kr[2]));
    const double y1 = FL * s[1] * s[2] * s[3] * area(kl[1], kl[2], kl[3]) -
                      FR * t[1] * t[2] * t[3] * area(kr[1], kr[2], kr[3]);
    const double a21 =
        FL * (s[2] * s[3] * area(pl, kl[2], kl[3]) + s[0] * s[3] * area(kl[0], pl, kl[3]) -
              s[0] * s[2] * area(kl[0], pl, kl[2]));
    const double a22 =
        -FR * (t[2] * t[3] * area(pr, kr[2], kr[3]) + t[0] * t[3] * area(kr[0], pr, kr[3]) -
               t[0] * t[2] * area(kr[0], pr, kr[2]));
    const double y2 = FL * s[0] * s[2] * s[3] * area(kl[0], kl[2], kl[3]) -
                      FR * t[0] * t[2] * t[3] * area(kr[0], kr[2], kr[3]);
    const double det = a11 * a22 - a12 * a21;
    const double sl = (y1 * a22 - a12 * y2) / det;
    // Eqs. 2.24-2.27 in the left image: Lambda_i = (s / s_i) det D_i / det D, D = [x; y; -f; 1/s].
    Eigen::Matrix4d D;
    for (int j = 0; j < 4; ++j)
        D.col(j) << kl[j].x, kl[j].y, -fl, 1.0 / s[j];
    const double detD = D.determinant();
    Eigen::Vector3d X = Eigen::Vector3d::Zero();
    for (int i = 0; i < 4; ++i)
    {
        Eigen::Matrix4d Di = D;
        Di.col(i) << pl.x, pl.y, -fl, 1.0 / sl;
        X += (sl / s[i]) * Di.determinant() / detD * Xk.col(i);  // eq. 1.5
    }
    return X;
}

ImagePt imagePoint(const TwinScene& s, int c, const Eigen::Vector2d& uv)
{
    return {uv.x() - s.K[c](0, 2), -(uv.y() - s.K[c](1, 2))};
}

// ================================================================================================
// The derivation
// ================================================================================================

// Delta_i from its definition (the 4x4 determinant with P in column i, eqs. 1.8-1.11, in object
// space) equals the corrected Box 2.3 expansion in image area elements:
// Delta_i = (prod s) 2f sum_k (-1)^(k+1) a{columns without k} / s_k.
TEST(TwinP4PDerivation, VolumeCoordinatesFromImageAreaElements)
{
    double worst = 0.0;
    for (int k = 0; k < trials(100); ++k)
    {
        TwinSceneOptions o;
        o.unknowns = 5;
        const TwinScene s = makeTwinScene(TwinGeometry::CloseRange, kSeed, k, o);
        for (int c = 0; c < 2; ++c)
        {
            const double f = s.K[c](0, 0);
            for (int p = 0; p < s.unknown.cols(); ++p)
            {
                ImagePt pts[5];
                double sr[5];
                for (int j = 0; j < 4; ++j)
                {
                    pts[j] = imagePoint(s, c, s.obsKnownTrue[c].col(j));
                    sr[j] = s.distance(c, j) /
                            std::sqrt(pts[j].x * pts[j].x + pts[j].y * pts[j].y + f * f);
                }
                pts[4] = imagePoint(s, c, s.obsUnknownTrue[c].col(p));
                sr[4] = (s.unknown.col(p) - s.C[c]).norm() /
                        std::sqrt(pts[4].x * pts[4].x + pts[4].y * pts[4].y + f * f);
                for (int i = 0; i < 4; ++i)
                {
                    Eigen::Matrix4d M;
                    int cols[4];
                    for (int j = 0; j < 4; ++j)
                    {
                        cols[j] = j == i ? 4 : j;
                        const Eigen::Vector3d Xj = j == i ? Eigen::Vector3d(s.unknown.col(p))
                                                          : Eigen::Vector3d(s.known.col(j));
                        M.col(j) << Xj, 1.0;
                    }
                    const double definition = M.determinant();
                    double prod = 1.0, sum = 0.0;
                    for (int j = 0; j < 4; ++j)
                        prod *= sr[cols[j]];
                    for (int q = 0; q < 4; ++q)
                    {
                        int rest[3], n = 0;
                        for (int j = 0; j < 4; ++j)
                            if (j != q)
                                rest[n++] = cols[j];
                        sum += (q % 2 == 0 ? 1.0 : -1.0) *
                               area(pts[rest[0]], pts[rest[1]], pts[rest[2]]) / sr[cols[q]];
                    }
                    const double expansion = prod * 2.0 * f * sum;
                    const double volumeScale = std::pow(s.scale, 3);
                    worst = std::max(worst, std::abs(definition - expansion) / volumeScale);
                }
            }
        }
    }
    stats("Delta_i: definition vs Box 2.3 expansion, worst relative difference " + fmt(worst));
    EXPECT_LT(worst, 1e-12);
}

// The kernel's TWIN_P4P_PAPER equals an independent literal implementation of the corrected Box 2.4
// and eqs. 2.24-2.27 (same distances, noisy image coordinates: the same equations, so the same
// answer up to rounding), and the printed Box 2.4 without f_l, f_r is wrong whenever f_l != f_r.
TEST(TwinP4PDerivation, CorrectedBox24MatchesLiteralAndPrintedOneNeedsEqualFocalLengths)
{
    double worstKernel = 0.0;
    std::vector<double> printedErr, printedAbs, correctedErr, printedEqualF;
    for (int k = 0; k < trials(100); ++k)
    {
        TwinSceneOptions o;
        o.unknowns = 10;
        o.noise = k % 2 ? 0.5 : 0.0;
        const TwinScene s = makeTwinScene(TwinGeometry::CloseRange, kSeed + 1, k, o);
        ImagePt kl[4], kr[4];
        double Dl[4], Dr[4];
        std::vector<cv::Point2d> knownL, knownR, unknownL, unknownR;
        for (int j = 0; j < 4; ++j)
        {
            kl[j] = imagePoint(s, 0, s.obsKnown[0].col(j));
            kr[j] = imagePoint(s, 1, s.obsKnown[1].col(j));
            knownL.emplace_back(kl[j].x, kl[j].y);
            knownR.emplace_back(kr[j].x, kr[j].y);
            Dl[j] = s.distance(0, j);
            Dr[j] = s.distance(1, j);
        }
        for (int p = 0; p < s.unknown.cols(); ++p)
        {
            const ImagePt pl = imagePoint(s, 0, s.obsUnknown[0].col(p)),
                          pr = imagePoint(s, 1, s.obsUnknown[1].col(p));
            unknownL.emplace_back(pl.x, pl.y);
            unknownR.emplace_back(pr.x, pr.y);
        }
        cv::Mat P;
        cv::resection::intersectBarycentric(
            knownPointsCv(s), knownL, knownR, unknownL, unknownR, s.K[0](0, 0), s.K[1](0, 0), P,
            cv::resection::TWIN_P4P_PAPER, cv::noArray(), cv::noArray(),
            cv::Vec4d(Dl[0], Dl[1], Dl[2], Dl[3]), cv::Vec4d(Dr[0], Dr[1], Dr[2], Dr[3]));
        const Eigen::Matrix3Xd X = pointsFromMat(P);
        for (int p = 0; p < s.unknown.cols(); ++p)
        {
            const ImagePt pl = {unknownL[p].x, unknownL[p].y}, pr = {unknownR[p].x, unknownR[p].y};
            const Eigen::Vector3d lit =
                literalPaper(s.known, kl, kr, s.K[0](0, 0), s.K[1](0, 0), Dl, Dr, pl, pr, true);
            // Relative to the size of the point's error (noisy) or of the scene (noise-free).
            const double ref = std::max(s.scale, (lit - s.unknown.col(p)).norm());
            worstKernel = std::max(worstKernel, (X.col(p) - lit).norm() / ref);
            if (o.noise == 0.0)
            {
                correctedErr.push_back((lit - s.unknown.col(p)).norm() / s.scale);
                const Eigen::Vector3d printed = literalPaper(s.known, kl, kr, s.K[0](0, 0),
                                                             s.K[1](0, 0), Dl, Dr, pl, pr, false);
                printedErr.push_back((printed - s.unknown.col(p)).norm() / s.scale);
                printedAbs.push_back((printed - s.unknown.col(p)).norm());
                // The same right image with its coordinates rescaled to f_r = f_l (the same rays):
                // the common factor f cancels from Box 2.4 and the printed form is right.
                const double k = s.K[0](0, 0) / s.K[1](0, 0);
                ImagePt krs[4];
                for (int j = 0; j < 4; ++j)
                    krs[j] = {k * kr[j].x, k * kr[j].y};
                const Eigen::Vector3d same =
                    literalPaper(s.known, kl, krs, s.K[0](0, 0), s.K[0](0, 0), Dl, Dr, pl,
                                 {k * pr.x, k * pr.y}, false);
                printedEqualF.push_back((same - s.unknown.col(p)).norm() / s.scale);
            }
        }
    }
    stats("kernel TWIN_P4P_PAPER vs literal corrected Box 2.4: worst relative difference " +
          fmt(worstKernel));
    stats("noise-free, f_l != f_r: corrected Box 2.4 median relative error " +
          fmt(median(correctedErr)) + ", max " + fmt(maxOf(correctedErr)) +
          "; printed Box 2.4 (no f) median " + fmt(median(printedErr)) + " (" +
          fmt(median(printedAbs), 2) + " m in a 4 m cube); printed with f_l = f_r: max " +
          fmt(maxOf(printedEqualF)));
    EXPECT_LT(worstKernel, 1e-9);
    EXPECT_LT(maxOf(correctedErr), 1e-9);
    EXPECT_GT(median(printedErr), 1e-2);  // the misprint is real, not a rounding matter
    EXPECT_LT(maxOf(printedEqualF), 1e-9);
}

// ================================================================================================
// Golden cases: test/data/examples_ro_p4p.json (p4p_cases; conventions in its "conventions")
// ================================================================================================

struct GoldenCase
{
    std::string id;
    std::vector<cv::Point3d> X;
    std::vector<cv::Point2d> kl, kr, ul, ur;  // image coordinates, principal-point origin, y up
    double fl = 0, fr = 0;
    std::vector<double> truth, trueDl, trueDr, refDl, refDr, refTrueD, refP4pD, refFix;
    double scale = 0;
};

std::vector<cv::Point2d> points2(const std::vector<double>& v)
{
    std::vector<cv::Point2d> p;
    for (size_t i = 0; i + 1 < v.size(); i += 2)
        p.emplace_back(v[i], v[i + 1]);
    return p;
}

GoldenCase readCase(const cv::FileNode& c)
{
    GoldenCase g;
    g.id = static_cast<std::string>(c["id"]);
    const std::vector<double> X = readNumbers(c["X_known"]);
    for (size_t i = 0; i + 2 < X.size(); i += 3)
        g.X.emplace_back(X[i], X[i + 1], X[i + 2]);
    g.kl = points2(readNumbers(c["xl_known"]));
    g.kr = points2(readNumbers(c["xr_known"]));
    g.ul = points2(readNumbers(c["xl_unknown"]));
    g.ur = points2(readNumbers(c["xr_unknown"]));
    g.fl = static_cast<double>(c["f_l"]);
    g.fr = static_cast<double>(c["f_r"]);
    g.truth = readNumbers(c["truth"]["X_unknown"]);
    g.trueDl = readNumbers(c["truth"]["D_l_known"]);
    g.trueDr = readNumbers(c["truth"]["D_r_known"]);
    g.refDl = readNumbers(c["reference"]["D_l_p4p"]);
    g.refDr = readNumbers(c["reference"]["D_r_p4p"]);
    g.refTrueD = readNumbers(c["reference"]["X_trueD"]);
    g.refP4pD = readNumbers(c["reference"]["X_p4pD"]);
    g.refFix = readNumbers(c["reference"]["X_fix_p4pD"]);
    std::vector<cv::Point3d> all = g.X;
    for (size_t i = 0; i + 2 < g.truth.size(); i += 3)
        all.emplace_back(g.truth[i], g.truth[i + 1], g.truth[i + 2]);
    cv::Point3d lo = all[0], hi = all[0];
    for (const cv::Point3d& p : all)
    {
        lo = cv::Point3d(std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z));
        hi = cv::Point3d(std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z));
    }
    g.scale = cv::norm(hi - lo);
    return g;
}

struct GoldenData
{
    std::vector<GoldenCase> cases;
    GoldenData()
    {
        cv::FileStorage fs(dataPath("examples_ro_p4p.json"), cv::FileStorage::READ);
        if (!fs.isOpened())
            return;
        for (const cv::FileNode& c : fs["p4p_cases"])
            cases.push_back(readCase(c));
    }
    const GoldenCase* find(const std::string& id) const
    {
        for (const GoldenCase& c : cases)
            if (c.id == id)
                return &c;
        return nullptr;
    }
};

double maxDifference(const cv::Mat& P, const std::vector<double>& ref)
{
    cv::Mat d;
    P.convertTo(d, CV_64F);
    d = d.reshape(1, static_cast<int>(ref.size() / 3));
    double m = 0.0;
    for (int i = 0; i < d.rows; ++i)
        for (int k = 0; k < 3; ++k)
            m = std::max(m, std::abs(d.at<double>(i, k) - ref[3 * i + k]));
    return m;
}

cv::Vec4d vec4(const std::vector<double>& v)
{
    return cv::Vec4d(v.at(0), v.at(1), v.at(2), v.at(3));
}

cv::Mat golden(const GoldenCase& g, int method, bool refine = true, bool trueDistances = false)
{
    cv::Mat P;
    if (trueDistances)
        cv::resection::intersectBarycentric(g.X, g.kl, g.kr, g.ul, g.ur, g.fl, g.fr, P, method,
                                            cv::noArray(), cv::noArray(), vec4(g.trueDl),
                                            vec4(g.trueDr));
    else
        cv::resection::intersectBarycentric(g.X, g.kl, g.kr, g.ul, g.ur, g.fl, g.fr, P, method,
                                            cv::noArray(), cv::noArray(), cv::noArray(),
                                            cv::noArray(), refine);
    return P;
}

// OpenCV pixels of the data's image coordinates: (x, -y) with K = diag(f, f, 1).
std::vector<cv::Point2d> toPixels(const std::vector<cv::Point2d>& xy)
{
    std::vector<cv::Point2d> p;
    for (const cv::Point2d& q : xy)
        p.emplace_back(q.x, -q.y);
    return p;
}

TEST(TwinP4PGolden, CloseRangeNoiseFree)
{
    const GoldenData data;
    const GoldenCase* g = data.find("p4p_00");
    ASSERT_NE(g, nullptr) << "test/data/examples_ro_p4p.json: p4p_00 missing";
    for (const int m : kMethods)
        for (const bool refine : {true, false})
        {
            const double e = maxDifference(golden(*g, m, refine), g->truth);
            EXPECT_LT(e, 1e-9 * g->scale) << methodName(m) << " refine " << refine;
        }
    // With the true distances the paper's form reproduces the reference (corrected Box 2.4, left Lambda).
    EXPECT_LT(maxDifference(golden(*g, cv::resection::TWIN_P4P_PAPER, true, true), g->refTrueD),
              1e-9 * g->scale);
    // The pixel entry on the same data: OpenCV pixels (x, -y), K = diag(f, f, 1).
    const cv::Matx33d Kl(g->fl, 0, 0, 0, g->fl, 0, 0, 0, 1), Kr(g->fr, 0, 0, 0, g->fr, 0, 0, 0, 1);
    for (const int m : kMethods)
    {
        cv::Mat P;
        cv::resection::intersectTwinP4P(g->X, toPixels(g->kl), toPixels(g->kr), toPixels(g->ul),
                                        toPixels(g->ur), Kl, cv::noArray(), Kr, cv::noArray(), P,
                                        m);
        EXPECT_LT(maxDifference(P, g->truth), 1e-9 * g->scale) << methodName(m);
    }
    // Step one: the distances (literal and refined) against the truth and the reference's step one.
    const cv::Vec4d Dl =
        cv::resection::knownPointDistances(g->X, toPixels(g->kl), Kl, cv::noArray(), false);
    const cv::Vec4d Dr =
        cv::resection::knownPointDistances(g->X, toPixels(g->kr), Kr, cv::noArray(), true);
    for (int k = 0; k < 4; ++k)
    {
        EXPECT_NEAR(Dl[k], g->trueDl[k], 1e-11 * g->scale);
        EXPECT_NEAR(Dr[k], g->trueDr[k], 1e-11 * g->scale);
        EXPECT_NEAR(Dl[k], g->refDl[k], 1e-9 * g->scale);  // the reference's own error is ~5e-10 m
    }
}

TEST(TwinP4PGolden, AerialHalfPixelReproducesReferenceAndImprovesOnIt)
{
    const GoldenData data;
    const GoldenCase* g = data.find("p4p_01");
    ASSERT_NE(g, nullptr);
    // The paper's method with the literal step one (Box 3.1) reproduces the reference X_p4pD, and
    // with the true distances X_trueD: these are the same algorithm on the same numbers.
    const cv::Mat paperLiteral = golden(*g, cv::resection::TWIN_P4P_PAPER, false);
    EXPECT_LT(maxDifference(paperLiteral, g->refP4pD), 1e-9 * g->scale);
    EXPECT_LT(maxDifference(golden(*g, cv::resection::TWIN_P4P_PAPER, true, true), g->refTrueD),
              1e-9 * g->scale);
    // The reference's coplanar-safe variant is the virtual basis with the unweighted Delta
    // equations (core::TwinWeighting::Delta) on the literal distances.
    Eigen::Matrix<double, 3, 4> X, rl, rr;
    for (int k = 0; k < 4; ++k)
    {
        X.col(k) << g->X[k].x, g->X[k].y, g->X[k].z;
        rl.col(k) << g->kl[k].x, g->kl[k].y, -g->fl;
        rr.col(k) << g->kr[k].x, g->kr[k].y, -g->fr;
    }
    Eigen::Vector4d Dl, Dr;
    ASSERT_TRUE(core::knownPointDistances(X, rl, false, Dl));
    ASSERT_TRUE(core::knownPointDistances(X, rr, false, Dr));
    for (int k = 0; k < 4; ++k)
    {
        EXPECT_NEAR(Dl[k], g->refDl[k], 1e-9 * g->scale);
        EXPECT_NEAR(Dr[k], g->refDr[k], 1e-9 * g->scale);
    }
    core::TwinIntersector twin;
    ASSERT_EQ(
        twin.init(X, rl, Dl, rr, Dr, core::TwinMethod::VirtualBasis, core::TwinWeighting::Delta),
        core::TwinStatus::Ok);
    double fixDiff = 0.0;
    for (size_t i = 0; i < g->ul.size(); ++i)
    {
        Eigen::Vector3d P;
        double q = 0, gap = 0;
        twin.intersect(Eigen::Vector3d(g->ul[i].x, g->ul[i].y, -g->fl),
                       Eigen::Vector3d(g->ur[i].x, g->ur[i].y, -g->fr), P, q, gap);
        for (int k = 0; k < 3; ++k)
            fixDiff = std::max(fixDiff, std::abs(P[k] - g->refFix[3 * i + k]));
    }
    EXPECT_LT(fixDiff, 1e-9 * g->scale);

    // Errors against the truth (0.5 px noise on every image point).
    std::ostringstream os;
    os << "p4p_01 (aerial, 0.5 px) max error vs truth [m]: reference paper "
       << fmt(maxDifference(cv::Mat(g->refP4pD).reshape(1, 5), g->truth)) << ", reference fix "
       << fmt(maxDifference(cv::Mat(g->refFix).reshape(1, 5), g->truth));
    double vb = 0.0;
    for (const int m : kMethods)
    {
        const double e = maxDifference(golden(*g, m), g->truth);
        if (m == cv::resection::TWIN_P4P_VIRTUAL_BASIS)
            vb = e;
        os << ", " << methodName(m) << " " << fmt(e);
    }
    stats(os.str());
    // The default (virtual basis, Euclidean weighting, refined distances) is no worse than the
    // reference's fix on this case (measured 0.39 m vs 0.53 m) and far better than the paper's form.
    EXPECT_LT(vb, maxDifference(cv::Mat(g->refFix).reshape(1, 5), g->truth));
    EXPECT_LT(vb, 0.2 * maxDifference(paperLiteral, g->truth));
}

TEST(TwinP4PGolden, CoplanarKnownPoints)
{
    const GoldenData data;
    const GoldenCase* g = data.find("p4p_02");
    ASSERT_NE(g, nullptr);
    for (const bool refine : {true, false})
        EXPECT_LT(
            maxDifference(golden(*g, cv::resection::TWIN_P4P_VIRTUAL_BASIS, refine), g->truth),
            1e-9 * g->scale);
    EXPECT_LT(maxDifference(golden(*g, cv::resection::TWIN_P4P_VIRTUAL_BASIS, false), g->refFix),
              1e-9 * g->scale);
    // The paper's Delta vanishes: both tetrahedron methods refuse, with a message that says why.
    for (const int m : {cv::resection::TWIN_P4P_PAPER, cv::resection::TWIN_P4P_LEAST_SQUARES})
    {
        try
        {
            golden(*g, m);
            ADD_FAILURE() << methodName(m) << " accepted coplanar known points";
        }
        catch (const cv::Exception& e)
        {
            EXPECT_EQ(e.code, cv::Error::StsBadArg);
            EXPECT_NE(e.err.find("coplanar"), std::string::npos) << e.err;
        }
    }
}

}  // namespace
