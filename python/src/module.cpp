// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The standalone Python extension `resection._resection` (re-exported by the package `resection`):
// every public function and struct of cv::resection with the calling convention of OpenCV's own
// generated bindings (cv2.resection), so one Python program runs against either.
//
// The argument lists, their order, the number of required arguments, the order of the returned
// tuple and the docstrings come from the headers (api_generated.inc, written by gen_api.py at build
// time). Each overload below only converts its arguments (in C++ declaration order, as cv2 does),
// calls the C++ function with the GIL released and stores its outputs by name.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <opencv2/core.hpp>
#include <opencv2/resection.hpp>

#include <cstdlib>
#include <exception>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "call.hpp"
#include "convert.hpp"

namespace py = pybind11;
namespace rs = cv::resection;
using namespace resection_py;

namespace {

// ---- the generated API tables -----------------------------------------------------------------

struct ApiFunction
{
    const char* name;
    const char* doc;
    std::vector<ApiVariant> variants;
};
struct ApiField
{
    const char* name;
    const char* doc;
};
struct ApiStruct
{
    const char* name;
    const char* doc;
    std::vector<ApiField> fields;
};
struct ApiEnumValue
{
    const char* enumName;
    const char* name;
    int value;
};

#include "api_generated.inc"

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

// ---- errors -------------------------------------------------------------------------------------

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

/** The exception cv2 raises for a failed argument conversion outside overload resolution. */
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

/** Runs a setter conversion and turns a ConvError into the exception cv2 raises there. */
template <typename F>
void setField(F&& f)
{
    try
    {
        f();
    }
    catch (const ConvError& e)
    {
        raiseConvError(e);
    }
}

// Field binders with cv2's getter/setter conversions.
template <typename C>
struct Fields
{
    py::class_<C>& cls;
    const ApiStruct& api;
    std::vector<std::string> names;

    Fields& dbl(const char* n, double C::*p)
    {
        names.push_back(n);
        cls.def_property(
            n, [p](const C& c) { return c.*p; },
            [p](C& c, py::handle v) { setField([&] { c.*p = toDouble(v, "value", c.*p); }); },
            fieldDoc(api, n));
        return *this;
    }
    Fields& i32(const char* n, int C::*p)
    {
        names.push_back(n);
        cls.def_property(
            n, [p](const C& c) { return c.*p; },
            [p](C& c, py::handle v) { setField([&] { c.*p = toInt(v, "value", c.*p); }); },
            fieldDoc(api, n));
        return *this;
    }
    Fields& i64(const char* n, int64 C::*p)
    {
        names.push_back(n);
        cls.def_property(
            n, [p](const C& c) { return (long long)(c.*p); },
            [p](C& c, py::handle v) { setField([&] { c.*p = toInt64(v, "value", c.*p); }); },
            fieldDoc(api, n));
        return *this;
    }
    Fields& boolean(const char* n, bool C::*p)
    {
        names.push_back(n);
        cls.def_property(
            n, [p](const C& c) { return c.*p; },
            [p](C& c, py::handle v) { setField([&] { c.*p = toBool(v, "value", c.*p); }); },
            fieldDoc(api, n));
        return *this;
    }
    template <int m, int k>
    Fields& matx(const char* n, cv::Matx<double, m, k> C::*p)
    {
        names.push_back(n);
        cls.def_property(
            n, [p](const C& c) { return matxToPy(c.*p); },
            [p](C& c, py::handle v) { setField([&] { c.*p = toMatx(v, "value", c.*p); }); },
            fieldDoc(api, n));
        return *this;
    }
    template <typename T, int k>
    Fields& vec(const char* n, cv::Vec<T, k> C::*p)
    {
        names.push_back(n);
        cls.def_property(
            n, [p](const C& c) { return vecToTuple(c.*p); },
            [p](C& c, py::handle v) {
                setField([&] {
                    // cv2: through a Mat and Mat::copyTo(Matx), which converts the depth
                    cv::Matx<T, k, 1> mx = toMatx(v, "value", cv::Matx<T, k, 1>(c.*p));
                    c.*p = cv::Vec<T, k>(mx.val);
                });
            },
            fieldDoc(api, n));
        return *this;
    }
    Fields& size(const char* n, cv::Size C::*p)
    {
        names.push_back(n);
        cls.def_property(
            n, [p](const C& c) { return sizeToTuple(c.*p); },
            [p](C& c, py::handle v) { setField([&] { c.*p = toSize(v, "value", c.*p); }); },
            fieldDoc(api, n));
        return *this;
    }
    Fields& point(const char* n, cv::Point2d C::*p)
    {
        names.push_back(n);
        cls.def_property(
            n, [p](const C& c) { return pointToTuple(c.*p); },
            [p](C& c, py::handle v) { setField([&] { c.*p = toPoint2d(v, "value", c.*p); }); },
            fieldDoc(api, n));
        return *this;
    }
    Fields& str(const char* n, std::string C::*p)
    {
        names.push_back(n);
        cls.def_property(
            n, [p](const C& c) { return py::str(c.*p); },
            [p](C& c, py::handle v) { setField([&] { c.*p = toString(v, "value", c.*p); }); },
            fieldDoc(api, n));
        return *this;
    }
    Fields& vecd(const char* n, std::vector<double> C::*p)
    {
        names.push_back(n);
        cls.def_property(
            n, [p](const C& c) { return vecDoubleToPy(c.*p); },
            [p](C& c, py::handle v) { setField([&] { c.*p = toVecDouble(v, "value"); }); },
            fieldDoc(api, n));
        return *this;
    }
    Fields& veci(const char* n, std::vector<int> C::*p)
    {
        names.push_back(n);
        cls.def_property(
            n, [p](const C& c) { return vecIntToPy(c.*p); },
            [p](C& c, py::handle v) { setField([&] { c.*p = toVecInt(v, "value"); }); },
            fieldDoc(api, n));
        return *this;
    }
    Fields& strs(const char* n, std::vector<std::string> C::*p)
    {
        names.push_back(n);
        cls.def_property(
            n, [p](const C& c) { return stringsToTuple(c.*p); },
            [p](C& c, py::handle v) { setField([&] { c.*p = toStrings(v, "value"); }); },
            fieldDoc(api, n));
        return *this;
    }
    template <typename S>
    Fields& structs(const char* n, std::vector<S> C::*p)
    {
        names.push_back(n);
        cls.def_property(
            n, [p](const C& c) { return structsToTuple(c.*p); },
            [p](C& c, py::handle v) { setField([&] { c.*p = toStructVec<S>(v, "value"); }); },
            fieldDoc(api, n));
        return *this;
    }

    /** __repr__ listing every field; checks that the headers' fields are all bound. */
    void finish(const char* pyName)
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

template <typename C>
Fields<C> bindStruct(py::module_& m, py::class_<C>& cls, const char* name)
{
    const ApiStruct& api = apiStruct(name);
    cls.doc() = api.doc;
    cls.def(py::init<>());
    cls.def("__copy__", [](const C& c) { return C(c); });
    cls.def("__deepcopy__", [](const C& c, py::dict) { return C(c); });
    (void)m;
    return Fields<C>{cls, api, {}};
}

// ---- the functions ----------------------------------------------------------------------------

ImplMap functionImpls()
{
    ImplMap f;
    addBlockStageImpls(f);  // absolute_orientation.hpp, angles.hpp, block.hpp, block_io.hpp
    addBundleImpls(f);      // bundle.hpp

    // p3p.hpp
    f["spaceResection"] = {
        [](Call& c) {
            cv::Mat obj = c.in("objectPoints"), img = c.in("imageCoordinates");
            double pd = c.dbl("principalDistance");
            std::vector<rs::ExteriorOrientation> sol;
            int r = callCv([&] { return rs::spaceResection(obj, img, pd, sol); });
            c.set("retval", py::int_(r));
            c.set("solutions", structsToTuple(sol));
        },
        [](Call& c) {
            cv::Mat obj = c.in("objectPoints"), img = c.in("imageCoordinates");
            double pd = c.dbl("principalDistance");
            auto params = c.obj<rs::P3PParams>("params", "cv::resection::P3PParams");
            std::vector<rs::ExteriorOrientation> sol;
            int r = callCv([&] { return rs::spaceResection(obj, img, pd, params, sol); });
            c.set("retval", py::int_(r));
            c.set("solutions", structsToTuple(sol));
        }};
    f["solveP3P"] = {
        [](Call& c) {
            cv::Mat obj = c.in("objectPoints"), img = c.in("imagePoints"), K = c.in("cameraMatrix"),
                    d = c.in("distCoeffs");
            OutMats rvecs = c.outs("rvecs"), tvecs = c.outs("tvecs");
            int r = callCv([&] { return rs::solveP3P(obj, img, K, d, rvecs.mats, tvecs.mats); });
            c.set("retval", py::int_(r));
            RS_SET_OUT(c, rvecs);
            RS_SET_OUT(c, tvecs);
        },
        [](Call& c) {
            cv::Mat obj = c.in("objectPoints"), img = c.in("imagePoints"), K = c.in("cameraMatrix"),
                    d = c.in("distCoeffs");
            auto params = c.obj<rs::P3PParams>("params", "cv::resection::P3PParams");
            OutMats rvecs = c.outs("rvecs"), tvecs = c.outs("tvecs");
            OutMat conditioning = c.out("conditioning"), approximate = c.out("approximate");
            int r = callCv([&] {
                return rs::solveP3P(obj, img, K, d, params, rvecs.mats, tvecs.mats,
                                    conditioning.mat, approximate.mat);
            });
            c.set("retval", py::int_(r));
            RS_SET_OUT(c, rvecs);
            RS_SET_OUT(c, tvecs);
            RS_SET_OUT(c, conditioning);
            RS_SET_OUT(c, approximate);
        }};
    f["popeToRotationMatrix"] = {[](Call& c) {
        cv::Matx<double, 4, 1> p = toMatx(c.arg("pope"), "pope", cv::Matx<double, 4, 1>());
        cv::Vec4d pope(p.val);
        cv::Matx33d R = callCv([&] { return rs::popeToRotationMatrix(pope); });
        c.set("retval", matxToPy(R));
    }};
    f["rotationMatrixToPope"] = {[](Call& c) {
        cv::Matx33d R = toMatx(c.arg("R"), "R", cv::Matx33d());
        cv::Vec4d p = callCv([&] { return rs::rotationMatrixToPope(R); });
        c.set("retval", vecToTuple(p));
    }};
    f["exteriorOrientationToRvecTvec"] = {[](Call& c) {
        auto eo = c.obj<rs::ExteriorOrientation>("eo", "cv::resection::ExteriorOrientation");
        OutMat rvec = c.out("rvec"), tvec = c.out("tvec");
        callCv([&] { rs::exteriorOrientationToRvecTvec(eo, rvec.mat, tvec.mat); });
        RS_SET_OUT(c, rvec);
        RS_SET_OUT(c, tvec);
    }};
    f["exteriorOrientationFromRvecTvec"] = {[](Call& c) {
        cv::Mat rvec = c.in("rvec"), tvec = c.in("tvec");
        auto eo = callCv([&] { return rs::exteriorOrientationFromRvecTvec(rvec, tvec); });
        c.set("retval", py::cast(eo));
    }};
    f["criticalConic"] = {[](Call& c) {
        auto a = c.obj<rs::ExteriorOrientation>("first", "cv::resection::ExteriorOrientation");
        auto b = c.obj<rs::ExteriorOrientation>("second", "cv::resection::ExteriorOrientation");
        double pd = c.dbl("principalDistance");
        cv::Matx33d C = callCv([&] { return rs::criticalConic(a, b, pd); });
        c.set("retval", matxToPy(C));
    }};
    f["criticalCurveAngle"] = {[](Call& c) {
        auto a = c.obj<rs::ExteriorOrientation>("first", "cv::resection::ExteriorOrientation");
        auto b = c.obj<rs::ExteriorOrientation>("second", "cv::resection::ExteriorOrientation");
        cv::Point2d p = c.point("imagePoint");
        double pd = c.dbl("principalDistance");
        double r = callCv([&] { return rs::criticalCurveAngle(a, b, p, pd); });
        c.set("retval", py::float_(r));
    }};
    f["criticalConicPixels"] = {[](Call& c) {
        cv::Mat r1 = c.in("rvec1"), t1 = c.in("tvec1"), r2 = c.in("rvec2"), t2 = c.in("tvec2"),
                K = c.in("cameraMatrix");
        cv::Matx33d C = callCv([&] { return rs::criticalConicPixels(r1, t1, r2, t2, K); });
        c.set("retval", matxToPy(C));
    }};
    f["criticalCurveAnglePixels"] = {[](Call& c) {
        cv::Mat r1 = c.in("rvec1"), t1 = c.in("tvec1"), r2 = c.in("rvec2"), t2 = c.in("tvec2"),
                K = c.in("cameraMatrix"), d = c.in("distCoeffs");
        cv::Point2d p = c.point("imagePoint");
        double r = callCv([&] { return rs::criticalCurveAnglePixels(r1, t1, r2, t2, K, d, p); });
        c.set("retval", py::float_(r));
    }};

    // pnp_ransac.hpp
    f["solvePnPRansac"] = {
        [](Call& c) {
            cv::Mat obj = c.in("objectPoints"), img = c.in("imagePoints"), K = c.in("cameraMatrix"),
                    d = c.in("distCoeffs");
            OutMat rvec = c.out("rvec"), tvec = c.out("tvec"), inliers = c.out("inliers");
            auto params = c.obj<rs::RansacParams>("params", "cv::resection::RansacParams");
            bool r = callCv([&] {
                return rs::solvePnPRansac(obj, img, K, d, rvec.mat, tvec.mat, inliers.mat, params);
            });
            c.set("retval", py::bool_(r));
            RS_SET_OUT(c, rvec);
            RS_SET_OUT(c, tvec);
            RS_SET_OUT(c, inliers);
        },
        [](Call& c) {
            cv::Mat obj = c.in("objectPoints"), img = c.in("imagePoints"), K = c.in("cameraMatrix"),
                    d = c.in("distCoeffs");
            OutMat rvec = c.out("rvec"), tvec = c.out("tvec"), inliers = c.out("inliers");
            auto params = c.obj<rs::RansacParams>("params", "cv::resection::RansacParams");
            rs::RansacReport report;
            bool r = callCv([&] {
                return rs::solvePnPRansac(obj, img, K, d, rvec.mat, tvec.mat, inliers.mat, params,
                                          report);
            });
            c.set("retval", py::bool_(r));
            RS_SET_OUT(c, rvec);
            RS_SET_OUT(c, tvec);
            RS_SET_OUT(c, inliers);
            c.set("report", py::cast(report));
        }};

    // twin_p4p.hpp
    f["knownPointDistances"] = {[](Call& c) {
        cv::Mat P = c.in("knownPoints"), img = c.in("imagePoints"), K = c.in("cameraMatrix"),
                d = c.in("distCoeffs");
        bool refine = c.boolean("refine", true);
        cv::Vec4d r = callCv([&] { return rs::knownPointDistances(P, img, K, d, refine); });
        c.set("retval", vecToTuple(r));
    }};
    f["intersectTwinP4P"] = {[](Call& c) {
        cv::Mat P = c.in("knownPoints"), kl = c.in("knownPixelsLeft"),
                kr = c.in("knownPixelsRight"), pl = c.in("pixelsLeft"), pr = c.in("pixelsRight"),
                Kl = c.in("cameraMatrixLeft"), dl = c.in("distCoeffsLeft"),
                Kr = c.in("cameraMatrixRight"), dr = c.in("distCoeffsRight");
        OutMat points3d = c.out("points3d");
        int method = c.i32("method", rs::TWIN_P4P_VIRTUAL_BASIS);
        OutMat quality = c.out("quality"), residuals = c.out("residuals");
        bool refine = c.boolean("refineDistances", true);
        callCv([&] {
            rs::intersectTwinP4P(P, kl, kr, pl, pr, Kl, dl, Kr, dr, points3d.mat, method,
                                 quality.mat, residuals.mat, refine);
        });
        RS_SET_OUT(c, points3d);
        RS_SET_OUT(c, quality);
        RS_SET_OUT(c, residuals);
    }};
    f["intersectBarycentric"] = {[](Call& c) {
        cv::Mat P = c.in("knownPoints"), kl = c.in("knownImageLeft"), kr = c.in("knownImageRight"),
                il = c.in("imageLeft"), ir = c.in("imageRight");
        double fl = c.dbl("principalDistanceLeft"), fr = c.dbl("principalDistanceRight");
        OutMat points3d = c.out("points3d");
        int method = c.i32("method", rs::TWIN_P4P_VIRTUAL_BASIS);
        OutMat quality = c.out("quality"), residuals = c.out("residuals");
        cv::Mat dl = c.in("distancesLeft"), dr = c.in("distancesRight");
        bool refine = c.boolean("refineDistances", true);
        callCv([&] {
            rs::intersectBarycentric(P, kl, kr, il, ir, fl, fr, points3d.mat, method, quality.mat,
                                     residuals.mat, dl, dr, refine);
        });
        RS_SET_OUT(c, points3d);
        RS_SET_OUT(c, quality);
        RS_SET_OUT(c, residuals);
    }};
    f["intersectTwinP4PTheodolite"] = {[](Call& c) {
        cv::Mat P = c.in("knownPoints"), kl = c.in("knownDirectionsLeft"),
                kr = c.in("knownDirectionsRight"), dl = c.in("directionsLeft"),
                dr = c.in("directionsRight");
        OutMat points3d = c.out("points3d");
        int method = c.i32("method", rs::TWIN_P4P_VIRTUAL_BASIS);
        OutMat quality = c.out("quality"), residuals = c.out("residuals");
        bool refine = c.boolean("refineDistances", true);
        callCv([&] {
            rs::intersectTwinP4PTheodolite(P, kl, kr, dl, dr, points3d.mat, method, quality.mat,
                                           residuals.mat, refine);
        });
        RS_SET_OUT(c, points3d);
        RS_SET_OUT(c, quality);
        RS_SET_OUT(c, residuals);
    }};
    f["barycentricCoordinates"] = {[](Call& c) {
        cv::Mat pts = c.in("points"), tet = c.in("tetrahedron");
        OutMat lambdas = c.out("lambdas");
        callCv([&] { rs::barycentricCoordinates(pts, tet, lambdas.mat); });
        RS_SET_OUT(c, lambdas);
    }};

    // relative_orientation.hpp
    const char* roName = "cv::resection::RelativeOrientationParams";
    f["relativeOrientation"] = {[roName](Call& c) {
        cv::Mat p1 = c.in("points1"), p2 = c.in("points2"), K1 = c.in("cameraMatrix1"),
                d1 = c.in("distCoeffs1"), K2 = c.in("cameraMatrix2"), d2 = c.in("distCoeffs2");
        auto params = c.obj<rs::RelativeOrientationParams>("params", roName);
        std::vector<rs::RelativeOrientation> sol;
        int r =
            callCv([&] { return rs::relativeOrientation(p1, p2, K1, d1, K2, d2, sol, params); });
        c.set("retval", py::int_(r));
        c.set("solutions", structsToTuple(sol));
    }};
    // the report overload, CV_EXPORTS_AS(relativeOrientationWithReport) in the header
    f["relativeOrientationWithReport"] = {[roName](Call& c) {
        cv::Mat p1 = c.in("points1"), p2 = c.in("points2"), K1 = c.in("cameraMatrix1"),
                d1 = c.in("distCoeffs1"), K2 = c.in("cameraMatrix2"), d2 = c.in("distCoeffs2");
        auto params = c.obj<rs::RelativeOrientationParams>("params", roName);
        std::vector<rs::RelativeOrientation> sol;
        rs::RelativeOrientationReport report;
        int r = callCv(
            [&] { return rs::relativeOrientation(p1, p2, K1, d1, K2, d2, sol, params, report); });
        c.set("retval", py::int_(r));
        c.set("solutions", structsToTuple(sol));
        c.set("report", py::cast(report));
    }};
    f["relativeOrientationPhotogrammetric"] = {[roName](Call& c) {
        cv::Mat i1 = c.in("imageCoordinates1"), i2 = c.in("imageCoordinates2");
        double pd = c.dbl("principalDistance");
        auto params = c.obj<rs::RelativeOrientationParams>("params", roName);
        std::vector<rs::RelativeOrientation> sol;
        rs::RelativeOrientationReport report;
        int r = callCv([&] {
            return rs::relativeOrientationPhotogrammetric(i1, i2, pd, sol, params, report);
        });
        c.set("retval", py::int_(r));
        c.set("solutions", structsToTuple(sol));
        c.set("report", py::cast(report));
    }};
    auto findRO = [roName](Call& c, bool withReport) {
        cv::Mat p1 = c.in("points1"), p2 = c.in("points2"), K1 = c.in("cameraMatrix1"),
                d1 = c.in("distCoeffs1"), K2 = c.in("cameraMatrix2"), d2 = c.in("distCoeffs2");
        OutMat R = c.out("R"), t = c.out("t"), inliers = c.out("inliers");
        auto params = c.obj<rs::RansacParams>("params", "cv::resection::RansacParams");
        auto roParams = c.obj<rs::RelativeOrientationParams>("roParams", roName);
        rs::RelativeOrientation orientation;
        rs::RansacReport report;
        bool r = callCv([&] {
            if (withReport)
                return rs::findRelativeOrientation(p1, p2, K1, d1, K2, d2, R.mat, t.mat,
                                                   orientation, inliers.mat, params, roParams,
                                                   report);
            return rs::findRelativeOrientation(p1, p2, K1, d1, K2, d2, R.mat, t.mat, orientation,
                                               inliers.mat, params, roParams);
        });
        c.set("retval", py::bool_(r));
        RS_SET_OUT(c, R);
        RS_SET_OUT(c, t);
        c.set("orientation", py::cast(orientation));
        RS_SET_OUT(c, inliers);
        if (withReport)
            c.set("report", py::cast(report));
    };
    f["findRelativeOrientation"] = {[findRO](Call& c) { findRO(c, false); },
                                    [findRO](Call& c) { findRO(c, true); }};
    f["relativeOrientationToRt"] = {[](Call& c) {
        auto o =
            c.obj<rs::RelativeOrientation>("orientation", "cv::resection::RelativeOrientation");
        OutMat R = c.out("R"), t = c.out("t");
        callCv([&] { rs::relativeOrientationToRt(o, R.mat, t.mat); });
        RS_SET_OUT(c, R);
        RS_SET_OUT(c, t);
    }};
    f["relativeOrientationFromRt"] = {[](Call& c) {
        cv::Mat R = c.in("R"), t = c.in("t");
        auto o = callCv([&] { return rs::relativeOrientationFromRt(R, t); });
        c.set("retval", py::cast(o));
    }};
    f["relativeOrientationFromAngles"] = {[](Call& c) {
        double a = c.dbl("phi1"), b = c.dbl("kappa1"), o = c.dbl("omega2"), p = c.dbl("phi2"),
               k = c.dbl("kappa2");
        auto r = callCv([&] { return rs::relativeOrientationFromAngles(a, b, o, p, k); });
        c.set("retval", py::cast(r));
    }};
    return f;
}

}  // namespace

PYBIND11_MODULE(_resection, m)
{
    py::options options;
    options.disable_function_signatures();  // the docstrings carry cv2's signature lines
    initPyTypes();
#if PYBIND11_VERSION_MAJOR == 2 && PYBIND11_VERSION_MINOR < 12
    // pybind11 < 2.12 reads numpy 2's dtype layout wrongly (silently wrong strides): refuse.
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

    m.doc() =
        "Closed-form photogrammetric orientation (cv::resection), with the calling convention of "
        "OpenCV's Python bindings (cv2.resection).";
    m.attr("__version__") = RESECTION_VERSION;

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

    // enums: module-level ints, as cv2 names them
    for (const auto& e : kApiEnumValues)
        m.attr(e.name) = py::int_(e.value);

    // structs
    py::class_<rs::ExteriorOrientation> eo(m, "ExteriorOrientation");
    bindStruct(m, eo, "ExteriorOrientation")
        .vec("station", &rs::ExteriorOrientation::station)
        .matx("R", &rs::ExteriorOrientation::R)
        .vec("pope", &rs::ExteriorOrientation::pope)
        .dbl("n", &rs::ExteriorOrientation::n)
        .dbl("fourthPointError", &rs::ExteriorOrientation::fourthPointError)
        .dbl("conditioning", &rs::ExteriorOrientation::conditioning)
        .boolean("approximate", &rs::ExteriorOrientation::approximate)
        .dbl("rayError", &rs::ExteriorOrientation::rayError)
        .finish("ExteriorOrientation");

    py::class_<rs::P3PParams> p3pp(m, "P3PParams");
    bindStruct(m, p3pp, "P3PParams")
        .boolean("approximate", &rs::P3PParams::approximate)
        .dbl("maxRayError", &rs::P3PParams::maxRayError)
        .finish("P3PParams");

    py::class_<rs::RansacParams> rp(m, "RansacParams");
    bindStruct(m, rp, "RansacParams")
        .dbl("threshold", &rs::RansacParams::threshold)
        .dbl("confidence", &rs::RansacParams::confidence)
        .i32("maxIterations", &rs::RansacParams::maxIterations)
        .i64("seed", &rs::RansacParams::seed)
        .i32("score", &rs::RansacParams::score)
        .boolean("localOptimization", &rs::RansacParams::localOptimization)
        .boolean("refine", &rs::RansacParams::refine)
        .boolean("fourthPointCheck", &rs::RansacParams::fourthPointCheck)
        .finish("RansacParams");

    py::class_<rs::RansacReport> rr(m, "RansacReport");
    bindStruct(m, rr, "RansacReport")
        .i32("iterations", &rs::RansacReport::iterations)
        .i32("degenerateSamples", &rs::RansacReport::degenerateSamples)
        .i32("modelsScored", &rs::RansacReport::modelsScored)
        .i32("localOptimizations", &rs::RansacReport::localOptimizations)
        .i32("inlierCount", &rs::RansacReport::inlierCount)
        .dbl("rmsError", &rs::RansacReport::rmsError)
        .boolean("success", &rs::RansacReport::success)
        .i32("stopReason", &rs::RansacReport::stopReason)
        .i32("minimumSupport", &rs::RansacReport::minimumSupport)
        .finish("RansacReport");

    py::class_<rs::RelativeOrientationParams> rop(m, "RelativeOrientationParams");
    bindStruct(m, rop, "RelativeOrientationParams")
        .dbl("yParallaxThreshold", &rs::RelativeOrientationParams::yParallaxThreshold)
        .boolean("hartleyNormalization", &rs::RelativeOrientationParams::hartleyNormalization)
        .boolean("svd", &rs::RelativeOrientationParams::svd)
        .i32("residual", &rs::RelativeOrientationParams::residual)
        .i32("selection", &rs::RelativeOrientationParams::selection)
        .boolean("refine", &rs::RelativeOrientationParams::refine)
        .i32("maxIterations", &rs::RelativeOrientationParams::maxIterations)
        .dbl("consistencyTolerance", &rs::RelativeOrientationParams::consistencyTolerance)
        .finish("RelativeOrientationParams");

    py::class_<rs::RelativeOrientation> ro(m, "RelativeOrientation");
    bindStruct(m, ro, "RelativeOrientation")
        .dbl("phi1", &rs::RelativeOrientation::phi1)
        .dbl("kappa1", &rs::RelativeOrientation::kappa1)
        .dbl("omega2", &rs::RelativeOrientation::omega2)
        .dbl("phi2", &rs::RelativeOrientation::phi2)
        .dbl("kappa2", &rs::RelativeOrientation::kappa2)
        .matx("m", &rs::RelativeOrientation::m)
        .matx("n", &rs::RelativeOrientation::n)
        .vec("baseDirection", &rs::RelativeOrientation::baseDirection)
        .dbl("yParallaxRms", &rs::RelativeOrientation::yParallaxRms)
        .dbl("rmsError", &rs::RelativeOrientation::rmsError)
        .i32("candidates", &rs::RelativeOrientation::candidates)
        .i32("eigenvectorIndex", &rs::RelativeOrientation::eigenvectorIndex)
        .dbl("eigenvalue", &rs::RelativeOrientation::eigenvalue)
        .i32("rankDeficiency", &rs::RelativeOrientation::rankDeficiency)
        .i32("pointsInFront", &rs::RelativeOrientation::pointsInFront)
        .vecd("approximation", &rs::RelativeOrientation::approximation)
        .finish("RelativeOrientation");

    py::class_<rs::RelativeOrientationReport> ror(m, "RelativeOrientationReport");
    bindStruct(m, ror, "RelativeOrientationReport")
        .vecd("eigenvalues", &rs::RelativeOrientationReport::eigenvalues)
        .dbl("threshold", &rs::RelativeOrientationReport::threshold)
        .structs("approximations", &rs::RelativeOrientationReport::approximations)
        .veci("approximationSolution", &rs::RelativeOrientationReport::approximationSolution)
        .finish("RelativeOrientationReport");

    // absolute_orientation.hpp
    py::class_<rs::SimilarityReport> sr(m, "SimilarityReport");
    bindStruct(m, sr, "SimilarityReport")
        .dbl("rmsError", &rs::SimilarityReport::rmsError)
        .boolean("reflection", &rs::SimilarityReport::reflection)
        .dbl("reflectionRmsError", &rs::SimilarityReport::reflectionRmsError)
        .vecd("residuals", &rs::SimilarityReport::residuals)
        .finish("SimilarityReport");

    // block.hpp
    py::class_<rs::BlockCamera> bc(m, "BlockCamera");
    bindStruct(m, bc, "BlockCamera")
        .size("imageSize", &rs::BlockCamera::imageSize)
        .vec("pixelSize", &rs::BlockCamera::pixelSize)
        .dbl("principalDistance", &rs::BlockCamera::principalDistance)
        .point("principalPoint", &rs::BlockCamera::principalPoint)
        .finish("BlockCamera");

    py::class_<rs::BlockOptions> bo(m, "BlockOptions");
    bindStruct(m, bo, "BlockOptions")
        .vec("referencePair", &rs::BlockOptions::referencePair)
        .veci("order", &rs::BlockOptions::order)
        .i32("routes", &rs::BlockOptions::routes)
        .i32("minCommonPoints", &rs::BlockOptions::minCommonPoints)
        .i32("minModelPoints", &rs::BlockOptions::minModelPoints)
        .i32("ransacIterations", &rs::BlockOptions::ransacIterations)
        .dbl("maxConvergenceDeg", &rs::BlockOptions::maxConvergenceDeg)
        .dbl("minIntersectionAngleDeg", &rs::BlockOptions::minIntersectionAngleDeg)
        .dbl("inlierThreshold", &rs::BlockOptions::inlierThreshold)
        .i64("seed", &rs::BlockOptions::seed)
        .i32("refinementRounds", &rs::BlockOptions::refinementRounds)
        .i32("angleOrder", &rs::BlockOptions::angleOrder)
        .boolean("verbose", &rs::BlockOptions::verbose)
        .finish("BlockOptions");

    py::class_<rs::BlockImage> bi(m, "BlockImage");
    bindStruct(m, bi, "BlockImage")
        .boolean("oriented", &rs::BlockImage::oriented)
        .matx("R", &rs::BlockImage::R)
        .vec("centre", &rs::BlockImage::centre)
        .vec("angles", &rs::BlockImage::angles)
        .i32("angleOrder", &rs::BlockImage::angleOrder)
        .i32("route", &rs::BlockImage::route)
        .i32("partner", &rs::BlockImage::partner)
        .dbl("rmsError", &rs::BlockImage::rmsError)
        .i32("observations", &rs::BlockImage::observations)
        .i32("inliers", &rs::BlockImage::inliers)
        .str("reason", &rs::BlockImage::reason)
        .finish("BlockImage");

    py::class_<rs::BlockReport> brp(m, "BlockReport");
    bindStruct(m, brp, "BlockReport")
        .i32("datum", &rs::BlockReport::datum)
        .vec("referencePair", &rs::BlockReport::referencePair)
        .veci("order", &rs::BlockReport::order)
        .vecd("connectionRms", &rs::BlockReport::connectionRms)
        .dbl("imageRms", &rs::BlockReport::imageRms)
        .dbl("inlierThreshold", &rs::BlockReport::inlierThreshold)
        .dbl("controlScale", &rs::BlockReport::controlScale)
        .dbl("controlRms", &rs::BlockReport::controlRms)
        .i32("controlPoints", &rs::BlockReport::controlPoints)
        .boolean("controlReflection", &rs::BlockReport::controlReflection)
        .veci("unoriented", &rs::BlockReport::unoriented)
        .veci("unplacedPoints", &rs::BlockReport::unplacedPoints)
        .dbl("seconds", &rs::BlockReport::seconds)
        .finish("BlockReport");

    // bundle.hpp
    py::class_<rs::InteriorOrientation> io(m, "InteriorOrientation");
    bindStruct(m, io, "InteriorOrientation")
        .size("imageSize", &rs::InteriorOrientation::imageSize)
        .vec("pixelSize", &rs::InteriorOrientation::pixelSize)
        .dbl("c", &rs::InteriorOrientation::c)
        .dbl("x0", &rs::InteriorOrientation::x0)
        .dbl("y0", &rs::InteriorOrientation::y0)
        .dbl("K1", &rs::InteriorOrientation::K1)
        .dbl("K2", &rs::InteriorOrientation::K2)
        .dbl("K3", &rs::InteriorOrientation::K3)
        .dbl("P1", &rs::InteriorOrientation::P1)
        .dbl("P2", &rs::InteriorOrientation::P2)
        .dbl("B1", &rs::InteriorOrientation::B1)
        .dbl("B2", &rs::InteriorOrientation::B2)
        .finish("InteriorOrientation");

    py::class_<rs::BundleOptions> bno(m, "BundleOptions");
    bindStruct(m, bno, "BundleOptions")
        .i32("calibrate", &rs::BundleOptions::calibrate)
        .veci("imageCameras", &rs::BundleOptions::imageCameras)
        .i32("datum", &rs::BundleOptions::datum)
        .vec("minimalPoints", &rs::BundleOptions::minimalPoints)
        .dbl("controlSigma", &rs::BundleOptions::controlSigma)
        .dbl("imageSigma", &rs::BundleOptions::imageSigma)
        .i32("loss", &rs::BundleOptions::loss)
        .dbl("lossScale", &rs::BundleOptions::lossScale)
        .dbl("outlierSigmas", &rs::BundleOptions::outlierSigmas)
        .i32("minRays", &rs::BundleOptions::minRays)
        .i32("maxIterations", &rs::BundleOptions::maxIterations)
        .dbl("functionTolerance", &rs::BundleOptions::functionTolerance)
        .i32("linearSolver", &rs::BundleOptions::linearSolver)
        .i32("threads", &rs::BundleOptions::threads)
        .boolean("precisions", &rs::BundleOptions::precisions)
        .dbl("correlationLimit", &rs::BundleOptions::correlationLimit)
        .i32("angleOrder", &rs::BundleOptions::angleOrder)
        .boolean("verbose", &rs::BundleOptions::verbose)
        .finish("BundleOptions");

    py::class_<rs::BundleImage> bni(m, "BundleImage");
    bindStruct(m, bni, "BundleImage")
        .boolean("adjusted", &rs::BundleImage::adjusted)
        .i32("camera", &rs::BundleImage::camera)
        .matx("R", &rs::BundleImage::R)
        .vec("centre", &rs::BundleImage::centre)
        .vec("angles", &rs::BundleImage::angles)
        .i32("angleOrder", &rs::BundleImage::angleOrder)
        .vec("anglesSigma", &rs::BundleImage::anglesSigma)
        .vec("centreSigma", &rs::BundleImage::centreSigma)
        .dbl("rmsError", &rs::BundleImage::rmsError)
        .i32("observations", &rs::BundleImage::observations)
        .i32("outliers", &rs::BundleImage::outliers)
        .finish("BundleImage");

    py::class_<rs::BundleReport> bnr(m, "BundleReport");
    bindStruct(m, bnr, "BundleReport")
        .boolean("converged", &rs::BundleReport::converged)
        .str("message", &rs::BundleReport::message)
        .i32("iterations", &rs::BundleReport::iterations)
        .i32("datum", &rs::BundleReport::datum)
        .str("linearSolver", &rs::BundleReport::linearSolver)
        .dbl("sigma0", &rs::BundleReport::sigma0)
        .dbl("rmsError", &rs::BundleReport::rmsError)
        .dbl("initialRmsError", &rs::BundleReport::initialRmsError)
        .i32("observations", &rs::BundleReport::observations)
        .i32("unknowns", &rs::BundleReport::unknowns)
        .i32("redundancy", &rs::BundleReport::redundancy)
        .structs("cameraSigmas", &rs::BundleReport::cameraSigmas)
        .strs("correlations", &rs::BundleReport::correlations)
        .veci("outliers", &rs::BundleReport::outliers)
        .veci("pointRays", &rs::BundleReport::pointRays)
        .vecd("pointRms", &rs::BundleReport::pointRms)
        .veci("weakPoints", &rs::BundleReport::weakPoints)
        .dbl("controlRms", &rs::BundleReport::controlRms)
        .boolean("precisionsComputed", &rs::BundleReport::precisionsComputed)
        .dbl("seconds", &rs::BundleReport::seconds)
        .finish("BundleReport");

    if (std::size(kApiStructs) != 16)
        throw std::logic_error("resection: the headers declare structs the bindings do not wrap");

    // functions: every one of the headers must have an implementation per overload
    auto impls = functionImpls();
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
