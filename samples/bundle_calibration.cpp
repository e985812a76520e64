// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
/** @file bundle_calibration.cpp
@brief Self-calibrating bundle adjustment (Hattori & Seki 5.(2), Table 2) on the synthetic
camera-calibration block of Fig. 1.

The block (10 convergent photographs of a 5 m x 4 m x 2 m field of 63 targets, a CRC-1-like camera
with Table 2's interior orientation as the truth; test/common/calibration_block.hpp, generated
here, no data files) is oriented from its image points with only the nominal principal distance
(cv::resection::orientBlock), then adjusted with c, x0, y0, K1, K2, P1, P2 unknown
(cv::resection::adjustBundle, INTERIOR_PAPER) under minimal constraints as in the paper (X, Y, Z
of two targets and Z of a third held at their approximations; no control). It prints Table 2's
interior orientation: the truth, the approximation (the nominal camera: principal point at the
image centre, no distortion) and the adjusted value with its standard deviation; then sigma0 and
the RMS image residual.

Usage: bundle_calibration [noise_px=0.1] [seed=1] (0.1 px = 1 um at the block's 10 um pixels).
*/
#include <opencv2/core.hpp>
#include <opencv2/resection.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "calibration_block.hpp"

namespace {

using namespace cv;
using namespace cv::resection;

//! The camera as the user knows it: format, pixel size, nominal principal distance.
BlockCamera nominalCamera(const resection_test::CalibrationBlock& b)
{
    BlockCamera camera;
    camera.imageSize = b.imageSize;
    camera.pixelSize = Vec2d(b.pixelSizeMm, b.pixelSizeMm);
    camera.principalDistance = b.nominalPrincipalDistanceMm;
    return camera;
}

/** Table 2's truth in bundle.hpp's frame: the principal point about the pixel point imageSize / 2
(the block's fiducial centre is (W - 1) / 2, half a pixel = 5 um away). */
InteriorOrientation trueInterior(const resection_test::CalibrationBlock& b)
{
    BlockCamera camera = nominalCamera(b);
    camera.principalDistance = b.c;
    camera.principalPoint = Point2d(b.cameraMatrix()(0, 2), b.cameraMatrix()(1, 2));
    InteriorOrientation io = interiorFromBlockCamera(camera);
    io.K1 = b.K1, io.K2 = b.K2, io.P1 = b.P1, io.P2 = b.P2;
    return io;
}

void printTable(const InteriorOrientation& truth, const InteriorOrientation& approx,
                const InteriorOrientation& adjusted, const InteriorOrientation& sigma)
{
    const char* names[] = {"c (mm)",     "x0 (mm)",    "y0 (mm)",   "K1 (mm^-2)",
                           "K2 (mm^-4)", "P1 (mm^-1)", "P2 (mm^-1)"};
    const auto values = [](const InteriorOrientation& io) {
        return std::vector<double>{io.c, io.x0, io.y0, io.K1, io.K2, io.P1, io.P2};
    };
    const std::vector<double> t = values(truth), a = values(approx), v = values(adjusted),
                              s = values(sigma);
    std::printf("%-11s %12s %12s %12s    %-10s %s\n", "", "truth", "approx.", "adjusted",
                "std. dev.", "(adj. - truth) / sd");
    for (int k = 0; k < 7; ++k)
    {
        // c, x0, y0 in mm as Table 2 prints them; the distortion coefficients in e-notation
        const char* f = k < 3 ? "%12.4f" : "%12.3e";
        std::printf("%-11s ", names[k]);
        for (double x : {t[k], a[k], v[k]})
            std::printf(f, x), std::printf(" ");
        std::printf("+- %-10.2e %+.2f\n", s[k], s[k] > 0 ? (v[k] - t[k]) / s[k] : 0.0);
    }
}

}  // namespace

int main(int argc, char** argv)
{
    const double noise = argc > 1 ? std::atof(argv[1]) : 0.1;
    const auto seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1ull;
    const auto b = resection_test::makeCalibrationBlock(noise, true, seed);
    BlockOptions blockOptions;
    blockOptions.referencePair = Vec2i(2, 7);  // photographs 3 and 8, the reference model of Fig. 5
    std::vector<BlockImage> approx;
    Mat ids, points, rays;
    BlockReport blockReport;
    const int oriented = orientBlock(b.observations, {nominalCamera(b)}, noArray(), approx, ids,
                                     points, rays, blockReport, blockOptions);
    std::printf(
        "Synthetic calibration block (Hattori & Seki Fig. 1): %d photographs, %d "
        "observations, %.2f px (%.1f um) noise\n",
        b.images(), b.observations.rows, noise, 1e3 * noise * b.pixelSizeMm);
    std::printf(
        "orientBlock: %d/%d oriented, %d points, image RMS %.2f px (distortion "
        "uncorrected)\n",
        oriented, b.images(), ids.rows, blockReport.imageRms);

    const InteriorOrientation start = interiorFromBlockCamera(nominalCamera(b));
    BundleOptions options;
    options.calibrate = INTERIOR_PAPER;
    options.datum = BUNDLE_DATUM_MINIMAL;
    std::vector<InteriorOrientation> calibrated;
    std::vector<BundleImage> images;
    Mat adjustedIds, adjustedPoints, pointSigmas;
    BundleReport report;
    try
    {
        adjustBundle(b.observations, {start}, noArray(), approx, ids, points, calibrated, images,
                     adjustedIds, adjustedPoints, pointSigmas, report, options);
    }
    catch (const cv::Exception& e)
    {
        std::printf("adjustBundle failed: %s\n", e.what());
        return 1;
    }
    std::printf("adjustBundle: %s, %d iterations, %d unknowns, redundancy %d, %.3f s\n\n",
                report.converged ? "converged" : "not converged", report.iterations,
                report.unknowns, report.redundancy, report.seconds);
    std::printf("Table 2, interior orientation (principal point about the image centre):\n");
    printTable(trueInterior(b), start, calibrated[0], report.cameraSigmas[0]);
    std::printf("\nsigma0 %.3f px (%.2f um), RMS %.3f px (approximations: %.2f px)\n",
                report.sigma0, 1e3 * report.sigma0 * b.pixelSizeMm, report.rmsError,
                report.initialRmsError);
    for (const std::string& c : report.correlations)
        std::printf("correlation %s\n", c.c_str());
    return report.converged && report.precisionsComputed && oriented == b.images() ? 0 : 1;
}
