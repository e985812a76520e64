// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The Grafarend-Shan twin P4P (opencv2/resection/twin_p4p.hpp): the corrected Box 2.3-2.5
// against the definitions and an independent literal implementation, the golden cases of
// test/data/examples_ro_p4p.json, noise-free random scenes of test/common/twin_p4p_scenes.hpp
// (close range, aerial, flattened and coplanar tetrahedra, theodolite stations above, below and
// across the horizon), accuracy at 0.5 px against cv::triangulatePoints with the true poses and with
// poses from cv::resection::solveP3P, the synthetic analogue of the paper's Table 2, bad input, and
// cv::resection::barycentricCoordinates.
//
// Error measures: the distance between a returned point and the truth, in object units; "relative"
// divides by the scene size (TwinScene::scale, the largest extent of all points). Every figure the
// tests measure is printed on a "[ stats    ]" line.
#include <gtest/gtest.h>

#include "expect_throws.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/resection.hpp>
#include <opencv2/resection/twin_p4p.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "json_data.hpp"
#include "twin_p4p_core.hpp"
#include "twin_p4p_scenes.hpp"

namespace {

using namespace resection_test;
namespace core = cv::resection::core;

constexpr std::uint64_t kSeed = 19970301u;

#if defined(__SANITIZE_ADDRESS__)
constexpr int kTrialDivisor = 5;  // AddressSanitizer: a fifth of the random scenes
const char* const kTrialNote = " (AddressSanitizer build: 1/5 of the trials)";
#else
constexpr int kTrialDivisor = 1;
const char* const kTrialNote = "";
#endif

// Pass/fail loops (every scene is checked on its own) run fewer scenes under AddressSanitizer; the
// statistical comparisons (medians, RMS) keep their full sample, which is what their bounds were
// measured on (they take a second or two even there).
int trials(int n) { return std::max(4, n / kTrialDivisor); }

const int kMethods[3] = {cv::resection::TWIN_P4P_VIRTUAL_BASIS,
                         cv::resection::TWIN_P4P_LEAST_SQUARES, cv::resection::TWIN_P4P_PAPER};
// Positions in kMethods, for the tables of figures indexed like it.
enum MethodIndex
{
    kVirtualBasis = 0,
    kLeastSquares = 1,
    kPaper = 2
};
const char* methodName(int m)
{
    switch (m)
    {
    case cv::resection::TWIN_P4P_VIRTUAL_BASIS: return "virtual-basis";
    case cv::resection::TWIN_P4P_LEAST_SQUARES: return "least-squares";
    case cv::resection::TWIN_P4P_PAPER: return "paper";
    }
    return "?";
}

// ---- small statistics --------------------------------------------------------------------------

double quantile(std::vector<double> v, double q)
{
    if (v.empty())
        return std::nan("");
    std::sort(v.begin(), v.end());
    const size_t i =
        std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
    return v[i];
}
double median(const std::vector<double>& v) { return quantile(v, 0.5); }
double maxOf(const std::vector<double>& v)
{
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

void stats(const std::string& line) { std::cout << "[ stats    ] " << line << std::endl; }

std::string fmt(double v, int precision = 3)
{
    std::ostringstream os;
    os << std::setprecision(precision) << v;
    return os.str();
}

// ---- running the module on a scene -------------------------------------------------------------

struct TwinRun
{
    Eigen::Matrix3Xd X;
    std::vector<double> quality, residual;
};

Eigen::Matrix3Xd pointsFromMat(const cv::Mat& m)
{
    cv::Mat d;
    m.convertTo(d, CV_64F);
    d = d.reshape(1, static_cast<int>(d.total() * d.channels() / 3));
    Eigen::Matrix3Xd X(3, d.rows);
    for (int i = 0; i < d.rows; ++i)
        X.col(i) = Eigen::Vector3d(d.at<double>(i, 0), d.at<double>(i, 1), d.at<double>(i, 2));
    return X;
}

std::vector<double> column(const cv::Mat& m)
{
    std::vector<double> v;
    for (int i = 0; i < m.rows; ++i)
        v.push_back(m.at<double>(i, 0));
    return v;
}

// cv::resection::intersectTwinP4P on the pixels of a camera scene (no distortion).
TwinRun runPixels(const TwinScene& s, int method, bool noisy = true, bool refine = true)
{
    cv::Mat P, Q, G;
    cv::resection::intersectTwinP4P(
        knownPointsCv(s), observationsCv(s, 0, true, noisy), observationsCv(s, 1, true, noisy),
        observationsCv(s, 0, false, noisy), observationsCv(s, 1, false, noisy),
        cameraMatrixCv(s, 0), cv::noArray(), cameraMatrixCv(s, 1), cv::noArray(), P, method, Q, G,
        refine);
    return {pointsFromMat(P), column(Q), column(G)};
}

// cv::resection::intersectTwinP4PTheodolite on the directions of a theodolite scene.
TwinRun runTheodolite(const TwinScene& s, int method, bool noisy = true)
{
    cv::Mat P, Q, G;
    cv::resection::intersectTwinP4PTheodolite(
        knownPointsCv(s), observationsCv(s, 0, true, noisy), observationsCv(s, 1, true, noisy),
        observationsCv(s, 0, false, noisy), observationsCv(s, 1, false, noisy), P, method, Q, G);
    return {pointsFromMat(P), column(Q), column(G)};
}

std::vector<double> errors(const Eigen::Matrix3Xd& X, const TwinScene& s)
{
    std::vector<double> e;
    for (int i = 0; i < s.unknown.cols(); ++i)
        e.push_back((X.col(i) - s.unknown.col(i)).norm());
    return e;
}

struct Pose
{
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
};

// cv::triangulatePoints with the projection matrices K [R | t] of two poses, on the noisy pixels.
Eigen::Matrix3Xd triangulate(const TwinScene& s, const Pose pose[2])
{
    const cv::Matx34d P0 = projectionMatrixCv(s.K[0], pose[0].R, pose[0].t);
    const cv::Matx34d P1 = projectionMatrixCv(s.K[1], pose[1].R, pose[1].t);
    cv::Mat X4;
    cv::triangulatePoints(P0, P1, observationsCv(s, 0, false), observationsCv(s, 1, false), X4);
    X4.convertTo(X4, CV_64F);
    Eigen::Matrix3Xd X(3, X4.cols);
    for (int i = 0; i < X4.cols; ++i)
        X.col(i) = Eigen::Vector3d(X4.at<double>(0, i), X4.at<double>(1, i), X4.at<double>(2, i)) /
                   X4.at<double>(3, i);
    return X;
}

bool truePoses(const TwinScene& s, Pose pose[2])
{
    for (int c = 0; c < 2; ++c)
        pose[c] = {s.R[c], s.t(c)};
    return true;
}

// Poses from this module's P3P on the four known points (the fourth point ranks the solutions);
// with `refine`, polished by cv::solvePnP (SOLVEPNP_ITERATIVE, Levenberg-Marquardt on the four
// collinearity equations): the "collinear algorithm" of the paper's Table 2.
bool resectedPoses(const TwinScene& s, Pose pose[2], bool refine = false)
{
    for (int c = 0; c < 2; ++c)
    {
        std::vector<cv::Mat> rvecs, tvecs;
        const int n = cv::resection::solveP3P(knownPointsCv(s), observationsCv(s, c, true),
                                              cameraMatrixCv(s, c), cv::noArray(), rvecs, tvecs);
        if (n == 0)
            return false;
        cv::Mat rvec = rvecs[0].clone(), tvec = tvecs[0].clone();
        if (refine)
            cv::solvePnP(knownPointsCv(s), observationsCv(s, c, true), cameraMatrixCv(s, c),
                         cv::noArray(), rvec, tvec, true, cv::SOLVEPNP_ITERATIVE);
        cv::Mat R;
        cv::Rodrigues(rvec, R);
        for (int r = 0; r < 3; ++r)
        {
            for (int q = 0; q < 3; ++q)
                pose[c].R(r, q) = R.at<double>(r, q);
            pose[c].t[r] = tvec.at<double>(r);
        }
    }
    return true;
}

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

// ================================================================================================
// Noise-free random scenes: every unknown point to 1e-9 of the scene size
// ================================================================================================

struct ExactCase
{
    const char* name;
    TwinGeometry geometry;
    double thickness;
    int scenes;
    bool tetrahedronMethods;  // the known points are not coplanar: PAPER and LEAST_SQUARES apply
};

// The paper's two-equation form is singular in a whole family of configurations (P3 P4 in the
// point's epipolar plane): noise-free, its error there is rounding amplified by 1 / quality. It is
// held to 1e-9 wherever its quality is at least 1e-2 and to 1e-11 / quality elsewhere (measured
// error x quality <= 7e-13); the other two methods to 1e-9 for every point.
double exactBound(int method, double quality)
{
    if (method != cv::resection::TWIN_P4P_PAPER)
        return 1e-9;
    return std::max(1e-9, 1e-11 / std::max(quality, 1e-300));
}

TEST(TwinP4PRandom, NoiseFreeEveryPointTo1e9)
{
    const ExactCase cases[] = {
        {"close-range", TwinGeometry::CloseRange, std::nan(""), 300, true},
        {"close-range t=0.1", TwinGeometry::CloseRange, 0.1, 100, true},
        {"close-range t=0.01", TwinGeometry::CloseRange, 0.01, 100, true},
        {"close-range coplanar", TwinGeometry::CloseRange, 0.0, 100, false},
        {"aerial", TwinGeometry::Aerial, std::nan(""), 200, true},
        {"aerial coplanar", TwinGeometry::Aerial, 0.02, 100, false},
    };
    for (const ExactCase& c : cases)
    {
        std::ostringstream os;
        os << c.name << " (" << trials(c.scenes) << " scenes x 20 points" << kTrialNote
           << "): worst relative error";
        for (const int m : kMethods)
        {
            if (!c.tetrahedronMethods && m != cv::resection::TWIN_P4P_VIRTUAL_BASIS)
                continue;
            for (const bool refine : {true, false})
            {
                double worst = 0.0, worstGood = 0.0, worstProduct = 0.0;
                int weak = 0, total = 0;
                for (int k = 0; k < trials(c.scenes); ++k)
                {
                    TwinSceneOptions o;
                    o.thickness = c.thickness;
                    const TwinScene s = makeTwinScene(c.geometry, kSeed + 2, k, o);
                    const TwinRun r = runPixels(s, m, false, refine);
                    const std::vector<double> e = errors(r.X, s);
                    for (size_t i = 0; i < e.size(); ++i)
                    {
                        const double rel = e[i] / s.scale;
                        worst = std::max(worst, rel);
                        worstProduct = std::max(worstProduct, rel * r.quality[i]);
                        if (r.quality[i] >= 1e-2)
                            worstGood = std::max(worstGood, rel);
                        else
                            ++weak;
                        ++total;
                        EXPECT_LT(rel, exactBound(m, r.quality[i]))
                            << c.name << " " << methodName(m) << " refine " << refine << " scene "
                            << k << " point " << i << " quality " << r.quality[i];
                    }
                }
                os << "; " << methodName(m) << (refine ? "" : " (literal step one)") << " "
                   << fmt(worst);
                if (m == cv::resection::TWIN_P4P_PAPER)
                    os << " (quality >= 1e-2: " << fmt(worstGood) << "; " << weak << "/" << total
                       << " points below, worst error x quality " << fmt(worstProduct) << ")";
            }
        }
        stats(os.str());
    }
}

// UTM-sized object coordinates (offsets of 5e5 / 5.3e6 / 300 m): the same pixels, the same relative
// accuracy (everything is reduced to centroids).
TEST(TwinP4PRandom, LargeCoordinates)
{
    const Eigen::Vector3d offset(512345.678, 5312345.678, 321.0);
    double worst[3] = {0, 0, 0};
    for (int k = 0; k < trials(100); ++k)
    {
        TwinScene s = makeTwinScene(TwinGeometry::Aerial, kSeed + 13, k);
        s.known.colwise() += offset;
        s.unknown.colwise() += offset;
        for (int c = 0; c < 2; ++c)
            s.C[c] += offset;
        for (int m = 0; m < 3; ++m)
        {
            const TwinRun r = runPixels(s, kMethods[m], false);
            const std::vector<double> e = errors(r.X, s);
            for (size_t i = 0; i < e.size(); ++i)
            {
                worst[m] = std::max(worst[m], e[i] / s.scale);
                EXPECT_LT(e[i] / s.scale, exactBound(kMethods[m], r.quality[i]))
                    << methodName(kMethods[m]) << " scene " << k << " point " << i;
            }
        }
    }
    stats("aerial with UTM-sized coordinates (" + std::to_string(trials(100)) + " scenes" +
          kTrialNote + "): worst relative error, virtual-basis " + fmt(worst[0]) +
          ", least-squares " + fmt(worst[1]) + ", paper " + fmt(worst[2]));
}

// ================================================================================================
// Accuracy with 0.5 px noise against cv::triangulatePoints
// ================================================================================================

struct NoiseCase
{
    const char* name;
    TwinGeometry geometry;
    double thickness;
    double epipolarOffset;
    bool edgeAlongBase = false;
};

struct NoiseFigures
{
    double method[3] = {0, 0, 0};  // medians, by kMethods order (read through the names below)
    double triTrue = 0, triP3P = 0;

    double virtualBasis() const { return method[kVirtualBasis]; }
    double leastSquares() const { return method[kLeastSquares]; }
    double paper() const { return method[kPaper]; }
};

NoiseFigures measureNoise(const NoiseCase& c, int scenes, std::uint64_t seed)
{
    std::vector<double> e[3], t0, t1;
    for (int k = 0; k < scenes; ++k)
    {
        TwinSceneOptions o;
        o.noise = 0.5;
        o.thickness = c.thickness;
        o.epipolarOffset = c.epipolarOffset;
        o.edgeAlongBase = c.edgeAlongBase;
        const TwinScene s = makeTwinScene(c.geometry, seed, k, o);
        for (int m = 0; m < 3; ++m)
        {
            const bool coplanar = c.thickness == 0.0 ||
                                  (c.geometry == TwinGeometry::Aerial && !std::isnan(c.thickness));
            if (coplanar && kMethods[m] != cv::resection::TWIN_P4P_VIRTUAL_BASIS)
                continue;
            const std::vector<double> em = errors(runPixels(s, kMethods[m]).X, s);
            e[m].insert(e[m].end(), em.begin(), em.end());
        }
        Pose pose[2];
        truePoses(s, pose);
        const std::vector<double> et = errors(triangulate(s, pose), s);
        t0.insert(t0.end(), et.begin(), et.end());
        if (resectedPoses(s, pose))
        {
            const std::vector<double> ep = errors(triangulate(s, pose), s);
            t1.insert(t1.end(), ep.begin(), ep.end());
        }
    }
    NoiseFigures f;
    for (int m = 0; m < 3; ++m)
        f.method[m] = median(e[m]);
    f.triTrue = median(t0);
    f.triP3P = median(t1);
    return f;
}

TEST(TwinP4PNoise, HalfPixelAgainstTriangulatePointsPerGeometry)
{
    const double nan = std::nan("");
    const NoiseCase cases[] = {
        {"close-range", TwinGeometry::CloseRange, nan, nan},
        {"close-range t=0.3", TwinGeometry::CloseRange, 0.3, nan},
        {"close-range t=0.1", TwinGeometry::CloseRange, 0.1, nan},
        {"close-range t=0.03", TwinGeometry::CloseRange, 0.03, nan},
        {"close-range t=0.01", TwinGeometry::CloseRange, 0.01, nan},
        {"close-range t=0.003", TwinGeometry::CloseRange, 0.003, nan},
        {"close-range coplanar", TwinGeometry::CloseRange, 0.0, nan},
        {"close-range, P3P4 near the epipolar plane (1e-3)", TwinGeometry::CloseRange, nan, 1e-3},
        {"aerial 60 %", TwinGeometry::Aerial, nan, nan},
        {"aerial coplanar", TwinGeometry::Aerial, 0.02, nan},
        {"aerial 60 %, P3P4 along the base", TwinGeometry::Aerial, nan, nan, true},
    };
    const int scenes = 150;
    std::map<std::string, NoiseFigures> figs;  // by case name
    const auto fig = [&](const std::string& name) -> const NoiseFigures& { return figs.at(name); };
    stats(
        std::string("0.5 px noise, ") + std::to_string(scenes) +
        " scenes x 20 points per geometry" +
        "; median point error, ratio to cv::triangulatePoints with the true poses (/true) and with "
        "poses from cv::resection::solveP3P on the four known points (/p3p):");
    for (const NoiseCase& c : cases)
    {
        const NoiseFigures f = measureNoise(c, scenes, kSeed + 3);
        figs[c.name] = f;
        std::ostringstream os;
        os << std::left << std::setw(50) << c.name << std::right << " triangulate true "
           << fmt(f.triTrue) << ", p3p " << fmt(f.triP3P);
        for (int m = 0; m < 3; ++m)
            if (!std::isnan(f.method[m]))
                os << " | " << methodName(kMethods[m]) << " " << fmt(f.method[m]) << " (/true "
                   << fmt(f.method[m] / f.triTrue) << ", /p3p " << fmt(f.method[m] / f.triP3P)
                   << ")";
        stats(os.str());
        ::testing::Test::RecordProperty(std::string("vb_over_p3p_") + std::to_string(figs.size()),
                                        std::to_string(f.virtualBasis() / f.triP3P));
    }
    // The default stays at the accuracy of triangulation with resected poses in every geometry
    // (measured 0.72-0.88) and within 2.5x of triangulation with the true poses (1.4-2.3, the
    // poses from four noisy points are the difference); it does not care how flat the known
    // tetrahedron is (coplanar vs well-shaped: 1.27x).
    for (const NoiseCase& c : cases)
    {
        EXPECT_LT(fig(c.name).virtualBasis(), 1.15 * fig(c.name).triP3P) << c.name;
        if (std::isnan(c.epipolarOffset))  // not the special plane
        {
            EXPECT_LT(fig(c.name).virtualBasis(), 2.5 * fig(c.name).triTrue) << c.name;
        }
    }
    const NoiseFigures& closeRange = fig("close-range");
    EXPECT_LT(fig("close-range coplanar").virtualBasis(), 1.5 * closeRange.virtualBasis());
    // The paper's form loses accuracy as the tetrahedron flattens, about as 1 / thickness
    // (t = 0.1 -> 0.01: measured 8x), and is singular with P3 P4 in the epipolar plane (170x the
    // default there); the least-squares form on the real tetrahedron sits in between.
    EXPECT_GT(fig("close-range t=0.01").paper(), 4.0 * fig("close-range t=0.1").paper());
    const NoiseFigures& epipolar = fig("close-range, P3P4 near the epipolar plane (1e-3)");
    EXPECT_GT(epipolar.paper(), 50.0 * epipolar.virtualBasis());
    EXPECT_GT(closeRange.paper(), 1.2 * closeRange.virtualBasis());
    EXPECT_LT(closeRange.leastSquares(), closeRange.paper());
    // Aerial: with the known points labelled around the model so that P3 P4 runs along the base,
    // every epipolar plane is nearly parallel to P3 P4 and the paper's form fails for all points.
    EXPECT_GT(fig("aerial 60 %, P3P4 along the base").paper(), 10.0 * fig("aerial 60 %").paper());
}

// The per-point quality flags the weak points of the paper's form: near its singular configuration
// the lowest decile of quality holds the large errors.
TEST(TwinP4PNoise, QualityFlagsWeakPointsOfThePapersForm)
{
    std::vector<std::pair<double, double>> qe;  // (quality, error)
    for (int k = 0; k < 150; ++k)
    {
        TwinSceneOptions o;
        o.noise = 0.5;
        o.unknowns = 30;
        if (k % 3 == 0)
            o.epipolarOffset = 0.01 * (k % 7);
        const TwinScene s = makeTwinScene(TwinGeometry::CloseRange, kSeed + 4, k, o);
        const TwinRun r = runPixels(s, cv::resection::TWIN_P4P_PAPER);
        const std::vector<double> e = errors(r.X, s);
        for (size_t i = 0; i < e.size(); ++i)
        {
            ASSERT_GE(r.quality[i], 0.0);
            ASSERT_LE(r.quality[i], 1.0);
            qe.emplace_back(r.quality[i], e[i]);
        }
    }
    std::sort(qe.begin(), qe.end());
    const size_t n = qe.size();
    std::vector<double> lowDecile, topHalf;
    for (size_t i = 0; i < n; ++i)
    {
        if (i < n / 10)
            lowDecile.push_back(qe[i].second);
        if (i >= n / 2)
            topHalf.push_back(qe[i].second);
    }
    stats(
        "paper's form, 0.5 px, a third of the scenes near its singular plane: median error of the "
        "lowest "
        "quality decile (q <= " +
        fmt(qe[n / 10].first) + ") " + fmt(median(lowDecile)) + " m, of the top half " +
        fmt(median(topHalf)) + " m");
    EXPECT_GT(median(lowDecile), 10.0 * median(topHalf));
}

// ================================================================================================
// The synthetic analogue of the paper's Table 2
// ================================================================================================

TEST(TwinP4PNoise, SyntheticAerialTable2)
{
    // Vertical photography, 60 % overlap, f = 152 mm on a 230 mm format scanned at 15.3 um
    // (f = 10000 px), photo scale about 1:30 000 (flying height 4500 m), image noise 0.5 px
    // (7.6 um, an analytical plotter's pointing), four known points near the corners of the model.
    const int scenes = 40;
    double sum[3][3] = {}, sumColl[3] = {};
    long count = 0;
    for (int k = 0; k < scenes; ++k)
    {
        TwinSceneOptions o;
        o.noise = 0.5;
        o.unknowns = 200;
        o.flyingHeight = 4500.0;
        const TwinScene s = makeTwinScene(TwinGeometry::Aerial, kSeed + 5, k, o);
        TwinRun r[3];
        // The paper's form with the paper's own step one (resected centres, eq. 2.8).
        for (int m = 0; m < 3; ++m)
            r[m] = runPixels(s, kMethods[m], true, kMethods[m] != cv::resection::TWIN_P4P_PAPER);
        Pose pose[2];
        ASSERT_TRUE(resectedPoses(s, pose, true));
        const Eigen::Matrix3Xd Xc = triangulate(s, pose);
        for (int i = 0; i < s.unknown.cols(); ++i)
        {
            for (int m = 0; m < 3; ++m)
                for (int a = 0; a < 3; ++a)
                    sum[m][a] += std::pow(r[m].X(a, i) - s.unknown(a, i), 2);
            for (int a = 0; a < 3; ++a)
                sumColl[a] += std::pow(Xc(a, i) - s.unknown(a, i), 2);
            ++count;
        }
    }
    double rms[3][3], rmsColl[3];  // [method (kMethods order)][axis X, Y, Z]
    for (int a = 0; a < 3; ++a)
    {
        rmsColl[a] = std::sqrt(sumColl[a] / count);
        for (int m = 0; m < 3; ++m)
            rms[m][a] = std::sqrt(sum[m][a] / count);
    }
    stats("Table 2 analogue (" + std::to_string(scenes) + " synthetic 1:30000 pairs x 200 points" +
          ", 0.5 px): RMS dX / dY / dZ [m]: paper's Table 2 barycentric 1.85 / 1.27 / 1.72, "
          "collinear 2.19 / 1.33 / 1.61");
    for (int m = 0; m < 3; ++m)
        stats(std::string("  barycentric ") + methodName(kMethods[m]) +
              (kMethods[m] == cv::resection::TWIN_P4P_PAPER ? " (literal step one)" : "") + ": " +
              fmt(rms[m][0]) + " / " + fmt(rms[m][1]) + " / " + fmt(rms[m][2]));
    stats("  collinear (P3P + cv::solvePnP refinement on the 4 points, cv::triangulatePoints): " +
          fmt(rmsColl[0]) + " / " + fmt(rmsColl[1]) + " / " + fmt(rmsColl[2]));
    // As in the paper, the barycentric default is as good as the collinear solution (per axis
    // within 25 %); the paper's form is not, on a flat aerial tetrahedron.
    for (int a = 0; a < 3; ++a)
        EXPECT_LT(rms[kVirtualBasis][a], 1.25 * rmsColl[a]) << "axis " << a;
    const int kZ = 2;
    EXPECT_GT(rms[kPaper][kZ], 3.0 * rmsColl[kZ]);
}

// ================================================================================================
// Theodolite directions (Box 2.6)
// ================================================================================================

TEST(TwinP4PTheodolite, NoiseFreeAboveBelowAndAcrossTheHorizon)
{
    for (const int horizon : {+1, -1, 0})
    {
        std::ostringstream os;
        os << "theodolite, directions "
           << (horizon > 0   ? "above"
               : horizon < 0 ? "below"
                             : "across")
           << " the horizon (" << trials(200) << " scenes" << kTrialNote
           << "): worst relative error";
        for (const int m : kMethods)
        {
            double worst = 0.0;
            for (int k = 0; k < trials(200); ++k)
            {
                TwinSceneOptions o;
                o.horizon = horizon;
                const TwinScene s = makeTwinScene(TwinGeometry::Theodolite, kSeed + 6, k, o);
                const TwinRun r = runTheodolite(s, m, false);
                const std::vector<double> e = errors(r.X, s);
                worst = std::max(worst, maxOf(e) / s.scale);
                for (size_t i = 0; i < e.size(); ++i)
                    EXPECT_LT(e[i] / s.scale, exactBound(m, r.quality[i]))
                        << methodName(m) << " horizon " << horizon << " scene " << k << " point "
                        << i << " quality " << r.quality[i];
            }
            os << ", " << methodName(m) << " " << fmt(worst);
        }
        stats(os.str());
    }
}

// The paper's pseudo image coordinates x = -f cot(beta) cos(alpha), y = -f cot(beta) sin(alpha)
// (eq. 2.30) through the photogrammetric entry: exact for any f while beta keeps one sign per
// station, broken when it changes sign within a station (the rays of the points above the horizon
// are reversed); the unit direction vectors of intersectTwinP4PTheodolite always work.
TEST(TwinP4PTheodolite, PseudoImageCoordinatesNeedOneSignOfBeta)
{
    // The paper's form and the least-squares form (both on the known tetrahedron, so a point
    // reflection of all rays of a station, which is what beta > 0 gives, does not matter; the
    // virtual basis is built with a cross product and needs rays that point at the points).
    for (const int method : {cv::resection::TWIN_P4P_PAPER, cv::resection::TWIN_P4P_LEAST_SQUARES})
        for (const int horizon : {+1, -1, 0})
        {
            std::vector<double> worst, worstOverBound;
            std::vector<bool> anyFailure;
            int refused = 0;
            std::string what;
            for (const double f : {1e-3, 1.0, 1e3})
            {
                double w = 0.0, wb = 0.0;
                int refusedHere = 0;
                for (int k = 0; k < trials(50); ++k)
                {
                    TwinSceneOptions o;
                    o.horizon = horizon;
                    const TwinScene s = makeTwinScene(TwinGeometry::Theodolite, kSeed + 7, k, o);
                    auto pseudo = [&](const std::vector<cv::Point2d>& ab) {
                        std::vector<cv::Point2d> xy;
                        for (const cv::Point2d& d : ab)
                            xy.emplace_back(-f * std::cos(d.x) / std::tan(d.y),
                                            -f * std::sin(d.x) / std::tan(d.y));
                        return xy;
                    };
                    cv::Mat P, Q;
                    try
                    {
                        cv::resection::intersectBarycentric(
                            knownPointsCv(s), pseudo(observationsCv(s, 0, true, false)),
                            pseudo(observationsCv(s, 1, true, false)),
                            pseudo(observationsCv(s, 0, false, false)),
                            pseudo(observationsCv(s, 1, false, false)), f, f, P, method, Q);
                        const std::vector<double> e = errors(pointsFromMat(P), s);
                        for (size_t i = 0; i < e.size(); ++i)
                        {
                            w = std::max(w, e[i] / s.scale);
                            wb = std::max(
                                wb, e[i] / s.scale /
                                        exactBound(method, Q.at<double>(static_cast<int>(i))));
                        }
                    }
                    catch (const cv::Exception& e)
                    {
                        wb = HUGE_VAL;  // no answer counts as a failure
                        ++refused;
                        ++refusedHere;
                        what = e.err;
                    }
                }
                if (refusedHere)
                    anyFailure.push_back(true);
                else
                    anyFailure.push_back(w > 1e-3);
                worst.push_back(w);
                worstOverBound.push_back(wb);
            }
            stats(std::string("pseudo image coordinates (eq. 2.30), ") + methodName(method) +
                  ", beta " +
                  (horizon > 0   ? "all > 0"
                   : horizon < 0 ? "all < 0"
                                 : "both signs") +
                  ": worst relative error for f = 1e-3, 1, 1e3: " + fmt(worst[0]) + ", " +
                  fmt(worst[1]) + ", " + fmt(worst[2]) +
                  (refused ? " among the answers; " + std::to_string(refused) + " of " +
                                 std::to_string(3 * trials(50)) + " runs refused: " + what
                           : std::string()));
            for (size_t i = 0; i < worst.size(); ++i)
            {
                if (horizon != 0)
                    EXPECT_LE(worstOverBound[i], 1.0) << methodName(method) << " f #" << i;
                else
                    EXPECT_TRUE(anyFailure[i]) << methodName(method) << " f #" << i;
            }
        }
}

// Theodolite directions with noise (1e-5 rad, about 0.6 mgon): against a forward intersection
// (ray midpoint) with the true station orientations.
TEST(TwinP4PTheodolite, NoisyDirectionsAcrossTheHorizon)
{
    std::vector<double> e[3], ref;
    for (int k = 0; k < 150; ++k)
    {
        TwinSceneOptions o;
        o.noise = 1e-5;
        o.horizon = 0;
        const TwinScene s = makeTwinScene(TwinGeometry::Theodolite, kSeed + 8, k, o);
        for (int m = 0; m < 3; ++m)
        {
            const std::vector<double> em = errors(runTheodolite(s, kMethods[m]).X, s);
            e[m].insert(e[m].end(), em.begin(), em.end());
        }
        for (int i = 0; i < s.unknown.cols(); ++i)
        {
            Eigen::Vector3d d[2];
            for (int c = 0; c < 2; ++c)
            {
                const double a = s.obsUnknown[c](0, i), b = s.obsUnknown[c](1, i);
                d[c] = s.R[c].transpose() * Eigen::Vector3d(std::cos(b) * std::cos(a),
                                                            std::cos(b) * std::sin(a), std::sin(b));
            }
            // Midpoint of C0 + u d0 and C1 + v d1.
            const Eigen::Vector3d w = s.C[0] - s.C[1];
            const double a = d[0].dot(d[0]), b = d[0].dot(d[1]), c = d[1].dot(d[1]),
                         dd = d[0].dot(w), ee = d[1].dot(w);
            const double den = a * c - b * b;
            const double u = (b * ee - c * dd) / den, v = (a * ee - b * dd) / den;
            const Eigen::Vector3d X = 0.5 * (s.C[0] + u * d[0] + s.C[1] + v * d[1]);
            ref.push_back((X - s.unknown.col(i)).norm());
        }
    }
    stats("theodolite, 1e-5 rad, across the horizon (" + std::to_string(150) + " scenes" +
          "): median error [m] midpoint with true orientation " + fmt(median(ref)) +
          " | virtual-basis " + fmt(median(e[0])) + " (x" + fmt(median(e[0]) / median(ref)) +
          "), least-squares " + fmt(median(e[1])) + " (x" + fmt(median(e[1]) / median(ref)) +
          "), paper " + fmt(median(e[2])) + " (x" + fmt(median(e[2]) / median(ref)) + ")");
    EXPECT_LT(median(e[kVirtualBasis]), 2.5 * median(ref));
    EXPECT_LE(median(e[kVirtualBasis]), median(e[kPaper]));
}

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
