// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Robust pose: the Zeng-Wang P3P as the minimal solver of the generic RANSAC engine (ransac_engine.hpp),
// samples of three, the fourth-point check of Zeng & Wang / Fischler & Bolles as a selection among
// the P3P's solutions, MSAC scoring with SPRT early rejection, local optimisation and a final
// refinement with a Cauchy loss (pose_refinement.cpp); and the cv:: entry point.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "array_io.hpp"
#include "p3p_core.hpp"
#include "pope.hpp"
#include "pose_refinement.hpp"
#include "precomp.hpp"
#include "ransac.hpp"
#include "ransac_engine.hpp"

namespace cv {
namespace resection {

namespace {

/** The Cauchy scale of the final refinement, as a multiple of the threshold: the loss
rho(r^2) = c^2 log(1 + r^2 / c^2), c = kCauchyShare * threshold, weighs a point at the threshold
by 1 / (1 + 1/4) = 0.8 against one without error. Measured on the scenes of perf_pnp_ransac
(Gaussian inlier noise of a quarter of the threshold, outliers uniform in the image): c = 2 t
gives the median rotation errors of least squares within 1 % in every row, c = t is 3 % and
c = t / 2 11-14 % less accurate (it down-weights good inliers of such noise). */
constexpr double kCauchyShare = 2.0;

// The P3P pose estimator of the RANSAC engine. Image points are undistorted normalised
// coordinates; residuals are in pixels through scale = (fx, fy). Samples of three: the sampling
// probability, and so every bound of the engine, is that of the P3P's three points.
//
// The fourth-point check (Zeng & Wang; Fischler & Bolles), when on, does not veto a sample: a
// fourth point, a seeded function of the three (fourthPoint()), selects among the P3P's up to four
// solutions those it supports (within the threshold), and only these are scored; when it supports
// none (it is an outlier, or the sample is), every solution is scored. The model of an
// outlier-free sample is so dropped only when an outlier fourth point fits a wrong solution but
// not the right one (probability about the share of the image a threshold disc covers), and a
// clean sample with an inlier fourth point costs one model instead of up to four.
class PoseEstimator
{
public:
    using Model = core::CameraPose;
    static constexpr int kMaxModels = 4;

    PoseEstimator(const std::vector<Eigen::Vector3d>& X, const std::vector<Eigen::Vector2d>& x,
                  const Eigen::Vector2d& scale, double skew, bool fourthPointCheck,
                  double threshold)
        : X_(X),
          x_(x),
          scale_(scale),
          skew_(skew),
          fourthPointCheck_(fourthPointCheck && X.size() >= 4),
          threshold2_(threshold * threshold),
          imageArea_(pixelBoxArea(x, scale, skew))
    {
        solutions_.reserve(4);
    }

    int sampleSize() const { return 3; }
    int pointCount() const { return static_cast<int>(X_.size()); }

    // Repeated object or image points, or collinear object points, make no resection.
    bool degenerate(const int* s) const
    {
        const Eigen::Vector3d a = X_[s[1]] - X_[s[0]], b = X_[s[2]] - X_[s[0]];
        const double scale = std::max({a.squaredNorm(), b.squaredNorm(), (a - b).squaredNorm()});
        if (!(scale > 0.0) || a.cross(b).squaredNorm() <= 1e-20 * scale * scale)
            return true;
        for (int i = 0; i < 3; ++i)
            for (int j = i + 1; j < 3; ++j)
                if ((x_[s[i]] - x_[s[j]]).squaredNorm() <= 1e-24)
                    return true;
        return false;
    }

    int solveMinimal(const int* s, Model* out) const
    {
        Eigen::Matrix3d P, B;
        for (int k = 0; k < 3; ++k)
        {
            P.col(k) = X_[s[k]];
            B.col(k) = Eigen::Vector3d(x_[s[k]].x(), x_[s[k]].y(), 1.0);
        }
        solutions_.clear();
        const int n = core::solveP3PZengWang(P, B, solutions_);
        for (int k = 0; k < n; ++k)
        {
            out[k].R = solutions_[k].R;
            out[k].t = -(solutions_[k].R * solutions_[k].station);
        }
        return fourthPointCheck_ ? selectByFourthPoint(fourthPoint(s), out, n) : n;
    }

    // Every model is scored: the fourth point selects in solveMinimal() and vetoes nothing.
    bool acceptModel(const Model&, const int*, double) const { return true; }

    double squaredResidual(const Model& m, int i) const
    {
        const Eigen::Vector3d Xc = m.R * X_[i] + m.t;
        if (!(Xc.z() > 0.0))
            return std::numeric_limits<double>::infinity();
        // Pixel error K (x_pred - x): (fx dx + s dy, fy dy) for K = [fx s cx; 0 fy cy; 0 0 1].
        const double iz = 1.0 / Xc.z();
        const double dx = Xc.x() * iz - x_[i].x(), dy = Xc.y() * iz - x_[i].y();
        const double du = scale_.x() * dx + skew_ * dy, dv = scale_.y() * dy;
        return du * du + dv * dv;
    }

    // The least support that chance does not explain: besides the s points of its sample, a wrong
    // model catches each of the other n - s points with probability p0 = (area of the threshold
    // disc) / (area of the image points' bounding box), p0 = 1 when the disc is the larger; over
    // `models` scored models, k more inliers arise by chance with probability
    // models * P(Poisson((n - s) p0) >= k). Returns s + the smallest k that makes this at most 1 %,
    // and at least 4 (core::chanceSupport).
    int minimumSupport(double threshold, double models) const
    {
        const double disc = CV_PI * threshold * threshold;
        const double p0 = imageArea_ > disc ? disc / imageArea_ : 1.0;
        return core::chanceSupport(pointCount(), sampleSize(), p0, models, 4);
    }

    bool refine(const std::vector<int>& inliers, Model& m) const
    {
        Eigen::Matrix2d A;
        A << scale_.x(), skew_, 0.0, scale_.y();
        return core::refinePose(X_.data(), x_.data(), inliers.data(),
                                static_cast<int>(inliers.size()), A, m);
    }

    // The final refinement: the Cauchy loss of scale `scale` pixels on the inliers of m within the
    // threshold, re-selected from the refined pose while that changes them (at most 3 rounds), so
    // that the pose returned minimises the loss over the inliers returned when the set settled.
    void refineRobustly(Model& m, double scale, std::vector<int>& inliers) const
    {
        Eigen::Matrix2d A;
        A << scale_.x(), skew_, 0.0, scale_.y();
        std::vector<int> previous;
        for (int round = 0; round < 3; ++round)
        {
            collect(m, inliers);
            if (inliers.size() < 3 || inliers == previous)
                return;
            previous = inliers;
            core::refinePose(X_.data(), x_.data(), inliers.data(), static_cast<int>(inliers.size()),
                             A, m, 20, scale);
        }
        collect(m, inliers);
    }

    // The points within the threshold of m, ascending.
    void collect(const Model& m, std::vector<int>& inliers) const
    {
        inliers.clear();
        for (int i = 0, n = pointCount(); i < n; ++i)
            if (squaredResidual(m, i) <= threshold2_)
                inliers.push_back(i);
    }

private:
    /** The fourth point of a sample: uniform over the other points, a fixed function of the three
    indices (SplitMix64 of their packed values), so the same seed draws the same on every platform
    and the three are those of a run without the check. */
    int fourthPoint(const int* s) const
    {
        const std::uint64_t key = (static_cast<std::uint64_t>(s[0]) << 42) ^
                                  (static_cast<std::uint64_t>(s[1]) << 21) ^
                                  static_cast<std::uint64_t>(s[2]);
        core::SplitMix64 g(key ^ 0x4650434845434Bull);
        int j = static_cast<int>(g.uniform(static_cast<std::uint32_t>(pointCount() - 3)));
        int sorted[3] = {s[0], s[1], s[2]};
        std::sort(sorted, sorted + 3);
        for (int k : sorted)  // skip the sample's indices: j-th of the other points
            j += j >= k ? 1 : 0;
        return j;
    }

    // Keeps (in front, in order) the solutions that point i supports, if any; returns their count.
    int selectByFourthPoint(int i, Model* models, int count) const
    {
        int kept = 0;
        for (int k = 0; k < count; ++k)
            if (squaredResidual(models[k], i) <= threshold2_)
            {
                if (kept != k)
                    models[kept] = models[k];
                ++kept;
            }
        return kept > 0 ? kept : count;
    }

    // Area of the bounding box of the pixels (fx x + s y, fy y) of the normalised points x.
    static double pixelBoxArea(const std::vector<Eigen::Vector2d>& x, const Eigen::Vector2d& scale,
                               double skew)
    {
        double umin = HUGE_VAL, umax = -HUGE_VAL, vmin = HUGE_VAL, vmax = -HUGE_VAL;
        for (const Eigen::Vector2d& p : x)
        {
            const double u = scale.x() * p.x() + skew * p.y(), v = scale.y() * p.y();
            umin = std::min(umin, u);
            umax = std::max(umax, u);
            vmin = std::min(vmin, v);
            vmax = std::max(vmax, v);
        }
        return (umax - umin) * (vmax - vmin);
    }

    const std::vector<Eigen::Vector3d>& X_;
    const std::vector<Eigen::Vector2d>& x_;
    Eigen::Vector2d scale_;
    double skew_;
    bool fourthPointCheck_;
    double threshold2_;
    double imageArea_;
    mutable std::vector<core::P3PSolution> solutions_;  // scratch of one call; not shared
};

}  // namespace

bool solvePnPRansac(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
                    InputArray distCoeffs, OutputArray rvec, OutputArray tvec, OutputArray inliers,
                    const RansacParams& params, RansacReport& report)
{
    CV_INSTRUMENT_REGION();
    const core::RansacOptions opt = detail::ransacOptions(params, "solvePnPRansac");
    detail::checkFloatOutput(rvec, "rvec");
    detail::checkFloatOutput(tvec, "tvec");
    detail::checkIndexOutput(inliers, "inliers");
    report = RansacReport();
    std::vector<double> Xbuf = detail::readPointList(objectPoints, 3, "objectPoints");
    std::vector<double> xbuf = detail::readPointList(imagePoints, 2, "imagePoints");
    const int n = static_cast<int>(Xbuf.size() / 3);
    if (static_cast<int>(xbuf.size() / 2) != n)
        CV_Error(Error::StsBadSize, format("imagePoints has %d points but objectPoints has %d",
                                           static_cast<int>(xbuf.size() / 2), n));
    if (n < 4)
        CV_Error(Error::StsBadSize,
                 format("solvePnPRansac: at least 4 points are needed, %d were given", n));
    const Matx33d K = detail::readCameraMatrix(cameraMatrix);
    const bool distorted = detail::readDistortion(distCoeffs);
    detail::normalisePixels(xbuf.data(), n, K, distCoeffs, distorted);

    std::vector<Eigen::Vector3d> X(n);
    std::vector<Eigen::Vector2d> x(n);
    for (int i = 0; i < n; ++i)
    {
        X[i] = Eigen::Vector3d(Xbuf[3 * i], Xbuf[3 * i + 1], Xbuf[3 * i + 2]);
        x[i] = Eigen::Vector2d(xbuf[2 * i], xbuf[2 * i + 1]);
    }
    const PoseEstimator estimator(X, x, Eigen::Vector2d(K(0, 0), K(1, 1)), K(0, 1),
                                  params.fourthPointCheck, opt.threshold);
    core::CameraPose pose;
    std::vector<int> inlierIndices;
    core::RansacStats stats;
    // With refine the Cauchy refinement below is the final one (it starts from the locally
    // optimised best model, the least-squares fit of its inliers), in place of the engine's.
    core::RansacOptions loop = opt;
    loop.refine = opt.refine && !opt.localOptimization;
    bool found = core::ransac(estimator, loop, pose, inlierIndices, stats);
    if (found && opt.refine)
    {
        estimator.refineRobustly(pose, kCauchyShare * opt.threshold, inlierIndices);
        found = inlierIndices.size() >= 3;
    }
    const int support = estimator.minimumSupport(opt.threshold, stats.modelsScored);
    const bool ok = found && static_cast<int>(inlierIndices.size()) >= support;
    detail::reportLoopStatistics(stats, support, report);
    if (!ok)
    {
        detail::clearOutput(rvec);
        detail::clearOutput(tvec);
        detail::clearOutput(inliers);
        return false;
    }
    double sum = 0.0;
    for (int i : inlierIndices)
        sum += estimator.squaredResidual(pose, i);
    report.inlierCount = static_cast<int>(inlierIndices.size());
    report.rmsError = std::sqrt(sum / inlierIndices.size());
    report.success = true;

    const Eigen::Vector3d r = core::rotationVector(pose.R);
    detail::writeVector(rvec, Vec3d(r.x(), r.y(), r.z()), "rvec");
    detail::writeVector(tvec, Vec3d(pose.t.x(), pose.t.y(), pose.t.z()), "tvec");
    detail::writeIndices(inliers, inlierIndices);
    return true;
}

bool solvePnPRansac(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
                    InputArray distCoeffs, OutputArray rvec, OutputArray tvec, OutputArray inliers,
                    const RansacParams& params)
{
    RansacReport report;
    return solvePnPRansac(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec, inliers,
                          params, report);
}

}  // namespace resection
}  // namespace cv
