// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Step one of the Grafarend-Shan (1997) twin P4P (Box 3.1): the distances from a station to the
// four known points, by the cosine law (Grunert) and its Gauss-Newton refinement (doc/twin_p4p.md).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

#include "least_squares.hpp"
#include "p3p_core.hpp"
#include "twin_p4p_core.hpp"

namespace cv {
namespace resection {
namespace core {

namespace {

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
}  // namespace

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

}  // namespace core
}  // namespace resection
}  // namespace cv
