// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The Grafarend-Shan (1997) twin P4P kernels: pure Eigen, no cv:: glue, no exceptions; no heap
// allocation per unknown point (step one reserves one small vector for the P3P solutions). Equation and box numbers are the paper's; corrections are those of doc/twin_p4p.md.
// Conventions: a station (camera or theodolite) frame is any right-handed frame with its origin at
// the perspective centre; rays point from the centre towards the points and may have any nonzero
// length (photogrammetric (x, y, -f), OpenCV (x/z, y/z, 1), theodolite unit vectors). Internally
// the rays are normalised, so a length ratio s of the paper is the distance to the point itself.
#ifndef OPENCV_RESECTION_TWIN_P4P_CORE_HPP
#define OPENCV_RESECTION_TWIN_P4P_CORE_HPP

#include <Eigen/Core>

namespace cv {
namespace resection {
namespace core {

using Matrix34d = Eigen::Matrix<double, 3, 4>;

//! How the length ratios (s_l, s_r) of one unknown point are found; values of TwinP4PMethod.
enum class TwinMethod
{
    VirtualBasis = 0,  //!< largest known triangle + virtual apex; Euclidean least squares, midpoint
    LeastSquares = 1,  //!< the known tetrahedron; all four equations in least squares, midpoint
    Paper = 2          //!< the known tetrahedron; Delta_1 and Delta_2 only (Box 2.4), Lambda left
};

//! How the equations Delta_i(l) = Delta_i(r) are weighted in the least-squares methods.
enum class TwinWeighting
{
    Euclidean = 0,  //!< the gap between the two mapped rays in object space (midpoint)
    //! the four Delta equations unweighted (doc/twin_p4p.md, "Least squares on all four equations")
    Delta = 1
};

/** The affine frame of a tetrahedron B_1..B_4 (Box 1.1): the volume coordinates of a point P,
 *  Delta_i(P) = 4x4 determinant of (B with column i replaced by P, last row ones) (eqs. 1.8-1.11),
 *  are affine in P: Delta_i(P) = alpha_i + g_i . (P - centroid). Delta = sum alpha_i (eq. 1.12),
 *  Lambda_i = Delta_i / Delta (eq. 1.7). */
struct TetrahedronFrame
{
    Eigen::Vector3d centroid;
    Eigen::Vector4d alpha;  //!< Delta_i at the centroid (= Delta / 4)
    Matrix34d g;            //!< gradients of Delta_i (columns); they sum to zero
    double delta = 0.0;     //!< Delta (eq. 1.12), six times the signed volume

    //! Builds the frame; false when a coordinate is not finite.
    bool build(const Matrix34d& B);
    //! Delta_1..Delta_4 of P (eqs. 1.8-1.11).
    Eigen::Vector4d deltas(const Eigen::Vector3d& P) const
    {
        return alpha + g.transpose() * (P - centroid);
    }
};

//! The indices of the three known points other than m, in increasing order.
inline void tripleWithout(int m, int* idx)
{
    int n = 0;
    for (int k = 0; k < 4; ++k)
        if (k != m)
            idx[n++] = k;
}

/** Shape figure of a tetrahedron: its smallest height (6 vol / (2 largest face area)) over its
 *  longest edge, divided by that ratio of the regular tetrahedron, sqrt(2/3): 1 for the regular
 *  tetrahedron, 0 for coplanar points. Returns 0 for degenerate or non-finite input. */
double tetrahedronShape(const Matrix34d& B);

/** Barycentric (Moebius) coordinates of P w.r.t. the tetrahedron B (eqs. 1.6-1.12), computed as
 *  determinant ratios in coordinates reduced to the centroid. False (lambda untouched) when the
 *  tetrahedron is flat to working precision (shape figure below 1e-12) or input is not finite. */
bool barycentricCoordinates(const Matrix34d& B, const Eigen::Vector3d& P, Eigen::Vector4d& lambda);

/** Step one of Box 3.1: the distances D_1..D_4 from a station to the four known points.
 *  @param X      the known points (columns), object coordinates
 *  @param rays   the station-frame rays towards them (columns, any nonzero length)
 *  @param refine false: Box 3.1 step one literally (the perspective centre by the resection of
 *                points 1-3 with core::solveP3PZengWang, the fourth point's ray choosing the
 *                solution, then D_j = |X_j - centre|, eq. 2.8); true: Grunert on each of the four
 *                triples, every solution completed by the left-out point's cosine-law equations
 *                and refined by Gauss-Newton on all six (weighted to angle units), the smallest
 *                residual kept.
 *  @param D      output distances
 *  @param rms    optional output: RMS angle residual (radians) of the six cosine-law equations
 *  @return false when no solution exists (degenerate rays or points, non-finite input).
 *  With refine, only angles between rays are used: the result is the same for reversed or
 *  mirrored rays (the literal step's fourth-point test and centre are not). */
bool knownPointDistances(const Matrix34d& X, const Matrix34d& rays, bool refine, Eigen::Vector4d& D,
                         double* rms = nullptr);

//! Status of TwinIntersector::init().
enum class TwinStatus
{
    Ok = 0,
    NotFinite = 1,
    BadDistances = 2,  //!< a distance is not positive
    FlatTetrahedron =
        3,         //!< the known points are coplanar to working precision (Paper, LeastSquares)
    Collinear = 4  //!< no triangle of the known points has an area (any method)
};

/** The intersection part of the twin P4P (Boxes 2.3-2.5, eqs. 2.10-2.27 corrected, 1.5): built once
 *  per stereo pair from the known points, their rays and distances in both stations; then
 *  intersect() gives one unknown point from its two rays, without any orientation parameter. */
class TwinIntersector
{
public:
    /** @param X   known points (columns), object coordinates
     *  @param rl  rays of the known points in the left station frame (columns)
     *  @param dl  distances from the left station to the known points (step one)
     *  @param rr  the same in the right station
     *  @param dr  the same in the right station
     *  @param method   see TwinMethod
     *  @param weighting the least-squares weighting (ignored by Paper) */
    TwinStatus init(const Matrix34d& X, const Matrix34d& rl, const Eigen::Vector4d& dl,
                    const Matrix34d& rr, const Eigen::Vector4d& dr, TwinMethod method,
                    TwinWeighting weighting);

    /** One unknown point from its rays in the left and right station (any nonzero length).
     *  @param X        output object coordinates (always finite for finite input)
     *  @param quality  output: rcond of the column-scaled system in (s_l, s_r) (tan of half the
     *                  angle between its columns; for the Euclidean form the intersection angle)
     *                  times the shape figure of the basis; 0 when singular or when the solution
     *                  puts the point behind a station (s <= 0)
     *  @param gap      output: distance between the two mapped rays' points (object units)
     *  @param sl       optional output: the paper's length ratio s_l = distance / |rayL| (eq. 2.3)
     *  @param sr       optional output: s_r = distance / |rayR| (eq. 2.4)
     *  @return false when the system has no finite solution (e.g. parallel rays): X is then the
     *          centroid of the basis, a placeholder that the caller must not return as a point */
    bool intersect(const Eigen::Vector3d& rayL, const Eigen::Vector3d& rayR, Eigen::Vector3d& X,
                   double& quality, double& gap, double* sl = nullptr, double* sr = nullptr) const;

    //! Shape figure of the basis tetrahedron (tetrahedronShape), object space.
    double basisShape() const { return shape_; }
    //! Indices of the known points forming the basis triangle of the virtual basis (else 0, 1, 2).
    const int* triangle() const { return tri_; }

private:
    // Camera-frame side of one station: Delta_i^c(s) = a_i + s (g_i . w) for the point s w, and the
    // affine map to object space X = o + M P (X = sum Lambda_i X_i, eq. 1.5).
    struct Station
    {
        TetrahedronFrame frame;
        Eigen::Vector4d a;  // Delta_i at the perspective centre (s = 0)
        Eigen::Matrix3d M;  // linear part of the camera -> object affine map
        Eigen::Vector3d o;  // the image of the perspective centre
    };

    // The status of a flat basis: Collinear for the virtual basis, else FlatTetrahedron.
    TwinStatus flatStatus() const;
    // Fills one station from its basis tetrahedron (station frame), after objectReduced_.
    TwinStatus setUpStation(const Matrix34d& basis, Station& st) const;

    TwinMethod method_ = TwinMethod::VirtualBasis;
    TwinWeighting weighting_ = TwinWeighting::Euclidean;
    Station left_, right_;
    Eigen::Vector3d objectCentroid_;
    Matrix34d objectReduced_;  // basis points minus objectCentroid_
    double shape_ = 0.0;
    int tri_[3] = {0, 1, 2};
};

}  // namespace core
}  // namespace resection
}  // namespace cv

#endif
