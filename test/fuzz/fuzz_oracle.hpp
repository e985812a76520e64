// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The oracle of one fuzz call: what the generator knowingly built, how the call ended, findings.
#ifndef RESECTION_FUZZ_ORACLE_HPP
#define RESECTION_FUZZ_ORACLE_HPP

#include <opencv2/core.hpp>

#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "fuzz_tape.hpp"

namespace rfuzz {

//! Kinds of findings (columns of the driver's table; the order is that of the table).
enum Kind
{
    K_CRASH = 0,     //!< the process died (sanitizer report, signal): seen by the supervisor
    K_HANG,          //!< the call exceeded the wall-clock limit
    K_NONFINITE,     //!< NaN/Inf in a documented result, all inputs finite
    K_NANPROP,       //!< NaN/Inf in a documented result passed through from a non-finite input
    K_NONCV,         //!< an exception other than cv::Exception escaped
    K_ACCEPTED_BAD,  //!< an input the header says is rejected was accepted
    K_INT_OUTPUT,    //!< an integer output (other than inlier indices) was accepted
    K_CONTRACT,      //!< another documented property of a result does not hold
    K_MEMORY,        //!< a write outside an output object (canary) not seen by a sanitizer
    kKinds
};

//! Short column name of a kind.
const char* kindName(int kind);

//! Classes of knowingly bad input (bit flags); each entry names those its header says throw.
enum Bad : unsigned
{
    BAD_COUNT = 1u << 0,       //!< a point count the header excludes (including empty)
    BAD_MISMATCH = 1u << 1,    //!< arrays that must match in size do not
    BAD_NONFINITE = 1u << 2,   //!< a NaN or an infinity in any input
    BAD_DEPTH = 1u << 3,       //!< a depth other than CV_32F/CV_64F
    BAD_LAYOUT = 1u << 4,      //!< a shape/channel layout the header does not list
    BAD_FOCAL = 1u << 5,       //!< principal distance or focal length <= 0
    BAD_CAMERA = 1u << 6,      //!< camera matrix not 3x3 [fx s cx; 0 fy cy; 0 0 1]
    BAD_DIST = 1u << 7,        //!< distortion coefficients not 4, 5, 8, 12 or 14
    BAD_DEGENERATE = 1u << 8,  //!< coincident/collinear/coplanar points the header excludes
    BAD_PARAM = 1u << 9,       //!< a parameter outside its documented range
    BAD_ENUM = 1u << 10,       //!< an enumeration value that does not exist
    BAD_COPLANAR = 1u << 11,   //!< exactly coplanar known points (excluded by some methods)
    BAD_IDENTICAL = 1u << 12,  //!< all points of an image identical
    BAD_RANGE = 1u << 13,      //!< outside the supported range of opencv2/resection.hpp
    BAD_NAME = 1u << 14        //!< a file, directory or image name the function refuses
};

/** The rules every function follows (opencv2/resection.hpp, "Rules for every function"): inputs
CV_32F/CV_64F, finite, |values| <= 1e150, focal lengths and principal distances in
[1e-150, 1e150] (so > 0), fy / fx in [1e-6, 1e6], ray slopes <= 1e8; beyond that, or for wrong layouts or types (also of
the camera matrix and the distortion coefficients), a cv::Exception. Call::run applies them to
every call. */
constexpr unsigned kBadInputs =
    BAD_NONFINITE | BAD_DEPTH | BAD_LAYOUT | BAD_RANGE | BAD_FOCAL | BAD_DIST;
//! The supported range of values and of focal lengths / principal distances.
constexpr double kMaxValue = 1e150, kMinFocal = 1e-150, kMaxFocal = 1e150, kMaxSlope = 1e8;
//! fy / fx must lie in [1e-6, 1e6].
constexpr double kMinAspect = 1e-6, kMaxAspect = 1e6;

//! One finding of a call.
struct Finding
{
    int kind;
    std::string what;
};

//! How a call ended.
enum class Result
{
    Returned,
    CvException,
    OtherException
};

/** @brief Per-call context: the description of the arguments (the reproducer), the bad inputs
knowingly built, the outcome, and the findings of the checks. */
class Call
{
public:
    //! Appends a fragment to the argument description.
    void note(const std::string& text);
    //! Records a knowingly bad input of class `flag` (and notes it).
    void bad(unsigned flag, const std::string& why);
    //! The bad classes built so far.
    unsigned badMask() const { return bad_; }
    //! The argument description.
    const std::string& description() const { return desc_; }

    /** Runs the call: true on a normal return; a cv::Exception is an ordinary outcome, any other
    exception a finding. The stack below is filled with 0xFF bytes first, so that a read of an
    uninitialised local shows up as NaN in a result. With `differential` (off by default; the
    driver's --differential) the call runs twice, first over a stack of 0x00 bytes: an outcome
    (return, exception, its message) that differs between the two depends on uninitialised memory
    (K_MEMORY). The outputs checked are those of the second run. Uninitialised memory that earlier
    frames of the same call wrote is beyond this: run the driver under valgrind for that. */
    template <typename F>
    bool run(F&& f)
    {
        std::string first;
        if (differential)
            first = attempt(f, 0x00, false);
        const std::string second = attempt(f, 0xFF, true);
        if (differential && first != second)
            find(K_MEMORY, "the outcome depends on uninitialised memory: over a stack of 0x00 " +
                               first + ", over 0xFF " + second);
        if (result_ == Result::Returned)
            expectRejected(kBadInputs);
        return result_ == Result::Returned;
    }

    //! Run every call twice over different stack contents (see run()); off by default.
    static bool differential;

    //! After a normal return: a finding if an input of a class in `documented` was built (run()
    //! applies kBadInputs itself; the generators add what their header's Throws clause lists).
    void expectRejected(unsigned documented);
    //! Records a finding.
    void find(int kind, const std::string& what);
    //! NaN/Inf check of a documented result (K_NANPROP when a non-finite input was given).
    bool finite(const std::string& what, const double* v, size_t n);
    bool finite(const std::string& what, double v) { return finite(what, &v, 1); }
    //! K_CONTRACT finding unless ok.
    void contract(bool ok, const std::string& what);
    //! For RANSAC-style results: whether the function reported success.
    void setPositive(bool positive) { positive_ = positive; }
    bool positive() const { return positive_; }

    Result result() const { return result_; }
    const std::string& error() const { return error_; }
    const std::vector<Finding>& findings() const { return findings_; }

    //! The tape being decoded (set by runTape), for the bytes used so far.
    const Tape* tape = nullptr;
    //! Called with the complete description just before the function under test (drivers).
    std::function<void(const Call&)> beforeRun;

private:
    static void scribbleStack(unsigned char pattern);

    //! One execution of the call; returns its outcome as text ("returned", "cv::Exception: ...").
    template <typename F>
    std::string attempt(F& f, unsigned char pattern, bool record)
    {
        if (beforeRun)
            beforeRun(*this);
        error_.clear();
        scribbleStack(pattern);
        try
        {
            f();
            result_ = Result::Returned;
            return "returned";
        }
        catch (const cv::Exception& e)
        {
            result_ = Result::CvException;
            error_ = e.err;
            return "cv::Exception: " + error_;
        }
        catch (const std::exception& e)
        {
            result_ = Result::OtherException;
            if (record)
                find(K_NONCV, std::string("std::exception escaped: ") + e.what());
            return std::string("std::exception: ") + e.what();
        }
        catch (...)
        {
            result_ = Result::OtherException;
            if (record)
                find(K_NONCV, "a non-std exception escaped");
            return "unknown exception";
        }
    }

    std::string desc_;
    unsigned bad_ = 0;
    Result result_ = Result::Returned;
    std::string error_;
    bool positive_ = true;
    std::vector<Finding> findings_;
};

//! Short text of a double for descriptions ("1e+300", "nan", "4.94e-324").
std::string num(double v);

//! Names of the classes in a Bad mask ("nonfinite|depth").
std::string badNames(unsigned mask);

}  // namespace rfuzz

#endif
