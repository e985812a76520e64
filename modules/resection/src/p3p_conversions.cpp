// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Pope parameters, rotation matrices and OpenCV rvec/tvec (the one boundary between the
// photogrammetric and the OpenCV camera frames: F = diag(1, -1, -1)).
#include <cmath>

#include <Eigen/Core>
#include <opencv2/core/eigen.hpp>

#include "array_io.hpp"
#include "numerics.hpp"
#include "pope.hpp"
#include "precomp.hpp"

namespace cv {
namespace resection {

namespace {

Eigen::Vector4d unitPope(const Vec4d& pope, const char* name)
{
    const Vec4d q = detail::readPope(pope, name);
    return Eigen::Vector4d(q[0], q[1], q[2], q[3]);
}

}  // namespace

Matx33d popeToRotationMatrix(const Vec4d& pope)
{
    Matx33d R;
    eigen2cv(Eigen::Matrix3d(core::popeMatrix(unitPope(pope, "popeToRotationMatrix: pope"))), R);
    return R;
}

Vec4d rotationMatrixToPope(const Matx33d& R)
{
    Eigen::Matrix3d e;
    cv2eigen(R, e);
    if (!core::isRotationMatrix(e, 1e-6))
        CV_Error(Error::StsBadArg,
                 format("rotationMatrixToPope: R is not a rotation matrix (|R R^T - I| and "
                        "|det R - 1| must be <= 1e-6; R has first row [%g %g %g], det %g)",
                        R(0, 0), R(0, 1), R(0, 2), e.determinant()));
    const Eigen::Vector4d q = core::popeFromRotation(e);
    return Vec4d(q[0], q[1], q[2], q[3]);
}

void exteriorOrientationToRvecTvec(const ExteriorOrientation& eo, OutputArray rvec,
                                   OutputArray tvec)
{
    detail::checkFloatOutput(rvec, "rvec");
    detail::checkFloatOutput(tvec, "tvec");
    const Eigen::Vector4d q = unitPope(eo.pope, "exteriorOrientationToRvecTvec: eo.pope");
    detail::checkCoordinates(eo.station.val, 1, 3, "exteriorOrientationToRvecTvec: eo.station");
    const Eigen::Vector3d S(eo.station[0], eo.station[1], eo.station[2]);
    // From the Pope parameters, so that the result stays a rotation even if eo.R was edited.
    const Eigen::Matrix3d Rcv = core::photogrammetricFlip() * core::popeMatrix(q);
    const Eigen::Vector3d r = core::rotationVector(Rcv);
    const Eigen::Vector3d t = -(Rcv * S);
    detail::writeVector(rvec, Vec3d(r.x(), r.y(), r.z()), "rvec");
    detail::writeVector(tvec, Vec3d(t.x(), t.y(), t.z()), "tvec");
}

ExteriorOrientation exteriorOrientationFromRvecTvec(InputArray rvec, InputArray tvec)
{
    const Vec3d r = detail::readVector3(rvec, "rvec");
    const Vec3d t = detail::readVector3(tvec, "tvec");
    const Eigen::Matrix3d Rcv = core::rotationFromVector(Eigen::Vector3d(r[0], r[1], r[2]));
    const Eigen::Matrix3d R = core::photogrammetricFlip() * Rcv;
    const Eigen::Vector3d S = -(Rcv.transpose() * Eigen::Vector3d(t[0], t[1], t[2]));
    ExteriorOrientation eo;
    eo.pope = [&] {
        const Eigen::Vector4d q = core::popeFromRotation(R);
        return Vec4d(q[0], q[1], q[2], q[3]);
    }();
    eigen2cv(Eigen::Matrix3d(
                 core::popeMatrix(Eigen::Vector4d(eo.pope[0], eo.pope[1], eo.pope[2], eo.pope[3]))),
             eo.R);
    eo.station = Vec3d(S.x(), S.y(), S.z());
    return eo;
}

}  // namespace resection
}  // namespace cv
