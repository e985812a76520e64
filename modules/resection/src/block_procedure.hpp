// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The stages of orientBlock() (block.hpp), Hattori & Seki 4.: the reference model, the photographs
// joining it (model connection or resection), the refinement rounds and the datum.
#ifndef OPENCV_RESECTION_BLOCK_PROCEDURE_HPP
#define OPENCV_RESECTION_BLOCK_PROCEDURE_HPP

#include "block_core.hpp"
#include "opencv2/resection/pnp_ransac.hpp"

namespace cv {
namespace resection {
namespace block {

//! Pairs tried for an automatic reference model.
constexpr int kReferenceAttempts = 4;

//! The options of the procedure, checked and in internal units.
struct Settings
{
    double threshold = 0;  //!< pixels
    double minAngle = 0;   //!< radians
    double maxConvergenceDeg = 0;
    int minCommon = 8;
    int minModel = 6;
    bool resection = true;   //!< the resection route is allowed
    bool connection = true;  //!< the model-connection route is allowed
    RansacParams ransac;
    bool verbose = false;
};

Settings readSettings(const BlockOptions& options, const std::vector<Camera>& cams);

/** The reference model (4.(1)): the given pair, or the automatic choice, oriented and its
 *  candidates told apart by the other photographs. Throws when no pair can start the block. */
Model startReference(const Tracks& t, const std::vector<Camera>& cams, const Settings& s,
                     const Vec2i& requested, Vec2i& used);

/** Orients photograph j into the model by the better of model connection and resection, and
 *  intersects its new points. @return false (m.info[j].reason set) when neither works. */
bool addPhotograph(const Tracks& t, const std::vector<Camera>& cams, const Settings& s, Model& m,
                   int j, double& connectionRms);

//! The next photograph of the automatic order: of those not oriented and not failed since the
//! model last grew, the one that sees the most model points; -1 when none is left.
int nextPhotograph(const Tracks& t, const Model& m, const Settings& s);

//! Rounds of pose refinement of every photograph and re-intersection of every point.
void refineBlock(const Tracks& t, const std::vector<Camera>& cams, const Settings& s, Model& m,
                 int rounds);

}  // namespace block
}  // namespace resection
}  // namespace cv

#endif  // OPENCV_RESECTION_BLOCK_PROCEDURE_HPP
