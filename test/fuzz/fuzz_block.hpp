// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Generators of the block stage: absolute_orientation.hpp, angles.hpp (fuzz_absolute.cpp), block.hpp
// (fuzz_block.cpp), bundle.hpp (fuzz_bundle.cpp). Registered at the end of the entry table (fuzz_entries.cpp).
#ifndef RESECTION_FUZZ_BLOCK_HPP
#define RESECTION_FUZZ_BLOCK_HPP

#include "fuzz_entries.hpp"

namespace rfuzz {

// ---- absolute_orientation.hpp (fuzz_absolute.cpp) -----------------------------------------------------------
void fuzzEstimateSimilarity3D(Tape& t, Call& c);
void fuzzEstimateSimilarity3DReport(Tape& t, Call& c);
void fuzzEstimateSimilarity3DRansac(Tape& t, Call& c);
void fuzzEstimateSimilarity3DRansacReport(Tape& t, Call& c);
// ---- angles.hpp (fuzz_absolute.cpp) -------------------------------------------------------------
void fuzzRotationToAngles(Tape& t, Call& c);
void fuzzAnglesToRotation(Tape& t, Call& c);
void fuzzRotationToAnglesCv(Tape& t, Call& c);
void fuzzAnglesToRotationCv(Tape& t, Call& c);
// ---- block.hpp (fuzz_block.cpp) -----------------------------------------------------------------
void fuzzOrientBlock(Tape& t, Call& c);
//! Camera at C looking at the origin, rolled (OpenCV frame, world -> camera).
cv::Matx33d lookAtOrigin(const cv::Vec3d& C, double roll);
// ---- bundle.hpp (fuzz_bundle.cpp) ---------------------------------------------------------------
void fuzzInteriorToOpenCV(Tape& t, Call& c);
void fuzzInteriorFromOpenCV(Tape& t, Call& c);
void fuzzAdjustBundle(Tape& t, Call& c);
void fuzzInteriorFromBlockCamera(Tape& t, Call& c);

/** Independent reference of angles.hpp: M of (Omega, Phi, Kappa) in a fixed order from the
elementary passive matrices [w] = Rx(-w), [p] = Ry(-p), [k] = Rz(-k) (Hattori & Seki eq. 13). */
cv::Matx33d referenceRotation(const cv::Vec3d& angles, int order);

}  // namespace rfuzz

#endif
