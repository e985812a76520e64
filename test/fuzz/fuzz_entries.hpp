// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The fuzzed entry points (every CV_EXPORTS_W function of the four public headers) and the
// helpers their generators share.
#ifndef RESECTION_FUZZ_ENTRIES_HPP
#define RESECTION_FUZZ_ENTRIES_HPP

#include <opencv2/resection.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_args.hpp"
#include "fuzz_oracle.hpp"
#include "fuzz_scene.hpp"
#include "fuzz_tape.hpp"

namespace rfuzz {

//! A fuzzed entry point: builds its arguments from the tape, calls, checks.
struct Entry
{
    const char* name;
    void (*run)(Tape& t, Call& c);
};

/** The entry points in tape order: byte 0 of a tape selects entries()[byte % size]. Append new
entries at the end only (the order is part of the tape format). */
const std::vector<Entry>& entries();

//! Index of an entry by name, -1 if none.
int entryIndex(const char* name);

/** Decodes and runs one tape: byte 0 picks the entry, the rest its arguments. The call's outcome
and findings are in `call`. @return the entry index. */
int runTape(const uint8_t* data, size_t size, Call& call);

// ---- p3p.hpp (fuzz_p3p.cpp, fuzz_critical.cpp) -----------------------------------------------
void fuzzSpaceResection(Tape& t, Call& c);
void fuzzSolveP3P(Tape& t, Call& c);
void fuzzPopeToRotationMatrix(Tape& t, Call& c);
void fuzzRotationMatrixToPope(Tape& t, Call& c);
void fuzzExteriorOrientationToRvecTvec(Tape& t, Call& c);
void fuzzExteriorOrientationFromRvecTvec(Tape& t, Call& c);
void fuzzCriticalConic(Tape& t, Call& c);
void fuzzCriticalCurveAngle(Tape& t, Call& c);
void fuzzCriticalConicPixels(Tape& t, Call& c);
void fuzzCriticalCurveAnglePixels(Tape& t, Call& c);
// ---- pnp_ransac.hpp (fuzz_pnp_ransac.cpp) ---------------------------------------------------------------
void fuzzSolvePnPRansac(Tape& t, Call& c);
void fuzzSolvePnPRansacReport(Tape& t, Call& c);
// ---- relative_orientation.hpp (fuzz_relative.cpp, fuzz_relative_rt.cpp) ------------------------------------
void fuzzRelativeOrientation(Tape& t, Call& c);
void fuzzRelativeOrientationReport(Tape& t, Call& c);
void fuzzRelativeOrientationPhotogrammetric(Tape& t, Call& c);
void fuzzFindRelativeOrientation(Tape& t, Call& c);
void fuzzFindRelativeOrientationReport(Tape& t, Call& c);
void fuzzRelativeOrientationToRt(Tape& t, Call& c);
void fuzzRelativeOrientationFromRt(Tape& t, Call& c);
void fuzzRelativeOrientationFromAngles(Tape& t, Call& c);
// ---- twin_p4p.hpp (fuzz_twin_p4p.cpp) ---------------------------------------------------
void fuzzKnownPointDistances(Tape& t, Call& c);
void fuzzIntersectTwinP4P(Tape& t, Call& c);
void fuzzIntersectBarycentric(Tape& t, Call& c);
void fuzzIntersectTwinP4PTheodolite(Tape& t, Call& c);
void fuzzBarycentricCoordinates(Tape& t, Call& c);

// ---- shared helpers (fuzz_entries.cpp) ----------------------------------------------------------
//! A point count from a 16-entry table (one byte, Tape::choose with `good` ordinary entries); a
//! negative entry -k means between(k, min(1000, 3k + 10)).
int pickCount(Tape& t, const int (&table)[16], int good = 16);
//! Marks BAD_COUNT when a layout's count is outside [lo, hi], BAD_MISMATCH when a and b differ.
void classifyCounts(Call& c, const InputArg& a, const InputArg& b, int lo, int hi);
//! With probability 1/16 the second array loses or gains a point (a size mismatch).
void maybeMismatch(Tape& t, Call& c, std::vector<double>& coords, int dims);
/** Marks BAD_RANGE when a pixel's ray slope, (u - cx) / fx or (v - cy) / fy as the callee sees
pixels and K, clearly exceeds the supported 1e8 (by 10x); not with non-zero distortion (the slope
is that of the undistorted point, which this does not model). */
void markSlopes(Call& c, const InputArg& pixels, const InputArg& K, const InputArg& dist,
                const std::string& name);
//! The same for image coordinates with principal distance f: x / f, y / f.
void markSlopes(Call& c, const InputArg& coords, double f, const std::string& name);

//! Photogrammetric image coordinates (x, y) = (u, -v) of pixels seen with K = diag(f, f, 1).
std::vector<double> photoCoords(const Scene& s, int view);
//! 3x3 row-major values form a rotation to within tol (orthonormal, det +1).
bool isRotation(const double* R, double tol);
//! Principal distance from the tape: ordinary in [1, 5000) or 0, -f, NaN, 1e300, 1e-300, denormal;
//! marks BAD_FOCAL / BAD_NONFINITE. `project` gets a usable value for the scene.
double pickPrincipalDistance(Tape& t, Call& c, const char* name, double& project);
//! Scale factor 1 (mostly), 1e140, 1e-140 (inside the supported range), 1e150, 1e-150, 1e300,
//! 1e-300 from one byte.
double pickScale(Tape& t);
/** A rotation matrix from the tape: random (most), 180 degrees, 180 degrees - 1e-9, identity,
diag(1,-1,-1), x(1+1e-7); and not rotations (valid = false): a reflection, a random matrix,
x1e300. */
cv::Matx33d pickRotationMatrix(Tape& t, Call& c, Rng& rng, bool& valid);
//! A random exterior orientation (rotation, station in [-10, 10]^3, pope of R).
cv::resection::ExteriorOrientation randomExteriorOrientation(Rng& rng);
//! Sets eo.pope from eo.R (rotationMatrixToPope), as the struct documents them equal.
void consistentPope(cv::resection::ExteriorOrientation& eo);
//! The doubles of an exterior orientation (station, R, pope, n, fourthPointError) and back.
std::vector<double> eoValues(const cv::resection::ExteriorOrientation& eo);
void setEoValues(cv::resection::ExteriorOrientation& eo, const std::vector<double>& v);
/** One view of a control-point scene and its arguments (solveP3P, knownPointDistances): the
count from `counts`, camera, distortion, scene, specials on both coordinate sets, a possible size
mismatch, then the object, image and camera arguments, read from the tape in that order (stored
tapes depend on it). The count and slope marks are left to the caller. */
struct SingleView
{
    Scene scene;
    std::vector<double> objectCoords;  //!< as passed, specials included
    InputArg object, image, camera, distortion;
};
SingleView pickSingleView(Tape& t, Call& c, const int (&counts)[16], int good,
                          const std::string& objectName, const std::string& objectTag);

//! Marks the inputs of an exterior orientation that the functions read: station (markValues), pope
//! (markPope); R, n and fourthPointError are not read.
void markExteriorOrientation(Call& c, const cv::resection::ExteriorOrientation& eo,
                             const std::string& name);
//! Checks the documented results of an exterior orientation; fourthPoint: -1 expected if false.
void checkExteriorOrientation(Call& c, const cv::resection::ExteriorOrientation& eo,
                              const std::string& name, int fourthPoint);
//! RANSAC parameters from the tape (defaults for zero bytes); marks BAD_PARAM and BAD_ENUM.
cv::resection::RansacParams pickRansacParams(Tape& t, Call& c);
/** Checks an inlier index output of a positive RANSAC result: ascending, in [0, n), at least
minCount; returns the count (-1 when not readable). */
int checkInliers(Call& c, const std::vector<cv::Mat>& arrays, int n, int minCount);
//! Checks a RansacReport against the result and the inlier count (-1: unknown).
void checkRansacReport(Call& c, const cv::resection::RansacReport& r, bool ok, int inliers);

}  // namespace rfuzz

#endif
