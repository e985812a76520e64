// This file is part of the resection module (OpenCV-contrib style).
// The Zeng-Wang closed-form P3P kernel: pure Eigen, no cv:: glue, no exceptions, and no heap
// allocation once the output vector has capacity for four more solutions.
// Convention: Xc = R (X - station) in whatever camera frame the bearings are given in
// (photogrammetric (x, y, -f) or OpenCV (x/z, y/z, 1)); bearings point from the station towards
// the control points.
#ifndef OPENCV_RESECTION_ZENG_WANG_P3P_CORE_HPP
#define OPENCV_RESECTION_ZENG_WANG_P3P_CORE_HPP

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
};

/** Zeng-Wang closed-form space resection from three control points.
 *  @param objectPoints columns are the control points 1, 2, 3 (object coordinates)
 *  @param bearings     columns are camera-frame rays towards points 1, 2, 3 (any nonzero length)
 *  @param solutions    every real solution is appended (0 to 4), without duplicates
 *  @return the number of solutions appended
 *  Degenerate input (coincident or collinear points, coplanar rays) yields 0 solutions. */
int solveP3PZengWang(const Eigen::Matrix3d& objectPoints, const Eigen::Matrix3d& bearings,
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
