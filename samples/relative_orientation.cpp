// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Hattori & Seki's relative orientation in the setting of their section 5.(1) and Table 1, on a
// synthetic pair you can regenerate: a 45 mm camera (56 x 42 mm format, 10 um pixels), 1.5 m base,
// near-vertical photography (angles within +-2 degrees) of a 5 m x 5 m x 0.5 m target field about
// 2.5 m away, 50 % overlap, 12 common points, 5 um of measuring noise per coordinate.
// Prints the eigenvalues of X^T X (eq. 9, mm^4, as the paper's 0.0598, 0.146, 1.02, 1e5-1e8), the
// threshold of eq. 12 for Th_Dy = 2 mm, every candidate approximation (eqs. 15-23) and what it
// converged to, the angles before and after refinement beside the truth, and the y-parallax.
//
// Usage: relative_orientation [seed]   (default 19930622)
#include <opencv2/core.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "opencv2/resection/relative_orientation.hpp"

namespace rs = cv::resection;

namespace {

constexpr double kC = 45.0;      // principal distance, mm
constexpr double kHalfW = 28.0;  // half format, mm
constexpr double kHalfH = 21.0;
constexpr double kBase = 1.5;  // m
constexpr double kDeg = M_PI / 180.0;

double deg(double rad) { return rad / kDeg; }

// The image coordinates (mm, y up) of camera ray r = (X, Y, Z) with Z < 0; false when outside.
bool project(const cv::Vec3d& r, cv::Point2d& p)
{
    if (!(r[2] < 0.0))
        return false;
    p = cv::Point2d(-kC * r[0] / r[2], -kC * r[1] / r[2]);
    return std::abs(p.x) <= kHalfW && std::abs(p.y) <= kHalfH;
}

void printAngles(const char* label, const double* a)
{
    std::printf("  %-26s phi1 %9.4f  kappa1 %9.4f  omega2 %9.4f  phi2 %9.4f  kappa2 %9.4f\n", label,
                deg(a[0]), deg(a[1]), deg(a[2]), deg(a[3]), deg(a[4]));
}

}  // namespace

int main(int argc, char** argv)
{
    const std::uint64_t seed = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 19930622ull;
    cv::RNG rng(seed);

    // The true orientation (eq. 13): small angles, B = 1.5 m along the model X axis.
    double truth[5];
    for (double& a : truth)
        a = rng.uniform(-2.0, 2.0) * kDeg;
    const rs::RelativeOrientation t =
        rs::relativeOrientationFromAngles(truth[0], truth[1], truth[2], truth[3], truth[4]);

    // 12 target points of the field Z = -2.5 +- 0.25 m seen in both images, with 5 um noise.
    std::vector<cv::Point2d> x1, x2;
    const double sigma = 0.005;  // mm
    while (x1.size() < 12)
    {
        const cv::Vec3d P(rng.uniform(-1.0, 2.5), rng.uniform(-1.2, 1.2),
                          -2.5 + rng.uniform(-0.25, 0.25));
        cv::Point2d p1, p2;
        if (!project(t.m.t() * P, p1) || !project(t.n.t() * (P - cv::Vec3d(kBase, 0, 0)), p2))
            continue;
        x1.emplace_back(p1.x + rng.gaussian(sigma), p1.y + rng.gaussian(sigma));
        x2.emplace_back(p2.x + rng.gaussian(sigma), p2.y + rng.gaussian(sigma));
    }

    rs::RelativeOrientationParams params;
    params.yParallaxThreshold = 2.0;  // mm: the paper's Th_Dy
    std::vector<rs::RelativeOrientation> solutions;
    rs::RelativeOrientationReport report;
    rs::relativeOrientationPhotogrammetric(x1, x2, kC, solutions, params, report);

    std::printf(
        "Hattori-Seki relative orientation, seed %llu: 12 points, c = %.0f mm, base %.1f m\n\n",
        static_cast<unsigned long long>(seed), kC, kBase);
    std::printf("Eigenvalues of X^T X (eq. 9, rays (x, y, -c) in mm, a^T a = 2), ascending:\n ");
    for (double v : report.eigenvalues)
        std::printf(" %.4g", v);
    std::printf("\nThreshold Th = 0.5 Th_Dy^2 n c^2 (eq. 12, Th_Dy = 2 mm): %.4g\n",
                report.threshold);
    std::printf("Candidates (eigenvalues below Th): %d\n\n",
                solutions.empty() ? 0 : solutions[0].candidates);

    std::printf("Closed-form approximations (eqs. 15-23) and what refinement made of them:\n");
    for (size_t k = 0; k < report.approximations.size(); ++k)
    {
        const rs::RelativeOrientation& a = report.approximations[k];
        char label[64];
        if (a.eigenvectorIndex >= 0)
            std::snprintf(label, sizeof label, "eigenvector %d (%.3g):", a.eigenvectorIndex + 1,
                          a.eigenvalue);
        else
            std::snprintf(label, sizeof label, "span of the smallest:");
        const double angles[5] = {a.phi1, a.kappa1, a.omega2, a.phi2, a.kappa2};
        printAngles(label, angles);
        const int s = report.approximationSolution[k];
        if (s >= 0)
            std::printf("  %-26s y-parallax %.1f um -> solution %d\n", "", 1e3 * a.yParallaxRms,
                        s + 1);
        else
            std::printf("  %-26s y-parallax %.1f um -> rejected (most points behind a camera)\n",
                        "", 1e3 * a.yParallaxRms);
    }

    std::printf("\nTable 1 (degrees):\n");
    printAngles("truth:", truth);
    for (size_t s = 0; s < solutions.size(); ++s)
    {
        const rs::RelativeOrientation& o = solutions[s];
        const double approx[5] = {o.approximation[0], o.approximation[1], o.approximation[2],
                                  o.approximation[3], o.approximation[4]};
        const double mpv[5] = {o.phi1, o.kappa1, o.omega2, o.phi2, o.kappa2};
        std::printf(" solution %zu%s:\n", s + 1, s == 0 ? " (best)" : "");
        printAngles("approximation:", approx);
        printAngles("most probable value:", mpv);
        std::printf(
            "  RMS y-parallax %.1f um, RMS Sampson %.1f um, %d of 12 points in front, rank "
            "deficiency %d\n",
            1e3 * o.yParallaxRms, 1e3 * o.rmsError, o.pointsInFront, o.rankDeficiency);
    }
    if (solutions.empty())
    {
        std::printf("no solution\n");
        return 1;
    }
    cv::Mat R, tv;
    rs::relativeOrientationToRt(solutions[0], R, tv);
    cv::Mat Rt, tt;
    rs::relativeOrientationToRt(t, Rt, tt);
    std::printf(
        "\nOpenCV form (x2 = R x1 + t): rotation error %.4f deg, base direction error %.4f deg\n",
        deg(std::acos(std::min(1.0, 0.5 * (cv::trace(R.t() * Rt)[0] - 1.0)))),
        deg(std::acos(std::min(1.0, tv.dot(tt)))));
    return 0;
}
