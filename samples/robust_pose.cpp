// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Robust pose from many 3D-2D correspondences with outliers: cv::resection::solvePnPRansac (the
// Zeng-Wang P3P in a Fischler-Bolles RANSAC with MSAC scoring, local optimisation and a final
// refinement), what its report holds, and the same scene through cv::solvePnPRansac(SOLVEPNP_P3P).
//
// The synthetic scene: a 640 x 480 camera with f = 800 px; 1,000 object points 2..10 m in front
// of it; 60 % of the correspondences are right (their pixels carry 0.5 px Gaussian noise), 40 %
// are wrong (a pixel drawn anywhere in the image). Both solvers get a 2 px threshold, confidence
// 0.999 and at most 10,000 iterations.
//
// Usage: robust_pose          (no arguments; exits 0 when the pose is found within 1e-3 rad)
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/resection.hpp>
#include <opencv2/resection/pnp_ransac.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

struct Scene
{
    cv::Matx33d K{800, 0, 320, 0, 800, 240, 0, 0, 1};
    cv::Vec3d rvec, tvec;  // the truth: x_cam = R(rvec) X + tvec
    std::vector<cv::Point3d> objectPoints;
    std::vector<cv::Point2d> imagePoints;
    std::vector<bool> correct;
};

Scene makeScene(int count, double outlierShare, double noisePx, cv::RNG& rng)
{
    Scene s;
    s.rvec = cv::Vec3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
    s.tvec = cv::Vec3d(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0));
    cv::Matx33d R;
    cv::Rodrigues(s.rvec, R);
    for (int i = 0; i < count; ++i)
    {
        // A point seen at pixel (u, v) at depth z, mapped to the object frame: X = R^T (x_cam - t).
        const double u = rng.uniform(0.0, 640.0), v = rng.uniform(0.0, 480.0);
        const double z = rng.uniform(2.0, 10.0);
        const cv::Vec3d xc((u - s.K(0, 2)) / s.K(0, 0) * z, (v - s.K(1, 2)) / s.K(1, 1) * z, z);
        const cv::Vec3d X = R.t() * (xc - s.tvec);
        s.objectPoints.emplace_back(X[0], X[1], X[2]);
        s.correct.push_back(rng.uniform(0.0, 1.0) >= outlierShare);
    }
    cv::projectPoints(s.objectPoints, s.rvec, s.tvec, s.K, cv::noArray(), s.imagePoints);
    for (int i = 0; i < count; ++i)
    {
        if (s.correct[static_cast<size_t>(i)])
            s.imagePoints[static_cast<size_t>(i)] +=
                cv::Point2d(rng.gaussian(noisePx), rng.gaussian(noisePx));
        else
            s.imagePoints[static_cast<size_t>(i)] =
                cv::Point2d(rng.uniform(0.0, 640.0), rng.uniform(0.0, 480.0));
    }
    return s;
}

struct PoseError
{
    double rotationRad, translation, station;
};

PoseError poseError(const Scene& s, const cv::Mat& rvec, const cv::Mat& tvec)
{
    cv::Matx33d R, Rt;
    cv::Rodrigues(rvec, R);
    cv::Rodrigues(s.rvec, Rt);
    const cv::Matx33d D = R * Rt.t();
    const double c = std::max(-1.0, std::min(1.0, 0.5 * (cv::trace(D) - 1.0)));
    cv::Vec3d t;
    tvec.reshape(1, 3).convertTo(t, CV_64F);
    const cv::Vec3d C = -(R.t() * t), Ct = -(Rt.t() * s.tvec);
    return {std::acos(c), cv::norm(t - s.tvec), cv::norm(C - Ct)};
}

void printInlierQuality(const Scene& s, const std::vector<int>& inliers)
{
    int right = 0;
    for (int i : inliers)
        right += s.correct[static_cast<size_t>(i)] ? 1 : 0;
    const int correct = static_cast<int>(std::count(s.correct.begin(), s.correct.end(), true));
    std::printf(
        "  inliers                    %d: %d of the %d right correspondences, %d wrong ones\n",
        static_cast<int>(inliers.size()), right, correct, static_cast<int>(inliers.size()) - right);
}

void printPoseError(const PoseError& e)
{
    std::printf(
        "  pose error vs truth        rotation %.3g rad (%.4f deg), translation %.3g m, "
        "camera centre %.3g m\n",
        e.rotationRad, e.rotationRad * 180.0 / CV_PI, e.translation, e.station);
}

}  // namespace

int main()
{
    const int count = 1000;
    const double outlierShare = 0.4, noisePx = 0.5;
    cv::RNG rng(20240611);
    const Scene scene = makeScene(count, outlierShare, noisePx, rng);
    std::printf(
        "Synthetic scene: %d correspondences, %.0f %% wrong, %.1f px noise on the right ones\n",
        count, 100.0 * outlierShare, noisePx);
    std::printf("True pose: rvec = [%.6f %.6f %.6f], tvec = [%.6f %.6f %.6f]\n\n", scene.rvec[0],
                scene.rvec[1], scene.rvec[2], scene.tvec[0], scene.tvec[1], scene.tvec[2]);

    // ---- cv::resection::solvePnPRansac with a report ---------------------------------------------
    cv::resection::RansacParams params;  // MSAC, local optimisation, refinement, fourth-point check
    params.threshold = 2.0;
    params.confidence = 0.999;
    params.maxIterations = 10000;
    params.seed = 1;
    cv::resection::RansacReport report;
    cv::Mat rvec, tvec;
    std::vector<int> inliers;
    cv::TickMeter tm;
    tm.start();
    const bool ok =
        cv::resection::solvePnPRansac(scene.objectPoints, scene.imagePoints, scene.K, cv::noArray(),
                                      rvec, tvec, inliers, params, report);
    tm.stop();
    std::printf(
        "cv::resection::solvePnPRansac (threshold %.1f px, confidence %.3f, seed %lld): %s in "
        "%.2f ms\n",
        params.threshold, params.confidence, static_cast<long long>(params.seed),
        ok ? "pose found" : "NO POSE", tm.getTimeMilli());
    std::printf("  report.success             %s\n", report.success ? "true" : "false");
    std::printf("  report.iterations          %d samples drawn (cap %d)\n", report.iterations,
                params.maxIterations);
    std::printf("  report.degenerateSamples   %d rejected before solving\n",
                report.degenerateSamples);
    std::printf(
        "  report.modelsScored        %d models scored on all points (the fourth-point check "
        "rejected the rest)\n",
        report.modelsScored);
    std::printf("  report.localOptimizations  %d\n", report.localOptimizations);
    std::printf("  report.inlierCount         %d\n", report.inlierCount);
    std::printf("  report.rmsError            %.4f px (RMS reprojection error of the inliers)\n",
                report.rmsError);
    PoseError ours{0, 0, 0};
    if (ok)
    {
        std::printf("  rvec = [%.6f %.6f %.6f], tvec = [%.6f %.6f %.6f]\n", rvec.at<double>(0),
                    rvec.at<double>(1), rvec.at<double>(2), tvec.at<double>(0), tvec.at<double>(1),
                    tvec.at<double>(2));
        printInlierQuality(scene, inliers);
        ours = poseError(scene, rvec, tvec);
        printPoseError(ours);
    }

    // ---- cv::solvePnPRansac(SOLVEPNP_P3P), the same settings -------------------------------------
    cv::Mat rvecCv, tvecCv;
    std::vector<int> inliersCv;
    tm.reset();
    tm.start();
    const bool okCv = cv::solvePnPRansac(scene.objectPoints, scene.imagePoints, scene.K,
                                         cv::noArray(), rvecCv, tvecCv, false, params.maxIterations,
                                         static_cast<float>(params.threshold), params.confidence,
                                         inliersCv, cv::SOLVEPNP_P3P);
    tm.stop();
    std::printf("\ncv::solvePnPRansac(SOLVEPNP_P3P), the same settings: %s in %.2f ms\n",
                okCv ? "pose found" : "NO POSE", tm.getTimeMilli());
    if (okCv)
    {
        printInlierQuality(scene, inliersCv);
        printPoseError(poseError(scene, rvecCv, tvecCv));
    }

    const bool good = ok && report.success && ours.rotationRad < 1e-3 &&
                      report.inlierCount == static_cast<int>(inliers.size());
    std::printf("\n%s\n", good ? "OK" : "FAILED: no pose within 1e-3 rad of the truth");
    return good ? 0 : 1;
}
