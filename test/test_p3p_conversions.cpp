// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Pope parameters (eq. 38), rotation matrices and OpenCV rvec/tvec: round trips, the conventions
// of doc/p3p.md (Conventions), and accuracy near 0 and 180 degrees where cv::Rodrigues loses digits.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/resection.hpp>

#include <cmath>
#include <random>

namespace {

using cv::resection::ExteriorOrientation;

cv::Matx33d rodrigues(const cv::Vec3d& r)
{
    cv::Matx33d R;
    cv::Rodrigues(r, R);
    return R;
}

// Random unit quaternion (uniform on SO(3)) as Pope parameters with d >= 0.
cv::Vec4d randomPope(std::mt19937_64& rng)
{
    std::normal_distribution<double> g;
    cv::Vec4d q(g(rng), g(rng), g(rng), g(rng));
    q *= 1.0 / cv::norm(q);
    return q[0] < 0 ? -q : q;
}

TEST(PopeParameters, Eq38IsTheTransposedHamiltonMatrix)
{
    // A rotation by +90 degrees about z in the Hamilton sense is q = (cos 45, 0, 0, sin 45); eq. 38
    // is its transpose (doc/p3p.md, Conventions): it maps x to -y.
    const double h = std::sqrt(0.5);
    const cv::Matx33d R = cv::resection::popeToRotationMatrix(cv::Vec4d(h, 0, 0, h));
    EXPECT_LT(cv::norm(R - cv::Matx33d(0, 1, 0, -1, 0, 0, 0, 0, 1)), 1e-15);
    // Eq. 40: the axis (a, b, c) is invariant.
    std::mt19937_64 rng(7);
    for (int i = 0; i < 100; ++i)
    {
        const cv::Vec4d q = randomPope(rng);
        const cv::Matx33d Ri = cv::resection::popeToRotationMatrix(q);
        const cv::Vec3d axis(q[1], q[2], q[3]);
        EXPECT_LT(cv::norm(Ri * axis - axis), 1e-15);
        EXPECT_LT(cv::norm(Ri * Ri.t() - cv::Matx33d::eye()), 1e-14);
        EXPECT_NEAR(cv::determinant(Ri), 1.0, 1e-14);
        // Eq. 45: the rotation angle gamma has d = cos(gamma / 2).
        const double trace = Ri(0, 0) + Ri(1, 1) + Ri(2, 2);
        EXPECT_NEAR(trace, 4 * q[0] * q[0] - 1, 1e-14);
    }
    // A non-normalised input is normalised first; zero is refused.
    EXPECT_LT(cv::norm(cv::resection::popeToRotationMatrix(cv::Vec4d(2, 0, 0, 2)) - R), 1e-15);
    EXPECT_THROW(cv::resection::popeToRotationMatrix(cv::Vec4d(0, 0, 0, 0)), cv::Exception);
}

TEST(PopeParameters, RoundTripIsExactAndCanonical)
{
    std::mt19937_64 rng(11);
    for (int i = 0; i < 10000; ++i)
    {
        const cv::Vec4d q = randomPope(rng);
        const cv::Vec4d back =
            cv::resection::rotationMatrixToPope(cv::resection::popeToRotationMatrix(q));
        EXPECT_GE(back[0], 0.0);
        EXPECT_LT(cv::norm(back - q), 1e-14) << i;
    }
    // (d, a, b, c) and -(d, a, b, c) are the same rotation; the canonical form has d >= 0.
    const cv::Vec4d q(-0.5, 0.5, -0.5, 0.5);
    EXPECT_LT(
        cv::norm(cv::resection::rotationMatrixToPope(cv::resection::popeToRotationMatrix(q)) + q),
        1e-15);
    // 180 degrees: d = 0 exactly.
    const cv::Vec4d half(0, 0.6, 0, 0.8);
    const cv::Vec4d h2 =
        cv::resection::rotationMatrixToPope(cv::resection::popeToRotationMatrix(half));
    EXPECT_LT(std::min(cv::norm(h2 - half), cv::norm(h2 + half)), 1e-15);
    EXPECT_THROW(cv::resection::rotationMatrixToPope(cv::Matx33d(1, 0, 0, 0, 1, 0, 0, 0, -1)),
                 cv::Exception);
    EXPECT_THROW(cv::resection::rotationMatrixToPope(2 * cv::Matx33d::eye()), cv::Exception);
}

TEST(ExteriorOrientationConversion, NadirImageIsDiagFlipInOpenCv)
{
    // A vertical photograph (R = I in the photogrammetric frame) looks down; in OpenCV's frame
    // that is R_cv = diag(1, -1, -1).
    ExteriorOrientation eo;
    eo.station = cv::Vec3d(100, 200, 1500);
    cv::Vec3d r, t;
    cv::resection::exteriorOrientationToRvecTvec(eo, r, t);
    EXPECT_LT(cv::norm(rodrigues(r) - cv::Matx33d(1, 0, 0, 0, -1, 0, 0, 0, -1)), 1e-15);
    EXPECT_LT(cv::norm(t - cv::Vec3d(-100, 200, 1500)), 1e-12);
    // A ground point below the station projects to the principal point, in front of the camera.
    const cv::Vec3d Xc = rodrigues(r) * cv::Vec3d(100, 200, 0) + t;
    EXPECT_NEAR(Xc[0], 0.0, 1e-12);
    EXPECT_NEAR(Xc[1], 0.0, 1e-12);
    EXPECT_NEAR(Xc[2], 1500.0, 1e-12);
}

TEST(ExteriorOrientationConversion, ProjectionsAgreeInBothFrames)
{
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-10, 10);
    const double f = 0.05;
    for (int i = 0; i < 200; ++i)
    {
        ExteriorOrientation eo;
        eo.pope = randomPope(rng);
        eo.R = cv::resection::popeToRotationMatrix(eo.pope);
        eo.station = cv::Vec3d(u(rng), u(rng), u(rng));
        // A point in front of the photogrammetric camera (Xc_z < 0).
        const cv::Vec3d Xc(u(rng), u(rng), -20 - std::abs(u(rng)));
        const cv::Vec3d X = eo.R.t() * Xc + eo.station;
        const cv::Point2d xy(-f * Xc[0] / Xc[2], -f * Xc[1] / Xc[2]);
        cv::Mat r, t;
        cv::resection::exteriorOrientationToRvecTvec(eo, r, t);
        std::vector<cv::Point2d> uv;
        cv::projectPoints(std::vector<cv::Point3d>{cv::Point3d(X)}, r, t,
                          cv::Matx33d(f, 0, 0, 0, f, 0, 0, 0, 1), cv::noArray(), uv);
        EXPECT_NEAR(uv[0].x, xy.x, 1e-12);
        EXPECT_NEAR(uv[0].y, -xy.y, 1e-12);
        // And back.
        const ExteriorOrientation back = cv::resection::exteriorOrientationFromRvecTvec(r, t);
        EXPECT_LT(cv::norm(back.station - eo.station), 1e-12);
        EXPECT_LT(cv::norm(back.pope - eo.pope), 1e-13);
        EXPECT_LT(cv::norm(back.R - eo.R), 1e-13);
        EXPECT_EQ(back.fourthPointError, -1.0);
    }
}

TEST(ExteriorOrientationConversion, AccurateNear180Degrees)
{
    // cv::Rodrigues recovers the angle from the trace near 180 degrees and loses digits there;
    // the conversion goes through the quaternion instead. Rotations of pi - eps about random axes.
    std::mt19937_64 rng(5);
    std::normal_distribution<double> g;
    double worstOurs = 0.0, worstCv = 0.0;
    for (double eps : {0.0, 1e-12, 1e-9, 1e-6, 1e-3})
        for (int i = 0; i < 200; ++i)
        {
            cv::Vec3d axis(g(rng), g(rng), g(rng));
            axis *= 1.0 / cv::norm(axis);
            const double angle = CV_PI - eps;
            const cv::Vec4d hamilton(std::cos(angle / 2), std::sin(angle / 2) * axis[0],
                                     std::sin(angle / 2) * axis[1], std::sin(angle / 2) * axis[2]);
            // R_cv = diag(1,-1,-1) R_pg, so choose R_pg = diag(1,-1,-1) R_cv with R_cv the
            // Hamilton rotation (Pope = conjugate).
            const cv::Matx33d Rcv = cv::resection::popeToRotationMatrix(
                cv::Vec4d(hamilton[0], -hamilton[1], -hamilton[2], -hamilton[3]));
            ExteriorOrientation eo;
            eo.R = cv::Matx33d(1, 0, 0, 0, -1, 0, 0, 0, -1) * Rcv;
            eo.pope = cv::resection::rotationMatrixToPope(eo.R);
            cv::Vec3d r, t;
            cv::resection::exteriorOrientationToRvecTvec(eo, r, t);
            // rvec of a rotation by (pi - eps) about axis is +-(pi - eps) axis (the sign is free at pi).
            const double err = std::min(cv::norm(r - angle * axis), cv::norm(r + angle * axis));
            worstOurs = std::max(worstOurs, err);
            EXPECT_LT(err, 1e-13) << "eps " << eps;
            EXPECT_LT(cv::norm(rodrigues(r) - Rcv), 1e-13);
            cv::Vec3d rcv;
            cv::Rodrigues(Rcv, rcv);
            worstCv = std::max(
                worstCv, std::min(cv::norm(rcv - angle * axis), cv::norm(rcv + angle * axis)));
        }
    std::cout << "[ stats    ] rvec error near 180 deg: ours " << worstOurs << ", cv::Rodrigues "
              << worstCv << std::endl;
}

TEST(ExteriorOrientationConversion, AccurateNearZero)
{
    for (double angle : {0.0, 1e-300, 1e-15, 1e-10, 1e-6})
    {
        const cv::Vec3d axis(0.6, 0.0, 0.8);
        const cv::Matx33d Rcv = rodrigues(angle * axis);
        ExteriorOrientation eo;
        eo.R = cv::Matx33d(1, 0, 0, 0, -1, 0, 0, 0, -1) * Rcv;
        eo.pope = cv::resection::rotationMatrixToPope(eo.R);
        cv::Vec3d r, t;
        cv::resection::exteriorOrientationToRvecTvec(eo, r, t);
        EXPECT_LE(cv::norm(r - angle * axis), 1e-15 * std::max(1.0, angle)) << angle;
        const ExteriorOrientation back = cv::resection::exteriorOrientationFromRvecTvec(r, t);
        EXPECT_LT(cv::norm(back.R - eo.R), 1e-15);
    }
}

TEST(ExteriorOrientationConversion, BadInputThrows)
{
    EXPECT_THROW(
        cv::resection::exteriorOrientationFromRvecTvec(cv::Vec2d(0, 0), cv::Vec3d(0, 0, 0)),
        cv::Exception);
    EXPECT_THROW(cv::resection::exteriorOrientationFromRvecTvec(cv::Vec3d(std::nan(""), 0, 0),
                                                                cv::Vec3d(0, 0, 0)),
                 cv::Exception);
    ExteriorOrientation eo;
    eo.station[1] = std::nan("");
    cv::Mat r, t;
    EXPECT_THROW(cv::resection::exteriorOrientationToRvecTvec(eo, r, t), cv::Exception);
    // Float rvec/tvec are accepted.
    const ExteriorOrientation f = cv::resection::exteriorOrientationFromRvecTvec(
        cv::Vec3f(0.1f, 0.2f, 0.3f), cv::Vec3f(1, 2, 3));
    EXPECT_LT(cv::norm(f.R.t() * f.R - cv::Matx33d::eye()), 1e-14);
}

}  // namespace
