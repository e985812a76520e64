// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Randomised noise-free P3P tests: the Zeng-Wang solver (cv::resection::solveP3P, spaceResection and
// the kernel core::solveP3PZengWang) on the synthetic families of test/common/p3p_instances.hpp,
// compared with cv::solveP3P (SOLVEPNP_P3P, SOLVEPNP_AP3P) and OpenGV (p3p_kneip, p3p_gao).
//
// Definitions used throughout:
//  - "found": some returned solution is within the tolerance of the true pose. The error of a
//    solution is either absolute, ||R - R_true||_F + ||t - t_true|| (the General family: its scene
//    is at most ~20 units across, so absolute units are meaningful), or scale-free,
//    ||R - R_true||_F + ||C - C_true|| / scale (the special families: C the station, scale the
//    largest station-to-point distance; needed for aerial and UTM-sized scenes).
//  - "residual" of a returned solution: the largest angle (radians) between the ray R X_i + t to
//    control point i = 1..3 and the observed bearing of point i (resection_test::rayResidual).
//    A noise-free problem has a zero-residual true solution, so any returned solution with a
//    residual above 1e-6 rad is garbage (or a point behind the camera: angle ~ pi).
//  - "rotation error": the angle of R R_true^T of the best solution (radians).
// Every solver's rate and error quantiles are printed ("[ stats ]" lines) and recorded as
// GoogleTest properties.
// Under AddressSanitizer Eigen replaces malloc by its own aligned allocation (Eigen/src/Core/util/
// Memory.h tests __SANITIZE_ADDRESS__), but libopengv was built without it: the std::vector<...,
// Eigen::aligned_allocator> code this file shares with OpenGV (bearingVectors_t, transformations_t)
// then frees with the wrong function (ASan: bad-free in p3p_kneip). glibc's and ASan's malloc
// already return 16-byte aligned blocks, Eigen's default alignment, so plain malloc is correct.
// Must come before the first Eigen include; no other object of these executables emits an
// out-of-line copy of Eigen's aligned_malloc, so the choice is consistent.
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/resection.hpp>

#include <opengv/absolute_pose/CentralAbsoluteAdapter.hpp>
#include <opengv/absolute_pose/methods.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "p3p_core.hpp"
#include "p3p_instances.hpp"

namespace {

using namespace resection_test;

constexpr std::uint64_t kSeed = 20240611u;
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- solvers: every one returns (R, t) with x_cam = R X + t (OpenCV camera frame) -------------

struct Pose
{
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
};

struct SolveResult
{
    std::vector<Pose> poses;
    bool threw = false;
    std::string what;
};

using Solver = std::function<SolveResult(const Instance&)>;

Eigen::Vector3d vec3FromMat(const cv::Mat& m)
{
    cv::Mat d;
    m.reshape(1, 3).convertTo(d, CV_64F);
    return Eigen::Vector3d(d.at<double>(0), d.at<double>(1), d.at<double>(2));
}

std::vector<Pose> posesFromRvecs(const std::vector<cv::Mat>& rvecs,
                                 const std::vector<cv::Mat>& tvecs)
{
    std::vector<Pose> poses;
    for (size_t i = 0; i < rvecs.size() && i < tvecs.size(); ++i)
    {
        const Eigen::Vector3d r = vec3FromMat(rvecs[i]), t = vec3FromMat(tvecs[i]);
        if (!r.allFinite() || !t.allFinite())
            continue;
        // Rodrigues rvec -> R is well conditioned at every angle (rotationFromRvec, Eigen).
        poses.push_back({rotationFromRvec(r), t});
    }
    return poses;
}

// Our cv:: entry: pixels, K, no distortion, std::vector<Mat> outputs (as a caller would use it).
SolveResult solveOursEntry(const Instance& in)
{
    SolveResult res;
    try
    {
        std::vector<cv::Mat> rvecs, tvecs;
        cv::resection::solveP3P(objectPointsCv(in), imagePointsCv(in), cameraMatrixCv(in),
                                cv::noArray(), rvecs, tvecs);
        res.poses = posesFromRvecs(rvecs, tvecs);
    }
    catch (const cv::Exception& e)
    {
        res.threw = true;
        res.what = e.what();
    }
    return res;
}

// Our photogrammetric entry: image coordinates (x, y) = (u - cx, -(v - cy)), f = fx (fx = fy in
// every family); R_cv = F R_pg, t = -R_cv station.
SolveResult solveOursSpaceResection(const Instance& in)
{
    SolveResult res;
    try
    {
        std::vector<cv::Point2d> xy;
        for (int i = 0; i < 3; ++i)
            xy.push_back(photogrammetricImagePoint(in, i));
        std::vector<cv::resection::ExteriorOrientation> eos;
        cv::resection::spaceResection(objectPointsCv(in), xy, in.K(0, 0), eos);
        const Eigen::Matrix3d F = cvToPhotogrammetric();
        for (const auto& eo : eos)
        {
            Eigen::Matrix3d Rpg;
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c)
                    Rpg(r, c) = eo.R(r, c);
            const Eigen::Matrix3d Rcv = F * Rpg;
            const Eigen::Vector3d C(eo.station[0], eo.station[1], eo.station[2]);
            res.poses.push_back({Rcv, -Rcv * C});
        }
    }
    catch (const cv::Exception& e)
    {
        res.threw = true;
        res.what = e.what();
    }
    return res;
}

// The kernel on the instance's unit bearings (OpenCV camera frame).
SolveResult solveOursCore(const Instance& in)
{
    SolveResult res;
    std::vector<cv::resection::core::P3PSolution> sols;
    sols.reserve(4);
    cv::resection::core::solveP3PZengWang(in.objectPoints3(), in.bearings3(), sols);
    for (const auto& s : sols)
        res.poses.push_back({s.R, -s.R * s.station});
    return res;
}

// The kernel on photogrammetric rays (x, y, -f): not unit, other frame; R_cv = F R_pg.
SolveResult solveOursCorePhotogrammetric(const Instance& in)
{
    SolveResult res;
    const Eigen::Matrix3d F = cvToPhotogrammetric();
    Eigen::Matrix3d rays;
    for (int i = 0; i < 3; ++i)
        rays.col(i) = F * (in.bearings.col(i) / in.bearings(2, i)) * in.K(0, 0);
    std::vector<cv::resection::core::P3PSolution> sols;
    cv::resection::core::solveP3PZengWang(in.objectPoints3(), rays, sols);
    for (const auto& s : sols)
    {
        const Eigen::Matrix3d Rcv = F * s.R;
        res.poses.push_back({Rcv, -Rcv * s.station});
    }
    return res;
}

SolveResult solveOpenCV(const Instance& in, int flags)
{
    SolveResult res;
    try
    {
        std::vector<cv::Mat> rvecs, tvecs;
        cv::solveP3P(objectPointsCv(in), imagePointsCv(in), cameraMatrixCv(in), cv::noArray(),
                     rvecs, tvecs, flags);
        res.poses = posesFromRvecs(rvecs, tvecs);
    }
    catch (const cv::Exception& e)
    {
        res.threw = true;
        res.what = e.what();
    }
    return res;
}

// OpenGV: camera-frame unit bearings; returns [R_wc | c] -> R = R_wc^T, t = -R_wc^T c.
SolveResult solveOpenGV(const Instance& in, bool gao)
{
    SolveResult res;
    opengv::bearingVectors_t bearings;
    opengv::points_t points;
    for (int i = 0; i < 3; ++i)
    {
        bearings.push_back(in.bearings.col(i));
        points.push_back(in.X.col(i));
    }
    opengv::absolute_pose::CentralAbsoluteAdapter adapter(bearings, points);
    const opengv::transformations_t T =
        gao ? opengv::absolute_pose::p3p_gao(adapter) : opengv::absolute_pose::p3p_kneip(adapter);
    for (const auto& Tk : T)
    {
        if (!Tk.allFinite())
            continue;
        const Eigen::Matrix3d Rwc = Tk.block<3, 3>(0, 0);
        const Eigen::Vector3d c = Tk.col(3);
        res.poses.push_back({Rwc.transpose(), -Rwc.transpose() * c});
    }
    return res;
}

struct NamedSolver
{
    std::string name;
    Solver solve;
};

NamedSolver oursEntry() { return {"ours cv::resection::solveP3P", solveOursEntry}; }
NamedSolver oursSpaceResection() { return {"ours spaceResection", solveOursSpaceResection}; }
NamedSolver oursCore() { return {"ours core (cv bearings)", solveOursCore}; }
NamedSolver oursCorePg() { return {"ours core (x,y,-f rays)", solveOursCorePhotogrammetric}; }

std::vector<NamedSolver> peers()
{
    return {{"cv::solveP3P SOLVEPNP_P3P",
             [](const Instance& in) { return solveOpenCV(in, cv::SOLVEPNP_P3P); }},
            {"cv::solveP3P SOLVEPNP_AP3P",
             [](const Instance& in) { return solveOpenCV(in, cv::SOLVEPNP_AP3P); }},
            {"opengv p3p_kneip", [](const Instance& in) { return solveOpenGV(in, false); }},
            {"opengv p3p_gao", [](const Instance& in) { return solveOpenGV(in, true); }}};
}

// ---- evaluation ---------------------------------------------------------------------------------

enum class Measure
{
    Absolute,  // ||dR||_F + ||dt||
    Relative   // ||dR||_F + ||dC|| / scale
};

constexpr double kDuplicateDistance = 1e-6;  // two solutions closer than this (scale-free) are one

struct Outcome
{
    bool threw = false;
    int count = 0;
    bool duplicate = false;      // two returned solutions within kDuplicateDistance
    double best = kInf;          // best error (by the chosen measure) over the solutions
    double bestAngle = kInf;     // rotation error of that solution
    double worstResidual = 0.0;  // largest residual over the returned solutions
};

Outcome evaluate(const Instance& in, const SolveResult& r, Measure m)
{
    Outcome o;
    o.threw = r.threw;
    o.count = static_cast<int>(r.poses.size());
    for (const Pose& p : r.poses)
    {
        const PoseError e = poseError(in, p.R, p.t);
        const double err = m == Measure::Absolute ? e.absolute() : e.relative();
        if (err < o.best || (std::isnan(o.best) && !std::isnan(err)))
        {
            o.best = err;
            o.bestAngle = e.rotationAngle;
        }
        const double res = rayResidual(in, p.R, p.t);
        o.worstResidual = std::max(o.worstResidual, std::isnan(res) ? kInf : res);
    }
    for (size_t a = 0; a < r.poses.size(); ++a)
        for (size_t b = a + 1; b < r.poses.size(); ++b)
        {
            const Eigen::Vector3d Ca = -r.poses[a].R.transpose() * r.poses[a].t;
            const Eigen::Vector3d Cb = -r.poses[b].R.transpose() * r.poses[b].t;
            const double d = (r.poses[a].R - r.poses[b].R).norm() + (Ca - Cb).norm() / in.scale;
            o.duplicate = o.duplicate || d < kDuplicateDistance;
        }
    return o;
}

double quantile(std::vector<double> v, double q)
{
    if (v.empty())
        return std::numeric_limits<double>::quiet_NaN();
    const size_t k =
        std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
}

// Per-solver statistics over a set of instances.
struct Stats
{
    std::string name;
    size_t instances = 0, found = 0, threw = 0, badResidual = 0, solutions = 0;
    size_t tooMany = 0, duplicated = 0;  // more than 4 solutions; two (nearly) equal solutions
    std::vector<double> bestErrors;      // best error per instance (inf when nothing returned)
    std::vector<double> angleErrors;  // rotation error of the best solution, found instances only
    double worstResidual = 0.0;
    std::vector<size_t> missed;  // instance indices not found
    std::vector<size_t> badResidualAt, tooManyAt, duplicatedAt;

    void add(size_t index, const Outcome& o, double tolerance, double residualLimit)
    {
        ++instances;
        if (o.count > 4)
        {
            ++tooMany;
            tooManyAt.push_back(index);
        }
        if (o.duplicate)
        {
            ++duplicated;
            duplicatedAt.push_back(index);
        }
        solutions += static_cast<size_t>(o.count);
        threw += o.threw ? 1u : 0u;
        bestErrors.push_back(o.best);
        worstResidual = std::max(worstResidual, o.worstResidual);
        if (o.best < tolerance)
        {
            ++found;
            angleErrors.push_back(o.bestAngle);
        }
        else
            missed.push_back(index);
        if (o.worstResidual > residualLimit)
        {
            ++badResidual;
            badResidualAt.push_back(index);
        }
    }

    double rate() const
    {
        return instances ? static_cast<double>(found) / static_cast<double>(instances) : 0.0;
    }

    std::string summary() const
    {
        std::ostringstream os;
        os << std::setprecision(3);
        os << std::left << std::setw(30) << name << std::right << " found " << found << "/"
           << instances << " (" << std::fixed << std::setprecision(4) << 100.0 * rate() << " %)"
           << std::defaultfloat << std::setprecision(3) << ", median err "
           << quantile(bestErrors, 0.5) << ", p99 " << quantile(bestErrors, 0.99) << ", max "
           << quantile(bestErrors, 1.0) << ", median rot " << quantile(angleErrors, 0.5) << " rad"
           << ", sols/inst "
           << (instances ? static_cast<double>(solutions) / static_cast<double>(instances) : 0.0)
           << ", worst residual " << worstResidual;
        if (threw)
            os << ", threw " << threw;
        if (tooMany)
            os << ", >4 solutions " << tooMany;
        if (duplicated)
            os << ", with duplicates " << duplicated;
        if (badResidual)
            os << ", with a residual > limit " << badResidual;
        return os.str();
    }
};

void printStats(const std::string& context, const Stats& s)
{
    std::cout << "[ stats    ] " << context << ": " << s.summary() << std::endl;
    std::string key = context + " " + s.name;
    for (char& c : key)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    ::testing::Test::RecordProperty(key + "_rate", std::to_string(s.rate()));
    ::testing::Test::RecordProperty(key + "_median_error",
                                    std::to_string(quantile(s.bestErrors, 0.5)));
}

// The reproduction of a miss, for the failure message.
std::string reproduction(const Instance& in, const SolveResult& r)
{
    std::ostringstream os;
    os << describe(in);
    os << std::setprecision(17) << "  returned " << r.poses.size() << " solution(s)"
       << (r.threw ? " and threw: " + r.what : std::string()) << "\n";
    for (const Pose& p : r.poses)
    {
        const PoseError e = poseError(in, p.R, p.t);
        os << "    abs err " << e.absolute() << ", rel err " << e.relative() << ", rot "
           << e.rotationAngle << ", residual " << rayResidual(in, p.R, p.t) << "\n";
    }
    return os.str();
}

// Failures of one solver by kind: every index, and full reproductions of the first two.
class Failures
{
public:
    void note(const std::string& kind, const Instance& in, const SolveResult& r)
    {
        Entry& e = kinds_[kind];
        e.indices.push_back(in.index);
        if (e.indices.size() <= 2)
            e.examples += reproduction(in, r);
    }
    std::string text(const std::string& kind) const
    {
        const auto it = kinds_.find(kind);
        if (it == kinds_.end())
            return std::string();
        std::ostringstream os;
        os << kind << ": " << it->second.indices.size() << " instance(s), indices:";
        for (size_t k = 0; k < it->second.indices.size() && k < 40; ++k)
            os << " " << it->second.indices[k];
        if (it->second.indices.size() > 40)
            os << " ...";
        os << "\n" << it->second.examples;
        return os.str();
    }
    std::string all() const
    {
        std::string t;
        for (const auto& kv : kinds_)
            t += text(kv.first);
        return t;
    }
    bool empty() const { return kinds_.empty(); }

private:
    struct Entry
    {
        std::vector<std::uint64_t> indices;
        std::string examples;
    };
    std::map<std::string, Entry> kinds_;
};

// Record the failures of one outcome (our solvers).
void noteFailures(Failures& f, const Instance& in, const SolveResult& r, const Outcome& o,
                  double tolerance, double residualLimit, bool checkDuplicates)
{
    if (!(o.best < tolerance))
        f.note("miss", in, r);
    if (o.worstResidual > residualLimit)
        f.note("residual", in, r);
    if (o.count > 4)
        f.note("more than 4 solutions", in, r);
    if (checkDuplicates && o.duplicate)
        f.note("duplicate solutions", in, r);
    if (o.threw)
        f.note("exception", in, r);
}

constexpr double kPoseTolerance = 1e-6;  // the brief's ||dR||_F + ||dt|| bound
constexpr double kResidualLimit = 1e-6;  // rad; see the file comment
constexpr double kRequiredGeneralRate = 0.99999;

// ================================================================================================
// The generator itself (so that a wrong recipe cannot make the family tests vacuous)
// ================================================================================================

TEST(P3PInstances, EveryFamilyIsConsistentAndDeterministic)
{
    for (Family f : allFamilies())
    {
        SCOPED_TRACE(familyName(f));
        for (std::uint64_t i = 0; i < 300; ++i)
        {
            const Instance in = makeInstance(f, kSeed, i);
            const Instance again = makeInstance(f, kSeed, i);
            ASSERT_EQ(in.X, again.X);
            ASSERT_EQ(in.R, again.R);
            ASSERT_EQ(in.uv, again.uv);
            ASSERT_NEAR((in.R.transpose() * in.R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-14);
            ASSERT_NEAR(in.R.determinant(), 1.0, 1e-14);
            ASSERT_NEAR((in.t + in.R * in.C).norm() / in.scale, 0.0,
                        1e-15 * (1.0 + in.C.norm() / in.scale));
            for (int k = 0; k < 4; ++k)
            {
                const Eigen::Vector3d xc = in.R * (in.X.col(k) - in.C);
                ASSERT_GT(xc.z(), 0.0);
                ASSERT_NEAR(in.bearings.col(k).norm(), 1.0, 1e-15);
                ASSERT_LT(angleBetween(xc, in.bearings.col(k)), 1e-15);
                const Eigen::Vector3d p = in.K * (xc / xc.z());
                ASSERT_LT((p.head<2>() - in.uv.col(k)).norm(), 1e-9);
            }
            // The true n = R3 / R1 is a root of the quartic (checks zengWangQuartic too).
            const std::array<double, 5> N = zengWangQuartic(in.objectPoints3(), in.bearings3());
            const double n = (in.X.col(2) - in.C).norm() / (in.X.col(0) - in.C).norm();
            double value = 0.0, magnitude = 0.0, power = 1.0;
            for (int k = 4; k >= 0; --k, power *= n)
            {
                value += N[k] * power;
                magnitude += std::abs(N[k] * power);
            }
            ASSERT_LT(std::abs(value), 1e-11 * magnitude);
        }
    }
    EXPECT_NE(makeInstance(Family::General, kSeed, 0).X,
              makeInstance(Family::General, kSeed + 1, 0).X);
    EXPECT_NE(makeInstance(Family::General, kSeed, 0).X, makeInstance(Family::General, kSeed, 1).X);
}

TEST(P3PInstances, FamiliesHaveTheirDefiningFeature)
{
    const Eigen::Matrix3d F = cvToPhotogrammetric();
    size_t doubleRoots = 0, tetrahedraExact = 0, isoscelesDoubleRoots = 0;
    for (std::uint64_t i = 0; i < 300; ++i)
    {
        {  // vertical plane: the normal of the control triangle is horizontal
            const Instance in = makeInstance(Family::VerticalPlane, kSeed, i);
            const Circumcircle cc = circumcircle(in.X.col(0), in.X.col(1), in.X.col(2));
            EXPECT_LT(std::abs(cc.normal.z()), 1e-12);
            if (in.variant == 0)
            {
                EXPECT_TRUE(in.X(0, 0) == in.X(0, 1) && in.X(0, 1) == in.X(0, 2));
            }
            if (in.variant == 1)
            {
                EXPECT_TRUE(in.X(1, 0) == in.X(1, 1) && in.X(1, 1) == in.X(1, 2));
            }
        }
        for (Family f : {Family::N1Zero, Family::N5Zero})
        {  // the leading (N1) or trailing (N5) coefficient of the quartic vanishes
            const Instance in = makeInstance(f, kSeed, i);
            const std::array<double, 5> N = zengWangQuartic(in.objectPoints3(), in.bearings3());
            const double c = f == Family::N1Zero ? N[0] : N[4];
            const double limit = in.variant == 0 ? 1e-13 : 100.0 * in.param + 1e-13;
            EXPECT_LT(std::abs(c), limit * maxAbs(N)) << familyName(f) << " " << i;
        }
        {  // double root: Q(1) = Q'(1) = 0 for the exact regular tetrahedron
            const Instance in = makeInstance(Family::DoubleRoot, kSeed, i);
            const std::array<double, 5> N = zengWangQuartic(in.objectPoints3(), in.bearings3());
            const double q = N[0] + N[1] + N[2] + N[3] + N[4];
            const double dq = 4 * N[0] + 3 * N[1] + 2 * N[2] + N[3];
            const bool exact = (in.variant & 2) != 0;
            EXPECT_LT(std::abs(q), (exact ? 1e-12 : 100.0 * in.param) * maxAbs(N)) << i;
            if (exact && std::abs(dq) < 1e-10 * maxAbs(N))
                ++((in.variant & 4) ? isoscelesDoubleRoots : doubleRoots);
            if ((in.variant & 7) == 3)  // exact regular tetrahedron
            {
                ++tetrahedraExact;
                EXPECT_LT(std::abs(dq), 1e-10 * maxAbs(N)) << i;
            }
        }
        {  // the rotation axis lies in the plane of two rays (or along one)
            const Instance in = makeInstance(Family::AxisInRayPlane, kSeed, i);
            const int frame = in.variant / 10, pair = in.variant % 10;
            static const int pi_[3] = {0, 1, 0}, pj_[3] = {1, 2, 2};
            const bool pg = (frame & 1) != 0;
            const Eigen::Matrix3d Rk = pg ? Eigen::Matrix3d(F * in.R) : in.R;
            const Eigen::AngleAxisd aa(Rk);
            const Eigen::Vector3d ai = (in.X.col(pi_[pair]) - in.C).normalized();
            const Eigen::Vector3d aj = (in.X.col(pj_[pair]) - in.C).normalized();
            EXPECT_LT(std::abs(aa.axis().dot(ai.cross(aj).normalized())), 1e-12);
            if (frame >= 2)
            {
                EXPECT_LT(aa.axis().cross(ai).norm(), 1e-12);
            }
            EXPECT_NEAR(aa.angle(), in.param, 1e-12);
        }
        {  // rotation angles near 0 and 180 degrees, in the frame the variant says
            const Instance a = makeInstance(Family::RotationNear0, kSeed, i);
            const Eigen::Matrix3d Ra = (a.variant & 1) ? Eigen::Matrix3d(F * a.R) : a.R;
            EXPECT_NEAR(rotationAngle(Ra), a.param, 1e-15);
            if (a.variant < 2)
            {
                EXPECT_EQ(Ra, Eigen::Matrix3d::Identity());
            }
            const Instance b = makeInstance(Family::RotationNear180, kSeed, i);
            const Eigen::Matrix3d Rb = (b.variant & 1) ? Eigen::Matrix3d(F * b.R) : b.R;
            EXPECT_NEAR(M_PI - rotationAngle(Rb), b.param, 1e-12);
        }
        {  // UTM-sized coordinates, scene of 10-100 m
            const Instance in = makeInstance(Family::LargeCoordinates, kSeed, i);
            EXPECT_GT(in.X.row(0).minCoeff(), 9e4);
            EXPECT_GT(in.X.row(1).minCoeff(), 9e4);
            EXPECT_LT(in.scale, 200.0);
        }
        {  // nadir: flat ground (exactly equal Z), R_pg within a few degrees of a kappa rotation
            const Instance in = makeInstance(Family::Nadir, kSeed, i);
            EXPECT_TRUE(in.X(2, 0) == in.X(2, 1) && in.X(2, 1) == in.X(2, 2) &&
                        in.X(2, 2) == in.X(2, 3));
            const Eigen::Matrix3d Rpg = F * in.R;
            EXPECT_GT(Rpg(2, 2), std::cos(10.0 * M_PI / 180.0));
            if (in.param == 0.0 && in.variant == 0)
            {
                EXPECT_EQ(in.R, Eigen::Matrix3d(F));  // R_cv = diag(1, -1, -1) exactly
            }
        }
        {  // danger cylinder: the station sits at the requested distance
            Options o;
            o.cylinderDistance = 1e-4;
            const Instance in = makeInstance(Family::DangerCylinder, kSeed, i, o);
            EXPECT_NEAR(cylinderPosition(in.objectPoints3(), in.C).rho, 1e-4, 1e-12);
            const Instance d = makeInstance(Family::DangerCylinder, kSeed, i);
            EXPECT_NEAR(cylinderPosition(d.objectPoints3(), d.C).rho, d.param, 1e-12);
        }
    }
    EXPECT_GT(tetrahedraExact, 0u);
    EXPECT_GE(doubleRoots, tetrahedraExact);
    EXPECT_GT(isoscelesDoubleRoots, 0u);
    std::cout << "[ stats    ] DoubleRoot: of 300 instances, " << doubleRoots
              << " exact equilateral and " << isoscelesDoubleRoots
              << " exact isosceles ones have Q(1) = Q'(1) = 0" << std::endl;
}

// ================================================================================================
// General family, 100,000 noise-free instances
// ================================================================================================

constexpr size_t kGeneralCount = 100000;

void checkGeneral(const NamedSolver& solver, size_t count)
{
    Stats st;
    st.name = solver.name;
    Failures failures;
    for (size_t i = 0; i < count; ++i)
    {
        const Instance in = makeInstance(Family::General, kSeed, i);
        const SolveResult r = solver.solve(in);
        const Outcome o = evaluate(in, r, Measure::Absolute);
        st.add(i, o, kPoseTolerance, kResidualLimit);
        noteFailures(failures, in, r, o, kPoseTolerance, kResidualLimit, true);
    }
    printStats("General", st);
    const size_t required =
        static_cast<size_t>(std::ceil(kRequiredGeneralRate * static_cast<double>(count)));
    EXPECT_GE(st.found, required) << failures.text("miss");
    EXPECT_EQ(st.badResidual, 0u) << "residual limit " << kResidualLimit << " rad; "
                                  << failures.text("residual");
    EXPECT_EQ(st.tooMany, 0u) << failures.text("more than 4 solutions");
    EXPECT_EQ(st.duplicated, 0u) << failures.text("duplicate solutions");
    EXPECT_EQ(st.threw, 0u) << failures.text("exception");
    EXPECT_LT(quantile(st.angleErrors, 0.5), 1e-13);
    if (!failures.empty())
        std::cout << "[ stats    ] " << solver.name << " on General (seed " << kSeed << "):\n"
                  << failures.all();
}

TEST(P3PRandom, EntryFindsTheTruePoseInGeneralInstances)
{
    checkGeneral(oursEntry(), kGeneralCount);
}

TEST(P3PRandom, CoreFindsTheTruePoseInGeneralInstances) { checkGeneral(oursCore(), kGeneralCount); }

TEST(P3PRandom, CoreOnPhotogrammetricRaysFindsTheTruePose) { checkGeneral(oursCorePg(), 20000); }

TEST(P3PRandom, SpaceResectionFindsTheTruePoseInGeneralInstances)
{
    checkGeneral(oursSpaceResection(), 20000);
}

/* Completeness beyond the true pose: the "clean" solutions of a peer -- residual below 1e-10 rad and
the station at least 1e-3 scale away from every control point (a station next to a control point is
a genuine but hopelessly ill-conditioned solution, which a solver may drop) -- that no solution of
ours matches within 1e-4 (scale-free). Not 1e-6: near the danger cylinder a solution with a 1e-11
residual can still be 2e-6 off (General indices 78158, 92502: cv::solveP3P and p3p_kneip are the
inaccurate ones there); genuinely distinct solutions closer than 1e-4 need a station within ~1e-8
of the cylinder, which 100,000 random instances do not produce. */
constexpr double kSameSolutionDistance = 1e-4;

size_t cleanPeerSolutionsWeLack(const Instance& in, const SolveResult& peer,
                                const SolveResult& ours, std::string* detail = nullptr)
{
    size_t lacking = 0;
    for (const Pose& p : peer.poses)
    {
        if (!(rayResidual(in, p.R, p.t) < 1e-10))
            continue;
        const Eigen::Vector3d C = -p.R.transpose() * p.t;
        double nearest = kInf;
        for (int i = 0; i < 3; ++i)
            nearest = std::min(nearest, (in.X.col(i) - C).norm());
        if (!(nearest > 1e-3 * in.scale))
            continue;
        double closest = kInf;
        for (const Pose& q : ours.poses)
        {
            const Eigen::Vector3d Cq = -q.R.transpose() * q.t;
            closest = std::min(closest, (p.R - q.R).norm() + (C - Cq).norm() / in.scale);
        }
        if (!(closest < kSameSolutionDistance))
        {
            ++lacking;
            if (detail)
            {
                std::ostringstream os;
                os << std::setprecision(17) << "    lacking peer solution: station "
                   << C.transpose() << ", residual " << rayResidual(in, p.R, p.t)
                   << ", rel err to the truth " << poseError(in, p.R, p.t).relative()
                   << ", distance to our nearest " << closest << "\n";
                *detail += os.str();
            }
        }
    }
    return lacking;
}

// Every instance a peer solves is solved by our cv:: entry too, and every clean solution a peer
// returns is among ours.
TEST(P3PRandom, EverythingAPeerSolvesWeSolveToo)
{
    const std::vector<NamedSolver> others = peers();
    Stats ours;
    ours.name = oursEntry().name;
    std::vector<Stats> st(others.size());
    std::vector<size_t> peerOnly(others.size(), 0), lacking(others.size(), 0);
    std::string repro, lackingRepro;
    for (size_t k = 0; k < others.size(); ++k)
        st[k].name = others[k].name;
    for (size_t i = 0; i < kGeneralCount; ++i)
    {
        const Instance in = makeInstance(Family::General, kSeed, i);
        const SolveResult mine = solveOursEntry(in);
        const Outcome om = evaluate(in, mine, Measure::Absolute);
        ours.add(i, om, kPoseTolerance, kResidualLimit);
        for (size_t k = 0; k < others.size(); ++k)
        {
            const SolveResult theirs = others[k].solve(in);
            const Outcome o = evaluate(in, theirs, Measure::Absolute);
            st[k].add(i, o, kPoseTolerance, kResidualLimit);
            std::string detail;
            const size_t lack = cleanPeerSolutionsWeLack(in, theirs, mine, &detail);
            lacking[k] += lack;
            if (lack && lackingRepro.size() < 8000)
                lackingRepro += others[k].name + " has " + std::to_string(lack) +
                                " clean solution(s) we lack:\n" + reproduction(in, mine) + detail;
            if (o.best < kPoseTolerance && !(om.best < kPoseTolerance))
            {
                ++peerOnly[k];
                if (repro.size() < 20000)
                    repro += others[k].name + " solved it:\n" + reproduction(in, mine);
            }
        }
    }
    printStats("General", ours);
    for (size_t k = 0; k < others.size(); ++k)
    {
        printStats("General", st[k]);
        std::cout << "[ stats    ] General: " << others[k].name
                  << " solved, we did not: " << peerOnly[k]
                  << "; its clean solutions that we lack: " << lacking[k] << std::endl;
        EXPECT_EQ(peerOnly[k], 0u) << others[k].name << "\n" << repro;
        EXPECT_EQ(lacking[k], 0u) << others[k].name << "\n" << lackingRepro;
    }
}

// ================================================================================================
// The families of doc/p3p.md's table "Robustness: what this code does and why", 1,000 instances each
// ================================================================================================

struct FamilyCase
{
    Family family;
    // Tolerance on ||dR||_F + ||dC|| / scale, and why (see kFamilyCases).
    double tolerance;
};

std::ostream& operator<<(std::ostream& os, const FamilyCase& c)
{
    return os << familyName(c.family);
}

/* Tolerances. Every one of these families is built well-conditioned as a P3P problem (triangle
angles >= 15-20 deg, station >= 0.1 r from the danger cylinder and >= 0.2 r off the plane of the
points; see p3p_instances.hpp): the pose is a smooth function of the rays with a moderate
condition number, so a backward-stable solver lands within ~1e-12 (measured: the worst of 1,000
is <= 5e-12 for ours in every one of these families, and OpenGV's p3p_kneip, an independent
solver, passes 1e-9 in 996-1000 of 1,000). The special feature of each family only defeats
particular steps of an algorithm:
 - VerticalPlane, AxisInRayPlane: a wrong pivot / a zero divisor gives NaN or O(1) errors;
 - N1Zero, N5Zero: Ferrari divides by N1 (or 1/n by N5): O(1) errors or lost roots;
 - DoubleRoot: dropped complex-looking roots (O(1)) or the sqrt(eps) ~ 1.5e-8 root error;
 - RotationNear0/180: arccos/sqrt near the end points: 1e-8 (doc/p3p.md, Robustness);
 - Nadir: the same end-point loss (R_pg ~ I, R_cv ~ 180 deg about x) plus a horizontal plane.
1e-9 sits four orders above what a correct solver achieves and below every one of those failure
modes (including the documented 1e-8 of the angle end points). The scale-free measure makes it
meaningful for aerial scenes (scale ~ 300-3000 m).
 - LargeCoordinates: relative to the scene (10-100 m) with coordinates ~1e6 m; the input itself is
   only known to eps * 1e6 ~ 1e-10 m, i.e. 1e-11..1e-12 of the scene, and a naive sphere
   intersection loses everything (10 % missed, doc/p3p.md, Robustness). 1e-8 leaves two to three orders of
   margin over the representation limit (measured worst: 7e-11 ours, 2.6e-9 p3p_kneip). */
const FamilyCase kFamilyCases[] = {
    {Family::VerticalPlane, 1e-9},   {Family::N1Zero, 1e-9},
    {Family::N5Zero, 1e-9},          {Family::DoubleRoot, 1e-9},
    {Family::AxisInRayPlane, 1e-9},  {Family::RotationNear0, 1e-9},
    {Family::RotationNear180, 1e-9}, {Family::LargeCoordinates, 1e-8},
    {Family::Nadir, 1e-9},
};

constexpr size_t kFamilyCount = 1000;

class P3PFamily : public ::testing::TestWithParam<FamilyCase>
{};

TEST_P(P3PFamily, NoMisses)
{
    const FamilyCase fc = GetParam();
    const std::vector<NamedSolver> mine = {oursEntry(), oursCore(), oursSpaceResection()};
    const std::vector<NamedSolver> others = peers();
    std::vector<Stats> st(mine.size()), pst(others.size());
    std::vector<Failures> failures(mine.size());
    std::vector<size_t> lacking(others.size(), 0);  // clean peer solutions our entry lacks
    std::string lackingRepro;
    for (size_t k = 0; k < mine.size(); ++k)
        st[k].name = mine[k].name;
    for (size_t k = 0; k < others.size(); ++k)
        pst[k].name = others[k].name;
    for (size_t i = 0; i < kFamilyCount; ++i)
    {
        const Instance in = makeInstance(fc.family, kSeed, i);
        SolveResult entry;
        for (size_t k = 0; k < mine.size(); ++k)
        {
            const SolveResult r = mine[k].solve(in);
            if (k == 0)
                entry = r;
            const Outcome o = evaluate(in, r, Measure::Relative);
            st[k].add(i, o, fc.tolerance, kResidualLimit);
            noteFailures(failures[k], in, r, o, fc.tolerance, kResidualLimit, true);
        }
        for (size_t k = 0; k < others.size(); ++k)
        {
            const SolveResult theirs = others[k].solve(in);
            pst[k].add(i, evaluate(in, theirs, Measure::Relative), fc.tolerance, kResidualLimit);
            std::string detail;
            const size_t lack = cleanPeerSolutionsWeLack(in, theirs, entry, &detail);
            lacking[k] += lack;
            if (lack && lackingRepro.size() < 8000)
                lackingRepro += others[k].name + " has " + std::to_string(lack) +
                                " clean solution(s) we lack:\n" + reproduction(in, entry) + detail;
        }
    }
    for (size_t k = 0; k < mine.size(); ++k)
    {
        printStats(familyName(fc.family), st[k]);
        const std::string who = mine[k].name + " on " + familyName(fc.family) + ", ";
        EXPECT_EQ(st[k].missed.size(), 0u)
            << who << "tolerance " << fc.tolerance << "; " << failures[k].text("miss");
        EXPECT_EQ(st[k].badResidual, 0u) << who << failures[k].text("residual");
        EXPECT_EQ(st[k].tooMany, 0u) << who << failures[k].text("more than 4 solutions");
        EXPECT_EQ(st[k].duplicated, 0u) << who << failures[k].text("duplicate solutions");
        EXPECT_EQ(st[k].threw, 0u) << who << failures[k].text("exception");
    }
    for (size_t k = 0; k < others.size(); ++k)  // the peers at the same tolerance, for information
    {
        printStats(familyName(fc.family), pst[k]);
        std::cout << "[ stats    ] " << familyName(fc.family) << ": clean solutions of "
                  << others[k].name << " that our entry lacks: " << lacking[k] << std::endl;
        EXPECT_EQ(lacking[k], 0u) << others[k].name << " on " << familyName(fc.family) << "\n"
                                  << lackingRepro;
    }
}

INSTANTIATE_TEST_SUITE_P(RobustnessTable, P3PFamily, ::testing::ValuesIn(kFamilyCases),
                         [](const ::testing::TestParamInfo<FamilyCase>& info) {
                             return std::string(familyName(info.param.family));
                         });

// ================================================================================================
// Near the danger cylinder: misses vs the distance, ours against cv::solveP3P (SOLVEPNP_P3P)
// ================================================================================================

TEST(P3PDangerCylinder, OursMissesNoMoreThanOpenCV)
{
    // The P3P itself degenerates on the cylinder (two solutions merge; the error of any solver grows
    // like eps / rho, ~sqrt(eps) at rho = 0), so misses are expected close to it and the test
    // compares: with the scale-free tolerance 1e-6, ours may miss no more than cv::solveP3P.
    const double tolerance = 1e-6;
    const double distances[] = {1e-1, 1e-2, 1e-3, 1e-4, 1e-6, 1e-8, 0.0};
    const std::vector<NamedSolver> others = peers();
    size_t oursTotal = 0, cvTotal = 0;
    for (double rho : distances)
    {
        Options opt;
        Stats ours;
        ours.name = oursEntry().name;
        std::vector<Stats> pst(others.size());
        for (size_t k = 0; k < others.size(); ++k)
            pst[k].name = others[k].name;
        Failures failures;
        for (size_t i = 0; i < kFamilyCount; ++i)
        {
            // alternate the side of the cylinder: inside and outside
            opt.cylinderDistance = (i & 1) ? rho : -rho;
            const Instance in = makeInstance(Family::DangerCylinder, kSeed, i, opt);
            const SolveResult r = solveOursEntry(in);
            const Outcome o = evaluate(in, r, Measure::Relative);
            ours.add(i, o, tolerance, kResidualLimit);
            // Genuine solutions merge on the cylinder, so duplicates are not checked here.
            noteFailures(failures, in, r, o, tolerance, kResidualLimit, false);
            for (size_t k = 0; k < others.size(); ++k)
                pst[k].add(i, evaluate(in, others[k].solve(in), Measure::Relative), tolerance,
                           kResidualLimit);
        }
        std::ostringstream ctx;
        ctx << "DangerCylinder rho=" << rho;
        printStats(ctx.str(), ours);
        for (const Stats& s : pst)
            printStats(ctx.str(), s);
        oursTotal += ours.missed.size();
        const auto cvP3P = std::find_if(pst.begin(), pst.end(), [](const Stats& s) {
            return s.name == "cv::solveP3P SOLVEPNP_P3P";
        });
        ASSERT_NE(cvP3P, pst.end());
        cvTotal += cvP3P->missed.size();
        EXPECT_EQ(ours.threw, 0u) << ctx.str() << " " << failures.text("exception");
        EXPECT_EQ(ours.tooMany, 0u) << ctx.str() << " " << failures.text("more than 4 solutions");
        EXPECT_EQ(ours.badResidual, 0u) << ctx.str() << " " << failures.text("residual");
        if (rho >= 1e-4)  // far enough for every correct solver: errors ~eps/rho << tolerance
        {
            EXPECT_EQ(ours.missed.size(), 0u) << ctx.str() << " " << failures.text("miss");
        }
    }
    std::cout << "[ stats    ] DangerCylinder total misses: ours " << oursTotal
              << ", cv::solveP3P SOLVEPNP_P3P " << cvTotal << std::endl;
    EXPECT_LE(oursTotal, cvTotal);
}

}  // namespace
