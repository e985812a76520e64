// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Rotation angles with the adaptive order of Hattori & Seki 4.(3) (opencv2/resection/angles.hpp,
// doc/angles.md): the three orders against matrices built independently (cv::Rodrigues, the
// formulas of the header), round trips of 10^6 uniform rotations, the 0.8 switch points, the 24
// axis-aligned rotations, the gimbal lock of each fixed order, the relation to OpenCV poses
// (cv::projectPoints, relativeOrientationToRt, ExteriorOrientation) and the bad-input messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Core>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/resection.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>

#include "angles_core.hpp"
#include "p3p_instances.hpp"
#include "pope.hpp"

namespace {

namespace rs = cv::resection;
namespace core = cv::resection::core;
using resection_test::Rng;

const int kOrders[3] = {rs::ANGLE_ORDER_OMEGA_PHI_KAPPA, rs::ANGLE_ORDER_KAPPA_PHI_OMEGA,
                        rs::ANGLE_ORDER_KAPPA_OMEGA_PHI};
const cv::Matx33d kF(1, 0, 0, 0, -1, 0, 0, 0, -1);
// Bound on |M' - M|_F of a round trip: each of the 9 entries of M' carries a few rounding errors
// of the products and sums of the elementary matrices (half an ulp of 1 is 1.1e-16), plus the
// non-orthogonality of M itself (Eigen's quaternion matrix, ~1e-16).
constexpr double kRoundTripBound = 4e-15;

cv::Matx33d rodrigues(const cv::Vec3d& r)
{
    cv::Matx33d R;
    cv::Rodrigues(r, R);
    return R;
}

// [omega] = Rx(-omega), [phi] = Ry(-phi), [kappa] = Rz(-kappa), built by OpenCV (active rotations
// about the axes by the negated angles), independently of the module.
cv::Matx33d omegaCv(double w) { return rodrigues(cv::Vec3d(-w, 0, 0)); }
cv::Matx33d phiCv(double p) { return rodrigues(cv::Vec3d(0, -p, 0)); }
cv::Matx33d kappaCv(double k) { return rodrigues(cv::Vec3d(0, 0, -k)); }

// The same from their explicit entries (exact 0 and 1 where the matrix has them; equal to the above,
// ElementaryMatricesArePassiveRotationsOfEq13).
cv::Matx33d omegaExact(double w)
{
    const double c = std::cos(w), s = std::sin(w);
    return cv::Matx33d(1, 0, 0, 0, c, s, 0, -s, c);
}
cv::Matx33d phiExact(double p)
{
    const double c = std::cos(p), s = std::sin(p);
    return cv::Matx33d(c, 0, -s, 0, 1, 0, s, 0, c);
}
cv::Matx33d kappaExact(double k)
{
    const double c = std::cos(k), s = std::sin(k);
    return cv::Matx33d(c, s, 0, -s, c, 0, 0, 0, 1);
}

cv::Matx33d productCv(const cv::Vec3d& a, int order)
{
    if (order == rs::ANGLE_ORDER_OMEGA_PHI_KAPPA)
        return omegaCv(a[0]) * phiCv(a[1]) * kappaCv(a[2]);
    if (order == rs::ANGLE_ORDER_KAPPA_PHI_OMEGA)
        return kappaCv(a[2]) * phiCv(a[1]) * omegaCv(a[0]);
    return kappaCv(a[2]) * omegaCv(a[0]) * phiCv(a[1]);
}

cv::Matx33d toMatx(const Eigen::Matrix3d& e)
{
    cv::Matx33d m;
    cv::eigen2cv(e, m);
    return m;
}

// Index of the middle angle in (Omega, Phi, Kappa) for an order.
int middleSlot(int order) { return order == rs::ANGLE_ORDER_KAPPA_OMEGA_PHI ? 0 : 1; }

// Round trip of M through `order`: |anglesToRotation(rotationToAngles(M)) - M|_F.
double roundTrip(const cv::Matx33d& M, int order, int* used = nullptr, cv::Vec3d* out = nullptr)
{
    cv::Vec3d a;
    const int u = rs::rotationToAngles(M, a, order);
    if (used)
        *used = u;
    if (out)
        *out = a;
    return cv::norm(rs::anglesToRotation(a, u) - M);
}

// The angles in their canonical ranges: middle in [-pi/2, pi/2], outer in (-pi, pi].
void expectCanonical(const cv::Vec3d& a, int order)
{
    for (int k = 0; k < 3; ++k)
    {
        if (k == middleSlot(order))
        {
            EXPECT_LE(std::abs(a[k]), M_PI / 2) << a;
        }
        else
        {
            EXPECT_GT(a[k], -M_PI) << a;
            EXPECT_LE(a[k], M_PI) << a;
        }
    }
}

TEST(RotationAngles, ElementaryMatricesArePassiveRotationsOfEq13)
{
    Rng rng(1);
    for (int i = 0; i < 100; ++i)
    {
        const double t = rng.uniform(-M_PI, M_PI);
        EXPECT_LT(cv::norm(omegaCv(t) - omegaExact(t)), 1e-15);
        EXPECT_LT(cv::norm(phiCv(t) - phiExact(t)), 1e-15);
        EXPECT_LT(cv::norm(kappaCv(t) - kappaExact(t)), 1e-15);
        EXPECT_LT(cv::norm(toMatx(core::omegaMatrix(t)) - omegaCv(t)), 1e-15);
        EXPECT_LT(cv::norm(toMatx(core::phiMatrix(t)) - phiCv(t)), 1e-15);
        EXPECT_LT(cv::norm(toMatx(core::kappaMatrix(t)) - kappaCv(t)), 1e-15);
    }
}

TEST(RotationAngles, OrdersAreTheProductsAndTheHeaderFormulasHold)
{
    Rng rng(2);
    for (int i = 0; i < 10000; ++i)
    {
        const cv::Vec3d a(rng.uniform(-M_PI, M_PI), rng.uniform(-M_PI, M_PI),
                          rng.uniform(-M_PI, M_PI));
        const double W = a[0], P = a[1], K = a[2];
        for (int order : kOrders)
        {
            const cv::Matx33d M = rs::anglesToRotation(a, order);
            ASSERT_LT(cv::norm(M - productCv(a, order)), 1e-14) << order << " " << a;
            // The decompositions documented in angles.hpp (1-based M indices).
            if (order == rs::ANGLE_ORDER_OMEGA_PHI_KAPPA)
            {
                EXPECT_NEAR(M(0, 2), -std::sin(P), 1e-15);
                EXPECT_NEAR(M(1, 2), std::sin(W) * std::cos(P), 1e-15);
                EXPECT_NEAR(M(2, 2), std::cos(W) * std::cos(P), 1e-15);
                EXPECT_NEAR(M(0, 1), std::sin(K) * std::cos(P), 1e-15);
                EXPECT_NEAR(M(0, 0), std::cos(K) * std::cos(P), 1e-15);
            }
            else if (order == rs::ANGLE_ORDER_KAPPA_PHI_OMEGA)
            {
                EXPECT_NEAR(M(2, 0), std::sin(P), 1e-15);
                EXPECT_NEAR(M(2, 1), -std::sin(W) * std::cos(P), 1e-15);
                EXPECT_NEAR(M(2, 2), std::cos(W) * std::cos(P), 1e-15);
                EXPECT_NEAR(M(1, 0), -std::sin(K) * std::cos(P), 1e-15);
                EXPECT_NEAR(M(0, 0), std::cos(K) * std::cos(P), 1e-15);
            }
            else
            {
                EXPECT_NEAR(M(2, 1), -std::sin(W), 1e-15);
                EXPECT_NEAR(M(2, 0), std::sin(P) * std::cos(W), 1e-15);
                EXPECT_NEAR(M(2, 2), std::cos(P) * std::cos(W), 1e-15);
                EXPECT_NEAR(M(0, 1), std::sin(K) * std::cos(W), 1e-15);
                EXPECT_NEAR(M(1, 1), std::cos(K) * std::cos(W), 1e-15);
            }
        }
    }
}

TEST(RotationAngles, CanonicalAnglesComeBack)
{
    // Angles in the canonical ranges, |cos middle| >= 0.01: rotationToAngles inverts
    // anglesToRotation (conditioning 1 / cos(middle) for the outer angles).
    Rng rng(3);
    for (int order : kOrders)
    {
        double worst = 0;
        for (int i = 0; i < 100000; ++i)
        {
            cv::Vec3d a(rng.uniform(-M_PI, M_PI), rng.uniform(-M_PI, M_PI),
                        rng.uniform(-M_PI, M_PI));
            a[middleSlot(order)] = rng.uniform(-std::acos(0.01), std::acos(0.01));
            cv::Vec3d b;
            ASSERT_EQ(rs::rotationToAngles(rs::anglesToRotation(a, order), b, order), order);
            expectCanonical(b, order);
            const double c = std::cos(a[middleSlot(order)]);
            worst = std::max(worst, cv::norm(b - a, cv::NORM_INF) * c);
        }
        std::printf("order %d: max |angle error| * cos(middle) = %.3g rad\n", order, worst);
        EXPECT_LT(worst, 2e-15) << order;
    }
}

struct Worst
{
    double adaptive = 0, fixed[3] = {0, 0, 0}, inputOrthogonality = 0;
    int used[3] = {0, 0, 0};
};

TEST(RotationAngles, MillionUniformRotationsRoundTrip)
{
    // The adaptive order through the public API (Matx33d in, InputArray glue and checks included),
    // the three fixed orders through the Eigen kernel it calls (angles_core.hpp).
    Rng rng(20240611);
    Worst w;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    for (int i = 0; i < 1000000; ++i)
    {
        const Eigen::Matrix3d Me = rng.rotation();
        const cv::Matx33d M = toMatx(Me);
        int used = -2;
        cv::Vec3d a;
        w.adaptive = std::max(w.adaptive, roundTrip(M, rs::ANGLE_ORDER_ADAPTIVE, &used, &a));
        // The rule of 4.(3) and its consequence |cos middle| >= 0.6.
        const int expected = std::abs(M(0, 2)) <= 0.8 ? 0 : std::abs(M(2, 0)) <= 0.8 ? 1 : 2;
        ASSERT_EQ(used, expected) << i;
        ASSERT_GE(std::cos(a[middleSlot(used)]), 0.6 - 1e-15) << i;
        ++w.used[used];
        for (int order : kOrders)
        {
            Eigen::Vector3d b;
            ASSERT_EQ(core::rotationToAngles(Me, b, order), order);
            w.fixed[order] =
                std::max(w.fixed[order], (core::anglesToRotation(b, order) - Me).norm());
        }
        w.inputOrthogonality = std::max(w.inputOrthogonality,
                                        (Me * Me.transpose() - Eigen::Matrix3d::Identity()).norm());
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    std::printf(
        "10^6 rotations (adaptive public API + 3 fixed orders kernel): %.2f s wall, "
        "%.2f s CPU\n",
        seconds, cpu);
    std::printf(
        "max |M' - M|_F: adaptive %.3g (orders used %d/%d/%d), fixed %.3g / %.3g / %.3g; "
        "max |M M^T - I|_F of the inputs %.3g\n",
        w.adaptive, w.used[0], w.used[1], w.used[2], w.fixed[0], w.fixed[1], w.fixed[2],
        w.inputOrthogonality);
    RecordProperty("max_error_adaptive", std::to_string(w.adaptive));
    for (int order : kOrders)
        RecordProperty("max_error_order" + std::to_string(order), std::to_string(w.fixed[order]));
    RecordProperty("seconds", std::to_string(seconds));
    EXPECT_LT(w.adaptive, kRoundTripBound);
    for (int order : kOrders)
        EXPECT_LT(w.fixed[order], kRoundTripBound) << order;  // rotations near their lock included
    for (int order : kOrders)
        EXPECT_GT(w.used[order], 0);
}

// A rotation with one elementary factor given by its exact sine s and cosine sqrt(1 - s^2) (so
// that the entry of M carrying s is s itself), the outer factors random.
cv::Matx33d withMiddleSine(int order, double s, Rng& rng)
{
    const double c = std::sqrt(1.0 - s * s);
    const double w = rng.uniform(-M_PI, M_PI), k = rng.uniform(-M_PI, M_PI);
    if (order == rs::ANGLE_ORDER_OMEGA_PHI_KAPPA)  // M13 = -s
        return omegaExact(w) * cv::Matx33d(c, 0, -s, 0, 1, 0, s, 0, c) * kappaExact(k);
    return kappaExact(k) * cv::Matx33d(c, 0, -s, 0, 1, 0, s, 0, c) * omegaExact(w);  // M31 = s
}

TEST(RotationAngles, SwitchPointsOfTheAdaptiveRule)
{
    Rng rng(5);
    for (double sign : {1.0, -1.0})
        for (int i = 0; i < 200; ++i)
        {
            // |M13| = 0.8 exactly and +- 1e-12: order 0 up to and including 0.8.
            for (double d : {0.0, -1e-12, 1e-12})
            {
                const cv::Matx33d M = withMiddleSine(0, sign * (0.8 + d), rng);
                ASSERT_EQ(std::abs(M(0, 2)), 0.8 + d);
                int used;
                EXPECT_LT(roundTrip(M, rs::ANGLE_ORDER_ADAPTIVE, &used), kRoundTripBound);
                if (d <= 0)
                    EXPECT_EQ(used, 0);
                else
                    EXPECT_EQ(used, std::abs(M(2, 0)) <= 0.8 ? 1 : 2);
            }
            // |M31| = 0.8 exactly and +- 1e-12 with |M13| > 0.8: order 1 up to 0.8, else order 2.
            for (double d : {0.0, -1e-12, 1e-12})
            {
                cv::Matx33d M;
                do
                    M = withMiddleSine(1, sign * (0.8 + d), rng);
                while (!(std::abs(M(0, 2)) > 0.8 + 1e-9));
                ASSERT_EQ(std::abs(M(2, 0)), 0.8 + d);
                int used;
                cv::Vec3d a;
                EXPECT_LT(roundTrip(M, rs::ANGLE_ORDER_ADAPTIVE, &used, &a), kRoundTripBound);
                EXPECT_EQ(used, d <= 0 ? 1 : 2);
                // Order 2 is chosen only where |M32| < 0.6, i.e. cos Omega > 0.8.
                EXPECT_GE(std::cos(a[middleSlot(used)]), 0.6 - 1e-15);
            }
        }
}

TEST(RotationAngles, AllAxisAlignedRotations)
{
    int count = 0;
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& p : perms)
        for (int signs = 0; signs < 8; ++signs)
        {
            cv::Matx33d M = cv::Matx33d::zeros();
            for (int r = 0; r < 3; ++r)
                M(r, p[r]) = (signs >> r) & 1 ? -1.0 : 1.0;
            if (cv::determinant(M) < 0)
                continue;
            ++count;
            int used;
            cv::Vec3d a;
            EXPECT_LT(roundTrip(M, rs::ANGLE_ORDER_ADAPTIVE, &used, &a), 1e-15) << M;
            expectCanonical(a, used);
            // Every angle a multiple of 90 degrees; the middle one is 0 (away from the lock).
            for (int k = 0; k < 3; ++k)
                EXPECT_NEAR(std::remainder(a[k], M_PI / 2), 0.0, 1e-15) << a;
            EXPECT_NEAR(std::abs(std::cos(a[middleSlot(used)])), 1.0, 1e-15) << M;
            for (int order : kOrders)  // the fixed orders too, at their locks included
                EXPECT_LT(roundTrip(M, order), 1e-15) << order << M;
        }
    EXPECT_EQ(count, 24);
}

TEST(RotationAngles, GimbalLockOfEachFixedOrder)
{
    Rng rng(6);
    for (int order : kOrders)
    {
        double worst = 0;
        for (double sign : {1.0, -1.0})
            for (double d : {0.0, 1e-9, -1e-9, 1e-14, -1e-14})
                for (int i = 0; i < 1000; ++i)
                {
                    cv::Vec3d a(rng.uniform(-M_PI, M_PI), rng.uniform(-M_PI, M_PI),
                                rng.uniform(-M_PI, M_PI));
                    a[middleSlot(order)] = sign * (M_PI / 2 + d);
                    const cv::Matx33d M = rs::anglesToRotation(a, order);
                    cv::Vec3d b;
                    int used;
                    worst = std::max(worst, roundTrip(M, order, &used, &b));
                    EXPECT_EQ(used, order);
                    expectCanonical(b, order);
                    // Away from its lock, the adaptive order takes another order there.
                    EXPECT_LT(roundTrip(M, rs::ANGLE_ORDER_ADAPTIVE, &used), kRoundTripBound);
                    EXPECT_NE(used, order);
                }
        std::printf("order %d at its gimbal lock: max |M' - M|_F = %.3g\n", order, worst);
        EXPECT_LT(worst, kRoundTripBound) << order;
    }
}

TEST(RotationAngles, ExactGimbalLockSetsTheLeftAngleToZero)
{
    // cos(middle) exactly 0 (elementary factor with entries 0 and +-1): the two outer angles are
    // not separable; the left factor's angle is 0 and the other one carries the rotation.
    Rng rng(7);
    for (double s : {1.0, -1.0})
        for (int i = 0; i < 100; ++i)
        {
            const double u = rng.uniform(-M_PI, M_PI), v = rng.uniform(-M_PI, M_PI);
            const cv::Matx33d P(0, 0, -s, 0, 1, 0, s, 0, 0), W(1, 0, 0, 0, 0, s, 0, -s, 0);
            struct Lock
            {
                int order;
                cv::Matx33d M;  // a rotation at the lock of `order`
                int leftSlot;   // slot of the left factor's angle in (Omega, Phi, Kappa)
            };
            const Lock locks[] = {
                {rs::ANGLE_ORDER_OMEGA_PHI_KAPPA, omegaExact(u) * P * kappaExact(v), 0},
                {rs::ANGLE_ORDER_KAPPA_PHI_OMEGA, kappaExact(u) * P * omegaExact(v), 2},
                {rs::ANGLE_ORDER_KAPPA_OMEGA_PHI, kappaExact(u) * W * phiExact(v), 2},
            };
            for (const Lock& lock : locks)
            {
                cv::Vec3d a;
                EXPECT_LT(roundTrip(lock.M, lock.order, nullptr, &a), 1e-15) << lock.order;
                EXPECT_EQ(a[lock.leftSlot], 0.0) << lock.order;
                EXPECT_EQ(a[middleSlot(lock.order)], s * M_PI / 2) << lock.order;
            }
        }
}

TEST(RotationAngles, OpenCvRotationIsFMTransposed)
{
    // A camera with rotation M at C: the photogrammetric image point of X is
    // (x, y) = -c (u_x, u_y) / u_z with u = M^T (X - C); OpenCV sees it at (c x_cam/z_cam, ...)
    // with x_cam = R (X - C). With R = anglesToRotationCv: (u, v) = (x, -y).
    Rng rng(8);
    const double c = 1000;
    const cv::Matx33d K(c, 0, 0, 0, c, 0, 0, 0, 1);
    for (int i = 0; i < 1000; ++i)
    {
        const cv::Matx33d M = toMatx(rng.rotation());
        cv::Vec3d a;
        const int order = rs::rotationToAngles(M, a);
        const cv::Matx33d R = rs::anglesToRotationCv(a, order);
        EXPECT_LT(cv::norm(R - kF * M.t()), kRoundTripBound);
        const cv::Vec3d C(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
        const cv::Vec3d X = C + M * cv::Vec3d(rng.uniform(-1, 1), rng.uniform(-1, 1), -3.0);
        const cv::Vec3d u = M.t() * (X - C);
        std::vector<cv::Point2d> px;
        // rvec through the quaternion (cv::Rodrigues' matrix -> vector direction loses digits near
        // 180 degrees); cv::Rodrigues maps it back to R.
        Eigen::Matrix3d Re;
        cv::cv2eigen(R, Re);
        const Eigen::Vector3d r = core::rotationVector(Re);
        const cv::Vec3d rvec(r.x(), r.y(), r.z());
        EXPECT_LT(cv::norm(rodrigues(rvec) - R), 1e-14);
        cv::projectPoints(std::vector<cv::Point3d>{cv::Point3d(X)}, rvec, cv::Vec3d(-(R * C)), K,
                          cv::noArray(), px);
        EXPECT_NEAR(px[0].x, -c * u[0] / u[2], 1e-9);
        EXPECT_NEAR(px[0].y, c * u[1] / u[2], 1e-9);
        // rotationToAnglesCv from R and from rvec: the same angles and order.
        cv::Vec3d b, b2;
        EXPECT_EQ(rs::rotationToAnglesCv(R, b), order);
        EXPECT_LT(cv::norm(b - a), 1e-14);
        EXPECT_EQ(rs::rotationToAnglesCv(rvec, b2), order);
        EXPECT_LT(cv::norm(rs::anglesToRotationCv(b2, order) - R), 1e-14);
        // ExteriorOrientation::R (object -> photogrammetric camera) is M^T.
        const rs::ExteriorOrientation eo =
            rs::exteriorOrientationFromRvecTvec(rvec, cv::Vec3d(-(R * C)));
        EXPECT_LT(cv::norm(eo.R.t() - M), 1e-14);
    }
}

TEST(RotationAngles, RelativeOrientationRIsR2R1Transposed)
{
    // relative_orientation.hpp: m = [phi1][kappa1] = order 0 with Omega = 0, n = [omega2][phi2][kappa2];
    // its R = F n^T m F is R2 R1^T for the cameras R1 = F m^T, R2 = F n^T of this header.
    Rng rng(9);
    for (int i = 0; i < 100; ++i)
    {
        const double p1 = rng.uniform(-1.5, 1.5), k1 = rng.uniform(-3, 3), w2 = rng.uniform(-3, 3),
                     p2 = rng.uniform(-1.5, 1.5), k2 = rng.uniform(-3, 3);
        const rs::RelativeOrientation ro = rs::relativeOrientationFromAngles(p1, k1, w2, p2, k2);
        cv::Matx33d R;
        cv::Vec3d t;
        rs::relativeOrientationToRt(ro, R, t);
        const cv::Matx33d R1 = rs::anglesToRotationCv(cv::Vec3d(0, p1, k1), 0);
        const cv::Matx33d R2 = rs::anglesToRotationCv(cv::Vec3d(w2, p2, k2), 0);
        EXPECT_LT(cv::norm(R - R2 * R1.t()), 1e-14);
        EXPECT_LT(cv::norm(rs::anglesToRotation(cv::Vec3d(w2, p2, k2), 0) - ro.n), 1e-15);
    }
}

TEST(RotationAngles, AcceptsFloatAndRegionsOfInterest)
{
    Rng rng(10);
    const cv::Matx33d M = toMatx(rng.rotation());
    cv::Vec3d a, b, c;
    const int order = rs::rotationToAngles(M, a);
    EXPECT_EQ(rs::rotationToAngles(cv::Matx33f(M), b), order);
    EXPECT_LT(cv::norm(b - a), 1e-6);
    cv::Mat big(5, 5, CV_64F, cv::Scalar(7));
    cv::Mat(M).copyTo(big(cv::Rect(1, 2, 3, 3)));
    EXPECT_EQ(rs::rotationToAngles(big(cv::Rect(1, 2, 3, 3)), c), order);
    EXPECT_EQ(c, a);
    cv::Vec3d rvec;
    cv::Rodrigues(kF * M.t(), rvec);
    EXPECT_EQ(rs::rotationToAnglesCv(cv::Vec3f(rvec), b), order);
    EXPECT_LT(cv::norm(b - a), 1e-6);
}

// Runs f, expects a cv::Exception whose message contains every one of `parts`.
template <class F>
void expectError(F f, std::initializer_list<const char*> parts)
{
    try
    {
        f();
        ADD_FAILURE() << "no exception";
    }
    catch (const cv::Exception& e)
    {
        for (const char* p : parts)
            EXPECT_THAT(e.what(), ::testing::HasSubstr(p));
    }
}

TEST(RotationAngles, BadInputIsNamed)
{
    cv::Vec3d a;
    const cv::Matx33d I = cv::Matx33d::eye();
    expectError([&] { rs::rotationToAngles(cv::Mat::eye(2, 3, CV_64F), a); },
                {"rotationToAngles", "M is 2x3"});
    expectError([&] { rs::rotationToAngles(cv::Mat(3, 3, CV_64FC3, cv::Scalar(0)), a); },
                {"M is 3x3 with 3 channel"});
    expectError([&] { rs::rotationToAngles(cv::Mat::eye(3, 3, CV_8U), a); }, {"M has type CV_8U"});
    cv::Matx33d bad = I;
    bad(1, 2) = NAN;
    expectError([&] { rs::rotationToAngles(bad, a); }, {"M(1, 2) = nan", "finite"});
    expectError([&] { rs::rotationToAngles(2.0 * I, a); }, {"M is not a rotation", "first row [2"});
    expectError([&] { rs::rotationToAngles(cv::Matx33d(1, 0, 0, 0, 1, 0, 0, 0, -1), a); },
                {"not a rotation", "|det M - 1| = 2"});
    expectError([&] { rs::rotationToAngles(I, a, 3); }, {"rotationToAngles", "order = 3"});
    expectError([&] { rs::rotationToAngles(I, a, -2); }, {"order = -2"});
    expectError([&] { rs::anglesToRotation(a, rs::ANGLE_ORDER_ADAPTIVE); },
                {"anglesToRotation", "order = -1", "fixed"});
    expectError([&] { rs::anglesToRotation(cv::Vec3d(0, NAN, 0), 0); },
                {"anglesToRotation", "angles = (0, nan, 0)"});
    expectError([&] { rs::rotationToAnglesCv(3.0 * I, a); }, {"rotationToAnglesCv", "R is not"});
    expectError([&] { rs::rotationToAnglesCv(cv::Vec3d(0, INFINITY, 0), a); },
                {"rotationToAnglesCv", "R (rotation vector)"});
    expectError([&] { rs::rotationToAnglesCv(cv::Mat(), a); }, {"R is 0x0"});
    expectError([&] { rs::anglesToRotationCv(cv::Vec3d(INFINITY, 0, 0), 1); },
                {"anglesToRotationCv", "angles = (inf"});
    expectError([&] { rs::anglesToRotationCv(a, 7); }, {"anglesToRotationCv", "order = 7"});
}

}  // namespace
