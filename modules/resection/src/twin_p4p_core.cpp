// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The tetrahedron frame (Box 1.1) and the intersection (Boxes 2.3-2.5) of the twin P4P of
// Grafarend & Shan (1997), "Closed form solution to the twin P4P or the combined three dimensional
// resection-intersection problem in terms of Moebius barycentric coordinates", J. Geodesy 71.
// Equation and box numbers refer to that paper; the corrected system is derived in doc/twin_p4p.md.
#include "twin_p4p_core.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <vector>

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
