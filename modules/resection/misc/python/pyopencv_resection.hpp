// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Included by OpenCV's Python bindings (modules/python/bindings collects misc/python/pyopencv_*.hpp
// of every wrapped module into cv2.cpp); not part of the library and not used by the standalone build.
#ifndef OPENCV_RESECTION_PYOPENCV_RESECTION_HPP
#define OPENCV_RESECTION_PYOPENCV_RESECTION_HPP
#ifdef HAVE_OPENCV_RESECTION

// The generated wrappers name a std::vector<T> output "vector_T" (CV_OUT std::vector<...>& solutions);
// cv2.cpp declares these names only for OpenCV's own types.
typedef std::vector<cv::resection::ExteriorOrientation> vector_ExteriorOrientation;
typedef std::vector<cv::resection::RelativeOrientation> vector_RelativeOrientation;

// OpenCV 4.6 converts int64 to Python (pyopencv_from) but not back: the generated setter of a
// CV_PROP_RW int64 field (RansacParams::seed) falls through the generic pyopencv_to to
// PyOpenCV_Converter<int64>::to, which is provided here with the rules of cv2's int converter
// (an integer, not a bool; out of range -> OverflowError). OpenCV versions that declare their own
// pyopencv_to for int64 take that explicit specialisation instead, and this one goes unused.

template <>
struct PyOpenCV_Converter<int64>
{
    static bool to(PyObject* obj, int64& value, const ArgInfo& info)
    {
        if (!obj || obj == Py_None)
            return true;  // cv2's convention: None keeps the value
        if (isBool(obj))
        {
            failmsg("Argument '%s' must be integer, not bool", info.name);
            return false;
        }
        if (!PyArray_IsIntegerScalar(obj))
        {
            failmsg("Argument '%s' is required to be an integer", info.name);
            return false;
        }
        PyObject* index = PyNumber_Index(obj);  // Python int or numpy integer scalar
        if (!index)
            return false;
        const long long v = PyLong_AsLongLong(index);
        Py_DECREF(index);
        if (v == -1 && PyErr_Occurred())
            return false;  // OverflowError
        value = static_cast<int64>(v);
        return true;
    }

    static PyObject* from(const int64& value) { return PyLong_FromLongLong(value); }
};

#endif  // HAVE_OPENCV_RESECTION
#endif
