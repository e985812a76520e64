// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The Hattori-Seki relative orientation kernels (Hattori & Seki 1993, section 3), one source per
// stage: relative_orientation_linear.cpp (eqs. 3, 6-12), _decomposition.cpp (eqs. 13-23),
// _span_search.cpp (rank-deficient systems), _refinement.cpp (residuals, 3.(7)), _selection.cpp
// (cheirality, base sign) and _pipeline.cpp (the whole method, the RANSAC minimal solver); the cv::
// glue is relative_orientation.cpp. Pure Eigen, no exceptions.
//
// Conventions (one place; the public header repeats them for the cv:: API):
//  - Image points are normalised photogrammetric coordinates (x, y) = (x_img / c, y_img / c):
//    principal-point origin, x right, y UP; the ray of a point is u = (x, y, -1).
//  - Left camera at the model origin, right camera at (B, 0, 0), B = +1 after canonicalisation;
//    m = [phi1][kappa1], n = [omega2][phi2][kappa2] map camera rays into the model (eq. 1):
//    lambda1 m u1 = lambda2 n u2 + (B, 0, 0), lambda > 0 in front of a camera.
//  - [omega] = Rx(-omega), [phi] = Ry(-phi), [kappa] = Rz(-kappa) (passive elementary rotations).
//  - A = -m^T [e1]x n (eq. 4: A_jk = m2j n3k - m3j n2k), u1^T A u2 = 0 (eq. 3), ||A||_F^2 = 2
//    (eq. 5 corrected). The parameter vector a = (p1 p2 p3 q1 q2 q3 r1 r2 r3) holds A row-wise.
//  - RelativePose: Q = m^T n (right camera -> left camera), b = m^T e1 (unit base direction in the
//    left camera frame); A = -[b]x Q.
#ifndef OPENCV_RESECTION_RELATIVE_ORIENTATION_CORE_HPP
#define OPENCV_RESECTION_RELATIVE_ORIENTATION_CORE_HPP

#include <Eigen/Core>

#include <vector>

namespace cv {
namespace resection {
namespace core {

//! The five dependent-pair angles (phi1, kappa1, omega2, phi2, kappa2), radians.
using RelativeAngles = Eigen::Matrix<double, 5, 1>;
//! The nine parameters a = (p1 p2 p3 q1 q2 q3 r1 r2 r3) of eq. 6.
using CoplanarityVector = Eigen::Matrix<double, 9, 1>;

//! m = [phi1][kappa1] (eq. 13-1).
Eigen::Matrix3d leftRotation(double phi1, double kappa1);
//! n = [omega2][phi2][kappa2] (eq. 13-2).
Eigen::Matrix3d rightRotation(double omega2, double phi2, double kappa2);

//! Relative orientation of the right camera with respect to the left one.
struct RelativePose
{
    Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();  //!< m^T n: right camera -> left camera
    Eigen::Vector3d b = Eigen::Vector3d::UnitX();     //!< unit base (left -> right), left frame
};

//! A = -[b]x Q (eq. 4), ||A||_F^2 = 2 for a unit b.
Eigen::Matrix3d coplanarityMatrix(const RelativePose& pose);
//! The pose of the rotation matrices of eq. 13 (b = m^T e1, Q = m^T n).
RelativePose poseFromRotations(const Eigen::Matrix3d& m, const Eigen::Matrix3d& n);
//! The pose of five angles (eq. 13).
RelativePose poseFromAngles(const RelativeAngles& angles);
/** The canonical model rotations of a pose: m with m23 = 0 and m33 >= 0 (model X along b, model Y
 *  in the left image plane), n = m Q. For b along the left optical axis (m33 = 0) kappa1 = 0. */
void modelRotations(const RelativePose& pose, Eigen::Matrix3d& m, Eigen::Matrix3d& n);
/** Canonical angles of a pose: phi1, phi2 in [-pi/2, pi/2] (m33 >= 0, cos phi2 >= 0), kappa1,
 *  omega2, kappa2 in (-pi, pi]; they reproduce modelRotations() through eq. 13. */
RelativeAngles anglesFromPose(const RelativePose& pose);

// ---- linear step (eqs. 3, 6-9) ------------------------------------------------------------------

struct LinearOptions
{
    bool hartley = true;  //!< translate/scale each image to centroid 0, mean distance sqrt(2)
    bool svd = true;      //!< SVD of X (default); false: eig(X^T X), the paper's eq. 9 literally
};

/** The nine candidate vectors of eq. 9 in the caller's ray space, best (smallest) first: the
 *  eigenvectors of X^T X, or with Hartley normalisation those of the normalised system mapped back
 *  to the caller's rays (then not eigenvectors of X^T X, and lambda not its eigenvalues: see
 *  eigenvaluesOfNormalMatrix()). */
struct LinearSolution
{
    CoplanarityVector a[9];  //!< the vectors in the rays u = (x, y, -1), ||a||^2 = 2
    /** Their Rayleigh quotients ||X a||^2 / a^T a = ||X a||^2 / 2, ascending: half the sum of the
     *  squared coplanarity residuals (eq. 3) of each vector, the quantity eq. 12 bounds; the
     *  eigenvalues of X^T X without Hartley normalisation. */
    double lambda[9];
};

/** Linear step on the correspondences idx[0..count) (all 0..count-1 when idx is null); count >= 8.
 *  With count == 8 the smallest eigenvalue is zero. @return false for non-finite results. */
bool solveLinear(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx, int count,
                 const LinearOptions& options, LinearSolution& out);

/** The linear step of a minimal sample of 8 correspondences idx[0..8), lean: the null vector of
 *  the 8 x 9 system of eq. 6 by one Householder QR of X^T (Hartley-normalised when `hartley`),
 *  mapped back to the caller's rays with ||a||^2 = 2 (eq. 5), instead of the SVD of solveLinear().
 *  @return 1 when a holds it and the other eight eigenvalues of eq. 9 (of X^T X in the caller's
 *  rays, a^T a = 2) are all above `threshold` (a Cholesky test of X X^T - Th I): the single
 *  candidate of eq. 12; 0 when another lies below (a near-planar sample: the caller takes
 *  solveLinear() and the span search); -1 for non-finite input. */
int solveLinearMinimal(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx,
                       bool hartley, double threshold, CoplanarityVector& a);

/** The nine eigenvalues of X^T X (eq. 9) in the caller's rays u = (x, y, -1), ascending, over
 *  idx[0..count) (all when idx is null), count >= 8: the squared singular values of X (the SVD of
 *  solveLinear() without normalisation). @return false for non-finite input. */
bool eigenvaluesOfNormalMatrix(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx,
                               int count, double out[9]);

/** Th of eq. 12 for normalised coordinates (c = 1): 0.5 * yParallaxThreshold^2 * count, the bound
 *  of the Rayleigh quotient ||X a||^2 / a^T a of a candidate vector a (LinearSolution::lambda)
 *  whose coplanarity residuals are at the y-parallax yParallaxThreshold. */
inline double eigenvalueThreshold(double yParallaxThreshold, int count)
{
    return 0.5 * yParallaxThreshold * yParallaxThreshold * count;
}

/** Candidate vectors (of at most `cap`, smallest first) whose lambda lies within eq. 12 at the
 *  y-parallax `yParallax` (normalised units), or below 1e-20 of the largest (rounding level for
 *  exact data). */
int nearNullCount(const LinearSolution& lin, double yParallax, int count, int cap);

// ---- decomposition into angles (section 3.(3)-(6)) ----------------------------------------------

//! Most angle sets decomposeCoplanarity() can return: 2 phi1 x 4 kappa1 x 4 phi2.
constexpr int kMaxDecompositions = 32;

/** Every angle set (phi1, kappa1, omega2, phi2, kappa2) of eqs. 15-23 that passes the conditions
 *  of the paper: positive images (m33 > 0, n33 > 0), the consistency of eq. 17 with phi1 and the
 *  consistency test of eq. 23 (lines 3-4, absolute tolerance `tolerance`, the paper's 0.3).
 *  A is scaled to ||A||^2 = 2 first. Returns 0 when m33 (eq. 15) is below 1e-3 (the base along the
 *  left optical axis, where eq. 16 is singular). @return the number written to out (<= capacity). */
int decomposeCoplanarity(const Eigen::Matrix3d& A, double tolerance, RelativeAngles* out,
                         int capacity);

/** The four (b, Q) of an essential matrix A (up to sign), by the SVD (Hartley & Zisserman), the
 *  fallback when eq. 16 is singular. @return the number written (4, or 0 for a non-finite A). */
int decomposeCoplanaritySvd(const Eigen::Matrix3d& A, RelativePose* out);

/** Matrices of span{basis[0..d)} that satisfy the internal constraints of eq. 5 (A A^T A = A at
 *  ||A||^2 = 2, i.e. essential matrices; det A = 0 follows): local minimisers of
 *  ||B B^T B - B||_F, B = sqrt(2) A / ||A||, from the starts basis[i] and (basis[i] +- basis[j]),
 *  kept when that norm is below `accept`. For a rank-deficient eight-point system (planar scene),
 *  where the single eigenvectors are arbitrary mixtures. d <= 4. @return the number written. */
int essentialInSubspace(const Eigen::Matrix3d* basis, int d, double accept, Eigen::Matrix3d* out,
                        int capacity);

// ---- residuals and rigorous refinement (3.(7)) --------------------------------------------------

enum class Residual
{
    Sampson,   //!< first-order geometric distance of the coplanarity condition (image units)
    YParallax  //!< y-parallax of eq. 10, Dy = c (Y1 Z2 - Y2 Z1) / (Z1 Z2) (image units)
};

//! What a residual is measured in: image units per normalised unit, per image and axis.
struct ResidualSpec
{
    Residual kind = Residual::Sampson;
    double sx1 = 1, sy1 = 1, sx2 = 1, sy2 = 1;  //!< Sampson: image units of x1, y1, x2, y2
    double c = 1;                               //!< y-parallax: the principal distance
};

//! Residual of correspondence (x1, x2) under a pose, signed, image units.
double residual(const Eigen::Vector2d& x1, const Eigen::Vector2d& x2, const RelativePose& pose,
                const Eigen::Matrix3d& A, const ResidualSpec& spec);

//! Sum of squared residuals over idx[0..count) (all when idx is null).
double residualCost(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx, int count,
                    const RelativePose& pose, const ResidualSpec& spec);

//! a^T X^T X a / a^T a of eq. 9 for the coplanarity vector of a pose over idx[0..count) (the
//! eigenvalue when a is an eigenvector), normalised units.
double rayleighQuotient(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx,
                        int count, const RelativePose& pose);

//! RMS y-parallax of eqs. 10-11 (spec.c times the normalised value) over idx[0..count).
double yParallaxRms(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx, int count,
                    const RelativePose& pose, double c);

/** Rigorous relative orientation: Levenberg-Marquardt on the five parameters (three of a rotation
 *  increment Q <- Q exp([w]x), two of the base direction in its tangent plane) minimising the sum of
 *  squared residuals over idx[0..count). Needs count >= 5. @return the final cost; pose updated
 *  only when it decreased. `iterations` (optional) receives the iterations run. */
double refineRelativeOrientation(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2,
                                 const int* idx, int count, const ResidualSpec& spec,
                                 int maxIterations, RelativePose& pose, int* iterations = nullptr);

// ---- cheirality, canonicalisation, base sign (3.(7) and its fix) --------------------------------

/** Depths of a correspondence: lambda1 u1 = lambda2 Q u2 + b (least squares, eq. 1 in the left
 *  frame). @return false when the rays are parallel (no finite intersection). */
bool triangulate(const Eigen::Vector2d& x1, const Eigen::Vector2d& x2, const RelativePose& pose,
                 double& lambda1, double& lambda2);

//! Correspondences of idx[0..count) with both depths positive (in front of both cameras).
int pointsInFront(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx, int count,
                  const RelativePose& pose);

/** Chooses among the four poses of one coplanarity matrix, (+-b, Q) and (+-b, R_b(pi) Q), the one
 *  with the most correspondences in front of both cameras, and stores it in pose (B = +1 is then
 *  canonical; m33 >= 0 follows from modelRotations()). @return the number in front; the caller
 *  requires a majority. */
int resolveCheirality(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx,
                      int count, RelativePose& pose);

/** The paper's rule of 3.(7): the sign of B from the model Z of the points (B > 0 when most model
 *  points have Z < 0); flips b accordingly. No twist check: this is the selection with a hole. */
void baseSignFromModelZ(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx,
                        int count, RelativePose& pose);

/** Best rotation-only fit u1 ~ Q u2 (no base) and its RMS angular residual in radians: about 0
 *  when the two images are related by a pure rotation (zero base). */
double rotationOnlyRms(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* idx,
                       int count);

// ---- the whole method ---------------------------------------------------------------------------

enum class Selection
{
    Cheirality,  //!< refine, keep the majority-in-front pose of the four, canonicalise (default)
    Paper        //!< refine, base sign from the model Z, lowest residual (the paper, with its hole)
};

struct PipelineOptions
{
    LinearOptions linear;
    double yParallaxThreshold = 2.0 / 45.0;  //!< Th_Dy of eq. 11, normalised units (2 mm / 45 mm)
    double tolerance = 0.3;                  //!< eqs. 17 and 23
    ResidualSpec residual;
    bool refine = true;
    int maxIterations = 30;
    int sampleIterations = 2;  //!< solveSample: refinement iterations on the sample itself
    Selection selection = Selection::Cheirality;
    /** Solutions whose cost is within a factor 1 + ambiguityWindow sqrt(2 / (count - 5)) of the
     *  best (three standard deviations of a chi-square with count - 5 degrees of freedom for 3)
     *  fit the data equally well (the planar ambiguity): the one of them with the smallest
     *  y-parallax (eq. 10) is put first. 0: order by cost only. Cheirality selection only. */
    double ambiguityWindow = 3.0;
};

//! One closed-form approximation (a distinct angle set of eqs. 15-23).
struct Approximation
{
    RelativeAngles angles = RelativeAngles::Zero();
    int eigenIndex = 0;  //!< rank of its eigenvector (0 = smallest); -1 span search, -2 given
    int solution = -1;   //!< index into PipelineResult::solutions it led to, -1 if rejected
};

struct Solution
{
    RelativePose pose;                                      //!< canonical
    RelativeAngles angles = RelativeAngles::Zero();         //!< anglesFromPose(pose)
    RelativeAngles approximation = RelativeAngles::Zero();  //!< refined from (first source)
    double cost = 0;          //!< sum of squared residuals (image units^2)
    double rms = 0;           //!< sqrt(cost / count)
    double yParallaxRms = 0;  //!< eqs. 10-11, image units
    int eigenIndex = 0;       //!< smallest eigenvector rank among its sources (-1, -2: none)
    unsigned sources = 0;     //!< bit k: an approximation of eigenvector k converged here
    int inFront = 0;          //!< correspondences in front of both cameras
    int iterations = 0;       //!< refinement iterations (of the first source)
};

struct PipelineResult
{
    LinearSolution linear;
    double threshold = 0;  //!< Th of eq. 12 (normalised units)
    int candidates = 0;    //!< eigenvectors with lambda < Th (the smallest one always counts)
    std::vector<Approximation> approximations;
    std::vector<Solution> solutions;  //!< best (lowest cost) first
};

/** The relative orientation of section 3 on all `count` correspondences: linear step, every
 *  eigenvector under Th, every angle set of its decomposition (and of the essential matrices of
 *  the near-null span when the system is rank-deficient), refinement, selection, duplicates
 *  merged, best first. `extra` poses (e.g. a RANSAC model) join the approximations (eigenIndex
 *  -2). @return false when the linear step failed (non-finite input); solutions may be empty. */
bool solveRelativeOrientation(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, int count,
                              const PipelineOptions& options, PipelineResult& result,
                              const RelativePose* extra = nullptr, int extraCount = 0);

/** The minimal (eight-point) solver of the RANSAC estimator: the linear step on the sample, every
 *  eigenvector under Th (and the essential matrices of their span when there are several: a
 *  planar sample), their angle sets, each refined on the sample (options.sampleIterations),
 *  cheirality on the sample (majority), duplicates merged. @return the poses written (<= capacity). */
int solveSample(const Eigen::Vector2d* x1, const Eigen::Vector2d* x2, const int* sample,
                int sampleSize, const PipelineOptions& options, RelativePose* out, int capacity);

}  // namespace core
}  // namespace resection
}  // namespace cv

#endif
