// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Independent models of orientBlock(): the relative orientation of a pair of photographs
// (Hattori & Seki 3., eight-point method in RANSAC), with every candidate of a rank-deficient
// (planar) system, for the block to tell apart.
#include "precomp.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>
#include <opencv2/core/eigen.hpp>

#include "block_core.hpp"
#include "opencv2/resection/relative_orientation.hpp"

namespace cv {
namespace resection {
namespace block {

namespace {

Pose poseOfRt(const Matx33d& R, const Vec3d& t)
{
    Pose p;
    cv2eigen(R, p.R);
    p.C = -p.R.transpose() * Eigen::Vector3d(t[0], t[1], t[2]);
    return p;
}

bool samePose(const Pose& a, const Pose& b)
{
    const Eigen::Matrix3d d = a.R.transpose() * b.R;
    const double angle = std::acos(std::clamp(0.5 * (d.trace() - 1.0), -1.0, 1.0));
    return angle < 1e-6 && (a.C - b.C).norm() < 1e-6 * std::max(1.0, a.C.norm());
}

void addCandidate(std::vector<Pose>& c, const Pose& p)
{
    for (const Pose& q : c)
        if (samePose(p, q))
            return;
    c.push_back(p);
}

// Every relative orientation of the consensus set `inliers` of the pixels pa, pb as a candidate
// (a failure leaves the RANSAC model alone).
void addConsensusSolutions(const Mat& pa, const Mat& pb, const std::vector<int>& inliers,
                           const Camera& ca, const Camera& cb, std::vector<Pose>& candidates)
{
    Mat qa((int)inliers.size(), 2, CV_64F), qb((int)inliers.size(), 2, CV_64F);
    for (int k = 0; k < (int)inliers.size(); ++k)
    {
        pa.row(inliers[k]).copyTo(qa.row(k));
        pb.row(inliers[k]).copyTo(qb.row(k));
    }
    std::vector<RelativeOrientation> sols;
    try
    {
        relativeOrientation(qa, qb, ca.K, noArray(), cb.K, noArray(), sols);
    }
    catch (const cv::Exception&)
    {
        sols.clear();  // the RANSAC model stands alone
    }
    for (const RelativeOrientation& s : sols)
    {
        Matx33d Rs;
        Vec3d ts;
        relativeOrientationToRt(s, Rs, ts);
        addCandidate(candidates, poseOfRt(Rs, ts));
    }
}

}  // namespace

bool orientPair(const Tracks& t, const std::vector<Camera>& cams, int a, int b,
                const RansacParams& rp, int minCommon, PairOrientation& out, std::string& reason)
{
    out = PairOrientation();
    out.common = commonObservations(t, a, b);
    const int n = (int)out.common.size();
    if (n < minCommon)
    {
        reason = format("shares %d points with photograph %d, an independent model needs %d", n, a,
                        minCommon);
        return false;
    }
    Mat pa(n, 2, CV_64F), pb(n, 2, CV_64F);
    for (int k = 0; k < n; ++k)
    {
        const Eigen::Vector2d& xa = t.obs[out.common[k].first].pixel;
        const Eigen::Vector2d& xb = t.obs[out.common[k].second].pixel;
        pa.at<double>(k, 0) = xa.x(), pa.at<double>(k, 1) = xa.y();
        pb.at<double>(k, 0) = xb.x(), pb.at<double>(k, 1) = xb.y();
    }
    Matx33d R;
    Vec3d tv;
    RelativeOrientation ro;
    std::vector<int> inl;
    try
    {
        if (!findRelativeOrientation(pa, pb, cams[a].K, noArray(), cams[b].K, noArray(), R, tv, ro,
                                     inl, rp))
        {
            reason = format(
                "the relative orientation with photograph %d on %d common points "
                "found no model",
                a, n);
            return false;
        }
    }
    catch (const cv::Exception& e)  // e.g. a zero base: the pair cannot form a model
    {
        reason = format("the relative orientation with photograph %d failed: %s", a, e.err.c_str());
        return false;
    }
    out.inliers = inl;
    addCandidate(out.candidates, poseOfRt(R, tv));
    // A rank-deficient system (planar target) has several solutions of the same support: all of
    // them on the consensus set, for the block to decide.
    if (ro.rankDeficiency > 0 && (int)inl.size() >= 8)
        addConsensusSolutions(pa, pb, inl, cams[a], cams[b], out.candidates);
    out.convergenceDeg = std::acos(std::clamp(R(2, 2), -1.0, 1.0)) * 180.0 / CV_PI;
    return true;
}

}  // namespace block
}  // namespace resection
}  // namespace cv
