// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The bundle adjustment between the glue (bundle.cpp) and Ceres (bundle_solver.cpp): the
// unknowns and observations as plain data, so that only bundle_solver.cpp sees Ceres.
#ifndef OPENCV_RESECTION_BUNDLE_SOLVER_HPP
#define OPENCV_RESECTION_BUNDLE_SOLVER_HPP

#include <array>
#include <string>
#include <vector>

#include "bundle_model.hpp"

namespace cv {
namespace resection {
namespace bundle {

struct ImagePoint
{
    int row = 0;    //!< observation row of the input
    int image = 0;  //!< photograph
    int point = 0;  //!< index into Network::points
    Vec2d photo;    //!< measured, photogrammetric image coordinates, image units
};

//! Unknowns (at their current values), observations and datum of one adjustment.
struct Network
{
    std::vector<InteriorOrientation> cameras;                 //!< layout and units of each camera
    std::vector<std::array<double, kInteriorSize>> interior;  //!< packInterior() values
    std::vector<int> freeInterior;            //!< InteriorParameter bits estimated, per camera
    std::vector<int> imageCamera;             //!< camera of each adjusted photograph
    std::vector<std::array<double, 6>> pose;  //!< (Rodrigues vector of R, centre C) per photograph
    std::vector<int> imageIndex;              //!< input image index of each adjusted photograph
    std::vector<std::array<double, 3>> points;
    std::vector<int> pointId;
    std::vector<ImagePoint> obs;
    double imageSigma = 1;  //!< pixels
    int loss = 0;           //!< BundleLoss
    double lossScale = 3;   //!< pixels
    //! Control points: index into points, coordinates, sigma (0: fixed).
    std::vector<int> controlPoint;
    std::vector<std::array<double, 3>> controlXYZ;
    double controlSigma = 0;
    std::vector<int> fixedPoints;  //!< points held fixed (minimal constraints)
    int heightPoint = -1;          //!< point whose Z is held fixed (minimal constraints), or -1
};

struct SolverSettings
{
    int maxIterations = 100;
    double functionTolerance = 1e-10;
    int linearSolver = 0;  //!< BundleLinearSolver
    int threads = 1;
    bool verbose = false;
};

struct SolverOutcome
{
    bool usable = false;
    bool converged = false;
    int iterations = 0;
    std::string message;
    std::string linearSolver;
};

//! Levenberg-Marquardt on the network (values updated in place).
SolverOutcome solveNetwork(Network& net, const SolverSettings& s);

//! Standard deviations (unit weight: scale by sigma0 / imageSigma) of the unknowns.
struct Precisions
{
    bool computed = false;
    std::string message;
    std::vector<std::array<double, kInteriorSize * kInteriorSize>> interior;  //!< covariances
    std::vector<std::array<double, 36>> pose;                                 //!< covariances
    std::vector<std::array<double, 9>> points;                                //!< covariances
};

/** Covariances of every unknown at the current values (Ceres covariance); `pseudoInverse` for a
 *  free network (rank deficiency 7, no point held fixed): the Moore-Penrose inverse. */
Precisions networkPrecisions(Network& net, bool pseudoInverse, int threads);

//! Residuals (pixels, unweighted) of every observation, in net.obs order; false: behind a camera.
std::vector<Vec2d> imageResiduals(const Network& net);

}  // namespace bundle
}  // namespace resection
}  // namespace cv

#endif
