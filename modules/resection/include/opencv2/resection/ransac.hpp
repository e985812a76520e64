// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The parameters and the report shared by the RANSAC front ends (solvePnPRansac in pnp_ransac.hpp,
// findRelativeOrientation in relative_orientation.hpp).
// Convention, stated once: residuals and thresholds are in pixels (of the undistorted image).
#ifndef OPENCV_RESECTION_RANSAC_HPP
#define OPENCV_RESECTION_RANSAC_HPP

#include <opencv2/core.hpp>

namespace cv {
namespace resection {

//! @addtogroup resection_robust
//! @{

//! How RANSAC scores a model.
enum RansacScore
{
    RANSAC_SCORE_MSAC = 0,         //!< truncated quadratic: sum of min(e^2, threshold^2) (default)
    RANSAC_SCORE_INLIER_COUNT = 1  //!< Fischler-Bolles: the number of points within the threshold
};

//! Why a RANSAC loop stopped (RansacReport::stopReason). N is the number of correspondences, s the
//! sample size, p the confidence, m the minimum support (see RansacParams), a = 1 - 1/1000 the
//! probability that the model of an outlier-free sample survives the SPRT's early rejection (see
//! RansacParams).
enum RansacStopReason
{
    //! No loop ran: a default-constructed report.
    RANSAC_STOP_NONE = 0,
    //! A model with at least m inliers was found, and k = log(1 - p) / log(1 - a P) samples were
    //! drawn for its I inliers (P = C(I, s) / C(N, s)): the normal end of a successful run.
    RANSAC_STOP_CONFIDENCE = 1,
    //! params.maxIterations samples were drawn before any other criterion was met.
    RANSAC_STOP_MAX_ITERATIONS = 2,
    //! log(1 - p) / log(1 - a / C(N, s)) samples (at most ceil(C(N, s) ln(1 / (1 - p)) / a)) were
    //! drawn: each of the C(N, s) distinct samples has then been drawn (and its model accepted)
    //! with probability p.
    RANSAC_STOP_ALL_SAMPLES = 3,
    //! Degenerate data: every sample drawn was degenerate (repeated or collinear points), or a run
    //! of log(1 - p) / log(1 - 1e-5) degenerate samples in a row (690,000 at p = 0.999) showed that
    //! fewer than 1 sample in 10^5 is non-degenerate.
    RANSAC_STOP_DEGENERATE = 4,
    //! No model reached the minimum support m after the log(1 - p) / log(1 - a C(m, s) / C(N, s))
    //! samples that would have drawn an outlier-free sample of such a model with probability p.
    RANSAC_STOP_NO_SUPPORT = 5,
    //! The minimum support exceeds N (e.g. a threshold so large that chance explains every point
    //! as an inlier): no model can succeed, nothing was solved; the loop stopped at its first
    //! non-degenerate sample (degenerate data end as RANSAC_STOP_DEGENERATE instead).
    RANSAC_STOP_SUPPORT_UNREACHABLE = 6,
    //! findRelativeOrientation only: the loop ended, but the inliers of the model fit a pure
    //! rotation (no parallax): the base is undetermined and the run fails. relativeOrientation,
    //! whose points are all inliers, throws for the same data instead.
    RANSAC_STOP_ZERO_BASE = 7
};

/** @brief Parameters of the Fischler-Bolles RANSAC front ends (solvePnPRansac,
findRelativeOrientation).

Every model is scored with Wald's sequential probability ratio test (SPRT; Matas & Chum 2005,
Chum & Matas 2008): its points are checked in a random order and it is rejected as soon as the
likelihood ratio of "bad model" (a point is within the threshold with probability delta) to "good
model" (probability epsilon) exceeds A = 1000. epsilon is the inlier share of the best model so far
(once it has the minimum support m), before that the least share the loop can find within
maxIterations samples; delta is estimated from the rejected models. A bad model so costs a few
dozen residuals instead of N, and the model of an outlier-free sample is rejected with probability
at most 1/A: every bound below multiplies the probability of an outlier-free sample by
a = 1 - 1/A (Chum & Matas 2008).

With N correspondences and samples of s (3 for solvePnPRansac, whose fourth-point check selects
among the solutions of the three and vetoes no sample; 8 for findRelativeOrientation), the loop
stops at the first of (RansacReport::stopReason says which):
- confidence: k = log(1 - confidence) / log(1 - a P) samples for the I inliers of the best model
  so far, once I reaches the minimum support m; P = C(I, s) / C(N, s) is the probability that s
  distinct points out of N are all inliers (w^s, w = I / N, for large N);
- no support: the same k for m inliers while no model has m. m is the least support that chance
  does not explain (at 1 %) over the models these samples could score, from the share of the image
  a wrong model's threshold region covers (solvePnPRansac: the threshold disc in the bounding box
  of the pixels; findRelativeOrientation: a band of half-width sqrt(2) threshold about an epipolar
  line in each image); a model with fewer inliers would not be returned, and one with m would have
  been found after these samples with the given confidence;
- all samples: log(1 - confidence) / log(1 - a / C(N, s)) samples, after which every distinct
  sample has been drawn with the given confidence (the bound above for m = s);
- degenerate data: log(1 - confidence) / log(1 - 1e-5) degenerate samples in a row;
- maxIterations.
So every call terminates, also with maxIterations = INT_MAX, and says why. The bounds grow as
C(N, s) / C(m, s), though: on pure outliers with maxIterations = INT_MAX, solvePnPRansac stops
after 3,413 samples at N = 40 and 55,902 at N = 100 (0.4 s), findRelativeOrientation after 12,150
at N = 40 (0.3 s) and ~822,000 at N = 100 (~45 s); beyond that, e.g. N = 1000 with s = 8, only
maxIterations bounds the run in practice. Degenerate data stop within 690,773 samples (< 0.1 s).
*/
struct CV_EXPORTS_W_SIMPLE RansacParams
{
    CV_WRAP RansacParams();

    //! Inlier threshold on the reprojection error, in pixels, at least 1e-9 (below that the
    //! rounding of the residuals leaves no inlier). Default 2.
    CV_PROP_RW double threshold;
    //! Probability of drawing at least one outlier-free sample, in (0, 1). Default 0.999.
    CV_PROP_RW double confidence;
    //! Upper bound on the number of samples (> 0). Default 10000.
    CV_PROP_RW int maxIterations;
    /** Seed of the random sampler: the same seed gives the same draws, and so the same answer, on
    every platform, compiler and standard library and on any thread. The sampler is specified in
    full: SplitMix64 (Steele, Lea & Flood 2014) with the seed (as a 64-bit two's complement) as its
    state, and each index in [0, N) by Lemire's multiply-shift with rejection on the upper 32 bits of
    an output (no std::uniform_int_distribution, whose mapping differs between libstdc++, libc++
    and MSVC). Default 0. */
    CV_PROP_RW int64 seed;
    //! RansacScore: RANSAC_SCORE_MSAC (default) or RANSAC_SCORE_INLIER_COUNT.
    CV_PROP_RW int score;
    //! Local optimisation: re-estimate every new best model from its inliers (nonlinear least
    //! squares on the reprojection error) and re-score it. Default true.
    CV_PROP_RW bool localOptimization;
    //! Final nonlinear refinement on all inliers of the best model. Default true.
    CV_PROP_RW bool refine;
    /** Fourth-point check (Zeng & Wang; Fischler & Bolles): a fourth correspondence (a seeded
    function of the three of the sample) selects among the P3P's up to four solutions those it
    supports (within the threshold), and only these are scored; when it supports none, all are.
    It vetoes no sample, so it costs no sampling probability (the samples are of three either
    way, and the same draws): it only saves the scoring of wrong solutions when a clean sample's
    fourth point is an inlier. Default true. */
    CV_PROP_RW bool fourthPointCheck;
};

//! @brief What a RANSAC run did.
struct CV_EXPORTS_W_SIMPLE RansacReport
{
    CV_WRAP RansacReport();

    CV_PROP_RW int iterations;         //!< samples drawn
    CV_PROP_RW int degenerateSamples;  //!< samples rejected before solving (repeated/collinear)
    //! models scored (on all points, or until the SPRT rejected them)
    CV_PROP_RW int modelsScored;
    CV_PROP_RW int localOptimizations;  //!< local optimisation runs
    CV_PROP_RW int inlierCount;         //!< inliers of the returned pose
    CV_PROP_RW double rmsError;         //!< RMS reprojection error of those inliers, pixels
    CV_PROP_RW bool success;            //!< whether a pose was returned
    //! RansacStopReason: why the loop stopped (RANSAC_STOP_NONE in a default-constructed report).
    CV_PROP_RW int stopReason;
    //! The least number of inliers a returned pose needs: the front end's support beyond chance
    //! (see RansacParams) for the models actually scored; a run with fewer returns false.
    CV_PROP_RW int minimumSupport;
};

//! @}

}  // namespace resection
}  // namespace cv

#endif
