// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The linear step of Hattori & Seki (1993), section 3.(1)-(2): the coplanarity system X a = 0 of
// eqs. 3 and 6, its eigenvectors (eq. 9) by the SVD of X, the lean eight-point null vector of the
// RANSAC samples and the near-null count under the threshold of eq. 12.
#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>

#include "relative_orientation_core.hpp"
#include "relative_orientation_rays.hpp"

namespace cv {
namespace resection {
namespace core {

using ro::at;
using ro::matrixOf;

namespace {

using Matrix9 = Eigen::Matrix<double, 9, 9>;
using Vector9 = Eigen::Matrix<double, 9, 1>;

// Hartley normalisation of one image: x' = s (x - mu), centroid 0, mean distance sqrt(2).
struct Normalisation
{
    Eigen::Vector2d mu = Eigen::Vector2d::Zero();
    double s = 1.0;
    //! T of u' = T u on the rays u = (x, y, -1) (the third coordinate is -1).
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

// The rows of X (eq. 3 with c = 1) of the correspondences idx[0..count), in the frame of the
// normalisations n1, n2 (identities without Hartley's).
struct CoplanaritySystem
{
    const Eigen::Vector2d *x1, *x2;
    const int* idx;
    int count;
    Normalisation n1, n2;

    void row(int k, double* r) const
    {
        const int i = at(idx, k);
        coplanarityRow(n1.s * (x1[i] - n1.mu), n2.s * (x2[i] - n2.mu), r);
    }
};

// Eq. 9 as printed: the eigenvectors V and eigenvalues sigma2 of X^T X, accumulated row by row.
bool eigenOfNormalMatrix(const CoplanaritySystem& X, Matrix9& V, Vector9& sigma2)
{
    Matrix9 M = Matrix9::Zero();
    Vector9 r;
    for (int k = 0; k < X.count; ++k)
    {
        X.row(k, r.data());
        M.selfadjointView<Eigen::Lower>().rankUpdate(r);
    }
    if (!M.allFinite())
        return false;
    const Eigen::SelfAdjointEigenSolver<Matrix9> es(M.selfadjointView<Eigen::Lower>());
    if (es.info() != Eigen::Success)
        return false;
    V = es.eigenvectors();
    sigma2 = es.eigenvalues().cwiseMax(0.0);
    return true;
}

// The 9 x 9 triangle R of X = Q R (the same singular values and right singular vectors as X): X
// itself, zero-padded, for count <= 9, else a Householder QR in place.
Matrix9 triangleOf(const CoplanaritySystem& X)
{
    Matrix9 R;
    if (X.count <= 9)
    {
        R.setZero();
        Vector9 r;
        for (int k = 0; k < X.count; ++k)
        {
            X.row(k, r.data());
            R.row(k) = r.transpose();
        }
        return R;
    }
    using Rows = Eigen::Matrix<double, Eigen::Dynamic, 9, Eigen::RowMajor>;
    Rows rows(X.count, 9);
    for (int k = 0; k < X.count; ++k)
        X.row(k, rows.row(k).data());
    Eigen::HouseholderQR<Eigen::Ref<Rows>> qr(rows);
    R = rows.topRows<9>().triangularView<Eigen::Upper>();
    return R;
}

// One sweep of the one-sided (Hestenes) Jacobi SVD: plane rotations that make every pair of
// columns of W orthogonal, applied to V too. @return false when no pair needed one.
bool jacobiSweep(Matrix9& W, Matrix9& V)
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
            const double t =
                (zeta >= 0.0 ? 1.0 : -1.0) / (std::abs(zeta) + std::sqrt(1.0 + zeta * zeta));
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
    return rotated;
}

// The SVD of X: the right singular vectors V and the squared singular values sigma2 of its
// triangle R. eig(R^T R) squares the condition number, so it only gives the starting rotation V0
// of a one-sided Jacobi SVD of R V0, whose sweeps orthogonalise the columns of W = R V to working
// precision (1-2 sweeps from V0 instead of 7 from I).
bool singularVectorsOf(const CoplanaritySystem& X, Matrix9& V, Vector9& sigma2)
{
    const Matrix9 R = triangleOf(X);
    if (!R.allFinite())
        return false;
    const Eigen::SelfAdjointEigenSolver<Matrix9> es(R.transpose() * R);
    if (es.info() != Eigen::Success)
        return false;
    V = es.eigenvectors();
    Matrix9 W = R * V;
    for (int sweep = 0; sweep < 30; ++sweep)
        if (!jacobiSweep(W, V))
            break;
    for (int k = 0; k < 9; ++k)
        sigma2[k] = W.col(k).squaredNorm();
    return true;
}

// Back to the caller's rays: A = T1^T A' T2, scaled to ||A||^2 = 2; then v = X a has
// ||v||^2 = kappa^2 sigma^2 with kappa = sqrt(2) / ||T1^T A' T2|| (A' of unit norm). Sorted by
// lambda, ascending. @return false for a zero or non-finite A.
bool toCallerRays(const CoplanaritySystem& X, const Matrix9& V, const Vector9& sigma2,
                  LinearSolution& out)
{
    const Eigen::Matrix3d T1 = X.n1.matrix(), T2 = X.n2.matrix();
    CoplanarityVector a[9];
    double lambda[9];
    int order[9];
    for (int k = 0; k < 9; ++k)
    {
        const Vector9 v = V.col(k);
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

}  // namespace

bool solveLinear(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx, int count,
                 const LinearOptions& options, LinearSolution& out)
{
    if (count < 8)
        return false;
    // Hartley normalisation: x' = s (x - mu) per image, i.e. u' = T u on the rays u = (x, y, -1)
    // with T = [[s, 0, s mu_x], [0, s, s mu_y], [0, 0, 1]] (the third coordinate is -1).
    CoplanaritySystem X{x1, x2, idx, count, Normalisation(), Normalisation()};
    if (options.hartley)
    {
        X.n1 = hartleyOf(x1, idx, count);
        X.n2 = hartleyOf(x2, idx, count);
    }
    Matrix9 V;
    Vector9 sigma2;  // eigenvalues of X'^T X', in the order of V's columns
    const bool solved =
        options.svd ? singularVectorsOf(X, V, sigma2) : eigenOfNormalMatrix(X, V, sigma2);
    return solved && toCallerRays(X, V, sigma2, out);
}

bool eigenvaluesOfNormalMatrix(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx,
                               int count, double out[9])
{
    if (count < 8)
        return false;
    const CoplanaritySystem X{x1, x2, idx, count, Normalisation(), Normalisation()};
    Matrix9 V;
    Vector9 sigma2;
    if (!singularVectorsOf(X, V, sigma2) || !sigma2.allFinite())
        return false;
    std::sort(sigma2.data(), sigma2.data() + 9);
    for (int k = 0; k < 9; ++k)
        out[k] = sigma2[k];
    return true;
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

// w <- H_j w for the Householder reflection H_j = I - beta v v^T, v = (0, .., 0, 1, v[j+1..8]).
inline void reflect(const double* v, double beta, int j, double* w)
{
    double dot = w[j];
    for (int i = j + 1; i < 9; ++i)
        dot += v[i] * w[i];
    dot *= beta;
    w[j] -= dot;
    for (int i = j + 1; i < 9; ++i)
        w[i] -= dot * v[i];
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
            reflect(v, beta[j], j, X[c]);
    }
    for (int i = 0; i < 9; ++i)
        out[i] = i == 8 ? 1.0 : 0.0;
    for (int j = 7; j >= 0; --j)
        reflect(X[j], beta[j], j, out);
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

int nearNullCount(const LinearSolution& lin, double yParallax, int count, int cap)
{
    const double bound =
        std::max(eigenvalueThreshold(yParallax, count) * (1.0 + 1e-12), 1e-20 * lin.lambda[8]);
    int k = 0;
    while (k < cap && k < 9 && lin.lambda[k] <= bound)
        ++k;
    return k;
}

}  // namespace core
}  // namespace resection
}  // namespace cv
