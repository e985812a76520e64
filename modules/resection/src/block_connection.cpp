// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// A photograph joins the unified model (Hattori & Seki 4.(1)): as an independent model with an
// oriented photograph, connected through the common points by a 3D similarity (4.(2), eqs.
// 24-32), or by a space resection on the model points; the better fit is kept.
#include "precomp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "absolute_orientation_core.hpp"
#include "block_procedure.hpp"
#include "pose_refinement.hpp"

namespace cv {
namespace resection {
namespace block {

namespace {

struct Fit
{
    Pose pose;
    int inliers = -1;
    double rms = std::numeric_limits<double>::infinity();
    int route = BLOCK_ROUTE_NONE;
    int partner = -1;
    double connectionRms = -1;

    bool betterThan(const Fit& o) const
    {
        return inliers > o.inliers || (inliers == o.inliers && rms < o.rms);
    }
};

// The 3D similarity of the independent model of (a, j) onto the unified model: common points
// placed in both, plus the projection centre of a (the origin of the independent model), fitted,
// then refitted without the pairs beyond 3 times the median residual.
bool connectModel(const Tracks& t, const std::vector<Camera>& cams, const Model& m, int a, int j,
                  const PairOrientation& po, const Pose& rel, core::Similarity& sim)
{
    const Pose origin;
    std::vector<Eigen::Vector3d> ind{Eigen::Vector3d::Zero()}, uni{m.pose[a].C};
    for (int k : po.inliers)
    {
        const Observation& oa = t.obs[po.common[k].first];
        if (!m.placed[oa.point])
            continue;
        Eigen::Vector3d X;
        if (intersectTwo(origin.C, worldRay(cams[a], origin, oa.pixel), rel.C,
                         worldRay(cams[j], rel, t.obs[po.common[k].second].pixel), X))
            ind.push_back(X), uni.push_back(m.X[oa.point]);
    }
    const int n = (int)ind.size();
    if (n < 4 || !core::similarityFit(ind.data(), uni.data(), nullptr, nullptr, n, sim))
        return false;
    std::vector<double> r(n);
    for (int k = 0; k < n; ++k)
        r[k] = std::sqrt(core::squaredResidual(sim, ind[k], uni[k]));
    std::vector<double> sorted = r;
    std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
    const double cut = 3 * sorted[n / 2];
    std::vector<int> keep;
    for (int k = 0; k < n; ++k)
        if (r[k] <= cut)
            keep.push_back(k);
    return (int)keep.size() >= 4 &&
           core::similarityFit(ind.data(), uni.data(), nullptr, keep.data(), (int)keep.size(), sim);
}

// Model connection with the best partners (most common points, not weak links).
Fit connectionFit(const Tracks& t, const std::vector<Camera>& cams, const Settings& s,
                  const Model& m, int j, std::string& reason)
{
    std::vector<std::pair<int, int>> partners;  // (-common, image)
    for (int a = 0; a < t.images; ++a)
        if (m.oriented[a])
            partners.emplace_back(-t.commonCount(a, j), a);
    std::sort(partners.begin(), partners.end());
    Fit best;
    for (size_t k = 0; k < partners.size() && k < 2; ++k)
    {
        const int a = partners[k].second;
        PairOrientation po;
        std::string why;
        if (!orientPair(t, cams, a, j, s.ransac, s.minCommon, po, why))
        {
            reason += (reason.empty() ? "" : "; ") + why;
            continue;
        }
        if (po.convergenceDeg > s.maxConvergenceDeg)
        {
            reason += format("%sweak link with photograph %d: convergence %.1f deg above %.1f deg",
                             reason.empty() ? "" : "; ", a, po.convergenceDeg, s.maxConvergenceDeg);
            continue;
        }
        for (const Pose& rel : po.candidates)
        {
            core::Similarity sim;
            if (!connectModel(t, cams, m, a, j, po, rel, sim))
                continue;
            Fit f;
            f.pose.R = rel.R * sim.R.transpose();
            f.pose.C = sim.t + sim.scale * (sim.R * rel.C);
            f.inliers = countInliers(t, cams[j], m, j, f.pose, s.threshold, f.rms);
            f.route = BLOCK_ROUTE_MODEL_CONNECTION;
            f.partner = a;
            f.connectionRms = sim.rms;
            if (f.betterThan(best))
                best = f;
        }
    }
    return best;
}

}  // namespace

bool addPhotograph(const Tracks& t, const std::vector<Camera>& cams, const Settings& s, Model& m,
                   int j, double& connectionRms)
{
    std::string whyResection, whyConnection;
    Fit best;
    Pose p;
    if (!s.resection)
        whyResection = "not allowed (options.routes)";
    else if (resect(t, cams[j], m, j, s.ransac, s.minModel, p, whyResection))
    {
        best.pose = p;
        best.inliers = countInliers(t, cams[j], m, j, p, s.threshold, best.rms);
        best.route = BLOCK_ROUTE_RESECTION;
    }
    // The independent model (a relative orientation, the costliest step) is formed when the
    // resection failed or leaves over 10 % of the model points the photograph sees unexplained.
    const int seen = (int)m.placedObservations(t, j).size();
    if (!s.connection)
        whyConnection = "not allowed (options.routes)";
    else if (best.inliers < 0 || 10 * best.inliers < 9 * seen)
    {
        const Fit conn = connectionFit(t, cams, s, m, j, whyConnection);
        if (conn.betterThan(best))
            best = conn;
    }
    BlockImage& info = m.info[j];
    if (best.inliers < s.minModel)
    {
        info.reason = format("resection: %s; model connection: %s",
                             whyResection.empty() ? "too few inliers" : whyResection.c_str(),
                             whyConnection.empty() ? "too few inliers" : whyConnection.c_str());
        return false;
    }
    m.oriented[j] = 1;
    m.pose[j] = best.pose;
    for (BlockImage& other : m.info)  // the model grew: the failed photographs get another try
        other.reason.clear();
    info.route = best.route;
    info.partner = best.partner;
    connectionRms = best.connectionRms;
    std::vector<int> fresh;
    for (int o : t.ofImage[j])
        if (!m.placed[t.obs[o].point])
            fresh.push_back(t.obs[o].point);
    intersectPoints(t, cams, m, fresh, s.threshold, s.minAngle);
    if (s.verbose)
        std::fprintf(stderr, "orientBlock: photograph %d by %s (partner %d): %d inliers, %.2f px\n",
                     j, best.route == BLOCK_ROUTE_RESECTION ? "resection" : "model connection",
                     best.partner, best.inliers, best.rms);
    return true;
}

int nextPhotograph(const Tracks& t, const Model& m, const Settings& s)
{
    int best = -1, bestCount = -1;
    for (int j = 0; j < t.images; ++j)
    {
        if (m.oriented[j] || !m.info[j].reason.empty() || t.ofImage[j].empty())
            continue;
        const int n = (int)m.placedObservations(t, j).size();
        if (n > bestCount)
            best = j, bestCount = n;
    }
    (void)s;
    return best;
}

void refineBlock(const Tracks& t, const std::vector<Camera>& cams, const Settings& s, Model& m,
                 int rounds)
{
    std::vector<int> all(t.pointId.size());
    for (size_t p = 0; p < all.size(); ++p)
        all[p] = (int)p;
    for (int r = 0; r < rounds; ++r)
    {
        for (int i = 0; i < t.images; ++i)
        {
            if (!m.oriented[i])
                continue;
            std::vector<Eigen::Vector3d> X;
            std::vector<Eigen::Vector2d> x;
            const Matx33d& K = cams[i].K;
            for (int o : m.placedObservations(t, i))
            {
                const Eigen::Vector3d& P = m.X[t.obs[o].point];
                if (reprojectionError(cams[i], m.pose[i], P, t.obs[o].pixel) > s.threshold)
                    continue;
                X.push_back(P);
                x.emplace_back((t.obs[o].pixel.x() - K(0, 2)) / K(0, 0),
                               (t.obs[o].pixel.y() - K(1, 2)) / K(1, 1));
            }
            if ((int)X.size() < s.minModel)
                continue;
            core::CameraPose cp;
            cp.R = m.pose[i].R;
            cp.t = -cp.R * m.pose[i].C;
            Eigen::Matrix2d A;
            A << K(0, 0), 0, 0, K(1, 1);
            if (core::refinePose(X.data(), x.data(), nullptr, (int)X.size(), A, cp, 20))
                m.pose[i].R = cp.R, m.pose[i].C = -cp.R.transpose() * cp.t;
        }
        intersectPoints(t, cams, m, all, s.threshold, s.minAngle);
    }
}

}  // namespace block
}  // namespace resection
}  // namespace cv
