// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The array conversions with cv2 4.6's rules (see convert.hpp): numbers, tuples and numpy arrays
// to cv::Mat headers (or copies), results back to numpy, output arrays and sequences of them.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "convert.hpp"

namespace resection_py {

namespace {

constexpr int kMaxDim = 32;  // kMaxDim of OpenCV's C API (cv2 uses the same bound)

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

// int / float: 4x1 CV_64F (v, 0, 0, 0); cv2's PyInt_Check takes bool too.
cv::Mat numberToMat(py::handle o, const char* name)
{
    double v = 0;
    if (PyLong_Check(o.ptr()))
    {
        v = static_cast<double>(PyLong_AsLong(o.ptr()));
        if (PyErr_Occurred())
        {
            PyErr_Clear();
            throw ConvError{argMessage("%s is out of range", name)};
        }
    }
    else
        v = PyFloat_AsDouble(o.ptr());
    return (cv::Mat_<double>(4, 1) << v, 0., 0., 0.);
}

// A tuple of numbers: Nx1 CV_64F.
cv::Mat tupleToMat(py::handle o, const char* name)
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
                throw ConvError{argMessage("%s is out of range", name)};
            }
        }
        else if (PyFloat_Check(it.ptr()))
            m.at<double>((int)i) = PyFloat_AsDouble(it.ptr());
        else
            throw ConvError{argMessage("%s is not a numerical tuple", name)};
    }
    return m;
}

// cv::Mat has int sizes, and OpenCV counts elements in int (checkVector): refuse larger arrays
// before any copy (a zero-stride view of 2^31 rows costs no memory, its copy would).
void checkElementCount(const std::vector<py::ssize_t>& sizes, const char* name)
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

// What a numpy array is to cv::Mat: its depth, whether its data must be cast (int64/uint64 to
// int32) or byte-swapped, its sizes and strides, and whether the last axis becomes channels.
struct ArrayLayout
{
    int depth = -1;
    bool needcast = false;
    bool swapped = false;  // a byte order other than the machine's (cv2 reads it as native)
    std::vector<py::ssize_t> sizes, strides;
    bool multichannel = false;
};

ArrayLayout arrayLayout(const py::array& arr, const char* name)
{
    ArrayLayout l;
    const py::dtype dt = arr.dtype();
    l.depth = depthOf(dt);
    if (l.depth == -1)
    {
        char buf[512];
        std::snprintf(buf, sizeof buf, "%s data type = %d is not supported", name,
                      dt.attr("num").cast<int>());
        throw ConvError{buf};
    }
    if (l.depth == -2)
    {
        l.needcast = true;
        l.depth = CV_32S;
    }
    l.swapped = !dt.attr("isnative").cast<bool>();
    const int ndims = (int)arr.ndim();
    if (ndims >= kMaxDim)
    {
        char buf[512];
        std::snprintf(buf, sizeof buf, "%s dimensionality (=%d) is too high", name, ndims);
        throw ConvError{buf};
    }
    l.sizes.assign(arr.shape(), arr.shape() + ndims);
    l.strides.assign(arr.strides(), arr.strides() + ndims);
    checkElementCount(l.sizes, name);
    // (A, B, C) with 1 <= C <= CV_CN_MAX: an A x B C-channel Mat (zero channels: a 3-D empty Mat)
    l.multichannel = ndims == 3 && l.sizes[2] >= 1 && l.sizes[2] <= CV_CN_MAX;
    return l;
}

// A new aligned C-contiguous copy in the machine's byte order (int32 for int64/uint64 data).
py::array copyForMat(const py::array& arr, bool needcast, const char* name)
{
    py::module_ np = py::module_::import("numpy");
    py::object target =
        needcast ? py::object(py::dtype("int32")) : arr.dtype().attr("newbyteorder")(py::str("="));
    try
    {
        return np.attr("array")(arr, py::arg("dtype") = target, py::arg("order") = "C",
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
}

// The Mat header on the array's data, the strides of unit dimensions normalised as cv2 does.
cv::Mat matHeader(py::array& arr, const std::vector<py::ssize_t>& sizes,
                  const std::vector<py::ssize_t>& strides, int ndims, int type, size_t elemsize,
                  bool output)
{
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

cv::Mat arrayToMat(py::array arr, const char* name, bool output, std::vector<py::object>& keep)
{
    ArrayLayout l = arrayLayout(arr, name);
    int ndims = (int)l.sizes.size();
    size_t elemsize = CV_ELEM_SIZE1(l.depth);
    const bool needcopy = l.needcast || l.swapped ||
                          !matCompatible(arr, l.sizes, l.strides, l.multichannel, elemsize);
    int type = l.depth;
    if (l.multichannel)
    {
        const int channels = (int)l.sizes[ndims - 1];
        ndims--;
        type = CV_MAKETYPE(l.depth, channels);
        elemsize = CV_ELEM_SIZE(type);
    }
    if (output && !arr.writeable())
        throw ConvError{argMessage("Output array %s is read-only", name)};
    if (needcopy)
    {
        if (output)
            throw ConvError{
                argMessage("Layout of the output array %s is incompatible with cv::Mat", name)};
        arr = copyForMat(arr, l.needcast, name);
        for (int i = 0; i < (int)arr.ndim(); ++i)
            l.strides[i] = arr.strides()[i];
    }
    keep.push_back(arr);
    return matHeader(arr, l.sizes, l.strides, ndims, type, elemsize, output);
}

}  // namespace

cv::Mat toMat(py::handle o, const char* name, bool output, std::vector<py::object>& keep)
{
    if (!o || o.is_none())
        return cv::Mat();
    if (PyLong_Check(o.ptr()) || PyFloat_Check(o.ptr()))
        return numberToMat(o, name);
    if (PyTuple_Check(o.ptr()))
        return tupleToMat(o, name);
    if (!py::isinstance<py::array>(o))
        throw ConvError{argMessage("%s is not a numpy array, neither a scalar", name)};
    return arrayToMat(py::reinterpret_borrow<py::array>(o), name, output, keep);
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

}  // namespace resection_py
