// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Python <-> OpenCV conversions following OpenCV 4.6's cv2 rules (see convert.hpp).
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

constexpr int kMaxDim = 32;  // kMaxDim of OpenCV's C API (cv2 uses the same bound)

std::string fmt(const char* f, const char* name)
{
    char buf[512];
    std::snprintf(buf, sizeof buf, f, name);
    return buf;
}

}  // namespace

std::string seqMsg(const char* name)
{
    return fmt("Can't parse '%s'. Input argument doesn't provide sequence protocol", name);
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

// cv2's depth of a numpy dtype; -1 if unsupported, -2 for int64/uint64 (cast to int32).
int depthOf(const py::dtype& dt)
{
    const char k = dt.kind();
    const auto sz = dt.itemsize();
    if (k == 'u' && sz == 1)
        return CV_8U;
    if (k == 'i' && sz == 1)
        return CV_8S;
    if (k == 'u' && sz == 2)
        return CV_16U;
    if (k == 'i' && sz == 2)
        return CV_16S;
    if (k == 'i' && sz == 4)
        return CV_32S;
    if (k == 'f' && sz == 4)
        return CV_32F;
    if (k == 'f' && sz == 8)
        return CV_64F;
    if ((k == 'i' || k == 'u') && sz == 8)
        return -2;
    return -1;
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

namespace {

// The numpy layouts a cv::Mat header can use as they are (no copy): over the axes of more than one
// element, positive strides that are multiples of the element size, in C order without overlap,
// the innermost axis (and for a multi-channel Mat the channel axis and the one before it) dense,
// and aligned data. cv2 4.6 copies only for a non-dense innermost axis and strides that are not
// descending; it thereby hands cv::Mat negative (wrapped-around) steps, overlapping rows and
// misaligned doubles. Here those are copied too (outputs: refused), which changes no value.
bool matCompatible(const py::array& arr, const std::vector<py::ssize_t>& sizes,
                   const std::vector<py::ssize_t>& strides, bool multichannel, size_t elemsize1)
{
    const auto es = (py::ssize_t)elemsize1;
    if (reinterpret_cast<uintptr_t>(arr.data()) % elemsize1 != 0)
        return false;
    const int ndims = (int)sizes.size();
    py::ssize_t extent = es;  // bytes spanned by one step of the axis being checked
    for (int i = ndims - 1; i >= 0; --i)
    {
        if (sizes[i] <= 1)
            continue;
        const bool dense = i == ndims - 1 || (multichannel && i == ndims - 2);
        if (dense ? strides[i] != extent : (strides[i] < extent || strides[i] % es != 0))
            return false;
        if (strides[i] > std::numeric_limits<py::ssize_t>::max() / sizes[i])
            return false;
        extent = strides[i] * sizes[i];
    }
    return true;
}

[[noreturn]] void tooLarge(const char* name, const std::vector<py::ssize_t>& sizes)
{
    std::string shape = "(";
    for (size_t i = 0; i < sizes.size(); ++i)
        shape += (i ? ", " : "") + std::to_string(sizes[i]);
    shape += sizes.size() == 1 ? ",)" : ")";
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "%s: an array of shape %s is too large for cv::Mat (more than 2^31 - 1 "
                  "elements or elements in one dimension)",
                  name, shape.c_str());
    throw ConvError{buf, true};
}

}  // namespace

cv::Mat toMat(py::handle o, const char* name, bool output, std::vector<py::object>& keep)
{
    if (!o || o.is_none())
        return cv::Mat();
    if (PyLong_Check(o.ptr()))  // cv2: PyInt_Check (bool included)
    {
        const double v = static_cast<double>(PyLong_AsLong(o.ptr()));
        if (PyErr_Occurred())
        {
            PyErr_Clear();
            throw ConvError{fmt("%s is out of range", name)};
        }
        return (cv::Mat_<double>(4, 1) << v, 0., 0., 0.);
    }
    if (PyFloat_Check(o.ptr()))
        return (cv::Mat_<double>(4, 1) << PyFloat_AsDouble(o.ptr()), 0., 0., 0.);
    if (PyTuple_Check(o.ptr()))
    {
        py::tuple t = py::reinterpret_borrow<py::tuple>(o);
        if (t.size() > (size_t)std::numeric_limits<int>::max())
            tooLarge(name, {(py::ssize_t)t.size()});
        cv::Mat m((int)t.size(), 1, CV_64F);
        for (size_t i = 0; i < t.size(); ++i)
        {
            py::handle it = t[i];
            if (PyLong_Check(it.ptr()))
            {
                // cv2 leaves the OverflowError of PyInt_AsLong pending and stores -1
                m.at<double>((int)i) = static_cast<double>(PyLong_AsLong(it.ptr()));
                if (PyErr_Occurred())
                {
                    PyErr_Clear();
                    throw ConvError{fmt("%s is out of range", name)};
                }
            }
            else if (PyFloat_Check(it.ptr()))
                m.at<double>((int)i) = PyFloat_AsDouble(it.ptr());
            else
                throw ConvError{fmt("%s is not a numerical tuple", name)};
        }
        return m;
    }
    if (!py::isinstance<py::array>(o))
        throw ConvError{fmt("%s is not a numpy array, neither a scalar", name)};

    py::array arr = py::reinterpret_borrow<py::array>(o);
    const py::dtype dt = arr.dtype();
    int depth = depthOf(dt);
    bool needcast = false;
    if (depth == -1)
    {
        char buf[512];
        std::snprintf(buf, sizeof buf, "%s data type = %d is not supported", name,
                      dt.attr("num").cast<int>());
        throw ConvError{buf};
    }
    if (depth == -2)
    {
        needcast = true;
        depth = CV_32S;
    }
    // a byte order other than the machine's (cv2 reads such data as if it were native)
    const bool swapped = !dt.attr("isnative").cast<bool>();
    int ndims = (int)arr.ndim();
    if (ndims >= kMaxDim)
    {
        char buf[512];
        std::snprintf(buf, sizeof buf, "%s dimensionality (=%d) is too high", name, ndims);
        throw ConvError{buf};
    }
    std::vector<py::ssize_t> sizes(arr.shape(), arr.shape() + ndims);
    std::vector<py::ssize_t> strides(arr.strides(), arr.strides() + ndims);
    // cv::Mat has int sizes, and OpenCV counts elements in int (checkVector): refuse larger
    // arrays before any copy (a zero-stride view of 2^31 rows costs no memory, its copy would)
    {
        const auto limit = (py::ssize_t)std::numeric_limits<int>::max();
        py::ssize_t total = 1;
        bool empty = false;
        for (py::ssize_t s : sizes)
            empty = empty || s == 0;
        for (py::ssize_t s : sizes)
        {
            if (s > limit || (!empty && total > limit / std::max<py::ssize_t>(s, 1)))
                tooLarge(name, sizes);
            total *= std::max<py::ssize_t>(s, 1);
        }
    }
    size_t elemsize = CV_ELEM_SIZE1(depth);
    const size_t elemsize1 = elemsize;
    // (A, B, C) with 1 <= C <= CV_CN_MAX: an A x B C-channel Mat (zero channels: a 3-D empty Mat)
    const bool ismultichannel = ndims == 3 && sizes[2] >= 1 && sizes[2] <= CV_CN_MAX;
    const bool needcopy =
        needcast || swapped || !matCompatible(arr, sizes, strides, ismultichannel, elemsize1);
    int type = depth;
    if (ismultichannel)
    {
        const int channels = (int)sizes[ndims - 1];
        ndims--;
        type = CV_MAKETYPE(depth, channels);
        elemsize = CV_ELEM_SIZE(type);
    }
    if (output && !arr.writeable())
        throw ConvError{fmt("Output array %s is read-only", name)};
    if (needcopy)
    {
        if (output)
            throw ConvError{
                fmt("Layout of the output array %s is incompatible with cv::Mat", name)};
        py::module_ np = py::module_::import("numpy");
        py::object target =
            needcast ? py::object(py::dtype("int32")) : dt.attr("newbyteorder")(py::str("="));
        try
        {
            // a new aligned C-contiguous array in the machine's byte order
            arr = np.attr("array")(arr, py::arg("dtype") = target, py::arg("order") = "C",
                                   py::arg("copy") = true);
        }
        catch (py::error_already_set& e)
        {
            if (!e.matches(PyExc_MemoryError))
                throw;
            char buf[512];
            std::snprintf(buf, sizeof buf, "%s: not enough memory to copy the array", name);
            throw ConvError{buf, true};
        }
        for (int i = 0; i < (int)arr.ndim(); ++i)
            strides[i] = arr.strides()[i];
    }
    keep.push_back(arr);

    int size[kMaxDim + 1] = {};
    size_t step[kMaxDim + 1] = {};
    size_t default_step = elemsize;
    for (int i = ndims - 1; i >= 0; --i)  // normalise strides of unit dimensions (cv2)
    {
        size[i] = (int)sizes[i];
        if (size[i] > 1)
        {
            step[i] = (size_t)strides[i];
            default_step = step[i] * size[i];
        }
        else
        {
            step[i] = default_step;
            default_step *= size[i];
        }
    }
    if (ndims == 0)
    {
        size[0] = 1;
        step[0] = elemsize;
        ndims = 1;
    }
    void* data = output ? arr.mutable_data() : const_cast<void*>(arr.data());
    return cv::Mat(ndims, size, type, data, step);
}

py::object fromMat(const cv::Mat& m0)
{
    if (!m0.data)
        return py::none();
    py::dtype dt;
    switch (m0.depth())
    {
    case CV_8U: dt = py::dtype::of<uint8_t>(); break;
    case CV_8S: dt = py::dtype::of<int8_t>(); break;
    case CV_16U: dt = py::dtype::of<uint16_t>(); break;
    case CV_16S: dt = py::dtype::of<int16_t>(); break;
    case CV_32S: dt = py::dtype::of<int32_t>(); break;
    case CV_32F: dt = py::dtype::of<float>(); break;
    case CV_64F: dt = py::dtype::of<double>(); break;
    case CV_16F: dt = py::dtype("float16"); break;
    default: throw std::runtime_error("resection: unsupported Mat depth in output");
    }
    // cv2 copies every result into a fresh numpy buffer; so does this (a C-contiguous array)
    cv::Mat m = m0.isContinuous() ? m0 : m0.clone();
    std::vector<py::ssize_t> shape;
    for (int i = 0; i < m.dims; ++i)
        shape.push_back(m.size[i]);
    if (m.channels() > 1)
        shape.push_back(m.channels());
    py::array a(dt, shape);
    std::memcpy(a.mutable_data(), m.data, m.total() * m.elemSize());
    return std::move(a);
}

py::object matxToArray(const cv::Mat& m) { return fromMat(m); }

OutMat toOutMat(py::handle o, const char* name, std::vector<py::object>& keep)
{
    OutMat r;
    if (!o || o.is_none())
        return r;
    r.mat = toMat(o, name, true, keep);
    if (py::isinstance<py::array>(o))
    {
        r.given = py::reinterpret_borrow<py::object>(o);
        r.data0 = r.mat.data;
        r.type0 = r.mat.type();
        r.size0 = r.mat.size;
    }
    return r;
}

py::object OutMat::result() const
{
    // cv2: an output Mat that still uses the caller's numpy buffer is returned as that array
    if (given && mat.data && mat.data == data0 && mat.type() == type0 && mat.size == size0)
        return given;
    return fromMat(mat);
}

OutMats toOutMats(py::handle o, const char* name, bool umatMode, std::vector<py::object>& keep)
{
    // cv2's pyopencv_to_generic_vec (both the Mat and the UMat variant)
    OutMats r;
    if (!o || o.is_none())
        return r;
    if (!PySequence_Check(o.ptr()))
        throw ConvError{seqMsg(name)};
    const Py_ssize_t n = PySequence_Size(o.ptr());
    if (n < 0)  // the object's own __len__ raised: its exception propagates
        throw py::error_already_set();
    // Every item becomes a cv::Mat (cv2 takes numbers and tuples too): a cheap sequence (a range,
    // a zero-stride 2-D array, whose rows are items) of billions of items would fill the memory
    // with Mat headers. The functions return a few arrays; cv2 has no bound.
    constexpr Py_ssize_t kMaxOutputArrays = Py_ssize_t(1) << 20;
    if (n > kMaxOutputArrays)
    {
        char buf[512];
        std::snprintf(buf, sizeof buf,
                      "Can't parse '%s'. A sequence of %lld output arrays is too long (at most "
                      "2^20)",
                      name, (long long)n);
        throw ConvError{buf, true};
    }
    py::sequence seq = py::reinterpret_borrow<py::sequence>(o);
    for (size_t i = 0; i < (size_t)n; ++i)
    {
        py::object item = seq[i];
        OutMat om;
        try
        {
            if (!(umatMode && isUMat(item)))
                om = toOutMat(item, name, keep);
        }
        catch (const ConvError&)
        {
            throw ConvError{itemMsg(name, i)};
        }
        r.mats.push_back(om.mat);
        r.given.push_back(om);
    }
    return r;
}

py::object OutMats::result() const
{
    py::tuple t(mats.size());
    for (size_t i = 0; i < mats.size(); ++i)
    {
        if (i < given.size() && given[i].given && mats[i].data == given[i].data0 &&
            mats[i].type() == given[i].type0 && mats[i].size == given[i].size0)
            t[i] = given[i].given;
        else
            t[i] = fromMat(mats[i]);
    }
    return std::move(t);
}

double toDouble(py::handle o, const char* name, double def)
{
    if (!o || o.is_none())
        return def;
    if (isBool(o))
        throw ConvError{fmt("Argument '%s' must be double, not bool", name)};
    if (PyLong_Check(o.ptr()))
    {
        const double v = PyLong_AsDouble(o.ptr());
        if (PyErr_Occurred())
        {
            PyErr_Clear();
            throw ConvError{fmt("Argument '%s' can not be safely parsed to 'double'", name)};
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
            throw ConvError{fmt("Argument '%s' can not be safely parsed to 'double'", name)};
    }
    if (zeroDim || py::isinstance(o, pyTypes().npInteger) ||
        py::isinstance(o, pyTypes().npFloating))
        return py::float_(py::reinterpret_borrow<py::object>(o)).cast<double>();
    if (py::isinstance(o, pyTypes().npGeneric))
        throw ConvError{fmt("Argument '%s' can not be safely parsed to 'double'", name)};
    throw ConvError{fmt("Argument '%s' can not be treated as a double", name)};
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
        throw ConvError{fmt("Argument '%s' must be integer, not bool", name)};
    if (!isIntegerScalar(o))
        throw ConvError{fmt("Argument '%s' is required to be an integer", name)};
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
    throw ConvError{fmt("Argument '%s' is not convertable to bool", name)};
}

namespace {
// cv2 4.6 parseSequence: a sequence of exactly two items, each converted by `conv`.
template <typename T, typename F>
void parsePair(py::handle o, const char* name, T (&v)[2], F conv)
{
    if (!PySequence_Check(o.ptr()))
        throw ConvError{
            fmt("Can't parse '%s'. Input argument doesn't provide sequence protocol", name)};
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
        ConvError e{fmt("'%s' contains a NUL character", name)};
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
