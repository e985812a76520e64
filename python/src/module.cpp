// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The standalone Python extension `resection._resection` (re-exported by the package `resection`):
// every public function and struct of cv::resection with the calling convention of OpenCV's own
// generated bindings (cv2.resection), so one Python program runs against either.
//
// The argument lists, their order, the number of required arguments, the order of the returned
// tuple and the docstrings come from the headers (api_generated.inc, written by gen_api.py at build
// time). The module_<header>.cpp files bind each header's structs and give every overload an
// implementation that only converts its arguments (in C++ declaration order, as cv2 does), calls
// the C++ function with the GIL released and stores its outputs by name; this file checks them
// against the generated tables and registers them.
#include <pybind11/pybind11.h>

#include <opencv2/core.hpp>

#include <cstdlib>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "api.hpp"
#include "bindings.hpp"
#include "call.hpp"
#include "convert.hpp"
#include "dispatch.hpp"

namespace resection_py {

namespace {

#include "api_generated.inc"

}  // namespace

const ApiStruct& apiStruct(const std::string& name)
{
    for (const auto& s : kApiStructs)
        if (name == s.name)
            return s;
    throw std::logic_error("resection: struct " + name + " missing from the headers' API table");
}

const char* fieldDoc(const ApiStruct& s, const char* field)
{
    for (const auto& f : s.fields)
        if (std::string(f.name) == field)
            return f.doc;
    throw std::logic_error(std::string("resection: field ") + s.name + "." + field +
                           " missing from the headers' API table");
}

namespace {

//! pybind11 < 2.12 reads numpy 2's dtype layout wrongly (silently wrong strides): refuse.
void checkNumpy()
{
#if PYBIND11_VERSION_MAJOR == 2 && PYBIND11_VERSION_MINOR < 12
    {
        const std::string npv = py::str(py::module_::import("numpy").attr("__version__"));
        if (std::atoi(npv.c_str()) >= 2)
            throw py::import_error(
                "resection was built with pybind11 < 2.12, which does not "
                "support numpy " +
                npv +
                ": rebuild with pybind11 >= 2.12 "
                "or use numpy 1.x");
    }
#endif
}

//! The structs and the function implementations of every header, in the headers' order.
ImplMap registerHeaders(py::module_& m)
{
    ImplMap impls;
    registerP3P(m, impls);
    registerPnPRansac(m, impls);
    registerRelativeOrientation(m, impls);
    registerAbsoluteOrientation(m, impls);
    registerAngles(impls);
    registerTwinP4P(impls);
    registerBlock(m, impls);
    registerBundle(m, impls);
    if (std::size(kApiStructs) != 16)
        throw std::logic_error("resection: the headers declare structs the bindings do not wrap");
    return impls;
}

//! One Python function per function of the headers, dispatching to an implementation per overload.
void registerFunctions(py::module_& m, ImplMap impls)
{
    // every function of the headers must have an implementation per overload
    for (const auto& f : kApiFunctions)
    {
        auto it = impls.find(f.name);
        if (it == impls.end() || it->second.size() != f.variants.size())
            throw std::logic_error(std::string("resection: no binding for every overload of ") +
                                   f.name);
        const ApiFunction* api = &f;
        std::vector<Impl> fi = it->second;
        py::cpp_function fn(
            [api, fi](py::args args, py::kwargs kw) { return dispatch(*api, fi, args, kw); },
            py::name(f.name), py::scope(m), py::sibling(py::getattr(m, f.name, py::none())), f.doc);
        fn.attr("__module__") = "resection";
        m.add_object(f.name, fn);
        impls.erase(it);
    }
    if (!impls.empty())
        throw std::logic_error("resection: a binding for a function the headers do not declare: " +
                               impls.begin()->first);
}

//! The enums: module-level ints, as cv2 names them.
void registerEnums(py::module_& m)
{
    for (const auto& e : kApiEnumValues)
        m.attr(e.name) = py::int_(e.value);
}

void registerBuildInfo(py::module_& m)
{
    m.def(
        "cpp_build_info",
        []() {
            py::dict d;
            d["resection"] = RESECTION_VERSION;
            d["opencv_compiled"] = CV_VERSION;
            d["opencv_runtime"] = cv::getVersionString();
            d["pybind11"] = std::to_string(PYBIND11_VERSION_MAJOR) + "." +
                            std::to_string(PYBIND11_VERSION_MINOR) + "." +
                            std::to_string(PYBIND11_VERSION_PATCH);
            d["numpy_compiled_against"] = "runtime (pybind11 numpy API, no NumPy headers)";
#if defined(__clang__)
            d["compiler"] = std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
            d["compiler"] = std::string("gcc ") + __VERSION__;
#endif
            return d;
        },
        "cpp_build_info() -> dict\n.   Versions the extension was built with and the OpenCV "
        "library it runs on.");
    m.attr("cpp_build_info").attr("__module__") = "resection";
}

}  // namespace

}  // namespace resection_py

PYBIND11_MODULE(_resection, m)
{
    namespace py = pybind11;
    using namespace resection_py;
    py::options options;
    options.disable_function_signatures();  // the docstrings carry cv2's signature lines
    initPyTypes();
    checkNumpy();

    m.doc() =
        "Closed-form photogrammetric orientation (cv::resection), with the calling convention of "
        "OpenCV's Python bindings (cv2.resection).";
    m.attr("__version__") = RESECTION_VERSION;
    registerErrorType(m);
    registerEnums(m);
    registerFunctions(m, registerHeaders(m));
    registerBuildInfo(m);
}
