// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Twin P4P accuracy on the random scenes of test/common/twin_p4p_scenes.hpp: noise-free, at 0.5 px
// against cv::triangulatePoints, the synthetic analogue of the paper's Table 2, theodolite directions.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/resection.hpp>
#include <opencv2/resection/twin_p4p.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "twin_p4p_checks.hpp"
#include "twin_p4p_scenes.hpp"

namespace {

using namespace resection_test;
using namespace twintest;

// Positions in kMethods, for the tables of figures indexed like it.
enum MethodIndex
{
    kVirtualBasis = 0,
    kLeastSquares = 1,
    kPaper = 2
};

// cv::resection::intersectTwinP4PTheodolite on the directions of a theodolite scene.
TwinRun runTheodolite(const TwinScene& s, int method, bool noisy = true)
{
    cv::Mat P, Q, G;
    cv::resection::intersectTwinP4PTheodolite(
        knownPointsCv(s), observationsCv(s, 0, true, noisy), observationsCv(s, 1, true, noisy),
        observationsCv(s, 0, false, noisy), observationsCv(s, 1, false, noisy), P, method, Q, G);
    return {pointsFromMat(P), column(Q), column(G)};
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

}  // namespace
