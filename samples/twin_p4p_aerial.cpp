// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Twin P4P (Grafarend & Shan 1997) on a synthetic aerial stereo pair in the spirit of the paper's
// example: vertical photography with 60 % forward overlap, a 152 mm camera on a 230 mm format
// (scanned at 15.3 um: f = 10000 px), photo scale about 1:30 000, four known points near the
// corners of the model and a few hundred unknown points on hilly terrain, image noise of 0.5 px.
// Prints the residuals in the form of the paper's Table 2: the barycentric algorithm (this module,
// without any orientation parameter) against the collinear algorithm (each photograph resected
// from the four known points, refined by least squares on the collinearity equations, then forward
// intersection with cv::triangulatePoints). The paper's own two-equation form is shown as well.
//
// Usage: twin_p4p_aerial [noise_px = 0.5] [seed = 1997] [points = 300]
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/resection.hpp>
#include <opencv2/resection/twin_p4p.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace {

struct Camera
{
    cv::Matx33d K, R;  // R: object -> OpenCV camera frame
    cv::Vec3d C;       // perspective centre
};

cv::Matx33d rotationAbout(const cv::Vec3d& axis, double angle)
{
    cv::Matx33d R;
    cv::Rodrigues(axis * angle, R);
    return R;
}

cv::Point2d project(const Camera& cam, const cv::Point3d& X)
{
    const cv::Vec3d x = cam.R * (cv::Vec3d(X.x, X.y, X.z) - cam.C);
    const cv::Vec3d p = cam.K * (x / x[2]);
    return {p[0], p[1]};
}

struct Residuals
{
    std::vector<cv::Point3d> d;  // estimate - truth
    cv::Point3d rms() const
    {
        cv::Point3d s(0, 0, 0);
        for (const cv::Point3d& v : d)
            s += cv::Point3d(v.x * v.x, v.y * v.y, v.z * v.z);
        const double n = static_cast<double>(d.size());
        return {std::sqrt(s.x / n), std::sqrt(s.y / n), std::sqrt(s.z / n)};
    }
};

Residuals residuals(const cv::Mat& points, const std::vector<cv::Point3d>& truth)
{
    Residuals r;
    for (int i = 0; i < points.rows; ++i)
        r.d.emplace_back(points.at<double>(i, 0) - truth[i].x, points.at<double>(i, 1) - truth[i].y,
                         points.at<double>(i, 2) - truth[i].z);
    return r;
}

void printTable(const char* title, const Residuals& a, const char* nameA, const Residuals& b,
                const char* nameB)
{
    std::printf("\n%s\n", title);
    std::printf("Point | %-30s | %-30s\n", nameA, nameB);
    std::printf("No.   |     dX        dY        dZ     |     dX        dY        dZ\n");
    for (int i = 0; i < 5 && i < static_cast<int>(a.d.size()); ++i)
        std::printf("%-5d | %8.2f  %8.2f  %8.2f     | %8.2f  %8.2f  %8.2f\n", i + 1, a.d[i].x,
                    a.d[i].y, a.d[i].z, b.d[i].x, b.d[i].y, b.d[i].z);
    const cv::Point3d ra = a.rms(), rb = b.rms();
    std::printf("RMS   | %8.2f  %8.2f  %8.2f     | %8.2f  %8.2f  %8.2f   (all %zu points)\n", ra.x,
                ra.y, ra.z, rb.x, rb.y, rb.z, a.d.size());
}

}  // namespace

int main(int argc, char** argv)
{
    const double noise = argc > 1 ? std::atof(argv[1]) : 0.5;
    const unsigned long seed = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 1997ul;
    const int count = argc > 3 ? std::atoi(argv[3]) : 300;
    if (!(noise >= 0.0) || count < 1)
    {
        std::fprintf(stderr, "usage: %s [noise_px >= 0] [seed] [points >= 1]\n", argv[0]);
        return 2;
    }
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    std::normal_distribution<double> gauss(0.0, 1.0);

    // The pair: f = 10000 px, 15000 px format, flying height 4500 m, base 40 % of the coverage.
    const double f = 10000.0, format = 15000.0, H = 4500.0;
    const double G = H * format / f, B = 0.4 * G;
    const cv::Matx33d nadir(1, 0, 0, 0, -1, 0, 0, 0, -1);  // camera z down, image v axis south
    Camera cam[2];
    for (int c = 0; c < 2; ++c)
    {
        cam[c].K = cv::Matx33d(f, 0, 0.5 * format, 0, f, 0.5 * format, 0, 0, 1);
        const cv::Vec3d axis = cv::normalize(cv::Vec3d(uni(rng), uni(rng), uni(rng)));
        cam[c].R = nadir * rotationAbout(axis, 2.0 * M_PI / 180.0 * uni(rng)).t();
        cam[c].C = cv::Vec3d((c == 0 ? -0.5 : 0.5) * B + 10.0 * uni(rng), 20.0 * uni(rng),
                             H + 20.0 * uni(rng));
    }
    // Hilly terrain, relief about 250 m.
    auto terrain = [&](double x, double y) {
        return 120.0 + 80.0 * std::sin(x / 900.0) * std::cos(y / 1300.0) +
               50.0 * std::sin((x + y) / 500.0);
    };
    const double ox = 0.5 * G - 0.5 * B - 0.05 * G, oy = 0.45 * G;  // the overlap, less a margin
    // Known points near the corners of the model, labelled so that P3 P4 is a diagonal (the paper's
    // form is singular for every point when P3 P4 runs along the base).
    const double cx[4] = {-1, 1, 1, -1}, cy[4] = {-1, 1, -1, 1};
    std::vector<cv::Point3d> known, unknown;
    for (int k = 0; k < 4; ++k)
    {
        const double x = cx[k] * ox * (0.85 + 0.1 * uni(rng)),
                     y = cy[k] * oy * (0.85 + 0.1 * uni(rng));
        known.emplace_back(x, y, terrain(x, y) + 20.0 * uni(rng));
    }
    for (int i = 0; i < count; ++i)
    {
        const double x = ox * uni(rng), y = oy * uni(rng);
        unknown.emplace_back(x, y, terrain(x, y) + 10.0 * uni(rng));
    }
    std::vector<cv::Point2d> knownPx[2], unknownPx[2];
    for (int c = 0; c < 2; ++c)
    {
        for (const cv::Point3d& X : known)
            knownPx[c].push_back(project(cam[c], X) + noise * cv::Point2d(gauss(rng), gauss(rng)));
        for (const cv::Point3d& X : unknown)
            unknownPx[c].push_back(project(cam[c], X) +
                                   noise * cv::Point2d(gauss(rng), gauss(rng)));
    }
    std::printf(
        "Synthetic aerial pair: f = %.0f px, format %.0f px, flying height %.0f m (scale 1:%.0f), "
        "base %.0f m (60 %% overlap), %d unknown points, noise %.2f px\n",
        f, format, H, H / 0.152, B, count, noise);
    std::printf("Known points (m):\n");
    for (int k = 0; k < 4; ++k)
        std::printf("  P%d  %10.2f %10.2f %8.2f\n", k + 1, known[k].x, known[k].y, known[k].z);

    // Barycentric algorithm (default: virtual basis) and the paper's two-equation form with the
    // paper's own step one (resected centres, eq. 2.8): no orientation parameters anywhere.
    cv::Mat bary, quality, paper, paperQuality;
    cv::resection::intersectTwinP4P(known, knownPx[0], knownPx[1], unknownPx[0], unknownPx[1],
                                    cam[0].K, cv::noArray(), cam[1].K, cv::noArray(), bary,
                                    cv::resection::TWIN_P4P_VIRTUAL_BASIS, quality);
    cv::resection::intersectTwinP4P(known, knownPx[0], knownPx[1], unknownPx[0], unknownPx[1],
                                    cam[0].K, cv::noArray(), cam[1].K, cv::noArray(), paper,
                                    cv::resection::TWIN_P4P_PAPER, paperQuality, cv::noArray(),
                                    false);

    // Collinear algorithm: resection of each photograph from the four known points (this module's
    // P3P, the fourth point ranking the solutions), refined on the collinearity equations
    // (cv::solvePnP, Levenberg-Marquardt), then forward intersection.
    cv::Matx34d P[2];
    for (int c = 0; c < 2; ++c)
    {
        std::vector<cv::Mat> rvecs, tvecs;
        if (cv::resection::solveP3P(known, knownPx[c], cam[c].K, cv::noArray(), rvecs, tvecs) == 0)
        {
            std::fprintf(stderr, "resection of photograph %d failed\n", c + 1);
            return 1;
        }
        cv::Mat rvec = rvecs[0], tvec = tvecs[0];
        cv::solvePnP(known, knownPx[c], cam[c].K, cv::noArray(), rvec, tvec, true,
                     cv::SOLVEPNP_ITERATIVE);
        cv::Matx33d R;
        cv::Rodrigues(rvec, R);
        cv::Matx34d Rt;
        for (int r = 0; r < 3; ++r)
        {
            for (int q = 0; q < 3; ++q)
                Rt(r, q) = R(r, q);
            Rt(r, 3) = tvec.at<double>(r);
        }
        P[c] = cam[c].K * Rt;
    }
    cv::Mat X4, collinear;
    cv::triangulatePoints(P[0], P[1], unknownPx[0], unknownPx[1], X4);
    cv::convertPointsFromHomogeneous(X4.t(), collinear);
    collinear = collinear.reshape(1, count);
    collinear.convertTo(collinear, CV_64F);

    const Residuals rb = residuals(bary, unknown), rp = residuals(paper, unknown),
                    rc = residuals(collinear, unknown);
    std::printf(
        "\nThe paper's Table 2 (real pair, best values from an analytical plotter), RMS (m):\n"
        "  barycentric 1.85 / 1.27 / 1.72, collinear 2.19 / 1.33 / 1.61\n");
    printTable("Table 2 (synthetic): residuals to the truth (m), default barycentric method", rb,
               "Barycentric (virtual basis)", rc, "Collinear (resection+intersection)");
    printTable("The paper's two-equation form (Box 2.4, Lambda from the left image)", rp,
               "Barycentric (paper's form)", rc, "Collinear (resection+intersection)");
    int weak = 0;
    for (int i = 0; i < count; ++i)
        weak += paperQuality.at<double>(i) < 1e-3;
    double minQ = 1.0;
    for (int i = 0; i < count; ++i)
        minQ = std::min(minQ, quality.at<double>(i));
    std::printf(
        "\nPer-point quality: default method min %.3g; paper's form below 1e-3 for %d of %d "
        "points (a flat known tetrahedron: relief / model size ~ %.2f)\n",
        minQ, weak, count, 250.0 / (2.0 * ox));
    return 0;
}
