// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Conventions, stated once (doc/angles.md):
//  - Photogrammetric camera frame: image vector u = (x, y, -c), x right, y up. Elementary
//    matrices are passive: [omega] = Rx(-omega), [phi] = Ry(-phi), [kappa] = Rz(-kappa), as in
//    Hattori & Seki eq. 13 (relative_orientation.hpp).
//  - M (camera rotation): maps camera rays to object space, X - C = lambda M u (like n of eq. 13-2);
//    M = ExteriorOrientation::R^T.
//  - OpenCV: R (world -> camera, x right, y down, z forward, x_cam = R X + t) = F M^T with
//    F = diag(1, -1, -1); conversely M = R^T F. The relative R of relative_orientation.hpp, F n^T m F, is
//    R2 R1^T for the cameras m, n in this sense.
#ifndef OPENCV_RESECTION_ANGLES_HPP
#define OPENCV_RESECTION_ANGLES_HPP

#include <opencv2/core.hpp>

namespace cv {
namespace resection {

//! @addtogroup resection_angles
//! @{

/** @brief Multiplication order of the angles (Omega, Phi, Kappa) of a camera rotation M.

With the order fixed, the middle angle is in [-pi/2, pi/2] and the outer two in (-pi, pi]; at the
gimbal lock (cos of the middle angle = 0) only the sum or difference of the outer two is defined.
ANGLE_ORDER_ADAPTIVE is the rule of Hattori & Seki 4.(3), which keeps |cos| of the middle angle
>= 0.6 for every rotation.
*/
enum AngleOrder
{
    /** Choose: ANGLE_ORDER_OMEGA_PHI_KAPPA if |M13| <= 0.8, else ANGLE_ORDER_KAPPA_PHI_OMEGA if
    |M31| <= 0.8, else ANGLE_ORDER_KAPPA_OMEGA_PHI (M indices 1-based). */
    ANGLE_ORDER_ADAPTIVE = -1,
    //! M = [Omega][Phi][K]: sin Phi = -M13, tan Omega = M23 / M33, tan K = M12 / M11.
    ANGLE_ORDER_OMEGA_PHI_KAPPA = 0,
    //! M = [K][Phi][Omega]: sin Phi = M31, tan Omega = -M32 / M33, tan K = -M21 / M11.
    ANGLE_ORDER_KAPPA_PHI_OMEGA = 1,
    //! M = [K][Omega][Phi]: sin Omega = -M32, tan Phi = M31 / M33, tan K = M12 / M22.
    ANGLE_ORDER_KAPPA_OMEGA_PHI = 2
};

/** @brief Angles (Omega, Phi, Kappa) of a photogrammetric camera rotation M.

@param M 3x3 rotation, camera rays (x, y, -c) -> object space (X - C = lambda M u); CV_32F or
CV_64F, finite, |M M^T - I| and |det M - 1| <= 1e-6. Used as given (not re-orthonormalised).
@param angles output (Omega, Phi, Kappa) in radians, in this slot order whatever the multiplication
order. The middle angle of the order is in [-pi/2, pi/2], the outer two in (-pi, pi]; at a gimbal
lock of a fixed order (cos of the middle angle exactly 0) the angle of the left factor is 0.
anglesToRotation(angles, returned order) gives M back to rounding error (about 1e-15), also at and
near the gimbal lock, where the angles themselves are not unique.
@param order an AngleOrder; ANGLE_ORDER_ADAPTIVE (default) applies the rule of 4.(3).
@return the order used (ANGLE_ORDER_OMEGA_PHI_KAPPA, ANGLE_ORDER_KAPPA_PHI_OMEGA or
ANGLE_ORDER_KAPPA_OMEGA_PHI).

Throws cv::Exception (StsBadArg / StsBadSize / StsUnsupportedFormat) naming the argument and value
when M is not 3x3 1-channel CV_32F/CV_64F, has a NaN/Inf entry, is not a rotation, or order is not
an AngleOrder.
*/
CV_EXPORTS_W int rotationToAngles(InputArray M, CV_OUT Vec3d& angles,
                                  int order = ANGLE_ORDER_ADAPTIVE);

/** @brief Photogrammetric camera rotation M of the angles (Omega, Phi, Kappa) in a fixed order.
@param angles (Omega, Phi, Kappa) in radians, finite (any magnitude).
@param order ANGLE_ORDER_OMEGA_PHI_KAPPA, ANGLE_ORDER_KAPPA_PHI_OMEGA or
ANGLE_ORDER_KAPPA_OMEGA_PHI (the value rotationToAngles returned); not ANGLE_ORDER_ADAPTIVE.
@return M, e.g. [Omega][Phi][K] for ANGLE_ORDER_OMEGA_PHI_KAPPA.
*/
CV_EXPORTS_W Matx33d anglesToRotation(const Vec3d& angles, int order);

/** @brief Angles (Omega, Phi, Kappa) of the camera of an OpenCV pose: rotationToAngles of
M = R^T F, F = diag(1, -1, -1).
@param R the world -> camera rotation of cv::solvePnP / cv::calibrateCamera (x_cam = R X + t,
camera x right, y down, z forward): a 3x3 rotation matrix (as for rotationToAngles) or a rotation
vector rvec (3x1, 1x3 or 1x1 3-channel, CV_32F/CV_64F, finite), told apart by the size.
@param angles output (Omega, Phi, Kappa), radians, as for rotationToAngles.
@param order an AngleOrder; ANGLE_ORDER_ADAPTIVE by default.
@return the order used.
*/
CV_EXPORTS_W int rotationToAnglesCv(InputArray R, CV_OUT Vec3d& angles,
                                    int order = ANGLE_ORDER_ADAPTIVE);

/** @brief OpenCV world -> camera rotation R = F M^T of the angles (inverse of rotationToAnglesCv).
@param angles (Omega, Phi, Kappa), radians, finite.
@param order a fixed AngleOrder (not ANGLE_ORDER_ADAPTIVE).
@return R; cv::Rodrigues(R) gives the rvec.
*/
CV_EXPORTS_W Matx33d anglesToRotationCv(const Vec3d& angles, int order);

//! @}

}  // namespace resection
}  // namespace cv

#endif  // OPENCV_RESECTION_ANGLES_HPP
