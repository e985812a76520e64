// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Hattori-Seki relative orientation (opencv2/resection/relative_orientation.hpp and the kernels of
// src/relative_orientation_core.hpp):
// conversions, the kernels, the shared examples (test/data/examples_ro_p4p.json), noise-free and
// noisy synthetic pairs of test/common/stereo_pairs.hpp against cv::findEssentialMat (5-point) +
// cv::recoverPose, planar scenes, the hole of the paper's selection rule, candidates other than
// the smallest eigenvalue, the RANSAC version against findEssentialMat RANSAC/USAC, and the
// cross-check with OpenGV's eightpt.
//
// Definitions used throughout:
//  - rotation error: angle of R R_true^T; base error: angle between t and t_true (x2 = R x1 + t).
//  - "success": rotation error < 1 degree and base error < 5 degrees (fixed before measuring).
//  - ours = the first (best) solution of cv::resection::relativeOrientation (all points, default
//    parameters) or the result of findRelativeOrientation; OpenCV = findEssentialMat(points1,
//    points2, K, method, 0.999, threshold) + recoverPose, cv::setRNGSeed(pair index) before each call.
// Every comparison prints a "[ stats    ]" line and records GoogleTest properties.
// Under AddressSanitizer the trial counts are divided by 4 (printed).
// Eigen under ASan: see test_p3p_random.cpp (the same allocator switch, before the first include).
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <opengv/relative_pose/CentralRelativeAdapter.hpp>
#include <opengv/relative_pose/methods.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "json_data.hpp"
#include "opencv2/resection/relative_orientation.hpp"
#include "relative_orientation_core.hpp"
#include "stereo_pairs.hpp"

namespace {

using namespace resection_test;
using namespace resection_test::stereo;
namespace rs = cv::resection;
namespace core = cv::resection::core;

constexpr double kDeg = M_PI / 180.0;
constexpr double kRotationTolerance = 1.0 * kDeg;  // success: rotation error below 1 degree
constexpr double kBaseTolerance = 5.0 * kDeg;      // ... and base error below 5 degrees

#if defined(__SANITIZE_ADDRESS__)
constexpr int kTrialDivisor = 4;
#else
constexpr int kTrialDivisor = 1;
#endif

int trials(int n) { return std::max(3, n / kTrialDivisor); }

void noteSanitizer()
{
    if (kTrialDivisor > 1)
        std::cout << "[ stats    ] AddressSanitizer build: trial counts divided by "
                  << kTrialDivisor << std::endl;
}

// ---- poses and errors -------------------------------------------------------------------------

struct Pose
{
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    bool valid = false;
};

Pose poseOf(const cv::Mat& R, const cv::Mat& t)
{
    Pose p;
    if (R.rows != 3 || R.cols != 3 || t.total() != 3)
        return p;
    cv::Mat R64, t64;
    R.convertTo(R64, CV_64F);
    t.reshape(1, 3).convertTo(t64, CV_64F);
    cv::cv2eigen(R64, p.R);
    cv::cv2eigen(t64, p.t);
    p.valid = p.R.allFinite() && p.t.allFinite();
    return p;
}

Pose poseOf(const rs::RelativeOrientation& o)
{
    cv::Mat R, t;
    rs::relativeOrientationToRt(o, R, t);
    return poseOf(R, t);
}

struct Errors
{
    double rotation = M_PI;
    double base = M_PI;
    bool success() const { return rotation < kRotationTolerance && base < kBaseTolerance; }
};

Errors errorsOf(const StereoPair& sp, const Pose& p)
{
    Errors e;
    if (p.valid)
    {
        e.rotation = rotationError(sp, p.R);
        e.base = baseError(sp, p.t);
    }
    return e;
}

double wrapped(double a) { return std::atan2(std::sin(a), std::cos(a)); }

double angleDifference(const rs::RelativeOrientation& o, const Eigen::Matrix<double, 5, 1>& truth)
{
    const double a[5] = {o.phi1, o.kappa1, o.omega2, o.phi2, o.kappa2};
    double d = 0.0;
    for (int k = 0; k < 5; ++k)
        d = std::max(d, std::abs(wrapped(a[k] - truth[k])));
    return d;
}

double baseDirectionDifference(const rs::RelativeOrientation& o, const Eigen::Vector3d& truth)
{
    return (Eigen::Vector3d(o.baseDirection[0], o.baseDirection[1], o.baseDirection[2]) - truth)
        .norm();
}

// ---- the solvers ------------------------------------------------------------------------------

std::vector<rs::RelativeOrientation> ours(
    const StereoPair& sp,
    const rs::RelativeOrientationParams& params = rs::RelativeOrientationParams())
{
    std::vector<rs::RelativeOrientation> sols;
    rs::relativeOrientation(sp.pixels1(), sp.pixels2(), sp.K(), cv::noArray(), sp.K(),
                            cv::noArray(), sols, params);
    return sols;
}

Pose opencv(const StereoPair& sp, int method, double threshold, int seed, double confidence = 0.999,
            int maxIterations = 1000)
{
    cv::setRNGSeed(seed);
    const std::vector<cv::Point2d> p1 = sp.pixels1(), p2 = sp.pixels2();
    cv::Mat mask;
    const cv::Mat E = cv::findEssentialMat(p1, p2, cv::Mat(sp.K()), method, confidence, threshold,
                                           maxIterations, mask);
    if (E.rows != 3 || E.cols != 3)
        return Pose();
    cv::Mat R, t;
    cv::recoverPose(E, p1, p2, cv::Mat(sp.K()), R, t, mask);
    return poseOf(R, t);
}

double median(std::vector<double> v)
{
    if (v.empty())
        return std::numeric_limits<double>::quiet_NaN();
    const size_t k = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
}

// Success rate and error medians of one solver over a set of pairs.
struct Tally
{
    std::string name;
    int count = 0, ok = 0;
    std::vector<double> rotation, base;  // degrees, every pair (pi for no answer)
    double seconds = 0.0;

    void add(const Errors& e)
    {
        ++count;
        ok += e.success() ? 1 : 0;
        rotation.push_back(e.rotation / kDeg);
        base.push_back(e.base / kDeg);
    }
    double rate() const { return count ? static_cast<double>(ok) / count : 0.0; }
    double medianRotation() const { return median(rotation); }
    double medianBase() const { return median(base); }
    std::string summary() const
    {
        std::ostringstream os;
        os << std::left << std::setw(30) << name << std::right << " success " << ok << "/" << count
           << std::fixed << std::setprecision(1) << " (" << 100.0 * rate() << " %)"
           << std::setprecision(4) << ", median rotation " << medianRotation() << " deg, base "
           << medianBase() << " deg";
        if (seconds > 0.0)
            os << std::setprecision(2) << ", " << 1e3 * seconds / std::max(1, count) << " ms/pair";
        return os.str();
    }
};

void printStats(const std::string& context, const Tally& t)
{
    std::cout << "[ stats    ] " << context << ": " << t.summary() << std::endl;
    std::string key = context + " " + t.name;
    for (char& c : key)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    ::testing::Test::RecordProperty(key + "_rate", std::to_string(t.rate()));
    ::testing::Test::RecordProperty(key + "_median_rotation_deg",
                                    std::to_string(t.medianRotation()));
    ::testing::Test::RecordProperty(key + "_median_base_deg", std::to_string(t.medianBase()));
}

double secondsSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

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

constexpr std::uint64_t kSeed = 19930622u;

// ================================================================================================
// The generator
// ================================================================================================

TEST(RelativeStereoPairs, ConsistentAndDeterministic)
{
    for (Scene scene : {Scene::Volume, Scene::Flat, Scene::NearPlanar, Scene::Planar, Scene::Paper})
    {
        SCOPED_TRACE(sceneName(scene));
        PairOptions o;
        o.scene = scene;
        o.points = 15;
        o.maxAngleDeg = scene == Scene::Paper ? 3.0 : 30.0;
        for (std::uint64_t i = 0; i < 50; ++i)
        {
            const StereoPair sp = makePair(o, kSeed, i);
            const StereoPair again = makePair(o, kSeed, i);
            ASSERT_EQ(sp.x1, again.x1);
            ASSERT_EQ(sp.x2, again.x2);
            ASSERT_EQ(sp.size(), 15);
            // The truth is one geometry: x2 ~ R x1 + t for the model points, coplanarity holds.
            const Eigen::Matrix3d F = flip();
            for (int k = 0; k < sp.size(); ++k)
            {
                const Eigen::Vector3d X1 = F * sp.m.transpose() * sp.model[k];  // OpenCV frame 1
                const Eigen::Vector3d X2 = sp.R * X1 + sp.t;
                ASSERT_GT(X1.z(), 0.0);
                ASSERT_GT(X2.z(), 0.0);
                const Eigen::Vector2d p2(sp.c() * X2.x() / X2.z(), -sp.c() * X2.y() / X2.z());
                ASSERT_LT((p2 - sp.x2True[k]).norm(), 1e-11);
                ASSERT_LE(std::abs(sp.x1[k].x()), kHalfW);
                ASSERT_LE(std::abs(sp.x2[k].y()), kHalfH);
            }
            ASSERT_NEAR((sp.R * sp.R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-14);
            ASSERT_NEAR(sp.t.norm(), 1.0, 1e-14);
            if (scene == Scene::Planar)
            {
                for (const Eigen::Vector3d& P : sp.model)
                    ASSERT_NEAR(sp.planeNormal.dot(P - Eigen::Vector3d(0.5, 0.0, -2.5)), 0.0,
                                1e-12);
            }
        }
    }
    PairOptions noisy;
    noisy.noisePx = 1.0;
    noisy.outlierFraction = 0.3;
    noisy.points = 40;
    const StereoPair sp = makePair(noisy, kSeed, 7);
    EXPECT_EQ(std::count(sp.inlier.begin(), sp.inlier.end(), 0), 12);
    EXPECT_NE(makePair(noisy, kSeed, 7).x1, makePair(noisy, kSeed + 1, 7).x1);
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

double maxAngleDifference(const rs::RelativeOrientation& o, const std::vector<double>& ref)
{
    Eigen::Matrix<double, 5, 1> r;
    for (int k = 0; k < 5; ++k)
        r[k] = ref.at(k);
    return angleDifference(o, r);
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

// ================================================================================================
// relativeOrientation: noise-free pairs
// ================================================================================================

TEST(RelativeOrientation, NoiseFreeRecoversTheTruth)
{
    noteSanitizer();
    for (Scene scene : {Scene::Volume, Scene::Flat, Scene::NearPlanar, Scene::Paper})
        for (int points : {12, 20, 50})
        {
            PairOptions o;
            o.scene = scene;
            o.points = points;
            o.maxAngleDeg = scene == Scene::Paper ? 3.0 : 30.0;
            double worstAngle = 0.0, worstBase = 0.0;
            int single = 0;
            const int count = trials(150);
            for (int i = 0; i < count; ++i)
            {
                const StereoPair sp = makePair(o, kSeed + 10, static_cast<std::uint64_t>(i));
                const std::vector<rs::RelativeOrientation> sols = ours(sp);
                ASSERT_FALSE(sols.empty()) << sp.describe();
                const double da = angleDifference(sols[0], sp.angles);
                const double db = baseDirectionDifference(sols[0], sp.base);
                EXPECT_LT(da, 1e-9) << sp.describe();
                EXPECT_LT(db, 1e-9) << sp.describe();
                EXPECT_EQ(sols[0].pointsInFront, points);
                EXPECT_EQ(sols[0].rankDeficiency, 0) << sp.describe();
                worstAngle = std::max(worstAngle, da);
                worstBase = std::max(worstBase, db);
                single += sols.size() == 1 ? 1 : 0;
            }
            std::cout << "[ stats    ] noise-free " << sceneName(scene) << ", " << points
                      << " points: worst angle error " << worstAngle << " rad, worst base "
                      << worstBase << ", a single solution in " << single << "/" << count
                      << std::endl;
        }
}

TEST(RelativeOrientation, OptionsInputFormsAndLayouts)
{
    PairOptions o;
    o.points = 16;
    const StereoPair sp = makePair(o, kSeed + 11, 3);
    const std::vector<cv::Point2d> p1 = sp.pixels1(), p2 = sp.pixels2();
    // Every option still reaches the truth on noise-free data.
    for (int variant = 0; variant < 5; ++variant)
    {
        rs::RelativeOrientationParams p;
        p.hartleyNormalization = variant != 1;
        p.svd = variant != 2;
        p.residual =
            variant == 3 ? rs::RELATIVE_RESIDUAL_Y_PARALLAX : rs::RELATIVE_RESIDUAL_SAMPSON;
        p.yParallaxThreshold = variant == 4 ? 1e-6 : 0.0;  // smallest eigenvector only
        const std::vector<rs::RelativeOrientation> sols = ours(sp, p);
        ASSERT_FALSE(sols.empty()) << variant;
        EXPECT_LT(angleDifference(sols[0], sp.angles), 1e-9) << variant;
        if (variant == 4)
        {
            EXPECT_EQ(sols[0].candidates, 1);
        }
    }
    // Without refinement the solutions are the canonicalised closed-form approximations.
    rs::RelativeOrientationParams noRefine;
    noRefine.refine = false;
    const std::vector<rs::RelativeOrientation> approx = ours(sp, noRefine);
    ASSERT_FALSE(approx.empty());
    EXPECT_LT(angleDifference(approx[0], sp.angles), 1e-9);

    // Layouts and depths: vector<Point2d/2f>, Nx2, 1xN and Nx1 2-channel, CV_32F, a non-continuous
    // ROI; the photogrammetric form in mm; normalised coordinates through identity matrices.
    std::vector<cv::Point2f> f1(p1.begin(), p1.end()), f2(p2.begin(), p2.end());
    cv::Mat nx2 = cv::Mat(p1).reshape(1).clone(), nx2b = cv::Mat(p2).reshape(1).clone();
    cv::Mat row1 = cv::Mat(p1).reshape(2, 1).clone(), row2 = cv::Mat(p2).reshape(2, 1).clone();
    cv::Mat wide1(16, 4, CV_64F, cv::Scalar(0)), wide2(16, 4, CV_64F, cv::Scalar(0));
    nx2.copyTo(wide1.colRange(1, 3));
    nx2b.copyTo(wide2.colRange(1, 3));
    const cv::Mat roi1 = wide1.colRange(1, 3), roi2 = wide2.colRange(1, 3);
    ASSERT_FALSE(roi1.isContinuous());
    std::vector<rs::RelativeOrientation> sols;
    auto check = [&](cv::InputArray a, cv::InputArray b, double tol, const char* what) {
        sols.clear();
        ASSERT_GE(rs::relativeOrientation(a, b, sp.K(), cv::noArray(), sp.K(), cv::noArray(), sols),
                  1)
            << what;
        EXPECT_LT(angleDifference(sols[0], sp.angles), tol) << what;
    };
    check(p1, p2, 1e-9, "vector<Point2d>");
    check(f1, f2, 2e-6, "vector<Point2f>");
    check(nx2, nx2b, 1e-9, "Nx2 CV_64F");
    check(row1, row2, 1e-9, "1xN CV_64FC2");
    check(cv::Mat(p1), cv::Mat(p2), 1e-9, "Nx1 CV_64FC2");
    check(roi1, roi2, 1e-9, "non-continuous Nx2");
    cv::Mat n32, n32b;
    nx2.convertTo(n32, CV_32F);
    nx2b.convertTo(n32b, CV_32F);
    check(n32, n32b, 2e-6, "Nx2 CV_32F");
    // Different cameras: image 2 re-expressed with another camera matrix.
    const cv::Matx33d K2(3000, 0, 1000, 0, 3100, 800, 0, 0, 1);
    std::vector<cv::Point2d> q2;
    for (const cv::Point2d& p : p2)
        q2.emplace_back(K2(0, 2) + K2(0, 0) * (p.x - sp.K()(0, 2)) / sp.f(),
                        K2(1, 2) + K2(1, 1) * (p.y - sp.K()(1, 2)) / sp.f());
    sols.clear();
    ASSERT_GE(rs::relativeOrientation(p1, q2, sp.K(), cv::noArray(), K2, cv::noArray(), sols), 1);
    EXPECT_LT(angleDifference(sols[0], sp.angles), 1e-9);
    // Normalised coordinates: identity camera matrices.
    std::vector<cv::Point2d> n1, n2;
    for (int i = 0; i < sp.size(); ++i)
    {
        n1.emplace_back(sp.x1[i].x() / sp.c(), -sp.x1[i].y() / sp.c());
        n2.emplace_back(sp.x2[i].x() / sp.c(), -sp.x2[i].y() / sp.c());
    }
    sols.clear();
    ASSERT_GE(rs::relativeOrientation(n1, n2, cv::Matx33d::eye(), cv::noArray(), cv::Matx33d::eye(),
                                      cv::noArray(), sols),
              1);
    EXPECT_LT(angleDifference(sols[0], sp.angles), 1e-9);
    // Photogrammetric form (mm, y up, c).
    rs::RelativeOrientationReport report;
    sols.clear();
    ASSERT_GE(rs::relativeOrientationPhotogrammetric(sp.mm1(), sp.mm2(), sp.c(), sols,
                                                     rs::RelativeOrientationParams(), report),
              1);
    EXPECT_LT(angleDifference(sols[0], sp.angles), 1e-9);
    // The report: nine ascending eigenvalues, Th of eq. 12, approximations linked to solutions.
    ASSERT_EQ(report.eigenvalues.size(), 9u);
    for (size_t k = 1; k < 9; ++k)
        EXPECT_LE(report.eigenvalues[k - 1], report.eigenvalues[k]);
    const double thDy = 2.0 / 45.0 * sp.c();
    EXPECT_NEAR(report.threshold, 0.5 * thDy * thDy * sp.size() * sp.c() * sp.c(),
                1e-9 * report.threshold);
    ASSERT_EQ(report.approximations.size(), report.approximationSolution.size());
    ASSERT_FALSE(report.approximations.empty());
    for (size_t k = 0; k < report.approximations.size(); ++k)
    {
        EXPECT_LT(report.approximationSolution[k], static_cast<int>(sols.size()));
        EXPECT_EQ(report.approximations[k].approximation.size(), 5u);
    }
    EXPECT_EQ(sols[0].eigenvectorIndex, 0);
    EXPECT_NEAR(sols[0].eigenvalue, report.eigenvalues[0], 1e-30 + 1e-12 * report.eigenvalues[8]);
    // With lens distortion: distorted pixels and the coefficients give the same orientation.
    const cv::Vec<double, 5> dist(-0.08, 0.02, 1e-4, -2e-4, 0.0);
    std::vector<cv::Point3d> rays1, rays2;
    for (int i = 0; i < sp.size(); ++i)
    {
        rays1.emplace_back(sp.x1[i].x() / sp.c(), -sp.x1[i].y() / sp.c(), 1.0);
        rays2.emplace_back(sp.x2[i].x() / sp.c(), -sp.x2[i].y() / sp.c(), 1.0);
    }
    std::vector<cv::Point2d> d1, d2;
    cv::projectPoints(rays1, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), sp.K(), dist, d1);
    cv::projectPoints(rays2, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), sp.K(), dist, d2);
    sols.clear();
    ASSERT_GE(rs::relativeOrientation(d1, d2, sp.K(), dist, sp.K(), dist, sols), 1);
    EXPECT_LT(angleDifference(sols[0], sp.angles), 1e-6);
}

TEST(RelativeOrientation, BadInputThrowsOrReturnsEmpty)
{
    PairOptions o;
    o.points = 12;
    const StereoPair sp = makePair(o, kSeed + 12, 0);
    const std::vector<cv::Point2d> p1 = sp.pixels1(), p2 = sp.pixels2();
    const cv::Matx33d K = sp.K();
    std::vector<rs::RelativeOrientation> sols;
    auto code = [&](cv::InputArray a, cv::InputArray b, cv::InputArray K1, cv::InputArray K2,
                    const rs::RelativeOrientationParams& p = rs::RelativeOrientationParams()) {
        try
        {
            rs::relativeOrientation(a, b, K1, cv::noArray(), K2, cv::noArray(), sols, p);
        }
        catch (const cv::Exception& e)
        {
            EXPECT_FALSE(e.err.empty());
            return e.code;
        }
        return 0;
    };
    const std::vector<cv::Point2d> seven1(p1.begin(), p1.begin() + 7),
        seven2(p2.begin(), p2.begin() + 7);
    EXPECT_EQ(code(seven1, seven2, K, K), cv::Error::StsBadSize);
    EXPECT_EQ(code(p1, seven2, K, K), cv::Error::StsBadSize);
    std::vector<cv::Point2d> nan1 = p1;
    nan1[3].x = std::nan("");
    EXPECT_EQ(code(nan1, p2, K, K), cv::Error::StsBadArg);
    const std::vector<cv::Point2d> same(12, cv::Point2d(100, 200));
    EXPECT_EQ(code(same, p2, K, K), cv::Error::StsBadArg);
    EXPECT_EQ(code(p1, same, K, K), cv::Error::StsBadArg);
    EXPECT_EQ(code(p1, p1, K, K), cv::Error::StsBadArg);  // zero base: identical images
    // A pure rotation (no parallax) is a zero base too.
    std::vector<cv::Point2d> rotated;
    const Eigen::Matrix3d Rz =
        Eigen::AngleAxisd(0.1, Eigen::Vector3d(0.2, 0.5, 1).normalized()).toRotationMatrix();
    for (const cv::Point2d& p : p1)
    {
        const Eigen::Vector3d r =
            Rz * Eigen::Vector3d((p.x - K(0, 2)) / K(0, 0), (p.y - K(1, 2)) / K(1, 1), 1);
        rotated.emplace_back(K(0, 2) + K(0, 0) * r.x() / r.z(), K(1, 2) + K(1, 1) * r.y() / r.z());
    }
    EXPECT_EQ(code(p1, rotated, K, K), cv::Error::StsBadArg);
    EXPECT_EQ(code(p1, p2, cv::Matx33d(0, 0, 0, 0, 1, 0, 0, 0, 1), K), cv::Error::StsBadArg);
    EXPECT_EQ(code(p1, p2, cv::Mat::eye(2, 2, CV_64F), K), cv::Error::StsBadSize);
    cv::Mat bytes(12, 2, CV_8U, cv::Scalar(3));
    EXPECT_EQ(code(bytes, p2, K, K), cv::Error::StsUnsupportedFormat);
    EXPECT_EQ(code(cv::Mat(12, 3, CV_64F, cv::Scalar(1)), p2, K, K), cv::Error::StsBadSize);
    rs::RelativeOrientationParams bad;
    bad.maxIterations = 0;
    EXPECT_EQ(code(p1, p2, K, K, bad), cv::Error::StsBadArg);
    bad = rs::RelativeOrientationParams();
    bad.residual = 7;
    EXPECT_EQ(code(p1, p2, K, K, bad), cv::Error::StsBadArg);
    bad = rs::RelativeOrientationParams();
    bad.consistencyTolerance = 0.0;
    EXPECT_EQ(code(p1, p2, K, K, bad), cv::Error::StsBadArg);
    bad = rs::RelativeOrientationParams();
    bad.selection = 3;
    EXPECT_EQ(code(p1, p2, K, K, bad), cv::Error::StsBadArg);
    EXPECT_EQ(code(p1, p2, K, K), 0);
    rs::RelativeOrientationReport report;
    EXPECT_THROW(rs::relativeOrientationPhotogrammetric(sp.mm1(), sp.mm2(), 0.0, sols,
                                                        rs::RelativeOrientationParams(), report),
                 cv::Exception);
    // The RANSAC version: the same input errors throw; a zero base returns false, outputs empty.
    cv::Mat R = cv::Mat::ones(3, 3, CV_64F), t = cv::Mat::ones(3, 1, CV_64F);
    std::vector<int> inliers{1, 2, 3};
    rs::RelativeOrientation ro;
    EXPECT_THROW(
        rs::findRelativeOrientation(seven1, seven2, K, cv::noArray(), K, cv::noArray(), R, t, ro),
        cv::Exception);
    EXPECT_THROW(
        rs::findRelativeOrientation(nan1, p2, K, cv::noArray(), K, cv::noArray(), R, t, ro),
        cv::Exception);
    rs::RansacParams badRansac;
    badRansac.threshold = -1;
    EXPECT_THROW(rs::findRelativeOrientation(p1, p2, K, cv::noArray(), K, cv::noArray(), R, t, ro,
                                             inliers, badRansac),
                 cv::Exception);
    rs::RansacReport zeroBase;
    EXPECT_FALSE(rs::findRelativeOrientation(p1, rotated, K, cv::noArray(), K, cv::noArray(), R, t,
                                             ro, inliers, rs::RansacParams(),
                                             rs::RelativeOrientationParams(), zeroBase));
    EXPECT_EQ(zeroBase.stopReason, rs::RANSAC_STOP_ZERO_BASE);  // says why
    EXPECT_TRUE(R.empty());
    EXPECT_TRUE(t.empty());
    EXPECT_TRUE(inliers.empty());
    // Fixed-size outputs cannot be emptied: they are left as they were, nothing throws.
    cv::Matx33d Rx = cv::Matx33d::eye() * 2.0;
    cv::Vec3d tx(7, 8, 9);
    EXPECT_FALSE(
        rs::findRelativeOrientation(p1, rotated, K, cv::noArray(), K, cv::noArray(), Rx, tx, ro));
    EXPECT_EQ(Rx(0, 0), 2.0);
    EXPECT_EQ(tx[2], 9.0);
    ASSERT_TRUE(
        rs::findRelativeOrientation(p1, p2, K, cv::noArray(), K, cv::noArray(), Rx, tx, ro));
    EXPECT_NEAR(cv::norm(tx), 1.0, 1e-12);
}

// ================================================================================================
// The paper's selection rule and its hole; candidates other than the smallest eigenvalue
// ================================================================================================

TEST(RelativeOrientation, PaperSelectionHoleIsClosedByCheirality)
{
    // Noise-free 12-20-point pairs. The paper's rule (lowest residual, B from the model Z)
    // sometimes returns a model turned by 180 degrees with the same zero residual; the
    // cheirality selection must never.
    rs::RelativeOrientationParams paper;
    paper.selection = rs::RELATIVE_SELECT_PAPER;
    for (Scene scene : {Scene::Paper, Scene::Volume})
        for (int points : {12, 16, 20})
        {
            PairOptions o;
            o.scene = scene;
            o.points = points;
            o.maxAngleDeg = scene == Scene::Paper ? 3.0 : 30.0;
            int holes = 0, halfTurns = 0;
            const int count = trials(400);
            for (int i = 0; i < count; ++i)
            {
                const StereoPair sp = makePair(o, kSeed + 20, static_cast<std::uint64_t>(i));
                const std::vector<rs::RelativeOrientation> fixed = ours(sp);
                ASSERT_FALSE(fixed.empty());
                EXPECT_LT(angleDifference(fixed[0], sp.angles), 1e-9) << sp.describe();
                const std::vector<rs::RelativeOrientation> literal = ours(sp, paper);
                ASSERT_FALSE(literal.empty());
                if (angleDifference(literal[0], sp.angles) < 1e-9)
                    continue;
                ++holes;
                // What the hole returns: a zero residual, the rotation or the base turned by pi.
                const Errors e = errorsOf(sp, poseOf(literal[0]));
                const bool halfTurn =
                    std::abs(e.rotation - M_PI) < 1e-6 || std::abs(e.base - M_PI) < 1e-6;
                halfTurns += halfTurn ? 1 : 0;
                EXPECT_LT(literal[0].rmsError, 1e-9);
                EXPECT_LT(literal[0].pointsInFront, points);
            }
            std::cout << "[ stats    ] paper selection rule, noise-free " << sceneName(scene)
                      << ", " << points << " points: wrong in " << holes << "/" << count << " ("
                      << std::setprecision(3) << 100.0 * holes / count << " %, " << halfTurns
                      << " of them a half-turn of the rotation or the base), cheirality selection "
                         "wrong in 0"
                      << std::setprecision(6) << std::endl;
            ::testing::Test::RecordProperty(std::string("paper_rule_failures_") + sceneName(scene) +
                                                "_" + std::to_string(points),
                                            std::to_string(holes));
            if (scene == Scene::Volume)
            {
                EXPECT_GT(holes, 0) << "the test set must contain the hole";
            }
            EXPECT_EQ(halfTurns, holes);
        }
}

TEST(RelativeOrientation, RightCandidateIsNotTheSmallestEigenvalue)
{
    // With noise the smallest eigenvalue's eigenvector does not always lead to the answer (the
    // paper's 5.(1) picks the third). Flat 12-point pairs with 1 px: every candidate under Th
    // against the smallest eigenvector alone (a tiny Th_Dy).
    PairOptions o;
    o.scene = Scene::Flat;
    o.points = 12;
    o.noisePx = 1.0;
    rs::RelativeOrientationParams smallestOnly;
    smallestOnly.yParallaxThreshold = 1e-9;
    int all = 0, smallest = 0, rescued = 0, notSmallest = 0;
    // Not reduced under ASan: the cases are rare (about 1 %), and 600 pairs take 0.2 s in Release.
    const int count = 600;
    for (int i = 0; i < count; ++i)
    {
        const StereoPair sp = makePair(o, kSeed + 30, static_cast<std::uint64_t>(i));
        const std::vector<rs::RelativeOrientation> a = ours(sp), b = ours(sp, smallestOnly);
        const bool okA = !a.empty() && errorsOf(sp, poseOf(a[0])).success();
        const bool okB = !b.empty() && errorsOf(sp, poseOf(b[0])).success();
        all += okA;
        smallest += okB;
        if (okA && a[0].eigenvectorIndex > 0)
        {
            ++notSmallest;  // solved from the k-th eigenvector, k > 0, none of eigenvector 0's
            EXPECT_GE(a[0].candidates, a[0].eigenvectorIndex + 1);
        }
        rescued += okA && !okB;
    }
    std::cout << "[ stats    ] Flat, 12 points, 1 px: all candidates under Th " << all << "/"
              << count << ", smallest eigenvector only " << smallest << "/" << count
              << "; solved from an "
              << "eigenvector other than the smallest in " << notSmallest << " pairs, " << rescued
              << " pairs solved only with every candidate" << std::endl;
    EXPECT_GT(notSmallest, 0) << "the test set must contain such cases";
    EXPECT_GT(rescued, 0);
    EXPECT_GE(all, smallest);
}

// ================================================================================================
// Noisy pairs against cv::findEssentialMat (5-point) + cv::recoverPose
// ================================================================================================

struct Comparison
{
    Tally ours, ransac, usac;
};

Comparison compare(const PairOptions& o, std::uint64_t seed, int count, bool withUsac)
{
    Comparison c;
    c.ours.name = "cv::resection::relativeOrientation";
    c.ransac.name = "findEssentialMat RANSAC";
    c.usac.name = "findEssentialMat USAC_ACCURATE";
    for (int i = 0; i < count; ++i)
    {
        const StereoPair sp = makePair(o, seed, static_cast<std::uint64_t>(i));
        auto t0 = std::chrono::steady_clock::now();
        const std::vector<rs::RelativeOrientation> sols = ours(sp);
        c.ours.seconds += secondsSince(t0);
        c.ours.add(sols.empty() ? Errors() : errorsOf(sp, poseOf(sols[0])));
        t0 = std::chrono::steady_clock::now();
        c.ransac.add(errorsOf(sp, opencv(sp, cv::RANSAC, 1.0, i)));
        c.ransac.seconds += secondsSince(t0);
        if (withUsac)
        {
            t0 = std::chrono::steady_clock::now();
            c.usac.add(errorsOf(sp, opencv(sp, cv::USAC_ACCURATE, 1.0, i)));
            c.usac.seconds += secondsSince(t0);
        }
    }
    return c;
}

std::string contextOf(const PairOptions& o)
{
    std::ostringstream os;
    os << sceneName(o.scene) << ", " << o.points << " points, " << o.noisePx << " px, angles +-"
       << o.maxAngleDeg << " deg";
    return os.str();
}

TEST(RelativeOrientation, NoisyPairsAtLeastAsGoodAsFivePoint)
{
    noteSanitizer();
    struct Config
    {
        Scene scene;
        int points;
        double maxAngle;
    };
    // The paper's weak configuration: 12 points, 50 % overlap, near-vertical (+-3 degrees).
    const Config configs[] = {{Scene::Volume, 12, 30.0},
                              {Scene::Volume, 20, 30.0},
                              {Scene::Flat, 12, 30.0},
                              {Scene::Flat, 20, 30.0},
                              {Scene::Paper, 12, 3.0}};
    for (double noise : {0.5, 1.0})
        for (const Config& cf : configs)
        {
            PairOptions o;
            o.scene = cf.scene;
            o.points = cf.points;
            o.maxAngleDeg = cf.maxAngle;
            o.noisePx = noise;
            const Comparison c = compare(o, kSeed + 40, trials(100), noise == 1.0);
            const std::string ctx = contextOf(o);
            printStats(ctx, c.ours);
            printStats(ctx, c.ransac);
            if (c.usac.count)
                printStats(ctx, c.usac);
            EXPECT_GE(c.ours.ok, c.ransac.ok) << ctx;
            EXPECT_LE(c.ours.medianRotation(), c.ransac.medianRotation()) << ctx;
            EXPECT_LE(c.ours.medianBase(), c.ransac.medianBase()) << ctx;
        }
}

TEST(RelativeOrientation, PlanarScenesClearResultAndAtLeastFivePoint)
{
    // Planar and near-planar scenes make the eight-point system rank-deficient: the answer must
    // be right at least as often as the 5-point's, and a wrong first answer must never come alone
    // and unflagged (several solutions, or rankDeficiency > 0).
    for (Scene scene : {Scene::Planar, Scene::NearPlanar})
        for (double noise : {0.0, 0.5, 1.0})
            for (int points : {12, 20})
            {
                PairOptions o;
                o.scene = scene;
                o.points = points;
                o.noisePx = noise;
                Tally our, five;
                our.name = "cv::resection::relativeOrientation";
                five.name = "findEssentialMat RANSAC";
                int anyCorrect = 0, flagged = 0, unflaggedWrong = 0, multiple = 0,
                    spanSolutions = 0;
                const int count = trials(100);
                for (int i = 0; i < count; ++i)
                {
                    const StereoPair sp = makePair(o, kSeed + 50, static_cast<std::uint64_t>(i));
                    const std::vector<rs::RelativeOrientation> sols = ours(sp);
                    const Errors e = sols.empty() ? Errors() : errorsOf(sp, poseOf(sols[0]));
                    our.add(e);
                    five.add(errorsOf(sp, opencv(sp, cv::RANSAC, 1.0, i)));
                    bool any = false;
                    for (const rs::RelativeOrientation& s : sols)
                        any = any || errorsOf(sp, poseOf(s)).success();
                    anyCorrect += any;
                    for (const rs::RelativeOrientation& s : sols)
                    {
                        // Solutions of the span search (-1) have no single eigenvector: their
                        // eigenvalue is their own Rayleigh quotient (eq. 9), finite.
                        EXPECT_GE(s.eigenvectorIndex, -1);
                        EXPECT_TRUE(std::isfinite(s.eigenvalue) && s.eigenvalue >= 0.0);
                        EXPECT_LT(s.eigenvectorIndex, s.candidates);
                    }
                    spanSolutions += !sols.empty() && sols[0].eigenvectorIndex == -1;
                    const bool flag = !sols.empty() && sols[0].rankDeficiency > 0;
                    flagged += flag;
                    multiple += sols.size() > 1;
                    if (!e.success() && sols.size() <= 1 && !flag)
                    {
                        ++unflaggedWrong;
                        ADD_FAILURE() << "a single unflagged wrong answer: " << sp.describe();
                    }
                }
                const std::string ctx = contextOf(o);
                printStats(ctx, our);
                printStats(ctx, five);
                std::cout << "[ stats    ] " << ctx << ": true solution among ours " << anyCorrect
                          << "/" << count << ", rankDeficiency > 0 in " << flagged
                          << ", several solutions in " << multiple << ", unflagged single wrong "
                          << unflaggedWrong << ", best solution from the span search in "
                          << spanSolutions << std::endl;
                EXPECT_GE(our.ok, five.ok) << ctx;
                if (scene == Scene::Planar && noise == 0.0)
                {
                    EXPECT_EQ(anyCorrect, count) << "noise-free: the truth is always returned";
                    EXPECT_EQ(flagged, count) << "an exactly planar scene is always flagged";
                }
            }
}

// ================================================================================================
// findRelativeOrientation (RANSAC)
// ================================================================================================

TEST(RelativeRansac, OutliersAtLeastAsFindEssentialMat)
{
    // Volume pairs, 100 points, 0.5 px, threshold 1 px. An all-inlier sample of 8 at 60 %
    // outliers has probability C(40, 8) / C(100, 8) = 3.5e-4 (the engine's stopping rule uses it;
    // 0.4^8 = 6.6e-4 would be sampling with replacement), so 0.999 asks for 19,700 samples and the
    // default cap of 10,000 misses a clean sample in ~3 % of the runs; at 60 %
    // every method also runs with confidence 0.99999 and at most 30,000 samples, and that is the
    // comparison asserted; the defaults (ours 0.999 / 10,000, findEssentialMat 0.999 / 1,000) are
    // printed.
    noteSanitizer();
    struct Setting
    {
        double outliers, confidence;
        int oursIterations, cvIterations, trials;
        bool peers, asserted;
    };
    const Setting settings[] = {{0.3, 0.999, 10000, 1000, 30, true, true},
                                {0.6, 0.999, 10000, 1000, 15, false, false},
                                {0.6, 0.99999, 30000, 30000, 15, true, true}};
    for (const Setting& st : settings)
    {
        PairOptions o;
        o.points = 100;
        o.noisePx = 0.5;
        o.outlierFraction = st.outliers;
        const double threshold = 1.0;
        Tally our, ransac, usac;
        our.name = "cv::resection::findRelativeOrientation";
        ransac.name = "findEssentialMat RANSAC";
        usac.name = "findEssentialMat USAC_DEFAULT";
        int truePositives = 0, falsePositives = 0, inlierTotal = 0;
        long long iterations = 0;
        const int count = trials(st.trials);
        for (int i = 0; i < count; ++i)
        {
            const StereoPair sp = makePair(o, kSeed + 60, static_cast<std::uint64_t>(i));
            rs::RansacParams params;
            params.threshold = threshold;
            params.seed = i;
            params.confidence = st.confidence;
            params.maxIterations = st.oursIterations;
            cv::Mat R, t;
            std::vector<int> inliers;
            rs::RelativeOrientation ro;
            rs::RansacReport report;
            auto t0 = std::chrono::steady_clock::now();
            const bool ok = rs::findRelativeOrientation(
                sp.pixels1(), sp.pixels2(), sp.K(), cv::noArray(), sp.K(), cv::noArray(), R, t, ro,
                inliers, params, rs::RelativeOrientationParams(), report);
            our.seconds += secondsSince(t0);
            our.add(ok ? errorsOf(sp, poseOf(R, t)) : Errors());
            iterations += report.iterations;
            for (int k : inliers)
                (sp.inlier[k] ? truePositives : falsePositives) += 1;
            inlierTotal += static_cast<int>(std::count(sp.inlier.begin(), sp.inlier.end(), 1));
            if (!st.peers)
                continue;
            t0 = std::chrono::steady_clock::now();
            ransac.add(
                errorsOf(sp, opencv(sp, cv::RANSAC, threshold, i, st.confidence, st.cvIterations)));
            ransac.seconds += secondsSince(t0);
            t0 = std::chrono::steady_clock::now();
            usac.add(errorsOf(
                sp, opencv(sp, cv::USAC_DEFAULT, threshold, i, st.confidence, st.cvIterations)));
            usac.seconds += secondsSince(t0);
        }
        std::ostringstream ctx;
        ctx << "Volume, 100 points, 0.5 px, " << 100 * st.outliers << " % outliers, threshold "
            << threshold << " px, confidence " << st.confidence << ", max samples "
            << st.oursIterations << " (ours) / " << st.cvIterations << " (findEssentialMat)";
        printStats(ctx.str(), our);
        if (st.peers)
        {
            printStats(ctx.str(), ransac);
            printStats(ctx.str(), usac);
        }
        std::cout << "[ stats    ] " << ctx.str() << ": ours kept " << truePositives << " of "
                  << inlierTotal << " true inliers, accepted " << falsePositives << " outliers, "
                  << iterations / std::max(1, count) << " samples per run" << std::endl;
        if (st.asserted)
        {
            EXPECT_GE(our.ok, ransac.ok) << ctx.str();
            EXPECT_GE(our.ok, usac.ok) << ctx.str();
        }
    }
}

TEST(RelativeRansac, DeterministicWithASeedAndConsistentOutputs)
{
    PairOptions o;
    o.points = 80;
    o.noisePx = 0.5;
    o.outlierFraction = 0.3;
    const StereoPair sp = makePair(o, kSeed + 70, 1);
    auto run = [&](std::int64_t seed, cv::Mat& R, cv::Mat& t, cv::Mat& inliers,
                   rs::RelativeOrientation& ro, rs::RansacReport& report) {
        rs::RansacParams params;
        params.seed = seed;
        params.threshold = 1.5;
        return rs::findRelativeOrientation(sp.pixels1(), sp.pixels2(), sp.K(), cv::noArray(),
                                           sp.K(), cv::noArray(), R, t, ro, inliers, params,
                                           rs::RelativeOrientationParams(), report);
    };
    cv::Mat R1, t1, i1, R2, t2, i2, R3, t3, i3;
    rs::RelativeOrientation o1, o2, o3;
    rs::RansacReport r1, r2, r3;
    ASSERT_TRUE(run(42, R1, t1, i1, o1, r1));
    ASSERT_TRUE(run(42, R2, t2, i2, o2, r2));
    ASSERT_TRUE(run(7, R3, t3, i3, o3, r3));
    EXPECT_EQ(cv::norm(R1, R2, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(t1, t2, cv::NORM_INF), 0.0);
    ASSERT_EQ(i1.total(), i2.total());
    EXPECT_EQ(cv::norm(i1, i2, cv::NORM_INF), 0.0);
    EXPECT_EQ(r1.iterations, r2.iterations);
    EXPECT_EQ(o1.phi1, o2.phi1);
    // Another seed: another run, the same answer within the noise.
    EXPECT_TRUE(errorsOf(sp, poseOf(R3, t3)).success());
    EXPECT_LT(rotationAngleBetween(poseOf(R1, t1).R, poseOf(R3, t3).R), 0.2 * kDeg);
    // Outputs agree with each other: Mx1 CV_32S ascending inliers, the report, the orientation.
    EXPECT_EQ(i1.type(), CV_32S);
    EXPECT_EQ(i1.cols, 1);
    EXPECT_EQ(r1.inlierCount, static_cast<int>(i1.total()));
    EXPECT_TRUE(r1.success);
    EXPECT_EQ(o1.pointsInFront, r1.inlierCount);
    EXPECT_NEAR(o1.rmsError, r1.rmsError, 1e-12);
    EXPECT_GT(r1.iterations, 0);
    for (int k = 1; k < static_cast<int>(i1.total()); ++k)
        EXPECT_LT(i1.at<int>(k - 1), i1.at<int>(k));
    const Pose fromAngles = poseOf(o1), fromRt = poseOf(R1, t1);
    EXPECT_LT(rotationAngleBetween(fromAngles.R, fromRt.R), 1e-12);
    EXPECT_LT((fromAngles.t - fromRt.t).norm(), 1e-12);
    // CV_32F outputs when the caller fixes the type.
    cv::Mat_<float> Rf, tf;
    rs::RelativeOrientation of;
    ASSERT_TRUE(rs::findRelativeOrientation(sp.pixels1(), sp.pixels2(), sp.K(), cv::noArray(),
                                            sp.K(), cv::noArray(), Rf, tf, of));
    EXPECT_EQ(Rf.type(), CV_32F);
    EXPECT_EQ(tf.rows, 3);
}

// ---- what the report says: the eigenvalues of X^T X ---------------------------------------------

// The eigenvalues of X^T X (eq. 9) of the rays (x, y, -c), ascending, computed here on the raw X
// (no normalisation, no SVD): one row u1 (x) u2 per correspondence (eq. 3).
std::vector<double> normalMatrixEigenvalues(const StereoPair& sp)
{
    Eigen::Matrix<double, 9, 9> XtX = Eigen::Matrix<double, 9, 9>::Zero();
    for (int i = 0; i < sp.size(); ++i)
    {
        const Eigen::Vector3d u1(sp.x1[i].x(), sp.x1[i].y(), -sp.c());
        const Eigen::Vector3d u2(sp.x2[i].x(), sp.x2[i].y(), -sp.c());
        Eigen::Matrix<double, 9, 1> row;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                row[3 * a + b] = u1[a] * u2[b];
        XtX += row * row.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> es(XtX);
    const Eigen::Matrix<double, 9, 1> ev = es.eigenvalues();
    return std::vector<double>(ev.data(), ev.data() + 9);
}

TEST(RelativeReport, EigenvaluesAreThoseOfXtXWithAndWithoutHartley)
{
    // RelativeOrientationReport::eigenvalues are the eigenvalues of X^T X in image units^4, also
    // with Hartley normalisation (whose candidate vectors, mapped back, are not eigenvectors of
    // X^T X: their Rayleigh quotients differ from the eigenvalues by up to a factor 8 here).
    // Tolerance: both sides are backward stable, so each eigenvalue is within a few eps times
    // lambda_max of the exact one (the library's SVD of X is better still); 1e-12 lambda_max is
    // 4500 eps, and the 1e-9 relative part covers the rest. The Rayleigh quotients miss by far
    // more.
    for (Scene scene : {Scene::Volume, Scene::Flat, Scene::Planar})
        for (double noise : {0.0, 0.5})
            for (int points : {12, 50})
            {
                PairOptions o;
                o.scene = scene;
                o.points = points;
                o.noisePx = noise;
                const StereoPair sp = makePair(o, kSeed + 120, 0);
                const std::vector<double> truth = normalMatrixEigenvalues(sp);
                for (bool hartley : {true, false})
                {
                    rs::RelativeOrientationParams p;
                    p.hartleyNormalization = hartley;
                    std::vector<rs::RelativeOrientation> sols;
                    rs::RelativeOrientationReport report;
                    rs::relativeOrientationPhotogrammetric(sp.mm1(), sp.mm2(), sp.c(), sols, p,
                                                           report);
                    ASSERT_EQ(report.eigenvalues.size(), 9u);
                    for (int k = 0; k < 9; ++k)
                        EXPECT_NEAR(report.eigenvalues[k], truth[k],
                                    1e-9 * truth[k] + 1e-12 * truth[8])
                            << "k = " << k << ", Hartley " << hartley << ", " << sp.describe();
                }
            }
}

// ---- scale-free: the unit of the object coordinates ---------------------------------------------

// The pair of `sp` with its object coordinates and base in another unit (times `unit`): the same
// rays, the image coordinates projected again (the noise and outliers of sp added back).
StereoPair inObjectUnit(const StereoPair& sp, double unit)
{
    StereoPair out = sp;
    const Eigen::Vector3d base = unit * Eigen::Vector3d::UnitX();
    for (int i = 0; i < sp.size(); ++i)
    {
        const Eigen::Vector3d P = unit * sp.model[i];
        Eigen::Vector2d p1, p2;
        const bool inFront = stereo::detail::project(sp.m.transpose() * P, sp.c(), p1) &&
                             stereo::detail::project(sp.n.transpose() * (P - base), sp.c(), p2);
        EXPECT_TRUE(inFront);
        out.model[i] = P;
        out.x1[i] = p1 + (sp.x1[i] - sp.x1True[i]);
        out.x2[i] = p2 + (sp.x2[i] - sp.x2True[i]);
    }
    return out;
}

TEST(RelativeOrientation, ObjectUnitsFromMillimetresToMegametresGiveTheSameAnswer)
{
    // Object coordinates and base in units from 1e-3 to 1e6 of the generated ones, image
    // coordinates as they are: the same success and the same angles (to 1e-9 rad, rounding of the
    // projection and of the refinement) for relativeOrientation and findRelativeOrientation.
    PairOptions o;
    o.points = 60;
    o.noisePx = 0.5;
    const StereoPair spClean = makePair(o, kSeed + 130, 2);
    o.outlierFraction = 0.3;
    const StereoPair sp = makePair(o, kSeed + 130, 2);
    std::vector<double> reference, referenceRansac;
    bool referenceFound = false;
    for (double unit : {1.0, 1e-3, 1e-1, 1e3, 1e6})
    {
        const StereoPair scaled = inObjectUnit(spClean, unit);
        const std::vector<rs::RelativeOrientation> sols = ours(scaled);
        ASSERT_FALSE(sols.empty()) << unit;
        const std::vector<double> angles = {sols[0].phi1, sols[0].kappa1, sols[0].omega2,
                                            sols[0].phi2, sols[0].kappa2};
        const StereoPair scaledOutliers = inObjectUnit(sp, unit);
        cv::Mat R, t;
        rs::RelativeOrientation ro;
        rs::RansacParams params;
        params.seed = 5;
        const bool found = rs::findRelativeOrientation(
            scaledOutliers.pixels1(), scaledOutliers.pixels2(), sp.K(), cv::noArray(), sp.K(),
            cv::noArray(), R, t, ro, cv::noArray(), params);
        const std::vector<double> anglesRansac = {ro.phi1, ro.kappa1, ro.omega2, ro.phi2,
                                                  ro.kappa2};
        if (unit == 1.0)
        {
            reference = angles;
            referenceRansac = anglesRansac;
            referenceFound = found;
            EXPECT_TRUE(found);
            EXPECT_TRUE(errorsOf(sp, poseOf(sols[0])).success());
            continue;
        }
        EXPECT_EQ(found, referenceFound) << unit;
        EXPECT_LT(maxAngleDifference(sols[0], reference), 1e-9) << unit;
        EXPECT_LT(maxAngleDifference(ro, referenceRansac), 1e-9) << unit;
    }
}

}  // namespace
