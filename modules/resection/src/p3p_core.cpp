// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Zeng & Wang (1992), "A General Solution of a Closed-Form Space Resection", PE&RS 58(3).
// Equation numbers refer to that paper; the corrections are those of doc/p3p.md (Corrected
// equations).
#include "p3p_core.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "p3p_stages.hpp"
#include "pope.hpp"
#include "quartic.hpp"

namespace cv {
namespace resection {
namespace core {
namespace zengwang {

namespace {

// Distances R1, R2, R3 from the station to the control points (eqs. 12-14 unknowns).
struct Distances
{
    double r[3];
};

// Roots of t^2 - b t + c = 0 with c = k - L^2 (eqs. 30, 31); a slightly negative discriminant
// (a tangency computed in floating point) is clamped to zero.
int distanceRoots(double b, double c, double scale, double* t)
{
    double disc = b * b - 4.0 * c;
    if (disc < 0.0)
    {
        if (disc < -1e-8 * scale)
            return 0;
        disc = 0.0;
    }
    const double s = std::sqrt(disc);
    t[0] = 0.5 * (b + s);
    t[1] = 0.5 * (b - s);
    return 2;
}

// Removes repeated solutions: the same distances reached from a double root, from eqs. 30 and 31,
// or from two roots of a cluster. Triples closer than 1e-9 of the scene size are one; then, while
// more than four remain (the problem has at most four; near the danger cylinder the Jacobian of
// eqs. 12-14 is singular and Newton leaves near-copies ~1e-8 apart), the closest pair is merged.
// The copy with the smaller residual is kept. Returns the new count.
int mergeDuplicates(Distances* d, double* residual, int count, double length)
{
    auto distance = [&](int a, int b) {
        return largest(std::abs(d[a].r[0] - d[b].r[0]), std::abs(d[a].r[1] - d[b].r[1]),
                       std::abs(d[a].r[2] - d[b].r[2]));
    };
    auto removeWorse = [&](int a, int b) {
        const int drop = residual[a] <= residual[b] ? b : a;
        d[drop] = d[count - 1];
        residual[drop] = residual[count - 1];
        --count;
    };
    for (int a = 0; a < count; ++a)
        for (int b = a + 1; b < count; ++b)
            if (distance(a, b) <= 1e-9 * length)
            {
                removeWorse(a, b);
                a = -1;  // restart: the arrays were reordered
                break;
            }
    while (count > 4)
    {
        int ba = 0, bb = 1;
        for (int a = 0; a < count; ++a)
            for (int b = a + 1; b < count; ++b)
                if (distance(a, b) < distance(ba, bb))
                    ba = a, bb = b;
        removeWorse(ba, bb);
    }
    return count;
}

// Rotation and station from the three distances by aligning two triads: with a = P2 - P1,
// b = P3 - P1 and the camera-side sides a' = R2 u2 - R1 u1, b' = R3 u3 - R1 u1, the rotation maps
// [a, b, a x b] onto [a', b', a' x b'], so R = [a', b', a' x b'] [a, b, a x b]^-1, and the station
// is S = P1 - R^T R1 u1 (Xc = R (X - S)). The object triad and its inverse depend on the control
// points only and are formed once per resection. This replaces the sphere intersection of
// eqs. 32-37 and the Pope-Hinsken rotation of eqs. 46-55 (computed on request, popeParameters()):
// distances that satisfy eqs. 12-14 make the two triangles congruent, so R is a rotation and the
// station lies on the side of the plane of 1, 2, 3 from which the rays are seen, with no side test.
struct TriadAlignment
{
    Eigen::Vector3d p1;
    Eigen::Matrix3d inverse;  // [a, b, a x b]^-1, rows (b x n, n x a, n) / |n|^2 with n = a x b

    explicit TriadAlignment(const Eigen::Matrix3d& P) : p1(P.col(0))
    {
        const Eigen::Vector3d a = P.col(1) - p1, b = P.col(2) - p1, n = a.cross(b);
        const double inv = 1.0 / n.squaredNorm();
        inverse.row(0) = b.cross(n) * inv;
        inverse.row(1) = n.cross(a) * inv;
        inverse.row(2) = n * inv;
    }

    // Pose of the distances r along the unit rays u; false when R is not a rotation to 1e-6 (a
    // distance triple inconsistent with eqs. 12-14 to that level, e.g. the roots near the spindle
    // torus within ~1e-5 of a control point, whose rays cannot be reproduced in double precision).
    bool pose(const double* r, const Eigen::Matrix3d& u, Eigen::Matrix3d& R,
              Eigen::Vector3d& station) const
    {
        const Eigen::Vector3d y1 = r[0] * u.col(0);
        Eigen::Matrix3d Y;
        Y.col(0) = r[1] * u.col(1) - y1;
        Y.col(1) = r[2] * u.col(2) - y1;
        Y.col(2) = Y.col(0).cross(Y.col(1));
        R.noalias() = Y * inverse;
        // E = R R^T - I (symmetric); its largest entry is the orthogonality error.
        Eigen::Matrix3d E;
        double error = 0.0;
        for (int i = 0; i < 3; ++i)
            for (int j = i; j < 3; ++j)
            {
                E(i, j) = E(j, i) = R.row(i).dot(R.row(j)) - (i == j ? 1.0 : 0.0);
                error = std::max(error, std::abs(E(i, j)));
            }
        if (!(error <= 2e-6))
            return false;
        // One Newton-Schulz step onto SO(3), R <- R - E R / 2, always: an orthogonality error e
        // moves the centre -R^T t = R^T R S by e |S|, which at UTM-sized coordinates (|S| ~ 1e6,
        // scene ~ 50) is ~1e-11 of the scene for e ~ 1e-15 (LargeCoordinates, 20,000 instances:
        // station error median 2.3e-11 without the step, 2.0e-12 with it).
        R -= 0.5 * (E * R);
        station = p1 - R.transpose() * y1;
        return true;
    }
};

// Pope parameters (d, a, b, c) of eq. 38 from the rotation axis of Pope-Hinsken (eqs. 46-55).
// Column k of imageRays is R times column k of objectRays (unit vectors in the paper; any vectors
// of pairwise equal length here). The axis g is normal to the differences ap - al (eqs. 48-50);
// of the three pairs the one with the largest |g| is used (a pair whose differences are parallel
// gives g = 0). The angle comes from its sine and cosine summed over the three points, without
// arccos or atan2 (eq. 51 loses digits near 0 and 180 degrees as an arccos).
Eigen::Vector4d popeFromRays(const Eigen::Matrix3d& objectRays, const Eigen::Matrix3d& imageRays)
{
    const Eigen::Matrix3d diff = imageRays - objectRays;
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    double best = 0.0;
    for (int k = 0; k < 3; ++k)
    {
        const Eigen::Vector3d gk = diff.col(k).cross(diff.col((k + 1) % 3));  // eq. 50
        const double nk = gk.squaredNorm();
        if (nk > best)
        {
            best = nk;
            g = gk;
        }
    }
    const double maxDiff = diff.colwise().squaredNorm().maxCoeff();
    if (maxDiff == 0.0)
        return Eigen::Vector4d(1, 0, 0, 0);  // image and object rays coincide: R = I
    if (best <= 1e-24 * maxDiff * maxDiff)
    {
        // Differences all parallel (only if the station is near the control-point plane):
        // the rotation that aligns the triads of the first two rays.
        auto triad = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
            Eigen::Matrix3d T;
            T.col(0) = a.normalized();
            T.col(2) = a.cross(b).normalized();
            T.col(1) = T.col(2).cross(T.col(0));
            return T;
        };
        const Eigen::Matrix3d Rm = triad(imageRays.col(0), imageRays.col(1)) *
                                   triad(objectRays.col(0), objectRays.col(1)).transpose();
        return popeFromRotation(Rm);
    }
    g *= 1.0 / std::sqrt(best);
    // Angle of rotation about g from object to image rays (eq. 51): with U = g x al and
    // W = g x ap = R U, sin = g . (U x W) = g . (al x ap) and cos = U . W = al . ap - (g . al)(g . ap),
    // both times |U| |W|; summed over the three points.
    double s = 0.0, c = 0.0;
    for (int k = 0; k < 3; ++k)
    {
        const Eigen::Vector3d al = objectRays.col(k), ap = imageRays.col(k);
        s += g.dot(al.cross(ap));
        c += al.dot(ap) - g.dot(al) * g.dot(ap);
    }
    // (s, c) = k (sin gamma, cos gamma), k > 0. The half angle of eqs. 45 and 52 without arccos or
    // atan2: (cos, sin)(gamma / 2) is proportional to (1 + cos gamma, sin gamma), and to
    // (sin gamma, 1 - cos gamma) up to a sign that does not change the rotation; the first form
    // loses no digits for |gamma| <= 90 degrees, the second beyond.
    const double k = std::sqrt(s * s + c * c);
    double ch = c >= 0.0 ? k + c : s;
    double sh = c >= 0.0 ? s : k - c;
    const double inv = 1.0 / std::sqrt(ch * ch + sh * sh);
    ch *= inv;
    sh *= inv;
    // The Hamilton quaternion of R is (cos, sin * g); eq. 38 is its transpose, so (a, b, c) = -sin g
    // (eqs. 53-55 with the sign of eq. 50 resolved).
    Eigen::Vector4d pope(ch, -sh * g.x(), -sh * g.y(), -sh * g.z());
    return pope[0] < 0 ? Eigen::Vector4d(-pope) : pope;
}

// False for input that makes no resection: non-finite values, a zero ray, coplanar rays (the
// station in the plane of the control points), coincident or collinear control points.
bool labelPoints(const Eigen::Matrix3d& objectPoints, const Eigen::Matrix3d& bearings,
                 LabelledPoints& in, CosineLaw& law)
{
    const double s12 = (objectPoints.col(0) - objectPoints.col(1)).squaredNorm();
    const double s23 = (objectPoints.col(1) - objectPoints.col(2)).squaredNorm();
    const double s31 = (objectPoints.col(2) - objectPoints.col(0)).squaredNorm();
    int* perm = in.perm;
    law.L1s = s23, law.L2s = s31, law.L3s = s12;  // eqs. 2-4: |23|^2, |31|^2, |12|^2
    if (s12 > s31 && s12 >= s23)
    {
        perm[1] = 2, perm[2] = 1;  // (1, 3, 2): the new |31| is the old |21|
        law.L2s = s12, law.L3s = s31;
    }
    else if (s23 > s31)
    {
        perm[0] = 1, perm[1] = 0;  // (2, 1, 3): the new |31| is the old |32|
        law.L1s = s31, law.L2s = s23;
    }
    for (int k = 0; k < 3; ++k)
    {
        in.P.col(k) = objectPoints.col(perm[k]);
        const double nk = bearings.col(perm[k]).norm();
        if (!(nk > 0.0 && nk < HUGE_VAL))
            return false;
        in.u.col(k) = bearings.col(perm[k]) * (1.0 / nk);
    }
    if (in.u.determinant() == 0.0)
        return false;
    const Eigen::Matrix3d& P = in.P;
    const Eigen::Matrix3d& u = in.u;
    law.D1 = 2.0 * u.col(0).dot(u.col(1));  // eq. 10
    law.E1 = 2.0 * u.col(1).dot(u.col(2));
    law.F1 = 2.0 * u.col(2).dot(u.col(0));
    const double scale = law.L1s + law.L2s + law.L3s;
    // Also false for non-finite input: a NaN or infinity reaches the sides or the cosines.
    if (!(law.L1s > 0.0 && law.L2s > 0.0 && law.L3s > 0.0) || !std::isfinite(scale) ||
        !std::isfinite(law.D1 + law.E1 + law.F1))
        return false;
    return (P.col(1) - P.col(0)).cross(P.col(2) - P.col(0)).squaredNorm() > 1e-24 * scale * scale;
}

// Quartic N[0] n^4 + ... + N[4] = 0 in n = R3 / R1 (eq. 21, coefficients corrected; it is
// Grunert's quartic).
void distanceRatioQuartic(const CosineLaw& law, double N[5])
{
    const double D1 = law.D1, E1 = law.E1, F1 = law.F1;
    const double K12 = law.L1s / law.L2s, K32 = law.L3s / law.L2s;
    N[0] = (1 - K12 + K32) * (1 - K12 + K32) - K32 * E1 * E1;
    N[1] = K32 * F1 * (E1 * E1 - 2 - 2 * K32 + 4 * K12) + K12 * (D1 * E1 + 2 * F1 - 2 * K12 * F1) +
           D1 * E1 * (K32 - 1);
    N[2] = K32 * (K32 * F1 * F1 - D1 * E1 * F1 - 4 * K12 + 2 * K32 - E1 * E1 - 2 * K12 * F1 * F1) +
           K12 * (K12 * F1 * F1 + 2 * K12 - D1 * E1 * F1 - D1 * D1) + D1 * D1 + E1 * E1 - 2;
    N[3] = K32 * (2 * F1 - 2 * K32 * F1 + D1 * E1 + 4 * K12 * F1) +
           K12 * (D1 * E1 - 2 * K12 * F1 + F1 * D1 * D1 - 2 * F1) - D1 * E1;
    N[4] = (K32 - K12 - 1) * (K32 - K12 - 1) - K12 * D1 * D1;
}

// Distances (R1, R2, R3) of the root n (eqs. 28-31), polished on eqs. 12-14; appended to d with
// their residual. R2 from eq. 30 (with R1): the root that also satisfies eq. 13 is kept; both are
// kept when both do (a double root n carries two solutions; copies merge later). Eq. 31 (with R3)
// serves when neither root of eq. 30 fits (its discriminant lost to rounding). A distance below
// minDistance (1e-7 of the triangle size) puts the station on a control point: the limit of a
// root n -> infinity or 0 (N1 or N5 ~ 0), not a resection. Returns the count.
int distancesOfRoot(const CosineLaw& law, double n, double scale, double minDistance, Distances* d,
                    double* residual)
{
    const double den = n * n - law.F1 * n + 1.0;
    if (!(den > 0.0))
        return 0;
    const double R1 = std::sqrt(law.L2s / den);  // eq. 28
    const double R3 = n * R1;                    // eq. 29
    // Eqs. 12 and 14 hold by construction for R2 of eq. 30 (eqs. 13 and 14 for that of eq. 31):
    // the fit is the residual of the remaining equation.
    double cand[2];
    int ncand = distanceRoots(law.D1 * R1, R1 * R1 - law.L3s, scale, cand);
    double fit[2] = {HUGE_VAL, HUGE_VAL};
    for (int i = 0; i < ncand; ++i)
        if (cand[i] > 0.0)
            fit[i] = std::abs(cand[i] * (cand[i] - law.E1 * R3) + R3 * R3 - law.L1s);  // eq. 13
    if (std::min(fit[0], fit[1]) > 1e-3 * scale)
    {
        ncand = distanceRoots(law.E1 * R3, R3 * R3 - law.L1s, scale, cand);
        for (int i = 0; i < ncand; ++i)
            fit[i] = cand[i] > 0.0 ? std::abs(R1 * (R1 - law.D1 * cand[i]) + cand[i] * cand[i] -
                                              law.L3s)  // eq. 12
                                   : HUGE_VAL;
    }
    int count = 0;
    for (int i = 0; i < ncand; ++i)
    {
        if (fit[i] > 1e-3 * scale)
            continue;
        double r[3] = {R1, cand[i], R3};
        const double res = law.polish(r);
        if (!(r[0] > minDistance && r[1] > minDistance && r[2] > minDistance) ||
            !(res <= 1e-10 * scale))
            continue;
        d[count] = Distances{{r[0], r[1], r[2]}};
        residual[count++] = res;
    }
    return count;
}

}  // namespace

// Newton on the square system (not least squares: the normal equations of levenbergMarquardt()
// would square the conditioning near the danger cylinder), keeping the best iterate.
double CosineLaw::polish(double* r) const
{
    double f[3];
    residuals(r, f);
    double best = largest(std::abs(f[0]), std::abs(f[1]), std::abs(f[2]));
    double x[3] = {r[0], r[1], r[2]};
    for (int it = 0; it < 12 && best > 0.0; ++it)
    {
        const double j00 = 2 * x[0] - D1 * x[1], j01 = 2 * x[1] - D1 * x[0];
        const double j11 = 2 * x[1] - E1 * x[2], j12 = 2 * x[2] - E1 * x[1];
        const double j20 = 2 * x[0] - F1 * x[2], j22 = 2 * x[2] - F1 * x[0];
        // J = [j00 j01 0; 0 j11 j12; j20 0 j22]
        const double det = j00 * (j11 * j22) - j01 * (-j12 * j20);
        if (det == 0.0 || !std::isfinite(det))
            return best;
        const double inv = 1.0 / det;
        const double d0 = (f[0] * (j11 * j22) - j01 * (f[1] * j22 - j12 * f[2])) * inv;
        const double d1 = (j00 * (f[1] * j22 - j12 * f[2]) - f[0] * (-j12 * j20)) * inv;
        const double d2 = (j00 * (j11 * f[2]) - j01 * (-f[1] * j20) + f[0] * (-j11 * j20)) * inv;
        x[0] -= d0;
        x[1] -= d1;
        x[2] -= d2;
        residuals(x, f);
        const double nb = largest(std::abs(f[0]), std::abs(f[1]), std::abs(f[2]));
        if (!std::isfinite(nb))
            return best;
        if (nb < best)
        {
            best = nb;
            r[0] = x[0];
            r[1] = x[1];
            r[2] = x[2];
        }
        // Converged: quadratic convergence makes a further step negligible.
        if (largest(std::abs(d0), std::abs(d1), std::abs(d2)) <= 1e-13 * largest(x[0], x[1], x[2]))
            return best;
    }
    return best;
}

bool setUp(const Eigen::Matrix3d& objectPoints, const Eigen::Matrix3d& bearings, Problem& p)
{
    if (!labelPoints(objectPoints, bearings, p.in, p.law))
        return false;
    p.scale = p.law.L1s + p.law.L2s + p.law.L3s;
    distanceRatioQuartic(p.law, p.N);
    return true;
}

// A solution of the distances r (the labelled order) with its pose, in the caller's labelling.
P3PSolution makeSolution(const Problem& p, const double* r)
{
    P3PSolution sol;
    for (int c = 0; c < 3; ++c)
        sol.distances[p.in.perm[c]] = r[c];
    sol.n = sol.distances[2] / sol.distances[0];
    sol.conditioning = p.law.conditioning(r);
    return sol;
}

// The exact solutions (steps 3-6): real roots of eq. 21, distances of eqs. 28-31 polished on
// eqs. 12-14, duplicates merged, pose by triad alignment. Returns the number appended.
int appendExactSolutions(const Problem& p, std::vector<P3PSolution>& solutions)
{
    const TriadAlignment triad(p.in.P);
    double roots[4];
    const int nroots = positiveQuarticRoots(p.N, roots);  // eq. 27 for n > 0
    Distances found[8];
    double residual[8];
    int nfound = 0;
    const double length = std::sqrt(p.scale);
    for (int k = 0; k < nroots; ++k)
        nfound += distancesOfRoot(p.law, roots[k], p.scale, 1e-7 * length, found + nfound,
                                  residual + nfound);
    nfound = mergeDuplicates(found, residual, nfound, length);

    const size_t first = solutions.size();
    for (int k = 0; k < nfound; ++k)
    {
        const double* r = found[k].r;
        solutions.push_back(makeSolution(p, r));  // posed in place: no copy of the solution
        P3PSolution& sol = solutions.back();
        if (!triad.pose(r, p.in.u, sol.R, sol.station))
            solutions.pop_back();
    }
    return static_cast<int>(solutions.size() - first);
}

}  // namespace zengwang

int solveP3PZengWang(const Eigen::Matrix3d& objectPoints, const Eigen::Matrix3d& bearings,
                     std::vector<P3PSolution>& solutions)
{
    zengwang::Problem p;
    if (!zengwang::setUp(objectPoints, bearings, p))
        return 0;
    return zengwang::appendExactSolutions(p, solutions);
}

Eigen::Vector4d popeParameters(const Eigen::Matrix3d& objectPoints, const Eigen::Matrix3d& bearings,
                               const P3PSolution& solution)
{
    // Object-side vectors S -> P_c and camera-side vectors R_c u_c: R maps the first onto the
    // second, and both have length R_c, so the Pope-Hinsken construction (whose differences
    // ap - al are normal to the axis for any pair of vectors of equal length) needs no unit vectors.
    Eigen::Matrix3d objectVectors, imageVectors;
    for (int c = 0; c < 3; ++c)
    {
        objectVectors.col(c) = objectPoints.col(c) - solution.station;
        imageVectors.col(c) = solution.distances[c] * bearings.col(c).normalized();
    }
    return zengwang::popeFromRays(objectVectors, imageVectors);
}

}  // namespace core
}  // namespace resection
}  // namespace cv
