// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Hattori-Seki relative orientation: noisy synthetic pairs of test/common/stereo_pairs.hpp against
// cv::findEssentialMat (5-point) + cv::recoverPose, planar scenes, and the RANSAC version against
// findEssentialMat RANSAC/USAC. Definitions: test/common/relative_orientation_checks.hpp, and
// OpenCV = findEssentialMat(points1, points2, K, method, 0.999, threshold) + recoverPose,
// cv::setRNGSeed(pair index) before each call; every comparison prints a "[ stats    ]" line and
// records GoogleTest properties.
// Eigen under ASan: see test_p3p_random.cpp (the same allocator switch, before the first include).
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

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

#include "opencv2/resection/relative_orientation.hpp"
#include "relative_orientation_checks.hpp"
#include "stereo_pairs.hpp"

namespace {

using namespace resection_test;
using namespace resection_test::stereo;
using namespace rotest;

// ---- OpenCV's solver and the tallies ----------------------------------------------------------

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

}  // namespace
