// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// adjustBundle() (bundle.hpp): the self-calibrating bundle adjustment from the block's
// approximations; the statistics of the result (sigma0, standard deviations, correlations,
// outliers) and the angles of the adaptive order.
#include "precomp.hpp"

#include <chrono>
#include <cmath>

#include <opencv2/calib3d.hpp>
#ifdef RESECTION_HAVE_CERES
#include <ceres/rotation.h>
#endif

#include "angles_core.hpp"
#include "bundle_network.hpp"

namespace cv {
namespace resection {

BundleOptions::BundleOptions()
    : calibrate(INTERIOR_PAPER),
      datum(BUNDLE_DATUM_AUTO),
      minimalPoints(-1, -1, -1),
      controlSigma(0),
      imageSigma(1),
      loss(BUNDLE_LOSS_NONE),
      lossScale(0),
      outlierSigmas(4),
      minRays(2),
      maxIterations(100),
      functionTolerance(1e-10),
      linearSolver(BUNDLE_SOLVER_AUTO),
      threads(1),
      precisions(true),
      correlationLimit(0.95),
      angleOrder(ANGLE_ORDER_ADAPTIVE),
      verbose(false)
{
}

BundleImage::BundleImage()
    : adjusted(false),
      camera(-1),
      R(Matx33d::zeros()),
      centre(0, 0, 0),
      angles(0, 0, 0),
      angleOrder(-1),
      anglesSigma(0, 0, 0),
      centreSigma(0, 0, 0),
      rmsError(0),
      observations(0),
      outliers(0)
{
}

BundleReport::BundleReport()
    : converged(false),
      iterations(0),
      datum(BUNDLE_DATUM_FREE),
      sigma0(0),
      rmsError(0),
      initialRmsError(0),
      observations(0),
      unknowns(0),
      redundancy(0),
      controlRms(0),
      precisionsComputed(false),
      seconds(0)
{
}

#ifdef RESECTION_HAVE_CERES

namespace bundle {
namespace {

//! Unknowns up to which a free network's covariance (Ceres' DENSE_SVD) is computed: measured
//! 1.5 s at 654 unknowns, 10.7 s at 1254, 55 s at 2154 (this machine, 2 cores).
constexpr int kFreeNetworkCovarianceLimit = 1500;

//! R (world -> camera) of a Rodrigues vector, by the same formula as the solver's rotation (Ceres'
//! angle-axis; cv::Rodrigues differs from it, and between calls, in the last bits).
Matx33d rotationOf(const Vec3d& rvec)
{
    Matx33d R;
    ceres::AngleAxisToRotationMatrix(rvec.val, ceres::RowMajorAdapter3x3(R.val));
    return R;
}

//! M = R^T F of the angles (block.hpp) for the Rodrigues vector of R (world -> camera).
Eigen::Matrix3d photogrammetricRotation(const Vec3d& rvec)
{
    const Matx33d R = rotationOf(rvec);
    Eigen::Matrix3d M;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            M(r, c) = R(c, r) * (c == 0 ? 1 : -1);  // (R^T F)(r, c) = R(c, r) F(c, c)
    return M;
}

//! Angles of a photograph and their standard deviations (numeric Jacobian of the angles).
void anglesOf(const double* pose, const double* cov, double scale, int order, BundleImage& out)
{
    const Vec3d rvec(pose[0], pose[1], pose[2]);
    Eigen::Vector3d a;
    out.angleOrder = core::rotationToAngles(photogrammetricRotation(rvec), a, order);
    out.angles = Vec3d(a.x(), a.y(), a.z());
    if (!cov)
        return;
    Eigen::Matrix3d J, C;
    const double h = 1e-7;
    for (int k = 0; k < 3; ++k)
    {
        Vec3d plus = rvec, minus = rvec;
        plus[k] += h;
        minus[k] -= h;
        Eigen::Vector3d ap, am;
        core::rotationToAngles(photogrammetricRotation(plus), ap, out.angleOrder);
        core::rotationToAngles(photogrammetricRotation(minus), am, out.angleOrder);
        for (int j = 0; j < 3; ++j)
            J(j, k) = std::remainder(ap[j] - am[j], 2 * CV_PI) / (2 * h);
    }
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            C(r, c) = cov[6 * r + c];
    const Eigen::Matrix3d S = J * C * J.transpose() * scale * scale;
    out.anglesSigma = Vec3d(std::sqrt(S(0, 0)), std::sqrt(S(1, 1)), std::sqrt(S(2, 2)));
    out.centreSigma = Vec3d(std::sqrt(cov[21]), std::sqrt(cov[28]), std::sqrt(cov[35])) * scale;
}

//! Standard deviations of a camera (public units) and its correlations above the limit.
void interiorPrecision(const Network& net, int k, const double* cov, double scale, double limit,
                       InteriorOrientation& sigma, std::vector<std::string>& correlations)
{
    const double s = normalisingRadius(net.cameras[k]);
    double sd[kInteriorSize];
    for (int j = 0; j < kInteriorSize; ++j)
        sd[j] = std::sqrt(std::max(0.0, cov[j * kInteriorSize + j])) * scale / publicScale(j, s);
    sigma = InteriorOrientation();
    sigma.imageSize = net.cameras[k].imageSize;
    sigma.pixelSize = net.cameras[k].pixelSize;
    double* v[kInteriorSize] = {&sigma.c,  &sigma.x0, &sigma.y0, &sigma.K1, &sigma.K2,
                                &sigma.K3, &sigma.P1, &sigma.P2, &sigma.B1, &sigma.B2};
    for (int j = 0; j < kInteriorSize; ++j)
        *v[j] = sd[j];
    for (int i = 0; i < kInteriorSize; ++i)
        for (int j = i + 1; j < kInteriorSize; ++j)
        {
            const double d = cov[i * kInteriorSize + i] * cov[j * kInteriorSize + j];
            const double r = d > 0 ? cov[i * kInteriorSize + j] / std::sqrt(d) : 0;
            if (std::abs(r) > limit)
                correlations.push_back(
                    format("camera %d: %s %s %.3f", k, kInteriorNames[i], kInteriorNames[j], r));
        }
}

/** Residual statistics: sigma0 = sqrt(v^T P v / redundancy) in pixels (P in units of the image
 *  weight; `controlTerm` the weighted control points' share, pixels^2), RMS (outliers excluded),
 *  per photograph, outlier rows. */
void residualStatistics(const Network& net, const std::vector<Vec2d>& v, double controlTerm,
                        int redundancy, const BundleOptions& o, BundleReport& report,
                        std::vector<BundleImage>& images)
{
    double sum = controlTerm;
    for (const Vec2d& r : v)
        sum += r.dot(r);
    report.sigma0 = std::sqrt(sum / redundancy);
    std::vector<double> imageSum(net.pose.size(), 0), pointSum(net.points.size(), 0);
    std::vector<int> pointInliers(net.points.size(), 0);
    report.pointRays.assign(net.points.size(), 0);
    double inlierSum = 0;
    int inliers = 0;
    for (size_t i = 0; i < v.size(); ++i)
    {
        BundleImage& img = images[net.imageIndex[net.obs[i].image]];
        ++img.observations;
        ++report.pointRays[net.obs[i].point];
        if (std::max(std::abs(v[i][0]), std::abs(v[i][1])) > o.outlierSigmas * report.sigma0)
        {
            ++img.outliers;
            report.outliers.push_back(net.obs[i].row);
            continue;
        }
        imageSum[net.obs[i].image] += v[i].dot(v[i]);
        pointSum[net.obs[i].point] += v[i].dot(v[i]);
        ++pointInliers[net.obs[i].point];
        inlierSum += v[i].dot(v[i]);
        ++inliers;
    }
    std::sort(report.outliers.begin(), report.outliers.end());
    report.rmsError = inliers ? std::sqrt(inlierSum / inliers) : 0;
    for (size_t k = 0; k < net.pose.size(); ++k)
    {
        BundleImage& img = images[net.imageIndex[k]];
        const int n = img.observations - img.outliers;
        img.rmsError = n ? std::sqrt(imageSum[k] / n) : 0;
    }
    report.pointRms.assign(net.points.size(), 0);
    for (size_t p = 0; p < net.points.size(); ++p)
        if (pointInliers[p])
            report.pointRms[p] = std::sqrt(pointSum[p] / pointInliers[p]);
}

double rms(const std::vector<Vec2d>& v)
{
    double sum = 0;
    for (const Vec2d& r : v)
        sum += r.dot(r);
    return v.empty() ? 0 : std::sqrt(sum / (double)v.size());
}

//! The adjusted photographs (orientation, angles, precisions).
void writeImages(const Network& net, const Precisions& pr, double scale, int angleOrder,
                 std::vector<BundleImage>& images)
{
    for (size_t k = 0; k < net.pose.size(); ++k)
    {
        BundleImage& img = images[net.imageIndex[k]];
        const double* pose = net.pose[k].data();
        img.adjusted = true;
        img.camera = net.imageCamera[k];
        img.R = rotationOf(Vec3d(pose[0], pose[1], pose[2]));
        img.centre = Vec3d(pose[3], pose[4], pose[5]);
        anglesOf(pose, pr.computed ? pr.pose[k].data() : nullptr, scale, angleOrder, img);
    }
}

void writePoints(const Network& net, const Precisions& pr, double scale, OutputArray ids,
                 OutputArray points, OutputArray sigmas)
{
    const int n = (int)net.points.size();
    Mat I(n, 1, CV_32S), X(n, 3, CV_64F), S(n, 3, CV_64F, Scalar(0));
    for (int p = 0; p < n; ++p)
    {
        I.at<int>(p) = net.pointId[p];
        for (int k = 0; k < 3; ++k)
        {
            X.at<double>(p, k) = net.points[p][k];
            if (pr.computed)
                S.at<double>(p, k) = std::sqrt(std::max(0.0, pr.points[p][4 * k])) * scale;
        }
    }
    I.copyTo(ids);
    X.copyTo(points);
    S.copyTo(sigmas);
}

//! RMS of the weighted control points' residuals (object units).
double controlRms(const Network& net)
{
    if (net.controlSigma == 0 || net.controlPoint.empty())
        return 0;
    double sum = 0;
    for (size_t k = 0; k < net.controlPoint.size(); ++k)
        for (int j = 0; j < 3; ++j)
            sum += std::pow(net.points[net.controlPoint[k]][j] - net.controlXYZ[k][j], 2);
    return std::sqrt(sum / (double)net.controlPoint.size());
}

}  // namespace
}  // namespace bundle

double adjustBundle(InputArray observations, const std::vector<InteriorOrientation>& cameras,
                    InputArray controlPoints, const std::vector<BlockImage>& approximations,
                    InputArray pointIds, InputArray points,
                    std::vector<InteriorOrientation>& calibrated, std::vector<BundleImage>& images,
                    OutputArray adjustedPointIds, OutputArray adjustedPoints,
                    OutputArray pointSigmas, BundleReport& report, const BundleOptions& options)
{
    CV_INSTRUMENT_REGION();
    using namespace bundle;
    const auto start = std::chrono::steady_clock::now();
    checkOptions(options);
    if (cameras.empty())
        CV_Error(Error::StsBadArg, "adjustBundle: cameras is empty");
    for (size_t k = 0; k < cameras.size(); ++k)
        checkInterior(cameras[k], format("adjustBundle: cameras[%d]", (int)k).c_str());
    if (approximations.empty())
        CV_Error(Error::StsBadArg, "adjustBundle: approximations is empty (orientBlock's images)");
    const block::Tracks t =
        block::readTracks(observations, (int)approximations.size(), "adjustBundle");
    Setup setup =
        buildNetwork(t, cameras, controlPoints, approximations, pointIds, points, options);
    Network& net = setup.net;
    const std::vector<std::array<double, 3>> reference = net.points;
    BundleReport rep;
    rep.datum = setup.datum;
    rep.unknowns = setup.unknowns;
    rep.redundancy = setup.redundancy;
    rep.observations = (int)net.obs.size();
    rep.weakPoints = setup.weakPoints;
    rep.initialRmsError = rms(imageResiduals(net));
    SolverSettings settings{options.maxIterations, options.functionTolerance, options.linearSolver,
                            options.threads, options.verbose};
    const SolverOutcome outcome = solveNetwork(net, settings);
    if (!outcome.usable)
        CV_Error(Error::StsNoConv,
                 "adjustBundle: Ceres found no usable solution: " + outcome.message);
    rep.converged = outcome.converged;
    rep.iterations = outcome.iterations;
    rep.message = outcome.message;
    rep.linearSolver = outcome.linearSolver;
    const bool free = setup.datum == BUNDLE_DATUM_FREE;
    if (free)
        alignToReference(net, reference);
    std::vector<BundleImage> imgs(approximations.size());
    rep.controlRms = controlRms(net);
    const double controlTerm =
        net.controlSigma > 0 ? std::pow(rep.controlRms * options.imageSigma / net.controlSigma, 2) *
                                   (double)net.controlPoint.size()
                             : 0.0;
    residualStatistics(net, imageResiduals(net), controlTerm, setup.redundancy, options, rep, imgs);
    Precisions pr;
    if (options.precisions && free && setup.unknowns > kFreeNetworkCovarianceLimit)
        pr.message = format(
            "no standard deviations: the free network's covariance is a dense "
            "pseudo-inverse of %d unknowns (at most %d: it grows as their cube, "
            "55 s for 2154); give control points or BUNDLE_DATUM_MINIMAL",
            setup.unknowns, kFreeNetworkCovarianceLimit);
    else if (options.precisions)
        pr = networkPrecisions(net, free, options.threads);
    rep.precisionsComputed = pr.computed;
    if (options.precisions && !pr.computed)
        rep.message += " " + pr.message;
    const double scale = rep.sigma0 / options.imageSigma;
    std::vector<InteriorOrientation> cal(cameras.size());
    rep.cameraSigmas.resize(cameras.size());
    for (size_t k = 0; k < cameras.size(); ++k)
    {
        cal[k] = cameras[k];
        unpackInterior(net.interior[k].data(), cal[k]);
        rep.cameraSigmas[k].imageSize = cameras[k].imageSize;
        rep.cameraSigmas[k].pixelSize = cameras[k].pixelSize;
        if (pr.computed)
            interiorPrecision(net, (int)k, pr.interior[k].data(), scale, options.correlationLimit,
                              rep.cameraSigmas[k], rep.correlations);
    }
    writeImages(net, pr, scale, options.angleOrder, imgs);
    writePoints(net, pr, scale, adjustedPointIds, adjustedPoints, pointSigmas);
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    calibrated = cal;
    images = imgs;
    report = rep;
    return rep.sigma0;
}

#else  // RESECTION_HAVE_CERES

double adjustBundle(InputArray, const std::vector<InteriorOrientation>&, InputArray,
                    const std::vector<BlockImage>&, InputArray, InputArray,
                    std::vector<InteriorOrientation>&, std::vector<BundleImage>&, OutputArray,
                    OutputArray, OutputArray, BundleReport&, const BundleOptions&)
{
    CV_Error(Error::StsNotImplemented,
             "adjustBundle: the resection module was built without Ceres (install Ceres, e.g. "
             "Debian's libceres-dev, and rebuild: the bundle adjustment needs it)");
}

#endif  // RESECTION_HAVE_CERES

}  // namespace resection
}  // namespace cv
