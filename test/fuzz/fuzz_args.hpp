// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Argument builders of the fuzzer: input arrays in every layout, output objects of every kind.
#ifndef RESECTION_FUZZ_ARGS_HPP
#define RESECTION_FUZZ_ARGS_HPP

#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <vector>

#include "fuzz_oracle.hpp"
#include "fuzz_tape.hpp"

namespace rfuzz {

//! One of 16 special doubles (NaN, +-Inf, +-denormal, +-1e300, 1e-300, +-0, +-1e150, DBL_MAX,
//! 1e155, 1e160, DBL_MIN), chosen by one byte.
double specialValue(Tape& t);

/** @brief Replaces up to three values of `v` by special values (none for the zero byte);
notes where. */
void injectSpecials(Tape& t, Call& c, std::vector<double>& v, const std::string& name);

//! Marks BAD_NONFINITE for a NaN/Inf and BAD_RANGE for a |value| > 1e150 among v.
void markValues(Call& c, const std::string& name, const std::vector<double>& v);
//! Pope parameters: any finite non-zero magnitude is accepted; marks BAD_NONFINITE or BAD_PARAM
//! (all zero).
void markPope(Call& c, const std::string& name, const std::vector<double>& v);

//! True when two of the `count` points (dims coordinates each) of v are equal.
bool hasDuplicate(const std::vector<double>& v, int dims, int count);
//! True when the `count` 3-D points of v all have z exactly 0 (and count >= 1).
bool allZeroZ(const std::vector<double>& v, int count);

//! True when every point (dims coordinates) of v equals the first (and there is one).
bool allIdentical(const std::vector<double>& v, int dims);

/** @brief An input argument that owns its storage: a Mat (possibly a ROI of a bigger one), a
std::vector of points or doubles, or nothing (noArray()). */
class InputArg
{
public:
    //! The argument; valid while this object lives and is not moved.
    cv::_InputArray in() const;
    //! Points as laid out (rows of a point array, elements of a vector); -1 for a bad layout.
    int count = -1;
    //! The values as the callee will see them (after any conversion to float), for classification.
    std::vector<double> values;

    cv::Mat mat;
    std::vector<cv::Point2d> p2d;
    std::vector<cv::Point2f> p2f;
    std::vector<cv::Point3d> p3d;
    std::vector<cv::Point3f> p3f;
    std::vector<double> vd;
    enum Holder
    {
        H_NONE,
        H_MAT,
        H_P2D,
        H_P2F,
        H_P3D,
        H_P3F,
        H_VD
    } holder = H_NONE;

private:
    cv::Mat big_;  // keeps the parent of a ROI alive
    friend InputArg pointsArg(Tape&, Call&, const std::string&, const std::vector<double>&, int);
    friend InputArg matrixArg(Tape&, Call&, const std::string&, const double*, int, int);
};

/** @brief Points (dims = 2 or 3 coordinates each) in one of 16 layouts chosen by the tape: the
documented ones (Nxdims 1-channel CV_64F/CV_32F, 1xN and Nx1 dims-channel, std::vector of
Point2d/2f/3d/3f, non-contiguous ROIs) and bad ones (other depths, other shapes, empty, 3-D Mat).
Classifies what it built: marks BAD_DEPTH, BAD_LAYOUT, BAD_NONFINITE on the call. */
InputArg pointsArg(Tape& t, Call& c, const std::string& name, const std::vector<double>& coords,
                   int dims);

/** @brief A rows x cols matrix (camera matrix, rotation, vector) in one of 8 layouts: Mat
CV_64F/CV_32F, a ROI, std::vector<double>, the transpose, a wrong depth, a wrong size, empty.
Marks BAD_DEPTH, BAD_NONFINITE, BAD_RANGE; the shape is left to markShape / cameraArg. */
InputArg matrixArg(Tape& t, Call& c, const std::string& name, const double* v, int rows, int cols);

/** @brief Marks BAD_LAYOUT unless the argument as built is a rows x cols 1-channel matrix, or, for
a vector (cols == 1), holds exactly `rows` elements in one row or column. */
void markShape(Call& c, const InputArg& a, const std::string& name, int rows, int cols);

//! An empty InputArg (noArray()).
InputArg noneArg();

/** @brief Camera matrix values from the tape: ordinary (fx, fy in [300, 3000)) or extreme
(fx/fy 1e-300, 1e300, 4.9e-324, 1e+-150, 1e+-140, 1e+-100, 0, negative, NaN, skew, a bad last
row). `project` receives the matrix to project the scene with: the same (when usable and not told
otherwise by the tape), or an ordinary one (a unit mismatch between pixels and camera). */
cv::Matx33d pickCamera(Tape& t, Call& c, const std::string& name, cv::Matx33d& project);

//! A camera matrix argument: matrixArg, then marks BAD_LAYOUT (not 3x3), BAD_FOCAL (fx, fy <= 0),
//! BAD_RANGE (outside [1e-150, 1e150]), BAD_CAMERA (last rows not [0 fy cy; 0 0 1]) as seen.
InputArg cameraArg(Tape& t, Call& c, const std::string& name, const cv::Matx33d& K);

/** @brief Distortion coefficients from the tape: none (most often), 4/5/8/12/14 small ones, a
wrong count, huge or non-finite ones. `project` gets those a projector can apply (empty if
unusable), `arg` the argument; marks BAD_DIST and BAD_NONFINITE. */
void pickDistortion(Tape& t, Call& c, const std::string& name, std::vector<double>& project,
                    InputArg& arg);

/** @brief An output argument of one of 20 kinds chosen by the tape: default Mat, Mat_<double>,
Mat_<float>, Mat_<int>, Vec3d, Vec4d, Matx33d, Matx<double,1,4>, std::vector<Point3d/Point3f/
Mat/double/int>, ROIs of bigger CV_64F/CV_32F Mats, noArray(), a junk pre-filled Mat.

After the call, check() looks for writes outside the object (canaries around fixed-size objects
and ROIs; under ASan a fixed-size object is allocated alone instead, so the sanitizer sees it),
integer outputs, and NaN/Inf. */
class OutputArg
{
public:
    enum Kind
    {
        O_DEFAULT,
        O_MAT_D,
        O_MAT_F,
        O_MAT_I,
        O_VEC3D,
        O_VEC4D,
        O_MATX33D,
        O_MATX14D,
        O_VEC_P3D,
        O_VEC_P3F,
        O_VEC_MAT,
        O_ROI_D,
        O_NONE,
        O_ROI_F,
        O_VEC_DOUBLE,
        O_JUNK,
        O_VEC_INT,
        kOutKinds
    };

    /** Reads the kind from the tape; rows x cols is the shape the output is expected to get (for
    the ROIs). `indices`: an index output (CV_32S/std::vector<int> are its documented types).
    `arrays`: an OutputArrayOfArrays (ROI kinds become the default Mat). */
    OutputArg(Tape& t, Call& c, const std::string& name, int rows, int cols, bool indices = false,
              bool arrays = false);
    OutputArg(const OutputArg&) = delete;
    OutputArg& operator=(const OutputArg&) = delete;

    //! The argument; valid while this object lives.
    cv::_OutputArray out();
    //! The kind built.
    Kind kind() const { return kind_; }
    //! Fixed-size (Matx/Vec): cannot be emptied.
    bool fixedSize() const { return kind_ >= O_VEC3D && kind_ <= O_MATX14D; }
    //! noArray().
    bool none() const { return kind_ == O_NONE; }

    /** After a normal return: memory (canary) and integer-type checks; NaN/Inf check when
    `values`. Returns every array written, as 1-channel CV_64F (one per element of a
    std::vector<Mat>; none for noArray()). */
    std::vector<cv::Mat> check(Call& c, bool values);
    //! True when the output holds no data (for the "empty on failure" contract).
    bool empty() const;
    //! After check(): whether an array was written in CV_32F (looser tolerances apply).
    bool wroteFloat() const { return wroteFloat_; }

private:
    std::vector<cv::Mat> arraysWritten(Call& c);
    void checkCanaries(Call& c) const;

    Kind kind_;
    std::string name_;
    bool indices_;
    int rows_, cols_;
    cv::Mat mat_, big_;
    cv::Rect roi_;
    cv::Mat_<double> matD_;
    cv::Mat_<float> matF_;
    cv::Mat_<int> matI_;
    std::vector<cv::Point3d> p3d_;
    std::vector<cv::Point3f> p3f_;
    std::vector<cv::Mat> mats_;
    std::vector<double> vd_;
    std::vector<int> vi_;
    std::vector<double> fixed_;  // [canary | object | canary], or the object alone under ASan
    int fixedN_ = 0, fixedOffset_ = 0;
    bool wroteFloat_ = false;
    const uchar* roiData_ = nullptr;  // where a ROI output starts in big_
};

}  // namespace rfuzz

#endif
