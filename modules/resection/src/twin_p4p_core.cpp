// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Grafarend & Shan (1997), "Closed form solution to the twin P4P or the combined three dimensional
// resection-intersection problem in terms of Moebius barycentric coordinates", J. Geodesy 71.
// Equation and box numbers refer to that paper; the corrected system is derived in doc/twin_p4p.md.
#include "twin_p4p_core.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <vector>

#include "least_squares.hpp"
#include "p3p_core.hpp"

namespace cv {
namespace resection {
namespace core {

namespace {

constexpr double kRegularShape = 0.81649658092772603273;  // sqrt(2/3)

// 4x4 determinant of [B; 1 1 1 1] with column i replaced by (v; h) (Box 1.1, eqs. 1.8-1.12).
double replacedDeterminant(const Matrix34d& Y, int i, const Eigen::Vector3d& v, double h)
{
    Eigen::Matrix4d M;
    M.topRows<3>() = Y;
    M.row(3).setOnes();
    M.col(i) << v, h;
    return M.determinant();
}

// Least squares for x1 u + x2 v = y (two columns, any number of rows; exact for a consistent
// 2x2 system), by Gram-Schmidt on the unit columns. rcond = tan(theta / 2) with theta the angle
// between u and v: the ratio of the singular values of [u/|u|, v/|v|]. A (numerically) rank-one
// system gets the minimum-norm solution in the column-scaled unknowns and rcond 0.
template <int N>
void solveTwoColumns(const Eigen::Matrix<double, N, 1>& u, const Eigen::Matrix<double, N, 1>& v,
                     const Eigen::Matrix<double, N, 1>& y, double& x1, double& x2, double& rcond)
{
    const double nu = u.norm(), nv = v.norm();
    x1 = x2 = 0.0;
    rcond = 0.0;
    if (!(nu > 0.0) || !(nv > 0.0) || !std::isfinite(nu) || !std::isfinite(nv))
    {
        if (nu > 0.0 && std::isfinite(nu))
            x1 = u.dot(y) / (nu * nu);
        else if (nv > 0.0 && std::isfinite(nv))
            x2 = v.dot(y) / (nv * nv);
        return;
    }
    const Eigen::Matrix<double, N, 1> uh = u / nu, vh = v / nv;
    const double c = uh.dot(vh);
    const Eigen::Matrix<double, N, 1> p = vh - c * uh;  // v's part orthogonal to u
    const double sin = p.norm();
    if (sin > 1e-12)
    {
        const double z2 = p.dot(y) / (sin * sin);
        const double z1 = uh.dot(y) - c * z2;
        x1 = z1 / nu;
        x2 = z2 / nv;
        rcond = sin / (1.0 + std::abs(c));
        return;
    }
    // Rank one: [uh, vh] ~ uh [1, sign c]; minimum norm z = (uh . y) / 2 (1, sign c).
    const double z = 0.5 * uh.dot(y);
    x1 = z / nu;
    x2 = (c >= 0.0 ? z : -z) / nv;
}

// ---- step one: distances from the cosine law (Grunert) ------------------------------------------

// The six cosine-law equations of four rays: D_i^2 + D_j^2 - 2 D_i D_j cos(theta_ij) = L_ij^2,
// each divided by 2 D_i D_j sin(theta_ij) so that its residual is the angle error (to first order).
struct CosineLaw4
{
    double c[4][4], s[4][4], L2[4][4];

    CosineLaw4(const Matrix34d& X, const Matrix34d& u)
    {
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
            {
                c[i][j] = u.col(i).dot(u.col(j));
                s[i][j] = std::max(u.col(i).cross(u.col(j)).norm(), 1e-6);
                L2[i][j] = (X.col(i) - X.col(j)).squaredNorm();
            }
    }

    double residual(const double* D, int i, int j) const
    {
        const double f = D[i] * D[i] + D[j] * D[j] - 2.0 * D[i] * D[j] * c[i][j] - L2[i][j];
        return f / (2.0 * D[i] * D[j] * s[i][j]);
    }

    // Sum of squared residuals of the six pairs (i, j), i < j.
    double cost(const double* D) const
    {
        double sum = 0.0;
        for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j)
            {
                const double r = residual(D, i, j);
                sum += r * r;
            }
        return sum;
    }

    // Sum of squared residuals of the three pairs that involve point m.
    double pointCost(const double* D, int m) const
    {
        double sum = 0.0;
        for (int j = 0; j < 4; ++j)
            if (j != m)
            {
                const double r = residual(D, std::min(m, j), std::max(m, j));
                sum += r * r;
            }
        return sum;
    }

    // Distance to point m from the three others: each equation (m, j) is a quadratic in D_m;
    // of its roots the one that best satisfies all three is kept, then refined (Gauss-Newton).
    double complete(double* D, int m) const
    {
        double best = HUGE_VAL, bestD = -1.0;
        for (int j = 0; j < 4; ++j)
        {
            if (j == m)
                continue;
            const double b = c[m][j] * D[j];
            const double disc = b * b - (D[j] * D[j] - L2[m][j]);
            const double root = std::sqrt(std::max(0.0, disc));
            for (const double cand : {b + root, b - root})
            {
                if (!(cand > 0.0))
                    continue;
                D[m] = cand;
                const double k = pointCost(D, m);
                if (k < best)
                {
                    best = k;
                    bestD = cand;
                }
            }
        }
        if (!(bestD > 0.0))
            return HUGE_VAL;
        D[m] = bestD;
        return best;
    }

    // Residual r of pair (i, j) and its exact derivatives d r / d D_i, d r / d D_j.
    void linearise(const double* D, int i, int j, double& r, double& ji, double& jj) const
    {
        const double den = 2.0 * D[i] * D[j] * s[i][j];
        const double f = D[i] * D[i] + D[j] * D[j] - 2.0 * D[i] * D[j] * c[i][j] - L2[i][j];
        r = f / den;
        // d (f / den) / d D_i = (df/dD_i - f / D_i) / den, since den is linear in D_i.
        ji = (2.0 * D[i] - 2.0 * D[j] * c[i][j] - f / D[i]) / den;
        jj = (2.0 * D[j] - 2.0 * D[i] * c[i][j] - f / D[j]) / den;
    }
};

// The six equations in the four distances, a problem of gaussNewton(); distances must stay
// positive.
struct AllDistancesProblem : VectorProblem<4>
{
    const CosineLaw4& law;

    explicit AllDistancesProblem(const CosineLaw4& l) : law(l) {}

    double cost(const Eigen::Vector4d& D) const
    {
        return (D.array() > 0.0).all() ? law.cost(D.data()) : HUGE_VAL;
    }

    double normalEquations(const Eigen::Vector4d& D, Eigen::Matrix4d& N, Eigen::Vector4d& g) const
    {
        N.setZero();
        g.setZero();
        for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j)
            {
                double r, ji, jj;
                law.linearise(D.data(), i, j, r, ji, jj);
                N(i, i) += ji * ji;
                N(j, j) += jj * jj;
                N(i, j) += ji * jj;
                N(j, i) += ji * jj;
                g[i] += ji * r;
                g[j] += jj * r;
            }
        return law.cost(D.data());
    }
};

// The three equations of point m in its distance alone (the other three held), a problem of
// gaussNewton().
struct OneDistanceProblem : VectorProblem<1>
{
    const CosineLaw4& law;
    int m;
    double D[4];

    OneDistanceProblem(const CosineLaw4& l, const double* distances, int point) : law(l), m(point)
    {
        std::copy(distances, distances + 4, D);
    }

    double cost(const Eigen::Matrix<double, 1, 1>& Dm) const
    {
        double trial[4] = {D[0], D[1], D[2], D[3]};
        trial[m] = Dm[0];
        const bool positive = trial[0] > 0.0 && trial[1] > 0.0 && trial[2] > 0.0 && trial[3] > 0.0;
        return positive ? law.pointCost(trial, m) : HUGE_VAL;
    }

    double normalEquations(const Eigen::Matrix<double, 1, 1>& Dm, Eigen::Matrix<double, 1, 1>& h,
                           Eigen::Matrix<double, 1, 1>& g) const
    {
        double at[4] = {D[0], D[1], D[2], D[3]};
        at[m] = Dm[0];
        h.setZero();
        g.setZero();
        for (int j = 0; j < 4; ++j)
        {
            if (j == m)
                continue;
            double r, jm, jo;
            law.linearise(at, m, j, r, jm, jo);
            h[0] += jm * jm;
            g[0] += jm * r;
        }
        return law.pointCost(at, m);
    }
};

// Gauss-Newton with step halving on the cosine law (GaussNewtonOptions' defaults): a step is kept
// only if it lowers the cost (halved up to 8 times); converged at a step below 1e-12 of the
// distances or a cost that stopped falling (relative decrease 1e-10).

// Refines the distance to point m alone, on its three equations.
void refineDistance(const CosineLaw4& law, double* D, int m)
{
    const OneDistanceProblem problem(law, D, m);
    Eigen::Matrix<double, 1, 1> Dm(D[m]);
    gaussNewton<1>(problem, Dm, GaussNewtonOptions());
    D[m] = Dm[0];
}

// Refines all four distances on the six equations; returns the final cost.
double refineAllDistances(const CosineLaw4& law, double* D)
{
    Eigen::Vector4d x(D[0], D[1], D[2], D[3]);
    gaussNewton<4>(AllDistancesProblem(law), x, GaussNewtonOptions());
    std::copy(x.data(), x.data() + 4, D);
    return law.cost(D);
}

// The indices of the three points other than m, in increasing order.
void tripleWithout(int m, int* idx)
{
    int n = 0;
    for (int k = 0; k < 4; ++k)
        if (k != m)
            idx[n++] = k;
}

}  // namespace

// ---- Box 1.1: the affine frame of a tetrahedron -------------------------------------------------

bool TetrahedronFrame::build(const Matrix34d& B)
{
    if (!B.allFinite())
        return false;
    centroid = B.rowwise().mean();
    const Matrix34d Y = B.colwise() - centroid;
    // Delta_i(P) is linear in column i = (P - centroid; 1) = (0; 1) + sum_k (P - centroid)_k (e_k; 0).
    for (int i = 0; i < 4; ++i)
    {
        alpha[i] = replacedDeterminant(Y, i, Eigen::Vector3d::Zero(), 1.0);
        for (int k = 0; k < 3; ++k)
            g(k, i) = replacedDeterminant(Y, i, Eigen::Vector3d::Unit(k), 0.0);
    }
    delta = alpha.sum();  // sum_i Delta_i(P) = Delta for every P
    return std::isfinite(delta);
}

double tetrahedronShape(const Matrix34d& B)
{
    if (!B.allFinite())
        return 0.0;
    const Eigen::Vector3d c = B.rowwise().mean();
    const Matrix34d Y = B.colwise() - c;
    double longest = 0.0, largestArea = 0.0;
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
            longest = std::max(longest, (Y.col(i) - Y.col(j)).norm());
    for (int i = 0; i < 4; ++i)
    {
        const int a = (i + 1) % 4, b = (i + 2) % 4, d = (i + 3) % 4;  // the face opposite i
        largestArea =
            std::max(largestArea, 0.5 * (Y.col(b) - Y.col(a)).cross(Y.col(d) - Y.col(a)).norm());
    }
    if (!(longest > 0.0) || !(largestArea > 0.0))
        return 0.0;
    const double sixVolume =
        std::abs((Y.col(1) - Y.col(0)).cross(Y.col(2) - Y.col(0)).dot(Y.col(3) - Y.col(0)));
    const double height = sixVolume / (2.0 * largestArea);
    return height / longest / kRegularShape;
}

bool barycentricCoordinates(const Matrix34d& B, const Eigen::Vector3d& P, Eigen::Vector4d& lambda)
{
    if (!P.allFinite() || !(tetrahedronShape(B) >= 1e-12))
        return false;
    TetrahedronFrame frame;
    if (!frame.build(B) || frame.delta == 0.0)
        return false;
    lambda = frame.deltas(P) / frame.delta;  // eqs. 1.7-1.12
    return lambda.allFinite();
}

// ---- step one of Box 3.1 ------------------------------------------------------------------------

namespace {

// The control points and rays of the triple without point m, as the P3P kernel takes them.
void tripleOf(const Matrix34d& Xr, const Matrix34d& u, int m, int* idx, Eigen::Matrix3d& P,
              Eigen::Matrix3d& b)
{
    tripleWithout(m, idx);
    for (int k = 0; k < 3; ++k)
    {
        P.col(k) = Xr.col(idx[k]);
        b.col(k) = u.col(idx[k]);
    }
}

// Box 3.1, step one, literally: (i) the perspective centre by the resection of points 1-3
// (Grunert's distances, then the station), the fourth point choosing among the solutions by its
// ray; (ii) the distances to all four points from the centre (eq. 2.8). Returns the cosine-law
// cost of the chosen distances, HUGE_VAL when there is no solution.
double paperDistances(const Matrix34d& Xr, const Matrix34d& u, const CosineLaw4& law,
                      std::vector<P3PSolution>& solutions, double* best)
{
    int idx[3];
    Eigen::Matrix3d P, b;
    tripleOf(Xr, u, 3, idx, P, b);
    solveP3PZengWang(P, b, solutions);
    double bestAngle = HUGE_VAL;
    for (const P3PSolution& sol : solutions)
    {
        const Eigen::Vector3d ray4 = sol.R * (Xr.col(3) - sol.station);
        const double angle = std::atan2(ray4.cross(u.col(3)).norm(), ray4.dot(u.col(3)));
        if (angle < bestAngle)
        {
            bestAngle = angle;
            for (int k = 0; k < 4; ++k)
                best[k] = (Xr.col(k) - sol.station).norm();
        }
    }
    return bestAngle < HUGE_VAL ? law.cost(best) : HUGE_VAL;
}

// Distances of one P3P start: the triple's from the kernel, the fourth completed by its own
// cosine-law equations and refined alone.
struct DistanceCandidate
{
    double d[4];
    double cost;
};

// Grunert on each triple, every solution completed by the left-out point (at most 16 candidates).
int tripleCandidates(const Matrix34d& Xr, const Matrix34d& u, const CosineLaw4& law,
                     std::vector<P3PSolution>& solutions, DistanceCandidate* cand)
{
    int ncand = 0;
    for (int m = 3; m >= 0; --m)  // the point left out: triple 1-3 first
    {
        int idx[3];
        Eigen::Matrix3d P, b;
        tripleOf(Xr, u, m, idx, P, b);
        solutions.clear();
        solveP3PZengWang(P, b, solutions);
        for (const P3PSolution& sol : solutions)
        {
            if (ncand == 16)
                break;
            // The distances of the triple are Grunert's unknowns (the station is only a
            // vehicle: its side of the triangle does not change them).
            DistanceCandidate& c = cand[ncand];
            for (int k = 0; k < 3; ++k)
                c.d[idx[k]] = (P.col(k) - sol.station).norm();
            if (!(law.complete(c.d, m) < HUGE_VAL))
                continue;
            refineDistance(law, c.d, m);
            c.cost = law.cost(c.d);
            ++ncand;
        }
    }
    return ncand;
}

// Grunert on each triple; the fourth distance from its own cosine-law equations (frame-free, so
// reversed or mirrored rays give the same answer), then Gauss-Newton on all six for the candidates
// whose completed cost is within 100x of the smallest (a wrong root is orders of magnitude off;
// two close ones, near the critical curve, are both refined). Returns the smallest cost.
double refinedDistances(const Matrix34d& Xr, const Matrix34d& u, const CosineLaw4& law,
                        std::vector<P3PSolution>& solutions, double* best)
{
    DistanceCandidate cand[16];
    const int ncand = tripleCandidates(Xr, u, law, solutions, cand);
    double minCost = HUGE_VAL;
    for (int i = 0; i < ncand; ++i)
        minCost = std::min(minCost, cand[i].cost);
    double bestCost = HUGE_VAL;
    for (int i = 0; i < ncand; ++i)
    {
        if (!(cand[i].cost <= 100.0 * minCost + 1e-300))
            continue;
        const double cost = refineAllDistances(law, cand[i].d);
        if (cost < bestCost)
        {
            bestCost = cost;
            std::copy(cand[i].d, cand[i].d + 4, best);
        }
    }
    return bestCost;
}

}  // namespace

bool knownPointDistances(const Matrix34d& X, const Matrix34d& rays, bool refine, Eigen::Vector4d& D,
                         double* rms)
{
    if (!X.allFinite() || !rays.allFinite())
        return false;
    Matrix34d u;
    for (int k = 0; k < 4; ++k)
    {
        const double n = rays.col(k).norm();
        if (!(n > 0.0))
            return false;
        u.col(k) = rays.col(k) / n;
    }
    // Reduced to the centroid: D_j = |X_j - centre| of a UTM-sized X would lose digits.
    const Matrix34d Xr = X.colwise() - X.rowwise().mean();
    const CosineLaw4 law(Xr, u);
    double best[4] = {0, 0, 0, 0};
    std::vector<P3PSolution> solutions;  // at most four per triple; reserved once
    solutions.reserve(4);
    const double bestCost = refine ? refinedDistances(Xr, u, law, solutions, best)
                                   : paperDistances(Xr, u, law, solutions, best);
    if (!(bestCost < HUGE_VAL))
        return false;
    D = Eigen::Vector4d(best[0], best[1], best[2], best[3]);
    if (rms)
        *rms = std::sqrt(bestCost / 6.0);
    return D.allFinite();
}

// ---- Boxes 2.3-2.5: the intersection ------------------------------------------------------------

namespace {

// Camera-frame known points s_j (x_j, y_j, -f) = D_j u_j of one station (eqs. 2.3, 2.8); false
// for a zero ray.
bool stationPoints(const Matrix34d& rays, const Eigen::Vector4d& d, Matrix34d& Q)
{
    for (int k = 0; k < 4; ++k)
    {
        const double n = rays.col(k).norm();
        if (!(n > 0.0))
            return false;
        Q.col(k) = rays.col(k) * (d[k] / n);
    }
    return true;
}

// The largest triangle of the known points (its indices in tri, increasing); returns twice its
// area.
double largestTriangle(const Matrix34d& X, int* tri)
{
    double bestArea = 0.0;
    for (int m = 3; m >= 0; --m)
    {
        int idx[3];
        tripleWithout(m, idx);
        const double area =
            (X.col(idx[1]) - X.col(idx[0])).cross(X.col(idx[2]) - X.col(idx[0])).norm();
        if (area > bestArea)
        {
            bestArea = area;
            std::copy(idx, idx + 3, tri);
        }
    }
    return bestArea;
}

// The triangle tri of P and a virtual fourth point V4 = V1 + sqrt|n| n / |n|,
// n = (V2 - V1) x (V3 - V1): built the same way in the object and in both station frames, a rigid
// motion maps it to itself, and its tetrahedron has the height sqrt(2 area), whatever the fourth
// known point does (coplanar included).
Matrix34d virtualBasis(const Matrix34d& P, const int* tri)
{
    Matrix34d V;
    for (int k = 0; k < 3; ++k)
        V.col(k) = P.col(tri[k]);
    const Eigen::Vector3d n = (V.col(1) - V.col(0)).cross(V.col(2) - V.col(0));
    V.col(3) = V.col(0) + n * (1.0 / std::sqrt(n.norm()));
    return V;
}

}  // namespace

TwinStatus TwinIntersector::flatStatus() const
{
    return method_ == TwinMethod::VirtualBasis ? TwinStatus::Collinear
                                               : TwinStatus::FlatTetrahedron;
}

TwinStatus TwinIntersector::init(const Matrix34d& X, const Matrix34d& rl, const Eigen::Vector4d& dl,
                                 const Matrix34d& rr, const Eigen::Vector4d& dr, TwinMethod method,
                                 TwinWeighting weighting)
{
    method_ = method;
    weighting_ = weighting;
    if (!X.allFinite() || !rl.allFinite() || !rr.allFinite() || !dl.allFinite() || !dr.allFinite())
        return TwinStatus::NotFinite;
    if (!(dl.minCoeff() > 0.0) || !(dr.minCoeff() > 0.0))
        return TwinStatus::BadDistances;
    Matrix34d Ql, Qr;
    if (!stationPoints(rl, dl, Ql) || !stationPoints(rr, dr, Qr))
        return TwinStatus::NotFinite;

    Matrix34d Bo = X, Bl = Ql, Br = Qr;
    const Eigen::Vector3d xc = X.rowwise().mean();
    double scale = 0.0;
    for (int k = 0; k < 4; ++k)
        scale = std::max(scale, (X.col(k) - xc).norm());
    if (!(scale > 0.0))
        return TwinStatus::Collinear;
    tri_[0] = 0, tri_[1] = 1, tri_[2] = 2;
    if (method == TwinMethod::VirtualBasis)
    {
        if (!(largestTriangle(X, tri_) > 1e-12 * scale * scale))
            return TwinStatus::Collinear;
        Bo = virtualBasis(X, tri_);
        Bl = virtualBasis(Ql, tri_);
        Br = virtualBasis(Qr, tri_);
    }
    shape_ = tetrahedronShape(Bo);
    // The paper's Delta of the known tetrahedron (eq. 1.12) vanishes for coplanar points: below
    // 1e-8 no digit of Lambda is left (eqs. 2.24-2.27 divide by it).
    if (!(shape_ >= 1e-8))
        return flatStatus();

    objectCentroid_ = Bo.rowwise().mean();
    objectReduced_ = Bo.colwise() - objectCentroid_;
    const TwinStatus left = setUpStation(Bl, left_);
    return left != TwinStatus::Ok ? left : setUpStation(Br, right_);
}

TwinStatus TwinIntersector::setUpStation(const Matrix34d& basis, Station& st) const
{
    if (!st.frame.build(basis))
        return TwinStatus::NotFinite;
    if (!(tetrahedronShape(basis) >= 1e-8) || st.frame.delta == 0.0)
        return flatStatus();
    // Delta_i^c(s) = Delta_i at the perspective centre + s (g_i . w) (eqs. 2.11, 2.14).
    st.a = st.frame.alpha - st.frame.g.transpose() * st.frame.centroid;
    // X = sum Lambda_i X_i (eq. 1.5) with Lambda_i = Delta_i^c / Delta^c: X = o + M P, in object
    // coordinates reduced to objectCentroid_.
    st.M = objectReduced_ * st.frame.g.transpose() / st.frame.delta;
    st.o = objectReduced_ * st.a / st.frame.delta;
    if (!st.M.allFinite() || !st.o.allFinite())
        return TwinStatus::NotFinite;
    return TwinStatus::Ok;
}

bool TwinIntersector::intersect(const Eigen::Vector3d& rayL, const Eigen::Vector3d& rayR,
                                Eigen::Vector3d& X, double& quality, double& gap, double* slOut,
                                double* srOut) const
{
    const double nl = rayL.norm(), nr = rayR.norm();
    const Eigen::Vector3d wl = rayL / nl, wr = rayR / nr;
    double sl = 0.0, sr = 0.0, rcond = 0.0;
    if (method_ == TwinMethod::Paper)
    {
        // Box 2.4 (corrected): Delta_1(l) = Delta_1(r) (2.12) and Delta_2(l) = Delta_2(r) (2.15),
        // linear in s_l, s_r: (g_i^l . w_l) s_l - (g_i^r . w_r) s_r = a_i^r - a_i^l.
        const Eigen::Vector2d u(left_.frame.g.col(0).dot(wl), left_.frame.g.col(1).dot(wl));
        const Eigen::Vector2d v(-right_.frame.g.col(0).dot(wr), -right_.frame.g.col(1).dot(wr));
        const Eigen::Vector2d y(right_.a[0] - left_.a[0], right_.a[1] - left_.a[1]);
        solveTwoColumns<2>(u, v, y, sl, sr, rcond);
    }
    else if (weighting_ == TwinWeighting::Delta)
    {
        // All four Delta_i(l) = Delta_i(r) in least squares (three are independent, since the four
        // Delta_i sum to Delta whatever s is).
        const Eigen::Vector4d u = left_.frame.g.transpose() * wl;
        const Eigen::Vector4d v = -(right_.frame.g.transpose() * wr);
        const Eigen::Vector4d y = right_.a - left_.a;
        solveTwoColumns<4>(u, v, y, sl, sr, rcond);
    }
    else
    {
        // sum Lambda_i(l) X_i = sum Lambda_i(r) X_i in the object metric: the two rays mapped by
        // eq. 1.5, o_l + s_l M_l w_l and o_r + s_r M_r w_r, as close as possible.
        const Eigen::Vector3d u = left_.M * wl;
        const Eigen::Vector3d v = -(right_.M * wr);
        const Eigen::Vector3d y = right_.o - left_.o;
        solveTwoColumns<3>(u, v, y, sl, sr, rcond);
    }
    // Eqs. 2.24-2.27 and 1.5: Lambda of s w in a station frame, mapped to object space.
    const Eigen::Vector3d Xl = left_.o + sl * (left_.M * wl);
    const Eigen::Vector3d Xr = right_.o + sr * (right_.M * wr);
    const Eigen::Vector3d reduced =
        method_ == TwinMethod::Paper ? Xl : Eigen::Vector3d(0.5 * (Xl + Xr));
    gap = (Xl - Xr).norm();
    X = objectCentroid_ + reduced;
    quality = rcond * shape_;
    if (!(sl > 0.0) || !(sr > 0.0) || !X.allFinite() || !std::isfinite(gap))
        quality = 0.0;
    const bool finite = X.allFinite();
    if (!finite)
        X = objectCentroid_;
    if (!std::isfinite(gap))
        gap = 0.0;
    if (slOut)
        *slOut = sl / nl;
    if (srOut)
        *srOut = sr / nr;
    return finite;
}

}  // namespace core
}  // namespace resection
}  // namespace cv
