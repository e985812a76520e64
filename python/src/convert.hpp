// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Python <-> OpenCV conversions with the rules of OpenCV 4.6's own bindings (cv2), so that the
// standalone `resection` module accepts and returns exactly what `cv2.resection` does: arrays in
// convert_mat.cpp, scalars, strings and vectors in convert.cpp.
// Reference: opencv-4.6.0/modules/python/src2/cv2_convert.{hpp,cpp}, cv2_numpy.hpp (behaviour
// only; this is an independent implementation on pybind11's numpy API).
#ifndef RESECTION_PYTHON_CONVERT_HPP
#define RESECTION_PYTHON_CONVERT_HPP

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <opencv2/core.hpp>

#include <string>
#include <type_traits>
#include <vector>

namespace resection_py {

namespace py = pybind11;

/** A conversion failure of one argument: the overload is not taken (cv2 collects the message and
tries the next overload). `cvError` marks failures cv2 reports as cv2.error (a cv::Exception thrown
while converting, e.g. a wrong-size array for a Matx) rather than TypeError. */
struct ConvError
{
    std::string msg;
    bool cvError = false;
    bool overflow = false;    //!< an integer beyond a C long: OverflowError (as cv2)
    bool valueError = false;  //!< an integer beyond a C int: ValueError (numpy, as cv2)
};

/** Python type objects the converters test against, looked up once at module initialisation and
never changed afterwards (numpy's scalar types and cv2.UMat when cv2 was already imported). */
struct PyTypes
{
    py::object npInteger, npFloating, npBool, npGeneric;
};
const PyTypes& pyTypes();
void initPyTypes();

/** Whether `o` is a cv2.UMat (duck-typed: class named UMat from module cv2 with a get()). */
bool isUMat(py::handle o);

/** An input array converted like cv2's pyopencv_to(PyObject*, Mat&, ArgInfo): None -> empty Mat;
int / float -> 4x1 CV_64F (v, 0, 0, 0); tuple of numbers -> Nx1 CV_64F; numpy array of uint8,
int8, uint16, int16, int32, float32, float64 (int64/uint64 cast to int32) -> a Mat header on the
array's data; a 3-D array (A, B, C), 1 <= C <= CV_CN_MAX, becomes an A x B C-channel Mat. Lists
are rejected, as by cv2. Hardened beyond cv2: the data are copied (to an aligned C-contiguous
array in the machine's byte order) unless the strides are positive, aligned, in C order without
overlap (cv2 also hands over negative, overlapping or misaligned steps, and reads a non-native
byte order as native); an output array needing a copy is refused. An array with a dimension or
an element count beyond 2^31 - 1 is refused before any copy (ConvError, cvError). The array kept
alive for the Mat's lifetime is stored in `keep`. */
cv::Mat toMat(py::handle o, const char* name, bool output, std::vector<py::object>& keep);

/** cv2's pyopencv_from(Mat): None for an empty Mat, else an ndarray of shape (rows, cols[, cn])
(n-D for n-D mats), owning a reference to the Mat's buffer (a copy when it is not continuous). */
py::object fromMat(const cv::Mat& m);

/** An output array argument: the user's array (if any) as a Mat header, returned as is when the
C++ function wrote into it without reallocating (cv2 semantics), else the new result. */
struct OutMat
{
    cv::Mat mat;
    py::object given;
    uchar* data0 = nullptr;
    int type0 = -1;
    cv::MatSize size0{nullptr};
    py::object result() const;
};
OutMat toOutMat(py::handle o, const char* name, std::vector<py::object>& keep);

/** An OutputArrayOfArrays argument: a sequence of arrays or None (at most 2^20 items); returned
as a tuple. In `umatMode` cv2.UMat elements are accepted (their results come back as new arrays). */
struct OutMats
{
    std::vector<cv::Mat> mats;
    std::vector<OutMat> given;
    py::object result() const;
};
OutMats toOutMats(py::handle o, const char* name, bool umatMode, std::vector<py::object>& keep);

//! `format` with its one %s replaced by the argument name (a message of at most 511 characters).
std::string argMessage(const char* format, const char* name);
// cv2's messages for sequence arguments (pyopencv_to_generic_vec).
std::string seqMsg(const char* name);
std::string itemMsg(const char* name, size_t index);

// Scalars (None keeps the C++ default, as in cv2).
double toDouble(py::handle o, const char* name, double def);
int toInt(py::handle o, const char* name, int def);
int64_t toInt64(py::handle o, const char* name, int64_t def);
bool toBool(py::handle o, const char* name, bool def);
/** Point2d and Size as cv2 4.6's parseSequence: any sequence of exactly two numbers (Size: two
integers, as its int conversion). */
cv::Point2d toPoint2d(py::handle o, const char* name, const cv::Point2d& def);
cv::Size toSize(py::handle o, const char* name, const cv::Size& def);
py::tuple pointToTuple(const cv::Point2d& p);  // (x, y) floats
py::tuple sizeToTuple(const cv::Size& s);      // (width, height) ints

/** A String as cv2's pyopencv_to(String): a str (UTF-8), None keeps `def`; anything else
(bytes included) is refused with cv2's message. A str that UTF-8 cannot encode (a lone surrogate)
raises Python's UnicodeEncodeError (cv2 4.6 crashes there); one with an embedded NUL is refused
(cv2 cuts it there, which for a file name means another file). */
std::string toString(py::handle o, const char* name, const std::string& def);
//! std::vector<String> (cv2's generic vector: any sequence of str; a None item is "").
std::vector<cv::String> toStrings(py::handle o, const char* name);
//! A tuple of str (cv2 4.6's pyopencv_from of a std::vector<String>).
py::tuple stringsToTuple(const std::vector<cv::String>& v);

/** Matx/Vec inputs go through the Mat conversion and Mat::copyTo(Matx) as in cv2 4.6: a float64
array (or a tuple of numbers) of exactly the Matx shape (Vec: length-n column or 1-D array). */
template <typename T, int m, int n>
cv::Matx<T, m, n> toMatx(py::handle o, const char* name, const cv::Matx<T, m, n>& def)
{
    if (!o || o.is_none())
        return def;
    std::vector<py::object> keep;
    cv::Mat tmp = toMat(o, name, false, keep);
    cv::Matx<T, m, n> mx = def;
    try
    {
        tmp.copyTo(mx);
    }
    catch (const std::exception& e)
    {
        throw ConvError{std::string("Conversion error: ") + name + ", what: " + e.what(), true};
    }
    return mx;
}

template <typename T, int n>
py::tuple vecToTuple(const cv::Vec<T, n>& v)
{
    py::tuple t(n);
    for (int i = 0; i < n; ++i)
    {
        if constexpr (std::is_integral_v<T>)
            t[i] = py::int_(v[i]);  // Vec2i: "(ii)" as cv2
        else
            t[i] = py::float_(static_cast<double>(v[i]));
    }
    return t;
}

py::object matxToArray(const cv::Mat& m);  // fromMat of a Matx (always an ndarray)

template <typename T, int m, int n>
py::object matxToPy(const cv::Matx<T, m, n>& mx)
{
    return matxToArray(cv::Mat(mx, true));
}

// std::vector<double> / std::vector<int> fields: 1-D ndarray, or () when empty (cv2 4.6); from a
// sequence (a 1-D array included) of at most 2^31 - 1 items.
py::object vecDoubleToPy(const std::vector<double>& v);
py::object vecIntToPy(const std::vector<int>& v);
std::vector<double> toVecDouble(py::handle o, const char* name);
std::vector<int> toVecInt(py::handle o, const char* name);

}  // namespace resection_py

#endif
