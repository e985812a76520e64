// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Absolute orientation (Hattori & Seki 1993, section 4.(2), eqs. 24-32): the 3D similarity
// object = scale * R * model + t from n >= 3 point pairs, weighted least squares. Pure Eigen, no
// cv:: glue, no exceptions, no heap allocation in similarityFit. The paper's recipe (U from eig(N^T N), eq. 31,
// V = N U E^-1/2, eq. 32, A = V U^T, eq. 30) divides by a zero eigenvalue for 3 points and for
// coplanar sets and can return a reflection; here N is decomposed by an SVD and the rotation is
// A = V diag(1, 1, det(V U^T)) U^T, always proper (doc/absolute_orientation.md).
// Conventions: object_i ~ scale * R * model_i + t (the paper's X = S A X_M + B, eq. 24); R proper.
#ifndef OPENCV_RESECTION_ABSOLUTE_ORIENTATION_CORE_HPP
#define OPENCV_RESECTION_ABSOLUTE_ORIENTATION_CORE_HPP

#include <Eigen/Core>

#include <vector>

namespace cv {
namespace resection {
namespace core {

struct Similarity
{
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // proper rotation
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    double scale = 1.0;
    bool reflection = false;  // the best fit was a reflection (det corrected)
    double rms = 0.0;         // RMS of |object - (s R model + t)| (weighted), object units
};

//! How the scale is chosen (values of the public SimilarityScale).
enum class ScaleMethod
{
    LeastSquares = 0,  //!< Umeyama: minimises sum w |object - (s R model + t)|^2 (default)
    RmsRatio = 1,      //!< eq. 25: ratio of the weighted RMS spreads about the centroids
    Fixed = 2          //!< scale = 1 (rigid motion; Arun's method)
};

/** Relative tolerance of the degeneracy tests (squared: a ratio of second moments). A point set is
collinear when the second invariant of its weighted scatter matrix (l1 l2 + l1 l3 + l2 l3 for its
eigenvalues l1 >= l2 >= l3) is at most kRankTolerance times its squared trace: ~ l2 / l1 <= 1e-14,
the points lie within ~1e-7 of their extent from a line, coincident when its RMS spread
is at most 1e-13 of its centroid's magnitude (the rounding of the coordinates) or zero; the pair is
degenerate, too, when sigma_2(N) <= kRankTolerance sigma_1(N) for the normalised N of eq. 29 (the
two sets correlate in at most one direction). */
constexpr double kRankTolerance = 1e-14;

//! What similarityFit found besides the similarity (optional output).
struct SimilarityDiagnostics
{
    Eigen::Vector3d singularValues = Eigen::Vector3d::Zero();  //!< of N (eq. 29), normalised sets
    double detVUt = 1.0;        //!< det(V U^T) of the unconstrained optimum (eq. 30)
    double reflectedRms = 0.0;  //!< RMS of the best fit with det A = -1 (object units)
    int count = 0;              //!< points used
};

// object_i ~ scale * R * model_i + t, least squares with weights w (nullptr: all 1); idx selects
// the points (nullptr: 0..n-1). Returns false when the set is degenerate (n < 3, coincident or
// collinear points, non-positive weights sum) -- no exception, the block code tests it.
bool similarityFit(const Eigen::Vector3d* model, const Eigen::Vector3d* object, const double* w,
                   const int* idx, int n, Similarity& out);

/** similarityFit with a choice of scale and optional diagnostics. Also false for a negative or
non-finite weight, non-finite coordinates, or rank(N) < 2 (see kRankTolerance); `out` is left as
it was on false. reflection: det(V U^T) < 0 and the reflected fit is clearly better, i.e. its
RMS (with the same scale rule `scale`) is below half the proper fit's, as SimilarityReport
documents; a coplanar set (sigma_3 = 0) is never a reflection. */
bool similarityFit(const Eigen::Vector3d* model, const Eigen::Vector3d* object, const double* w,
                   const int* idx, int n, Similarity& out, ScaleMethod scale,
                   SimilarityDiagnostics* diagnostics = nullptr);

//! |object - (s R model + t)|^2 of one pair.
inline double squaredResidual(const Similarity& s, const Eigen::Vector3d& model,
                              const Eigen::Vector3d& object)
{
    return (object - (s.scale * (s.R * model) + s.t)).squaredNorm();
}

//! True when two of the three points coincide or the three are collinear (kRankTolerance on the
//! squared sine of the angle at the widest vertex, relative to the longest edge).
bool degenerateTriple(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/** The similarity estimator of the RANSAC engine (ransac_engine.hpp): minimal sample 3, one model per
sample, refinement by the weighted least-squares fit of the inliers (closed form, optimal), residual
|object - (s R model + t)| in object units. The points are copied and centred on their (unweighted)
centroids, so that offsets of 1e6 cost no precision in the residuals; models live in the centred
frame, toOriginal() maps one back. Weights (nullptr: all 1) are used by refine() only. */
class SimilarityEstimator
{
public:
    using Model = Similarity;
    static constexpr int kMaxModels = 1;

    SimilarityEstimator(const Eigen::Vector3d* model, const Eigen::Vector3d* object,
                        const double* w, int n,
                        ScaleMethod refineScale = ScaleMethod::LeastSquares);

    int sampleSize() const { return 3; }
    int pointCount() const { return static_cast<int>(model_.size()); }
    bool degenerate(const int* s) const;
    int solveMinimal(const int* s, Model* out) const;
    bool acceptModel(const Model&, const int*, double) const { return true; }
    double squaredResidual(const Model& m, int i) const
    {
        return core::squaredResidual(m, model_[i], object_[i]);
    }
    bool refine(const std::vector<int>& inliers, Model& m) const;
    /** The least support chance does not explain: a wrong model puts a point within the threshold
    ball with probability p0 = ball volume / (bounding box volume of the object points, each extent
    at least 2 threshold), core::chanceSupport at 1 %, at least 3. */
    int minimumSupport(double threshold, double models) const;

    //! A model of the centred frame in the caller's coordinates (rms and reflection kept).
    Similarity toOriginal(const Similarity& centred) const;
    const std::vector<Eigen::Vector3d>& centredModel() const { return model_; }
    const std::vector<Eigen::Vector3d>& centredObject() const { return object_; }
    const Eigen::Vector3d& modelCentre() const { return modelCentre_; }
    const Eigen::Vector3d& objectCentre() const { return objectCentre_; }

private:
    std::vector<Eigen::Vector3d> model_, object_;  // centred copies
    std::vector<double> w_;                        // empty: unweighted
    Eigen::Vector3d modelCentre_, objectCentre_, objectExtent_;
    ScaleMethod refineScale_;
};

}  // namespace core
}  // namespace resection
}  // namespace cv

#endif
