// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// cv:: entry points of the Grafarend-Shan twin P4P (opencv2/resection/twin_p4p.hpp): argument
// checks and conversions to station-frame rays around the kernels of twin_p4p_core.cpp.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "array_io.hpp"
#include "opencv2/resection/twin_p4p.hpp"
#include "precomp.hpp"
#include "twin_p4p_core.hpp"

namespace cv {
namespace resection {

namespace {

using core::Matrix34d;

// The four known points in their frame (detail::pointFrame: centred, scaled to unit size; the
// twin P4P is similarity-invariant), and that frame; throws unless there are exactly four, distinct
// and not collinear.
struct KnownPoints
{
    Matrix34d X;             //!< frame coordinates
    Eigen::Vector3d centre;  //!< object = centre + scale * frame
    double scale = 1.0;

    Eigen::Vector3d toObject(const Eigen::Vector3d& P) const { return centre + scale * P; }
};

KnownPoints readKnownPoints(InputArray knownPoints)
{
    const std::vector<double> p = detail::readPointList(knownPoints, 3, "knownPoints");
    const int n = static_cast<int>(p.size() / 3);
    if (n != 4)
        CV_Error(
            Error::StsBadSize,
            format("knownPoints: the twin P4P needs exactly 4 known points, %d were given", n));
    KnownPoints k;
    Vec3d c;
    detail::pointFrame(p.data(), 4, c, k.scale);
    k.centre = Eigen::Vector3d(c[0], c[1], c[2]);
    if (!(k.scale > 0.0))
        k.scale = 1.0;  // all four coincide: rejected below
    for (int j = 0; j < 4; ++j)
        k.X.col(j) = (Eigen::Vector3d(p[3 * j], p[3 * j + 1], p[3 * j + 2]) - k.centre) / k.scale;
    Vec3d Y[4];
    for (int j = 0; j < 4; ++j)
        Y[j] = Vec3d(k.X(0, j), k.X(1, j), k.X(2, j));
    detail::checkDistinctPoints(Y, 4, "knownPoints", "known points");
    double area = 0.0;
    for (int m = 0; m < 4; ++m)
    {
        const int a = (m + 1) % 4, b = (m + 2) % 4, d = (m + 3) % 4;
        area = std::max(area, (k.X.col(b) - k.X.col(a)).cross(k.X.col(d) - k.X.col(a)).norm());
    }
    if (!(area > 1e-12))
        CV_Error(Error::StsBadArg, "knownPoints: the four known points are collinear");
    return k;
}

// Exactly four 2D points of the known points in one image.
std::vector<double> readKnown2(InputArray points, const char* name)
{
    const std::vector<double> p = detail::readPointList(points, 2, name);
    const int n = static_cast<int>(p.size() / 2);
    if (n != 4)
        CV_Error(Error::StsBadSize,
                 format("%s has %d points but there are 4 known points", name, n));
    return p;
}

// The N 2D observations of the unknown points in both images (N may be 0).
int readUnknown2(InputArray left, InputArray right, const char* nameL, const char* nameR,
                 std::vector<double>& l, std::vector<double>& r)
{
    l.clear();
    r.clear();
    if (!left.empty())
        l = detail::readPointList(left, 2, nameL);
    if (!right.empty())
        r = detail::readPointList(right, 2, nameR);
    if (l.size() != r.size())
        CV_Error(Error::StsBadSize,
                 format("%s has %d points but %s has %d", nameL, static_cast<int>(l.size() / 2),
                        nameR, static_cast<int>(r.size() / 2)));
    return static_cast<int>(l.size() / 2);
}

void checkMethod(int method)
{
    if (method != TWIN_P4P_VIRTUAL_BASIS && method != TWIN_P4P_LEAST_SQUARES &&
        method != TWIN_P4P_PAPER)
        CV_Error(Error::StsBadArg, format("unknown twin P4P method %d (TWIN_P4P_VIRTUAL_BASIS, "
                                          "TWIN_P4P_LEAST_SQUARES or TWIN_P4P_PAPER)",
                                          method));
}

// Pixels -> OpenCV camera-frame rays (x/z, y/z, 1), columns of a 3xN matrix.
Eigen::Matrix3Xd pixelRays(std::vector<double>& uv, InputArray cameraMatrix, InputArray distCoeffs,
                           const char* pointsName, const char* cameraName, const char* distName)
{
    const int n = static_cast<int>(uv.size() / 2);
    Eigen::Matrix3Xd rays(3, n);
    if (n == 0)
        return rays;
    const Matx33d K = detail::readCameraMatrix(cameraMatrix, cameraName);
    const bool distorted = detail::readDistortion(distCoeffs, distName);
    detail::normalisePixels(uv.data(), n, K, distCoeffs, distorted, pointsName, cameraName);
    for (int i = 0; i < n; ++i)
        rays.col(i) = Eigen::Vector3d(uv[2 * i], uv[2 * i + 1], 1.0);
    return rays;
}

// Photogrammetric image coordinates -> rays (x, y, -f) / f (eq. 2.1; the scale of a ray is free).
Eigen::Matrix3Xd imageRays(std::vector<double> xy, double f, const char* name, const char* fname)
{
    const int n = static_cast<int>(xy.size() / 2);
    detail::normaliseImageCoordinates(xy.data(), n, f, name, fname);
    Eigen::Matrix3Xd rays(3, n);
    for (int i = 0; i < n; ++i)
        rays.col(i) = Eigen::Vector3d(xy[2 * i], xy[2 * i + 1], -1.0);
    return rays;
}

// Theodolite directions (alpha, beta) -> unit rays (Box 2.6 without the pseudo focal length).
Eigen::Matrix3Xd directionRays(const std::vector<double>& ab)
{
    const int n = static_cast<int>(ab.size() / 2);
    Eigen::Matrix3Xd rays(3, n);
    for (int i = 0; i < n; ++i)
    {
        const double a = ab[2 * i], b = ab[2 * i + 1];
        rays.col(i) =
            Eigen::Vector3d(std::cos(b) * std::cos(a), std::cos(b) * std::sin(a), std::sin(b));
    }
    return rays;
}

// The four rays of the known points must not lie in one plane (image points on one line): no
// triple would then give a resection.
void checkKnownRays(const Matrix34d& rays, const char* which)
{
    Matrix34d u;
    for (int k = 0; k < 4; ++k)
    {
        const double n = rays.col(k).norm();
        if (!(n > 0.0))
            CV_Error(Error::StsBadArg, format("twin P4P: a zero ray in the %s station", which));
        u.col(k) = rays.col(k) / n;
    }
    double best = 0.0;
    for (int m = 0; m < 4; ++m)
    {
        const int a = (m + 1) % 4, b = (m + 2) % 4, c = (m + 3) % 4;
        best = std::max(best, std::abs(u.col(a).cross(u.col(b)).dot(u.col(c))));
    }
    if (!(best > 1e-12))
        CV_Error(Error::StsBadArg,
                 format("twin P4P: the image points of the known points in the %s station are "
                        "collinear (their rays are coplanar): no resection",
                        which));
}

Eigen::Vector4d stationDistances(const Matrix34d& X, const Matrix34d& rays, bool refine,
                                 const char* which)
{
    checkKnownRays(rays, which);
    Eigen::Vector4d D;
    if (!core::knownPointDistances(X, rays, refine, D))
        CV_Error(Error::StsError,
                 format("twin P4P: no distances to the known points from the %s station (the "
                        "rays of points 1-3 are degenerate, or no real resection exists)",
                        which));
    return D;
}

Eigen::Vector4d readDistances(InputArray d, const char* name)
{
    Mat m = d.getMat();
    if (m.total() * m.channels() != 4 || (m.depth() != CV_32F && m.depth() != CV_64F))
        CV_Error(Error::StsBadArg, format("%s must have 4 elements of CV_32F or CV_64F", name));
    Mat dd;
    m.reshape(1, 4).convertTo(dd, CV_64F);
    Eigen::Vector4d D;
    for (int k = 0; k < 4; ++k)
    {
        D[k] = dd.at<double>(k);
        if (!(D[k] > 0.0) || !std::isfinite(D[k]))
            CV_Error(Error::StsBadArg, format("%s must be positive and finite", name));
    }
    return D;
}

static_assert(static_cast<int>(core::TwinMethod::VirtualBasis) == TWIN_P4P_VIRTUAL_BASIS &&
                  static_cast<int>(core::TwinMethod::LeastSquares) == TWIN_P4P_LEAST_SQUARES &&
                  static_cast<int>(core::TwinMethod::Paper) == TWIN_P4P_PAPER,
              "core::TwinMethod is cast from the public TwinP4PMethod");

// Steps two and three of Box 3.1 for all unknown points, and the outputs.
// The distances DL, DR are in frame units (object units / known.scale).
void intersectAll(const KnownPoints& known, const Matrix34d& knownL, const Eigen::Vector4d& DL,
                  const Matrix34d& knownR, const Eigen::Vector4d& DR, const Eigen::Matrix3Xd& raysL,
                  const Eigen::Matrix3Xd& raysR, int method, OutputArray points3d,
                  OutputArray quality, OutputArray residuals)
{
    const Matrix34d& X = known.X;
    core::TwinIntersector twin;
    const core::TwinStatus status =
        twin.init(X, knownL, DL, knownR, DR, static_cast<core::TwinMethod>(method),
                  core::TwinWeighting::Euclidean);
    switch (status)
    {
    case core::TwinStatus::Ok: break;
    case core::TwinStatus::FlatTetrahedron:
        CV_Error(Error::StsBadArg,
                 format("twin P4P: the four known points are coplanar (shape figure %.3g): the "
                        "paper's Delta (eq. 1.12) vanishes and TWIN_P4P_PAPER / "
                        "TWIN_P4P_LEAST_SQUARES cannot work; use TWIN_P4P_VIRTUAL_BASIS",
                        core::tetrahedronShape(X)));
    case core::TwinStatus::Collinear:
        CV_Error(Error::StsBadArg,
                 "twin P4P: the known points (or their station-frame images "
                 "from the distances) are collinear");
    case core::TwinStatus::BadDistances:
        CV_Error(Error::StsBadArg, "twin P4P: the distances to the known points must be positive");
    case core::TwinStatus::NotFinite:
        CV_Error(Error::StsBadArg, "twin P4P: non-finite or zero-length input");
    }
    const int n = static_cast<int>(raysL.cols());
    std::vector<double> xyz(3 * static_cast<size_t>(n));
    std::vector<double> q(quality.needed() ? n : 0), r(residuals.needed() ? n : 0);
    for (int i = 0; i < n; ++i)
    {
        Eigen::Vector3d P;
        double qi = 0.0, gi = 0.0;
        if (!twin.intersect(raysL.col(i), raysR.col(i), P, qi, gi))
            CV_Error(Error::StsBadArg,
                     format("twin P4P: unknown point %d cannot be intersected (its rays are "
                            "parallel in object space: no finite solution); remove it",
                            i));
        P = known.toObject(P);
        xyz[3 * i] = P.x();
        xyz[3 * i + 1] = P.y();
        xyz[3 * i + 2] = P.z();
        if (!q.empty())
            q[i] = qi;
        if (!r.empty())
            r[i] = gi * known.scale;
    }
    detail::writeMatrix(points3d, xyz.data(), n, 3, "points3d");
    detail::writeMatrix(quality, q.data(), static_cast<int>(q.size()), 1, "quality");
    detail::writeMatrix(residuals, r.data(), static_cast<int>(r.size()), 1, "residuals");
}

Matrix34d firstFour(const Eigen::Matrix3Xd& m) { return m.leftCols<4>(); }

}  // namespace

Vec4d knownPointDistances(InputArray knownPoints, InputArray imagePoints, InputArray cameraMatrix,
                          InputArray distCoeffs, bool refine)
{
    CV_INSTRUMENT_REGION();
    const KnownPoints known = readKnownPoints(knownPoints);
    std::vector<double> uv = readKnown2(imagePoints, "imagePoints");
    const Matrix34d rays = firstFour(
        pixelRays(uv, cameraMatrix, distCoeffs, "imagePoints", "cameraMatrix", "distCoeffs"));
    checkKnownRays(rays, "camera");
    Eigen::Vector4d D;
    if (!core::knownPointDistances(known.X, rays, refine, D))
        CV_Error(Error::StsError,
                 "knownPointDistances: no real solution (the rays of the known "
                 "points are degenerate: coincident or coplanar)");
    D *= known.scale;
    return Vec4d(D[0], D[1], D[2], D[3]);
}

void intersectTwinP4P(InputArray knownPoints, InputArray knownPixelsLeft,
                      InputArray knownPixelsRight, InputArray pixelsLeft, InputArray pixelsRight,
                      InputArray cameraMatrixLeft, InputArray distCoeffsLeft,
                      InputArray cameraMatrixRight, InputArray distCoeffsRight,
                      OutputArray points3d, int method, OutputArray quality, OutputArray residuals,
                      bool refineDistances)
{
    CV_INSTRUMENT_REGION();
    checkMethod(method);
    detail::checkFloatOutput(points3d, "points3d");
    const KnownPoints known = readKnownPoints(knownPoints);
    const Matrix34d& X = known.X;
    std::vector<double> kl = readKnown2(knownPixelsLeft, "knownPixelsLeft");
    std::vector<double> kr = readKnown2(knownPixelsRight, "knownPixelsRight");
    std::vector<double> ul, ur;
    readUnknown2(pixelsLeft, pixelsRight, "pixelsLeft", "pixelsRight", ul, ur);
    // Known and unknown pixels of one image are normalised together (one undistortPoints call).
    kl.insert(kl.end(), ul.begin(), ul.end());
    kr.insert(kr.end(), ur.begin(), ur.end());
    const Eigen::Matrix3Xd raysL = pixelRays(kl, cameraMatrixLeft, distCoeffsLeft, "pixelsLeft",
                                             "cameraMatrixLeft", "distCoeffsLeft");
    const Eigen::Matrix3Xd raysR = pixelRays(kr, cameraMatrixRight, distCoeffsRight, "pixelsRight",
                                             "cameraMatrixRight", "distCoeffsRight");
    const Matrix34d knownL = firstFour(raysL), knownR = firstFour(raysR);
    const Eigen::Vector4d DL = stationDistances(X, knownL, refineDistances, "left");
    const Eigen::Vector4d DR = stationDistances(X, knownR, refineDistances, "right");
    const Eigen::Index n = raysL.cols() - 4;
    intersectAll(known, knownL, DL, knownR, DR, raysL.rightCols(n), raysR.rightCols(n), method,
                 points3d, quality, residuals);
}

void intersectBarycentric(InputArray knownPoints, InputArray knownImageLeft,
                          InputArray knownImageRight, InputArray imageLeft, InputArray imageRight,
                          double principalDistanceLeft, double principalDistanceRight,
                          OutputArray points3d, int method, OutputArray quality,
                          OutputArray residuals, InputArray distancesLeft,
                          InputArray distancesRight, bool refineDistances)
{
    CV_INSTRUMENT_REGION();
    checkMethod(method);
    detail::checkFocal(principalDistanceLeft, "principalDistanceLeft");
    detail::checkFocal(principalDistanceRight, "principalDistanceRight");
    detail::checkFloatOutput(points3d, "points3d");
    const KnownPoints known = readKnownPoints(knownPoints);
    const Matrix34d& X = known.X;
    const Matrix34d knownL =
        firstFour(imageRays(readKnown2(knownImageLeft, "knownImageLeft"), principalDistanceLeft,
                            "knownImageLeft", "principalDistanceLeft"));
    const Matrix34d knownR =
        firstFour(imageRays(readKnown2(knownImageRight, "knownImageRight"), principalDistanceRight,
                            "knownImageRight", "principalDistanceRight"));
    std::vector<double> ul, ur;
    readUnknown2(imageLeft, imageRight, "imageLeft", "imageRight", ul, ur);
    const Eigen::Vector4d DL = distancesLeft.empty()
                                   ? stationDistances(X, knownL, refineDistances, "left")
                                   : readDistances(distancesLeft, "distancesLeft") / known.scale;
    const Eigen::Vector4d DR = distancesRight.empty()
                                   ? stationDistances(X, knownR, refineDistances, "right")
                                   : readDistances(distancesRight, "distancesRight") / known.scale;
    intersectAll(known, knownL, DL, knownR, DR,
                 imageRays(ul, principalDistanceLeft, "imageLeft", "principalDistanceLeft"),
                 imageRays(ur, principalDistanceRight, "imageRight", "principalDistanceRight"),
                 method, points3d, quality, residuals);
}

void intersectTwinP4PTheodolite(InputArray knownPoints, InputArray knownDirectionsLeft,
                                InputArray knownDirectionsRight, InputArray directionsLeft,
                                InputArray directionsRight, OutputArray points3d, int method,
                                OutputArray quality, OutputArray residuals, bool refineDistances)
{
    CV_INSTRUMENT_REGION();
    checkMethod(method);
    detail::checkFloatOutput(points3d, "points3d");
    const KnownPoints known = readKnownPoints(knownPoints);
    const Matrix34d& X = known.X;
    const Matrix34d knownL =
        firstFour(directionRays(readKnown2(knownDirectionsLeft, "knownDirectionsLeft")));
    const Matrix34d knownR =
        firstFour(directionRays(readKnown2(knownDirectionsRight, "knownDirectionsRight")));
    std::vector<double> ul, ur;
    readUnknown2(directionsLeft, directionsRight, "directionsLeft", "directionsRight", ul, ur);
    const Eigen::Vector4d DL = stationDistances(X, knownL, refineDistances, "left");
    const Eigen::Vector4d DR = stationDistances(X, knownR, refineDistances, "right");
    intersectAll(known, knownL, DL, knownR, DR, directionRays(ul), directionRays(ur), method,
                 points3d, quality, residuals);
}

void barycentricCoordinates(InputArray points, InputArray tetrahedron, OutputArray lambdas)
{
    CV_INSTRUMENT_REGION();
    detail::checkFloatOutput(lambdas, "lambdas");
    const std::vector<double> t = detail::readPointList(tetrahedron, 3, "tetrahedron");
    if (t.size() != 12)
        CV_Error(Error::StsBadSize, format("tetrahedron: 4 vertices are needed, %d were given",
                                           static_cast<int>(t.size() / 3)));
    // Barycentric coordinates are affine-invariant: vertices and points in the frame of the
    // tetrahedron (centred, unit size), so that any magnitude behaves alike.
    Vec3d c;
    double scale = 0.0;
    detail::pointFrame(t.data(), 4, c, scale);
    const Eigen::Vector3d centre(c[0], c[1], c[2]);
    Matrix34d B;
    for (int k = 0; k < 4; ++k)
        B.col(k) = (Eigen::Vector3d(t[3 * k], t[3 * k + 1], t[3 * k + 2]) - centre) /
                   (scale > 0.0 ? scale : 1.0);
    const double shape = core::tetrahedronShape(B);
    if (!(shape >= 1e-12))
        CV_Error(Error::StsBadArg,
                 format("barycentricCoordinates: the tetrahedron is flat (shape figure %g < 1e-12: "
                        "coplanar or collinear vertices, Delta = 0 in eq. 1.12)",
                        shape));
    const std::vector<double> p =
        points.empty() ? std::vector<double>() : detail::readPointList(points, 3, "points");
    const int n = static_cast<int>(p.size() / 3);
    std::vector<double> out(4 * static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
    {
        const Eigen::Vector3d P = (Eigen::Vector3d(p[3 * i], p[3 * i + 1], p[3 * i + 2]) - centre) /
                                  (scale > 0.0 ? scale : 1.0);
        Eigen::Vector4d L;
        if (!core::barycentricCoordinates(B, P, L))
            CV_Error(Error::StsBadArg,
                     format("barycentricCoordinates: point %d is too far from the tetrahedron for "
                            "double precision (|Lambda| overflows)",
                            i));
        for (int k = 0; k < 4; ++k)
            out[4 * static_cast<size_t>(i) + k] = L[k];
    }
    detail::writeMatrix(lambdas, out.data(), n, 4, "lambdas");
}

}  // namespace resection
}  // namespace cv
