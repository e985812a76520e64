// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Absolute orientation (opencv2/resection/absolute_orientation.hpp, src/absolute_orientation_core.*): random
// similarities with known truth (noise-free: exact to ~1e-12), 3 points and coplanar sets (where
// the paper's eqs. 31-32 fail), a mirrored model (proper R + reflection flag), UTM-sized offsets
// with mm noise, weights, and the cross-check with cv::estimateAffine3D, Eigen::umeyama and
// OpenGV's threept_arun. Degenerate sets, bad input, 20 % blunders with the RANSAC variant and the
// fuzzer findings: test_absolute_orientation_robust.cpp; shared helpers:
// test/common/absolute_orientation_checks.hpp.
//
// Errors: rotation = angle of R R_true^T; scale = |s / s_true - 1|; translation = |t - t_true|
// divided by the RMS spread of the object points (a relative position error).
// Every comparison prints a "[ stats    ]" line.
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <gtest/gtest.h>

#include "absolute_orientation_checks.hpp"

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
#include <sstream>
#include <string>
#include <vector>

#include "absolute_orientation_core.hpp"
#include "opencv2/resection/absolute_orientation.hpp"

namespace {

using namespace abstest;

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

}  // namespace
