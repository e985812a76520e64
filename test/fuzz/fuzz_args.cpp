// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
#include "fuzz_args.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>

namespace rfuzz {

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
const double kDenorm = std::numeric_limits<double>::denorm_min();

const char* const kDepthNames[] = {"8U", "8S", "16U", "16S", "32S", "32F", "64F", "16F"};

//! The values of a Mat as doubles, row-major over its elements and channels (any depth but 16F).
std::vector<double> valuesOf(const cv::Mat& m)
{
    std::vector<double> out;
    if (m.empty() || m.depth() == CV_16F)
        return out;
    cv::Mat d;
    m.convertTo(d, CV_64F);
    d = d.reshape(1, 1);
    out.assign(d.ptr<double>(), d.ptr<double>() + d.total());
    return out;
}

}  // namespace

void markValues(Call& c, const std::string& name, const std::vector<double>& v)
{
    bool nonFinite = false, range = false;
    for (double x : v)
    {
        if (!std::isfinite(x) && !nonFinite)
            c.bad(BAD_NONFINITE, name + " has " + num(x)), nonFinite = true;
        if (std::isfinite(x) && std::abs(x) > kMaxValue && !range)
            c.bad(BAD_RANGE, name + " has " + num(x)), range = true;
    }
}

void markPope(Call& c, const std::string& name, const std::vector<double>& v)
{
    bool zero = true;
    for (double x : v)
    {
        if (!std::isfinite(x))
        {
            c.bad(BAD_NONFINITE, name + " has " + num(x));
            return;
        }
        zero = zero && x == 0.0;
    }
    if (zero)
        c.bad(BAD_PARAM, name + " is zero");
}

namespace {

//! dims-channel or 1-channel Mat of the coordinates in `depth`.
cv::Mat coordsMat(const std::vector<double>& coords, int n, int dims, int rows, int cols, int type)
{
    if (n <= 0)
        return cv::Mat(rows, cols, type);  // empty, but of the type asked for
    cv::Mat d(rows, cols, CV_MAKETYPE(CV_64F, CV_MAT_CN(type)));
    if (n > 0)
        std::memcpy(d.data, coords.data(), sizeof(double) * static_cast<size_t>(n) * dims);
    cv::Mat out;
    d.convertTo(out, CV_MAT_DEPTH(type));
    return out;
}

}  // namespace

double specialValue(Tape& t)
{
    static const double table[16] = {kNaN, kInf, -kInf, kDenorm, -kDenorm, 1e300, -1e300, 1e-300,
                                     0.0,  -0.0, 1e150, -1e150,  DBL_MAX,  1e155, 1e160,  DBL_MIN};
    return table[t.pick(16)];
}

void injectSpecials(Tape& t, Call& c, std::vector<double>& v, const std::string& name)
{
    const int count = t.choose(8, 5) >= 5 ? t.pick(3) + 1 : 0;  // level 3: 3/8 of the calls
    for (int i = 0; i < count && !v.empty(); ++i)
    {
        const size_t at = t.u16() % v.size();
        v[at] = specialValue(t);
        c.note(name + "[" + std::to_string(at) + "]=" + num(v[at]));
    }
}

bool hasDuplicate(const std::vector<double>& v, int dims, int count)
{
    if (count < 2 || v.size() < static_cast<size_t>(count) * dims)
        return false;
    std::vector<std::vector<double>> points;
    for (int i = 0; i < count; ++i)
        points.emplace_back(v.begin() + i * dims, v.begin() + (i + 1) * dims);
    std::sort(points.begin(), points.end());
    for (int i = 1; i < count; ++i)
        if (points[i] == points[i - 1])
            return true;
    return false;
}

bool allZeroZ(const std::vector<double>& v, int count)
{
    if (count < 1 || v.size() < static_cast<size_t>(count) * 3)
        return false;
    for (int i = 0; i < count; ++i)
        if (v[3 * i + 2] != 0.0)
            return false;
    return true;
}

bool allIdentical(const std::vector<double>& v, int dims)
{
    if (v.size() < static_cast<size_t>(dims))
        return false;
    for (size_t i = dims; i < v.size(); ++i)
        if (!(v[i] == v[i % dims]))
            return false;
    return true;
}

cv::_InputArray InputArg::in() const
{
    switch (holder)
    {
    case H_MAT: return cv::_InputArray(mat);
    case H_P2D: return cv::_InputArray(p2d);
    case H_P2F: return cv::_InputArray(p2f);
    case H_P3D: return cv::_InputArray(p3d);
    case H_P3F: return cv::_InputArray(p3f);
    case H_VD: return cv::_InputArray(vd);
    case H_NONE: break;
    }
    return cv::noArray();
}

InputArg noneArg() { return InputArg(); }

namespace {

//! Layouts 0-11 of pointsArg: the documented ones.
void goodPoints(InputArg& a, int layout, const std::vector<double>& xyz, int n, int dims)
{
    const int cn = CV_MAKETYPE(CV_64F, dims), cnf = CV_MAKETYPE(CV_32F, dims);
    a.holder = InputArg::H_MAT;
    if (n == 0 && (layout == 6 || layout == 7))
        layout = 0;  // no ROI of nothing
    switch (layout)
    {
    case 0:
    case 11: a.mat = coordsMat(xyz, n, dims, n, dims, CV_64F); break;
    case 1: a.mat = coordsMat(xyz, n, dims, n, dims, CV_32F); break;
    case 2: a.mat = coordsMat(xyz, n, dims, 1, n, cn); break;
    case 3: a.mat = coordsMat(xyz, n, dims, n, 1, cnf); break;
    case 8: a.mat = coordsMat(xyz, n, dims, n, 1, cn); break;
    case 9: a.mat = coordsMat(xyz, n, dims, 1, n, cnf); break;
    case 6: {
        cv::Mat big(n + 3, dims + 2, CV_64F, cv::Scalar(7.0));
        coordsMat(xyz, n, dims, n, dims, CV_64F).copyTo(big(cv::Rect(1, 2, dims, n)));
        a.mat = big(cv::Rect(1, 2, dims, n));
        break;
    }
    case 7: {
        cv::Mat big(n, 3, cnf, cv::Scalar::all(7.0));
        coordsMat(xyz, n, dims, n, 1, cnf).copyTo(big.col(1));
        a.mat = big.col(1);
        break;
    }
    default:  // 4, 5, 10: std::vector of points
        for (int i = 0; i < n; ++i)
        {
            const double* p = &xyz[static_cast<size_t>(i) * dims];
            if (dims == 2 && layout != 5)
                a.p2d.emplace_back(p[0], p[1]);
            else if (dims == 2)
                a.p2f.emplace_back(static_cast<float>(p[0]), static_cast<float>(p[1]));
            else if (layout != 5)
                a.p3d.emplace_back(p[0], p[1], p[2]);
            else
                a.p3f.emplace_back(static_cast<float>(p[0]), static_cast<float>(p[1]),
                                   static_cast<float>(p[2]));
        }
        a.holder = dims == 2 ? (layout == 5 ? InputArg::H_P2F : InputArg::H_P2D)
                             : (layout == 5 ? InputArg::H_P3F : InputArg::H_P3D);
        a.values = layout == 5 ? valuesOf(cv::Mat(coordsMat(xyz, n, dims, n, dims, CV_32F))) : xyz;
        return;
    }
    a.values = valuesOf(a.mat);
}

//! Layouts 12-15 of pointsArg: wrong depth, wrong shape, empty, 3-D.
void badPoints(Tape& t, Call& c, InputArg& a, int layout, const std::vector<double>& xyz, int n,
               int dims, const std::string& name)
{
    a.holder = InputArg::H_MAT;
    if (layout == 12)
    {
        static const int depths[6] = {CV_8U, CV_8S, CV_16U, CV_16S, CV_32S, CV_16F};
        const int depth = depths[t.pick(6)];
        a.mat = coordsMat(xyz, n, dims, n, dims, depth);
        if (n > 0)
            c.bad(BAD_DEPTH, name + " CV_" + kDepthNames[depth]);
        a.count = n;
        return;
    }
    if (layout == 13)
    {
        const int variant = n > 0 ? t.pick(3) : 0;  // no transpose of nothing
        if (variant == 0)
            a.mat = cv::Mat(n, dims + 1, CV_64F, cv::Scalar(1.0));
        else if (variant == 1)
            a.mat = cv::Mat(n, 1, CV_MAKETYPE(CV_64F, 5 - dims), cv::Scalar::all(1.0));
        else
            a.mat = coordsMat(xyz, n, dims, n, dims, CV_64F).t();
        const bool reallyBad = n > 0 && !(variant == 2 && n == dims);
        a.count = reallyBad ? -1 : n;
        c.note(name + " shape " + std::to_string(a.mat.rows) + "x" + std::to_string(a.mat.cols) +
               "C" + std::to_string(a.mat.channels()));
        if (reallyBad)
            c.bad(BAD_LAYOUT, name + " layout");
        a.values = valuesOf(a.mat);
        return;
    }
    if (layout == 14 || n == 0)
    {
        a.mat = cv::Mat();
        a.count = 0;
        c.note(name + " empty Mat");
        return;
    }
    const int sizes[3] = {2, n + 1, dims + 1};  // not a layout cv::Mat::checkVector accepts
    a.mat = cv::Mat(3, sizes, CV_64F, cv::Scalar(1.0));
    a.count = -1;
    c.bad(BAD_LAYOUT, name + " 3-D Mat 2x(N+1)x" + std::to_string(dims + 1));
}

}  // namespace

InputArg pointsArg(Tape& t, Call& c, const std::string& name, const std::vector<double>& coords,
                   int dims)
{
    static const char* const names[16] = {"Nxk 64F",   "Nxk 32F",   "1xN 64FCk",   "Nx1 32FCk",
                                          "vec<Pd>",   "vec<Pf>",   "ROI Nxk 64F", "ROI Nx1 32FCk",
                                          "Nx1 64FCk", "1xN 32FCk", "vec<Pd>",     "Nxk 64F",
                                          "bad depth", "bad shape", "empty",       "3-D Mat"};
    InputArg a;
    const int n = static_cast<int>(coords.size()) / dims;
    const int layout = t.choose(16, 12);
    c.note(name + "{" + std::to_string(n) + " " + names[layout] + "}");
    if (layout < 12)
    {
        goodPoints(a, layout, coords, n, dims);
        a.count = n;
        markValues(c, name, a.values);
    }
    else
        badPoints(t, c, a, layout, coords, n, dims, name);
    return a;
}

InputArg matrixArg(Tape& t, Call& c, const std::string& name, const double* v, int rows, int cols)
{
    static const char* const names[8] = {"64F",        "32F",       "ROI 64F",  "vector<double>",
                                         "transposed", "bad depth", "bad size", "empty"};
    InputArg a;
    const cv::Mat src = cv::Mat(rows, cols, CV_64F, const_cast<double*>(v)).clone();
    const int layout = t.choose(8, 3);
    a.holder = InputArg::H_MAT;
    a.count = 1;
    switch (layout)
    {
    case 0: a.mat = src; break;
    case 1: src.convertTo(a.mat, CV_32F); break;
    case 2: {
        cv::Mat big(rows + 2, cols + 3, CV_64F, cv::Scalar(5.0));
        src.copyTo(big(cv::Rect(2, 1, cols, rows)));
        a.mat = big(cv::Rect(2, 1, cols, rows));
        break;
    }
    case 3:
        a.vd.assign(v, v + rows * cols);
        a.holder = InputArg::H_VD;
        break;
    case 4: a.mat = src.t(); break;
    case 5: {
        static const int depths[3] = {CV_32S, CV_8U, CV_16F};
        const int depth = depths[t.pick(3)];
        src.convertTo(a.mat, depth);
        c.bad(BAD_DEPTH, name + " CV_" + kDepthNames[depth]);
        break;
    }
    case 6: a.mat = cv::Mat(rows + 1, cols, CV_64F, cv::Scalar(1.0)); break;
    default: a.mat = cv::Mat(); break;
    }
    c.note(name + "{" + names[layout] + "}");
    if (layout != 5)
    {
        a.values = a.holder == InputArg::H_VD ? a.vd : valuesOf(a.mat);
        markValues(c, name, a.values);
    }
    return a;
}

void markShape(Call& c, const InputArg& a, const std::string& name, int rows, int cols)
{
    const cv::Mat m = a.in().getMat();
    const bool vectorOk = cols == 1 && static_cast<int>(m.total() * m.channels()) == rows &&
                          (m.rows == 1 || m.cols == 1) && m.dims <= 2;
    const bool matrixOk = m.rows == rows && m.cols == cols && m.channels() == 1;
    if (!vectorOk && !matrixOk)
        c.bad(BAD_LAYOUT, name + " is " + std::to_string(m.rows) + "x" + std::to_string(m.cols) +
                              "C" + std::to_string(m.channels()));
}

cv::Matx33d pickCamera(Tape& t, Call& c, const std::string& name, cv::Matx33d& project)
{
    const double f = t.uniform(300.0, 3000.0);
    const double aspect = t.pick(4) == 3 ? t.uniform(0.5, 2.0) : 1.0;
    const double cx = t.uniform(0.0, 1000.0), cy = t.uniform(0.0, 800.0);
    cv::Matx33d K(f, 0, cx, 0, f * aspect, cy, 0, 0, 1);
    project = K;
    const int choice = t.choose(16, 8);
    // Bit 0: the extreme value for fx alone (else fx and fy); bit 1: the scene is projected with
    // an ordinary camera (a unit mismatch), else through the extreme one.
    const int mode = t.u8();
    const bool both = (mode & 1) == 0, mismatch = (mode & 2) != 0;
    // Beyond and at the limits of the supported range [1e-150, 1e150], and inside it.
    static const double extreme[9] = {1e-300, 1e300, kDenorm, 1e-150, 1e150,
                                      1e-140, 1e140, 1e-100,  1e100};
    static const double invalid[3] = {0.0, -1.0, kNaN};
    if (choice >= 8 && choice <= 10)
    {
        K(0, 0) = extreme[(choice - 8) + 3 * t.pick(3)];
        if (both)
            K(1, 1) = K(0, 0);
        if (!mismatch)
            project = K;  // the scene is seen through it
    }
    else if (choice >= 11 && choice <= 13)
    {
        K(0, 0) = choice == 12 ? -f : invalid[choice - 11];
        if (both)
            K(1, 1) = K(0, 0);
    }
    else if (choice == 14)
    {
        K(0, 1) = 0.5 * f;  // skew
        project = K;
    }
    else if (choice == 15)
        K(2, 2) = 2.0;  // not [.. ; 0 0 1]
    if (choice >= 8)
        c.note(name + " fx=" + num(K(0, 0)) + " fy=" + num(K(1, 1)) + " skew=" + num(K(0, 1)) +
               " k22=" + num(K(2, 2)) + (project == K ? "" : " (scene seen by another camera)"));
    return K;
}

InputArg cameraArg(Tape& t, Call& c, const std::string& name, const cv::Matx33d& K)
{
    InputArg a = matrixArg(t, c, name, K.val, 3, 3);
    const cv::Mat m = a.in().getMat();
    if (m.rows != 3 || m.cols != 3 || m.channels() != 1)
    {
        c.bad(BAD_LAYOUT, name + " not 3x3 1-channel");
        return a;
    }
    if (a.values.size() != 9)
        return a;  // a bad depth (already marked)
    const std::vector<double>& k = a.values;
    if (!(k[0] > 0.0) || !(k[4] > 0.0))
        c.bad(BAD_FOCAL, name + " fx/fy as seen " + num(k[0]) + "/" + num(k[4]));
    else if (k[0] < kMinFocal || k[0] > kMaxFocal || k[4] < kMinFocal || k[4] > kMaxFocal)
        c.bad(BAD_RANGE, name + " fx/fy as seen " + num(k[0]) + "/" + num(k[4]));
    else if (!(k[4] / k[0] >= kMinAspect && k[4] / k[0] <= kMaxAspect))
        c.bad(BAD_RANGE, name + " fy/fx as seen " + num(k[4] / k[0]));
    if (k[3] != 0.0 || k[6] != 0.0 || k[7] != 0.0 || k[8] != 1.0)
        c.bad(BAD_CAMERA, name + " last rows not [0 fy cy; 0 0 1]");
    return a;
}

void pickDistortion(Tape& t, Call& c, const std::string& name, std::vector<double>& project,
                    InputArg& arg)
{
    const int choice = t.choose(16, 14);
    static const int counts[16] = {0, 0, 0, 0, 0, 0, 0, 0, 5, 0, 4, 5, 8, 14, 3, 5};
    const int count = counts[choice];
    std::vector<double> k(count, 0.0);
    if (choice >= 10 && choice <= 14)
        for (int i = 0; i < count && i < 8; ++i)
            k[i] = t.uniform(-0.05, 0.05);
    project.clear();
    if (choice >= 10 && choice <= 13)
        project = k;
    if (choice == 15)
        k[t.pick(5)] = specialValue(t);
    arg = InputArg();
    if (choice < 8)
        return;  // noArray()
    arg.holder = InputArg::H_MAT;
    const int layout = t.pick(3);
    if (layout == 2)
    {
        arg.vd = k;
        arg.holder = InputArg::H_VD;
    }
    else
        cv::Mat(count, 1, CV_64F, k.data()).convertTo(arg.mat, layout == 0 ? CV_64F : CV_32F);
    arg.count = count;
    arg.values = layout == 2 ? k : valuesOf(arg.mat);
    c.note(name + "{" + std::to_string(count) + " coefficients}");
    if (choice == 14)
        c.bad(BAD_DIST, name + " 3 coefficients");
    markValues(c, name, arg.values);
}

}  // namespace rfuzz
