// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Cheirality and the base sign (Hattori & Seki 1993, 3.(7), and the fix of its hole): depths of a
// correspondence, the choice among the four poses of a coplanarity matrix, the zero-base test.
#include <Eigen/LU>
#include <Eigen/SVD>

#include <cmath>

#include "relative_orientation_core.hpp"
#include "relative_orientation_rays.hpp"

namespace cv {
namespace resection {
namespace core {

using ro::at;
using ro::ray;

// ---- cheirality and the base sign ---------------------------------------------------------------

bool triangulate(const Eigen::Vector2d& x1, const Eigen::Vector2d& x2, const RelativePose& pose,
                 double& lambda1, double& lambda2)
{
    // lambda1 u1 - lambda2 v = b in the least-squares sense (v = Q u2), the normal equations
    // [a -c; -c d] (l1, l2) = (e, f).
    const Eigen::Vector3d u1 = ray(x1), v = pose.Q * ray(x2);
    const double a = u1.squaredNorm(), c = u1.dot(v), d = v.squaredNorm();
    const double e = u1.dot(pose.b), f = -v.dot(pose.b);
    const double det = a * d - c * c;
    if (!(det > 1e-15 * a * d))
        return false;
    lambda1 = (e * d + c * f) / det;
    lambda2 = (a * f + c * e) / det;
    return true;
}

int pointsInFront(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx, int count,
                  const RelativePose& pose)
{
    int front = 0;
    for (int k = 0; k < count; ++k)
    {
        const int i = at(idx, k);
        double l1, l2;
        if (triangulate(x1[i], x2[i], pose, l1, l2) && l1 > 0.0 && l2 > 0.0)
            ++front;
    }
    return front;
}

int resolveCheirality(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx,
                      int count, RelativePose& pose)
{
    // The twisted pair turns the right camera by pi about the base: R_b(pi) = 2 b b^T - I.
    const Eigen::Matrix3d twist = 2.0 * pose.b * pose.b.transpose() - Eigen::Matrix3d::Identity();
    const RelativePose variants[2] = {pose, {twist * pose.Q, pose.b}};
    int best = -1, bestCount = -1;
    for (int v = 0; v < 2; ++v)
    {
        int front = 0, back = 0;  // in front of both cameras for +b / for -b (both depths flip)
        for (int k = 0; k < count; ++k)
        {
            const int i = at(idx, k);
            double l1, l2;
            if (!triangulate(x1[i], x2[i], variants[v], l1, l2))
                continue;
            if (l1 > 0.0 && l2 > 0.0)
                ++front;
            else if (l1 < 0.0 && l2 < 0.0)
                ++back;
        }
        if (front > bestCount)
        {
            bestCount = front;
            best = 2 * v;
        }
        if (back > bestCount)
        {
            bestCount = back;
            best = 2 * v + 1;
        }
    }
    pose.Q = variants[best / 2].Q;
    if (best & 1)
        pose.b = -pose.b;  // B < 0 -> Rz(pi) of the model: B = +1 again
    return bestCount;
}

void baseSignFromModelZ(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx,
                        int count, RelativePose& pose)
{
    Eigen::Matrix3d m, n;
    modelRotations(pose, m, n);
    int negative = 0, positive = 0;
    for (int k = 0; k < count; ++k)
    {
        const int i = at(idx, k);
        double l1, l2;
        if (!triangulate(x1[i], x2[i], pose, l1, l2))
            continue;
        // Model point (midpoint of the two rays, B = +1): Z = (l1 (m u1)_z + l2 (n u2)_z) / 2.
        const double Z = 0.5 * (l1 * m.row(2).dot(ray(x1[i])) + l2 * n.row(2).dot(ray(x2[i])));
        if (Z < 0.0)
            ++negative;
        else if (Z > 0.0)
            ++positive;
    }
    if (positive > negative)  // "Z_p positive: B negative"
        pose.b = -pose.b;
}

double rotationOnlyRms(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx,
                       int count)
{
    if (count <= 0)
        return 0.0;
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for (int k = 0; k < count; ++k)
    {
        const int i = at(idx, k);
        M.noalias() += ray(x1[i]).normalized() * ray(x2[i]).normalized().transpose();
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
    const Eigen::Matrix3d Q = svd.matrixU() * D * svd.matrixV().transpose();
    double sum = 0.0;
    for (int k = 0; k < count; ++k)
    {
        const int i = at(idx, k);
        const Eigen::Vector3d a = ray(x1[i]), b = Q * ray(x2[i]);
        const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
        sum += angle * angle;
    }
    return std::sqrt(sum / count);
}
}  // namespace core
}  // namespace resection
}  // namespace cv
