// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Absolute orientation (opencv2/resection/absolute_orientation.hpp, src/absolute_orientation_core.*): random
// similarities with known truth (noise-free: exact to ~1e-12), 3 points and coplanar sets (where
// the paper's eqs. 31-32 fail), a mirrored model (proper R + reflection flag), UTM-sized offsets
// with mm noise, weights, degenerate sets, bad input, 20 % blunders with the RANSAC variant, and
// the cross-check with cv::estimateAffine3D, Eigen::umeyama and OpenGV's threept_arun.
//
// Errors: rotation = angle of R R_true^T; scale = |s / s_true - 1|; translation = |t - t_true|
// divided by the RMS spread of the object points (a relative position error).
// Every comparison prints a "[ stats    ]" line.
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <gtest/gtest.h>

#include "expect_throws.hpp"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <opengv/point_cloud/PointCloudAdapter.hpp>
#include <opengv/point_cloud/methods.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "absolute_orientation_core.hpp"
#include "opencv2/resection/absolute_orientation.hpp"
#include "random.hpp"

namespace {

namespace rs = cv::resection;
namespace core = cv::resection::core;

constexpr std::uint64_t kSeed = 19930624u;

#if defined(__SANITIZE_ADDRESS__)
constexpr int kTrialDivisor = 4;
#else
constexpr int kTrialDivisor = 1;
#endif

int trials(int n) { return std::max(3, n / kTrialDivisor); }

void stats(const std::string& line) { std::cout << "[ stats    ] " << line << std::endl; }

std::string num(double v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}

// ---- random similarities ----------------------------------------------------------------------

class Random
{
public:
    explicit Random(std::uint64_t seed) : g_(seed) {}
    double uniform() { return static_cast<double>(g_.next() >> 11) * 0x1.0p-53; }  // [0, 1)
    double uniform(double a, double b) { return a + (b - a) * uniform(); }
    double normal()  // Box-Muller
    {
        const double u = 1.0 - uniform(), v = uniform();
        return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * v);
    }
    Eigen::Vector3d normal3() { return Eigen::Vector3d(normal(), normal(), normal()); }
    Eigen::Vector3d cube(double h)
    {
        return Eigen::Vector3d(uniform(-h, h), uniform(-h, h), uniform(-h, h));
    }
    Eigen::Matrix3d rotation()  // uniform on SO(3): a normalised Gaussian quaternion
    {
        Eigen::Quaterniond q(normal(), normal(), normal(), normal());
        return q.normalized().toRotationMatrix();
    }

private:
    core::SplitMix64 g_;
};

struct Problem
{
    std::vector<Eigen::Vector3d> model, object;
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
    double scale = 1.0;
    int count() const { return static_cast<int>(model.size()); }
};

struct ProblemOptions
{
    int points = 10;
    double noise = 0.0;      // object units, per coordinate
    bool planar = false;     // model points on a random plane
    double offset = 0.0;     // object points offset by about this much (UTM-like)
    double spread = 100.0;   // half-size of the object point cloud, object units
    bool unitScale = false;  // scale 1 (rigid)
};

Problem makeProblem(Random& rnd, const ProblemOptions& o)
{
    Problem p;
    p.R = rnd.rotation();
    p.scale = o.unitScale ? 1.0 : std::exp(rnd.uniform(std::log(0.01), std::log(100.0)));
    const Eigen::Vector3d offset = o.offset > 0.0
                                       ? Eigen::Vector3d(o.offset * 0.5, o.offset * 5.7, 300.0)
                                       : Eigen::Vector3d::Zero();
    p.t = offset + rnd.cube(o.spread);
    const Eigen::Matrix3d plane = rnd.rotation();
    const double h = o.spread / p.scale;  // model half-size
    for (int i = 0; i < o.points; ++i)
    {
        Eigen::Vector3d m = rnd.cube(h) + rnd.cube(h);
        if (o.planar)
            m = plane * Eigen::Vector3d(m.x(), m.y(), 0.0) + Eigen::Vector3d(h, -h, 0.5 * h);
        p.model.push_back(m);
        p.object.push_back(p.scale * (p.R * m) + p.t + o.noise * rnd.normal3());
    }
    return p;
}

double rotationError(const Eigen::Matrix3d& R, const Eigen::Matrix3d& Rt)
{
    return Eigen::AngleAxisd(R * Rt.transpose()).angle();
}

double objectSpread(const Problem& p)
{
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& x : p.object)
        c += x - p.object[0];
    c = p.object[0] + c / p.count();
    double s = 0.0;
    for (const Eigen::Vector3d& x : p.object)
        s += (x - c).squaredNorm();
    return std::sqrt(s / p.count());
}

struct Errors
{
    double rotation = 0, scale = 0, translation = 0;
    void max(const Errors& e)
    {
        rotation = std::max(rotation, e.rotation);
        scale = std::max(scale, e.scale);
        translation = std::max(translation, e.translation);
    }
    std::string text() const
    {
        std::ostringstream s;
        s << "rotation " << rotation << " rad, scale " << scale << ", translation " << translation;
        return s.str();
    }
};

Errors errorsOf(const core::Similarity& s, const Problem& p)
{
    Errors e;
    e.rotation = rotationError(s.R, p.R);
    e.scale = std::abs(s.scale / p.scale - 1.0);
    e.translation = (s.t - p.t).norm() / objectSpread(p);
    return e;
}

core::Similarity fit(const Problem& p, core::ScaleMethod m = core::ScaleMethod::LeastSquares,
                     const double* w = nullptr, core::SimilarityDiagnostics* d = nullptr)
{
    core::Similarity s;
    EXPECT_TRUE(
        core::similarityFit(p.model.data(), p.object.data(), w, nullptr, p.count(), s, m, d));
    return s;
}

std::vector<cv::Point3d> cvPoints(const std::vector<Eigen::Vector3d>& v)
{
    std::vector<cv::Point3d> out;
    for (const Eigen::Vector3d& x : v)
        out.emplace_back(x.x(), x.y(), x.z());
    return out;
}

Eigen::Matrix3d toEigen(const cv::Matx33d& m)
{
    Eigen::Matrix3d e;
    cv::cv2eigen(m, e);
    return e;
}

// The paper's recipe literally: N of the centred sets, the object scaled by S of eq. 25 (eq. 26),
// U from eig(N^T N) (eq. 31), V = N U E^-1/2 (eq. 32), A = V U^T (eq. 30).
Eigen::Matrix3d paperRotation(const Problem& p)
{
    Eigen::Vector3d cm = Eigen::Vector3d::Zero(), co = Eigen::Vector3d::Zero();
    for (int i = 0; i < p.count(); ++i)
    {
        cm += p.model[i];
        co += p.object[i];
    }
    cm /= p.count();
    co /= p.count();
    double sm = 0, so = 0;
    for (int i = 0; i < p.count(); ++i)
    {
        sm += (p.model[i] - cm).squaredNorm();
        so += (p.object[i] - co).squaredNorm();
    }
    const double S = std::sqrt(so / sm);
    Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
    for (int i = 0; i < p.count(); ++i)
        N += ((p.object[i] - co) / S) * (p.model[i] - cm).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(N.transpose() * N);
    const Eigen::Matrix3d U = es.eigenvectors();
    const Eigen::Vector3d E = es.eigenvalues();
    const Eigen::Matrix3d V = N * U * E.cwiseSqrt().cwiseInverse().asDiagonal();
    return V * U.transpose();
}

bool properRotation(const Eigen::Matrix3d& R)
{
    return R.allFinite() && (R * R.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-12 &&
           std::abs(R.determinant() - 1.0) < 1e-12;
}

// ---- noise-free truth -------------------------------------------------------------------------

TEST(AbsoluteOrientation, NoiseFreeRandomSimilaritiesAreExact)
{
    Random rnd(kSeed);
    for (int n : {3, 4, 5, 10, 100})
    {
        Errors worst;
        for (int k = 0; k < trials(1000); ++k)
        {
            ProblemOptions o;
            o.points = n;
            const Problem p = makeProblem(rnd, o);
            const core::Similarity s = fit(p);
            ASSERT_TRUE(properRotation(s.R));
            EXPECT_FALSE(s.reflection);
            worst.max(errorsOf(s, p));
            EXPECT_LT(s.rms, 1e-11 * objectSpread(p));
        }
        stats("noise-free n = " + std::to_string(n) + ", scales 0.01-100: max " + worst.text());
        EXPECT_LT(worst.rotation, 1e-12);
        EXPECT_LT(worst.scale, 1e-12);
        EXPECT_LT(worst.translation, 1e-12);
    }
}

TEST(AbsoluteOrientation, ThreePointsWherePaperEquationsFail)
{
    Random rnd(kSeed + 1);
    int paperFailures = 0;
    Errors worst;
    const int count = trials(2000);
    for (int k = 0; k < count; ++k)
    {
        ProblemOptions o;
        o.points = 3;
        const Problem p = makeProblem(rnd, o);
        const core::Similarity s = fit(p);
        worst.max(errorsOf(s, p));
        EXPECT_FALSE(s.reflection);
        const Eigen::Matrix3d A = paperRotation(p);
        if (!A.allFinite() || !(rotationError(A, p.R) < 1e-6))
            ++paperFailures;
    }
    stats("3 points: ours max " + worst.text() + "; eqs. 29-32 literal: " +
          std::to_string(paperFailures) + " / " + std::to_string(count) + " not finite or wrong");
    EXPECT_LT(worst.rotation, 1e-12);
    EXPECT_LT(worst.scale, 1e-12);
    EXPECT_LT(worst.translation, 1e-12);
    EXPECT_GT(paperFailures, count / 2);  // the printed recipe is not usable for 3 points
}

TEST(AbsoluteOrientation, CoplanarSetsAreProperAndExact)
{
    Random rnd(kSeed + 2);
    int plainReflections = 0, total = 0;
    for (int n : {4, 6, 20, 200})
    {
        Errors worst;
        for (int k = 0; k < trials(500); ++k, ++total)
        {
            ProblemOptions o;
            o.points = n;
            o.planar = true;
            const Problem p = makeProblem(rnd, o);
            core::SimilarityDiagnostics d;
            const core::Similarity s = fit(p, core::ScaleMethod::LeastSquares, nullptr, &d);
            ASSERT_TRUE(properRotation(s.R));
            EXPECT_FALSE(s.reflection);
            worst.max(errorsOf(s, p));
            if (d.detVUt < 0.0)
                ++plainReflections;  // A = V U^T of eq. 30 would be a reflection here
        }
        stats("coplanar n = " + std::to_string(n) + ": max " + worst.text());
        EXPECT_LT(worst.rotation, 1e-12);
        EXPECT_LT(worst.scale, 1e-12);
        EXPECT_LT(worst.translation, 1e-12);
    }
    stats("coplanar: det(V U^T) = -1 (eq. 30 a reflection) in " + std::to_string(plainReflections) +
          " / " + std::to_string(total));
    EXPECT_GT(plainReflections, total / 5);
    EXPECT_LT(plainReflections, 4 * total / 5);
}

// ---- reflections ------------------------------------------------------------------------------

TEST(AbsoluteOrientation, MirroredModelIsFlaggedWithProperRotation)
{
    Random rnd(kSeed + 3);
    const Eigen::Matrix3d flip = Eigen::Vector3d(1, 1, -1).asDiagonal();
    for (double noise : {0.0, 0.01})
    {
        int flagged = 0, falseAlarms = 0;
        const int count = trials(500);
        for (int k = 0; k < count; ++k)
        {
            ProblemOptions o;
            o.points = 4 + k % 20;
            o.noise = noise;
            Problem p = makeProblem(rnd, o);
            const Problem clean = p;
            for (Eigen::Vector3d& m : p.model)
                m = flip * m;  // a left-handed model: object = s R F model' + t
            core::SimilarityDiagnostics d;
            const core::Similarity s = fit(p, core::ScaleMethod::LeastSquares, nullptr, &d);
            ASSERT_TRUE(properRotation(s.R));
            flagged += s.reflection;
            EXPECT_LT(d.reflectedRms, std::max(1e-10 * objectSpread(p), 3.0 * noise));
            EXPECT_GT(s.rms, 2.0 * d.reflectedRms);
            falseAlarms += fit(clean).reflection;
        }
        stats("mirrored model, noise " + num(noise) + ": flagged " + std::to_string(flagged) +
              " / " + std::to_string(count) + ", unmirrored flagged " +
              std::to_string(falseAlarms));
        EXPECT_EQ(flagged, count);
        EXPECT_EQ(falseAlarms, 0);
    }
}

TEST(AbsoluteOrientation, PublicReportShowsReflection)
{
    Random rnd(kSeed + 4);
    ProblemOptions o;
    o.points = 8;
    Problem p = makeProblem(rnd, o);
    for (Eigen::Vector3d& m : p.model)
        m.x() = -m.x();
    cv::Matx33d R;
    cv::Vec3d t;
    double scale = 0;
    rs::SimilarityReport report;
    ASSERT_TRUE(rs::estimateSimilarity3D(cvPoints(p.model), cvPoints(p.object), R, t, scale,
                                         cv::noArray(), rs::SIMILARITY_SCALE_LEAST_SQUARES,
                                         report));
    EXPECT_NEAR(cv::determinant(R), 1.0, 1e-12);
    EXPECT_TRUE(report.reflection);
    EXPECT_LT(report.reflectionRmsError, 1e-10 * objectSpread(p));
    EXPECT_GT(report.rmsError, 0.1 * objectSpread(p));
    ASSERT_EQ(report.residuals.size(), p.model.size());
}

// ---- noise, offsets, scale rules ----------------------------------------------------------------

TEST(AbsoluteOrientation, UtmOffsetsLoseNoPrecision)
{
    Random rnd(kSeed + 5);
    double worstR = 0, worstT = 0, worstRms = 0, worstTruth = 0, worstCv = 0, worstEigen = 0;
    const int count = trials(300);
    for (int k = 0; k < count; ++k)
    {
        ProblemOptions o;
        o.points = 4 + k % 30;
        o.noise = 0.001;  // 1 mm
        o.offset = 1e6;   // E ~ 5e5, N ~ 5.7e6
        o.spread = 500.0;
        const Problem p = makeProblem(rnd, o);
        // The same data shifted by an exactly representable offset near the points: the
        // differences object - offset are exact (Sterbenz), so the two fits must agree.
        const Eigen::Vector3d shift = p.object[0].array().round().matrix();
        Problem q = p;
        for (Eigen::Vector3d& x : q.object)
            x -= shift;
        const core::Similarity a = fit(p), b = fit(q);
        worstR = std::max(worstR, rotationError(a.R, b.R));
        worstT = std::max(worstT, (a.t - (b.t + shift)).norm());
        worstRms = std::max(worstRms, std::abs(a.rms - b.rms));
        // Against the truth: a few noise standard deviations over the lever arm.
        worstTruth = std::max(worstTruth, rotationError(a.R, p.R) * 500.0 / 0.001);
        EXPECT_LT(a.rms, 0.005);
        // The peers on the same data (reported, not asserted): their rotation error vs ours.
        double cvScale = 0;
        const cv::Mat T =
            cv::estimateAffine3D(cvPoints(p.model), cvPoints(p.object), &cvScale, true);
        if (T.rows == 3 && T.cols == 4)
        {
            Eigen::Matrix<double, 3, 4> Te;
            cv::cv2eigen(T, Te);
            worstCv = std::max(worstCv, rotationError(Te.leftCols<3>(), a.R));
        }
        Eigen::Matrix3Xd src(3, p.count()), dst(3, p.count());
        for (int i = 0; i < p.count(); ++i)
        {
            src.col(i) = p.model[i];
            dst.col(i) = p.object[i];
        }
        const Eigen::Matrix4d U = Eigen::umeyama(src, dst, true);
        worstEigen = std::max(
            worstEigen, rotationError(U.topLeftCorner<3, 3>() / U.block<3, 1>(0, 0).norm(), a.R));
    }
    stats("UTM offsets 1e6 m, 1 mm noise: offset vs shifted fit: rotation " + num(worstR) +
          " rad, translation " + num(worstT) + " m, rms " + num(worstRms) +
          " m; rotation error x lever / noise max " + num(worstTruth));
    EXPECT_LT(worstR, 1e-12);
    EXPECT_LT(worstT, 1e-8);
    EXPECT_LT(worstRms, 1e-10);
    EXPECT_LT(worstTruth, 10.0);
}

TEST(AbsoluteOrientation, ScaleRules)
{
    Random rnd(kSeed + 6);
    for (int k = 0; k < trials(300); ++k)
    {
        ProblemOptions o;
        o.points = 5 + k % 20;
        o.noise = 2.0;  // noisy: the rules differ
        const Problem p = makeProblem(rnd, o);
        const core::Similarity ls = fit(p), ratio = fit(p, core::ScaleMethod::RmsRatio);
        EXPECT_LE(ls.rms, ratio.rms * (1.0 + 1e-12));    // least squares is least squares
        EXPECT_LT(rotationError(ls.R, ratio.R), 1e-14);  // R does not depend on the scale
        // Eq. 25 is symmetric: fitting the other way gives the inverse scale.
        Problem back = p;
        std::swap(back.model, back.object);
        const core::Similarity inv = fit(back, core::ScaleMethod::RmsRatio);
        EXPECT_NEAR(inv.scale * ratio.scale, 1.0, 1e-12);
        const core::Similarity lsInv = fit(back);
        EXPECT_LT(lsInv.scale * ls.scale, 1.0);  // least squares shrinks both ways with noise
        // The least-squares scale minimises the residual: a small change of it increases rms.
        // The least-squares scale minimises the residual: another scale (with its best t, the
        // centroid condition) fits worse.
        Eigen::Vector3d cm = Eigen::Vector3d::Zero(), co = Eigen::Vector3d::Zero();
        for (int i = 0; i < p.count(); ++i)
        {
            cm += p.model[i];
            co += p.object[i];
        }
        for (double f : {1.0 - 1e-4, 1.0 + 1e-4})
        {
            core::Similarity s = ls;
            s.scale *= f;
            s.t = co / p.count() - s.scale * (s.R * (cm / p.count()));
            double sum = 0;
            for (int i = 0; i < p.count(); ++i)
                sum += core::squaredResidual(s, p.model[i], p.object[i]);
            EXPECT_GT(std::sqrt(sum / p.count()), ls.rms);
        }
    }
}

TEST(AbsoluteOrientation, WeightsActAsRepetitionAndDropPoints)
{
    Random rnd(kSeed + 7);
    for (int k = 0; k < trials(200); ++k)
    {
        ProblemOptions o;
        o.points = 6 + k % 10;
        o.noise = 0.5;
        const Problem p = makeProblem(rnd, o);
        std::vector<double> w(p.count());
        Problem repeated;
        for (int i = 0; i < p.count(); ++i)
        {
            w[i] = 1 + (i * 7 + k) % 4;  // integer weights = repeated points
            for (int r = 0; r < w[i]; ++r)
            {
                repeated.model.push_back(p.model[i]);
                repeated.object.push_back(p.object[i]);
            }
        }
        const core::Similarity a = fit(p, core::ScaleMethod::LeastSquares, w.data());
        const core::Similarity b = fit(repeated);
        EXPECT_LT(rotationError(a.R, b.R), 1e-12);
        EXPECT_NEAR(a.scale / b.scale, 1.0, 1e-12);
        EXPECT_LT((a.t - b.t).norm(), 1e-10 * objectSpread(p));
        EXPECT_NEAR(a.rms, b.rms, 1e-10 * objectSpread(p));
        // A zero weight drops a blunder: the rest (noise-free) fit exactly.
        ProblemOptions clean = o;
        clean.noise = 0.0;
        Problem q = makeProblem(rnd, clean);
        q.object[1] += Eigen::Vector3d(1e3, -2e3, 5e2);
        std::vector<double> w0(q.count(), 2.5);
        w0[1] = 0.0;
        const core::Similarity c = fit(q, core::ScaleMethod::LeastSquares, w0.data());
        EXPECT_LT(errorsOf(c, q).rotation, 1e-12);
        EXPECT_LT(c.rms, 1e-11 * objectSpread(q));
    }
    // The public API: std::vector<double> and Mat weights give the same answer as the core.
    const Problem p = makeProblem(rnd, ProblemOptions());
    std::vector<double> w(p.count());
    for (int i = 0; i < p.count(); ++i)
        w[i] = 0.5 + i;
    cv::Matx33d R1, R2;
    cv::Vec3d t1, t2;
    double s1 = 0, s2 = 0;
    ASSERT_TRUE(rs::estimateSimilarity3D(cvPoints(p.model), cvPoints(p.object), R1, t1, s1, w));
    ASSERT_TRUE(rs::estimateSimilarity3D(cvPoints(p.model), cvPoints(p.object), R2, t2, s2,
                                         cv::Mat(w).t()));
    const core::Similarity c = fit(p, core::ScaleMethod::LeastSquares, w.data());
    EXPECT_LT(rotationError(toEigen(R1), c.R), 1e-15);
    EXPECT_EQ(s1, c.scale);
    EXPECT_EQ(s1, s2);
}

TEST(AbsoluteOrientation, LayoutsAndDepths)
{
    Random rnd(kSeed + 8);
    ProblemOptions o;
    o.points = 12;
    const Problem p = makeProblem(rnd, o);
    cv::Mat model(p.count(), 3, CV_64F), object(p.count(), 3, CV_64F);
    for (int i = 0; i < p.count(); ++i)
        for (int c = 0; c < 3; ++c)
        {
            model.at<double>(i, c) = p.model[i][c];
            object.at<double>(i, c) = p.object[i][c];
        }
    cv::Matx33d R;
    cv::Vec3d t;
    double s = 0;
    ASSERT_TRUE(rs::estimateSimilarity3D(model, object, R, t, s));  // Nx3 1-channel
    EXPECT_LT(rotationError(toEigen(R), p.R), 1e-12);
    ASSERT_TRUE(rs::estimateSimilarity3D(model.reshape(3, 1), object.reshape(3, p.count()), R, t,
                                         s));  // 1xN and Nx1 3-channel
    EXPECT_LT(rotationError(toEigen(R), p.R), 1e-12);
    std::vector<cv::Point3f> mf, of;
    for (int i = 0; i < p.count(); ++i)
    {
        mf.emplace_back(static_cast<float>(p.model[i].x()), static_cast<float>(p.model[i].y()),
                        static_cast<float>(p.model[i].z()));
        of.emplace_back(static_cast<float>(p.object[i].x()), static_cast<float>(p.object[i].y()),
                        static_cast<float>(p.object[i].z()));
    }
    ASSERT_TRUE(rs::estimateSimilarity3D(mf, of, R, t, s));  // CV_32F: float rounding only
    EXPECT_LT(rotationError(toEigen(R), p.R), 1e-5);
    EXPECT_NEAR(s / p.scale, 1.0, 1e-5);
}

// ---- degenerate sets and bad input ------------------------------------------------------------

TEST(AbsoluteOrientation, DegenerateSetsReturnFalse)
{
    Random rnd(kSeed + 9);
    ProblemOptions o;
    o.points = 6;
    const Problem base = makeProblem(rnd, o);
    auto fails = [](const Problem& p, const double* w = nullptr) {
        core::Similarity s;
        s.scale = 42.0;
        const bool ok =
            core::similarityFit(p.model.data(), p.object.data(), w, nullptr, p.count(), s);
        if (!ok)
        {
            EXPECT_EQ(s.scale, 42.0);  // left as it was
        }
        return !ok;
    };
    Problem coincident = base;
    for (Eigen::Vector3d& m : coincident.model)
        m = Eigen::Vector3d(1e6, 2e6, 3.0);
    EXPECT_TRUE(fails(coincident));
    Problem coincidentObject = base;
    for (Eigen::Vector3d& x : coincidentObject.object)
        x = Eigen::Vector3d(5e5, 5.7e6, 300.0);
    EXPECT_TRUE(fails(coincidentObject));
    Problem line = base;  // collinear model, object on the image of the line plus noise
    const Eigen::Vector3d dir = rnd.normal3().normalized();
    for (int i = 0; i < line.count(); ++i)
    {
        line.model[i] = Eigen::Vector3d(1e6, 2e6, 0) + (10.0 * i - 3.3) * dir;
        line.object[i] = base.scale * (base.R * line.model[i]) + base.t + 0.01 * rnd.normal3();
    }
    EXPECT_TRUE(fails(line));
    Problem objectLine = base;  // collinear object points
    for (int i = 0; i < objectLine.count(); ++i)
        objectLine.object[i] = Eigen::Vector3d(1, 2, 3) + (0.7 * i * i) * dir;
    EXPECT_TRUE(fails(objectLine));
    Problem nearLine = line;  // 1e-3 off the line over 50: determined
    for (Eigen::Vector3d& m : nearLine.model)
        m += 1e-3 * rnd.normal3();
    EXPECT_FALSE(fails(nearLine));
    std::vector<double> two(base.count(), 0.0);  // two points of positive weight: a line
    two[0] = two[3] = 1.0;
    EXPECT_TRUE(fails(base, two.data()));
    std::vector<double> negative(base.count(), 1.0);
    negative[2] = -1.0;
    EXPECT_TRUE(fails(base, negative.data()));
    std::vector<double> zero(base.count(), 0.0);
    EXPECT_TRUE(fails(base, zero.data()));
    core::Similarity s;
    EXPECT_FALSE(
        core::similarityFit(base.model.data(), base.object.data(), nullptr, nullptr, 2, s));
    const int idx[3] = {0, 0, 0};  // repeated indices: coincident
    EXPECT_FALSE(core::similarityFit(base.model.data(), base.object.data(), nullptr, idx, 3, s));

    // The public API: false, R = I, t = 0, scale = 0, empty report.
    cv::Matx33d R(2, 0, 0, 0, 2, 0, 0, 0, 2);
    cv::Vec3d t(1, 2, 3);
    double scale = 7;
    rs::SimilarityReport report;
    report.rmsError = 5;
    EXPECT_FALSE(rs::estimateSimilarity3D(cvPoints(line.model), cvPoints(line.object), R, t, scale,
                                          cv::noArray(), rs::SIMILARITY_SCALE_LEAST_SQUARES,
                                          report));
    EXPECT_EQ(cv::norm(R - cv::Matx33d::eye()), 0.0);
    EXPECT_EQ(cv::norm(t), 0.0);
    EXPECT_EQ(scale, 0.0);
    EXPECT_EQ(report.rmsError, 0.0);
    EXPECT_TRUE(report.residuals.empty());
}

using resection_test::expectThrows;

TEST(AbsoluteOrientation, BadInputThrowsNamingArgumentAndValue)
{
    Random rnd(kSeed + 10);
    const Problem p = makeProblem(rnd, ProblemOptions());
    const std::vector<cv::Point3d> M = cvPoints(p.model), X = cvPoints(p.object);
    cv::Matx33d R;
    cv::Vec3d t;
    double s = 0;
    auto run = [&](cv::InputArray a, cv::InputArray b, cv::InputArray w = cv::noArray(),
                   int method = 0) { rs::estimateSimilarity3D(a, b, R, t, s, w, method); };
    expectThrows([&] { run(cv::Mat(10, 2, CV_64F, cv::Scalar(1)), X); }, cv::Error::StsBadSize,
                 "modelPoints is 10x2", "Nx2 model");
    expectThrows([&] { run(M, cv::Mat(10, 4, CV_64F, cv::Scalar(1))); }, cv::Error::StsBadSize,
                 "objectPoints is 10x4", "Nx4 object");
    std::vector<cv::Point3d> nine(X.begin(), X.end() - 1);
    expectThrows([&] { run(M, nine); }, cv::Error::StsBadSize,
                 "objectPoints has 9 points but "
                 "modelPoints has 10",
                 "n mismatch");
    std::vector<cv::Point3d> two(M.begin(), M.begin() + 2);
    expectThrows([&] { run(two, two); }, cv::Error::StsBadSize, "2 were given", "2 points");
    std::vector<cv::Point3d> nan = M;
    nan[4].y = std::nan("");
    expectThrows([&] { run(nan, X); }, cv::Error::StsBadArg,
                 "modelPoints: point 4 coordinate 1 = nan", "NaN");
    std::vector<cv::Point3d> inf = X;
    inf[7].z = HUGE_VAL;
    expectThrows([&] { run(M, inf); }, cv::Error::StsBadArg,
                 "objectPoints: point 7 coordinate 2 = inf", "Inf");
    expectThrows([&] { run(cv::Mat(10, 3, CV_32S, cv::Scalar(1)), X); },
                 cv::Error::StsUnsupportedFormat, "modelPoints has type CV_32SC1", "int points");
    std::vector<double> w(10, 1.0);
    w[2] = -1.0;
    expectThrows([&] { run(M, X, w); }, cv::Error::StsBadArg, "weights[2] = -1", "negative");
    w[2] = std::nan("");
    expectThrows([&] { run(M, X, w); }, cv::Error::StsBadArg, "weights[2] = nan", "NaN weight");
    std::vector<double> w9(9, 1.0);
    expectThrows([&] { run(M, X, w9); }, cv::Error::StsBadSize,
                 "weights has 9 values but modelPoints has 10", "weights mismatch");
    expectThrows([&] { run(M, X, std::vector<double>(10, 0.0)); }, cv::Error::StsBadArg,
                 "weights are all zero", "zero weights");
    expectThrows([&] { run(M, X, cv::Mat(10, 3, CV_64F, cv::Scalar(1))); }, cv::Error::StsBadSize,
                 "weights is 10x3", "weights matrix");
    expectThrows([&] { run(M, X, cv::noArray(), 7); }, cv::Error::StsBadArg, "scaleMethod = 7",
                 "scale method");
    rs::RansacParams bad;
    bad.threshold = -1;
    expectThrows([&] { rs::estimateSimilarity3DRansac(M, X, R, t, s, cv::noArray(), bad); },
                 cv::Error::StsBadArg, "params.threshold = -1", "threshold");
    bad = rs::RansacParams();
    bad.confidence = 1.5;
    expectThrows([&] { rs::estimateSimilarity3DRansac(M, X, R, t, s, cv::noArray(), bad); },
                 cv::Error::StsBadArg, "params.confidence = 1.5", "confidence");
    cv::Mat_<float> floatInliers;
    expectThrows([&] { rs::estimateSimilarity3DRansac(M, X, R, t, s, floatInliers); },
                 cv::Error::StsUnsupportedFormat, "inliers", "float inliers");
    expectThrows([&] { rs::estimateSimilarity3DRansac(M, nine, R, t, s); }, cv::Error::StsBadSize,
                 "objectPoints has 9 points", "RANSAC n mismatch");
}

// ---- RANSAC -----------------------------------------------------------------------------------

TEST(AbsoluteOrientationRansac, TwentyPercentBlundersRecovered)
{
    Random rnd(kSeed + 11);
    int exactSets = 0;
    double worstR = 0, worstT = 0;
    const int count = trials(100);
    for (int k = 0; k < count; ++k)
    {
        ProblemOptions o;
        o.points = 50 + k;
        o.noise = 0.001;
        o.offset = k % 2 ? 1e6 : 0.0;
        Problem p = makeProblem(rnd, o);
        std::vector<int> truth;
        for (int i = 0; i < p.count(); ++i)
        {
            if (i % 5 == 2)  // 20 % blunders, 1-100 m off
                p.object[i] += rnd.normal3().normalized() * std::exp(rnd.uniform(0.0, 4.6));
            else
                truth.push_back(i);
        }
        cv::Matx33d R;
        cv::Vec3d t;
        double s = 0;
        std::vector<int> inliers;
        rs::RansacParams params;
        params.threshold = 0.01;  // 10 sigma (per coordinate)
        params.seed = k;
        rs::SimilarityReport report;
        rs::RansacReport rr;
        ASSERT_TRUE(rs::estimateSimilarity3DRansac(cvPoints(p.model), cvPoints(p.object), R, t, s,
                                                   inliers, params,
                                                   rs::SIMILARITY_SCALE_LEAST_SQUARES, report, rr));
        exactSets += inliers == truth;
        EXPECT_EQ(rr.inlierCount, static_cast<int>(inliers.size()));
        EXPECT_EQ(report.residuals.size(), p.model.size());
        // The pose is the least-squares fit of the true inliers.
        core::Similarity ref;
        ASSERT_TRUE(core::similarityFit(p.model.data(), p.object.data(), nullptr, truth.data(),
                                        static_cast<int>(truth.size()), ref));
        if (inliers == truth)
        {
            worstR = std::max(worstR, rotationError(toEigen(R), ref.R));
            worstT = std::max(worstT, (Eigen::Vector3d(t[0], t[1], t[2]) - ref.t).norm());
            EXPECT_NEAR(s / ref.scale, 1.0, 1e-12);
            EXPECT_NEAR(report.rmsError, ref.rms, 1e-9);
        }
        EXPECT_LT(rotationError(toEigen(R), p.R) * objectSpread(p), 0.005);
    }
    stats("RANSAC 20 % blunders, 1 mm noise: inlier set exact in " + std::to_string(exactSets) +
          " / " + std::to_string(count) + "; vs LS fit of the true inliers: rotation " +
          num(worstR) + " rad, translation " + num(worstT) + " m");
    EXPECT_EQ(exactSets, count);
    EXPECT_LT(worstR, 1e-12);
    EXPECT_LT(worstT, 1e-8);
}

TEST(AbsoluteOrientationRansac, DegenerateAndDeterministic)
{
    Random rnd(kSeed + 12);
    ProblemOptions o;
    o.points = 30;
    o.noise = 0.001;
    Problem p = makeProblem(rnd, o);
    for (int i = 0; i < p.count(); i += 4)
        p.object[i] += Eigen::Vector3d(5, -3, 2);
    cv::Matx33d R1, R2;
    cv::Vec3d t1, t2;
    double s1 = 0, s2 = 0;
    std::vector<int> in1, in2;
    rs::RansacParams params;
    params.threshold = 0.01;
    params.seed = 5;
    ASSERT_TRUE(rs::estimateSimilarity3DRansac(cvPoints(p.model), cvPoints(p.object), R1, t1, s1,
                                               in1, params));
    ASSERT_TRUE(rs::estimateSimilarity3DRansac(cvPoints(p.model), cvPoints(p.object), R2, t2, s2,
                                               in2, params));
    EXPECT_EQ(in1, in2);
    EXPECT_EQ(cv::norm(R1 - R2), 0.0);
    EXPECT_EQ(s1, s2);
    // Collinear model: no similarity, the loop says so.
    Problem line = p;
    for (int i = 0; i < line.count(); ++i)
        line.model[i] = Eigen::Vector3d(i, 2.0 * i, -0.5 * i);
    rs::SimilarityReport report;
    rs::RansacReport rr;
    EXPECT_FALSE(rs::estimateSimilarity3DRansac(cvPoints(line.model), cvPoints(line.object), R1, t1,
                                                s1, in1, params, rs::SIMILARITY_SCALE_LEAST_SQUARES,
                                                report, rr));
    EXPECT_EQ(rr.stopReason, rs::RANSAC_STOP_DEGENERATE);
    EXPECT_TRUE(in1.empty());
    EXPECT_EQ(s1, 0.0);
}

// ---- peers --------------------------------------------------------------------------------------

TEST(AbsoluteOrientationPeers, AgreesWithEstimateAffine3DUmeyamaAndArun)
{
    Random rnd(kSeed + 13);
    double cvR = 0, cvS = 0, cvT = 0, eiR = 0, eiS = 0, eiT = 0, gvR = 0, gvT = 0;
    int cvFail = 0, total = 0;
    for (int n : {3, 4, 10, 100})
        for (bool planar : {false, true})
            for (int k = 0; k < trials(100); ++k, ++total)
            {
                ProblemOptions o;
                o.points = n;
                o.planar = planar && n > 3;
                o.noise = 0.05;
                const Problem p = makeProblem(rnd, o);
                const double spread = objectSpread(p);
                const core::Similarity ours = fit(p);
                // cv::estimateAffine3D(src, dst, &scale, force_rotation = true), OpenCV 4.6.
                double cvScale = 0;
                const cv::Mat T =
                    cv::estimateAffine3D(cvPoints(p.model), cvPoints(p.object), &cvScale, true);
                if (T.rows == 3 && T.cols == 4)
                {
                    Eigen::Matrix<double, 3, 4> Te;
                    cv::cv2eigen(T, Te);
                    // The 3x4 result is [R | t] with the scale separate (see its documentation).
                    cvR = std::max(cvR, rotationError(Te.leftCols<3>(), ours.R));
                    cvS = std::max(cvS, std::abs(cvScale / ours.scale - 1.0));
                    cvT = std::max(cvT, (Te.col(3) - ours.t).norm() / spread);
                }
                else
                    ++cvFail;
                // Eigen::umeyama (with scaling): a 4x4 homogeneous similarity.
                Eigen::Matrix3Xd src(3, n), dst(3, n);
                for (int i = 0; i < n; ++i)
                {
                    src.col(i) = p.model[i];
                    dst.col(i) = p.object[i];
                }
                const Eigen::Matrix4d U = Eigen::umeyama(src, dst, true);
                const double us = U.block<3, 1>(0, 0).norm();
                eiR = std::max(eiR, rotationError(U.topLeftCorner<3, 3>() / us, ours.R));
                eiS = std::max(eiS, std::abs(us / ours.scale - 1.0));
                eiT = std::max(eiT, (U.block<3, 1>(0, 3) - ours.t).norm() / spread);
                // OpenGV threept_arun: no scale; against our fixed-scale (rigid) fit. points1 =
                // object, points2 = model: object = R model + t.
                opengv::points_t p1(p.object.begin(), p.object.end()),
                    p2(p.model.begin(), p.model.end());
                const opengv::point_cloud::PointCloudAdapter adapter(p1, p2);
                const opengv::transformation_t A = opengv::point_cloud::threept_arun(adapter);
                const core::Similarity rigid = fit(p, core::ScaleMethod::Fixed);
                gvR = std::max(gvR, rotationError(A.leftCols<3>(), rigid.R));
                gvT = std::max(gvT, (A.col(3) - rigid.t).norm() / spread);
            }
    stats("peers over " + std::to_string(total) +
          " sets (n = 3, 4, 10, 100; general and "
          "coplanar; 0.05 noise): estimateAffine3D rotation " +
          num(cvR) + " rad, scale " + num(cvS) + ", translation " + num(cvT) + " (failed " +
          std::to_string(cvFail) + "); Eigen::umeyama rotation " + num(eiR) + ", scale " +
          num(eiS) + ", translation " + num(eiT) + "; OpenGV threept_arun (rigid) rotation " +
          num(gvR) + ", translation " + num(gvT));
    EXPECT_EQ(cvFail, 0);
    EXPECT_LT(cvR, 1e-9);
    EXPECT_LT(cvS, 1e-9);
    EXPECT_LT(cvT, 1e-9);
    EXPECT_LT(eiR, 1e-9);
    EXPECT_LT(eiS, 1e-9);
    EXPECT_LT(eiT, 1e-9);
    EXPECT_LT(gvR, 1e-9);
    EXPECT_LT(gvT, 1e-9);
}

// ---- fuzzer findings (test/fuzz/regressions/estimateSimilarity3D*-contract-*.tape) -------------

TEST(AbsoluteOrientationFuzz, TinyWeightsFitAsUnitWeights)
{
    // Denormal weights underflowed in the weighted sums (false returned for a sound set).
    Random rnd(kSeed + 31);
    const Problem p = makeProblem(rnd, ProblemOptions());
    for (double wi : {std::numeric_limits<double>::denorm_min(), 1e-310, 1e-300})
    {
        const std::vector<double> w(p.model.size(), wi);
        cv::Matx33d R;
        cv::Vec3d t;
        double s = 0;
        ASSERT_TRUE(rs::estimateSimilarity3D(cvPoints(p.model), cvPoints(p.object), R, t, s, w))
            << "weights " << wi;
        EXPECT_LT(rotationError(toEigen(R), p.R), 1e-12);
        EXPECT_NEAR(s / p.scale, 1.0, 1e-12);
    }
}

TEST(AbsoluteOrientationFuzz, ReflectionFlagAgreesWithItsRmsForEveryScaleRule)
{
    // "reflection: the improper fit's RMS is below half the returned fit's", with the same scale
    // rule; it was judged with the least-squares scale for RmsRatio / Fixed too.
    Random rnd(kSeed + 32);
    int flagged = 0, cases = 0;
    for (int k = 0; k < 300; ++k)
    {
        ProblemOptions o;
        o.points = 4 + k % 10;
        o.noise = rnd.uniform(0.0, 60.0);
        Problem p = makeProblem(rnd, o);
        for (Eigen::Vector3d& m : p.model)
            m.z() = -m.z();
        for (int rule : {rs::SIMILARITY_SCALE_LEAST_SQUARES, rs::SIMILARITY_SCALE_RMS_RATIO,
                         rs::SIMILARITY_SCALE_FIXED})
        {
            cv::Matx33d R;
            cv::Vec3d t;
            double s = 0;
            rs::SimilarityReport r;
            ASSERT_TRUE(rs::estimateSimilarity3D(cvPoints(p.model), cvPoints(p.object), R, t, s,
                                                 cv::noArray(), rule, r));
            ++cases;
            flagged += r.reflection;
            if (r.reflection)
                EXPECT_LT(r.reflectionRmsError, 0.5 * r.rmsError) << "rule " << rule << " k " << k;
            else if (r.reflectionRmsError < 0.49 * r.rmsError)
                ADD_FAILURE() << "not flagged: rule " << rule << " k " << k << " reflected RMS "
                              << r.reflectionRmsError << " RMS " << r.rmsError;
        }
    }
    stats("mirrored sets with noise: reflection flagged in " + std::to_string(flagged) + " / " +
          std::to_string(cases));
    EXPECT_GT(flagged, 0);
    EXPECT_LT(flagged, cases);
}

TEST(AbsoluteOrientationFuzz, RansacKeepsTheScaleRuleWithoutRefine)
{
    // With params.refine = false the loop's least-squares model was returned: scale != 1 for
    // SIMILARITY_SCALE_FIXED.
    Random rnd(kSeed + 33);
    ProblemOptions rigid;
    rigid.unitScale = true;  // a rigid motion: the fixed scale fits
    const Problem p = makeProblem(rnd, rigid);
    rs::RansacParams params;
    params.threshold = 1e-6 * objectSpread(p);
    params.refine = false;
    cv::Matx33d R;
    cv::Vec3d t;
    double s = 0;
    std::vector<int> inliers;
    ASSERT_TRUE(rs::estimateSimilarity3DRansac(cvPoints(p.model), cvPoints(p.object), R, t, s,
                                               inliers, params, rs::SIMILARITY_SCALE_FIXED));
    EXPECT_EQ(s, 1.0);
    EXPECT_LT(rotationError(toEigen(R), p.R), 1e-12);
    EXPECT_EQ(inliers.size(), p.model.size());
    const Problem q = makeProblem(rnd, ProblemOptions());
    ASSERT_TRUE(rs::estimateSimilarity3DRansac(cvPoints(q.model), cvPoints(q.object), R, t, s,
                                               inliers, params, rs::SIMILARITY_SCALE_RMS_RATIO));
    EXPECT_NEAR(s / q.scale, 1.0, 1e-12);  // noise-free: the RMS ratio is the scale
    // A set of another scale has no rigid fit: false, not a scaled loop model.
    EXPECT_FALSE(rs::estimateSimilarity3DRansac(cvPoints(q.model), cvPoints(q.object), R, t, s,
                                                inliers, params, rs::SIMILARITY_SCALE_FIXED));
}

TEST(AbsoluteOrientationFuzz, ExtremeWeightRatiosAndTinySetsDoNotUnderflow)
{
    Random rnd(kSeed + 34);
    const Problem p = makeProblem(rnd, ProblemOptions());
    // All weights 1e-300 but one: the scatter's invariants (1e-600) underflowed, "collinear".
    std::vector<double> w(p.model.size(), 1e-300);
    w.back() = 1.0;
    cv::Matx33d R;
    cv::Vec3d t;
    double s = 0;
    ASSERT_TRUE(rs::estimateSimilarity3D(cvPoints(p.model), cvPoints(p.object), R, t, s, w));
    EXPECT_LT(rotationError(toEigen(R), p.R), 1e-9);
    // A set of 1e-300 with noise: the residuals are about 1e-300, not 0 (squares underflowed).
    std::vector<Eigen::Vector3d> m, o;
    for (int i = 0; i < p.count(); ++i)
    {
        m.push_back(p.model[i] * 1e-300);
        o.push_back((p.object[i] + rnd.normal3()) * 1e-300);
    }
    rs::SimilarityReport report;
    ASSERT_TRUE(rs::estimateSimilarity3D(cvPoints(m), cvPoints(o), R, t, s, cv::noArray(),
                                         rs::SIMILARITY_SCALE_LEAST_SQUARES, report));
    ASSERT_EQ(report.residuals.size(), m.size());
    for (double r : report.residuals)
        EXPECT_GT(r, 1e-303);
    EXPECT_GT(report.rmsError, 1e-303);
}

TEST(AbsoluteOrientationFuzz, RansacCollinearSetIsDegenerateWhateverMaxIterations)
{
    std::vector<cv::Point3d> m, o;
    for (int i = 0; i < 40; ++i)
    {
        m.emplace_back(1 + 0.25 * i, 2 - 0.5 * i, 0.125 * i);  // exactly collinear
        o.emplace_back(10 + 0.7 * i + (i % 3), 3 * i, 5 + (i % 5));
    }
    for (int maxIterations : {1, 1000, 10000})
    {
        rs::RansacParams params;
        params.maxIterations = maxIterations;
        cv::Matx33d R;
        cv::Vec3d t;
        double s = 0;
        std::vector<int> inliers;
        rs::SimilarityReport report;
        rs::RansacReport rr;
        EXPECT_FALSE(rs::estimateSimilarity3DRansac(
            m, o, R, t, s, inliers, params, rs::SIMILARITY_SCALE_LEAST_SQUARES, report, rr));
        EXPECT_EQ(rr.stopReason, rs::RANSAC_STOP_DEGENERATE) << "maxIterations " << maxIterations;
    }
}

}  // namespace
