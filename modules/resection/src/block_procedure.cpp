// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The stages of orientBlock() (Hattori & Seki 4.(1)): the reference model, the connection of
// independent models and the resection of photographs into the unified model, the refinement.
#include "precomp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "block_procedure.hpp"

namespace cv {
namespace resection {
namespace block {

namespace {

// The model of a pair: a at the origin (its camera frame), b at `pose`; the inlier common points
// intersected.
Model modelOfPair(const Tracks& t, const std::vector<Camera>& cams, const Settings& s, int a, int b,
                  const Pose& pose, const PairOrientation& po)
{
    Model m(t.images, (int)t.pointId.size());
    m.oriented[a] = m.oriented[b] = 1;
    m.pose[b] = pose;
    std::vector<int> points;
    for (int k : po.inliers)
        points.push_back(t.obs[po.common[k].first].point);
    intersectPoints(t, cams, m, points, s.threshold, s.minAngle);
    return m;
}

// Observations of the other photographs that a resection on the model explains.
int supportOfModel(const Tracks& t, const std::vector<Camera>& cams, const Settings& s,
                   const Model& m)
{
    int support = 0;
    for (int i = 0; i < t.images; ++i)
    {
        if (m.oriented[i])
            continue;
        Pose p;
        std::string why;
        double rms;
        if (resect(t, cams[i], m, i, s.ransac, s.minModel, p, why))
            support += countInliers(t, cams[i], m, i, p, s.threshold, rms);
    }
    return support;
}

double medianIntersectionAngle(const Tracks& t, const Model& m)
{
    std::vector<double> angles;
    for (size_t p = 0; p < m.placed.size(); ++p)
    {
        if (!m.placed[p])
            continue;
        Eigen::Vector3d d[2];
        int n = 0;
        for (int o : t.ofPoint[p])
            if (m.oriented[t.obs[o].image] && n < 2)
                d[n++] = (m.X[p] - m.pose[t.obs[o].image].C).normalized();
        if (n == 2)
            angles.push_back(std::acos(std::clamp(d[0].dot(d[1]), -1.0, 1.0)));
    }
    if (angles.empty())
        return 0;
    std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
    return angles[angles.size() / 2];
}

// The best-supported model of one pair among its candidates; support -1 when it cannot start.
int bestModelOfPair(const Tracks& t, const std::vector<Camera>& cams, const Settings& s, int a,
                    int b, Model& best, std::string& reason)
{
    PairOrientation po;
    if (!orientPair(t, cams, a, b, s.ransac, s.minCommon, po, reason))
        return -1;
    if (po.convergenceDeg > s.maxConvergenceDeg)
    {
        reason = format("weak link: convergence angle %.1f deg above %.1f deg", po.convergenceDeg,
                        s.maxConvergenceDeg);
        return -1;
    }
    int bestSupport = -1;
    for (const Pose& c : po.candidates)
    {
        Model m = modelOfPair(t, cams, s, a, b, c, po);
        const int support = supportOfModel(t, cams, s, m);
        if (s.verbose)
            std::fprintf(stderr, "orientBlock: model %d-%d candidate: %d points, support %d\n", a,
                         b, (int)std::count(m.placed.begin(), m.placed.end(), 1), support);
        if (support > bestSupport)
            bestSupport = support, best = std::move(m);
    }
    return bestSupport;
}

// The pairs of photographs with common points, most first (ties by index): counted along the
// point tracks, O(sum of squared track lengths), not over every pair of photographs.
std::vector<std::pair<int, Vec2i>> pairsByCommonPoints(const Tracks& t)
{
    std::map<std::pair<int, int>, int> count;
    for (const std::vector<int>& track : t.ofPoint)
        for (size_t u = 0; u < track.size(); ++u)
            for (size_t v = u + 1; v < track.size(); ++v)
            {
                const int a = t.obs[track[u]].image, b = t.obs[track[v]].image;
                ++count[std::make_pair(std::min(a, b), std::max(a, b))];
            }
    std::vector<std::pair<int, Vec2i>> out;
    for (const auto& kv : count)
        out.emplace_back(-kv.second, Vec2i(kv.first.first, kv.first.second));
    std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) {
        return x.first < y.first ||
               (x.first == y.first && (x.second[0] < y.second[0] ||
                                       (x.second[0] == y.second[0] && x.second[1] < y.second[1])));
    });
    return out;
}

}  // namespace

Settings readSettings(const BlockOptions& o, const std::vector<Camera>& cams)
{
    Settings s;
    double diagonal = 0;
    for (const Camera& c : cams)
        diagonal = std::max(diagonal, c.diagonal);
    if (!(std::isfinite(o.inlierThreshold) && o.inlierThreshold < 1e12))
        CV_Error(Error::StsBadArg, format("orientBlock: options.inlierThreshold = %g is not a "
                                          "finite number of pixels",
                                          o.inlierThreshold));
    s.threshold = o.inlierThreshold > 0 ? o.inlierThreshold : 0.01 * diagonal;
    if (!(o.minIntersectionAngleDeg >= 0 && o.minIntersectionAngleDeg < 90))
        CV_Error(Error::StsBadArg,
                 format("orientBlock: options.minIntersectionAngleDeg = %g outside [0, 90)",
                        o.minIntersectionAngleDeg));
    s.minAngle = o.minIntersectionAngleDeg * CV_PI / 180;
    if (!(o.maxConvergenceDeg > 0 && o.maxConvergenceDeg < 180))
        CV_Error(Error::StsBadArg,
                 format("orientBlock: options.maxConvergenceDeg = %g outside (0, 180)",
                        o.maxConvergenceDeg));
    s.maxConvergenceDeg = o.maxConvergenceDeg;
    if (o.minCommonPoints < 8 || o.minModelPoints < 4)
        CV_Error(Error::StsBadArg,
                 format("orientBlock: options.minCommonPoints = %d (>= 8) or minModelPoints = %d "
                        "(>= 4) too small",
                        o.minCommonPoints, o.minModelPoints));
    if (o.routes != 0 && o.routes != BLOCK_ROUTE_MODEL_CONNECTION &&
        o.routes != BLOCK_ROUTE_RESECTION)
        CV_Error(Error::StsBadArg, format("orientBlock: options.routes = %d is not 0, "
                                          "BLOCK_ROUTE_MODEL_CONNECTION or BLOCK_ROUTE_RESECTION",
                                          o.routes));
    s.resection = o.routes != BLOCK_ROUTE_MODEL_CONNECTION;
    s.connection = o.routes != BLOCK_ROUTE_RESECTION;
    s.minCommon = o.minCommonPoints;
    s.minModel = o.minModelPoints;
    if (o.ransacIterations < 1)
        CV_Error(Error::StsBadArg, format("orientBlock: options.ransacIterations = %d is not "
                                          "positive",
                                          o.ransacIterations));
    s.ransac.threshold = s.threshold;
    s.ransac.maxIterations = o.ransacIterations;
    s.ransac.seed = o.seed;
    s.verbose = o.verbose;
    return s;
}

Model startReference(const Tracks& t, const std::vector<Camera>& cams, const Settings& s,
                     const Vec2i& requested, Vec2i& used)
{
    std::vector<Vec2i> pairs;
    if (requested[0] >= 0 || requested[1] >= 0)
    {
        if (requested[0] < 0 || requested[1] < 0 || requested[0] >= t.images ||
            requested[1] >= t.images || requested[0] == requested[1])
            CV_Error(Error::StsBadArg,
                     format("orientBlock: options.referencePair = (%d, %d) is not a pair of "
                            "distinct photographs in [0, %d)",
                            requested[0], requested[1], t.images));
        pairs.push_back(requested);
    }
    else
    {
        // Automatic: the pairs in decreasing number of common points; the first one whose model
        // passes (not a weak link, median intersection angle >= 3 deg) of the first
        // kReferenceAttempts tried.
        const std::vector<std::pair<int, Vec2i>> byCommon = pairsByCommonPoints(t);
        for (size_t k = 0; k < byCommon.size() && k < (size_t)kReferenceAttempts; ++k)
            pairs.push_back(byCommon[k].second);
    }
    std::string reasons;
    for (const Vec2i& p : pairs)
    {
        Model m(0, 0);
        std::string why;
        if (bestModelOfPair(t, cams, s, p[0], p[1], m, why) >= 0)
        {
            if (pairs.size() == 1 || medianIntersectionAngle(t, m) >= 3 * CV_PI / 180)
            {
                used = p;
                return m;
            }
            why = "median intersection angle below 3 deg";
        }
        reasons += format("; (%d, %d): %s", p[0], p[1], why.c_str());
    }
    CV_Error(Error::StsError,
             "orientBlock: no pair of photographs forms a reference model" + reasons);
}

}  // namespace block
}  // namespace resection
}  // namespace cv
