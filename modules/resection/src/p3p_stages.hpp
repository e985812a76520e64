// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The stages of the Zeng-Wang P3P kernel shared by its exact path (p3p_core.cpp) and its
// approximate path (p3p_approximate.cpp): eqs. 12-14, the labelled input and the set-up.
#ifndef OPENCV_RESECTION_P3P_STAGES_HPP
#define OPENCV_RESECTION_P3P_STAGES_HPP

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

#include "p3p_core.hpp"

namespace cv {
namespace resection {
namespace core {
namespace zengwang {

inline double largest(double a, double b, double c) { return std::max(std::max(a, b), c); }

// Coefficients of eqs. 12-14: r_i^2 - c_k r_i r_j + r_j^2 = L_k^2 for the pairs (1,2), (2,3), (3,1).
struct CosineLaw
{
    double D1, E1, F1;     // 2 cos(theta_12), 2 cos(theta_23), 2 cos(theta_31)   (eq. 10)
    double L1s, L2s, L3s;  // squared sides |23|^2, |31|^2, |12|^2               (eqs. 2-4)

    void residuals(const double* r, double* f) const
    {
        f[0] = r[0] * r[0] - D1 * r[0] * r[1] + r[1] * r[1] - L3s;  // eq. 12
        f[1] = r[1] * r[1] - E1 * r[1] * r[2] + r[2] * r[2] - L1s;  // eq. 13
        f[2] = r[2] * r[2] - F1 * r[2] * r[0] + r[0] * r[0] - L2s;  // eq. 14
    }

    // Jacobian of eqs. 12-14 with respect to (R1, R2, R3): J = [j0 j1 0; 0 j2 j3; j4 0 j5].
    void jacobian(const double* x, double* j) const
    {
        j[0] = 2 * x[0] - D1 * x[1], j[1] = 2 * x[1] - D1 * x[0];
        j[2] = 2 * x[1] - E1 * x[2], j[3] = 2 * x[2] - E1 * x[1];
        j[4] = 2 * x[0] - F1 * x[2], j[5] = 2 * x[2] - F1 * x[0];
    }

    // |det J| / (|J_1| |J_2| |J_3|) at r (P3PSolution::conditioning): scale-free, in [0, 1], zero
    // where J is singular (the danger cylinder).
    double conditioning(const double* r) const
    {
        double j[6];
        jacobian(r, j);
        const double det = j[0] * j[2] * j[5] + j[1] * j[3] * j[4];
        const double rows =
            (j[0] * j[0] + j[1] * j[1]) * (j[2] * j[2] + j[3] * j[3]) * (j[4] * j[4] + j[5] * j[5]);
        return rows > 0.0 ? std::min(1.0, std::abs(det) / std::sqrt(rows)) : 0.0;
    }

    // Newton steps on eqs. 12-14 (Cramer's rule on the 3x3 Jacobian), each kept only if it
    // lowers the residual. Removes the error tail of the square roots of eqs. 28-31. Returns the
    // residual of the polished r.
    double polish(double* r) const;
};

// The control points labelled so that side L2 = |31| is the longest: eq. 21 divides by L2^2
// (K12, K32), and a short L2 makes its coefficients huge and cancel (a root pair 1.6e-4 apart was
// lost with |31| = 0.04 |12|). The labelling does not change the solutions; perm[k] is the
// caller's index of point k. u holds the unit rays in the same labelling.
struct LabelledPoints
{
    Eigen::Matrix3d P, u;
    int perm[3] = {0, 1, 2};
};

// The kernel's state after the cosines and the quartic: the labelled input, eqs. 12-14, eq. 21.
struct Problem
{
    LabelledPoints in;
    CosineLaw law;
    double scale = 0.0;  // sum of the squared sides
    double N[5] = {};    // eq. 21
};

//! Labels the input (LabelledPoints), forms eqs. 12-14 and the quartic of eq. 21; false for input
//! that makes no resection.
bool setUp(const Eigen::Matrix3d& objectPoints, const Eigen::Matrix3d& bearings, Problem& p);

// A solution of the distances r (the labelled order) with its pose, in the caller's labelling.
P3PSolution makeSolution(const Problem& p, const double* r);

// The exact solutions (steps 3-6): real roots of eq. 21, distances of eqs. 28-31 polished on
// eqs. 12-14, duplicates merged, pose by triad alignment. Returns the number appended.
int appendExactSolutions(const Problem& p, std::vector<P3PSolution>& solutions);

}  // namespace zengwang
}  // namespace core
}  // namespace resection
}  // namespace cv

#endif
