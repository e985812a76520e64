// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
#include "fuzz_scene.hpp"

#include <opencv2/calib3d.hpp>

#include <cmath>
#include <string>

namespace rfuzz {

namespace {

const double kPi = 3.14159265358979323846;

//! Camera looking from C at target, rolled about its axis (OpenCV frame, z towards the target).
Pose lookAt(const cv::Vec3d& C, const cv::Vec3d& target, double roll)
{
    const cv::Vec3d z = cv::normalize(target - C);
    cv::Vec3d up(0, 0, 1);
    if (std::abs(z.dot(up)) > 0.95)
        up = cv::Vec3d(0, 1, 0);
    const cv::Vec3d x0 = cv::normalize(z.cross(up)), y0 = z.cross(x0);
    const cv::Vec3d x = std::cos(roll) * x0 + std::sin(roll) * y0, y = z.cross(x);
    Pose p;
    p.R = cv::Matx33d(x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2]);
    p.t = -(p.R * C);
    return p;
}

cv::Vec3d randomUnit(Rng& rng)
{
    for (;;)
    {
        const cv::Vec3d v(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        const double n = cv::norm(v);
        if (n > 0.1 && n <= 1.0)
            return v / n;
    }
}

//! Gaussian-like noise (sum of four uniforms, unit variance).
double noise(Rng& rng)
{
    double s = 0;
    for (int i = 0; i < 4; ++i)
        s += rng.unit();
    return (s - 2.0) * std::sqrt(3.0);
}

//! Object points of a shape, unscaled (box [-4, 4]^3 around the origin).
void shapePoints(Scene& s, Rng& rng, int n)
{
    s.X.resize(n);
    const int shape = s.shape;
    if (shape == S_COLLINEAR || shape == S_NEAR_COLLINEAR)
    {
        // P + s_i D with small integers P, D and dyadic s_i: exactly representable (double, float).
        cv::Vec3d P(rng.below(5) - 2, rng.below(5) - 2, rng.below(5) - 2);
        cv::Vec3d D(rng.below(5) - 2, rng.below(5) - 2, rng.below(3) - 1);
        if (D == cv::Vec3d(0, 0, 0))
            D = cv::Vec3d(1, 0, 0);
        for (int i = 0; i < n; ++i)
            s.X[i] = P + std::ldexp(i - n / 2, -7) * D;
        if (shape == S_NEAR_COLLINEAR)
            for (int i = 0; i < n; ++i)
                s.X[i][2] += 1e-12 * noise(rng);
        s.exactCollinear = shape == S_COLLINEAR;
        return;
    }
    for (int i = 0; i < n; ++i)
    {
        s.X[i] = cv::Vec3d(rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4, 4));
        if (shape == S_COPLANAR)
            s.X[i][2] = 0.0;
        else if (shape == S_COPLANAR_TILTED)
            s.X[i][2] = 0.3 * s.X[i][0] - 0.2 * s.X[i][1];
        else if (shape == S_TINY)
            s.X[i] *= 1e-9;
    }
    s.exactCoplanar = shape == S_COPLANAR;
    if (shape == S_DUP_ALL)
        for (int i = 1; i < n; ++i)
            s.X[i] = s.X[0];
    if (shape == S_DUP_SOME && n >= 2)
    {
        s.X[1] = s.X[0];
        for (int i = 2; i < n; ++i)
            if (rng.below(4) == 0)
                s.X[i] = s.X[rng.below(i)];
    }
    s.coincident = n >= 2 && (shape == S_DUP_ALL || shape == S_DUP_SOME);
    s.identical = n >= 2 && shape == S_DUP_ALL;
}

//! Poses of the views: looking at the origin from 18-30 units; the second displaced by 3-8.
void placeViews(Scene& s, Rng& rng, int views)
{
    cv::Vec3d dir = randomUnit(rng);
    dir[2] = std::abs(dir[2]) + 0.3;
    const cv::Vec3d C1 = cv::normalize(dir) * rng.uniform(18, 30);
    const cv::Vec3d target1(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    s.view[0].pose = lookAt(C1, target1, rng.uniform(-kPi, kPi));
    if (views < 2)
        return;
    const cv::Vec3d C2 = s.shape == S_PURE_ROTATION ? C1 : C1 + randomUnit(rng) * rng.uniform(3, 8);
    const cv::Vec3d target2(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    s.view[1].pose = lookAt(C2, target2, rng.uniform(-kPi, kPi));
}

}  // namespace

cv::Matx33d rotationOf(const cv::Vec3d& r)
{
    const double theta = cv::norm(r);
    if (theta < 1e-300)
        return cv::Matx33d::eye();
    const cv::Vec3d k = r / theta;
    const cv::Matx33d Kx(0, -k[2], k[1], k[2], 0, -k[0], -k[1], k[0], 0);
    return cv::Matx33d::eye() + std::sin(theta) * Kx + (1 - std::cos(theta)) * (Kx * Kx);
}

cv::Vec3d rotationVectorOf(const cv::Matx33d& R)
{
    cv::Vec3d r;
    cv::Rodrigues(R, r);
    return r;
}

cv::Vec3d randomRotationVector(Rng& rng, double maxAngle)
{
    return randomUnit(rng) * rng.uniform(0, maxAngle);
}

bool projectPixel(const View& view, const cv::Vec3d& X, cv::Point2d& pixel)
{
    const cv::Vec3d Xc = view.pose.R * X + view.pose.t;
    double x = Xc[0] / Xc[2], y = Xc[1] / Xc[2];
    const std::vector<double>& d = view.dist;
    if (d.size() >= 4)
    {
        auto k = [&](size_t i) { return i < d.size() ? d[i] : 0.0; };
        const double r2 = x * x + y * y;
        const double radial = (1 + k(0) * r2 + k(1) * r2 * r2 + k(4) * r2 * r2 * r2) /
                              (1 + k(5) * r2 + k(6) * r2 * r2 + k(7) * r2 * r2 * r2);
        const double xd = x * radial + 2 * k(2) * x * y + k(3) * (r2 + 2 * x * x);
        const double yd = y * radial + k(2) * (r2 + 2 * y * y) + 2 * k(3) * x * y;
        x = xd;
        y = yd;
    }
    const cv::Matx33d& K = view.K;
    pixel = cv::Point2d(K(0, 0) * x + K(0, 1) * y + K(0, 2), K(1, 1) * y + K(1, 2));
    return Xc[2] > 0;
}

std::vector<double> Scene::objectCoords() const
{
    std::vector<double> out;
    for (const cv::Vec3d& p : X)
        out.insert(out.end(), p.val, p.val + 3);
    return out;
}

std::vector<double> Scene::pixelCoords(int v) const
{
    std::vector<double> out;
    for (const cv::Point2d& p : px[v])
    {
        out.push_back(p.x);
        out.push_back(p.y);
    }
    return out;
}

cv::Vec3d Scene::cameraPoint(int v, int i) const { return view[v].pose.R * X[i] + view[v].pose.t; }

Scene makeScene(Tape& t, Call& c, int n, int views, const cv::Matx33d* K,
                const std::vector<double>* dist, int fixedPoints)
{
    static const double scales[6] = {1e140, 1e-140, 1e150, 1e-150, 1e300, 1e-300};
    static const double outlierShare[8] = {0, 0, 0, 0, 0, 0.1, 0.5, 1.0};
    static const double sigma[8] = {0, 0, 0, 0, 0, 0.3, 2.0, 1e-6};
    Scene s;
    const uint32_t seed = t.u32();
    s.shape = t.choose(16, 8);
    if (s.shape < 8)
        s.shape = S_GENERAL;
    const int scaleChoice = t.choose(16, 10);
    s.scale = scaleChoice >= 10 ? scales[scaleChoice - 10] : 1.0;
    const int outliers = t.pick(8), noiseChoice = t.pick(8);
    c.note("scene{seed=" + std::to_string(seed) + " shape=" + std::to_string(s.shape) +
           " scale=" + num(s.scale) + " outliers=" + num(outlierShare[outliers]) +
           " noise=" + num(sigma[noiseChoice]) + "}");
    Rng rng(seed);
    shapePoints(s, rng, n);
    placeViews(s, rng, views);
    s.outlier.assign(n, false);
    for (int v = 0; v < views; ++v)
    {
        s.view[v].K = K[v];
        s.view[v].dist = dist[v];
        s.px[v].resize(n);
        for (int i = 0; i < n; ++i)
            projectPixel(s.view[v], s.X[i], s.px[v][i]);
    }
    for (int i = fixedPoints; i < n; ++i)
    {
        s.outlier[i] = rng.unit() < outlierShare[outliers];
        for (int v = 0; v < views; ++v)
        {
            cv::Point2d& p = s.px[v][i];
            if (s.outlier[i])
                p = cv::Point2d(rng.uniform(-200, 1200), rng.uniform(-200, 1000));
            p += cv::Point2d(noise(rng), noise(rng)) * sigma[noiseChoice];
        }
    }
    for (cv::Vec3d& p : s.X)
        p *= s.scale;
    for (int v = 0; v < views; ++v)
        s.view[v].pose.t *= s.scale;
    if (s.scale != 1.0)
        s.exactCollinear = false;
    return s;
}

}  // namespace rfuzz
