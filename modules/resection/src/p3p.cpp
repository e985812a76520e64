// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// cv:: entry points of the Zeng-Wang space resection: argument checks and conversions around the
// kernel of p3p_core.cpp, the fourth-point check and the outputs.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "array_io.hpp"
#include "p3p_core.hpp"
#include "pope.hpp"
#include "precomp.hpp"

namespace cv {
namespace resection {

ExteriorOrientation::ExteriorOrientation()
    : station(0, 0, 0),
      R(Matx33d::eye()),
      pope(1, 0, 0, 0),
      n(0),
      fourthPointError(-1),
      conditioning(-1),
      approximate(false),
      rayError(0)
{
}

P3PParams::P3PParams() : approximate(false), maxRayError(0.004) {}

namespace {

// The kernel on three rays, in the frame of the control points centred and scaled by
// detail::pointFrame (the resection is similarity-invariant: any magnitude solves alike); the
// solutions' stations are mapped back to object coordinates. With `pope`, each solution also gets
// the Pope parameters of the paper's rotation (eqs. 46-55), and its R becomes their matrix (eq. 38).
void solveKernel(const Vec3d* X, const Vec3d* rays, const P3PParams& params,
                 std::vector<core::P3PSolution>& solutions, std::vector<Vec4d>* pope)
{
    Vec3d centre;
    double scale = 1.0;
    detail::pointFrame(X[0].val, 3, centre, scale);
    Eigen::Matrix3d objectPoints, bearings;
    for (int k = 0; k < 3; ++k)
    {
        const Vec3d d = X[k] - centre;  // divided: 1 / scale overflows for a denormal scale
        objectPoints.col(k) = Eigen::Vector3d(d[0] / scale, d[1] / scale, d[2] / scale);
        bearings.col(k) = Eigen::Vector3d(rays[k][0], rays[k][1], rays[k][2]);
    }
    solutions.reserve(4);
    if (params.approximate)
        core::solveP3PZengWangApproximate(objectPoints, bearings, params.maxRayError, solutions);
    else
        core::solveP3PZengWang(objectPoints, bearings, solutions);
    if (pope)
        pope->clear();
    for (core::P3PSolution& s : solutions)
    {
        if (pope)
        {
            const Eigen::Vector4d q = core::popeParameters(objectPoints, bearings, s);
            s.R = core::popeMatrix(q);
            pope->push_back(Vec4d(q[0], q[1], q[2], q[3]));
        }
        s.station = Eigen::Vector3d(centre[0], centre[1], centre[2]) + scale * s.station;
        s.distances *= scale;
    }
}

// Fourth-point check: the measured ray4 = (x, y, z0) (z0 = 1 OpenCV, -f photogrammetric) against
// the ray to X4 under one solution, scaled to the same z0; the distance in the image plane times
// `scale` per axis ((fx, fy) for pixels, (1, 1) for image coordinates). +inf when X4 is behind
// the camera.
double fourthPointError(const core::P3PSolution& s, const Vec3d& X4, const Vec3d& ray4,
                        const Vec2d& scale)
{
    const Eigen::Vector3d Xc = s.R * (Eigen::Vector3d(X4[0], X4[1], X4[2]) - s.station);
    const double depth = Xc.z() / ray4[2];  // > 0 in front of the camera
    if (!(depth > 0.0))
        return std::numeric_limits<double>::infinity();
    return std::hypot(scale[0] * (Xc.x() / depth - ray4[0]), scale[1] * (Xc.y() / depth - ray4[1]));
}

// Order of the solutions by the fourth point's error, best first (stable: ties keep root order).
std::vector<int> orderByError(const std::vector<double>& errors)
{
    std::vector<int> order(errors.size());
    for (size_t i = 0; i < order.size(); ++i)
        order[i] = static_cast<int>(i);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return errors[a] < errors[b]; });
    return order;
}

int readControlPoints(InputArray objectPoints, InputArray imagePoints, Vec3d* X, Vec2d* x)
{
    const int n = detail::readPoints(objectPoints, 3, X[0].val, 4, "objectPoints");
    const int m = detail::readPoints(imagePoints, 2, x[0].val, 4, "imagePoints");
    if (n != 3 && n != 4)
        CV_Error(Error::StsBadSize,
                 format("objectPoints: 3 or 4 points are needed, %d were given", n));
    if (m != n)
        CV_Error(Error::StsBadSize,
                 format("imagePoints has %d points but objectPoints has %d", m, n));
    detail::checkControlPoints(X, n, "objectPoints");
    return n;
}

void checkParams(const P3PParams& params)
{
    if (!(params.maxRayError > 0.0 && params.maxRayError <= 0.5 * CV_PI))
        CV_Error(
            Error::StsOutOfRange,
            format("params.maxRayError must lie in (0, pi/2] radians, got %g", params.maxRayError));
}

int spaceResectionImpl(InputArray objectPoints, InputArray imageCoordinates,
                       double principalDistance, const P3PParams& params,
                       std::vector<ExteriorOrientation>& solutions)
{
    checkParams(params);
    detail::checkFocal(principalDistance, "spaceResection: principalDistance");
    Vec3d X[4];
    Vec2d x[4];
    const int n = readControlPoints(objectPoints, imageCoordinates, X, x);
    detail::normaliseImageCoordinates(x[0].val, n, principalDistance, "imageCoordinates",
                                      "principalDistance");
    Vec3d rays[4];
    for (int i = 0; i < n; ++i)
        rays[i] = Vec3d(x[i][0], x[i][1], -1.0);  // photogrammetric ray (x, y, -f) / f
    detail::checkRayTriple(rays, n, "imageCoordinates");

    std::vector<core::P3PSolution> kernel;
    std::vector<Vec4d> pope;
    solveKernel(X, rays, params, kernel, &pope);
    std::vector<double> errors(kernel.size(), -1.0);
    if (n == 4)
        for (size_t i = 0; i < kernel.size(); ++i)
            errors[i] = fourthPointError(kernel[i], X[3], rays[3],
                                         Vec2d(principalDistance, principalDistance));
    const std::vector<int> order = orderByError(errors);
    solutions.clear();
    for (int i : order)
    {
        const core::P3PSolution& s = kernel[i];
        ExteriorOrientation eo;
        eo.station = Vec3d(s.station.x(), s.station.y(), s.station.z());
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                eo.R(r, c) = s.R(r, c);
        eo.pope = pope[i];
        eo.n = s.n;
        eo.fourthPointError = errors[i];
        eo.conditioning = s.conditioning;
        eo.approximate = s.approximate;
        eo.rayError = s.rayError;
        solutions.push_back(eo);
    }
    return static_cast<int>(solutions.size());
}

int solveP3PImpl(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
                 InputArray distCoeffs, const P3PParams& params, OutputArrayOfArrays rvecs,
                 OutputArrayOfArrays tvecs, OutputArray conditioning, OutputArray approximate)
{
    checkParams(params);
    Vec3d X[4];
    Vec2d x[4];
    const int n = readControlPoints(objectPoints, imagePoints, X, x);
    detail::checkFloatOutput(rvecs, "rvecs");
    detail::checkFloatOutput(tvecs, "tvecs");
    detail::checkFloatOutput(conditioning, "conditioning");
    detail::checkFlagOutput(approximate, "approximate");
    const Matx33d K = detail::readCameraMatrix(cameraMatrix);
    const bool distorted = detail::readDistortion(distCoeffs);
    detail::normalisePixels(x[0].val, n, K, distCoeffs, distorted);
    Vec3d rays[4];
    for (int i = 0; i < n; ++i)
        rays[i] = Vec3d(x[i][0], x[i][1], 1.0);  // OpenCV camera frame, z forward
    detail::checkRayTriple(rays, n, "imagePoints");

    std::vector<core::P3PSolution> kernel;
    solveKernel(X, rays, params, kernel, nullptr);
    std::vector<double> errors(kernel.size(), -1.0);
    if (n == 4)
        for (size_t i = 0; i < kernel.size(); ++i)
            errors[i] = fourthPointError(kernel[i], X[3], rays[3], Vec2d(K(0, 0), K(1, 1)));
    const std::vector<int> order = orderByError(errors);

    const int count = static_cast<int>(order.size());
    std::vector<Vec3d> r(count), t(count);
    std::vector<double> cond(count);
    std::vector<uchar> approx(count);
    for (int i = 0; i < count; ++i)
    {
        const core::P3PSolution& s = kernel[order[i]];
        cond[i] = s.conditioning;
        approx[i] = s.approximate ? 1 : 0;
        const Eigen::Vector3d rv = core::rotationVector(s.R);
        const Eigen::Vector3d tv = -(s.R * s.station);
        r[i] = Vec3d(rv.x(), rv.y(), rv.z());
        t[i] = Vec3d(tv.x(), tv.y(), tv.z());
    }
    detail::writeVectors(rvecs, r.data(), count, "rvecs");
    detail::writeVectors(tvecs, t.data(), count, "tvecs");
    if (conditioning.needed() && count > 0)
        detail::writeMatrix(conditioning, cond.data(), count, 1, "conditioning");
    else if (conditioning.needed())
        detail::clearOutput(conditioning);
    detail::writeFlags(approximate, approx);
    return count;
}

}  // namespace

int spaceResection(InputArray objectPoints, InputArray imageCoordinates, double principalDistance,
                   std::vector<ExteriorOrientation>& solutions)
{
    CV_INSTRUMENT_REGION();
    return spaceResectionImpl(objectPoints, imageCoordinates, principalDistance, P3PParams(),
                              solutions);
}

int spaceResection(InputArray objectPoints, InputArray imageCoordinates, double principalDistance,
                   const P3PParams& params, std::vector<ExteriorOrientation>& solutions)
{
    CV_INSTRUMENT_REGION();
    return spaceResectionImpl(objectPoints, imageCoordinates, principalDistance, params, solutions);
}

int solveP3P(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
             InputArray distCoeffs, OutputArrayOfArrays rvecs, OutputArrayOfArrays tvecs)
{
    CV_INSTRUMENT_REGION();
    return solveP3PImpl(objectPoints, imagePoints, cameraMatrix, distCoeffs, P3PParams(), rvecs,
                        tvecs, noArray(), noArray());
}

int solveP3P(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
             InputArray distCoeffs, const P3PParams& params, OutputArrayOfArrays rvecs,
             OutputArrayOfArrays tvecs, OutputArray conditioning, OutputArray approximate)
{
    CV_INSTRUMENT_REGION();
    return solveP3PImpl(objectPoints, imagePoints, cameraMatrix, distCoeffs, params, rvecs, tvecs,
                        conditioning, approximate);
}

}  // namespace resection
}  // namespace cv
