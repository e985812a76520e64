// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Shared by the randomised P3P tests (test_p3p_random.cpp, test_p3p_families.cpp): the solvers under
// comparison, the evaluation of their solutions against the truth ("found", "residual", "rotation
// error": see test_p3p_random.cpp's file comment) and the "[ stats ]" reports.
// Includes OpenGV: an includer defines EIGEN_MALLOC_ALREADY_ALIGNED under AddressSanitizer before
// its first Eigen include (see test_p3p_random.cpp).
#ifndef RESECTION_TEST_P3P_RANDOM_CHECKS_HPP
#define RESECTION_TEST_P3P_RANDOM_CHECKS_HPP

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

namespace p3ptest {

using namespace resection_test;

inline constexpr std::uint64_t kSeed = 20240611u;
inline constexpr double kInf = std::numeric_limits<double>::infinity();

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

inline Eigen::Vector3d vec3FromMat(const cv::Mat& m)
{
    cv::Mat d;
    m.reshape(1, 3).convertTo(d, CV_64F);
    return Eigen::Vector3d(d.at<double>(0), d.at<double>(1), d.at<double>(2));
}

inline std::vector<Pose> posesFromRvecs(const std::vector<cv::Mat>& rvecs,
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
inline SolveResult solveOursEntry(const Instance& in)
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
inline SolveResult solveOursSpaceResection(const Instance& in)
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
inline SolveResult solveOursCore(const Instance& in)
{
    SolveResult res;
    std::vector<cv::resection::core::P3PSolution> sols;
    sols.reserve(4);
    cv::resection::core::solveP3PZengWang(in.objectPoints3(), in.bearings3(), sols);
    for (const auto& s : sols)
        res.poses.push_back({s.R, -s.R * s.station});
    return res;
}

inline SolveResult solveOpenCV(const Instance& in, int flags)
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
inline SolveResult solveOpenGV(const Instance& in, bool gao)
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

inline NamedSolver oursEntry() { return {"ours cv::resection::solveP3P", solveOursEntry}; }
inline NamedSolver oursSpaceResection() { return {"ours spaceResection", solveOursSpaceResection}; }
inline NamedSolver oursCore() { return {"ours core (cv bearings)", solveOursCore}; }

inline std::vector<NamedSolver> peers()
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

// Two solutions closer than this (scale-free) are one.
inline constexpr double kDuplicateDistance = 1e-6;

struct Outcome
{
    bool threw = false;
    int count = 0;
    bool duplicate = false;      // two returned solutions within kDuplicateDistance
    double best = kInf;          // best error (by the chosen measure) over the solutions
    double bestAngle = kInf;     // rotation error of that solution
    double worstResidual = 0.0;  // largest residual over the returned solutions
};

inline Outcome evaluate(const Instance& in, const SolveResult& r, Measure m)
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

inline double quantile(std::vector<double> v, double q)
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

inline void printStats(const std::string& context, const Stats& s)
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
inline std::string reproduction(const Instance& in, const SolveResult& r)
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
inline void noteFailures(Failures& f, const Instance& in, const SolveResult& r, const Outcome& o,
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

inline constexpr double kResidualLimit = 1e-6;  // rad; see test_p3p_random.cpp's file comment

/* Completeness beyond the true pose: the "clean" solutions of a peer -- residual below 1e-10 rad and
the station at least 1e-3 scale away from every control point (a station next to a control point is
a genuine but hopelessly ill-conditioned solution, which a solver may drop) -- that no solution of
ours matches within 1e-4 (scale-free). Not 1e-6: near the danger cylinder a solution with a 1e-11
residual can still be 2e-6 off (General indices 78158, 92502: cv::solveP3P and p3p_kneip are the
inaccurate ones there); genuinely distinct solutions closer than 1e-4 need a station within ~1e-8
of the cylinder, which 100,000 random instances do not produce. */
inline constexpr double kSameSolutionDistance = 1e-4;

inline size_t cleanPeerSolutionsWeLack(const Instance& in, const SolveResult& peer,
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

}  // namespace p3ptest

#endif
