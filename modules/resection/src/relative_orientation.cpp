// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// cv:: entry points of the Hattori-Seki relative orientation (kernels in
// relative_orientation_core.hpp, RANSAC in relative_orientation_ransac.cpp): argument checks and
// conversions (pixels -> normalised photogrammetric coordinates, x right, y up), the report of the
// closed-form stage, and the conversions between the photogrammetric angles and OpenCV's R, t (the
// one boundary: F = diag(1, -1, -1)).
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>
#include <opencv2/core/eigen.hpp>

#include "array_io.hpp"
#include "numerics.hpp"
#include "opencv2/resection/relative_orientation.hpp"
#include "pope.hpp"
#include "precomp.hpp"
#include "relative_orientation_core.hpp"
#include "relative_orientation_glue.hpp"

namespace cv {
namespace resection {

RelativeOrientationParams::RelativeOrientationParams()
    : yParallaxThreshold(0.0),
      hartleyNormalization(true),
      svd(true),
      residual(RELATIVE_RESIDUAL_SAMPSON),
      selection(RELATIVE_SELECT_CHEIRALITY),
      refine(true),
      maxIterations(30),
      consistencyTolerance(0.3)
{
}

RelativeOrientation::RelativeOrientation()
    : phi1(0),
      kappa1(0),
      omega2(0),
      phi2(0),
      kappa2(0),
      m(Matx33d::eye()),
      n(Matx33d::eye()),
      baseDirection(1, 0, 0),
      yParallaxRms(0),
      rmsError(0),
      candidates(0),
      eigenvectorIndex(0),
      eigenvalue(0),
      rankDeficiency(0),
      pointsInFront(0)
{
}

RelativeOrientationReport::RelativeOrientationReport() : threshold(0) {}

using relative::Pair;

namespace {

// The paper's Th_Dy = 2 mm at c = 45 mm (section 3.(1)), as a fraction of the principal distance.
constexpr double kDefaultThresholdRatio = 2.0 / 45.0;
// Upper bound of RelativeOrientationParams::maxIterations (Levenberg-Marquardt iterations).
constexpr int kMaxRefinementIterations = 1000;

void checkIdentical(const std::vector<Eigen::Vector2d>& x, const char* name)
{
    for (const Eigen::Vector2d& p : x)
        if (p != x[0])
            return;
    CV_Error(Error::StsBadArg, format("%s: all points are identical", name));
}

void readCounts(const std::vector<double>& a, const std::vector<double>& b, const char* name1,
                const char* name2, const char* fn)
{
    const int n1 = static_cast<int>(a.size() / 2), n2 = static_cast<int>(b.size() / 2);
    if (n1 != n2)
        CV_Error(Error::StsBadSize,
                 format("%s: %s has %d points but %s has %d", fn, name2, n2, name1, n1));
    if (n1 < 8)
        CV_Error(Error::StsBadSize,
                 format("%s: at least 8 correspondences are needed, %d were given", fn, n1));
}

Matx33d toMatx(const Eigen::Matrix3d& e)
{
    Matx33d m;
    eigen2cv(e, m);
    return m;
}

// The angles (eq. 13 decomposition), model rotations m, n and base direction of a pose, without
// statistics.
RelativeOrientation geometryOf(const core::RelativePose& pose)
{
    RelativeOrientation ro;
    const core::RelativeAngles a = core::anglesFromPose(pose);
    ro.phi1 = a[0];
    ro.kappa1 = a[1];
    ro.omega2 = a[2];
    ro.phi2 = a[3];
    ro.kappa2 = a[4];
    Eigen::Matrix3d m, n;
    core::modelRotations(pose, m, n);
    ro.m = toMatx(m);
    ro.n = toMatx(n);
    ro.baseDirection = Vec3d(pose.b.x(), pose.b.y(), pose.b.z());
    return ro;
}

}  // namespace

namespace relative {

Pair readPixels(InputArray points1, InputArray points2, InputArray cameraMatrix1,
                InputArray distCoeffs1, InputArray cameraMatrix2, InputArray distCoeffs2,
                const char* fn)
{
    std::vector<double> a = detail::readPointList(points1, 2, "points1");
    std::vector<double> b = detail::readPointList(points2, 2, "points2");
    readCounts(a, b, "points1", "points2", fn);
    const int n = static_cast<int>(a.size() / 2);
    const Matx33d K1 = detail::readCameraMatrix(cameraMatrix1, "cameraMatrix1");
    const Matx33d K2 = detail::readCameraMatrix(cameraMatrix2, "cameraMatrix2");
    detail::normalisePixels(a.data(), n, K1, distCoeffs1,
                            detail::readDistortion(distCoeffs1, "distCoeffs1"), "points1",
                            "cameraMatrix1");
    detail::normalisePixels(b.data(), n, K2, distCoeffs2,
                            detail::readDistortion(distCoeffs2, "distCoeffs2"), "points2",
                            "cameraMatrix2");
    Pair p;
    p.x1.resize(n);
    p.x2.resize(n);
    for (int i = 0; i < n; ++i)
    {
        p.x1[i] =
            Eigen::Vector2d(a[2 * i], -a[2 * i + 1]);  // OpenCV y down -> photogrammetric y up
        p.x2[i] = Eigen::Vector2d(b[2 * i], -b[2 * i + 1]);
    }
    p.sx1 = K1(0, 0);
    p.sy1 = K1(1, 1);
    p.sx2 = K2(0, 0);
    p.sy2 = K2(1, 1);
    p.scale = 0.25 * (p.sx1 + p.sy1 + p.sx2 + p.sy2);
    checkIdentical(p.x1, "points1");
    checkIdentical(p.x2, "points2");
    return p;
}

void checkParams(const RelativeOrientationParams& p, const char* fn)
{
    if (!std::isfinite(p.yParallaxThreshold))
        CV_Error(Error::StsBadArg, format("%s: params.yParallaxThreshold = %g must be finite", fn,
                                          p.yParallaxThreshold));
    if (p.residual != RELATIVE_RESIDUAL_SAMPSON && p.residual != RELATIVE_RESIDUAL_Y_PARALLAX)
        CV_Error(
            Error::StsBadArg,
            format("%s: params.residual = %d must be a RelativeResidual (0 or 1)", fn, p.residual));
    if (p.selection != RELATIVE_SELECT_CHEIRALITY && p.selection != RELATIVE_SELECT_PAPER)
        CV_Error(Error::StsBadArg,
                 format("%s: params.selection = %d must be a RelativeSelection (0 or 1)", fn,
                        p.selection));
    if (p.maxIterations <= 0 || p.maxIterations > kMaxRefinementIterations)
        CV_Error(Error::StsBadArg,
                 format("%s: params.maxIterations = %d must lie in [1, %d] (the refinement "
                        "converges in tens; a slowly creeping one must not run for hours)",
                        fn, p.maxIterations, kMaxRefinementIterations));
    if (!(p.consistencyTolerance > 0.0) || !std::isfinite(p.consistencyTolerance))
        CV_Error(Error::StsBadArg,
                 format("%s: params.consistencyTolerance = %g must be positive and finite", fn,
                        p.consistencyTolerance));
}

core::PipelineOptions pipelineOptions(const RelativeOrientationParams& p, const Pair& pair)
{
    core::PipelineOptions o;
    o.linear.hartley = p.hartleyNormalization;
    o.linear.svd = p.svd;
    o.yParallaxThreshold =
        p.yParallaxThreshold > 0.0 ? p.yParallaxThreshold / pair.scale : kDefaultThresholdRatio;
    o.tolerance = p.consistencyTolerance;
    o.residual.kind = p.residual == RELATIVE_RESIDUAL_Y_PARALLAX ? core::Residual::YParallax
                                                                 : core::Residual::Sampson;
    o.residual.sx1 = pair.sx1;
    o.residual.sy1 = pair.sy1;
    o.residual.sx2 = pair.sx2;
    o.residual.sy2 = pair.sy2;
    o.residual.c = pair.scale;
    o.refine = p.refine;
    o.maxIterations = p.maxIterations;
    o.selection =
        p.selection == RELATIVE_SELECT_PAPER ? core::Selection::Paper : core::Selection::Cheirality;
    return o;
}

// Eigenvalues are reported in image units^4 (scale^4): beyond 1e75 (or below 1e-75) they would
// overflow (or underflow), a scale problem of the camera matrices or the principal distance.
void checkImageScale(const Pair& pair, const char* fn)
{
    if (!(pair.scale >= 1e-75 && pair.scale <= 1e75))
        CV_Error(Error::StsBadArg,
                 format("%s: the image unit (mean focal length or principal distance) %g lies "
                        "outside [1e-75, 1e75], where the eigenvalues of eq. 9 in image units^4 "
                        "overflow or underflow (a scale problem: rescale the image units)",
                        fn, pair.scale));
}

// Eq. 12 with a y-parallax beyond the principal distance (45 degrees) accepts every eigenvector.
void checkThreshold(const RelativeOrientationParams& p, const Pair& pair, const char* fn)
{
    if (p.yParallaxThreshold > pair.scale)
        CV_Error(Error::StsBadArg,
                 format("%s: params.yParallaxThreshold = %g is beyond the principal distance %g "
                        "(a y-parallax of 45 degrees): eq. 12 would accept every eigenvector",
                        fn, p.yParallaxThreshold, pair.scale));
}

// The photogrammetric result of a pose; statistics over idx[0..count) (all when idx is null).
RelativeOrientation orientationOf(const core::RelativePose& pose, const Pair& pair, const int* idx,
                                  int count, const core::ResidualSpec& spec)
{
    RelativeOrientation ro = geometryOf(pose);
    const double cost = core::residualCost(pair.x1.data(), pair.x2.data(), idx, count, pose, spec);
    ro.rmsError = count > 0 ? std::sqrt(cost / count) : 0.0;
    ro.yParallaxRms =
        core::yParallaxRms(pair.x1.data(), pair.x2.data(), idx, count, pose, pair.scale);
    ro.pointsInFront = core::pointsInFront(pair.x1.data(), pair.x2.data(), idx, count, pose);
    return ro;
}

double eigenvalueOf(const core::LinearSolution& lin, int eigenIndex, const Pair& pair,
                    const int* idx, int count, const core::RelativePose& pose)
{
    return eigenIndex >= 0
               ? lin.lambda[eigenIndex]
               : core::rayleighQuotient(pair.x1.data(), pair.x2.data(), idx, count, pose);
}

int rankDeficiencyOf(const core::LinearSolution& lin, double yParallaxNormalised, int count)
{
    return std::max(0, core::nearNullCount(lin, 2.0 * yParallaxNormalised, count, 9) - 1);
}

void writeRt(const core::RelativePose& pose, OutputArray R, OutputArray t)
{
    // x2 = R x1 + t: R = F Q^T F, t = -F Q^T b (Q = m^T n, b = m^T e1).
    const Eigen::Matrix3d F = core::photogrammetricFlip();
    const Matx33d Rcv = toMatx(F * pose.Q.transpose() * F);
    const Eigen::Vector3d tcv = -(F * pose.Q.transpose() * pose.b);
    detail::writeMatrix(R, Rcv.val, 3, 3, "R");
    detail::writeVector(t, Vec3d(tcv.x(), tcv.y(), tcv.z()), "t");
}

}  // namespace relative

namespace {

Pair readImageCoordinates(InputArray xy1, InputArray xy2, double c, const char* fn)
{
    detail::checkFocal(c, format("%s: principalDistance", fn).c_str());
    std::vector<double> a = detail::readPointList(xy1, 2, "imageCoordinates1");
    std::vector<double> b = detail::readPointList(xy2, 2, "imageCoordinates2");
    readCounts(a, b, "imageCoordinates1", "imageCoordinates2", fn);
    const int n = static_cast<int>(a.size() / 2);
    detail::normaliseImageCoordinates(a.data(), n, c, "imageCoordinates1", "principalDistance");
    detail::normaliseImageCoordinates(b.data(), n, c, "imageCoordinates2", "principalDistance");
    Pair p;
    p.x1.resize(n);
    p.x2.resize(n);
    for (int i = 0; i < n; ++i)
    {
        p.x1[i] = Eigen::Vector2d(a[2 * i], a[2 * i + 1]);
        p.x2[i] = Eigen::Vector2d(b[2 * i], b[2 * i + 1]);
    }
    p.scale = p.sx1 = p.sy1 = p.sx2 = p.sy2 = c;
    checkIdentical(p.x1, "imageCoordinates1");
    checkIdentical(p.x2, "imageCoordinates2");
    return p;
}

void checkZeroBase(const Pair& pair, const char* fn)
{
    if (core::rotationOnlyRms(pair.x1.data(), pair.x2.data(), nullptr, pair.count()) <
        relative::kZeroBaseAngle)
        CV_Error(Error::StsBadArg,
                 format("%s: zero base: the two images are related by a pure rotation (no "
                        "parallax), the base direction is undetermined",
                        fn));
}

// A returned solution: the photogrammetric result and the linear step's statistics.
RelativeOrientation solutionOrientation(const core::Solution& s, const core::PipelineResult& result,
                                        const Pair& pair, const core::ResidualSpec& spec)
{
    const int count = pair.count();
    RelativeOrientation ro = relative::orientationOf(s.pose, pair, nullptr, count, spec);
    ro.candidates = result.candidates;
    ro.eigenvectorIndex = s.eigenIndex;
    ro.eigenvalue =
        relative::eigenvalueOf(result.linear, s.eigenIndex, pair, nullptr, count, s.pose) *
        std::pow(pair.scale, 4);
    ro.rankDeficiency =
        relative::rankDeficiencyOf(result.linear, ro.yParallaxRms / pair.scale, count);
    ro.approximation.assign(s.approximation.data(), s.approximation.data() + 5);
    return ro;
}

// An approximation as decomposed (not canonicalised), with its own rotations and statistics.
RelativeOrientation approximationOrientation(const core::Approximation& a,
                                             const core::PipelineResult& result, const Pair& pair,
                                             const core::ResidualSpec& spec)
{
    const int count = pair.count();
    const core::RelativePose pose = core::poseFromAngles(a.angles);
    RelativeOrientation ro = relative::orientationOf(pose, pair, nullptr, count, spec);
    ro.phi1 = a.angles[0];
    ro.kappa1 = a.angles[1];
    ro.omega2 = a.angles[2];
    ro.phi2 = a.angles[3];
    ro.kappa2 = a.angles[4];
    ro.m = toMatx(core::leftRotation(a.angles[0], a.angles[1]));
    ro.n = toMatx(core::rightRotation(a.angles[2], a.angles[3], a.angles[4]));
    ro.baseDirection = Vec3d(ro.m(0, 0), ro.m(0, 1), ro.m(0, 2));
    ro.candidates = result.candidates;
    ro.eigenvectorIndex = a.eigenIndex;
    ro.eigenvalue =
        relative::eigenvalueOf(result.linear, a.eigenIndex, pair, nullptr, count, pose) *
        std::pow(pair.scale, 4);
    ro.approximation.assign(a.angles.data(), a.angles.data() + 5);
    return ro;
}

/* The report of the closed-form stage, image units^4 (rays (x, y, -c)): the eigenvalues of X^T X
(with Hartley normalisation the candidate vectors are not its eigenvectors, and their Rayleigh
quotients, which eq. 12 compares with Th, are reported per approximation as `eigenvalue`), Th and
every approximation. */
RelativeOrientationReport reportOf(const core::PipelineResult& result, const Pair& pair,
                                   const core::PipelineOptions& options, const char* fn)
{
    RelativeOrientationReport report;
    report.eigenvalues.assign(result.linear.lambda, result.linear.lambda + 9);
    if (options.linear.hartley &&
        !core::eigenvaluesOfNormalMatrix(pair.x1.data(), pair.x2.data(), nullptr, pair.count(),
                                         report.eigenvalues.data()))
        CV_Error(Error::StsBadArg, format("%s: the linear step failed (degenerate points)", fn));
    const double s4 = std::pow(pair.scale, 4);
    for (double& v : report.eigenvalues)
        v *= s4;
    report.threshold = result.threshold * s4;
    for (const core::Approximation& a : result.approximations)
    {
        report.approximations.push_back(
            approximationOrientation(a, result, pair, options.residual));
        report.approximationSolution.push_back(a.solution);
    }
    return report;
}

int runRelativeOrientation(const Pair& pair, const RelativeOrientationParams& params,
                           std::vector<RelativeOrientation>& solutions,
                           RelativeOrientationReport* report, const char* fn)
{
    relative::checkParams(params, fn);
    relative::checkImageScale(pair, fn);
    relative::checkThreshold(params, pair, fn);
    checkZeroBase(pair, fn);
    const core::PipelineOptions options = relative::pipelineOptions(params, pair);
    core::PipelineResult result;
    solutions.clear();
    if (!core::solveRelativeOrientation(pair.x1.data(), pair.x2.data(), pair.count(), options,
                                        result))
        CV_Error(Error::StsBadArg, format("%s: the linear step failed (degenerate points)", fn));
    for (const core::Solution& s : result.solutions)
        solutions.push_back(solutionOrientation(s, result, pair, options.residual));
    if (report)
        *report = reportOf(result, pair, options, fn);
    return static_cast<int>(solutions.size());
}

}  // namespace

int relativeOrientation(InputArray points1, InputArray points2, InputArray cameraMatrix1,
                        InputArray distCoeffs1, InputArray cameraMatrix2, InputArray distCoeffs2,
                        std::vector<RelativeOrientation>& solutions,
                        const RelativeOrientationParams& params, RelativeOrientationReport& report)
{
    CV_INSTRUMENT_REGION();
    const Pair pair = relative::readPixels(points1, points2, cameraMatrix1, distCoeffs1,
                                           cameraMatrix2, distCoeffs2, "relativeOrientation");
    return runRelativeOrientation(pair, params, solutions, &report, "relativeOrientation");
}

int relativeOrientation(InputArray points1, InputArray points2, InputArray cameraMatrix1,
                        InputArray distCoeffs1, InputArray cameraMatrix2, InputArray distCoeffs2,
                        std::vector<RelativeOrientation>& solutions,
                        const RelativeOrientationParams& params)
{
    CV_INSTRUMENT_REGION();
    const Pair pair = relative::readPixels(points1, points2, cameraMatrix1, distCoeffs1,
                                           cameraMatrix2, distCoeffs2, "relativeOrientation");
    return runRelativeOrientation(pair, params, solutions, nullptr, "relativeOrientation");
}

int relativeOrientationPhotogrammetric(InputArray imageCoordinates1, InputArray imageCoordinates2,
                                       double principalDistance,
                                       std::vector<RelativeOrientation>& solutions,
                                       const RelativeOrientationParams& params,
                                       RelativeOrientationReport& report)
{
    CV_INSTRUMENT_REGION();
    const char* fn = "relativeOrientationPhotogrammetric";
    const Pair pair =
        readImageCoordinates(imageCoordinates1, imageCoordinates2, principalDistance, fn);
    return runRelativeOrientation(pair, params, solutions, &report, fn);
}

void relativeOrientationToRt(const RelativeOrientation& o, OutputArray R, OutputArray t)
{
    const double a[5] = {o.phi1, o.kappa1, o.omega2, o.phi2, o.kappa2};
    for (double v : a)
        if (!std::isfinite(v))
            CV_Error(
                Error::StsBadArg,
                format("relativeOrientationToRt: the angles (%g, %g, %g, %g, %g) must be finite",
                       a[0], a[1], a[2], a[3], a[4]));
    detail::checkFloatOutput(R, "R");
    detail::checkFloatOutput(t, "t");
    const Eigen::Matrix3d m = core::leftRotation(o.phi1, o.kappa1);
    const Eigen::Matrix3d n = core::rightRotation(o.omega2, o.phi2, o.kappa2);
    relative::writeRt(core::poseFromRotations(m, n), R, t);
}

RelativeOrientation relativeOrientationFromRt(InputArray R, InputArray t)
{
    Mat Rm = R.getMat();
    if (Rm.rows != 3 || Rm.cols != 3 || Rm.channels() != 1 ||
        (Rm.depth() != CV_32F && Rm.depth() != CV_64F))
        CV_Error(Error::StsBadArg,
                 format("relativeOrientationFromRt: R is %dx%d of type %s: it must be 3x3 CV_32F "
                        "or CV_64F",
                        Rm.rows, Rm.cols, typeToString(Rm.type()).c_str()));
    Matx33d Rx;
    Rm.convertTo(Mat(3, 3, CV_64F, Rx.val), CV_64F);
    Eigen::Matrix3d Rcv;
    cv2eigen(Rx, Rcv);
    if (!core::isRotationMatrix(Rcv, 1e-6))
        CV_Error(Error::StsBadArg,
                 format("relativeOrientationFromRt: R is not a rotation matrix (|R R^T - I| and "
                        "|det R - 1| must be <= 1e-6; R has first row [%g %g %g])",
                        Rx(0, 0), Rx(0, 1), Rx(0, 2)));
    const Vec3d tv = detail::readVector3(t, "t");
    // The base direction only: t scaled to its largest entry (no overflow or underflow).
    const Eigen::Vector3d tcv = core::unitVector<3>(Eigen::Vector3d(tv[0], tv[1], tv[2]));
    if (!(tcv.norm() > 0.5))
        CV_Error(Error::StsBadArg,
                 "relativeOrientationFromRt: t = (0, 0, 0) must be nonzero "
                 "(zero base)");
    // Inverse of writeRt: Q = F R^T F, b = -Q F t / |t|.
    const Eigen::Matrix3d F = core::photogrammetricFlip();
    core::RelativePose pose;
    pose.Q = F * Rcv.transpose() * F;
    pose.b = -(pose.Q * F * tcv).normalized();
    return geometryOf(pose);
}

RelativeOrientation relativeOrientationFromAngles(double phi1, double kappa1, double omega2,
                                                  double phi2, double kappa2)
{
    const double a[5] = {phi1, kappa1, omega2, phi2, kappa2};
    for (double v : a)
        if (!std::isfinite(v))
            CV_Error(Error::StsBadArg, "relativeOrientationFromAngles: the angles must be finite");
    RelativeOrientation ro;
    ro.phi1 = phi1;
    ro.kappa1 = kappa1;
    ro.omega2 = omega2;
    ro.phi2 = phi2;
    ro.kappa2 = kappa2;
    const Eigen::Matrix3d m = core::leftRotation(phi1, kappa1);
    ro.m = toMatx(m);
    ro.n = toMatx(core::rightRotation(omega2, phi2, kappa2));
    ro.baseDirection = Vec3d(m(0, 0), m(0, 1), m(0, 2));
    return ro;
}

}  // namespace resection
}  // namespace cv
