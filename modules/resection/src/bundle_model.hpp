// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The observation equation of the bundle adjustment (bundle.hpp): Brown's correction of the
// measured image coordinates (Hattori & Seki eq. 36, with K3 and Fraser's affinity B1 and shear
// B2) and the collinearity condition, templated on the scalar so that Ceres' automatic
// differentiation and plain double evaluation share one definition.
#ifndef OPENCV_RESECTION_BUNDLE_MODEL_HPP
#define OPENCV_RESECTION_BUNDLE_MODEL_HPP

#include <opencv2/core.hpp>

#include "opencv2/resection/bundle.hpp"

namespace cv {
namespace resection {
namespace bundle {

/** The interior orientation as the adjustment estimates it: 10 values with the distortion
 *  coefficients scaled by the normalising radius s (half the image diagonal, image units), so
 *  that every parameter moves the image by its own order of magnitude:
 *  (c, x0, y0, K1 s^2, K2 s^4, K3 s^6, P1 s, P2 s, B1, B2). */
constexpr int kInteriorSize = 10;

//! InteriorParameter bit of each of the kInteriorSize values.
constexpr int kInteriorBits[kInteriorSize] = {INTERIOR_C,  INTERIOR_X0, INTERIOR_Y0, INTERIOR_K1,
                                              INTERIOR_K2, INTERIOR_K3, INTERIOR_P1, INTERIOR_P2,
                                              INTERIOR_B1, INTERIOR_B2};

//! Names of the kInteriorSize values (reports and correlations).
constexpr const char* kInteriorNames[kInteriorSize] = {"c",  "x0", "y0", "K1", "K2",
                                                       "K3", "P1", "P2", "B1", "B2"};

//! Normalising radius of a camera: half its image diagonal in image units.
double normalisingRadius(const InteriorOrientation& io);

//! Throws naming `name`, the field and the value for an interior orientation out of its domain.
void checkInterior(const InteriorOrientation& io, const char* name);

//! Pixel size in mm, or (1, 1) when the image units are pixels.
Vec2d unitsPerPixel(const InteriorOrientation& io);

//! The kInteriorSize internal values of an interior orientation, and back.
void packInterior(const InteriorOrientation& io, double* p);
void unpackInterior(const double* p, InteriorOrientation& io);

/** Factor by which an internal value is divided to give the public one (s^2 for K1, ...): the
 *  standard deviations convert with the same factors. */
double publicScale(int k, double s);

/** Eq. 36: the corrected coordinates (xc, yc) of a measured point (x, y) (image units,
 *  photogrammetric image frame) under the internal interior values p, radius s. */
template <typename T>
void correctImagePoint(const T* p, double s, double x, double y, T& xc, T& yc)
{
    const T xb = T(x) - p[1], yb = T(y) - p[2];
    const T xs = xb / s, ys = yb / s;
    const T r2 = xs * xs + ys * ys;
    const T d = r2 * (p[3] + r2 * (p[4] + r2 * p[5]));
    xc = xb + xb * d + s * (p[6] * (r2 + T(2) * xs * xs) + T(2) * p[7] * xs * ys) + p[8] * xb +
         p[9] * yb;
    yc = yb + yb * d + s * (T(2) * p[6] * xs * ys + p[7] * (r2 + T(2) * ys * ys));
}

/** Collinearity residual, pixels: the corrected measurement minus the projection
 *  (-c U / W, -c V / W) of the camera-frame point; (U, V, W) = (Xc, -Yc, -Zc) for the OpenCV
 *  camera-frame point Xc. `pixel` is (x, y) in image units, photogrammetric frame; `upp` the image
 *  units per pixel. Returns false (residual untouched) for a point on the camera plane. */
template <typename T>
bool collinearityResidual(const T* p, double s, const double* measured, const double* upp,
                          const T* Xc, T* residual)
{
    if (Xc[2] == T(0))
        return false;
    T xc, yc;
    correctImagePoint(p, s, measured[0], measured[1], xc, yc);
    residual[0] = (xc - p[0] * Xc[0] / Xc[2]) / upp[0];
    residual[1] = (yc + p[0] * Xc[1] / Xc[2]) / upp[1];
    return true;
}

//! A pixel (u, v) of the image as measured -> photogrammetric image coordinates, image units.
Vec2d photoCoordinates(const InteriorOrientation& io, const Point2d& pixel);

//! Photogrammetric image coordinates -> pixel (the inverse of photoCoordinates).
Point2d pixelOf(const InteriorOrientation& io, const Vec2d& photo);

}  // namespace bundle
}  // namespace resection
}  // namespace cv

#endif
