// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The binder of a wrapped struct: a Python class per CV_EXPORTS_W_SIMPLE struct with cv2's
// getter/setter conversions per field, the header's docstrings and a __repr__ of every field.
#ifndef RESECTION_PYTHON_STRUCTS_HPP
#define RESECTION_PYTHON_STRUCTS_HPP

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <opencv2/core.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "api.hpp"
#include "call.hpp"
#include "convert.hpp"
#include "dispatch.hpp"

namespace resection_py {

/** Field binders with cv2's getter/setter conversions; finish() checks that every field of the
header is bound and adds __repr__. A setter's conversion failure raises what cv2 raises there. */
template <typename C>
struct Fields
{
    py::class_<C> cls;
    const ApiStruct& api;
    const char* pyName;
    std::vector<std::string> names;

    /** A property `n` read by `get(const C&)` and written by `set(C&, py::handle)`. */
    template <typename Get, typename Set>
    Fields& field(const char* n, Get get, Set set)
    {
        names.push_back(n);
        cls.def_property(
            n, get,
            [set](C& c, py::handle v) {
                try
                {
                    set(c, v);
                }
                catch (const ConvError& e)
                {
                    raiseConvError(e);
                }
            },
            fieldDoc(api, n));
        return *this;
    }

    Fields& dbl(const char* n, double C::*p)
    {
        return field(
            n, [p](const C& c) { return c.*p; },
            [p](C& c, py::handle v) { c.*p = toDouble(v, "value", c.*p); });
    }
    Fields& i32(const char* n, int C::*p)
    {
        return field(
            n, [p](const C& c) { return c.*p; },
            [p](C& c, py::handle v) { c.*p = toInt(v, "value", c.*p); });
    }
    Fields& i64(const char* n, int64 C::*p)
    {
        return field(
            n, [p](const C& c) { return (long long)(c.*p); },
            [p](C& c, py::handle v) { c.*p = toInt64(v, "value", c.*p); });
    }
    Fields& boolean(const char* n, bool C::*p)
    {
        return field(
            n, [p](const C& c) { return c.*p; },
            [p](C& c, py::handle v) { c.*p = toBool(v, "value", c.*p); });
    }
    template <int m, int k>
    Fields& matx(const char* n, cv::Matx<double, m, k> C::*p)
    {
        return field(
            n, [p](const C& c) { return matxToPy(c.*p); },
            [p](C& c, py::handle v) { c.*p = toMatx(v, "value", c.*p); });
    }
    template <typename T, int k>
    Fields& vec(const char* n, cv::Vec<T, k> C::*p)
    {
        return field(
            n, [p](const C& c) { return vecToTuple(c.*p); },
            [p](C& c, py::handle v) {
                // cv2: through a Mat and Mat::copyTo(Matx), which converts the depth
                cv::Matx<T, k, 1> mx = toMatx(v, "value", cv::Matx<T, k, 1>(c.*p));
                c.*p = cv::Vec<T, k>(mx.val);
            });
    }
    Fields& size(const char* n, cv::Size C::*p)
    {
        return field(
            n, [p](const C& c) { return sizeToTuple(c.*p); },
            [p](C& c, py::handle v) { c.*p = toSize(v, "value", c.*p); });
    }
    Fields& point(const char* n, cv::Point2d C::*p)
    {
        return field(
            n, [p](const C& c) { return pointToTuple(c.*p); },
            [p](C& c, py::handle v) { c.*p = toPoint2d(v, "value", c.*p); });
    }
    Fields& str(const char* n, std::string C::*p)
    {
        return field(
            n, [p](const C& c) { return py::str(c.*p); },
            [p](C& c, py::handle v) { c.*p = toString(v, "value", c.*p); });
    }
    Fields& vecd(const char* n, std::vector<double> C::*p)
    {
        return field(
            n, [p](const C& c) { return vecDoubleToPy(c.*p); },
            [p](C& c, py::handle v) { c.*p = toVecDouble(v, "value"); });
    }
    Fields& veci(const char* n, std::vector<int> C::*p)
    {
        return field(
            n, [p](const C& c) { return vecIntToPy(c.*p); },
            [p](C& c, py::handle v) { c.*p = toVecInt(v, "value"); });
    }
    Fields& strs(const char* n, std::vector<std::string> C::*p)
    {
        return field(
            n, [p](const C& c) { return stringsToTuple(c.*p); },
            [p](C& c, py::handle v) { c.*p = toStrings(v, "value"); });
    }
    template <typename S>
    Fields& structs(const char* n, std::vector<S> C::*p)
    {
        return field(
            n, [p](const C& c) { return structsToTuple(c.*p); },
            [p](C& c, py::handle v) { c.*p = toStructVec<S>(v, "value"); });
    }

    /** __repr__ listing every field; checks that the headers' fields are all bound. */
    void finish()
    {
        if (names.size() != api.fields.size())
            throw std::logic_error(std::string("resection: ") + pyName +
                                   ": the bindings and the header disagree on the fields");
        std::vector<std::string> ns = names;
        std::string cname = pyName;
        cls.def("__repr__", [ns, cname](py::object self) {
            std::string s = cname + "(";
            for (size_t i = 0; i < ns.size(); ++i)
            {
                py::object v = self.attr(ns[i].c_str());
                std::string r = py::repr(v);
                if (py::isinstance<py::array>(v))  // one line
                    r = py::repr(v.attr("tolist")());
                s += (i ? ", " : "") + ns[i] + "=" + r;
            }
            return s + ")";
        });
        cls.attr("__module__") = "resection";
    }
};

/** Registers struct C as m.<name> (default constructor, __copy__, __deepcopy__, the header's
docstring); its fields follow through the returned binder. */
template <typename C>
Fields<C> bindStruct(py::module_& m, const char* name)
{
    py::class_<C> cls(m, name);
    const ApiStruct& api = apiStruct(name);
    cls.doc() = api.doc;
    cls.def(py::init<>());
    cls.def("__copy__", [](const C& c) { return C(c); });
    cls.def("__deepcopy__", [](const C& c, py::dict) { return C(c); });
    return Fields<C>{cls, api, name, {}};
}

}  // namespace resection_py

#endif
