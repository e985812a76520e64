// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// From adjustBundle()'s inputs to the Network of the solver: which photographs and points take
// part, the datum (control, minimal constraints, free network) and the redundancy.
#ifndef OPENCV_RESECTION_BUNDLE_NETWORK_HPP
#define OPENCV_RESECTION_BUNDLE_NETWORK_HPP

#include <vector>

#include "block_core.hpp"
#include "bundle_solver.hpp"

namespace cv {
namespace resection {
namespace bundle {

//! The network and what did not enter it.
struct Setup
{
    Network net;
    int datum = BUNDLE_DATUM_FREE;  //!< the datum used (never AUTO)
    std::vector<int> weakPoints;    //!< ids of observed points not adjusted
    int unknowns = 0;               //!< parameters estimated
    int redundancy = 0;
};

//! Checks every option, naming the field and the value.
void checkOptions(const BundleOptions& o);

/** The network of the adjusted photographs and points, at the approximations (transformed onto
 *  the control points when the datum is the control), with its datum. Throws naming the
 *  argument and the value for bad input, a datum the block cannot give, or no redundancy. */
Setup buildNetwork(const block::Tracks& t, const std::vector<InteriorOrientation>& cameras,
                   InputArray controlPoints, const std::vector<BlockImage>& approximations,
                   InputArray pointIds, InputArray points, const BundleOptions& o);

/** The free network's datum: the similarity of the adjusted points onto `reference` (the
 *  approximations) applied to every point and photograph (inner constraints over the points). */
void alignToReference(Network& net, const std::vector<std::array<double, 3>>& reference);

}  // namespace bundle
}  // namespace resection
}  // namespace cv

#endif
