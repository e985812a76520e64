// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Overload resolution of one Python call as cv2 does it, and the exceptions it raises: a
// cv::Exception becomes resection.error with cv2.error's attributes.
#include "dispatch.hpp"

#include <opencv2/core.hpp>

#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

namespace resection_py {

namespace {

PyObject* g_error = nullptr;  // resection.error, created once at import

[[noreturn]] void raiseCvError(const cv::Exception& e)
{
    py::object inst = py::reinterpret_borrow<py::object>(g_error)(py::str(e.what()));
    inst.attr("file") = py::str(e.file);
    inst.attr("func") = py::str(e.func);
    inst.attr("line") = py::int_(e.line);
    inst.attr("code") = py::int_(e.code);
    inst.attr("msg") = py::str(e.msg);
    inst.attr("err") = py::str(e.err);
    PyErr_SetObject(g_error, inst.ptr());
    throw py::error_already_set();
}

[[noreturn]] void raiseCvError(const std::string& what)
{
    py::object inst = py::reinterpret_borrow<py::object>(g_error)(py::str(what));
    inst.attr("msg") = py::str(what);
    inst.attr("code") = py::int_((int)cv::Error::StsError);
    PyErr_SetObject(g_error, inst.ptr());
    throw py::error_already_set();
}

}  // namespace

void registerErrorType(py::module_& m)
{
    // resection.error: carries code, msg, err, func, file, line like cv2.error; derives from
    // cv2.error when cv2 was imported before resection (cv2 is not imported here: it takes ~1 s).
    py::object base = py::reinterpret_borrow<py::object>(PyExc_Exception);
    py::dict modules = py::module_::import("sys").attr("modules");
    if (modules.contains("cv2") && py::hasattr(modules["cv2"], "error"))
        base = modules["cv2"].attr("error");
    g_error = PyErr_NewExceptionWithDoc(
        "resection.error",
        "OpenCV error (cv::Exception) raised by a resection function: str() is OpenCV's message "
        "(e.what()); attributes code, msg, err, func, file, line as in cv2.error. A subclass of "
        "cv2.error when cv2 was imported before resection.",
        base.ptr(), nullptr);
    if (!g_error)
        throw py::error_already_set();
    for (const char* a : {"file", "func", "msg", "err"})
        PyObject_SetAttrString(g_error, a, py::str("").ptr());
    PyObject_SetAttrString(g_error, "line", py::int_(-1).ptr());
    PyObject_SetAttrString(g_error, "code", py::int_(0).ptr());
    m.attr("error") = py::reinterpret_borrow<py::object>(g_error);
}

[[noreturn]] void raiseConvError(const ConvError& e)
{
    if (e.cvError)
        raiseCvError(e.msg);
    if (e.overflow || e.valueError)
    {
        PyErr_SetString(e.overflow ? PyExc_OverflowError : PyExc_ValueError, e.msg.c_str());
        throw py::error_already_set();
    }
    throw py::type_error(e.msg);
}

py::object dispatch(const ApiFunction& f, const std::vector<Impl>& impls, const py::args& args,
                    const py::kwargs& kw)
{
    std::vector<ConvError> errors;
    for (size_t k = 0; k < f.variants.size(); ++k)
    {
        for (int mode = 0; mode < (f.variants[k].umat ? 2 : 1); ++mode)
        {
            try
            {
                Call c(f.name, f.variants[k], args, kw, mode == 1);
                impls[k](c);
                return c.result();
            }
            catch (const ConvError& e)
            {
                errors.push_back(e);
            }
            catch (const cv::Exception& e)
            {
                raiseCvError(e);
            }
            catch (const py::error_already_set&)
            {
                throw;
            }
            catch (const std::logic_error&)
            {
                throw;
            }
            catch (const std::exception& e)
            {
                raiseCvError(e.what());
            }
        }
    }
    if (errors.size() == 1)  // cv2: a single variant reports its conversion error itself
        raiseConvError(errors[0]);
    std::string msg = "Overload resolution failed:";
    for (const auto& e : errors)
        msg += "\n - " + e.msg;
    raiseCvError(cv::Exception(cv::Error::StsBadArg, msg, f.name, "", -1));
    return py::none();
}

}  // namespace resection_py
