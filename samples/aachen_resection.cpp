// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The RWTH Aachen example of Zeng & Wang (1992), as the paper tells it: the quartic in n = R3/R1,
// both solutions of points 1-3, the fourth-point check, and the critical curve of eq. 66.
//
// Usage: aachen_resection [path/to/zeng_wang_1992_examples.json]
#include <opencv2/core.hpp>
#include <opencv2/resection.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace {

std::vector<double> numbers(const cv::FileNode& node)
{
    std::vector<double> out;
    for (const cv::FileNode& item : node)
        out.push_back(static_cast<double>(item));
    return out;
}

void printSolution(int index, const cv::resection::ExteriorOrientation& eo)
{
    std::printf("Solution %d  (n = R3/R1 = %.6f)\n", index, eo.n);
    std::printf("  exposure station  Xs = %10.4f m  Ys = %10.4f m  Zs = %8.4f m\n", eo.station[0],
                eo.station[1], eo.station[2]);
    std::printf("  Pope parameters   d = %9.6f  a = %9.6f  b = %9.6f  c = %9.6f\n", eo.pope[0],
                eo.pope[1], eo.pope[2], eo.pope[3]);
    std::printf("  fourth point      image error %.4f mm\n", eo.fourthPointError);
}

}  // namespace

int main(int argc, char** argv)
{
    const std::string path = argc > 1 ? argv[1] : "test/data/zeng_wang_1992_examples.json";
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened())
    {
        std::fprintf(stderr, "cannot open %s\n", path.c_str());
        return 1;
    }
    const cv::FileNode aachen = fs["aachen"];
    std::vector<cv::Point3d> X;
    for (const cv::FileNode& p : aachen["object_points_m"])
    {
        const std::vector<double> v = numbers(p);
        X.emplace_back(v[0], v[1], v[2]);
    }
    std::vector<cv::Point2d> x;
    for (const cv::FileNode& p : aachen["image_points_mm"])
    {
        const std::vector<double> v = numbers(p);
        x.emplace_back(v[0], v[1]);
    }
    const double f = aachen["principal_distance_mm"];

    std::printf("Zeng & Wang (1992), RWTH Aachen test field: principal distance f = %.3f mm\n\n",
                f);
    std::printf("  point        X (m)       Y (m)      Z (m)      x (mm)    y (mm)\n");
    for (size_t i = 0; i < X.size(); ++i)
        std::printf("  %5zu  %10.4f  %10.4f  %9.4f   %8.3f  %8.3f\n", i + 1, X[i].x, X[i].y, X[i].z,
                    x[i].x, x[i].y);
    std::printf(
        "  (point 3: X and Z reconstructed from the damaged Table 1, see the data notes)\n\n");

    // Points 1-3 give the solutions; point 4 ranks them (the paper's fourth-point check).
    std::vector<cv::resection::ExteriorOrientation> solutions;
    const int count = cv::resection::spaceResection(X, x, f, solutions);
    std::printf("Quartic (eq. 21) in n = R3/R1 from points 1-3: %d real positive solution(s)\n",
                count);
    std::printf("  paper: n3 = 1.458805, n4 = 0.860057, n1 and n2 complex\n\n");
    for (int i = 0; i < count; ++i)
        printSolution(i + 1, solutions[i]);
    if (count == 0)
        return 1;

    std::printf(
        "\nPublished: solution 1  Xs = 95.568, Ys = 117.448, Zs = 9.632 m;"
        "  d, a, b, c = 0.385300, 0.376255, -0.589595, -0.601958\n");
    std::printf("           solution 2  Xs = 110.512, Ys = 108.764, Zs = -4.362 m\n");
    std::printf(
        "\nFourth-point check: solution 1 reproduces point 4 to %.4f mm, the other to "
        "%.4f mm: solution 1 is the answer.\n",
        solutions[0].fourthPointError, count > 1 ? solutions[1].fourthPointError : -1.0);

    // OpenCV's view of the selected solution: camera looking along +z, image v axis down.
    cv::Mat rvec, tvec;
    cv::resection::exteriorOrientationToRvecTvec(solutions[0], rvec, tvec);
    std::printf("\nAs an OpenCV pose (K = diag(f, f, 1), u = x, v = -y):\n");
    std::printf("  rvec = [%.6f, %.6f, %.6f]  tvec = [%.4f, %.4f, %.4f]\n", rvec.at<double>(0),
                rvec.at<double>(1), rvec.at<double>(2), tvec.at<double>(0), tvec.at<double>(1),
                tvec.at<double>(2));

    if (count < 2)
        return 0;
    // Eq. 66 is printed in centimetres, normalised to a unit x^2 coefficient.
    const double fcm = 0.1 * f;
    const cv::Matx33d C = cv::resection::criticalConic(solutions[0], solutions[1], fcm);
    const double s = C(0, 0);
    std::printf("\nCritical curve of solutions 1 and 2 (eq. 62, image coordinates in cm):\n");
    std::printf("  x^2 %+.6f y^2 %+.4f xy %+.5f x %+.5f y %+.4f = 0\n", C(1, 1) / s,
                2 * C(0, 1) / s, 2 * C(0, 2) / s, 2 * C(1, 2) / s, C(2, 2) / s);
    std::printf(
        "  paper (eq. 66): x^2 + 6.246411 y^2 + 158.4873 xy - 67.03379 x - 7.57918 y + "
        "302.4823 = 0\n");
    std::printf("  a %s (the paper: a hyperbola, Fig. 9)\n",
                C(0, 0) * C(1, 1) - C(0, 1) * C(0, 1) < 0 ? "hyperbola" : "ellipse or parabola");
    for (size_t i = 0; i < x.size(); ++i)
        std::printf("  point %zu: its ray is %.3e rad from the critical cone%s\n", i + 1,
                    cv::resection::criticalCurveAngle(solutions[0], solutions[1], x[i], f),
                    i < 3 ? " (a control point: on the curve by construction)"
                          : " (off the curve: the fourth point decides)");
    return 0;
}
