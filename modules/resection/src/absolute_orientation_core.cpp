// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Absolute orientation kernel (absolute_orientation_core.hpp): Hattori & Seki eqs. 24-32 with the
// SVD of N and the determinant correction. Three passes over the points: the weighted centroids
// (about a reference point, so that 1e6 offsets lose no digits), the scatter matrices of the
// centred, pre-scaled sets and N (eq. 29), and the residuals of the fit.
#include "absolute_orientation_core.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ransac_engine.hpp"

namespace cv {
namespace resection {
namespace core {

namespace {

// A point set is coincident when every point lies within this fraction of the magnitude of the
// coordinates from the first one (the rounding of the input).
constexpr double kCoincident = 1e-13;

inline int pointAt(const int* idx, int k) { return idx ? idx[k] : k; }
inline double weightAt(const double* w, int i) { return w ? w[i] : 1.0; }

// Centroids, pre-scales and second moments of the centred, pre-scaled sets.
struct Moments
{
    Eigen::Vector3d cM = Eigen::Vector3d::Zero(), cO = Eigen::Vector3d::Zero();
    double kM = 0.0, kO = 0.0;  // pre-scales: largest |coordinate - reference| of each set
    double W = 0.0;             // sum of the weights
    Eigen::Matrix3d Cm = Eigen::Matrix3d::Zero(), Co = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d N = Eigen::Matrix3d::Zero();  // sum w x_i m_i^T / W (eq. 29, pre-scaled)
};

// Pass 1: weighted centroids about the first point of positive weight. False for a bad weight,
// non-finite coordinates, a non-positive weight sum or coincident sets.
bool centroids(const Eigen::Vector3d* model, const Eigen::Vector3d* object, const double* w,
               const int* idx, int n, Moments& m)
{
    int first = -1;
    for (int k = 0; k < n; ++k)
    {
        const double wi = weightAt(w, pointAt(idx, k));
        if (!(wi >= 0.0) || !std::isfinite(wi))
            return false;
        if (first < 0 && wi > 0.0)
            first = pointAt(idx, k);
    }
    if (first < 0)
        return false;
    const Eigen::Vector3d rm = model[first], ro = object[first];
    Eigen::Vector3d sm = Eigen::Vector3d::Zero(), so = Eigen::Vector3d::Zero();
    for (int k = 0; k < n; ++k)
    {
        const int i = pointAt(idx, k);
        const double wi = weightAt(w, i);
        const Eigen::Vector3d dm = model[i] - rm, dob = object[i] - ro;
        if (!dm.allFinite() || !dob.allFinite())
            return false;
        if (wi > 0.0)
        {
            sm += wi * dm;
            so += wi * dob;
            m.W += wi;
            m.kM = std::max(m.kM, dm.cwiseAbs().maxCoeff());
            m.kO = std::max(m.kO, dob.cwiseAbs().maxCoeff());
        }
    }
    if (!(m.W > 0.0) || !std::isfinite(m.W))
        return false;
    m.cM = rm + sm / m.W;
    m.cO = ro + so / m.W;
    return m.kM > kCoincident * rm.cwiseAbs().maxCoeff() &&
           m.kO > kCoincident * ro.cwiseAbs().maxCoeff();
}

// Pass 2: Cm = sum w a a^T / W, Co = sum w b b^T / W, N = sum w b a^T / W for a = (model - cM) / kM,
// b = (object - cO) / kO (the paper's X_Mi and X_i of eq. 26 up to the scales).
void secondMoments(const Eigen::Vector3d* model, const Eigen::Vector3d* object, const double* w,
                   const int* idx, int n, Moments& m)
{
    const double iM = 1.0 / m.kM, iO = 1.0 / m.kO;
    double cm[6] = {0, 0, 0, 0, 0, 0}, co[6] = {0, 0, 0, 0, 0, 0}, nn[9] = {0};
    for (int k = 0; k < n; ++k)
    {
        const int i = pointAt(idx, k);
        const double wi = weightAt(w, i);
        const Eigen::Vector3d a = (model[i] - m.cM) * iM, b = (object[i] - m.cO) * iO;
        const Eigen::Vector3d wa = wi * a, wb = wi * b;
        cm[0] += wa.x() * a.x(), cm[1] += wa.x() * a.y(), cm[2] += wa.x() * a.z();
        cm[3] += wa.y() * a.y(), cm[4] += wa.y() * a.z(), cm[5] += wa.z() * a.z();
        co[0] += wb.x() * b.x(), co[1] += wb.x() * b.y(), co[2] += wb.x() * b.z();
        co[3] += wb.y() * b.y(), co[4] += wb.y() * b.z(), co[5] += wb.z() * b.z();
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                nn[3 * r + c] += wb[r] * a[c];
    }
    const double iW = 1.0 / m.W;
    m.Cm << cm[0], cm[1], cm[2], cm[1], cm[3], cm[4], cm[2], cm[4], cm[5];
    m.Co << co[0], co[1], co[2], co[1], co[3], co[4], co[2], co[4], co[5];
    m.Cm *= iW;
    m.Co *= iW;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            m.N(r, c) = nn[3 * r + c] * iW;
}

// Collinear (or coincident): for the scatter matrix C with eigenvalues l1 >= l2 >= l3 >= 0, the
// second invariant I2 = l1 l2 + l1 l3 + l2 l3 (the sum of the principal 2x2 minors) at most
// kRankTolerance I1^2, I1 = trace: I2 / I1^2 = l2 / l1 to first order near a line (and lies within
// [l2 / (9 l1), 3 l2 / l1] anyway). No eigen-decomposition needed.
bool collinear(const Eigen::Matrix3d& scatter)
{
    const double i1 = scatter.trace();
    if (!(i1 > 0.0))
        return true;
    // Of C / I1 (I2 / I1^2 is scale-free): the squares of a scatter of 1e-300 (tiny weights)
    // would underflow.
    const Eigen::Matrix3d C = scatter / i1;
    const double i2 = C(0, 0) * C(1, 1) - C(0, 1) * C(0, 1) + C(0, 0) * C(2, 2) -
                      C(0, 2) * C(0, 2) + C(1, 1) * C(2, 2) - C(1, 2) * C(1, 2);
    return !(i2 > kRankTolerance);
}

// Pass 3: weighted RMS of (object - cO) - s A (model - cM), object units.
double residualRms(const Eigen::Vector3d* model, const Eigen::Vector3d* object, const double* w,
                   const int* idx, int n, const Moments& m, const Eigen::Matrix3d& A, double s)
{
    const double iO = 1.0 / m.kO;
    const Eigen::Matrix3d B = (s * iO) * A;  // maps model - cM to (object - cO) / kO
    double sum = 0.0;
    for (int k = 0; k < n; ++k)
    {
        const int i = pointAt(idx, k);
        const double wi = weightAt(w, i);
        if (wi > 0.0)
            sum += wi * ((object[i] - m.cO) * iO - B * (model[i] - m.cM)).squaredNorm();
    }
    return m.kO * std::sqrt(sum / m.W);
}

// The scale of eq. 25 (RmsRatio), the least-squares one for the trace tau = tr(A^T N) of the
// normalised sets (LeastSquares: s = tau sigma_O / sigma_M), or 1.
double scaleOf(ScaleMethod method, double ratio, double tau)
{
    switch (method)
    {
    case ScaleMethod::LeastSquares: return ratio * tau;
    case ScaleMethod::RmsRatio: return ratio;
    case ScaleMethod::Fixed: return 1.0;
    }
    return ratio * tau;
}

}  // namespace

bool similarityFit(const Eigen::Vector3d* model, const Eigen::Vector3d* object, const double* w,
                   const int* idx, int n, Similarity& out, ScaleMethod scale,
                   SimilarityDiagnostics* diagnostics)
{
    if (n < 3 || !model || !object)
        return false;
    Moments m;
    if (!centroids(model, object, w, idx, n, m))
        return false;
    secondMoments(model, object, w, idx, n, m);
    const double trM = m.Cm.trace(), trO = m.Co.trace();
    if (!(trM > 0.0) || !(trO > 0.0) || collinear(m.Cm) || collinear(m.Co))
        return false;
    // N of eq. 29 for the sets scaled to unit RMS spread (eq. 26 with both sides normalised).
    const Eigen::Matrix3d N = m.N / (std::sqrt(trM) * std::sqrt(trO));  // no underflow of trM trO
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(N, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d sv = svd.singularValues();  // descending
    if (!(sv(0) > 0.0) || !(sv(1) > kRankTolerance * sv(0)))
        return false;  // the sets correlate in one direction at most: rotation undetermined
    // Paper: N = V Lambda U^T (eq. 29), so its V is Eigen's U and its U is Eigen's V.
    const Eigen::Matrix3d& V = svd.matrixU();
    const Eigen::Matrix3d& U = svd.matrixV();
    const double det = V.determinant() * U.determinant();  // det(V U^T), +-1
    const double d = det < 0.0 ? -1.0 : 1.0;
    const Eigen::Matrix3d A = V * Eigen::Vector3d(1.0, 1.0, d).asDiagonal() * U.transpose();
    const double tau = sv(0) + sv(1) + d * sv(2);  // tr(A^T N) of the proper rotation
    const double ratio = m.kO * std::sqrt(trO) / (m.kM * std::sqrt(trM));  // sigma_O / sigma_M
    const double s = scaleOf(scale, ratio, tau);
    if (!(s > 0.0) || !std::isfinite(s))
        return false;
    out.R = A;
    out.scale = s;
    out.t = m.cO - s * (A * m.cM);  // B = X0 - S A X_M0
    out.rms = residualRms(model, object, w, idx, n, m, A, s);
    // The best improper fit (det = -1) with the same scale rule. Reflection: the unconstrained
    // optimum (eq. 30) is improper and fits with less than half the RMS of the proper one. Decided
    // on the RMS values themselves: the closed form 4 s3 (s1 + s2) > 3 (1 - tauU^2) of the
    // normalised residual sums holds for the least-squares scale only, not for RmsRatio / Fixed.
    const Eigen::Matrix3d Ar = V * Eigen::Vector3d(1.0, 1.0, -d).asDiagonal() * U.transpose();
    const double sr = scaleOf(scale, ratio, sv(0) + sv(1) - d * sv(2));
    double reflectedRms = -1.0;
    out.reflection = false;
    if (d < 0.0 && sv(2) > kRankTolerance * sv(0))
    {
        reflectedRms = residualRms(model, object, w, idx, n, m, Ar, sr);
        out.reflection = reflectedRms < 0.5 * out.rms;
    }
    if (diagnostics)
    {
        diagnostics->singularValues = sv;
        diagnostics->detVUt = det;
        diagnostics->count = n;
        diagnostics->reflectedRms =
            reflectedRms >= 0.0 ? reflectedRms : residualRms(model, object, w, idx, n, m, Ar, sr);
    }
    return true;
}

bool similarityFit(const Eigen::Vector3d* model, const Eigen::Vector3d* object, const double* w,
                   const int* idx, int n, Similarity& out)
{
    return similarityFit(model, object, w, idx, n, out, ScaleMethod::LeastSquares, nullptr);
}

bool degenerateTriple(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
    const Eigen::Vector3d u = b - a, v = c - a;
    const double longest = std::max({u.squaredNorm(), v.squaredNorm(), (u - v).squaredNorm()});
    return !(longest > 0.0) || !(u.cross(v).squaredNorm() > kRankTolerance * longest * longest);
}

// ---- the RANSAC estimator --------------------------------------------------------------------

SimilarityEstimator::SimilarityEstimator(const Eigen::Vector3d* model,
                                         const Eigen::Vector3d* object, const double* w, int n,
                                         ScaleMethod refineScale)
    : model_(model, model + n),
      object_(object, object + n),
      modelCentre_(Eigen::Vector3d::Zero()),
      objectCentre_(Eigen::Vector3d::Zero()),
      objectExtent_(Eigen::Vector3d::Zero()),
      refineScale_(refineScale)
{
    if (w)
        w_.assign(w, w + n);
    if (n == 0)
        return;
    // Centroids about the first point (no digits lost at large offsets), then centred copies.
    Eigen::Vector3d sm = Eigen::Vector3d::Zero(), so = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i)
    {
        sm += model[i] - model[0];
        so += object[i] - object[0];
    }
    modelCentre_ = model[0] + sm / n;
    objectCentre_ = object[0] + so / n;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (int i = 0; i < n; ++i)
    {
        model_[i] -= modelCentre_;
        object_[i] -= objectCentre_;
        lo = lo.cwiseMin(object_[i]);
        hi = hi.cwiseMax(object_[i]);
    }
    objectExtent_ = hi - lo;
}

bool SimilarityEstimator::degenerate(const int* s) const
{
    return degenerateTriple(model_[s[0]], model_[s[1]], model_[s[2]]) ||
           degenerateTriple(object_[s[0]], object_[s[1]], object_[s[2]]);
}

int SimilarityEstimator::solveMinimal(const int* s, Model* out) const
{
    return similarityFit(model_.data(), object_.data(), nullptr, s, 3, out[0],
                         ScaleMethod::LeastSquares)
               ? 1
               : 0;
}

bool SimilarityEstimator::refine(const std::vector<int>& inliers, Model& m) const
{
    return similarityFit(model_.data(), object_.data(), w_.empty() ? nullptr : w_.data(),
                         inliers.data(), static_cast<int>(inliers.size()), m, refineScale_);
}

int SimilarityEstimator::minimumSupport(double threshold, double models) const
{
    constexpr double kPi = 3.14159265358979323846;
    const double ball = 4.0 / 3.0 * kPi * threshold * threshold * threshold;
    double box = 1.0;
    for (int k = 0; k < 3; ++k)
        box *= std::max(objectExtent_[k], 2.0 * threshold);
    const double p0 = box > ball ? ball / box : 1.0;
    return chanceSupport(pointCount(), 3, p0, models, 3);
}

Similarity SimilarityEstimator::toOriginal(const Similarity& c) const
{
    Similarity s = c;
    s.t = objectCentre_ + c.t - c.scale * (c.R * modelCentre_);
    return s;
}

}  // namespace core
}  // namespace resection
}  // namespace cv
