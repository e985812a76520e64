// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// adjustBundle() (bundle.hpp): the self-calibrating bundle adjustment on the synthetic calibration
// block of Hattori & Seki (Table 2's interior orientation as the truth, test/common/
// calibration_block.hpp) and on the real DBAT block (../shared/data/dbat_camcal, skipped when
// absent): recovery of the truth, calibrated standard deviations, datum invariance, bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "calibration_block.hpp"
#include "expect_throws.hpp"
#include "interior_parameters.hpp"
#include "opencv2/resection.hpp"

namespace {

using namespace cv;
using namespace cv::resection;
using resection_test::CalibrationBlock;

//! The block's camera as the user knows it: nominal c, principal point at the image centre.
InteriorOrientation nominalInterior(const CalibrationBlock& b)
{
    BlockCamera cam;
    cam.imageSize = b.imageSize;
    cam.pixelSize = Vec2d(b.pixelSizeMm, b.pixelSizeMm);
    cam.principalDistance = b.nominalPrincipalDistanceMm;
    return interiorFromBlockCamera(cam);
}

//! The truth in bundle.hpp's frame (origin at the pixel point imageSize / 2, not the fiducial
//! centre (W - 1) / 2 of the block).
InteriorOrientation trueInterior(const CalibrationBlock& b)
{
    BlockCamera cam;
    cam.imageSize = b.imageSize;
    cam.pixelSize = Vec2d(b.pixelSizeMm, b.pixelSizeMm);
    cam.principalDistance = b.c;
    cam.principalPoint = Point2d(b.cameraMatrix()(0, 2), b.cameraMatrix()(1, 2));
    InteriorOrientation io = interiorFromBlockCamera(cam);
    io.K1 = b.K1;
    io.K2 = b.K2;
    io.P1 = b.P1;
    io.P2 = b.P2;
    return io;
}

struct Adjusted
{
    std::vector<BlockImage> approx;
    Mat approxIds, approxPoints;
    std::vector<InteriorOrientation> cal;
    std::vector<BundleImage> images;
    Mat ids, points, sigmas;
    BundleReport report;
};

//! The control of the synthetic block: 4 targets spread over the field, at their true coordinates.
Mat syntheticControl(const CalibrationBlock& b)
{
    Mat c(0, 4, CV_64F);
    for (size_t k : {size_t(0), b.points.size() / 3, 2 * b.points.size() / 3, b.points.size() - 1})
    {
        const Vec3d& X = b.points[k];
        Mat row = (Mat_<double>(1, 4) << b.pointIds[k], X[0], X[1], X[2]);
        c.push_back(row);
    }
    return c;
}

//! orientBlock() from nothing, then adjustBundle() from its approximations.
Adjusted approximateAndAdjust(const CalibrationBlock& b, InputArray control,
                              const BundleOptions& options)
{
    Adjusted a;
    BlockCamera cam;
    cam.imageSize = b.imageSize;
    cam.pixelSize = Vec2d(b.pixelSizeMm, b.pixelSizeMm);
    cam.principalDistance = b.nominalPrincipalDistanceMm;
    Mat rays;
    BlockReport blockReport;
    BlockOptions bo;
    bo.referencePair = Vec2i(2, 7);  // photographs 3 and 8 (Fig. 5)
    EXPECT_EQ(orientBlock(b.observations, {cam}, control, a.approx, a.approxIds, a.approxPoints,
                          rays, blockReport, bo),
              b.images());
    adjustBundle(b.observations, {nominalInterior(b)}, control, a.approx, a.approxIds,
                 a.approxPoints, a.cal, a.images, a.ids, a.points, a.sigmas, a.report, options);
    return a;
}

using resection_test::InteriorParameter;
using resection_test::kInteriorParameters;

// The parameters that the default adjustment estimates: eq. 36 (c x0 y0 K1 K2 P1 P2); K3, B1
// and B2 stay fixed.
std::vector<InteriorParameter> estimatedParameters()
{
    const std::string fixed[] = {"K3", "B1", "B2"};
    std::vector<InteriorParameter> v;
    for (const InteriorParameter& p : kInteriorParameters)
        if (std::find(std::begin(fixed), std::end(fixed), p.name) == std::end(fixed))
            v.push_back(p);
    return v;
}

TEST(BundleSynthetic, NoiseFreeRecoversTable2InteriorOrientationFromTheApproximations)
{
    const CalibrationBlock b = resection_test::makeCalibrationBlock(0.0, true, 1);
    const Adjusted a = approximateAndAdjust(b, noArray(), BundleOptions());
    ASSERT_TRUE(a.report.converged) << a.report.message;
    EXPECT_EQ(a.report.datum, BUNDLE_DATUM_FREE);
    EXPECT_LT(a.report.sigma0, 1e-6);
    EXPECT_GT(a.report.initialRmsError, 1.0);  // Table 2 distortion: 5.7 px radial at 115 mm
    const InteriorOrientation& est = a.cal[0];
    const InteriorOrientation truth = trueInterior(b);
    // 1e-7 of the value's effect at the format corner (s = 163 mm half-diagonal)
    const double s = 0.5 * std::hypot(230.0, 230.0);
    for (const InteriorParameter& p : kInteriorParameters)
        EXPECT_LT(std::abs(est.*p.value - truth.*p.value) * std::pow(s, p.radiusPower), 1e-7)
            << p.name << " " << est.*p.value << " vs " << truth.*p.value;
}

TEST(BundleSynthetic, ControlDatumMatchesTheTruthWithinThreeSigmaIn95PercentOfSeeds)
{
    const int seeds = 100;
    const std::vector<InteriorParameter> estimated = estimatedParameters();
    std::vector<int> inside(estimated.size(), 0);  // by parameter of `estimated`
    int pointsInside = 0, pointsAll = 0, centresInside = 0, centresAll = 0;
    for (int seed = 1; seed <= seeds; ++seed)
    {
        const CalibrationBlock b = resection_test::makeCalibrationBlock(0.1, true, seed);  // 1 um
        const Adjusted a = approximateAndAdjust(b, syntheticControl(b), BundleOptions());
        ASSERT_TRUE(a.report.precisionsComputed) << a.report.message;
        ASSERT_EQ(a.report.datum, BUNDLE_DATUM_CONTROL);
        const InteriorOrientation& est = a.cal[0];
        const InteriorOrientation& sd = a.report.cameraSigmas[0];
        const InteriorOrientation truth = trueInterior(b);
        for (size_t k = 0; k < estimated.size(); ++k)
        {
            const auto value = estimated[k].value;
            inside[k] += std::abs(est.*value - truth.*value) <= 3 * sd.*value;
        }
        for (int p = 0; p < a.ids.rows; ++p)
        {
            const Vec3d& X = b.points[a.ids.at<int>(p) - b.pointIds.front()];
            for (int j = 0; j < 3; ++j)
            {
                if (a.sigmas.at<double>(p, j) == 0)
                    continue;  // a control point held fixed
                ++pointsAll;
                pointsInside +=
                    std::abs(a.points.at<double>(p, j) - X[j]) <= 3 * a.sigmas.at<double>(p, j);
            }
        }
        for (int k = 0; k < b.images(); ++k)
            for (int j = 0; j < 3; ++j, ++centresAll)
                centresInside += std::abs(a.images[k].centre[j] - b.centres[k][j]) <=
                                 3 * a.images[k].centreSigma[j];
    }
    std::string coverage;
    for (size_t k = 0; k < estimated.size(); ++k)
    {
        EXPECT_GE(inside[k], 95) << estimated[k].name << ": " << inside[k] << " of " << seeds;
        coverage += std::string(k ? " " : "") + estimated[k].name + " " + std::to_string(inside[k]);
    }
    EXPECT_GE(pointsInside, 0.95 * pointsAll) << pointsInside << " of " << pointsAll;
    EXPECT_GE(centresInside, 0.95 * centresAll) << centresInside << " of " << centresAll;
    std::printf(
        "[ bundle   ] 3-sigma coverage over %d seeds: %s, points %.1f %%, centres %.1f %%\n", seeds,
        coverage.c_str(), 100.0 * pointsInside / pointsAll, 100.0 * centresInside / centresAll);
}

TEST(BundleSynthetic, SameOptimumFromTheApproximationsAndFromThePerturbedTruth)
{
    const CalibrationBlock b = resection_test::makeCalibrationBlock(0.2, true, 5);  // 2 um
    const Mat control = syntheticControl(b);
    const Adjusted a = approximateAndAdjust(b, control, BundleOptions());
    // The perturbed truth: 0.5 degree, 5 cm, 1 cm, 1 mm of c.
    resection_test::calibration_detail::SplitMix64 rng(99);
    auto jitter = [&](double amplitude) { return amplitude * (2 * rng.unit() - 1); };
    std::vector<BlockImage> start(b.images());
    for (int k = 0; k < b.images(); ++k)
    {
        Matx33d dR;
        Rodrigues(Vec3d(jitter(0.0087), jitter(0.0087), jitter(0.0087)), dR);
        start[k].oriented = true;
        start[k].R = dR * b.R[k];
        start[k].centre = b.centres[k] + Vec3d(jitter(0.05), jitter(0.05), jitter(0.05));
    }
    Mat ids(0, 1, CV_32S), X(0, 3, CV_64F);
    for (size_t p = 0; p < b.points.size(); ++p)
    {
        ids.push_back(b.pointIds[p]);
        Mat row = (Mat_<double>(1, 3) << b.points[p][0] + jitter(0.01),
                   b.points[p][1] + jitter(0.01), b.points[p][2] + jitter(0.01));
        X.push_back(row);
    }
    InteriorOrientation io0 = nominalInterior(b);
    io0.c = b.c + 1.0;
    std::vector<InteriorOrientation> cal;
    std::vector<BundleImage> images;
    Mat outIds, outX, outS;
    BundleReport rep;
    adjustBundle(b.observations, {io0}, control, start, ids, X, cal, images, outIds, outX, outS,
                 rep);
    ASSERT_TRUE(rep.converged) << rep.message;
    EXPECT_NEAR(rep.sigma0, a.report.sigma0, 1e-9 * a.report.sigma0);
    const InteriorOrientation &e1 = a.cal[0], &e2 = cal[0], &sd = a.report.cameraSigmas[0];
    for (const InteriorParameter& p : estimatedParameters())
        EXPECT_LT(std::abs(e1.*p.value - e2.*p.value), 1e-4 * sd.*p.value) << p.name;
    ASSERT_EQ(outX.rows, a.points.rows);
    EXPECT_LT(norm(outX, a.points, NORM_INF), 1e-4 * 1e-3);  // 1e-4 of a 1 mm sigma
}

TEST(BundleSynthetic, InteriorOrientationDoesNotDependOnTheDatum)
{
    const CalibrationBlock b = resection_test::makeCalibrationBlock(0.1, true, 11);
    const Mat control = syntheticControl(b);
    BundleOptions o;
    const Adjusted fixedControl = approximateAndAdjust(b, control, o);
    o.datum = BUNDLE_DATUM_MINIMAL;
    const Adjusted minimal = approximateAndAdjust(b, control, o);
    o.datum = BUNDLE_DATUM_FREE;
    const Adjusted free = approximateAndAdjust(b, noArray(), o);
    EXPECT_EQ(fixedControl.report.datum, BUNDLE_DATUM_CONTROL);
    EXPECT_EQ(minimal.report.datum, BUNDLE_DATUM_MINIMAL);
    // Minimal constraints and the free network: the same residuals and interior orientation, and
    // (datum-invariant) the same standard deviations of the interior orientation.
    EXPECT_NEAR(minimal.report.sigma0, free.report.sigma0, 1e-8 * free.report.sigma0);
    for (const InteriorParameter& p : estimatedParameters())
    {
        const double m = minimal.cal[0].*p.value, f = free.cal[0].*p.value,
                     ms = minimal.report.cameraSigmas[0].*p.value,
                     fs = free.report.cameraSigmas[0].*p.value,
                     cs = fixedControl.report.cameraSigmas[0].*p.value,
                     c = fixedControl.cal[0].*p.value;
        EXPECT_LT(std::abs(m - f), 1e-4 * fs) << p.name;
        EXPECT_NEAR(ms, fs, 1e-3 * fs) << p.name;
        // 4 fixed control points constrain a little more: the same values within their sigma.
        EXPECT_LT(std::abs(c - f), fs) << p.name;
        EXPECT_LE(cs, fs * 1.001) << p.name;
    }
}

TEST(BundleSynthetic, CauchyLossFlagsBlunders)
{
    CalibrationBlock b = resection_test::makeCalibrationBlock(0.1, true, 21);
    const std::vector<int> blunders = {17, 230, 455};
    for (int r : blunders)
        b.observations.at<double>(r, 2) += 40.0;  // 40 px = 0.4 mm
    BundleOptions o;
    o.loss = BUNDLE_LOSS_CAUCHY;
    o.lossScale = 1.0;
    const Adjusted a = approximateAndAdjust(b, syntheticControl(b), o);
    ASSERT_TRUE(a.report.converged) << a.report.message;
    for (int r : blunders)
        EXPECT_TRUE(std::count(a.report.outliers.begin(), a.report.outliers.end(), r))
            << "row " << r;
    EXPECT_LE(a.report.outliers.size(), blunders.size() + 3);
    EXPECT_LT(a.report.rmsError, 0.3);
    EXPECT_LT(std::abs(a.cal[0].c - b.c), 5 * a.report.cameraSigmas[0].c);
    // per point: its rays (every observation of the block, blunders included) and an RMS
    // without the flagged rays, at the noise level also for the points of the blunders
    ASSERT_EQ(a.report.pointRays.size(), size_t(a.ids.rows));
    ASSERT_EQ(a.report.pointRms.size(), size_t(a.ids.rows));
    int rays = 0;
    for (int k = 0; k < a.ids.rows; ++k)
    {
        rays += a.report.pointRays[k];
        EXPECT_GE(a.report.pointRays[k], 2);
        EXPECT_LT(a.report.pointRms[k], 1.0) << "point " << a.ids.at<int>(k);
    }
    EXPECT_EQ(rays, b.observations.rows);
}

TEST(BundleBadInput, ClearErrorsAndInputsUntouched)
{
    const CalibrationBlock b = resection_test::makeCalibrationBlock(0.1, true, 2);
    Adjusted a = approximateAndAdjust(b, noArray(), BundleOptions());
    const Mat observations = b.observations.clone();
    std::vector<InteriorOrientation> cal;
    std::vector<BundleImage> images;
    Mat ids, X, S;
    BundleReport rep;
    auto run = [&](const Mat& obs, const std::vector<InteriorOrientation>& cams, InputArray control,
                   const BundleOptions& o) {
        adjustBundle(obs, cams, control, a.approx, a.approxIds, a.approxPoints, cal, images, ids, X,
                     S, rep, o);
    };
    const InteriorOrientation io = nominalInterior(b);
    BundleOptions o;
    o.datum = BUNDLE_DATUM_CONTROL;
    resection_test::expectThrows([&] { run(observations, {io}, noArray(), o); }, Error::StsBadArg,
                                 "options.datum = BUNDLE_DATUM_CONTROL, but 0",
                                 "control datum without control points");
    Mat nan = observations.clone();
    nan.at<double>(5, 3) = std::numeric_limits<double>::quiet_NaN();
    resection_test::expectThrows([&] { run(nan, {io}, noArray(), BundleOptions()); },
                                 Error::StsBadArg, "adjustBundle: observations row 5: y = nan",
                                 "NaN pixel");
    InteriorOrientation badC = io;
    badC.c = -1;
    resection_test::expectThrows([&] { run(observations, {badC}, noArray(), BundleOptions()); },
                                 Error::StsBadArg, "cameras[0].c = -1", "negative c");
    BundleOptions badSigma;
    badSigma.imageSigma = 0;
    resection_test::expectThrows([&] { run(observations, {io}, noArray(), badSigma); },
                                 Error::StsBadArg, "options.imageSigma = 0", "zero sigma");
    // Control points are checked whatever the datum (a fuzzer finding: the minimal datum did not
    // read them, so NaN coordinates passed).
    Mat control = syntheticControl(b);
    control.at<double>(2, 3) = std::numeric_limits<double>::quiet_NaN();
    BundleOptions minimal;
    minimal.datum = BUNDLE_DATUM_MINIMAL;
    resection_test::expectThrows([&] { run(observations, {io}, control, minimal); },
                                 Error::StsBadArg, "controlPoints row 2", "NaN control, minimal");
    // Too few rays: only photographs 1 and 2 oriented, 3 points.
    std::vector<BlockImage> two(a.approx.size());
    two[0] = a.approx[0];
    two[1] = a.approx[1];
    resection_test::expectThrows(
        [&] {
            adjustBundle(observations, {io}, noArray(), two, a.approxIds.rowRange(0, 3),
                         a.approxPoints.rowRange(0, 3), cal, images, ids, X, S, rep);
        },
        Error::StsBadArg, "no redundancy", "two photographs, three points");
    EXPECT_EQ(norm(observations, b.observations, NORM_INF), 0);
    EXPECT_TRUE(cal.empty());  // outputs untouched on failure
}

// ---- the real block (DBAT) -------------------------------------------------------------------

std::string realBlockPath()
{
    return std::string(RESECTION_TEST_DATA_DIR) +
           "/../../../shared/data/dbat_camcal/camcal_observations.yml";
}

struct RealRun
{
    std::vector<InteriorOrientation> cal;
    BundleReport report;
    int oriented = 0;
};

RealRun calibrateRealBlock(bool withControl, double controlSigma = 0, int calibrate = INTERIOR_ALL)
{
    Mat obs, control;
    std::vector<BlockCamera> cams;
    std::vector<String> names;
    BlockOptions bo;
    readBlock(realBlockPath(), obs, cams, control, names, bo);
    if (!withControl)
        control = Mat();
    RealRun r;
    std::vector<BlockImage> approx;
    Mat ids, X, rays, outIds, outX, outS;
    BlockReport br;
    r.oriented = orientBlock(obs, cams, control, approx, ids, X, rays, br, bo);
    BundleOptions o;
    o.calibrate = calibrate;
    o.controlSigma = controlSigma;
    std::vector<BundleImage> images;
    adjustBundle(obs, {interiorFromBlockCamera(cams[0])}, control, approx, ids, X, r.cal, images,
                 outIds, outX, outS, r.report, o);
    return r;
}

TEST(BundleRealBlock, SelfCalibrationWithAndWithoutControl)
{
    if (!std::ifstream(realBlockPath()).good())
        GTEST_SKIP() << "the DBAT block is absent: " << realBlockPath();
    // The control points are the nominal corners of a 1 m square: held fixed they strain the
    // network (12 constraints for a datum of 7); weighted with 1 mm they do not.
    const RealRun fixed = calibrateRealBlock(true), c = calibrateRealBlock(true, 0.001),
                  f = calibrateRealBlock(false);
    std::printf("[ bundle   ] DBAT, control fixed: c %.4f mm, sigma0 %.3f px, RMS %.3f px\n",
                fixed.cal[0].c, fixed.report.sigma0, fixed.report.rmsError);
    ASSERT_EQ(c.oriented, 21);
    ASSERT_TRUE(c.report.converged) << c.report.message;
    ASSERT_TRUE(c.report.precisionsComputed) << c.report.message;
    EXPECT_EQ(c.report.datum, BUNDLE_DATUM_CONTROL);
    EXPECT_EQ(f.report.datum, BUNDLE_DATUM_FREE);
    const InteriorOrientation& io = c.cal[0];
    const InteriorOrientation& sd = c.report.cameraSigmas[0];
    std::printf(
        "[ bundle   ] DBAT, 4 control points: c %.4f +- %.4f mm, x0 %.4f +- %.4f, y0 %.4f "
        "+- %.4f mm, K1 %.4e K2 %.4e K3 %.4e P1 %.3e P2 %.3e B1 %.2e B2 %.2e, sigma0 %.3f "
        "px, RMS %.3f px (from %.2f px), %d iterations, %.2f s\n",
        io.c, sd.c, io.x0, sd.x0, io.y0, sd.y0, io.K1, io.K2, io.K3, io.P1, io.P2, io.B1, io.B2,
        c.report.sigma0, c.report.rmsError, c.report.initialRmsError, c.report.iterations,
        c.report.seconds);
    for (const std::string& s : c.report.correlations)
        std::printf("[ bundle   ]   correlation %s\n", s.c_str());
    // A well-marked target block: a few tenths of a pixel.
    EXPECT_LT(c.report.rmsError, 0.5);
    // The EXIF focal length 7.3 mm is the only prior; the principal point near the centre.
    EXPECT_NEAR(io.c, 7.3, 0.3);
    EXPECT_LT(std::hypot(io.x0, io.y0), 0.3);
    // Without control: the same interior orientation and sigma0 within the controlled sigmas.
    const InteriorOrientation& g = f.cal[0];
    std::printf("[ bundle   ] DBAT, free network: c %.4f, x0 %.4f, y0 %.4f mm, sigma0 %.3f px\n",
                g.c, g.x0, g.y0, f.report.sigma0);
    EXPECT_LT(std::abs(g.c - io.c), sd.c);
    EXPECT_LT(std::abs(g.x0 - io.x0), sd.x0);
    EXPECT_LT(std::abs(g.y0 - io.y0), sd.y0);
    // sigma0: the free network is the controlled one without 5 constraints, so it cannot fit
    // worse; the two differ by 1.1 standard deviations of sigma0 (sigma0 / sqrt(2 redundancy)):
    // the nominal corners are 0.6 mm off the block's own shape (chi^2 of the control ~100 on 5
    // degrees of freedom), more than 1 sigma, within 2.
    const double sigmaOfSigma0 = c.report.sigma0 / std::sqrt(2.0 * c.report.redundancy);
    EXPECT_LE(f.report.sigma0, c.report.sigma0);
    EXPECT_NEAR(f.report.sigma0, c.report.sigma0, 2 * sigmaOfSigma0);
    std::printf(
        "[ bundle   ] DBAT: control RMS %.2f mm (weighted), redundancy %d, sigma0 free - "
        "controlled = %.2f sigma(sigma0)\n",
        1e3 * c.report.controlRms, c.report.redundancy,
        (f.report.sigma0 - c.report.sigma0) / sigmaOfSigma0);
}

TEST(BundleRealBlock, DbatParameterSetWithFixedControl)
{
    if (!std::ifstream(realBlockPath()).good())
        GTEST_SKIP() << "the DBAT block is absent: " << realBlockPath();
    // The parameter set of DBAT's own calibration of this block (c, principal point, K1-K3, P1,
    // P2 and an affinity; no shear), the 4 control points fixed: printed for doc/
    // bundle_adjustment.md's comparison with the published result (not asserted against it).
    const int set = INTERIOR_ALL & ~INTERIOR_B2;
    const RealRun r = calibrateRealBlock(true, 0, set);
    ASSERT_TRUE(r.report.converged) << r.report.message;
    const InteriorOrientation &io = r.cal[0], &sd = r.report.cameraSigmas[0];
    std::printf(
        "[ bundle   ] DBAT set, control fixed: c %.5f +- %.5f, x0 %.5f +- %.5f, y0 %.5f +- "
        "%.5f mm, K1 %.5e K2 %.5e K3 %.5e P1 %.4e P2 %.4e B1 %.2e, sigma0 %.4f px\n",
        io.c, sd.c, io.x0, sd.x0, io.y0, sd.y0, io.K1, io.K2, io.K3, io.P1, io.P2, io.B1,
        r.report.sigma0);
    EXPECT_EQ(io.B2, 0.0);  // held
    // one parameter fewer than INTERIOR_ALL: sigma0 cannot be smaller
    EXPECT_GE(r.report.sigma0, calibrateRealBlock(true).report.sigma0);
    EXPECT_LT(r.report.rmsError, 0.3);  // a well-marked target block: a few tenths of a pixel
}

}  // namespace
