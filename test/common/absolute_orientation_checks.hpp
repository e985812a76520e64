// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Shared test helpers of test_absolute_orientation*.cpp: random similarities with known truth
// (Random, makeProblem), their rotation error and spread, the "[ stats    ]" lines, conversions.
#ifndef RESECTION_TEST_ABSOLUTE_ORIENTATION_CHECKS_HPP
#define RESECTION_TEST_ABSOLUTE_ORIENTATION_CHECKS_HPP

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "random.hpp"

namespace abstest {

namespace rs = cv::resection;
namespace core = cv::resection::core;

inline constexpr std::uint64_t kSeed = 19930624u;

#if defined(__SANITIZE_ADDRESS__)
inline constexpr int kTrialDivisor = 4;
#else
inline constexpr int kTrialDivisor = 1;
#endif

inline int trials(int n) { return std::max(3, n / kTrialDivisor); }

inline void stats(const std::string& line) { std::cout << "[ stats    ] " << line << std::endl; }

inline std::string num(double v)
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

inline Problem makeProblem(Random& rnd, const ProblemOptions& o)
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

inline double rotationError(const Eigen::Matrix3d& R, const Eigen::Matrix3d& Rt)
{
    return Eigen::AngleAxisd(R * Rt.transpose()).angle();
}

inline double objectSpread(const Problem& p)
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

inline std::vector<cv::Point3d> cvPoints(const std::vector<Eigen::Vector3d>& v)
{
    std::vector<cv::Point3d> out;
    for (const Eigen::Vector3d& x : v)
        out.emplace_back(x.x(), x.y(), x.z());
    return out;
}

inline Eigen::Matrix3d toEigen(const cv::Matx33d& m)
{
    Eigen::Matrix3d e;
    cv::cv2eigen(m, e);
    return e;
}

}  // namespace abstest

#endif  // RESECTION_TEST_ABSOLUTE_ORIENTATION_CHECKS_HPP
