// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Generators of the block stage: absolute_orientation.hpp (fuzz_absolute.cpp), angles.hpp
// (fuzz_angles.cpp), block.hpp (fuzz_block.cpp), block_io.hpp (fuzz_block_io.cpp), bundle.hpp
// (fuzz_bundle.cpp), bundle_io.hpp (fuzz_bundle_io.cpp). Registered at the end of the entry table (fuzz_entries.cpp).
#ifndef RESECTION_FUZZ_BLOCK_HPP
#define RESECTION_FUZZ_BLOCK_HPP

#include "fuzz_entries.hpp"

namespace rfuzz {

// ---- absolute_orientation.hpp (fuzz_absolute.cpp) -----------------------------------------------------------
void fuzzEstimateSimilarity3D(Tape& t, Call& c);
void fuzzEstimateSimilarity3DReport(Tape& t, Call& c);
void fuzzEstimateSimilarity3DRansac(Tape& t, Call& c);
void fuzzEstimateSimilarity3DRansacReport(Tape& t, Call& c);
// ---- angles.hpp (fuzz_angles.cpp) -------------------------------------------------------------
void fuzzRotationToAngles(Tape& t, Call& c);
void fuzzAnglesToRotation(Tape& t, Call& c);
void fuzzRotationToAnglesCv(Tape& t, Call& c);
void fuzzAnglesToRotationCv(Tape& t, Call& c);
// ---- block.hpp (fuzz_block.cpp: the blocks; fuzz_orient_block.cpp: the call, its checks) ----
void fuzzOrientBlock(Tape& t, Call& c);
/** A block of photographs for orientBlock and the block files: the truth (points X, rotations R
world -> camera, centres C), the observation rows, and the arguments built from them. */
struct BlockCase
{
    int images = 0, points = 0, shape = 0, noise = 0;
    std::vector<cv::Vec3d> X;
    std::vector<cv::Matx33d> R;  // truth, world -> camera
    std::vector<cv::Vec3d> C;
    std::vector<std::vector<double>> rows;  // (image, id, x, y)
    std::vector<cv::resection::BlockCamera> cameras;
    cv::resection::BlockOptions options;
    InputArg obs, control;
    std::vector<double> seen;  // observations as the callee sees them, 4 per row (-1 rows: bad)
    int seenRows = -1;
    double idBase = 0, idStep = 1;  // the id of point p is idBase + idStep * p
    bool clean = true;  // noise-free, no edits, valid options, CV_64F: the truth is checked
};
/** The arguments of an orientBlock call from the tape, in its tape order: scene, rows (with
hostile edits), the observations argument, cameras, options, control points; marks what it built. */
void pickBlock(Tape& t, Call& c, BlockCase& b);
//! A clean noise-free block of general, plane or huge shape, CV_64F, without control: its result
//! must have the relative geometry of the truth.
bool exactBlock(const BlockCase& b);
//! Camera at C looking at the origin, rolled (OpenCV frame, world -> camera).
cv::Matx33d lookAtOrigin(const cv::Vec3d& C, double roll);
// ---- block_io.hpp (fuzz_block_io.cpp) -----------------------------------------------------------
void fuzzReadBlock(Tape& t, Call& c);
void fuzzWriteBlock(Tape& t, Call& c);
void fuzzWriteBlockResult(Tape& t, Call& c);
void fuzzReadBlockResult(Tape& t, Call& c);
void fuzzWriteColmapModel(Tape& t, Call& c);
// ---- bundle_io.hpp (fuzz_bundle_io.cpp) ---------------------------------------------------------
void fuzzWriteBundleResult(Tape& t, Call& c);
void fuzzWriteBundleColmap(Tape& t, Call& c);
// ---- bundle.hpp (fuzz_bundle.cpp) ---------------------------------------------------------------
void fuzzInteriorToOpenCV(Tape& t, Call& c);
void fuzzInteriorFromOpenCV(Tape& t, Call& c);
void fuzzAdjustBundle(Tape& t, Call& c);
void fuzzInteriorFromBlockCamera(Tape& t, Call& c);
//! An interior orientation: a consumer camera in mm or a camera in pixels; one field hostile
//! (marked BAD_PARAM / BAD_NONFINITE).
cv::resection::InteriorOrientation pickInterior(Tape& t, Call& c, const char* name);

/** Independent reference of angles.hpp: M of (Omega, Phi, Kappa) in a fixed order from the
elementary passive matrices [w] = Rx(-w), [p] = Ry(-p), [k] = Rz(-k) (Hattori & Seki eq. 13). */
cv::Matx33d referenceRotation(const cv::Vec3d& angles, int order);

}  // namespace rfuzz

#endif
