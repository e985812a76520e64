// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Hattori-Seki relative orientation: conversions (opencv2/resection/relative_orientation.hpp), the
// kernels of src/relative_orientation_core.hpp, the cross-check with OpenGV's eightpt and
// cv::recoverPose, and the shared examples (test/data/examples_ro_p4p.json).
// Eigen under ASan: see test_p3p_random.cpp (the same allocator switch, before the first include).
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <opengv/relative_pose/CentralRelativeAdapter.hpp>
#include <opengv/relative_pose/methods.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "json_data.hpp"
#include "opencv2/resection/relative_orientation.hpp"
#include "relative_orientation_checks.hpp"
#include "relative_orientation_core.hpp"
#include "stereo_pairs.hpp"

namespace {

using namespace resection_test;
using namespace resection_test::stereo;
using namespace rotest;
namespace core = cv::resection::core;

// Normalised photogrammetric coordinates of a pair, for the kernels.
void normalised(const StereoPair& sp, std::vector<Eigen::Vector2d>& x1,
                std::vector<Eigen::Vector2d>& x2)
{
    x1.clear();
    x2.clear();
    for (int i = 0; i < sp.size(); ++i)
    {
        x1.push_back(sp.x1[i] / sp.c());
        x2.push_back(sp.x2[i] / sp.c());
    }
}

Eigen::Matrix3d matrixOf(const core::CoplanarityVector& a)
{
    Eigen::Matrix3d A;
    A << a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8];
    return A;
}

double upToSign(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B)
{
    return std::min((A - B).norm(), (A + B).norm());
}

// ================================================================================================
// Conversions
// ================================================================================================

TEST(RelativeConversions, AnglesMatricesAndRtRoundTrip)
{
    Rng rng(kSeed);
    for (int trial = 0; trial < 2000; ++trial)
    {
        // Canonical angles: phi1, phi2 in (-pi/2, pi/2), the others in (-pi, pi].
        const double a[5] = {rng.uniform(-1.5, 1.5), rng.uniform(-3.1, 3.1), rng.uniform(-3.1, 3.1),
                             rng.uniform(-1.5, 1.5), rng.uniform(-3.1, 3.1)};
        const rs::RelativeOrientation o =
            rs::relativeOrientationFromAngles(a[0], a[1], a[2], a[3], a[4]);
        // Eq. 13-1 and 13-2 written out (the paper's expanded matrices).
        const double cp = std::cos(a[0]), sp1 = std::sin(a[0]), ck = std::cos(a[1]),
                     sk = std::sin(a[1]);
        const cv::Matx33d m(cp * ck, cp * sk, -sp1, -sk, ck, 0, sp1 * ck, sp1 * sk, cp);
        const double co = std::cos(a[2]), so = std::sin(a[2]), cf = std::cos(a[3]),
                     sf = std::sin(a[3]), c2 = std::cos(a[4]), s2 = std::sin(a[4]);
        const cv::Matx33d n(cf * c2, cf * s2, -sf,                                     //
                            -co * s2 + so * sf * c2, co * c2 + so * sf * s2, so * cf,  //
                            so * s2 + co * sf * c2, -so * c2 + co * sf * s2, co * cf);
        ASSERT_LT(cv::norm(o.m - m), 1e-14);
        ASSERT_LT(cv::norm(o.n - n), 1e-14);
        ASSERT_LT(cv::norm(o.baseDirection - cv::Vec3d(m(0, 0), m(0, 1), m(0, 2))), 1e-15);
        // Angles -> R, t -> angles (canonical) -> R, t.
        cv::Mat R, t, R2, t2;
        rs::relativeOrientationToRt(o, R, t);
        ASSERT_EQ(R.type(), CV_64F);
        ASSERT_NEAR(cv::norm(t), 1.0, 1e-14);
        const rs::RelativeOrientation back = rs::relativeOrientationFromRt(R, t);
        const double b[5] = {back.phi1, back.kappa1, back.omega2, back.phi2, back.kappa2};
        for (int k = 0; k < 5; ++k)
            ASSERT_NEAR(wrapped(b[k] - a[k]), 0.0, 1e-11) << "angle " << k << " trial " << trial;
        rs::relativeOrientationToRt(back, R2, t2);
        ASSERT_LT(cv::norm(R, R2), 1e-13);
        ASSERT_LT(cv::norm(t, t2), 1e-13);
        // R = F n^T m F, t = -F n^T e1.
        const cv::Matx33d F(1, 0, 0, 0, -1, 0, 0, 0, -1);
        ASSERT_LT(cv::norm(cv::Mat(F * n.t() * m * F), R), 1e-13);
        ASSERT_LT(cv::norm(cv::Mat(-(F * n.t() * cv::Vec3d(1, 0, 0))), t), 1e-13);
    }
    // Axis-aligned and half-turn cases: the nadir pair (R = I), a base along the optical axis,
    // a half-turn about the base, float inputs and a scaled t.
    const cv::Matx33d I = cv::Matx33d::eye();
    const rs::RelativeOrientation nadir = rs::relativeOrientationFromRt(I, cv::Vec3d(-1, 0, 0));
    EXPECT_NEAR(nadir.phi1, 0.0, 1e-15);
    EXPECT_NEAR(nadir.kappa1, 0.0, 1e-15);
    EXPECT_NEAR(nadir.omega2, 0.0, 1e-15);
    EXPECT_NEAR(nadir.phi2, 0.0, 1e-15);
    EXPECT_NEAR(nadir.kappa2, 0.0, 1e-15);
    for (const cv::Vec3d& tv : {cv::Vec3d(0, 0, -2), cv::Vec3d(0, 0, 3), cv::Vec3d(0, 1e-9, 1),
                                cv::Vec3d(1, 0, 0), cv::Vec3d(0.3, -0.2, 0.9)})
        for (const cv::Vec3d& rv : {cv::Vec3d(0, 0, 0), cv::Vec3d(M_PI, 0, 0),
                                    cv::Vec3d(0, 0, M_PI), cv::Vec3d(0.1, -0.2, 0.3)})
        {
            cv::Mat Rm;
            cv::Rodrigues(rv, Rm);
            cv::Mat R32, t32;
            Rm.convertTo(R32, CV_32F);
            cv::Mat(tv).convertTo(t32, CV_32F);
            for (int depth = 0; depth < 2; ++depth)
            {
                const rs::RelativeOrientation o = depth ? rs::relativeOrientationFromRt(R32, t32)
                                                        : rs::relativeOrientationFromRt(Rm, tv);
                cv::Mat R, t;
                rs::relativeOrientationToRt(o, R, t);
                const double tol = depth ? 1e-6 : 1e-12;
                EXPECT_LT(cv::norm(R, Rm), tol) << rv << tv;
                EXPECT_LT(cv::norm(t, cv::Mat(tv / cv::norm(tv))), tol) << rv << tv;
                EXPECT_GE(o.m(2, 2), 0.0);
                EXPECT_EQ(o.m(1, 2), 0.0);
            }
        }
    EXPECT_THROW(rs::relativeOrientationFromRt(I, cv::Vec3d(0, 0, 0)), cv::Exception);
    EXPECT_THROW(
        rs::relativeOrientationFromRt(cv::Matx33d(1, 0, 0, 0, 1, 0, 0, 0, 2), cv::Vec3d(1, 0, 0)),
        cv::Exception);
    EXPECT_THROW(rs::relativeOrientationFromAngles(0, std::nan(""), 0, 0, 0), cv::Exception);
}

// ================================================================================================
// The shared examples (test/data/examples_ro_p4p.json)
// ================================================================================================

struct RoCase
{
    std::string id;
    double c = 0;
    std::vector<cv::Point2d> x1mm, x2mm, x1px, x2px;
    std::vector<int> inlier;
    cv::Matx33d K;
    std::vector<double> truthAngles, refAngles, m, n, Rcv, tcv, A, E, model;
    double refYParallax = 0;
};

std::vector<RoCase> readRoCases()
{
    cv::FileStorage fs(dataPath("examples_ro_p4p.json"),
                       cv::FileStorage::READ | cv::FileStorage::FORMAT_JSON);
    std::vector<RoCase> cases;
    if (!fs.isOpened())
        return cases;
    auto points = [](const std::vector<double>& v) {
        std::vector<cv::Point2d> p;
        for (size_t i = 0; i + 1 < v.size(); i += 2)
            p.emplace_back(v[i], v[i + 1]);
        return p;
    };
    for (const cv::FileNode& c : fs["ro_cases"])
    {
        RoCase r;
        r.id = static_cast<std::string>(c["id"]);
        r.c = static_cast<double>(c["c_mm"]);
        r.x1mm = points(readNumbers(c["x1_mm"]));
        r.x2mm = points(readNumbers(c["x2_mm"]));
        r.x1px = points(readNumbers(c["x1_px"]));
        r.x2px = points(readNumbers(c["x2_px"]));
        for (double v : readNumbers(c["inlier"]))
            r.inlier.push_back(static_cast<int>(v));
        const std::vector<double> K = readNumbers(c["K"]);
        r.K = cv::Matx33d(K.data());
        const cv::FileNode t = c["truth"];
        r.truthAngles = readNumbers(t["angles_rad"]);
        r.m = readNumbers(t["m"]);
        r.n = readNumbers(t["n"]);
        r.Rcv = readNumbers(t["R_cv"]);
        r.tcv = readNumbers(t["t_cv"]);
        r.A = readNumbers(t["A_pqr"]);
        r.E = readNumbers(t["E_cv"]);
        r.model = readNumbers(t["model_points"]);
        r.refAngles = readNumbers(c["reference"]["angles_rad"]);
        r.refYParallax = static_cast<double>(c["reference"]["rms_ypar_mm"]);
        cases.push_back(r);
    }
    return cases;
}

template <class T>
std::vector<T> inliersOf(const std::vector<T>& v, const std::vector<int>& inlier)
{
    std::vector<T> out;
    for (size_t i = 0; i < v.size(); ++i)
        if (inlier[i])
            out.push_back(v[i]);
    return out;
}

TEST(RelativeExamples, TruthConventionsOfTheSharedFile)
{
    const std::vector<RoCase> cases = readRoCases();
    ASSERT_EQ(cases.size(), 3u) << "test/data/examples_ro_p4p.json";
    for (const RoCase& r : cases)
    {
        SCOPED_TRACE(r.id);
        const rs::RelativeOrientation o =
            rs::relativeOrientationFromAngles(r.truthAngles[0], r.truthAngles[1], r.truthAngles[2],
                                              r.truthAngles[3], r.truthAngles[4]);
        EXPECT_LT(cv::norm(o.m - cv::Matx33d(r.m.data())), 1e-12);
        EXPECT_LT(cv::norm(o.n - cv::Matx33d(r.n.data())), 1e-12);
        cv::Mat R, t;
        rs::relativeOrientationToRt(o, R, t);
        EXPECT_LT(cv::norm(R, cv::Mat(cv::Matx33d(r.Rcv.data()))), 1e-12);
        EXPECT_LT(cv::norm(t, cv::Mat(cv::Vec3d(r.tcv.data()))), 1e-12);
        // A = -m^T [e1]x n (eq. 4), ||A||^2 = 2; E = [t]x R.
        Eigen::Matrix3d m, n;
        cv::cv2eigen(o.m, m);
        cv::cv2eigen(o.n, n);
        const Eigen::Matrix3d A = core::coplanarityMatrix(core::poseFromRotations(m, n));
        Eigen::Matrix3d Aref, Eref;
        Aref = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.A.data());
        Eref = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.E.data());
        EXPECT_LT((A - Aref).norm(), 1e-12);
        EXPECT_NEAR(A.squaredNorm(), 2.0, 1e-12);
        Eigen::Matrix3d Rcv;
        Eigen::Vector3d tcv;
        cv::cv2eigen(R, Rcv);
        cv::cv2eigen(t, tcv);
        Eigen::Matrix3d tx;
        tx << 0, -tcv.z(), tcv.y(), tcv.z(), 0, -tcv.x(), -tcv.y(), tcv.x(), 0;
        EXPECT_LT((tx * Rcv - Eref).norm(), 1e-12);
        // Pixels and image coordinates describe the same points.
        for (size_t i = 0; i < r.x1mm.size(); ++i)
        {
            EXPECT_NEAR(r.x1px[i].x, r.K(0, 2) + r.x1mm[i].x / 0.01, 1e-9);
            EXPECT_NEAR(r.x2px[i].y, r.K(1, 2) - r.x2mm[i].y / 0.01, 1e-9);
        }
    }
}

TEST(RelativeExamples, SolvedAsTheReferencePipeline)
{
    const std::vector<RoCase> cases = readRoCases();
    ASSERT_EQ(cases.size(), 3u);
    for (const RoCase& r : cases)
    {
        SCOPED_TRACE(r.id);
        const std::vector<cv::Point2d> a = inliersOf(r.x1mm, r.inlier),
                                       b = inliersOf(r.x2mm, r.inlier);
        // The reference (Th_Dy = 2 mm, refinement of the y-parallax, cheirality, B > 0) on the
        // inliers: the y-parallax residual reproduces it.
        rs::RelativeOrientationParams p;
        p.yParallaxThreshold = 2.0;  // mm
        p.residual = rs::RELATIVE_RESIDUAL_Y_PARALLAX;
        std::vector<rs::RelativeOrientation> sols;
        rs::RelativeOrientationReport report;
        ASSERT_GE(rs::relativeOrientationPhotogrammetric(a, b, r.c, sols, p, report), 1);
        const double dRef = maxAngleDifference(sols[0], r.refAngles);
        const double dTruth = maxAngleDifference(sols[0], r.truthAngles);
        std::cout << "[ stats    ] " << r.id << " (y-parallax residual): |angles - reference| "
                  << dRef << " rad, |angles - truth| " << dTruth << " rad, RMS y-parallax "
                  << sols[0].yParallaxRms << " mm (reference " << r.refYParallax << "), "
                  << sols[0].candidates << " candidates" << std::endl;
        EXPECT_LT(dRef, 1e-7);
        EXPECT_NEAR(sols[0].yParallaxRms, r.refYParallax, 1e-8);
        // Noise-free ro_00: the truth itself, to 1e-9, in both forms, and the model points.
        if (r.refYParallax < 1e-9)
        {
            EXPECT_LT(dTruth, 1e-9);
            std::vector<rs::RelativeOrientation> px;
            ASSERT_GE(
                rs::relativeOrientation(r.x1px, r.x2px, r.K, cv::noArray(), r.K, cv::noArray(), px),
                1);
            EXPECT_LT(maxAngleDifference(px[0], r.truthAngles), 1e-9);
            const Pose pose = poseOf(px[0]);
            Eigen::Matrix3d Rt;
            Rt = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.Rcv.data());
            EXPECT_LT(rotationAngleBetween(pose.R, Rt), 1e-9);
            EXPECT_LT((pose.t - Eigen::Vector3d(r.tcv[0], r.tcv[1], r.tcv[2])).norm(), 1e-9);
            // Model points: lambda1 m u1 with B = 1 (eq. 1).
            core::RelativePose rp = core::poseFromAngles(core::RelativeAngles(
                px[0].phi1, px[0].kappa1, px[0].omega2, px[0].phi2, px[0].kappa2));
            Eigen::Matrix3d m, n;
            core::modelRotations(rp, m, n);
            for (size_t i = 0; i < r.x1mm.size(); ++i)
            {
                const Eigen::Vector2d u1(r.x1mm[i].x / r.c, r.x1mm[i].y / r.c);
                const Eigen::Vector2d u2(r.x2mm[i].x / r.c, r.x2mm[i].y / r.c);
                double l1, l2;
                ASSERT_TRUE(core::triangulate(u1, u2, rp, l1, l2));
                const Eigen::Vector3d P = l1 * m * Eigen::Vector3d(u1.x(), u1.y(), -1.0);
                EXPECT_LT(
                    (P - Eigen::Vector3d(r.model[3 * i], r.model[3 * i + 1], r.model[3 * i + 2]))
                        .norm(),
                    1e-9);
            }
        }
        // The default (Sampson) residual is a different estimator: close to the reference only.
        std::vector<rs::RelativeOrientation> sampson;
        ASSERT_GE(rs::relativeOrientationPhotogrammetric(a, b, r.c, sampson,
                                                         rs::RelativeOrientationParams(), report),
                  1);
        std::cout << "[ stats    ] " << r.id << " (Sampson residual): |angles - reference| "
                  << maxAngleDifference(sampson[0], r.refAngles) << " rad" << std::endl;
        EXPECT_LT(maxAngleDifference(sampson[0], r.refAngles), 2e-3);
    }
    // ro_02 with its 12 outliers: the RANSAC version on all 40 pixels.
    const RoCase& r = cases[2];
    ASSERT_EQ(std::count(r.inlier.begin(), r.inlier.end(), 0), 12);
    rs::RansacParams rp;
    rp.threshold = 3.0;  // px, 3 sigma of the 1 px noise
    cv::Mat R, t;
    std::vector<int> inliers;
    rs::RelativeOrientation o;
    rs::RansacReport report;
    ASSERT_TRUE(rs::findRelativeOrientation(r.x1px, r.x2px, r.K, cv::noArray(), r.K, cv::noArray(),
                                            R, t, o, inliers, rp, rs::RelativeOrientationParams(),
                                            report));
    int truePositives = 0, falsePositives = 0;
    for (int i : inliers)
        (r.inlier[i] ? truePositives : falsePositives) += 1;
    std::cout << "[ stats    ] ro_02 RANSAC: " << truePositives << "/28 inliers kept, "
              << falsePositives << " of 12 outliers accepted, |angles - reference| "
              << maxAngleDifference(o, r.refAngles) << " rad, " << report.iterations
              << " iterations" << std::endl;
    EXPECT_EQ(falsePositives, 0);
    EXPECT_GE(truePositives, 27);
    EXPECT_LT(maxAngleDifference(o, r.refAngles), 2e-3);
}

// ================================================================================================
// Kernels
// ================================================================================================

TEST(RelativeKernel, DecompositionReturnsTheTrueAngles)
{
    Rng rng(kSeed + 1);
    int total = 0, maxSets = 0;
    for (int trial = 0; trial < 3000; ++trial)
    {
        // Angles of photogrammetric pairs (positive images: |omega2|, |phi2| < 90 degrees, n33 > 0),
        // up to 60 degrees.
        const double lim = (trial % 2 ? 60.0 : 30.0) * kDeg;
        const core::RelativeAngles a(rng.uniform(-lim, lim), rng.uniform(-lim, lim),
                                     rng.uniform(-lim, lim), rng.uniform(-lim, lim),
                                     rng.uniform(-lim, lim));
        const Eigen::Matrix3d A = core::coplanarityMatrix(core::poseFromAngles(a));
        core::RelativeAngles out[core::kMaxDecompositions];
        const int k = core::decomposeCoplanarity(A, 0.3, out, core::kMaxDecompositions);
        ASSERT_GE(k, 1) << trial;
        bool found = false;
        for (int j = 0; j < k; ++j)
        {
            double d = 0.0;
            for (int q = 0; q < 5; ++q)
                d = std::max(d, std::abs(wrapped(out[j][q] - a[q])));
            found = found || d < 1e-12;
        }
        ASSERT_TRUE(found) << trial << " " << a.transpose();
        total += k;
        maxSets = std::max(maxSets, k);
    }
    std::cout << "[ stats    ] eq. 15-23 on exact A: " << static_cast<double>(total) / 3000
              << " angle sets per matrix (max " << maxSets << "), the true one always among them"
              << std::endl;
    // Eq. 16 is singular when m33 = cos phi1 = 0; the SVD fallback still returns the pose.
    const core::RelativePose forward{core::rightRotation(0.1, -0.05, 0.2),
                                     Eigen::Vector3d(0, 0, -1)};
    const Eigen::Matrix3d Af = core::coplanarityMatrix(forward);
    core::RelativeAngles none[core::kMaxDecompositions];
    EXPECT_EQ(core::decomposeCoplanarity(Af, 0.3, none, core::kMaxDecompositions), 0);
    core::RelativePose four[4];
    ASSERT_EQ(core::decomposeCoplanaritySvd(Af, four), 4);
    bool matched = false;
    for (const core::RelativePose& p : four)
        matched = matched || ((p.Q - forward.Q).norm() < 1e-12 && (p.b - forward.b).norm() < 1e-12);
    EXPECT_TRUE(matched);
}

TEST(RelativeKernel, LinearStepSvdAgainstThePaperLiteralForm)
{
    // Noise-free: error of the smallest eigenvector against the true A (up to sign), for the SVD of
    // X and for eig(X^T X) as eq. 9 is printed, with and without Hartley normalisation, for the
    // 45 mm camera and a narrow lens (c = 300 mm on the 56 x 42 mm format).
    struct Variant
    {
        const char* name;
        bool svd, hartley;
    };
    enum VariantName
    {
        kSvdHartley,
        kSvd,
        kEigHartley,
        kEigLiteral
    };
    Variant variants[4];
    variants[kSvdHartley] = {"SVD of X + Hartley (default)", true, true};
    variants[kSvd] = {"SVD of X", true, false};
    variants[kEigHartley] = {"eig(X^T X) + Hartley", false, true};
    variants[kEigLiteral] = {"eig(X^T X) (paper literal)", false, false};
    for (int lens = 0; lens < 2; ++lens)
        for (int points : {8, 12, 50})
        {
            PairOptions o;
            o.points = points;
            if (lens == 1)
            {
                o.scene = Scene::Paper;
                o.cMm = 300.0;
                o.distanceScale = 300.0 / 45.0;
                o.maxAngleDeg = 2.0;
            }
            std::vector<double> err[4];
            const int count = trials(300);
            for (int i = 0; i < count; ++i)
            {
                const StereoPair sp = makePair(o, kSeed, static_cast<std::uint64_t>(i));
                std::vector<Eigen::Vector2d> x1, x2;
                normalised(sp, x1, x2);
                const Eigen::Matrix3d At =
                    core::coplanarityMatrix(core::poseFromRotations(sp.m, sp.n));
                for (int v = 0; v < 4; ++v)
                {
                    core::LinearOptions lo;
                    lo.svd = variants[v].svd;
                    lo.hartley = variants[v].hartley;
                    core::LinearSolution lin;
                    ASSERT_TRUE(core::solveLinear(x1.data(), x2.data(), nullptr, points, lo, lin));
                    err[v].push_back(upToSign(matrixOf(lin.a[0]), At));
                    for (int k = 1; k < 9; ++k)
                        ASSERT_LE(lin.lambda[k - 1], lin.lambda[k]);
                }
            }
            for (int v = 0; v < 4; ++v)
            {
                std::sort(err[v].begin(), err[v].end());
                std::cout << "[ stats    ] linear step, " << (lens ? "c = 300 mm" : "c = 45 mm")
                          << ", " << points << " points: " << std::left << std::setw(30)
                          << variants[v].name << std::right << std::setprecision(2) << " median "
                          << err[v][err[v].size() / 2] << ", p99 "
                          << err[v][static_cast<size_t>(0.99 * (err[v].size() - 1))] << ", max "
                          << err[v].back() << std::setprecision(6) << std::endl;
            }
            // The SVD keeps the noise-free error at rounding level; the literal form does not.
            EXPECT_LT(err[kSvdHartley].back(), 1e-10);
            EXPECT_LT(err[kSvd].back(), 1e-10);
            EXPECT_GT(err[kEigLiteral].back(), 10.0 * err[kSvdHartley].back());
        }
}

TEST(RelativeKernel, LeanMinimalLinearStepEqualsTheSvdPath)
{
    // The lean eight-point step of the RANSAC samples (Householder null vector, Cholesky test of
    // X X^T - Th I) against solveLinear's SVD on the same eight points: the same null vector (up to
    // sign), returned exactly when every other eigenvalue of eq. 9 lies above Th; noise-free, the
    // true A to rounding level; a planar sample (several eigenvalues at zero) goes to the SVD path.
    for (Scene scene : {Scene::Volume, Scene::Planar})
        for (double noise : {0.0, 0.5})
        {
            PairOptions o;
            o.scene = scene;
            o.points = 8;
            o.noisePx = noise;
            int lean = 0;
            double worst = 0.0, worstTruth = 0.0;
            const int count = trials(300);
            for (int i = 0; i < count; ++i)
            {
                const StereoPair sp = makePair(o, kSeed + 90, static_cast<std::uint64_t>(i));
                std::vector<Eigen::Vector2d> x1, x2;
                normalised(sp, x1, x2);
                const int idx[8] = {0, 1, 2, 3, 4, 5, 6, 7};
                const double th = core::eigenvalueThreshold(2.0 / sp.f(), 8);  // 2 px
                core::LinearSolution lin;
                ASSERT_TRUE(
                    core::solveLinear(x1.data(), x2.data(), idx, 8, core::LinearOptions(), lin));
                // The unnormalised eigenvalues decide (eq. 9 in the caller's rays).
                core::LinearOptions raw;
                raw.hartley = false;
                core::LinearSolution plain;
                ASSERT_TRUE(core::solveLinear(x1.data(), x2.data(), idx, 8, raw, plain));
                core::CoplanarityVector a;
                const int r = core::solveLinearMinimal(x1.data(), x2.data(), idx, true, th, a);
                ASSERT_GE(r, 0) << sp.describe();
                if (plain.lambda[1] > 1.001 * th)
                {
                    EXPECT_EQ(r, 1) << sp.describe();
                }
                if (plain.lambda[1] < 0.999 * th)
                {
                    EXPECT_EQ(r, 0) << sp.describe();
                }
                if (r != 1)
                    continue;
                ++lean;
                worst = std::max(worst, upToSign(matrixOf(a), matrixOf(lin.a[0])));
                if (noise == 0.0)
                    worstTruth = std::max(
                        worstTruth,
                        upToSign(matrixOf(a),
                                 core::coplanarityMatrix(core::poseFromRotations(sp.m, sp.n))));
            }
            std::cout << "[ stats    ] lean eight-point step, " << sceneName(scene) << ", " << noise
                      << " px: " << lean << "/" << count << " lean, max difference " << worst
                      << " to the SVD path, " << worstTruth << " to the truth" << std::endl;
            if (scene == Scene::Planar && noise == 0.0)
            {
                EXPECT_EQ(lean, 0);  // rank 6: always the SVD path and its span search
            }
            else if (scene == Scene::Volume)
            {
                EXPECT_GT(lean, count / 2);
                EXPECT_LT(worst, noise == 0.0 ? 1e-9 : 1e-6);
            }
            if (scene == Scene::Volume && noise == 0.0)
            {
                EXPECT_LT(worstTruth, 1e-9);
            }
        }
}

TEST(RelativeKernel, CrossCheckOpenGVEightptAndRecoverPose)
{
    // Noise-free: the linear solution is OpenGV's eight-point essential matrix up to scale
    // (E_gv ~ F A F: f1^T E_gv f2 = 0 for OpenCV-frame bearings, u = c F f), and R, t equal those
    // of cv::recoverPose on it.
    PairOptions o;
    o.points = 20;
    for (int i = 0; i < trials(100); ++i)
    {
        const StereoPair sp = makePair(o, kSeed + 5, static_cast<std::uint64_t>(i));
        std::vector<Eigen::Vector2d> x1, x2;
        normalised(sp, x1, x2);
        core::LinearSolution lin;
        ASSERT_TRUE(core::solveLinear(x1.data(), x2.data(), nullptr, sp.size(),
                                      core::LinearOptions(), lin));
        const Eigen::Matrix3d F = flip();
        const Eigen::Matrix3d FAF = F * matrixOf(lin.a[0]) * F;
        const std::vector<Eigen::Vector3d> f1 = sp.bearings(1), f2 = sp.bearings(2);
        const opengv::bearingVectors_t b1(f1.begin(), f1.end()), b2(f2.begin(), f2.end());
        opengv::relative_pose::CentralRelativeAdapter adapter(b1, b2);
        const opengv::essential_t Egv = opengv::relative_pose::eightpt(adapter);
        ASSERT_LT(upToSign(Egv / Egv.norm(), FAF / FAF.norm()), 1e-9) << sp.describe();
        // recoverPose on E_cv = (F A F)^T (x2^T E_cv x1 = 0) against relativeOrientation.
        cv::Mat Ecv;
        cv::eigen2cv(Eigen::Matrix3d(FAF.transpose()), Ecv);
        cv::Mat R, t;
        cv::recoverPose(Ecv, sp.pixels1(), sp.pixels2(), cv::Mat(sp.K()), R, t);
        const Pose cvPose = poseOf(R, t);
        const std::vector<rs::RelativeOrientation> sols = ours(sp);
        ASSERT_FALSE(sols.empty());
        const Pose our = poseOf(sols[0]);
        EXPECT_LT(rotationAngleBetween(our.R, cvPose.R), 1e-9) << sp.describe();
        EXPECT_LT((our.t - cvPose.t).norm(), 1e-9) << sp.describe();
        EXPECT_LT(rotationAngleBetween(our.R, sp.R), 1e-9);
    }
}

}  // namespace
