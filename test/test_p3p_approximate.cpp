// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The approximate solutions of noisy data (core::solveP3PZengWangApproximate, P3PParams) and the
// conditioning figure of every solution (P3PSolution::conditioning, ExteriorOrientation::
// conditioning): on the synthetic families of test/common/p3p_instances.hpp, whose truth is known.
//  - noise-free, the approximate entry returns exactly the exact solutions and nothing more;
//  - with 1 px of image noise near the danger cylinder it finds the true pose where the exact
//    solver has lost it, within the noise level of the data, and at least as often as OpenGV
//    p3p_kneip (which keeps the real parts of complex roots);
//  - the conditioning of the true solution falls in proportion to the distance from the cylinder.
// Under AddressSanitizer: see test_p3p_random.cpp (Eigen's allocator and OpenGV's ABI).
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <gtest/gtest.h>

#include <opencv2/resection.hpp>

#include <opengv/absolute_pose/CentralAbsoluteAdapter.hpp>
#include <opengv/absolute_pose/methods.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <vector>

#include "p3p_core.hpp"
#include "p3p_instances.hpp"

namespace {

using namespace resection_test;
using cv::resection::core::P3PSolution;

constexpr std::uint64_t kSeed = 20240611u;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The instance with i.i.d. Gaussian noise of sigma px on the pixels of points 1-3 (bearings
// recomputed from the noisy pixels); the truth stays the noise-free pose.
Instance withNoise(const Instance& clean, double sigma, std::uint64_t salt)
{
    Instance in = clean;
    Rng rng(splitmix64(kSeed ^ splitmix64(clean.index ^ salt)));
    const Eigen::Matrix3d Kinv = clean.K.inverse();
    for (int i = 0; i < 3; ++i)
    {
        in.uv(0, i) += sigma * rng.normal();
        in.uv(1, i) += sigma * rng.normal();
        in.bearings.col(i) = (Kinv * Eigen::Vector3d(in.uv(0, i), in.uv(1, i), 1.0)).normalized();
    }
    return in;
}

std::vector<P3PSolution> exactSolutions(const Instance& in)
{
    std::vector<P3PSolution> s;
    cv::resection::core::solveP3PZengWang(in.objectPoints3(), in.bearings3(), s);
    return s;
}

std::vector<P3PSolution> withApproximate(
    const Instance& in, double maxRayError = cv::resection::P3PParams().maxRayError)
{
    std::vector<P3PSolution> s;
    cv::resection::core::solveP3PZengWangApproximate(in.objectPoints3(), in.bearings3(),
                                                     maxRayError, s);
    return s;
}

// Scale-free error of a kernel solution against the truth (doc/accuracy.md's measure).
double errorOf(const Instance& in, const P3PSolution& s)
{
    return poseError(in, s.R, -s.R * s.station).relative();
}

double bestError(const Instance& in, const std::vector<P3PSolution>& sols)
{
    double best = kInf;
    for (const P3PSolution& s : sols)
        best = std::min(best, errorOf(in, s));
    return best;
}

double bestKneipError(const Instance& in)
{
    opengv::bearingVectors_t b(3);
    opengv::points_t p(3);
    for (int i = 0; i < 3; ++i)
    {
        b[static_cast<size_t>(i)] = in.bearings.col(i);
        p[static_cast<size_t>(i)] = in.X.col(i);
    }
    opengv::absolute_pose::CentralAbsoluteAdapter adapter(b, p);
    double best = kInf;
    for (const opengv::transformation_t& T : opengv::absolute_pose::p3p_kneip(adapter))
    {
        const Eigen::Matrix3d R = T.leftCols<3>().transpose();
        best = std::min(best, poseError(in, R, -R * T.col(3)).relative());
    }
    return best;
}

Instance cylinderInstance(std::uint64_t i, double rho)
{
    Options o;
    o.cylinderDistance = (i & 1) ? rho : -rho;  // both sides alternately
    return makeInstance(Family::DangerCylinder, kSeed, i, o);
}

// The exact part of the approximate entry's answer is the exact entry's, bit for bit; returns the
// number of extra (approximate) solutions, checking that each is flagged.
size_t compareWithExact(const Instance& in, double maxRayError)
{
    const std::vector<P3PSolution> exact = exactSolutions(in),
                                   all = withApproximate(in, maxRayError);
    EXPECT_GE(all.size(), exact.size()) << describe(in);
    for (size_t k = 0; k < exact.size() && k < all.size(); ++k)
    {
        EXPECT_FALSE(exact[k].approximate);
        EXPECT_EQ(exact[k].rayError, 0.0);
        EXPECT_LE(rayResidual(in, exact[k].R, -exact[k].R * exact[k].station), 1e-6);
        EXPECT_FALSE(all[k].approximate);
        EXPECT_TRUE(all[k].R == exact[k].R && all[k].station == exact[k].station &&
                    all[k].conditioning == exact[k].conditioning)
            << describe(in);
    }
    for (size_t k = exact.size(); k < all.size(); ++k)
    {
        EXPECT_TRUE(all[k].approximate);
        EXPECT_GT(all[k].rayError, 0.0);
        EXPECT_LE(all[k].rayError, maxRayError);
    }
    return all.size() - std::min(all.size(), exact.size());
}

TEST(P3PApproximate, NoiseFreeReturnsNothingMoreAtTheNoiseLevel)
{
    // Noise-free data have a zero-misfit true solution. With maxRayError at the exact solutions'
    // own level (1e-6 rad) the approximate entry returns exactly the exact solutions in general
    // position. Near the danger cylinder (rho 1e-3, 1e-4) it can add the partner with which the
    // true solution is about to merge, when rounding has made that pair complex: a pose next to
    // the truth that reproduces the rays to 1e-6 rad as well.
    size_t extraGeneral = 0, extraCylinder = 0, extraDefault = 0, n = 0;
    for (std::uint64_t i = 0; i < 20000; ++i)
    {
        const Instance in = makeInstance(Family::General, kSeed, i);
        extraGeneral += compareWithExact(in, 1e-6);
        extraDefault += compareWithExact(in, cv::resection::P3PParams().maxRayError);
        ++n;
    }
    for (double rho : {1e-2, 1e-3, 1e-4, 1e-6, 1e-8, 0.0})
        for (std::uint64_t i = 0; i < 2000; ++i)
        {
            const Instance in = cylinderInstance(i, rho);
            extraCylinder += compareWithExact(in, 1e-6);
            extraDefault += compareWithExact(in, cv::resection::P3PParams().maxRayError);
            ++n;
            for (const P3PSolution& s : withApproximate(in, 1e-6))
            {
                if (s.approximate)
                {
                    EXPECT_LT(errorOf(in, s), 0.25) << describe(in);
                }
            }
        }
    // With the default maxRayError a complex pair near the real axis can give a flagged near-fit.
    std::cout << "[ stats    ] noise-free, approximate solutions at maxRayError 1e-6: "
              << extraGeneral << " in 20000 General, " << extraCylinder
              << " in 12000 DangerCylinder; " << extraDefault << " in all " << n
              << " at the default\n";
    EXPECT_EQ(extraGeneral, 0u);
    EXPECT_LT(extraCylinder, 12000u / 100);
    EXPECT_LT(extraDefault, n / 20);
}

TEST(P3PApproximate, RecoversNoisyPosesNearTheDangerCylinder)
{
    // 1 px of noise (f = 800 px): near the cylinder the two solutions around the true pose often
    // become a complex pair. Found: best error below tau = 1e-6 + 100 sigma / f, the criterion of
    // doc/accuracy.md.
    const double sigma = 1.0;
    for (double rho : {1e-3, 1e-4, 0.0})
    {
        size_t exactFound = 0, approxFound = 0, kneipFound = 0, n = 0, approxReturned = 0;
        size_t recoveredByApproximate = 0;
        std::vector<double> conditioning;  // of the approximate solutions
        double tau = 0.0;
        for (std::uint64_t i = 0; i < 2000; ++i)
        {
            const Instance in = withNoise(cylinderInstance(i, rho), sigma, 0x6E6F697365ull);
            const double noise = sigma / in.K(0, 0);  // angular noise per coordinate, rad
            tau = 1e-6 + 100.0 * noise;
            const std::vector<P3PSolution> exact = exactSolutions(in), all = withApproximate(in);
            ++n;
            const bool e = bestError(in, exact) < tau, a = bestError(in, all) < tau;
            exactFound += e;
            approxFound += a;
            kneipFound += bestKneipError(in) < tau;
            for (const P3PSolution& s : all)
            {
                if (!s.approximate)
                    continue;
                ++approxReturned;
                // Within the noise level of the data: its rays miss the measured ones by a few
                // sigma at most, and the figure says the sample sits on the cylinder.
                EXPECT_LE(s.rayError, 0.01);
                EXPECT_GT(s.rayError, 0.0);
                conditioning.push_back(s.conditioning);
                EXPECT_LE(rayResidual(in, s.R, -s.R * s.station), s.rayError + 1e-12);
            }
            if (!e && a)
            {
                ++recoveredByApproximate;
                double bestRay = kInf;
                for (const P3PSolution& s : all)
                    if (s.approximate && errorOf(in, s) < tau)
                        bestRay = std::min(bestRay, s.rayError);
                EXPECT_LE(bestRay, 6.0 * noise) << describe(in);
            }
        }
        std::cout << "[ stats    ] DangerCylinder rho=" << rho << " sigma=" << sigma
                  << " px: found exact " << exactFound << ", with approximate " << approxFound
                  << ", p3p_kneip " << kneipFound << " of " << n << " (approximate returned "
                  << approxReturned << ", tau " << tau << ")\n";
        // The figure of an approximate solution is small: the least-squares minimum of eqs. 12-14
        // with a nonzero residual has a singular Jacobian (the bounded iteration stops near it),
        // and the other candidate, the near-root's start, lies between two merged solutions.
        ASSERT_FALSE(conditioning.empty());
        std::sort(conditioning.begin(), conditioning.end());
        std::cout << "[ stats    ] conditioning of the approximate solutions: median "
                  << conditioning[conditioning.size() / 2] << ", p99 "
                  << conditioning[conditioning.size() * 99 / 100] << ", max " << conditioning.back()
                  << "\n";
        EXPECT_LT(conditioning[conditioning.size() / 2], 1e-2);
        EXPECT_GT(recoveredByApproximate, n / 10) << "rho=" << rho;
        EXPECT_GE(approxFound, kneipFound) << "rho=" << rho;
    }
}

TEST(P3PApproximate, FindsAtLeastWhatP3PKneipFindsAtOnePixel)
{
    // At 1 px (f = 800 px): the best solution within tau at least as often
    // as p3p_kneip's (which returns a pose for the real part of every complex root), on General
    // and on the danger-cylinder rows farther out than the test above (rho 0.1 was the row where
    // the least-squares candidate alone fell 1.3 points short of p3p_kneip, 20,000 instances).
    const double sigma = 1.0;
    struct Row
    {
        double rho;  // NaN: General
        std::uint64_t count;
    };
    for (const Row row : {Row{kNaN, 20000}, Row{0.1, 4000}, Row{0.03, 4000}, Row{0.01, 4000}})
    {
        size_t exactFound = 0, approxFound = 0, kneipFound = 0;
        for (std::uint64_t i = 0; i < row.count; ++i)
        {
            const Instance clean = std::isnan(row.rho) ? makeInstance(Family::General, kSeed, i)
                                                       : cylinderInstance(i, row.rho);
            const Instance in = withNoise(clean, sigma, 0x6E6F697365ull);
            const double tau = 1e-6 + 100.0 * sigma / in.K(0, 0);
            exactFound += bestError(in, exactSolutions(in)) < tau;
            approxFound += bestError(in, withApproximate(in)) < tau;
            kneipFound += bestKneipError(in) < tau;
        }
        std::cout << "[ stats    ] " << (std::isnan(row.rho) ? "General" : "DangerCylinder")
                  << " rho=" << row.rho << " sigma=1 px: found exact " << exactFound
                  << ", with approximate " << approxFound << ", p3p_kneip " << kneipFound << " of "
                  << row.count << "\n";
        EXPECT_GE(approxFound, kneipFound) << "rho=" << row.rho;
        EXPECT_GT(approxFound, exactFound) << "rho=" << row.rho;
    }
}

TEST(P3PApproximate, NeverReturnsMoreThanFourOrBehindTheCamera)
{
    for (std::uint64_t i = 0; i < 20000; ++i)
    {
        const Instance in = withNoise(makeInstance(Family::General, kSeed, i), 2.0, 0x61707078ull);
        const std::vector<P3PSolution> all = withApproximate(in, 0.5);
        ASSERT_LE(all.size(), 4u) << describe(in);
        for (const P3PSolution& s : all)
        {
            for (int k = 0; k < 3; ++k)
                EXPECT_GT((s.R * (in.X.col(k) - s.station)).dot(in.bearings.col(k)), 0.0);
            EXPECT_GE(s.conditioning, 0.0);
            EXPECT_LE(s.conditioning, 1.0);
            if (s.approximate)
            {
                EXPECT_LE(s.rayError, 0.5);
            }
        }
    }
}

TEST(P3PConditioning, FallsInProportionToTheDistanceFromTheCylinder)
{
    // The conditioning of the true solution, noise-free: its median over 1000 instances per rho
    // should drop tenfold per decade of rho (J is singular on the cylinder, smooth near it).
    double previous = kInf;
    for (double rho : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5})
    {
        std::vector<double> c;
        for (std::uint64_t i = 0; i < 1000; ++i)
        {
            const Instance in = cylinderInstance(i, rho);
            const std::vector<P3PSolution> s = exactSolutions(in);
            double best = kInf, cond = kNaN;
            for (const P3PSolution& sol : s)
                if (errorOf(in, sol) < best)
                    best = errorOf(in, sol), cond = sol.conditioning;
            if (best < 1e-6)
                c.push_back(cond / rho);
        }
        ASSERT_GT(c.size(), 900u);
        std::sort(c.begin(), c.end());
        const double median = c[c.size() / 2] * rho;
        std::cout << "[ stats    ] conditioning of the true solution at rho=" << rho << ": median "
                  << median << ", conditioning / rho p5 " << c[c.size() / 20] << " p95 "
                  << c[c.size() * 19 / 20] << "\n";
        if (std::isfinite(previous))
        {
            EXPECT_GT(previous / median, 5.0) << rho;
            EXPECT_LT(previous / median, 20.0) << rho;
        }
        previous = median;
    }
}

TEST(P3PConditioning, IsScaleFreeAndIndependentOfTheLabelling)
{
    for (std::uint64_t i = 0; i < 2000; ++i)
    {
        const Instance in = makeInstance(Family::General, kSeed, i);
        const std::vector<P3PSolution> s = exactSolutions(in);
        Eigen::Matrix3d X = in.objectPoints3(), B = in.bearings3();
        const Eigen::Vector3d shift(7.0, -3.0, 11.0);
        Eigen::Matrix3d Xs = 4.0 * (X.colwise() + shift), Xp, Bp;
        const int perm[3] = {2, 0, 1};
        for (int k = 0; k < 3; ++k)
        {
            Xp.col(k) = X.col(perm[k]);
            Bp.col(k) = B.col(perm[k]) * (k + 1.0);  // any length
        }
        std::vector<P3PSolution> scaled, permuted;
        cv::resection::core::solveP3PZengWang(Xs, B, scaled);
        cv::resection::core::solveP3PZengWang(Xp, Bp, permuted);
        ASSERT_EQ(scaled.size(), s.size());
        ASSERT_EQ(permuted.size(), s.size());
        for (const P3PSolution& a : s)
        {
            EXPECT_GT(a.conditioning, 0.0);
            EXPECT_LE(a.conditioning, 1.0);
            // The same solution in the other two problems (closest distances).
            auto match = [&](const std::vector<P3PSolution>& other, double factor, bool perm3) {
                double bestD = kInf, cond = kNaN;
                for (const P3PSolution& b : other)
                {
                    Eigen::Vector3d d = b.distances / factor;
                    if (perm3)
                        d = Eigen::Vector3d(d[1], d[2], d[0]);  // back to the original labels
                    const double e = (d - a.distances).norm();
                    if (e < bestD)
                        bestD = e, cond = b.conditioning;
                }
                return cond;
            };
            EXPECT_NEAR(match(scaled, 4.0, false), a.conditioning, 1e-7 * (1.0 + a.conditioning));
            EXPECT_NEAR(match(permuted, 1.0, true), a.conditioning, 1e-7 * (1.0 + a.conditioning));
        }
    }
}

// ---- the cv:: API ----------------------------------------------------------------------------

TEST(P3PApproximate, CvEntriesCarryTheFigureAndTheFlag)
{
    const double sigma = 1.0;
    size_t approximateSeen = 0;
    for (std::uint64_t i = 0; i < 400; ++i)
    {
        const Instance in = withNoise(cylinderInstance(i, 1e-4), sigma, 0x6E6F697365ull);
        std::vector<cv::Point3d> X = objectPointsCv(in);
        std::vector<cv::Point2d> px = imagePointsCv(in);
        const cv::Matx33d K = cameraMatrixCv(in);
        cv::resection::P3PParams params;
        EXPECT_FALSE(params.approximate);
        std::vector<cv::Mat> r0, t0, r1, t1;
        cv::Mat cond0, flags0, cond1, flags1;
        const int n0 =
            cv::resection::solveP3P(X, px, K, cv::noArray(), params, r0, t0, cond0, flags0);
        std::vector<cv::Mat> rOld, tOld;
        ASSERT_EQ(cv::resection::solveP3P(X, px, K, cv::noArray(), rOld, tOld), n0);
        ASSERT_EQ(cond0.rows, n0);
        for (int k = 0; k < n0; ++k)
        {
            EXPECT_EQ(cv::norm(r0[static_cast<size_t>(k)], rOld[static_cast<size_t>(k)]), 0.0);
            EXPECT_EQ(flags0.at<uchar>(k), 0);
        }
        params.approximate = true;
        const int n1 =
            cv::resection::solveP3P(X, px, K, cv::noArray(), params, r1, t1, cond1, flags1);
        ASSERT_GE(n1, n0);
        if (n1 == 0)
            continue;
        ASSERT_EQ(cond1.type(), CV_64F);
        ASSERT_EQ(flags1.type(), CV_8U);
        ASSERT_EQ(cond1.rows, n1);
        ASSERT_EQ(flags1.rows, n1);
        int approximate = 0;
        for (int k = 0; k < n1; ++k)
            approximate += flags1.at<uchar>(k);
        EXPECT_EQ(n1 - n0, approximate);
        approximateSeen += static_cast<size_t>(approximate);

        // spaceResection: the same solutions, in the photogrammetric form.
        std::vector<cv::Point2d> xy(3);
        for (int k = 0; k < 3; ++k)
            xy[static_cast<size_t>(k)] = photogrammetricImagePoint(in, k);
        std::vector<cv::resection::ExteriorOrientation> eo;
        ASSERT_EQ(cv::resection::spaceResection(X, xy, in.K(0, 0), params, eo), n1);
        for (int k = 0; k < n1; ++k)
        {
            const cv::resection::ExteriorOrientation& e = eo[static_cast<size_t>(k)];
            EXPECT_EQ(e.approximate, flags1.at<uchar>(k) != 0);
            EXPECT_NEAR(e.conditioning, cond1.at<double>(k), 1e-6);
            EXPECT_GE(e.conditioning, 0.0);
            EXPECT_EQ(e.rayError > 0.0, e.approximate);
        }
    }
    EXPECT_GT(approximateSeen, 20u);
}

TEST(P3PApproximate, BadParamsAndOutputsThrow)
{
    const Instance in = makeInstance(Family::General, kSeed, 3);
    const std::vector<cv::Point3d> X = objectPointsCv(in);
    const std::vector<cv::Point2d> px = imagePointsCv(in);
    const cv::Matx33d K = cameraMatrixCv(in);
    std::vector<cv::Mat> r, t;
    cv::Mat cond, flags;
    for (double bad : {0.0, -1e-3, 2.0, std::numeric_limits<double>::quiet_NaN(), kInf})
    {
        cv::resection::P3PParams params;
        params.approximate = true;
        params.maxRayError = bad;
        try
        {
            cv::resection::solveP3P(X, px, K, cv::noArray(), params, r, t, cond, flags);
            ADD_FAILURE() << "no exception for maxRayError " << bad;
        }
        catch (const cv::Exception& e)
        {
            EXPECT_EQ(e.code, cv::Error::StsOutOfRange);
            EXPECT_NE(e.err.find("params.maxRayError"), std::string::npos) << e.err;
        }
        std::vector<cv::resection::ExteriorOrientation> eo;
        EXPECT_THROW(cv::resection::spaceResection(X, px, 800.0, params, eo), cv::Exception);
    }
    cv::Mat_<float> wrongFlags;
    try
    {
        cv::resection::solveP3P(X, px, K, cv::noArray(), cv::resection::P3PParams(), r, t, cond,
                                wrongFlags);
        ADD_FAILURE() << "no exception for a CV_32F approximate output";
    }
    catch (const cv::Exception& e)
    {
        EXPECT_NE(e.err.find("approximate"), std::string::npos) << e.err;
    }
    // Defaults: exact solutions only, conditioning of a converted pose unknown.
    EXPECT_EQ(cv::resection::ExteriorOrientation().conditioning, -1.0);
    EXPECT_FALSE(cv::resection::ExteriorOrientation().approximate);
    EXPECT_EQ(cv::resection::P3PParams().maxRayError, 0.004);
}

}  // namespace
