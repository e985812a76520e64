// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Hattori & Seki (1993), section 3: relative orientation of one pair of photographs. Equation
// numbers are the paper's; the corrections of the printed equations are those of doc/
// relative_orientation.md (eq. 3: "p2 x1 x2" is p2 x1 y2; eq. 5: sum of the nine squares = 2;
// 3.(4): m21 n31 = p1 + m31 n21; eqs. 20-22: "n_2n" is n23; after eq. 23 "sin phi2 != 0" means = 0).
#include "eight_point_core.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>

#include "pope.hpp"

namespace cv {
namespace resection {
namespace core {

namespace {

constexpr double kPi = 3.14159265358979323846;

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v)
{
    Eigen::Matrix3d S;
    S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return S;
}

inline Eigen::Vector3d ray(const Eigen::Vector2d& x) { return Eigen::Vector3d(x.x(), x.y(), -1.0); }

inline int at(const int* idx, int k) { return idx ? idx[k] : k; }

// To (-pi, pi].
inline double wrapAngle(double a)
{
    a = std::remainder(a, 2.0 * kPi);
    return a <= -kPi ? a + 2.0 * kPi : a;
}

inline Eigen::Matrix3d matrixOf(const CoplanarityVector& a)
{
    Eigen::Matrix3d A;
    A << a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8];
    return A;
}

// Two unit vectors spanning the plane orthogonal to the unit vector b.
void tangentBasis(const Eigen::Vector3d& b, Eigen::Vector3d& t1, Eigen::Vector3d& t2)
{
    int axis = 0;
    if (std::abs(b.y()) < std::abs(b[axis]))
        axis = 1;
    if (std::abs(b.z()) < std::abs(b[axis]))
        axis = 2;
    t1 = b.cross(Eigen::Vector3d::Unit(axis)).normalized();
    t2 = b.cross(t1);
}

// The model Z axis of the canonical m (third row of modelRotations' m) and s = sqrt(1 - b3^2).
inline Eigen::Vector3d modelZ(const Eigen::Vector3d& b, double& s)
{
    s = std::sqrt(std::max(0.0, 1.0 - b.z() * b.z()));
    if (!(s > 1e-12))
        return Eigen::Vector3d(-b.z(), 0.0, 0.0);  // kappa1 = 0: Y = e2, Z = X x Y
    return (Eigen::Vector3d::UnitZ() - b.z() * b) / s;
}

}  // namespace

// ---- rotations (eq. 13) ---------------------------------------------------------------------------

Eigen::Matrix3d leftRotation(double phi1, double kappa1)
{
    const double cp = std::cos(phi1), sp = std::sin(phi1), ck = std::cos(kappa1),
                 sk = std::sin(kappa1);
    Eigen::Matrix3d m;  // [phi1][kappa1], eq. 13-1
    m << cp * ck, cp * sk, -sp, -sk, ck, 0.0, sp * ck, sp * sk, cp;
    return m;
}

Eigen::Matrix3d rightRotation(double omega2, double phi2, double kappa2)
{
    const double co = std::cos(omega2), so = std::sin(omega2);
    Eigen::Matrix3d w;  // [omega2] = Rx(-omega2)
    w << 1, 0, 0, 0, co, so, 0, -so, co;
    return w * leftRotation(phi2, kappa2);  // [omega2][phi2][kappa2], eq. 13-2
}

Eigen::Matrix3d coplanarityMatrix(const RelativePose& pose) { return -skew(pose.b) * pose.Q; }

RelativePose poseFromRotations(const Eigen::Matrix3d& m, const Eigen::Matrix3d& n)
{
    RelativePose p;
    p.b = m.row(0).transpose();
    p.Q = m.transpose() * n;
    return p;
}

RelativePose poseFromAngles(const RelativeAngles& a)
{
    return poseFromRotations(leftRotation(a[0], a[1]), rightRotation(a[2], a[3], a[4]));
}

void modelRotations(const RelativePose& pose, Eigen::Matrix3d& m, Eigen::Matrix3d& n)
{
    const Eigen::Vector3d& b = pose.b;
    const double s = std::hypot(b.x(), b.y());
    // Model Y = e3 x b / |e3 x b| lies in the left image plane (m23 = 0); Z = X x Y, m33 = s >= 0.
    const Eigen::Vector3d Y =
        s > 1e-12 ? Eigen::Vector3d(-b.y() / s, b.x() / s, 0.0) : Eigen::Vector3d::UnitY();
    m.row(0) = b.transpose();
    m.row(1) = Y.transpose();
    m.row(2) = b.cross(Y).transpose();
    n = m * pose.Q;
}

RelativeAngles anglesFromPose(const RelativePose& pose)
{
    Eigen::Matrix3d m, n;
    modelRotations(pose, m, n);
    RelativeAngles a;
    a[0] = std::atan2(-m(0, 2), m(2, 2));               // m13 = -sin phi1, m33 = cos phi1
    a[1] = std::atan2(-m(1, 0), m(1, 1));               // m21 = -sin kappa1, m22 = cos kappa1
    const double cphi2 = std::hypot(n(1, 2), n(2, 2));  // cos phi2 >= 0 (eq. 21)
    a[3] = std::atan2(-n(0, 2), cphi2);                 // n13 = -sin phi2
    // omega2 from n23, n33 (eq. 20); at phi2 = +-pi/2 only omega2 -+ kappa2 is defined: omega2 = 0.
    a[2] = cphi2 > 1e-12 ? std::atan2(n(1, 2), n(2, 2)) : 0.0;
    // kappa2 from row 2 of [omega2]^T n = [phi2][kappa2], which is (-sin kappa2, cos kappa2, 0):
    // well conditioned even near phi2 = +-pi/2, and consistent with the omega2 just taken.
    const double co = std::cos(a[2]), so = std::sin(a[2]);
    a[4] = std::atan2(-(co * n(1, 0) - so * n(2, 0)), co * n(1, 1) - so * n(2, 1));
    for (int k = 0; k < 5; ++k)
        a[k] = wrapAngle(a[k]);
    return a;
}

// ---- linear step (eqs. 3, 6-9) -------------------------------------------------------------------

namespace {

// Hartley normalisation of one image: x' = s (x - mu), centroid 0, mean distance sqrt(2).
struct Normalisation
{
    Eigen::Vector2d mu = Eigen::Vector2d::Zero();
    double s = 1.0;
    //! T of u' = T u on the rays u = (x, y, -1).
    Eigen::Matrix3d matrix() const
    {
        Eigen::Matrix3d T;
        T << s, 0, s * mu.x(), 0, s, s * mu.y(), 0, 0, 1;
        return T;
    }
};

Normalisation hartleyOf(const Eigen::Vector2d* x, const int* idx, int count)
{
    Normalisation n;
    for (int k = 0; k < count; ++k)
        n.mu += x[at(idx, k)];
    n.mu /= count;
    double d = 0.0;
    for (int k = 0; k < count; ++k)
        d += (x[at(idx, k)] - n.mu).norm();
    n.s = d > 0.0 ? std::sqrt(2.0) * count / d : 1.0;
    return n;
}

// The row of X of one correspondence, eq. 3 with c = 1:
// (x1x2, x1y2, -x1, y1x2, y1y2, -y1, -x2, -y2, 1).
inline void coplanarityRow(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double* r)
{
    r[0] = a.x() * b.x();
    r[1] = a.x() * b.y();
    r[2] = -a.x();
    r[3] = a.y() * b.x();
    r[4] = a.y() * b.y();
    r[5] = -a.y();
    r[6] = -b.x();
    r[7] = -b.y();
    r[8] = 1.0;
}

}  // namespace

bool solveLinear(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx, int count,
                 const LinearOptions& options, LinearSolution& out)
{
    if (count < 8)
        return false;
    // Hartley normalisation: x' = s (x - mu) per image, i.e. u' = T u on the rays u = (x, y, -1)
    // with T = [[s, 0, s mu_x], [0, s, s mu_y], [0, 0, 1]] (the third coordinate is -1).
    const Normalisation n1 = options.hartley ? hartleyOf(x1, idx, count) : Normalisation();
    const Normalisation n2 = options.hartley ? hartleyOf(x2, idx, count) : Normalisation();
    const Eigen::Vector2d mu1 = n1.mu, mu2 = n2.mu;
    const double s1 = n1.s, s2 = n2.s;
    // One row of X per correspondence (eq. 3 with c = 1).
    auto fillRow = [&](int k, double* r) {
        coplanarityRow(s1 * (x1[at(idx, k)] - mu1), s2 * (x2[at(idx, k)] - mu2), r);
    };

    Eigen::Matrix<double, 9, 9> V;
    Eigen::Matrix<double, 9, 1> sigma2;  // eigenvalues of X'^T X', in the order of V's columns
    if (!options.svd)
    {
        // Eq. 9 as printed: the eigenvectors of X^T X, accumulated row by row.
        Eigen::Matrix<double, 9, 9> M = Eigen::Matrix<double, 9, 9>::Zero();
        Eigen::Matrix<double, 9, 1> r;
        for (int k = 0; k < count; ++k)
        {
            fillRow(k, r.data());
            M.selfadjointView<Eigen::Lower>().rankUpdate(r);
        }
        if (!M.allFinite())
            return false;
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> es(
            M.selfadjointView<Eigen::Lower>());
        if (es.info() != Eigen::Success)
            return false;
        V = es.eigenvectors();
        sigma2 = es.eigenvalues().cwiseMax(0.0);
    }
    else
    {
        // The SVD of X. X = Q R keeps the singular values and right singular vectors, so the 9 x 9
        // triangle R is decomposed: X itself (zero-padded) for count <= 9, else a Householder QR
        // in place. eig(R^T R) squares the condition number, so it only gives the starting
        // rotation V0 of a one-sided (Hestenes) Jacobi SVD of R V0, whose sweeps orthogonalise
        // the columns of W = R V to working precision (1-2 sweeps from V0 instead of 7 from I).
        Eigen::Matrix<double, 9, 9> R;
        if (count <= 9)
        {
            R.setZero();
            Eigen::Matrix<double, 9, 1> r;
            for (int k = 0; k < count; ++k)
            {
                fillRow(k, r.data());
                R.row(k) = r.transpose();
            }
        }
        else
        {
            Eigen::Matrix<double, Eigen::Dynamic, 9, Eigen::RowMajor> X(count, 9);
            for (int k = 0; k < count; ++k)
                fillRow(k, X.row(k).data());
            Eigen::HouseholderQR<
                Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, 9, Eigen::RowMajor>>>
                qr(X);
            R = X.topRows<9>().triangularView<Eigen::Upper>();
        }
        if (!R.allFinite())
            return false;
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> es(R.transpose() * R);
        if (es.info() != Eigen::Success)
            return false;
        V = es.eigenvectors();
        Eigen::Matrix<double, 9, 9> W = R * V;
        for (int sweep = 0; sweep < 30; ++sweep)
        {
            bool rotated = false;
            for (int i = 0; i < 8; ++i)
                for (int j = i + 1; j < 9; ++j)
                {
                    const double a = W.col(i).squaredNorm(), b = W.col(j).squaredNorm();
                    const double g = W.col(i).dot(W.col(j));
                    if (!(std::abs(g) > 1e-15 * std::sqrt(a * b)) ||
                        std::min(a, b) < 1e-28 * std::max(a, b))
                        continue;
                    rotated = true;
                    // The plane rotation that makes columns i and j orthogonal.
                    const double zeta = (b - a) / (2.0 * g);
                    const double t = (zeta >= 0.0 ? 1.0 : -1.0) /
                                     (std::abs(zeta) + std::sqrt(1.0 + zeta * zeta));
                    const double c = 1.0 / std::sqrt(1.0 + t * t), sn = c * t;
                    for (int k = 0; k < 9; ++k)
                    {
                        const double wi = W(k, i), wj = W(k, j);
                        W(k, i) = c * wi - sn * wj;
                        W(k, j) = sn * wi + c * wj;
                        const double vi = V(k, i), vj = V(k, j);
                        V(k, i) = c * vi - sn * vj;
                        V(k, j) = sn * vi + c * vj;
                    }
                }
            if (!rotated)
                break;
        }
        for (int k = 0; k < 9; ++k)
            sigma2[k] = W.col(k).squaredNorm();
    }

    // Back to the caller's rays: A = T1^T A' T2, scaled to ||A||^2 = 2; then v = X a has
    // ||v||^2 = kappa^2 sigma^2 with kappa = sqrt(2) / ||T1^T A' T2|| (A' of unit norm).
    Eigen::Matrix3d T1, T2;
    T1 << s1, 0, s1 * mu1.x(), 0, s1, s1 * mu1.y(), 0, 0, 1;
    T2 << s2, 0, s2 * mu2.x(), 0, s2, s2 * mu2.y(), 0, 0, 1;
    CoplanarityVector a[9];
    double lambda[9];
    int order[9];
    for (int k = 0; k < 9; ++k)
    {
        const Eigen::Matrix<double, 9, 1> v = V.col(k);
        Eigen::Matrix3d A = T1.transpose() * matrixOf(v) * T2;
        const double norm = A.norm();
        if (!(norm > 0.0) || !std::isfinite(norm))
            return false;
        const double kappa = std::sqrt(2.0) / norm;
        A *= kappa;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                a[k][3 * r + c] = A(r, c);
        lambda[k] = 0.5 * kappa * kappa * sigma2[k];
        order[k] = k;
    }
    std::stable_sort(order, order + 9, [&](int i, int j) { return lambda[i] < lambda[j]; });
    for (int k = 0; k < 9; ++k)
    {
        out.a[k] = a[order[k]];
        out.lambda[k] = lambda[order[k]];
    }
    return std::isfinite(out.lambda[8]);
}

namespace {

// Whether the symmetric 8 x 8 matrix G (lower triangle read) is positive definite: an unpivoted
// LDL^T factorisation (G = L D L^T, L unit lower triangular) that meets no non-positive pivot,
// d_j = G_jj - sum_{k<j} L_jk^2 d_k, L_ij = (G_ij - sum_{k<j} L_ik L_jk d_k) / d_j: the pivots of
// the Cholesky factorisation squared, without its square roots (one division per column).
bool positiveDefinite8(double G[8][8])
{
    double D[8];
    for (int j = 0; j < 8; ++j)
    {
        double w[8];  // w_k = L_jk d_k
        double d = G[j][j];
        for (int k = 0; k < j; ++k)
        {
            w[k] = G[j][k] * D[k];
            d -= G[j][k] * w[k];
        }
        if (!(d > 0.0))
            return false;
        D[j] = d;
        const double inv = 1.0 / d;
        for (int i = j + 1; i < 8; ++i)
        {
            double v = G[i][j];
            for (int k = 0; k < j; ++k)
                v -= G[i][k] * w[k];
            G[i][j] = v * inv;
        }
    }
    return true;
}

// The unit null vector of the 8 x 9 matrix with rows X[k] (rank 8): Householder reflections
// H_j = I - beta_j v_j v_j^T make H_7 ... H_0 X^T upper triangular, so X (H_0 ... H_7 e9) = 0.
// false when a column is zero to working precision (rank below 8).
bool nullVector8x9(double X[8][9], double out[9])
{
    double beta[8];
    for (int j = 0; j < 8; ++j)
    {
        double* v = X[j];  // column j of X^T; its entries j..8 become v_j (v_j[j] = 1 implied)
        double norm2 = 0.0;
        for (int i = j; i < 9; ++i)
            norm2 += v[i] * v[i];
        const double norm = std::sqrt(norm2);
        if (!(norm > 0.0))
            return false;
        const double alpha = v[j] > 0.0 ? -norm : norm;  // H x = alpha e_j, no cancellation
        const double v0 = v[j] - alpha, inv0 = 1.0 / v0;
        for (int i = j + 1; i < 9; ++i)
            v[i] *= inv0;
        beta[j] = -v0 / alpha;
        v[j] = alpha;
        for (int c = j + 1; c < 8; ++c)  // apply H_j to the remaining columns
        {
            double* w = X[c];
            double dot = w[j];
            for (int i = j + 1; i < 9; ++i)
                dot += v[i] * w[i];
            dot *= beta[j];
            w[j] -= dot;
            for (int i = j + 1; i < 9; ++i)
                w[i] -= dot * v[i];
        }
    }
    for (int i = 0; i < 9; ++i)
        out[i] = i == 8 ? 1.0 : 0.0;
    for (int j = 7; j >= 0; --j)
    {
        const double* v = X[j];
        double dot = out[j];
        for (int i = j + 1; i < 9; ++i)
            dot += v[i] * out[i];
        dot *= beta[j];
        out[j] -= dot;
        for (int i = j + 1; i < 9; ++i)
            out[i] -= dot * v[i];
    }
    return true;
}

}  // namespace

int solveLinearMinimal(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx,
                       bool hartley, double threshold, CoplanarityVector& a)
{
    // The other eigenvalues of eq. 9 in the caller's rays: X X^T holds the eight nonzero ones of
    // X^T X (lambda = sigma^2 for a^T a = 2); all lie above Th when X X^T - Th I is positive
    // definite. A row of X is u1 (x) u2 (eq. 3), so (X X^T)_ij = (u1i . u1j) (u2i . u2j).
    Eigen::Vector2d p1[8], p2[8];
    for (int k = 0; k < 8; ++k)
    {
        p1[k] = x1[at(idx, k)];
        p2[k] = x2[at(idx, k)];
    }
    double G[8][8];
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j <= i; ++j)
            G[i][j] =
                (p1[i].dot(p1[j]) + 1.0) * (p2[i].dot(p2[j]) + 1.0) - (i == j ? threshold : 0.0);
    if (!positiveDefinite8(G))
        return std::isfinite(G[0][0]) ? 0 : -1;
    const Normalisation n1 = hartley ? hartleyOf(p1, nullptr, 8) : Normalisation();
    const Normalisation n2 = hartley ? hartleyOf(p2, nullptr, 8) : Normalisation();
    double X[8][9], v[9];
    for (int k = 0; k < 8; ++k)
        coplanarityRow(n1.s * (p1[k] - n1.mu), n2.s * (p2[k] - n2.mu), X[k]);
    if (!nullVector8x9(X, v))
        return 0;
    Eigen::Matrix3d Ap;
    Ap << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
    Eigen::Matrix3d A = n1.matrix().transpose() * Ap * n2.matrix();  // A = T1^T A' T2
    const double norm = A.norm();
    if (!(norm > 0.0) || !std::isfinite(norm))
        return -1;
    A *= std::sqrt(2.0) / norm;  // eq. 5 corrected: ||A||^2 = 2
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            a[3 * r + c] = A(r, c);
    return 1;
}

// ---- decomposition (3.(3)-(6)) -------------------------------------------------------------------

namespace {

// A unit (cos, sin) pair: an angle by its cosine and sine, without trigonometric functions.
struct Rotor
{
    double c = 1.0, s = 0.0;
};

// The (cos, sin) of atan2(y, x); (1, 0) for atan2(0, 0) = 0.
inline Rotor rotorOf(double y, double x)
{
    const double h = std::sqrt(x * x + y * y);
    return h > 0.0 ? Rotor{x / h, y / h} : Rotor{};
}

/* The four kappa1 of eq. 18 as (cos, sin): sin 2 kappa1 = s2k gives alpha = asin(s2k) in
[-pi/2, pi/2] and kappa1 = alpha / 2, alpha / 2 + pi, (pi - alpha) / 2, (pi - alpha) / 2 - pi.
cos alpha = sqrt((1 - s2k)(1 + s2k)) >= 0; the half angle alpha / 2 in [-pi/4, pi/4] has
cos = sqrt((1 + cos alpha) / 2) >= 1 / sqrt(2) and sin = sin alpha / (2 cos(alpha / 2)); the
others follow by kappa + pi -> (-c, -s) and pi / 2 - kappa -> (s, c). */
void kappaRotors(double s2k, Rotor out[4])
{
    const double ca = std::sqrt(std::max(0.0, (1.0 - s2k) * (1.0 + s2k)));
    const double ch = std::sqrt(0.5 * (1.0 + ca)), sh = s2k / (2.0 * ch);
    out[0] = {ch, sh};
    out[1] = {-ch, -sh};
    out[2] = {sh, ch};
    out[3] = {-sh, -ch};
}

/* Eqs. 20-23 for one (kappa1, phi1): the phi2 of |sin phi2| = |n13| (n1 = n2 x n3) and cos phi2
= +-hypot(n23, n33), omega2 (22), kappa2 (23, lines 1-2) and the consistency test of (23), lines
3-4. The angle sets that pass are written from out[written] on (at most capacity); returns the new
count (also counting those beyond capacity). Angles by their (cos, sin), atan2 for the output only. */
int rightAngles(const Eigen::Vector3d& n2, const Eigen::Vector3d& n3, double phi1, double kappa1,
                double tolerance, RelativeAngles* out, int written, int capacity)
{
    const double cphi = std::sqrt(n2.z() * n2.z() + n3.z() * n3.z());
    const double s13 = std::abs(n2.x() * n3.y() - n2.y() * n3.x());
    const Rotor base = rotorOf(s13, cphi);  // phi2 = base, -base, pi - base, -(pi - base)
    const Rotor phis[4] = {
        {base.c, base.s}, {base.c, -base.s}, {-base.c, base.s}, {-base.c, -base.s}};
    for (int k = 0; k < 4; ++k)
    {
        const double cp2 = phis[k].c, sp2 = phis[k].s;
        if (!(std::abs(cp2) > 1e-12))
            continue;
        const Rotor om = rotorOf(n2.z() / cp2, n3.z() / cp2);  // (22)
        const double co = om.c, so = om.s;
        // (23), lines 1-2: [-co, so sp2; so sp2, co] (sin k2, cos k2) = (n21, n22).
        const double a11 = -co, a12 = so * sp2, a22 = co;
        const double det = a11 * a22 - a12 * a12;
        if (!(std::abs(det) > 1e-12))
            continue;
        const double sk2 = (n2.x() * a22 - a12 * n2.y()) / det;
        const double ck2 = (a11 * n2.y() - a12 * n2.x()) / det;
        // (23), lines 3-4 as the consistency test.
        if (std::abs(so * sk2 + co * sp2 * ck2 - n3.x()) > tolerance ||
            std::abs(-so * ck2 + co * sp2 * sk2 - n3.y()) > tolerance)
            continue;
        if (written < capacity)
        {
            const double b = std::atan2(base.s, base.c);
            const double phi2[4] = {b, -b, kPi - b, -(kPi - b)};
            out[written] << phi1, kappa1, wrapAngle(std::atan2(so, co)), wrapAngle(phi2[k]),
                std::atan2(sk2, ck2);
        }
        ++written;
    }
    return written;
}

}  // namespace

int decomposeCoplanarity(const Eigen::Matrix3d& Ain, double tolerance, RelativeAngles* out,
                         int capacity)
{
    const double norm = Ain.norm();
    if (!(norm > 0.0) || !std::isfinite(norm))
        return 0;
    const Eigen::Matrix3d A = Ain * (std::sqrt(2.0) / norm);
    const Eigen::Vector3d p = A.row(0).transpose(), q = A.row(1).transpose(),
                          r = A.row(2).transpose();
    // (15): m23 = 0 gives m33 n2k = -r_k (14); m33 = cos phi1 > 0 (positive images).
    const double m33 = r.norm();
    if (!(m33 > 1e-3))
        return 0;
    const Eigen::Vector3d n2 = -r / m33;  // (16)
    const double m31 = -p.dot(n2);        // (17-1)
    const double m32 = -q.dot(n2);        // (17-2)
    // 3.(4): m21 n3 = p + m31 n2, m22 n3 = q + m32 n2 (the printed first one lost its "+").
    const Eigen::Vector3d P = p + m31 * n2, Qv = q + m32 * n2;
    // (18): m21 m22 |n3|^2 = -sin(kappa1) cos(kappa1) = -sin(2 kappa1) / 2.
    Rotor kappas[4];
    kappaRotors(std::clamp(-2.0 * P.dot(Qv), -1.0, 1.0), kappas);
    // |phi1| from m33 = cos phi1 (15) and |sin phi1| = |(m31, m32)| (17, eq. 13-1): sin |phi1|
    // = hypot(m31, m32) / hypot(hypot(m31, m32), m33), not via acos(m33) (half the digits for
    // small phi1).
    const double s1 = std::sqrt(m31 * m31 + m32 * m32);
    const Rotor phi1Abs = rotorOf(s1, m33);
    int written = 0;
    for (const Rotor& kappa : kappas)
    {
        const double sk = kappa.s, ck = kappa.c;
        // (19): the better conditioned of the two expressions for n3.
        const Eigen::Vector3d n3 =
            std::abs(sk) >= std::abs(ck) ? Eigen::Vector3d(P / -sk) : Eigen::Vector3d(Qv / ck);
        if (!(n3.z() > 0.0))  // positive right image: n33 > 0
            continue;
        for (int sign1 = 0; sign1 < 2; ++sign1)
        {
            // Eq. 17 with eq. 13-1: m31 = sin phi1 cos kappa1, m32 = sin phi1 sin kappa1.
            const double sp1 = sign1 == 0 ? phi1Abs.s : -phi1Abs.s;
            if (std::abs(sp1 * ck - m31) > tolerance || std::abs(sp1 * sk - m32) > tolerance)
                continue;
            const double phi1 = std::atan2(sp1, phi1Abs.c), kappa1 = wrapAngle(std::atan2(sk, ck));
            written = rightAngles(n2, n3, phi1, kappa1, tolerance, out, written, capacity);
        }
    }
    return std::min(written, capacity);
}

int decomposeCoplanaritySvd(const Eigen::Matrix3d& A, RelativePose* out)
{
    if (!A.allFinite())
        return 0;
    // -A = [b]x Q = U diag(1, 1, 0) V^T: b = +-U e3, Q = U W V^T or U W^T V^T (det +1).
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(-A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d U = svd.matrixU(), V = svd.matrixV();
    if (U.determinant() < 0)
        U.col(2) = -U.col(2);
    if (V.determinant() < 0)
        V.col(2) = -V.col(2);
    Eigen::Matrix3d W;
    W << 0, -1, 0, 1, 0, 0, 0, 0, 1;
    const Eigen::Matrix3d R1 = U * W * V.transpose(), R2 = U * W.transpose() * V.transpose();
    const Eigen::Vector3d b = U.col(2);
    out[0] = {R1, b};
    out[1] = {R1, -b};
    out[2] = {R2, b};
    out[3] = {R2, -b};
    return 4;
}

namespace {

// r = vec(B B^T B - B) with B = sqrt(2) A(alpha) / ||A(alpha)||, A(alpha) = sum alpha_k basis[k].
Eigen::Matrix<double, 9, 1> essentialResidual(const Eigen::Matrix3d* basis, int d,
                                              const Eigen::Vector4d& alpha, Eigen::Matrix3d& B)
{
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    for (int k = 0; k < d; ++k)
        A += alpha[k] * basis[k];
    B = A * (std::sqrt(2.0) / A.norm());
    const Eigen::Matrix3d E = B * B.transpose() * B - B;
    return Eigen::Map<const Eigen::Matrix<double, 9, 1>>(E.data());
}

/* The Jacobian of essentialResidual() at alpha (B its matrix there), analytic: with
A = sum alpha_k basis[k] and B = sqrt(2) A / ||A||, dB/dalpha_k = (sqrt(2) / ||A||) (basis[k] -
A (A : basis[k]) / ||A||^2) =: B_k, and d(B B^T B - B) = B_k B^T B + B B_k^T B + B B^T B_k - B_k.
Columns d..3 are zero. */
Eigen::Matrix<double, 9, 4> essentialJacobian(const Eigen::Matrix3d* basis, int d,
                                              const Eigen::Vector4d& alpha,
                                              const Eigen::Matrix3d& B)
{
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    for (int k = 0; k < d; ++k)
        A += alpha[k] * basis[k];
    const double n2 = A.squaredNorm(), scale = std::sqrt(2.0 / n2);
    const Eigen::Matrix3d BtB = B.transpose() * B, BBt = B * B.transpose();
    Eigen::Matrix<double, 9, 4> J = Eigen::Matrix<double, 9, 4>::Zero();
    for (int k = 0; k < d; ++k)
    {
        const Eigen::Matrix3d Bk = scale * (basis[k] - A * (A.cwiseProduct(basis[k]).sum() / n2));
        const Eigen::Matrix3d dE = Bk * BtB + B * (Bk.transpose() * B) + BBt * Bk - Bk;
        J.col(k) = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(dE.data());
    }
    return J;
}

}  // namespace

int essentialInSubspace(const Eigen::Matrix3d* basis, int d, double accept, Eigen::Matrix3d* out,
                        int capacity)
{
    if (d < 1 || d > 4)
        return 0;
    Eigen::Vector4d starts[16];
    int ns = 0;
    for (int i = 0; i < d; ++i)
        starts[ns++] = Eigen::Vector4d::Unit(i);
    for (int i = 0; i < d; ++i)
        for (int j = i + 1; j < d; ++j)
        {
            starts[ns++] = (Eigen::Vector4d::Unit(i) + Eigen::Vector4d::Unit(j)) / std::sqrt(2.0);
            starts[ns++] = (Eigen::Vector4d::Unit(i) - Eigen::Vector4d::Unit(j)) / std::sqrt(2.0);
        }
    int written = 0;
    for (int st = 0; st < ns; ++st)
    {
        // Levenberg-Marquardt on the unit sphere of alpha (essentialJacobian(); d <= 4).
        Eigen::Vector4d alpha = starts[st];
        Eigen::Matrix3d B;
        Eigen::Matrix<double, 9, 1> r = essentialResidual(basis, d, alpha, B);
        double cost = r.squaredNorm(), mu = 1e-3;
        for (int it = 0; it < 50 && cost > 1e-30; ++it)
        {
            const Eigen::Matrix<double, 9, 4> J = essentialJacobian(basis, d, alpha, B);
            Eigen::Matrix4d M = (J.transpose() * J);
            const Eigen::Vector4d g = J.transpose() * r;
            M.diagonal() *= 1.0 + mu;
            for (int k = d; k < 4; ++k)
                M(k, k) = 1.0;
            M.diagonal().array() += 1e-15;
            const Eigen::Vector4d step = M.ldlt().solve(-g);
            if (!step.allFinite())
                break;
            const Eigen::Vector4d next = (alpha + step).normalized();
            Eigen::Matrix3d Bn;
            const Eigen::Matrix<double, 9, 1> rn = essentialResidual(basis, d, next, Bn);
            if (rn.squaredNorm() < cost)
            {
                // Converged, or at a minimum of ||B B^T B - B|| above zero (noisy data: no exact
                // essential matrix in the span), where the steps only creep: a decrease below
                // 1e-9 of the cost moves B far less than the refinement that follows resolves.
                const bool converged =
                    step.norm() < 1e-13 || cost - rn.squaredNorm() <= 1e-9 * cost;
                alpha = next;
                r = rn;
                B = Bn;
                cost = rn.squaredNorm();
                mu = std::max(1e-12, 0.1 * mu);
                if (converged)
                    break;
            }
            else if ((mu *= 10.0) > 1e8 || step.norm() < 1e-12)
                break;  // no descent even for a step at rounding level
        }
        if (!(std::sqrt(cost) < accept))
            continue;
        bool duplicate = false;
        for (int k = 0; k < written && !duplicate; ++k)
            duplicate = std::min((out[k] - B).norm(), (out[k] + B).norm()) < 1e-6;
        if (!duplicate && written < capacity)
            out[written++] = B;
    }
    return written;
}

// ---- residuals -------------------------------------------------------------------------------------

double residual(const Eigen::Vector2d& x1, const Eigen::Vector2d& x2, const RelativePose& pose,
                const Eigen::Matrix3d& A, const ResidualSpec& spec)
{
    const Eigen::Vector3d u1 = ray(x1), u2 = ray(x2);
    const Eigen::Vector3d Au2 = A * u2;
    const double w = u1.dot(Au2);  // the coplanarity condition (eq. 2 / 3)
    if (spec.kind == Residual::Sampson)
    {
        const Eigen::Vector3d Atu1 = A.transpose() * u1;
        const double g = Au2.x() * Au2.x() / (spec.sx1 * spec.sx1) +
                         Au2.y() * Au2.y() / (spec.sy1 * spec.sy1) +
                         Atu1.x() * Atu1.x() / (spec.sx2 * spec.sx2) +
                         Atu1.y() * Atu1.y() / (spec.sy2 * spec.sy2);
        return g > 0.0 ? w / std::sqrt(g)
                       : (w == 0.0 ? 0.0 : std::numeric_limits<double>::infinity());
    }
    // Eq. 10: Dy = c (Y1 Z2 - Y2 Z1) / (Z1 Z2), (X, Y, Z)_1 = m u1, (X, Y, Z)_2 = n u2 = m Q u2;
    // Y1 Z2 - Y2 Z1 = u1^T A u2. A triple product within its rounding error (|A| <= 1) says the
    // rays are coplanar to working precision: no y-parallax, even for a ray on the base line or
    // in the model's XY plane (Z = 0), where the quotient is 0 / 0.
    if (std::abs(w) <= 8.0 * std::numeric_limits<double>::epsilon() * u1.norm() * u2.norm())
        return 0.0;
    double s;
    const Eigen::Vector3d mz = modelZ(pose.b, s);
    const double z1 = mz.dot(u1), z2 = mz.dot(pose.Q * u2);
    const double d = z1 * z2;
    return d != 0.0 ? spec.c * w / d : std::numeric_limits<double>::infinity();
}

double residualCost(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx, int count,
                    const RelativePose& pose, const ResidualSpec& spec)
{
    const Eigen::Matrix3d A = coplanarityMatrix(pose);
    double cost = 0.0;
    for (int k = 0; k < count; ++k)
    {
        const int i = at(idx, k);
        const double r = residual(x1[i], x2[i], pose, A, spec);
        cost += r * r;
    }
    return cost;
}

double rayleighQuotient(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx,
                        int count, const RelativePose& pose)
{
    // a^T X^T X a / a^T a = ||v||^2 / 2 for a^T a = 2 (eq. 9), v_i = u1^T A u2 (eq. 3).
    const Eigen::Matrix3d A = coplanarityMatrix(pose);
    double sum = 0.0;
    for (int k = 0; k < count; ++k)
    {
        const int i = at(idx, k);
        const double w = ray(x1[i]).dot(A * ray(x2[i]));
        sum += w * w;
    }
    return 0.5 * sum;
}

double yParallaxRms(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx, int count,
                    const RelativePose& pose, double c)
{
    if (count <= 0)
        return 0.0;
    ResidualSpec spec;
    spec.kind = Residual::YParallax;
    spec.c = c;
    return std::sqrt(residualCost(x1, x2, idx, count, pose, spec) / count);
}

// ---- rigorous relative orientation (3.(7)) -------------------------------------------------------

namespace {

struct Normal5
{
    Eigen::Matrix<double, 5, 5> JtJ;
    Eigen::Matrix<double, 5, 1> Jtr;
};

// Cost, and optionally the normal equations, of the residuals over the selected points; the
// parameters are (w, beta): Q exp([w]x), b + beta1 t1 + beta2 t2.
double accumulate(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx, int count,
                  const ResidualSpec& spec, const RelativePose& pose, Normal5* ne)
{
    if (!ne)
        return residualCost(x1, x2, idx, count, pose, spec);
    const Eigen::Matrix3d A = coplanarityMatrix(pose);
    ne->JtJ.setZero();
    ne->Jtr.setZero();
    Eigen::Vector3d t[2];
    tangentBasis(pose.b, t[0], t[1]);
    // dA / dw_k = -[b]x Q [e_k]x; dA / dbeta_j = -[t_j]x Q.
    Eigen::Matrix3d dA[5];
    const Eigen::Matrix3d SbQ = skew(pose.b) * pose.Q;
    for (int k = 0; k < 3; ++k)
        dA[k] = -SbQ * skew(Eigen::Vector3d::Unit(k));
    for (int j = 0; j < 2; ++j)
        dA[3 + j] = -skew(t[j]) * pose.Q;
    // Y-parallax only: the model Z axis and its derivatives along the tangents.
    double s = 1.0;
    const Eigen::Vector3d mz = modelZ(pose.b, s);
    Eigen::Vector3d dmz[2];
    if (spec.kind == Residual::YParallax)
    {
        const Eigen::Vector3d& b = pose.b;
        const double s3 = s * s * s;
        for (int j = 0; j < 2; ++j)
        {
            const double t3 = t[j].z();
            dmz[j] = (-t3 * b - b.z() * t[j]) / s +
                     (b.z() * t3 / s3) * (Eigen::Vector3d::UnitZ() - b.z() * b);
        }
    }
    double cost = 0.0;
    Eigen::Matrix<double, 5, 1> J;
    for (int k = 0; k < count; ++k)
    {
        const int i = at(idx, k);
        const Eigen::Vector3d u1 = ray(x1[i]), u2 = ray(x2[i]);
        const Eigen::Vector3d Au2 = A * u2;
        const double w = u1.dot(Au2);
        double r;
        if (spec.kind == Residual::Sampson)
        {
            const Eigen::Vector3d Atu1 = A.transpose() * u1;
            const double i1 = 1.0 / (spec.sx1 * spec.sx1), i2 = 1.0 / (spec.sy1 * spec.sy1),
                         i3 = 1.0 / (spec.sx2 * spec.sx2), i4 = 1.0 / (spec.sy2 * spec.sy2);
            const double g = Au2.x() * Au2.x() * i1 + Au2.y() * Au2.y() * i2 +
                             Atu1.x() * Atu1.x() * i3 + Atu1.y() * Atu1.y() * i4;
            if (!(g > 0.0))
                continue;
            const double ig = 1.0 / std::sqrt(g);
            r = w * ig;
            for (int p = 0; p < 5; ++p)
            {
                const Eigen::Vector3d dAu2 = dA[p] * u2, dAtu1 = dA[p].transpose() * u1;
                const double dw = u1.dot(dAu2);
                const double dg = 2.0 * (Au2.x() * dAu2.x() * i1 + Au2.y() * dAu2.y() * i2 +
                                         Atu1.x() * dAtu1.x() * i3 + Atu1.y() * dAtu1.y() * i4);
                J[p] = dw * ig - 0.5 * r * dg / g;
            }
        }
        else
        {
            const Eigen::Vector3d v = pose.Q * u2;
            const double z1 = mz.dot(u1), z2 = mz.dot(v);
            const double d = z1 * z2;
            if (!(std::abs(d) > 0.0))
                continue;
            r = spec.c * w / d;
            for (int p = 0; p < 5; ++p)
            {
                const double dw = u1.dot(dA[p] * u2);
                double dz1 = 0.0, dz2;
                if (p < 3)  // dv = Q (e_p x u2)
                    dz2 = mz.dot(pose.Q * Eigen::Vector3d::Unit(p).cross(u2));
                else
                {
                    dz1 = dmz[p - 3].dot(u1);
                    dz2 = dmz[p - 3].dot(v);
                }
                J[p] = spec.c * dw / d - r * (dz1 / z1 + dz2 / z2);
            }
        }
        cost += r * r;
        ne->JtJ.noalias() += J * J.transpose();
        ne->Jtr.noalias() += J * r;
    }
    return cost;
}

RelativePose applyStep(const RelativePose& pose, const Eigen::Matrix<double, 5, 1>& step)
{
    Eigen::Vector3d t1, t2;
    tangentBasis(pose.b, t1, t2);
    RelativePose next;
    next.Q = pose.Q * rotationFromVector(step.head<3>());
    next.b = (pose.b + step[3] * t1 + step[4] * t2).normalized();
    return next;
}

}  // namespace

double refinePose(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx, int count,
                  const ResidualSpec& spec, int maxIterations, RelativePose& pose, int* iterations)
{
    Normal5 ne;
    double cost = accumulate(x1, x2, idx, count, spec, pose, &ne);
    int it = 0;
    if (count < 5 || !std::isfinite(cost))
    {
        if (iterations)
            *iterations = 0;
        return cost;
    }
    double lambda = 1e-4;
    for (; it < maxIterations && cost > 0.0; ++it)
    {
        Eigen::Matrix<double, 5, 5> M = ne.JtJ;
        M.diagonal() *= 1.0 + lambda;
        M.diagonal().array() += 1e-15 * (ne.JtJ.diagonal().maxCoeff() + 1e-300);
        const Eigen::Matrix<double, 5, 1> step = M.ldlt().solve(-ne.Jtr);
        if (!step.allFinite())
            break;
        const RelativePose next = applyStep(pose, step);
        const double nextCost = accumulate(x1, x2, idx, count, spec, next, nullptr);
        if (nextCost < cost)
        {
            const bool converged = cost - nextCost <= 1e-14 * cost || step.norm() < 1e-15;
            pose = next;
            cost = nextCost;
            lambda = std::max(1e-9, 0.1 * lambda);
            if (converged)
            {
                ++it;
                break;
            }
            cost = accumulate(x1, x2, idx, count, spec, pose, &ne);
        }
        else
        {
            // A rejected step below 1e-12 (radians, unit base) is rounding at the minimum: the
            // larger damping that follows would only shorten it, and the pose stays as it is.
            lambda *= 10.0;
            if (lambda > 1e8 || step.norm() < 1e-12)
                break;
        }
    }
    if (iterations)
        *iterations = it;
    return cost;
}

// ---- cheirality and the base sign ---------------------------------------------------------------

bool triangulate(const Eigen::Vector2d& x1, const Eigen::Vector2d& x2, const RelativePose& pose,
                 double& lambda1, double& lambda2)
{
    // lambda1 u1 - lambda2 v = b in the least-squares sense (v = Q u2), the normal equations
    // [a -c; -c d] (l1, l2) = (e, f).
    const Eigen::Vector3d u1 = ray(x1), v = pose.Q * ray(x2);
    const double a = u1.squaredNorm(), c = u1.dot(v), d = v.squaredNorm();
    const double e = u1.dot(pose.b), f = -v.dot(pose.b);
    const double det = a * d - c * c;
    if (!(det > 1e-15 * a * d))
        return false;
    lambda1 = (e * d + c * f) / det;
    lambda2 = (a * f + c * e) / det;
    return true;
}

int pointsInFront(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx, int count,
                  const RelativePose& pose)
{
    int front = 0;
    for (int k = 0; k < count; ++k)
    {
        const int i = at(idx, k);
        double l1, l2;
        if (triangulate(x1[i], x2[i], pose, l1, l2) && l1 > 0.0 && l2 > 0.0)
            ++front;
    }
    return front;
}

int resolveCheirality(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx,
                      int count, RelativePose& pose)
{
    // The twisted pair turns the right camera by pi about the base: R_b(pi) = 2 b b^T - I.
    const Eigen::Matrix3d twist = 2.0 * pose.b * pose.b.transpose() - Eigen::Matrix3d::Identity();
    const RelativePose variants[2] = {pose, {twist * pose.Q, pose.b}};
    int best = -1, bestCount = -1;
    for (int v = 0; v < 2; ++v)
    {
        int front = 0, back = 0;  // in front of both cameras for +b / for -b (both depths flip)
        for (int k = 0; k < count; ++k)
        {
            const int i = at(idx, k);
            double l1, l2;
            if (!triangulate(x1[i], x2[i], variants[v], l1, l2))
                continue;
            if (l1 > 0.0 && l2 > 0.0)
                ++front;
            else if (l1 < 0.0 && l2 < 0.0)
                ++back;
        }
        if (front > bestCount)
        {
            bestCount = front;
            best = 2 * v;
        }
        if (back > bestCount)
        {
            bestCount = back;
            best = 2 * v + 1;
        }
    }
    pose.Q = variants[best / 2].Q;
    if (best & 1)
        pose.b = -pose.b;  // B < 0 -> Rz(pi) of the model: B = +1 again
    return bestCount;
}

void baseSignFromModelZ(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx,
                        int count, RelativePose& pose)
{
    Eigen::Matrix3d m, n;
    modelRotations(pose, m, n);
    int negative = 0, positive = 0;
    for (int k = 0; k < count; ++k)
    {
        const int i = at(idx, k);
        double l1, l2;
        if (!triangulate(x1[i], x2[i], pose, l1, l2))
            continue;
        // Model point (midpoint of the two rays, B = +1): Z = (l1 (m u1)_z + l2 (n u2)_z) / 2.
        const double Z = 0.5 * (l1 * m.row(2).dot(ray(x1[i])) + l2 * n.row(2).dot(ray(x2[i])));
        if (Z < 0.0)
            ++negative;
        else if (Z > 0.0)
            ++positive;
    }
    if (positive > negative)  // "Z_p positive: B negative"
        pose.b = -pose.b;
}

double rotationOnlyRms(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx,
                       int count)
{
    if (count <= 0)
        return 0.0;
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for (int k = 0; k < count; ++k)
    {
        const int i = at(idx, k);
        M.noalias() += ray(x1[i]).normalized() * ray(x2[i]).normalized().transpose();
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
    const Eigen::Matrix3d Q = svd.matrixU() * D * svd.matrixV().transpose();
    double sum = 0.0;
    for (int k = 0; k < count; ++k)
    {
        const int i = at(idx, k);
        const Eigen::Vector3d a = ray(x1[i]), b = Q * ray(x2[i]);
        const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
        sum += angle * angle;
    }
    return std::sqrt(sum / count);
}

// ---- the whole method -----------------------------------------------------------------------------

namespace {

// Distance of two coplanarity matrices, up to sign when `upToSign`.
double matrixDistance(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B, bool upToSign)
{
    const double d = (A - B).norm();
    return upToSign ? std::min(d, (A + B).norm()) : d;
}

bool samePose(const RelativePose& a, const RelativePose& b)
{
    return (a.Q - b.Q).norm() < 1e-6 && (a.b - b.b).norm() < 1e-6;
}

// The solution (index into sols) whose basin holds the approximation `pose`: after the
// cheirality choice of its four poses it lies within 0.02 (about 1 degree, in Q and b) of that
// solution, where the refinement (3.(7)) converges to the solution itself; -1 for none.
int convergedNear(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, int count,
                  RelativePose pose, const std::vector<Solution>& sols)
{
    if (sols.empty())
        return -1;
    resolveCheirality(x1, x2, nullptr, count, pose);
    for (size_t j = 0; j < sols.size(); ++j)
        if ((sols[j].pose.Q - pose.Q).norm() < 0.02 && (sols[j].pose.b - pose.b).norm() < 0.02)
            return static_cast<int>(j);
    return -1;
}

/* The refinement of one approximation (3.(7)), or its cost when options.refine is off. With
`probe` (the RANSAC model among the approximations, refined first) an approximation first gets
kProbeIterations; one whose cost is then still above kProbeFactor times the best solution's is
taken as converging elsewhere, to a worse minimum that cannot be the answer, and is dropped
(+inf) without the remaining iterations. */
constexpr int kProbeIterations = 5;
constexpr double kProbeFactor = 4.0;

double refineApproximation(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, int count,
                           const PipelineOptions& options, bool probe,
                           const std::vector<Solution>& sols, RelativePose& pose, int& iterations)
{
    if (!options.refine)
        return residualCost(x1, x2, nullptr, count, pose, options.residual);
    double best = std::numeric_limits<double>::infinity();
    for (const Solution& s : sols)
        best = std::min(best, s.cost);
    const int first = std::min(options.maxIterations, kProbeIterations);
    if (!probe || !(best < std::numeric_limits<double>::infinity()) ||
        first == options.maxIterations)
        return refinePose(x1, x2, nullptr, count, options.residual, options.maxIterations, pose,
                          &iterations);
    double cost = refinePose(x1, x2, nullptr, count, options.residual, first, pose, &iterations);
    if (cost > kProbeFactor * best)
        return std::numeric_limits<double>::infinity();
    if (iterations < first)
        return cost;  // converged
    int more = 0;
    cost = refinePose(x1, x2, nullptr, count, options.residual, options.maxIterations - first, pose,
                      &more);
    iterations += more;
    return cost;
}

// The candidate eigenvectors (always the smallest) and their distinct approximations.
struct Candidate
{
    RelativePose pose;
    Eigen::Matrix3d A;
    RelativeAngles angles;
    int eigenIndex;
    unsigned sources;
};

// Every candidate eigenvector (lambda < Th; the smallest always) is decomposed (eqs. 15-23) and
// its distinct approximations are appended to `out` (duplicates up to sign of A merged, for the
// Cheirality selection; exact duplicates only for the paper's). @return the candidate count.
template <class Sink>
int collectCandidates(const LinearSolution& lin, double threshold, const PipelineOptions& options,
                      Sink& out)
{
    const bool upToSign = options.selection == Selection::Cheirality;
    auto add = [&](const RelativePose& pose, const RelativeAngles& angles, int k) {
        const Eigen::Matrix3d A = coplanarityMatrix(pose);
        for (Candidate& c : out)
            if (matrixDistance(c.A, A, upToSign) < 1e-6)
            {
                c.sources |= 1u << k;
                return;
            }
        out.push_back(Candidate{pose, A, angles, k, 1u << k});
    };
    int candidates = 0;
    for (int k = 0; k < 9; ++k)
    {
        if (k > 0 && !(lin.lambda[k] < threshold))
            break;
        ++candidates;
        const Eigen::Matrix3d A = matrixOf(lin.a[k]);
        RelativeAngles angles[kMaxDecompositions];
        const int nd = decomposeCoplanarity(A, options.tolerance, angles, kMaxDecompositions);
        for (int j = 0; j < nd; ++j)
            add(poseFromAngles(angles[j]), angles[j], k);
        if (nd == 0 && !(A.row(2).norm() > 1e-3))
        {
            // Eq. 16 is singular (base along the left optical axis): the SVD decomposition.
            RelativePose poses[4];
            if (decomposeCoplanaritySvd(A, poses) > 0)
                add(poses[0], anglesFromPose(poses[0]), k);
        }
    }
    return candidates;
}

// A fixed-capacity list for the minimal solver (no allocation in the RANSAC loop).
struct CandidateArray
{
    static constexpr int kCapacity = 32;
    Candidate items[kCapacity];
    int size = 0;
    Candidate* begin() { return items; }
    Candidate* end() { return items + size; }
    void push_back(const Candidate& c)
    {
        if (size < kCapacity)
            items[size++] = c;
    }
};

// Approximations from the essential matrices of the near-null eigenvector span (rank-deficient
// eight-point system): decomposed by eqs. 15-23 as the single eigenvectors are.
template <class Sink>
void collectSubspace(const LinearSolution& lin, int d, const PipelineOptions& options, Sink& out)
{
    Eigen::Matrix3d basis[4], found[16];
    for (int k = 0; k < d; ++k)
        basis[k] = matrixOf(lin.a[k]);
    const int nf = essentialInSubspace(basis, d, 0.1, found, 16);
    const bool upToSign = options.selection == Selection::Cheirality;
    const unsigned mask = (1u << d) - 1u;
    for (int f = 0; f < nf; ++f)
    {
        RelativeAngles angles[kMaxDecompositions];
        const int nd =
            decomposeCoplanarity(found[f], options.tolerance, angles, kMaxDecompositions);
        for (int j = 0; j < nd; ++j)
        {
            const RelativePose pose = poseFromAngles(angles[j]);
            const Eigen::Matrix3d A = coplanarityMatrix(pose);
            bool duplicate = false;
            for (Candidate& c : out)
                if (matrixDistance(c.A, A, upToSign) < 1e-6)
                {
                    duplicate = true;
                    break;
                }
            if (!duplicate)
                out.push_back(Candidate{pose, A, angles[j], -1, mask});
        }
    }
}

}  // namespace

int nearNullCount(const LinearSolution& lin, double yParallax, int count, int cap)
{
    const double bound =
        std::max(eigenvalueThreshold(yParallax, count) * (1.0 + 1e-12), 1e-20 * lin.lambda[8]);
    int k = 0;
    while (k < cap && k < 9 && lin.lambda[k] <= bound)
        ++k;
    return k;
}

bool solveRelativeOrientation(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, int count,
                              const PipelineOptions& options, PipelineResult& result,
                              const RelativePose* extra, int extraCount)
{
    result = PipelineResult();
    if (!solveLinear(x1, x2, nullptr, count, options.linear, result.linear))
        return false;
    result.threshold = eigenvalueThreshold(options.yParallaxThreshold, count);
    std::vector<Candidate> candidates;
    result.candidates = collectCandidates(result.linear, result.threshold, options, candidates);
    for (int k = 0; k < extraCount; ++k)
        candidates.push_back(
            Candidate{extra[k], coplanarityMatrix(extra[k]), anglesFromPose(extra[k]), -2, 0u});
    // Given poses (a RANSAC model, refined on these points) first: the approximations that then
    // fall in their basin need no refinement of their own (convergedNear).
    std::rotate(candidates.begin(), candidates.end() - extraCount, candidates.end());

    std::vector<Solution>& sols = result.solutions;
    // Refinement, selection and merging of candidates[first..).
    auto process = [&](size_t first) {
        for (size_t ci = first; ci < candidates.size(); ++ci)
        {
            const Candidate& cand = candidates[ci];
            Approximation approx;
            approx.angles = cand.angles;
            approx.eigenIndex = cand.eigenIndex;
            const int near = extraCount > 0 && options.refine && cand.eigenIndex != -2
                                 ? convergedNear(x1, x2, count, cand.pose, sols)
                                 : -1;
            if (near >= 0)
            {
                Solution& s = sols[near];
                s.sources |= cand.sources;
                if (s.eigenIndex < 0 || (cand.eigenIndex >= 0 && cand.eigenIndex < s.eigenIndex))
                    s.eigenIndex = cand.eigenIndex;
                approx.solution = near;
                result.approximations.push_back(approx);
                continue;
            }
            RelativePose pose = cand.pose;
            int iterations = 0;
            const bool probe = extraCount > 0 && options.selection == Selection::Cheirality;
            const double cost =
                refineApproximation(x1, x2, count, options, probe, sols, pose, iterations);
            int inFront = 0;
            if (options.selection == Selection::Cheirality)
            {
                inFront = resolveCheirality(x1, x2, nullptr, count, pose);
                if (2 * inFront <= count || !std::isfinite(cost))
                {
                    result.approximations.push_back(approx);
                    continue;  // no majority in front of both cameras for any of the four
                }
            }
            else
            {
                baseSignFromModelZ(x1, x2, nullptr, count, pose);
                inFront = pointsInFront(x1, x2, nullptr, count, pose);
            }
            int found = -1;
            for (size_t j = 0; j < sols.size() && found < 0; ++j)
                if (samePose(sols[j].pose, pose))
                    found = static_cast<int>(j);
            if (found < 0)
            {
                Solution s;
                s.pose = pose;
                s.approximation = cand.angles;
                s.cost = cost;
                s.eigenIndex = cand.eigenIndex;
                s.sources = cand.sources;
                s.inFront = inFront;
                s.iterations = iterations;
                sols.push_back(s);
                found = static_cast<int>(sols.size()) - 1;
            }
            else
            {
                Solution& s = sols[found];
                s.sources |= cand.sources;
                if (s.eigenIndex < 0 || (cand.eigenIndex >= 0 && cand.eigenIndex < s.eigenIndex))
                    s.eigenIndex = cand.eigenIndex;
                if (cost < s.cost)
                {
                    s.pose = pose;
                    s.cost = cost;
                    s.inFront = inFront;
                }
            }
            approx.solution = found;
            result.approximations.push_back(approx);
        }
    };
    process(0);

    // A rank-deficient eight-point system (several eigenvalues at the noise level of the best
    // solution so far, or of Th without one): its single eigenvectors are arbitrary mixtures of the
    // solutions, so the span is searched for matrices that satisfy eq. 5's internal constraints.
    double best = std::numeric_limits<double>::infinity();
    const Solution* bestSol = nullptr;
    for (const Solution& s : sols)
        if (s.cost < best)
        {
            best = s.cost;
            bestSol = &s;
        }
    const int d =
        bestSol ? nearNullCount(result.linear,
                                2.0 * yParallaxRms(x1, x2, nullptr, count, bestSol->pose, 1.0),
                                count, 4)
                : std::min(4, result.candidates);
    if (d >= 2)
    {
        const size_t first = candidates.size();
        collectSubspace(result.linear, d, options, candidates);
        process(first);
    }

    // Best first; remap the approximations' solution indices.
    std::vector<int> order(sols.size());
    for (size_t j = 0; j < order.size(); ++j)
        order[j] = static_cast<int>(j);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return sols[a].cost < sols[b].cost; });
    std::vector<int> rank(sols.size());
    std::vector<Solution> sorted;
    sorted.reserve(sols.size());
    for (size_t j = 0; j < order.size(); ++j)
    {
        rank[order[j]] = static_cast<int>(j);
        sorted.push_back(sols[order[j]]);
    }
    sols.swap(sorted);
    for (Approximation& a : result.approximations)
        if (a.solution >= 0)
            a.solution = rank[a.solution];
    for (Solution& s : sols)
    {
        s.angles = anglesFromPose(s.pose);
        s.rms = std::sqrt(s.cost / count);
        s.yParallaxRms = yParallaxRms(x1, x2, nullptr, count, s.pose, options.residual.c);
    }
    // Equally good fits (the planar ambiguity): the smallest y-parallax first.
    if (options.selection == Selection::Cheirality && options.ambiguityWindow > 0.0 &&
        sols.size() > 1)
    {
        const double window =
            1.0 + options.ambiguityWindow * std::sqrt(2.0 / std::max(1, count - 5));
        size_t pick = 0;
        for (size_t j = 1; j < sols.size() && sols[j].cost <= window * sols[0].cost; ++j)
            if (sols[j].yParallaxRms < sols[pick].yParallaxRms)
                pick = j;
        if (pick > 0)
        {
            std::rotate(sols.begin(), sols.begin() + static_cast<std::ptrdiff_t>(pick),
                        sols.begin() + static_cast<std::ptrdiff_t>(pick) + 1);
            for (Approximation& a : result.approximations)
                if (a.solution >= 0)
                    a.solution =
                        a.solution == static_cast<int>(pick)
                            ? 0
                            : (a.solution < static_cast<int>(pick) ? a.solution + 1 : a.solution);
        }
    }
    return true;
}

int solveSample(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* sample,
                int sampleSize, const PipelineOptions& options, RelativePose* out, int capacity)
{
    const double threshold = eigenvalueThreshold(options.yParallaxThreshold, sampleSize);
    LinearSolution lin;
    // Eight points and the SVD form: the lean null vector, unless a second eigenvalue lies under
    // Th (then the SVD gives all nine, and their span is searched below).
    const int lean =
        sampleSize == 8 && options.linear.svd
            ? solveLinearMinimal(x1, x2, sample, options.linear.hartley, threshold, lin.a[0])
            : 0;
    if (lean < 0)
        return 0;
    if (lean == 1)
    {
        lin.lambda[0] = 0.0;  // the null vector; every other eigenvalue is above Th
        for (int k = 1; k < 9; ++k)
            lin.lambda[k] = std::numeric_limits<double>::infinity();
    }
    else if (!solveLinear(x1, x2, sample, sampleSize, options.linear, lin))
        return 0;
    CandidateArray cands;
    const int nc = collectCandidates(lin, threshold, options, cands);
    if (nc >= 2)  // several eigenvectors at the noise level: a (near-)planar sample
        collectSubspace(lin, std::min(nc, 4), options, cands);
    else if (cands.size > 1)
    {
        // One eigenvector: its angle sets (eqs. 15-23) approximate one coplanarity matrix, and
        // only the one that fits the sample best is refined (the others nearly always converge
        // to the same pose or to a worse one: refinement only for the model that can win).
        int best = 0;
        double bestCost = std::numeric_limits<double>::infinity();
        for (int j = 0; j < cands.size; ++j)
        {
            const double c =
                residualCost(x1, x2, sample, sampleSize, cands.items[j].pose, options.residual);
            if (c < bestCost)
            {
                bestCost = c;
                best = j;
            }
        }
        cands.items[0] = cands.items[best];
        cands.size = 1;
    }
    int written = 0;
    for (int j = 0; j < cands.size && written < capacity; ++j)
    {
        RelativePose pose = cands.items[j].pose;
        if (options.sampleIterations > 0)
            refinePose(x1, x2, sample, sampleSize, options.residual, options.sampleIterations,
                       pose);
        const int inFront = resolveCheirality(x1, x2, sample, sampleSize, pose);
        if (2 * inFront <= sampleSize)
            continue;
        bool duplicate = false;
        for (int k = 0; k < written && !duplicate; ++k)
            duplicate = samePose(out[k], pose);
        if (!duplicate)
            out[written++] = pose;
    }
    return written;
}

}  // namespace core
}  // namespace resection
}  // namespace cv
