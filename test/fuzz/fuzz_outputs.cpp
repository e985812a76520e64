// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// OutputArg: the output objects of the fuzzer and their checks.
#include <cstring>

#include "fuzz_args.hpp"

namespace rfuzz {

namespace {

const bool kUnderAsan =
#if defined(__SANITIZE_ADDRESS__)
    true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    true;
#else
    false;
#endif
#else
    false;
#endif

//! Canary bit pattern (a finite, unlikely value) around fixed-size outputs and ROIs.
const double kCanary = -3.1415926535e271;
const int kGuard = 8;  // canary doubles on each side of a fixed-size object

bool isCanary(const void* p, size_t elemSize)
{
    if (elemSize == sizeof(double))
        return std::memcmp(p, &kCanary, sizeof kCanary) == 0;
    const float f = static_cast<float>(-3.1415926e37);
    return std::memcmp(p, &f, sizeof f) == 0;
}

const char* const kKindNames[OutputArg::kOutKinds] = {"Mat",
                                                      "Mat_<double>",
                                                      "Mat_<float>",
                                                      "Mat_<int>",
                                                      "Vec3d",
                                                      "Vec4d",
                                                      "Matx33d",
                                                      "Matx<double,1,4>",
                                                      "vector<Point3d>",
                                                      "vector<Point3f>",
                                                      "vector<Mat>",
                                                      "ROI of 64F Mat",
                                                      "noArray()",
                                                      "ROI of 32F Mat",
                                                      "vector<double>",
                                                      "junk 5x7 8UC3 Mat",
                                                      "vector<int>"};

//! Any array as 1-channel CV_64F (empty stays empty; 16F as well).
cv::Mat asDouble(const cv::Mat& m)
{
    cv::Mat d;
    if (!m.empty())
        m.convertTo(d, CV_64F);
    return d.empty() ? d : d.reshape(1);
}

}  // namespace

OutputArg::OutputArg(Tape& t, Call& c, const std::string& name, int rows, int cols, bool indices,
                     bool arrays)
    : name_(name), indices_(indices), rows_(std::max(rows, 0)), cols_(std::max(cols, 0))
{
    rows = rows_, cols = cols_;
    // The ordinary kinds first (Tape::choose): default, fixed-type float, ROIs.
    static const Kind order[20] = {O_DEFAULT, O_MAT_D,   O_MAT_F,      O_ROI_D,   O_ROI_F,
                                   O_DEFAULT, O_DEFAULT, O_DEFAULT,    O_MAT_I,   O_VEC3D,
                                   O_VEC4D,   O_MATX33D, O_MATX14D,    O_VEC_P3D, O_VEC_P3F,
                                   O_VEC_MAT, O_NONE,    O_VEC_DOUBLE, O_JUNK,    O_VEC_INT};
    // For an index output: the default Mat, Mat_<int>, std::vector<int> and noArray().
    static const Kind indexOrder[20] = {O_DEFAULT, O_MAT_I,   O_VEC_INT, O_NONE,    O_DEFAULT,
                                        O_MAT_I,   O_VEC_INT, O_DEFAULT, O_MAT_D,   O_MAT_F,
                                        O_ROI_D,   O_ROI_F,   O_VEC3D,   O_MATX33D, O_MATX14D,
                                        O_VEC_P3D, O_VEC_P3F, O_VEC_MAT, O_JUNK,    O_VEC_DOUBLE};
    kind_ = (indices ? indexOrder : order)[t.choose(20, 8)];
    if (arrays && (kind_ == O_ROI_D || kind_ == O_ROI_F))
        kind_ = O_VEC_MAT;  // the ordinary kind of an OutputArrayOfArrays
    c.note("out " + name + ":" + kKindNames[kind_]);
    static const int fixedCounts[4] = {3, 4, 9, 4};
    if (fixedSize())
    {
        fixedN_ = fixedCounts[kind_ - O_VEC3D];
        fixedOffset_ = kUnderAsan ? 0 : kGuard;
        fixed_.assign(fixedN_ + 2 * fixedOffset_, kCanary);
        std::fill(fixed_.begin() + fixedOffset_, fixed_.begin() + fixedOffset_ + fixedN_, 0.25);
    }
    else if (kind_ == O_ROI_D || kind_ == O_ROI_F)
    {
        const int depth = kind_ == O_ROI_D ? CV_64F : CV_32F;
        const double canary = depth == CV_64F ? kCanary : -3.1415926e37;
        big_ = cv::Mat(rows + 3, cols + 2, depth, cv::Scalar(canary));
        roi_ = cv::Rect(1, 2, cols, rows);
        mat_ = big_(roi_);
        mat_.setTo(0.25);
        roiData_ = mat_.data;
    }
    else if (kind_ == O_JUNK)
        mat_ = cv::Mat(5, 7, CV_8UC3, cv::Scalar::all(7));
}

cv::_OutputArray OutputArg::out()
{
    double* obj = fixed_.data() + fixedOffset_;
    switch (kind_)
    {
    case O_MAT_D: return cv::_OutputArray(matD_);
    case O_MAT_F: return cv::_OutputArray(matF_);
    case O_MAT_I: return cv::_OutputArray(matI_);
    case O_VEC3D: return cv::_OutputArray(*reinterpret_cast<cv::Vec3d*>(obj));
    case O_VEC4D: return cv::_OutputArray(*reinterpret_cast<cv::Vec4d*>(obj));
    case O_MATX33D: return cv::_OutputArray(*reinterpret_cast<cv::Matx33d*>(obj));
    case O_MATX14D: return cv::_OutputArray(*reinterpret_cast<cv::Matx<double, 1, 4>*>(obj));
    case O_VEC_P3D: return cv::_OutputArray(p3d_);
    case O_VEC_P3F: return cv::_OutputArray(p3f_);
    case O_VEC_MAT: return cv::_OutputArray(mats_);
    case O_VEC_DOUBLE: return cv::_OutputArray(vd_);
    case O_VEC_INT: return cv::_OutputArray(vi_);
    case O_NONE: return cv::noArray();
    default: return cv::_OutputArray(mat_);  // default, ROIs, junk
    }
}

bool OutputArg::empty() const
{
    switch (kind_)
    {
    case O_MAT_D: return matD_.empty();
    case O_MAT_F: return matF_.empty();
    case O_MAT_I: return matI_.empty();
    case O_VEC_P3D: return p3d_.empty();
    case O_VEC_P3F: return p3f_.empty();
    case O_VEC_MAT: return mats_.empty();
    case O_VEC_DOUBLE: return vd_.empty();
    case O_VEC_INT: return vi_.empty();
    case O_NONE: return true;
    default: return fixedSize() || mat_.empty();
    }
}

void OutputArg::checkCanaries(Call& c) const
{
    for (int i = 0; i < fixedOffset_; ++i)
        if (!isCanary(&fixed_[i], sizeof(double)) ||
            !isCanary(&fixed_[fixedOffset_ + fixedN_ + i], sizeof(double)))
        {
            c.find(K_MEMORY, std::string("wrote outside the fixed-size ") + kKindNames[kind_] +
                                 " output " + name_);
            return;
        }
    if (big_.empty())
        return;
    for (int r = 0; r < big_.rows; ++r)
        for (int col = 0; col < big_.cols; ++col)
            if (!roi_.contains(cv::Point(col, r)) &&
                !isCanary(big_.ptr(r) + col * big_.elemSize(), big_.elemSize()))
            {
                c.find(K_MEMORY, std::string("wrote outside the ") + kKindNames[kind_] + " " +
                                     name_ + " at (" + std::to_string(r) + "," +
                                     std::to_string(col) + ")");
                return;
            }
}

std::vector<cv::Mat> OutputArg::arraysWritten(Call& c)
{
    std::vector<cv::Mat> raw;
    switch (kind_)
    {
    case O_MAT_D: raw.push_back(matD_); break;
    case O_MAT_F: raw.push_back(matF_); break;
    case O_MAT_I: raw.push_back(matI_); break;
    case O_VEC_P3D: raw.push_back(cv::Mat(p3d_, false)); break;
    case O_VEC_P3F: raw.push_back(cv::Mat(p3f_, false)); break;
    case O_VEC_MAT: raw = mats_; break;
    case O_VEC_DOUBLE: raw.push_back(cv::Mat(vd_, false)); break;
    case O_VEC_INT: raw.push_back(cv::Mat(vi_, false)); break;
    case O_NONE: break;
    default:
        if (fixedSize())
            raw.push_back(cv::Mat(1, fixedN_, CV_64F, const_cast<double*>(&fixed_[fixedOffset_])));
        else
            raw.push_back(mat_);
    }
    std::vector<cv::Mat> out;
    for (const cv::Mat& m : raw)
    {
        if (m.empty())
            continue;
        const int depth = m.depth();
        const bool integer = depth != CV_32F && depth != CV_64F && depth != CV_16F;
        if (depth == CV_32F)
            wroteFloat_ = true;
        const bool typeFixed =
            kind_ != O_DEFAULT && kind_ != O_JUNK && kind_ != O_ROI_D && kind_ != O_ROI_F;
        if (indices_ && depth != CV_32S && !typeFixed)
            c.find(K_CONTRACT, name_ + " (indices) written as depth " + std::to_string(depth));
        if (!indices_ && integer)
            c.find(K_INT_OUTPUT, name_ + " written with integer depth " + std::to_string(depth) +
                                     " into " + kKindNames[kind_]);
        out.push_back(asDouble(m));
    }
    return out;
}

std::vector<cv::Mat> OutputArg::check(Call& c, bool values)
{
    checkCanaries(c);
    // "A pre-allocated output of the result's size and type, a region of interest of a bigger
    // Mat included, is written in place" (opencv2/resection.hpp).
    if (roiData_ && !mat_.empty() && mat_.data != roiData_ && mat_.rows == roi_.height &&
        mat_.cols == roi_.width && mat_.type() == big_.type())
        c.find(K_CONTRACT, name_ +
                               ": the pre-allocated ROI of the result's size and type was "
                               "reallocated, not written in place");
    if (!indices_ && (kind_ == O_MAT_I || kind_ == O_VEC_INT))
        c.find(K_INT_OUTPUT, std::string("accepted ") + kKindNames[kind_] + " for " + name_ +
                                 (values ? "" : " (and returned false)"));
    std::vector<cv::Mat> arrays = arraysWritten(c);
    if (values)
        for (const cv::Mat& m : arrays)
            if (!m.empty() &&
                !c.finite(name_ + "(" + kKindNames[kind_] + ")", m.ptr<double>(), m.total()))
                break;
    return arrays;
}

}  // namespace rfuzz
