// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Python <-> OpenCV conversions of scalars, points, sizes, strings and vectors following OpenCV
// 4.6's cv2 rules (see convert.hpp; the arrays are in convert_mat.cpp).
#include "convert.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

namespace resection_py {

namespace {

PyTypes* g_types = nullptr;  // set once in initPyTypes(), read-only afterwards

}  // namespace

std::string argMessage(const char* format, const char* name)
{
    char buf[512];
    std::snprintf(buf, sizeof buf, format, name);
    return buf;
}

std::string seqMsg(const char* name)
{
    return argMessage("Can't parse '%s'. Input argument doesn't provide sequence protocol", name);
}

std::string itemMsg(const char* name, size_t i)
{
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "Can't parse '%s'. Sequence item with index %lu has a wrong type", name,
                  (unsigned long)i);
    return buf;
}

namespace {

bool isBool(py::handle o) { return PyBool_Check(o.ptr()) || py::isinstance(o, pyTypes().npBool); }

bool isIntegerScalar(py::handle o)  // PyArray_IsIntegerScalar: Python int or numpy integer
{
    return PyLong_Check(o.ptr()) || py::isinstance(o, pyTypes().npInteger);
}

}  // namespace

const PyTypes& pyTypes() { return *g_types; }

void initPyTypes()
{
    if (g_types)
        return;
    py::module_ np = py::module_::import("numpy");
    auto* t = new PyTypes();  // lives as long as the process (the module cannot be unloaded)
    t->npInteger = np.attr("integer");
    t->npFloating = np.attr("floating");
    t->npBool = np.attr("bool_");
    t->npGeneric = np.attr("generic");
    g_types = t;
}

bool isUMat(py::handle o)
{
    py::handle tp = reinterpret_cast<PyObject*>(Py_TYPE(o.ptr()));
    if (!py::hasattr(tp, "__name__") || !py::hasattr(tp, "__module__"))
        return false;
    return py::str(tp.attr("__name__")).cast<std::string>() == "UMat" &&
           py::str(tp.attr("__module__")).cast<std::string>().rfind("cv2", 0) == 0 &&
           py::hasattr(o, "get");
}

double toDouble(py::handle o, const char* name, double def)
{
    if (!o || o.is_none())
        return def;
    if (isBool(o))
        throw ConvError{argMessage("Argument '%s' must be double, not bool", name)};
    if (PyLong_Check(o.ptr()))
    {
        const double v = PyLong_AsDouble(o.ptr());
        if (PyErr_Occurred())
        {
            PyErr_Clear();
            throw ConvError{argMessage("Argument '%s' can not be safely parsed to 'double'", name)};
        }
        return v;
    }
    if (PyFloat_Check(o.ptr()))
        return PyFloat_AsDouble(o.ptr());
    // numpy scalars and 0-d arrays (cv2: PyArray_CheckScalar + parseNumpyScalar)
    const bool zeroDim =
        py::isinstance<py::array>(o) && py::reinterpret_borrow<py::array>(o).ndim() == 0;
    if (zeroDim)
    {
        const char k = py::reinterpret_borrow<py::array>(o).dtype().kind();
        if (k != 'i' && k != 'u' && k != 'f')
            throw ConvError{argMessage("Argument '%s' can not be safely parsed to 'double'", name)};
    }
    if (zeroDim || py::isinstance(o, pyTypes().npInteger) ||
        py::isinstance(o, pyTypes().npFloating))
        return py::float_(py::reinterpret_borrow<py::object>(o)).cast<double>();
    if (py::isinstance(o, pyTypes().npGeneric))
        throw ConvError{argMessage("Argument '%s' can not be safely parsed to 'double'", name)};
    throw ConvError{argMessage("Argument '%s' can not be treated as a double", name)};
}

namespace {
// The message of the pending Python error (cleared), e.g. CPython's own overflow text.
std::string takePyError()
{
    PyObject *type, *value, *tb;
    PyErr_Fetch(&type, &value, &tb);
    std::string msg = value ? py::str(value).cast<std::string>() : "conversion error";
    Py_XDECREF(type);
    Py_XDECREF(value);
    Py_XDECREF(tb);
    return msg;
}

void checkInteger(py::handle o, const char* name)
{
    if (isBool(o))
        throw ConvError{argMessage("Argument '%s' must be integer, not bool", name)};
    if (!isIntegerScalar(o))
        throw ConvError{argMessage("Argument '%s' is required to be an integer", name)};
}
}  // namespace

int64_t toInt64(py::handle o, const char* name, int64_t def)
{
    if (!o || o.is_none())
        return def;
    checkInteger(o, name);
    py::int_ i(py::reinterpret_borrow<py::object>(o));
    const long long v = PyLong_AsLongLong(i.ptr());  // OverflowError "int too big to convert"
    if (v == -1 && PyErr_Occurred())
        throw ConvError{takePyError(), false, true};
    return (int64_t)v;
}

int toInt(py::handle o, const char* name, int def)
{
    // numpy's PyArray_PyIntAsInt, as cv2: OverflowError beyond a C long, ValueError beyond int
    if (!o || o.is_none())
        return def;
    checkInteger(o, name);
    py::int_ i(py::reinterpret_borrow<py::object>(o));
    const long v = PyLong_AsLong(i.ptr());
    if (v == -1 && PyErr_Occurred())
        throw ConvError{takePyError(), false, true};
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    {
        ConvError e{"integer won't fit into a C int"};
        e.valueError = true;
        throw e;
    }
    return (int)v;
}

bool toBool(py::handle o, const char* name, bool def)
{
    if (!o || o.is_none())
        return def;
    if (isBool(o) || isIntegerScalar(o))
        return PyObject_IsTrue(o.ptr()) == 1;
    throw ConvError{argMessage("Argument '%s' is not convertable to bool", name)};
}

namespace {
// cv2 4.6 parseSequence: a sequence of exactly two items, each converted by `conv`.
template <typename T, typename F>
void parsePair(py::handle o, const char* name, T (&v)[2], F conv)
{
    if (!PySequence_Check(o.ptr()))
        throw ConvError{
            argMessage("Can't parse '%s'. Input argument doesn't provide sequence protocol", name)};
    const Py_ssize_t n = PySequence_Size(o.ptr());
    if (n < 0)  // the object's own __len__ raised: its exception propagates
        throw py::error_already_set();
    if (n != 2)
    {
        char buf[512];
        std::snprintf(buf, sizeof buf, "Can't parse '%s'. Expected sequence length 2, got %ld",
                      name, (long)n);
        throw ConvError{buf};
    }
    py::sequence seq = py::reinterpret_borrow<py::sequence>(o);
    for (int i = 0; i < 2; ++i)
    {
        try
        {
            v[i] = conv(seq[i], name);
        }
        catch (const ConvError&)
        {
            char buf[512];
            std::snprintf(buf, sizeof buf,
                          "Can't parse '%s'. Sequence item with index %d has a wrong type", name,
                          i);
            throw ConvError{buf};
        }
    }
}
}  // namespace

cv::Point2d toPoint2d(py::handle o, const char* name, const cv::Point2d& def)
{
    if (!o || o.is_none())
        return def;
    double v[2];
    parsePair(o, name, v, [](py::handle x, const char* n) { return toDouble(x, n, 0.0); });
    return cv::Point2d(v[0], v[1]);
}

cv::Size toSize(py::handle o, const char* name, const cv::Size& def)
{
    if (!o || o.is_none())
        return def;
    int v[2];
    parsePair(o, name, v, [](py::handle x, const char* n) { return toInt(x, n, 0); });
    return cv::Size(v[0], v[1]);
}

py::tuple pointToTuple(const cv::Point2d& p) { return py::make_tuple(p.x, p.y); }

py::tuple sizeToTuple(const cv::Size& s) { return py::make_tuple(s.width, s.height); }

std::string toString(py::handle o, const char* name, const std::string& def)
{
    if (!o || o.is_none())
        return def;
    if (!PyUnicode_Check(o.ptr()))
    {
        char buf[512];
        std::snprintf(buf, sizeof buf, "Can't convert object of type '%s' to 'str' for '%s'",
                      Py_TYPE(o.ptr())->tp_name, name);
        throw ConvError{buf};
    }
    Py_ssize_t n = 0;
    const char* s = PyUnicode_AsUTF8AndSize(o.ptr(), &n);
    if (!s)
        throw py::error_already_set();  // UnicodeEncodeError
    if (std::memchr(s, 0, (size_t)n))
    {
        ConvError e{argMessage("'%s' contains a NUL character", name)};
        e.valueError = true;
        throw e;
    }
    return std::string(s, (size_t)n);
}

py::object vecDoubleToPy(const std::vector<double>& v)
{
    if (v.empty())
        return py::tuple();
    py::array_t<double> a((py::ssize_t)v.size());
    std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(double));
    return std::move(a);
}

py::object vecIntToPy(const std::vector<int>& v)
{
    if (v.empty())
        return py::tuple();
    py::array_t<int> a((py::ssize_t)v.size());
    std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(int));
    return std::move(a);
}

namespace {
template <typename T, typename F>
std::vector<T> toVec(py::handle o, const char* name, F conv)
{
    std::vector<T> out;
    if (!o || o.is_none())
        return out;
    if (py::isinstance<py::array>(o) && py::reinterpret_borrow<py::array>(o).ndim() != 1)
    {
        char buf[512];
        std::snprintf(buf, sizeof buf, "Can't parse %dD array as '%s' vector argument",
                      (int)py::reinterpret_borrow<py::array>(o).ndim(), name);
        throw ConvError{buf};
    }
    if (!PySequence_Check(o.ptr()))
        throw ConvError{seqMsg(name)};
    const Py_ssize_t n = PySequence_Size(o.ptr());
    if (n < 0)  // the object's own __len__ raised: its exception propagates
        throw py::error_already_set();
    // an int-sized std::vector at most, refused before any item is read (a zero-stride view of
    // 2^31 elements costs no memory, its vector 16 GB)
    if (n > (Py_ssize_t)std::numeric_limits<int>::max())
    {
        char buf[512];
        std::snprintf(buf, sizeof buf,
                      "Can't parse '%s'. A sequence of %lld items is too long (at most 2^31 - 1)",
                      name, (long long)n);
        throw ConvError{buf, true};
    }
    py::sequence seq = py::reinterpret_borrow<py::sequence>(o);
    for (size_t i = 0; i < (size_t)n; ++i)
    {
        try
        {
            out.push_back(conv(seq[i], name));
        }
        catch (const ConvError&)
        {
            throw ConvError{itemMsg(name, i)};
        }
    }
    return out;
}
}  // namespace

std::vector<double> toVecDouble(py::handle o, const char* name)
{
    return toVec<double>(o, name, [](py::handle x, const char* n) { return toDouble(x, n, 0.0); });
}

std::vector<int> toVecInt(py::handle o, const char* name)
{
    return toVec<int>(o, name, [](py::handle x, const char* n) { return toInt(x, n, 0); });
}

std::vector<cv::String> toStrings(py::handle o, const char* name)
{
    return toVec<cv::String>(
        o, name, [](py::handle x, const char* n) { return toString(x, n, std::string()); });
}

py::tuple stringsToTuple(const std::vector<cv::String>& v)
{
    py::tuple t(v.size());
    for (size_t i = 0; i < v.size(); ++i)
        t[i] = py::str(v[i]);
    return t;
}

}  // namespace resection_py
