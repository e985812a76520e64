// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Shared by the binding files of the extension: one overload call (cv2's argument binding and
// conversions, outputs by name), the GIL-free C++ call, the conversions of wrapped struct vectors,
// and the table of per-function implementations (module.cpp checks it against the headers).
#ifndef RESECTION_PYTHON_CALL_HPP
#define RESECTION_PYTHON_CALL_HPP

#include <pybind11/pybind11.h>

#include <opencv2/core.hpp>

#include <exception>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "convert.hpp"

namespace resection_py {

namespace py = pybind11;

// ---- the generated API tables (one variant = one C++ overload) ---------------------------------

struct ApiVariant
{
    int index;
    std::vector<const char*> args;  // Python positional order
    int nrequired;
    std::vector<const char*> outs;  // order of the returned tuple
    bool umat;                      // cv2 also generates a UMat variant (array arguments)
};

/** Runs the C++ call without the GIL (as cv2's ERRWRAP2) and maps its exceptions. */
template <typename F>
auto callCv(F&& f) -> decltype(f())
{
    std::exception_ptr ep;
    if constexpr (std::is_void_v<decltype(f())>)
    {
        {
            py::gil_scoped_release nogil;
            try
            {
                f();
            }
            catch (...)
            {
                ep = std::current_exception();
            }
        }
        if (ep)
            std::rethrow_exception(ep);
    }
    else
    {
        decltype(f()) r{};
        {
            py::gil_scoped_release nogil;
            try
            {
                r = f();
            }
            catch (...)
            {
                ep = std::current_exception();
            }
        }
        if (ep)
            std::rethrow_exception(ep);
        return r;
    }
}

// ---- wrapped structs in sequences (cv2: tuples out, any sequence in) --------------------------

template <typename T>
py::tuple structsToTuple(const std::vector<T>& v)
{
    py::tuple t(v.size());
    for (size_t i = 0; i < v.size(); ++i)
        t[i] = py::cast(v[i]);
    return t;
}

template <typename S>
std::vector<S> toStructVec(py::handle o, const char* name)
{
    std::vector<S> out;  // cv2's pyopencv_to_generic_vec
    if (!o || o.is_none())
        return out;
    if (!PySequence_Check(o.ptr()))
        throw ConvError{seqMsg(name)};
    py::sequence seq = py::reinterpret_borrow<py::sequence>(o);
    for (size_t i = 0; i < seq.size(); ++i)
    {
        py::object it = seq[i];
        if (!py::isinstance<S>(it))
            throw ConvError{itemMsg(name, i)};
        out.push_back(it.cast<S>());
    }
    return out;
}

// ---- one overload attempt -----------------------------------------------------------------------

/** Arguments of one overload, bound like PyArg_ParseTupleAndKeywords("O..|O..") does, converted on
demand; a conversion failure throws ConvError (the overload is skipped). Outputs are stored by name
and returned in the generated order. In `umat` mode (cv2's UMat variant of every function with
arrays) array arguments must be cv2.UMat or None. */
class Call
{
public:
    Call(const char* fname, const ApiVariant& v, const py::args& args, const py::kwargs& kw,
         bool umat)
        : v_(v), umat_(umat), slots_(v.args.size())
    {
        const size_t npos = args.size();
        const size_t nmax = v.args.size();
        if (npos > nmax)
        {
            std::ostringstream s;
            s << fname << "() takes at most " << nmax << " argument" << (nmax == 1 ? "" : "s")
              << " (" << npos + kw.size() << " given)";
            throw ConvError{s.str()};
        }
        // the checks of CPython's vgetargskeywords, in its order: per parameter (duplicate,
        // missing required), then unknown keywords
        for (size_t i = 0; i < nmax; ++i)
        {
            py::handle byName;
            if (kw.contains(v.args[i]))
                byName = kw[v.args[i]];
            if (i < npos)
            {
                if (byName)
                {
                    std::ostringstream s;
                    s << "argument for " << fname << "() given by name ('" << v.args[i]
                      << "') and position (" << i + 1 << ")";
                    throw ConvError{s.str()};
                }
                slots_[i] = args[i];
            }
            else
            {
                slots_[i] = byName;
                if (!byName && (int)i < v.nrequired)
                {
                    std::ostringstream s;
                    s << fname << "() missing required argument '" << v.args[i] << "' (pos "
                      << i + 1 << ")";
                    throw ConvError{s.str()};
                }
            }
        }
        for (auto item : kw)
        {
            const std::string key = py::str(item.first);
            size_t k = 0;
            while (k < nmax && key != v.args[k])
                ++k;
            if (k == nmax)
                throw ConvError{"'" + key + "' is an invalid keyword argument for " + fname + "()"};
        }
    }

    py::handle arg(const char* name) const
    {
        for (size_t i = 0; i < v_.args.size(); ++i)
            if (std::string(v_.args[i]) == name)
                return slots_[i];
        throw std::logic_error(std::string("resection: no argument ") + name);
    }

    // UMat mode (cv2's UMat variant): a cv2.UMat is read with get(); anything cv2 can map to a
    // UMat (what converts to a Mat) is taken as a Mat (cv2 4.6 maps it to an EMPTY UMat, whose
    // result is meaningless); the rest fails with cv2's message.
    cv::Mat in(const char* name)
    {
        py::handle o = arg(name);
        if (umat_ && o && isUMat(o))
        {
            py::object a = py::reinterpret_borrow<py::object>(o).attr("get")();
            keep_.push_back(a);
            return toMat(a, name, false, keep_);
        }
        return umat_ ? umatFallback([&] { return toMat(o, name, false, keep_); }, name)
                     : toMat(o, name, false, keep_);
    }
    OutMat out(const char* name)
    {
        py::handle o = arg(name);
        if (umat_ && o && isUMat(o))
            return OutMat();  // returned as a new numpy array
        return umat_ ? umatFallback([&] { return toOutMat(o, name, keep_); }, name)
                     : toOutMat(o, name, keep_);
    }
    OutMats outs(const char* name)
    {
        return toOutMats(arg(name), name, umat_, keep_);  // same messages in both variants
    }
    double dbl(const char* name, double def = 0) { return toDouble(arg(name), name, def); }
    int i32(const char* name, int def = 0) { return toInt(arg(name), name, def); }
    bool boolean(const char* name, bool def) { return toBool(arg(name), name, def); }
    cv::Point2d point(const char* name) { return toPoint2d(arg(name), name, cv::Point2d()); }
    std::string str(const char* name) { return toString(arg(name), name, std::string()); }
    std::vector<cv::String> strings(const char* name) { return toStrings(arg(name), name); }
    template <typename S>
    std::vector<S> structs(const char* name)
    {
        return toStructVec<S>(arg(name), name);
    }

    template <typename S>
    S obj(const char* name, const char* cppName, const S& def = S())
    {
        py::handle o = arg(name);
        if (!o || o.is_none())
            return def;
        if (!py::isinstance<S>(o))
            throw ConvError{std::string("Expected ") + cppName + " for argument '" + name + "'"};
        return o.cast<S>();
    }

    void set(const char* name, py::object value) { results_[name] = std::move(value); }

    py::object result() const
    {
        if (v_.outs.empty())
            return py::none();
        auto get = [&](const char* n) {
            auto it = results_.find(n);
            if (it == results_.end())
                throw std::logic_error(std::string("resection: output ") + n + " not set");
            return it->second;
        };
        if (v_.outs.size() == 1)
            return get(v_.outs[0]);
        py::tuple t(v_.outs.size());
        for (size_t i = 0; i < v_.outs.size(); ++i)
            t[i] = get(v_.outs[i]);
        return std::move(t);
    }

private:
    template <typename F>
    static auto umatFallback(F&& f, const char* name) -> decltype(f())
    {
        try
        {
            return f();
        }
        catch (const ConvError&)
        {
            throw ConvError{std::string("Expected Ptr<cv::UMat> for argument '") + name + "'"};
        }
    }

    const ApiVariant& v_;
    bool umat_;
    std::vector<py::handle> slots_;
    std::vector<py::object> keep_;  // arrays the Mat headers point into
    std::map<std::string, py::object> results_;
};

using Impl = std::function<void(Call&)>;

#define RS_SET_OUT(c, name) c.set(#name, name.result())

//! Python function name -> one implementation per overload, in the headers' order.
using ImplMap = std::map<std::string, std::vector<Impl>>;

}  // namespace resection_py

#endif
