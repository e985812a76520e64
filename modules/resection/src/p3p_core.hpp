// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The Zeng-Wang closed-form P3P kernel: pure Eigen, no cv:: glue, no exceptions, and no heap
// allocation once the output vector has capacity for four more solutions.
// Convention: Xc = R (X - station) in whatever camera frame the bearings are given in
// (photogrammetric (x, y, -f) or OpenCV (x/z, y/z, 1)); bearings point from the station towards
// the control points.
#ifndef OPENCV_RESECTION_P3P_CORE_HPP
#define OPENCV_RESECTION_P3P_CORE_HPP

#include <Eigen/Core>

#include <vector>

namespace cv {
namespace resection {
namespace core {

//! One solution of the three-point space resection.
struct P3PSolution
{
    Eigen::Matrix3d R;          //!< rotation object -> camera, Xc = R (X - station)
    Eigen::Vector3d station;    //!< exposure station (camera centre) in object coordinates
    Eigen::Vector3d distances;  //!< R1, R2, R3: station to control points 1, 2, 3 (eqs. 12-14)
    double n;                   //!< R3 / R1 (eq. 17)
    /** Conditioning of the solution: |det J| / (|J_1| |J_2| |J_3|) for the Jacobian J of
     *  eqs. 12-14 with respect to (R1, R2, R3) at the returned distances, J_i its rows. Scale-free
     *  and independent of the labelling, in [0, 1] (Hadamard's inequality); 1 for orthogonal rows,
     *  0 where J is singular: on the danger cylinder, where two solutions merge. Near the cylinder
     *  it falls in proportion to the relative distance of the station from it, and the errors of
     *  the distances grow as its inverse. An approximate solution sits at a least-squares minimum
     *  with a nonzero residual, where J^T f = 0 makes J singular: its figure is ~0 by construction
     *  (the unrefined starting distances of a near-root, the other approximate candidate, have
     *  a small figure too: they lie between the two merged solutions). */
    double conditioning = 0.0;
    /** True when the solution comes from a near-root (solveP3PZengWangApproximate() only): a pair
     *  of roots of eq. 21 that the data's noise made complex; its distances are the least-squares
     *  solution of eqs. 12-14 or the starting distances of the near-root (eqs. 28-30), and its
     *  pose the best rotation of the three points (Kabsch). */
    bool approximate = false;
    /** Approximate solutions: the largest angle (rad) between a given bearing and the ray of the
     *  pose to its control point. Exact solutions: 0 (not computed; the kernel's rotation check
     *  bounds their misfit by ~1e-6 rad). */
    double rayError = 0.0;
};

/** Zeng-Wang closed-form space resection from three control points.
 *  @param objectPoints columns are the control points 1, 2, 3 (object coordinates)
 *  @param bearings     columns are camera-frame rays towards points 1, 2, 3 (any nonzero length)
 *  @param solutions    every real solution is appended (0 to 4), without duplicates
 *  @return the number of solutions appended
 *  Degenerate input (coincident or collinear points, coplanar rays) yields 0 solutions. */
int solveP3PZengWang(const Eigen::Matrix3d& objectPoints, const Eigen::Matrix3d& bearings,
                     std::vector<P3PSolution>& solutions);

/** solveP3PZengWang() plus the approximate solutions that image noise turns complex.
 *  After the exact solutions (appended first, identical to solveP3PZengWang()'s), each near-root
 *  of eq. 21 (positiveQuarticNearRoots(): a local minimum of |f| that does not reach zero, or the
 *  real part of a complex pair) gives starting distances by eqs. 28-30, and a damped Gauss-Newton
 *  iteration takes them to the least-squares solution of eqs. 12-14; both the start and the
 *  minimum are candidates (the minimum often slides onto a nearby real root, while the start lies
 *  between the merged pair, nearer the noise-free pose). Their distances are inconsistent, so the
 *  pose is the best rotation and station of the three points along their rays (Kabsch). One is
 *  kept, flagged P3PSolution::approximate, when every control point lies in front of the camera,
 *  its P3PSolution::rayError is at most @p maxRayError and it is not a copy of a solution already
 *  returned; at most four solutions in all (the approximate ones with the largest rayError go
 *  first). Noise-free data have no near-root next to a true solution (the merging pair of a true
 *  solution stays real), so approximate solutions appear where the data are noisy.
 *  @param maxRayError largest accepted rayError of an approximate solution, radians (> 0)
 *  @return the number of solutions appended, exact and approximate. */
int solveP3PZengWangApproximate(const Eigen::Matrix3d& objectPoints,
                                const Eigen::Matrix3d& bearings, double maxRayError,
                                std::vector<P3PSolution>& solutions);

/** Pope parameters (d, a, b, c) of eq. 38, d >= 0, of one solution of solveP3PZengWang() by the
 *  Pope-Hinsken construction of the paper (eqs. 46-55) from the object vectors P_k - station and
 *  the camera-side vectors R_k u_k; objectPoints and bearings as given to solveP3PZengWang(). The
 *  kernel itself forms R by triad alignment; this is the paper's rotation, for callers that report
 *  it (popeMatrix() of the result agrees with solution.R to rounding). */
Eigen::Vector4d popeParameters(const Eigen::Matrix3d& objectPoints, const Eigen::Matrix3d& bearings,
                               const P3PSolution& solution);

}  // namespace core
}  // namespace resection
}  // namespace cv

#endif
