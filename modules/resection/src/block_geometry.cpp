// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The geometric steps of orientBlock(): intersection, resection, relative orientation of a pair.
#include "precomp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Dense>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "block_core.hpp"
#include "opencv2/resection/pnp_ransac.hpp"
#include "opencv2/resection/relative_orientation.hpp"

namespace cv {
namespace resection {
namespace block {

namespace {

Eigen::Vector2d project(const Camera& cam, const Eigen::Vector3d& x)
{
    const Matx33d& K = cam.K;
    return Eigen::Vector2d(K(0, 0) * x.x() / x.z() + K(0, 2), K(1, 1) * x.y() / x.z() + K(1, 2));
}

Pose poseFromRt(const Mat& rvec, const Mat& tvec)
{
    Mat Rm;
    Rodrigues(rvec, Rm);
    Pose p;
    cv2eigen(Rm, p.R);
    Eigen::Vector3d t;
    cv2eigen(tvec.reshape(1, 3), t);
    p.C = -p.R.transpose() * t;
    return p;
}

// Least-squares point closest to the rays (C_k, d_k) with weights w_k (sum w (I - d d^T)).
bool closestPoint(const std::vector<Eigen::Vector3d>& C, const std::vector<Eigen::Vector3d>& d,
                  const std::vector<double>& w, Eigen::Vector3d& X)
{
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (size_t k = 0; k < C.size(); ++k)
    {
        const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - d[k] * d[k].transpose();
        A += w[k] * P;
        b += w[k] * P * C[k];
    }
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d s = svd.singularValues();
    if (!(s[2] > 1e-12 * s[0]))
        return false;
    X = svd.solve(b);
    return X.allFinite();
}

// Whether two of the unit rays are at least `angle` apart (the first such pair ends the search).
bool raysApart(const std::vector<Eigen::Vector3d>& d, double angle)
{
    const double c = std::cos(angle);
    for (size_t a = 0; a < d.size(); ++a)
        for (size_t b = a + 1; b < d.size(); ++b)
            if (d[a].dot(d[b]) <= c)
                return true;
    return angle <= 0;
}

}  // namespace

double reprojectionError(const Camera& cam, const Pose& pose, const Eigen::Vector3d& X,
                         const Eigen::Vector2d& pixel)
{
    const Eigen::Vector3d x = pose.R * (X - pose.C);
    if (!(x.z() > 1e-12 * x.norm()))
        return std::numeric_limits<double>::infinity();
    return (project(cam, x) - pixel).norm();
}

Eigen::Vector3d worldRay(const Camera& cam, const Pose& pose, const Eigen::Vector2d& pixel)
{
    const Matx33d& K = cam.K;
    const Eigen::Vector3d x((pixel.x() - K(0, 2)) / K(0, 0), (pixel.y() - K(1, 2)) / K(1, 1), 1.0);
    return (pose.R.transpose() * x).normalized();
}

int intersectPoint(const Tracks& t, const std::vector<Camera>& cams, const Model& m, int p,
                   double threshold, double minAngle, Eigen::Vector3d& X)
{
    std::vector<int> use;
    for (int o : t.ofPoint[p])
        if (m.oriented[t.obs[o].image])
            use.push_back(o);
    while (use.size() >= 2)
    {
        std::vector<Eigen::Vector3d> C, d;
        for (int o : use)
        {
            const int i = t.obs[o].image;
            C.push_back(m.pose[i].C);
            d.push_back(worldRay(cams[i], m.pose[i], t.obs[o].pixel));
        }
        if (!raysApart(d, minAngle))
            return 0;
        std::vector<double> w(use.size(), 1.0);
        if (!closestPoint(C, d, w, X))
            return 0;
        for (int pass = 0; pass < 2; ++pass)  // weights 1 / distance^2: angular errors
        {
            for (size_t k = 0; k < use.size(); ++k)
                w[k] = 1.0 / std::max((X - C[k]).squaredNorm(), 1e-300);
            if (!closestPoint(C, d, w, X))
                return 0;
        }
        size_t worst = 0;
        double worstError = -1;
        for (size_t k = 0; k < use.size(); ++k)
        {
            const int i = t.obs[use[k]].image;
            const double e = reprojectionError(cams[i], m.pose[i], X, t.obs[use[k]].pixel);
            if (e > worstError)
                worstError = e, worst = k;
        }
        if (worstError <= threshold)
            return (int)use.size();
        use.erase(use.begin() + (long)worst);
    }
    return 0;
}

void intersectPoints(const Tracks& t, const std::vector<Camera>& cams, Model& m,
                     const std::vector<int>& points, double threshold, double minAngle)
{
    for (int p : points)
    {
        Eigen::Vector3d X;
        const int rays = intersectPoint(t, cams, m, p, threshold, minAngle, X);
        m.placed[p] = rays >= 2;
        if (rays >= 2)
            m.X[p] = X;
    }
}

bool resect(const Tracks& t, const Camera& cam, const Model& m, int image, const RansacParams& rp,
            int minPoints, Pose& pose, std::string& reason)
{
    const std::vector<int> obs = m.placedObservations(t, image);
    if ((int)obs.size() < minPoints)
    {
        reason = format("sees %d points of the model, the resection needs %d", (int)obs.size(),
                        minPoints);
        return false;
    }
    Mat object((int)obs.size(), 3, CV_64F), pixels((int)obs.size(), 2, CV_64F);
    for (int k = 0; k < (int)obs.size(); ++k)
    {
        const Eigen::Vector3d& X = m.X[t.obs[obs[k]].point];
        for (int c = 0; c < 3; ++c)
            object.at<double>(k, c) = X[c];
        pixels.at<double>(k, 0) = t.obs[obs[k]].pixel.x();
        pixels.at<double>(k, 1) = t.obs[obs[k]].pixel.y();
    }
    Mat rvec, tvec, inliers;
    if (!solvePnPRansac(object, pixels, cam.K, noArray(), rvec, tvec, inliers, rp))
    {
        reason = format("the resection on %d model points found no pose", (int)obs.size());
        return false;
    }
    pose = poseFromRt(rvec, tvec);
    return true;
}

int countInliers(const Tracks& t, const Camera& cam, const Model& m, int image, const Pose& pose,
                 double threshold, double& rms)
{
    int n = 0;
    double sum = 0;
    for (int o : m.placedObservations(t, image))
    {
        const double e = reprojectionError(cam, pose, m.X[t.obs[o].point], t.obs[o].pixel);
        if (e <= threshold)
            ++n, sum += e * e;
    }
    rms = n > 0 ? std::sqrt(sum / n) : 0.0;
    return n;
}

bool intersectTwo(const Eigen::Vector3d& Ca, const Eigen::Vector3d& ra, const Eigen::Vector3d& Cb,
                  const Eigen::Vector3d& rb, Eigen::Vector3d& X)
{
    // Ca + s ra ~ Cb + u rb: least squares in (s, u).
    const Eigen::Vector3d b = Cb - Ca;
    const double aa = ra.dot(ra), ab = ra.dot(rb), bb = rb.dot(rb);
    const double det = aa * bb - ab * ab;
    if (!(det > 1e-14 * aa * bb))
        return false;
    const double s = (bb * ra.dot(b) - ab * rb.dot(b)) / det;
    const double u = (ab * ra.dot(b) - aa * rb.dot(b)) / det;
    if (!(s > 0 && u > 0))
        return false;
    X = 0.5 * (Ca + s * ra + Cb + u * rb);
    return true;
}

}  // namespace block
}  // namespace resection
}  // namespace cv
