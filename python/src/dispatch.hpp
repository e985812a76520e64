// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// One Python call of a bound function as cv2 runs it: overload resolution over the generated
// variants, and the exceptions it raises (resection.error, TypeError, OverflowError, ValueError).
#ifndef RESECTION_PYTHON_DISPATCH_HPP
#define RESECTION_PYTHON_DISPATCH_HPP

#include <pybind11/pybind11.h>

#include <vector>

#include "api.hpp"
#include "call.hpp"
#include "convert.hpp"

namespace resection_py {

//! Creates resection.error (a subclass of cv2.error when cv2 was imported first) as m.error.
void registerErrorType(py::module_& m);

//! The exception cv2 raises for a failed argument conversion outside overload resolution.
[[noreturn]] void raiseConvError(const ConvError& e);

/** Tries the overloads of `f` (and their UMat variants) in order with `impls[k]` the
implementation of variant k; the first whose arguments convert is the result. */
py::object dispatch(const ApiFunction& f, const std::vector<Impl>& impls, const py::args& args,
                    const py::kwargs& kw);

}  // namespace resection_py

#endif
