// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Block orientation without approximate values (Hattori & Seki 4., 5.(2)): the synthetic camera-
// calibration block of Fig. 1 (10 convergent photographs of a 5 m x 4 m x 2 m target field, a
// CRC-1-like camera with the Table 2 interior orientation as the truth), oriented from its image
// points with only the nominal principal distance; photographs 1 and 10 printed beside the truth
// in the layout of Table 2 (unified model frame of the reference model 3-8, base 1).
//   block_orientation [noise_px=0.5] [seed=1]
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

// Table 2's reading of the angles: model -> camera Rx(Omega) Ry(Phi) Rz(K) (photogrammetric).
Vec3d table2Angles(const Matx33d& Q)
{
    const double deg = 180.0 / CV_PI;
    return Vec3d(std::atan2(-Q(1, 2), Q(2, 2)) * deg,
                 std::asin(std::max(-1.0, std::min(1.0, Q(0, 2)))) * deg,
                 std::atan2(-Q(0, 1), Q(0, 0)) * deg);
}

void printPhotograph(const resection_test::CalibrationBlock& b, const BlockImage& image, int k)
{
    const auto truth = resection_test::unifiedModelOrientation(b, k);
    const Matx33d F = Matx33d::diag(Vec3d(1, -1, -1));
    const Vec3d a = table2Angles(F * image.R), t(truth.omegaDeg, truth.phiDeg, truth.kappaDeg);
    const char* names[] = {"Omega (deg)", "Phi (deg)", "K (deg)"};
    std::printf("photo %d (route %d, %.2f px)      approx.     truth\n", k + 1, image.route,
                image.rmsError);
    for (int i = 0; i < 3; ++i)
        std::printf("  %-12s           %9.3f %9.3f\n", names[i], a[i], t[i]);
    const char* axes[] = {"X0", "Y0", "Z0"};
    for (int i = 0; i < 3; ++i)
        std::printf("  %-12s           %9.3f %9.3f\n", axes[i], image.centre[i], truth.centre[i]);
}

}  // namespace

int main(int argc, char** argv)
{
    const double noise = argc > 1 ? std::atof(argv[1]) : 0.5;
    const auto seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1ull;
    const auto b = resection_test::makeCalibrationBlock(noise, true, seed);
    BlockCamera camera;  // what the user knows: format, pixel size, nominal principal distance
    camera.imageSize = b.imageSize;
    camera.pixelSize = Vec2d(b.pixelSizeMm, b.pixelSizeMm);
    camera.principalDistance = b.nominalPrincipalDistanceMm;
    BlockOptions options;
    options.referencePair = Vec2i(2, 7);  // photographs 3 and 8, the reference model of Fig. 5
    std::vector<BlockImage> images;
    Mat ids, points, rays;
    BlockReport report;
    const int oriented = orientBlock(b.observations, {camera}, noArray(), images, ids, points, rays,
                                     report, options);
    std::printf(
        "Synthetic calibration block (Hattori & Seki Fig. 1): %d photographs, %d "
        "observations, %.2f px noise, Table 2 distortion uncorrected\n",
        b.images(), b.observations.rows, noise);
    std::printf("oriented %d/%d, %d points, image RMS %.2f px, %.3f s\n\n", oriented, b.images(),
                ids.rows, report.imageRms, report.seconds);
    double sum = 0;
    for (int k = 0; k < ids.rows; ++k)
    {
        const Vec3d X(points.at<double>(k, 0), points.at<double>(k, 1), points.at<double>(k, 2));
        const Vec3d T = resection_test::toUnifiedModel(b, b.points[ids.at<int>(k) - 101]);
        sum += std::pow(norm(X - T), 2);
    }
    for (int k : {0, 9})
        printPhotograph(b, images[k], k);
    // The model is half the real scale (base 3-8: 2 m = 1): millimetres of the model, as Table 2.
    std::printf(
        "\nRMS difference of the target coordinates from the truth, model frame: %.1f mm "
        "(model units x 1000)\n",
        1e3 * std::sqrt(sum / std::max(1, ids.rows)));
    return oriented == b.images() ? 0 : 1;
}
