// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The interior orientation (bundle.hpp): Brown's model of eq. 36 and its conversion to and from
// OpenCV's camera model (doc/bundle_adjustment.md, "Conversion to OpenCV's model").
#include "precomp.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>

#include "array_io.hpp"
#include "bundle_model.hpp"

namespace cv {
namespace resection {

InteriorOrientation::InteriorOrientation()
    : imageSize(0, 0),
      pixelSize(0, 0),
      c(0),
      x0(0),
      y0(0),
      K1(0),
      K2(0),
      K3(0),
      P1(0),
      P2(0),
      B1(0),
      B2(0)
{
}

namespace bundle {

Vec2d unitsPerPixel(const InteriorOrientation& io)
{
    return io.pixelSize == Vec2d(0, 0) ? Vec2d(1, 1) : io.pixelSize;
}

double normalisingRadius(const InteriorOrientation& io)
{
    const Vec2d upp = unitsPerPixel(io);
    return 0.5 * std::hypot(io.imageSize.width * upp[0], io.imageSize.height * upp[1]);
}

void packInterior(const InteriorOrientation& io, double* p)
{
    const double s = normalisingRadius(io);
    const double v[kInteriorSize] = {io.c,  io.x0, io.y0, io.K1, io.K2,
                                     io.K3, io.P1, io.P2, io.B1, io.B2};
    for (int k = 0; k < kInteriorSize; ++k)
        p[k] = v[k] * publicScale(k, s);
}

void unpackInterior(const double* p, InteriorOrientation& io)
{
    const double s = normalisingRadius(io);
    double* v[kInteriorSize] = {&io.c,  &io.x0, &io.y0, &io.K1, &io.K2,
                                &io.K3, &io.P1, &io.P2, &io.B1, &io.B2};
    for (int k = 0; k < kInteriorSize; ++k)
        *v[k] = p[k] / publicScale(k, s);
}

double publicScale(int k, double s)
{
    switch (k)
    {
    case 3: return s * s;
    case 4: return std::pow(s, 4);
    case 5: return std::pow(s, 6);
    case 6:
    case 7: return s;
    default: return 1;
    }
}

Vec2d photoCoordinates(const InteriorOrientation& io, const Point2d& pixel)
{
    const Vec2d upp = unitsPerPixel(io);
    return Vec2d((pixel.x - 0.5 * io.imageSize.width) * upp[0],
                 -(pixel.y - 0.5 * io.imageSize.height) * upp[1]);
}

Point2d pixelOf(const InteriorOrientation& io, const Vec2d& photo)
{
    const Vec2d upp = unitsPerPixel(io);
    return Point2d(0.5 * io.imageSize.width + photo[0] / upp[0],
                   0.5 * io.imageSize.height - photo[1] / upp[1]);
}

void checkInterior(const InteriorOrientation& io, const char* name)
{
    if (io.imageSize.width <= 0 || io.imageSize.height <= 0)
        CV_Error(Error::StsBadArg, format("%s.imageSize = %d x %d is not positive", name,
                                          io.imageSize.width, io.imageSize.height));
    // pixel sizes from 1 pm to 1 m (mm per pixel)
    if (!(io.pixelSize == Vec2d(0, 0) || (io.pixelSize[0] >= 1e-9 && io.pixelSize[1] >= 1e-9 &&
                                          io.pixelSize[0] <= 1e3 && io.pixelSize[1] <= 1e3)))
        CV_Error(Error::StsBadArg,
                 format("%s.pixelSize = (%g, %g) is neither (0, 0) nor in [1e-9, 1e3] mm", name,
                        io.pixelSize[0], io.pixelSize[1]));
    const double v[] = {io.c, io.x0, io.y0, io.K1, io.K2, io.K3, io.P1, io.P2, io.B1, io.B2};
    for (int k = 0; k < kInteriorSize; ++k)
        if (!std::isfinite(v[k]))
            CV_Error(Error::StsBadArg,
                     format("%s.%s = %g is not finite", name, kInteriorNames[k], v[k]));
    const Vec2d upp = unitsPerPixel(io);
    const double pixels = std::max(io.c / upp[0], io.c / upp[1]);
    if (!(pixels >= 1e-3 && pixels <= 1e9))
        CV_Error(Error::StsBadArg,
                 format("%s.c = %g: %g pixels, outside [1e-3, 1e9]", name, io.c, pixels));
    const double s = normalisingRadius(io);
    for (int k : {1, 2})
        if (!(std::abs(v[k]) <= 1e9 * std::min(upp[0], upp[1])))
            CV_Error(Error::StsBadArg, format("%s.%s = %g: more than 1e9 pixels off the centre",
                                              name, kInteriorNames[k], v[k]));
    // a distortion term of more than 100 half-diagonals at the image corner is not a lens
    for (int k = 3; k < 8; ++k)
        if (!(std::abs(v[k]) * publicScale(k, s) <= 100))
            CV_Error(Error::StsBadArg,
                     format("%s.%s = %g: %g half-diagonals at the image corner (at most 100)", name,
                            kInteriorNames[k], v[k], std::abs(v[k]) * publicScale(k, s)));
    if (!(std::abs(io.B1) < 0.5))
        CV_Error(Error::StsBadArg, format("%s.B1 = %g: an affinity of 50 %% or more", name, io.B1));
    if (!(std::abs(io.B2) < 0.5))
        CV_Error(Error::StsBadArg, format("%s.B2 = %g: a shear of 50 %% or more", name, io.B2));
}

namespace {

constexpr int kGridColumns = 41, kGridRows = 31;

//! The measured pixels of the conversion grid (corners of the image included).
std::vector<Point2d> conversionGrid(const Size& size)
{
    std::vector<Point2d> grid;
    for (int j = 0; j < kGridRows; ++j)
        for (int i = 0; i < kGridColumns; ++i)
            grid.emplace_back(double(size.width) * i / (kGridColumns - 1),  // no int overflow
                              double(size.height) * j / (kGridRows - 1));
    return grid;
}

//! The OpenCV camera matrix of an interior orientation (affinity in fx, shear in the skew).
Matx33d cameraMatrixOf(const InteriorOrientation& io)
{
    const Vec2d upp = unitsPerPixel(io);
    const double fx = io.c / ((1 + io.B1) * upp[0]);
    const Point2d pp = pixelOf(io, Vec2d(io.x0, io.y0));
    return Matx33d(fx, fx * io.B2, pp.x, 0, io.c / upp[1], pp.y, 0, 0, 1);
}

//! The ideal normalised coordinates (OpenCV axes, y down) of a measured pixel under eq. 36.
Vec2d idealNormalised(const InteriorOrientation& io, const Point2d& pixel)
{
    double p[kInteriorSize];
    packInterior(io, p);
    const Vec2d photo = photoCoordinates(io, pixel);
    double xc, yc;
    correctImagePoint(p, normalisingRadius(io), photo[0], photo[1], xc, yc);
    return Vec2d(xc / io.c, -yc / io.c);
}

//! OpenCV's distortion of ideal normalised coordinates, coefficients (k1, k2, p1, p2, k3).
Vec2d distortOpenCV(const Vec2d& n, const double* d)
{
    const double x = n[0], y = n[1], r2 = x * x + y * y;
    const double radial = 1 + r2 * (d[0] + r2 * (d[1] + r2 * d[4]));
    return Vec2d(x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x),
                 y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y);
}

}  // namespace
}  // namespace bundle

InteriorOrientation interiorFromBlockCamera(const BlockCamera& camera)
{
    InteriorOrientation io;
    io.imageSize = camera.imageSize;
    io.pixelSize = camera.pixelSize;
    io.c = camera.principalDistance;
    if (camera.principalPoint != Point2d(-1, -1))
    {
        const Vec2d pp = bundle::photoCoordinates(io, camera.principalPoint);
        io.x0 = pp[0];
        io.y0 = pp[1];
    }
    bundle::checkInterior(io, "camera");
    return io;
}

double interiorToOpenCV(const InteriorOrientation& io, OutputArray cameraMatrix,
                        OutputArray distCoeffs)
{
    CV_INSTRUMENT_REGION();
    using namespace bundle;
    checkInterior(io, "io");
    const Matx33d K = cameraMatrixOf(io), Kinv = K.inv();
    const std::vector<Point2d> grid = conversionGrid(io.imageSize);
    // OpenCV's distortion is linear in (k1, k2, p1, p2, k3): x_d - x_n = A d.
    Mat A(2 * (int)grid.size(), 5, CV_64F), b(2 * (int)grid.size(), 1, CV_64F);
    std::vector<Vec2d> ideal(grid.size()), target(grid.size());
    for (size_t i = 0; i < grid.size(); ++i)
    {
        ideal[i] = idealNormalised(io, grid[i]);
        const Vec3d m = Kinv * Vec3d(grid[i].x, grid[i].y, 1);
        target[i] = Vec2d(m[0], m[1]);
        const double x = ideal[i][0], y = ideal[i][1], r2 = x * x + y * y;
        const double rx[5] = {x * r2, x * r2 * r2, 2 * x * y, r2 + 2 * x * x, x * r2 * r2 * r2};
        const double ry[5] = {y * r2, y * r2 * r2, r2 + 2 * y * y, 2 * x * y, y * r2 * r2 * r2};
        for (int k = 0; k < 5; ++k)
        {
            A.at<double>(2 * (int)i, k) = rx[k];
            A.at<double>(2 * (int)i + 1, k) = ry[k];
        }
        b.at<double>(2 * (int)i) = target[i][0] - x;
        b.at<double>(2 * (int)i + 1) = target[i][1] - y;
    }
    Mat d;
    solve(A, b, d, DECOMP_SVD);
    double sum = 0;
    for (size_t i = 0; i < grid.size(); ++i)
    {
        const Vec2d e = distortOpenCV(ideal[i], d.ptr<double>()) - target[i];
        sum += std::pow(K(0, 0) * e[0] + K(0, 1) * e[1], 2) + std::pow(K(1, 1) * e[1], 2);
    }
    Mat(K).copyTo(cameraMatrix);
    d.reshape(1, 1).copyTo(distCoeffs);
    return std::sqrt(sum / (double)grid.size());
}

double interiorFromOpenCV(InputArray cameraMatrix, InputArray distCoeffs, Size imageSize,
                          Vec2d pixelSize, InteriorOrientation& result)
{
    CV_INSTRUMENT_REGION();
    using namespace bundle;
    const Matx33d K = detail::readCameraMatrix(cameraMatrix, "cameraMatrix");
    detail::readDistortion(distCoeffs, "distCoeffs");
    InteriorOrientation io;
    io.imageSize = imageSize;
    io.pixelSize = pixelSize;
    const Vec2d upp = unitsPerPixel(io);
    io.c = K(1, 1) * upp[1];
    io.B1 = K(1, 1) * upp[1] / (K(0, 0) * upp[0]) - 1;
    io.B2 = K(0, 1) / K(0, 0);
    const Vec2d pp = photoCoordinates(io, Point2d(K(0, 2), K(1, 2)));
    io.x0 = pp[0];
    io.y0 = pp[1];
    checkInterior(io, "the converted camera");
    const std::vector<Point2d> grid = conversionGrid(imageSize);
    std::vector<Point2d> normalised;
    undistortPoints(grid, normalised, K, distCoeffs);
    // Eq. 36 is linear in (K1, K2, K3, P1, P2) once c, x0, y0, B1, B2 are fixed.
    const double s = normalisingRadius(io);
    Mat A(2 * (int)grid.size(), 5, CV_64F), b(2 * (int)grid.size(), 1, CV_64F);
    for (size_t i = 0; i < grid.size(); ++i)
    {
        const Vec2d m = photoCoordinates(io, grid[i]);
        const double xb = m[0] - io.x0, yb = m[1] - io.y0, xs = xb / s, ys = yb / s;
        const double r2 = xs * xs + ys * ys;
        const double rx[5] = {xb * r2, xb * r2 * r2, xb * r2 * r2 * r2, s * (r2 + 2 * xs * xs),
                              2 * s * xs * ys};
        const double ry[5] = {yb * r2, yb * r2 * r2, yb * r2 * r2 * r2, 2 * s * xs * ys,
                              s * (r2 + 2 * ys * ys)};
        for (int k = 0; k < 5; ++k)
        {
            A.at<double>(2 * (int)i, k) = rx[k];
            A.at<double>(2 * (int)i + 1, k) = ry[k];
        }
        b.at<double>(2 * (int)i) = io.c * normalised[i].x - xb * (1 + io.B1) - io.B2 * yb;
        b.at<double>(2 * (int)i + 1) = -io.c * normalised[i].y - yb;
    }
    Mat q;
    solve(A, b, q, DECOMP_SVD);
    const Mat e = A * q - b;
    double p[kInteriorSize];
    packInterior(io, p);
    for (int k = 0; k < 5; ++k)
        p[3 + k] = q.at<double>(k);
    unpackInterior(p, io);
    result = io;
    return std::sqrt(e.dot(e) / (double)grid.size()) / std::sqrt(upp[0] * upp[1]);
}

}  // namespace resection
}  // namespace cv
