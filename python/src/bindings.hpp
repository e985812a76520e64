// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The bindings of each public header: its structs into the module, an implementation per overload
// of its functions into the table that module.cpp checks against the headers and registers.
#ifndef RESECTION_PYTHON_BINDINGS_HPP
#define RESECTION_PYTHON_BINDINGS_HPP

#include <pybind11/pybind11.h>

#include "call.hpp"

namespace resection_py {

//! p3p.hpp (module_p3p.cpp): ExteriorOrientation, P3PParams; P3P, Pope, critical curve.
void registerP3P(py::module_& m, ImplMap& f);
//! ransac.hpp and pnp_ransac.hpp (module_pnp_ransac.cpp): RansacParams, RansacReport;
//! solvePnPRansac.
void registerPnPRansac(py::module_& m, ImplMap& f);
//! relative_orientation.hpp (module_relative_orientation.cpp).
void registerRelativeOrientation(py::module_& m, ImplMap& f);
//! absolute_orientation.hpp (module_absolute_orientation.cpp): SimilarityReport; the similarity.
void registerAbsoluteOrientation(py::module_& m, ImplMap& f);
//! angles.hpp (module_angles.cpp): the rotation <-> angle conversions.
void registerAngles(ImplMap& f);
//! twin_p4p.hpp (module_twin_p4p.cpp): the twin P4P intersections.
void registerTwinP4P(ImplMap& f);
//! block.hpp and block_io.hpp (module_block.cpp): the block structs, orientBlock, the files.
void registerBlock(py::module_& m, ImplMap& f);
//! bundle.hpp and bundle_io.hpp (module_bundle.cpp): the bundle structs, adjustBundle, the files.
void registerBundle(py::module_& m, ImplMap& f);

}  // namespace resection_py

#endif
