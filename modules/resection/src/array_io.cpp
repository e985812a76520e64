// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
#include "array_io.hpp"

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "pope.hpp"
#include "precomp.hpp"

namespace cv {
namespace resection {
namespace detail {

namespace {

template <typename T>
void copyRows(const Mat& m, int count, int dims, double* out)
{
    const T* p = m.ptr<T>();
    for (int i = 0; i < count * dims; ++i)
        out[i] = static_cast<double>(p[i]);
}

std::string typeName(int type) { return typeToString(type); }

// The points as a continuous CV_32F/CV_64F matrix with `count` points of `dims` coordinates.
Mat pointMatrix(InputArray points, int dims, const char* name, int& count)
{
    Mat m = points.getMat();
    if (m.empty())
        CV_Error(Error::StsBadArg, format("%s is empty", name));
    if (m.depth() != CV_32F && m.depth() != CV_64F)
        CV_Error(Error::StsUnsupportedFormat, format("%s has type %s: CV_32F or CV_64F is needed",
                                                     name, typeName(m.type()).c_str()));
    if (!m.isContinuous())
        m = m.clone();
    count = m.checkVector(dims);
    if (count < 0)
        CV_Error(Error::StsBadSize,
                 format("%s is %dx%d with %d channel(s) (%d dims): it must be Nx%d 1-channel, "
                        "1xN/Nx1 %d-channel or a vector of points",
                        name, m.rows, m.cols, m.channels(), m.dims, dims, dims));
    return m;
}

void copyPoints(const Mat& m, int count, int dims, double* out, const char* name)
{
    if (m.depth() == CV_32F)
        copyRows<float>(m, count, dims, out);
    else
        copyRows<double>(m, count, dims, out);
    checkCoordinates(out, count, dims, name);
}

// Whether checkEntry() / checkFocal() would accept v. The readers below format an entry's name
// only when it fails: one cv::format costs about 0.2 us, and eleven of them per camera matrix made
// up most of the overhead of the P3P entry point (whose kernel takes 0.4 us).
bool entryAcceptable(double v) { return std::isfinite(v) && std::abs(v) <= kMaxMagnitude; }
bool focalAcceptable(double f) { return f >= kMinFocal && f <= kMaxMagnitude; }  // NaN: false

void checkEntry(double v, const char* name, const char* entry)
{
    if (!std::isfinite(v))
        CV_Error(Error::StsBadArg,
                 format("%s: %s = %g: NaN or Inf is not accepted", name, entry, v));
    if (std::abs(v) > kMaxMagnitude)
        CV_Error(Error::StsBadArg,
                 format("%s: %s = %g is beyond the supported magnitude %g (a scale problem: "
                        "rescale the data)",
                        name, entry, v, kMaxMagnitude));
}

// Largest |x_i - x_j| per axis over the pairs of `count` 2D points (the bounding box extent).
double extent2(const double* xy, int count)
{
    double lo[2] = {xy[0], xy[1]}, hi[2] = {xy[0], xy[1]};
    for (int i = 1; i < count; ++i)
        for (int k = 0; k < 2; ++k)
        {
            lo[k] = std::min(lo[k], xy[2 * i + k]);
            hi[k] = std::max(hi[k], xy[2 * i + k]);
        }
    return std::max(hi[0] - lo[0], hi[1] - lo[1]);
}

// The slope and spread checks on normalised coordinates (see normalisePixels).
void checkSlopes(const double* xy, int count, double spreadBefore, const char* points,
                 const char* camera, double fx, double fy)
{
    for (int i = 0; i < 2 * count; ++i)
        if (!(std::abs(xy[i]) <= kMaxSlope))
            CV_Error(Error::StsBadArg,
                     format("%s: point %d maps to the ray slope %g through %s (fx = %g, fy = %g), "
                            "beyond %g (a ray within 1e-8 rad of the image plane): a scale problem "
                            "between the points and the focal length",
                            points, i / 2, xy[i], camera, fx, fy, kMaxSlope));
    if (count >= 2 && spreadBefore > 0.0 && !(extent2(xy, count) > 1e-12))
        CV_Error(Error::StsBadArg,
                 format("%s: the points span %g rad through %s (fx = %g, fy = %g): their rays "
                        "coincide to double precision, a scale problem between the points and "
                        "the focal length (check their units)",
                        points, extent2(xy, count), camera, fx, fy));
}

// A CV_32F output cannot hold a result beyond FLT_MAX: say so instead of writing +-inf.
void checkFloatRange(const double* data, size_t count, int depth, const char* name)
{
    if (depth != CV_32F)
        return;
    for (size_t i = 0; i < count; ++i)
        if (std::abs(data[i]) > static_cast<double>(std::numeric_limits<float>::max()))
            CV_Error(
                Error::StsOutOfRange,
                format("%s is CV_32F but the result holds %g, beyond the range of float: use a "
                       "CV_64F output (or rescale the data)",
                       name, data[i]));
}

// A result of rows x cols values as a header of the layout `dst` has (same element count).
Mat sourceFor(const Mat& dst, const double* data)
{
    return Mat(dst.dims, dst.size.p, CV_MAKETYPE(CV_64F, dst.channels()),
               const_cast<double*>(data));
}

}  // namespace

void checkFocal(double f, const char* name, const char* what)
{
    if (!(f > 0.0) || !std::isfinite(f))
        CV_Error(Error::StsBadArg,
                 format("%s = %g: %s must be positive and finite", name, f, what));
    if (!(f >= kMinFocal && f <= kMaxMagnitude))
        CV_Error(Error::StsBadArg,
                 format("%s = %g: %s must lie within [%g, %g] (a scale problem: rescale the image "
                        "units)",
                        name, f, what, kMinFocal, kMaxMagnitude));
}

void checkCoordinates(const double* v, int count, int dims, const char* name)
{
    for (int i = 0; i < count * dims; ++i)
        if (!std::isfinite(v[i]) || std::abs(v[i]) > kMaxMagnitude)
        {
            const std::string entry = format("point %d coordinate %d", i / dims, i % dims);
            checkEntry(v[i], name, entry.c_str());
        }
}

int readPoints(InputArray points, int dims, double* out, int maxCount, const char* name)
{
    int count = 0;
    const Mat m = pointMatrix(points, dims, name, count);
    if (count > maxCount)
        CV_Error(Error::StsBadSize,
                 format("%s has %d points, at most %d are used", name, count, maxCount));
    copyPoints(m, count, dims, out, name);
    return count;
}

std::vector<double> readPointList(InputArray points, int dims, const char* name)
{
    int count = 0;
    const Mat m = pointMatrix(points, dims, name, count);
    std::vector<double> out(static_cast<size_t>(count) * dims);
    copyPoints(m, count, dims, out.data(), name);
    return out;
}

Matx33d readCameraMatrix(InputArray cameraMatrix, const char* name)
{
    Mat m = cameraMatrix.getMat();
    if (m.rows != 3 || m.cols != 3 || m.channels() != 1)
        CV_Error(Error::StsBadSize,
                 format("%s is %dx%d with %d channel(s): it must be 3x3 1-channel", name, m.rows,
                        m.cols, m.channels()));
    if (m.depth() != CV_32F && m.depth() != CV_64F)
        CV_Error(Error::StsUnsupportedFormat, format("%s has type %s: CV_32F or CV_64F is needed",
                                                     name, typeName(m.type()).c_str()));
    Matx33d K;
    m.convertTo(Mat(3, 3, CV_64F, K.val), CV_64F);
    if (!focalAcceptable(K(0, 0)))
        checkFocal(K(0, 0), format("%s: fx", name).c_str(), "the focal lengths");
    if (!focalAcceptable(K(1, 1)))
        checkFocal(K(1, 1), format("%s: fy", name).c_str(), "the focal lengths");
    for (int i = 0; i < 9; ++i)
        if (!entryAcceptable(K.val[i]))
            checkEntry(K.val[i], name, format("(%d, %d)", i / 3, i % 3).c_str());
    const double aspect = K(1, 1) / K(0, 0);
    if (!(aspect >= 1.0 / kMaxAspect && aspect <= kMaxAspect))
        CV_Error(Error::StsBadArg,
                 format("%s: fy / fx = %g / %g = %g lies outside [1e-6, 1e6]: the two axes in "
                        "different units (a scale problem)",
                        name, K(1, 1), K(0, 0), aspect));
    if (K(1, 0) != 0.0 || K(2, 0) != 0.0 || K(2, 1) != 0.0 || K(2, 2) != 1.0)
        CV_Error(Error::StsBadArg,
                 format("%s must be [fx s cx; 0 fy cy; 0 0 1]; its last two rows are [%g %g %g; "
                        "%g %g %g]",
                        name, K(1, 0), K(1, 1), K(1, 2), K(2, 0), K(2, 1), K(2, 2)));
    return K;
}

bool readDistortion(InputArray distCoeffs, const char* name)
{
    if (distCoeffs.empty())
        return false;
    Mat m = distCoeffs.getMat();
    if (m.depth() != CV_32F && m.depth() != CV_64F)
        CV_Error(Error::StsUnsupportedFormat, format("%s has type %s: CV_32F or CV_64F is needed",
                                                     name, typeName(m.type()).c_str()));
    if (!m.isContinuous())
        m = m.clone();
    const int count = m.checkVector(1);
    if (count != 4 && count != 5 && count != 8 && count != 12 && count != 14)
        CV_Error(
            Error::StsBadSize,
            format("%s has %d elements (%dx%d, %d channel(s)): it must be a vector of 4, 5, 8, "
                   "12 or 14 coefficients",
                   name, static_cast<int>(m.total() * m.channels()), m.rows, m.cols, m.channels()));
    double k[14];
    if (m.depth() == CV_32F)
        copyRows<float>(m, count, 1, k);
    else
        copyRows<double>(m, count, 1, k);
    for (int i = 0; i < count; ++i)
        if (!entryAcceptable(k[i]))
            checkEntry(k[i], name, format("coefficient %d", i).c_str());
    for (int i = 0; i < count; ++i)
        if (k[i] != 0.0)
            return true;
    return false;
}

void normalisePixels(double* xy, int count, const Matx33d& K, InputArray distCoeffs, bool distorted,
                     const char* points, const char* camera)
{
    if (count <= 0)
        return;
    const double spread = extent2(xy, count);
    if (distorted)
    {
        Mat src(count, 1, CV_64FC2, xy);
        Mat dst;
        undistortPoints(src, dst, Mat(K), distCoeffs);
        dst.reshape(1, count).copyTo(Mat(count, 2, CV_64F, xy));
    }
    else  // K^-1 of the upper-triangular camera matrix
        for (int i = 0; i < count; ++i)
        {
            const double y = (xy[2 * i + 1] - K(1, 2)) / K(1, 1);
            xy[2 * i] = (xy[2 * i] - K(0, 2) - K(0, 1) * y) / K(0, 0);
            xy[2 * i + 1] = y;
        }
    checkSlopes(xy, count, spread, points, camera, K(0, 0), K(1, 1));
}

void normaliseImageCoordinates(double* xy, int count, double f, const char* points,
                               const char* fname)
{
    if (count <= 0)
        return;
    const double spread = extent2(xy, count);
    for (int i = 0; i < 2 * count; ++i)
        xy[i] /= f;
    checkSlopes(xy, count, spread, points, fname, f, f);
}

Vec3d readVector3(InputArray v, const char* name)
{
    Mat m = v.getMat();
    if (m.total() * m.channels() != 3 || (m.depth() != CV_32F && m.depth() != CV_64F))
        CV_Error(Error::StsBadArg,
                 format("%s is %dx%d of type %s: it must be a 3-vector of CV_32F or CV_64F", name,
                        m.rows, m.cols, typeName(m.type()).c_str()));
    Vec3d out;
    m.reshape(1, 3).convertTo(Mat(3, 1, CV_64F, out.val), CV_64F);
    for (int k = 0; k < 3; ++k)
        if (!entryAcceptable(out[k]))
            checkEntry(out[k], name, format("element %d", k).c_str());
    return out;
}

Vec4d readPope(const Vec4d& pope, const char* name)
{
    const Eigen::Vector4d q(pope[0], pope[1], pope[2], pope[3]);
    const Eigen::Vector4d u = core::unitVector<4>(q);  // no overflow or underflow, any magnitude
    if (!q.allFinite() || !(u.norm() > 0.5))
        CV_Error(Error::StsBadArg,
                 format("%s = (%g, %g, %g, %g): the Pope parameters must be finite and non-zero",
                        name, pope[0], pope[1], pope[2], pope[3]));
    return Vec4d(u[0], u[1], u[2], u[3]);
}

void checkControlPoints(const Vec3d* X, int count, const char* what)
{
    Vec3d centre;
    double scale = 0.0;
    pointFrame(X[0].val, count, centre, scale);
    Vec3d Y[4];
    for (int i = 0; i < count; ++i)
    {
        const Vec3d d = X[i] - centre;
        Y[i] = scale > 0.0 ? Vec3d(d[0] / scale, d[1] / scale, d[2] / scale) : Vec3d();
    }
    checkDistinctPoints(Y, count, what, "control points");
    if (!(norm((Y[1] - Y[0]).cross(Y[2] - Y[0])) > 1e-10))
        CV_Error(Error::StsBadArg, format("%s: the three control points are collinear", what));
}

void checkDistinctPoints(const Vec3d* Y, int count, const char* what, const char* kind)
{
    for (int i = 0; i < count; ++i)  // every pair: the fourth point too
        for (int j = i + 1; j < count; ++j)
            if (!(norm(Y[i] - Y[j]) > 1e-12))
                CV_Error(Error::StsBadArg,
                         format("%s: two %s coincide (points %d and %d)", what, kind, i, j));
}

void checkRayTriple(const Vec3d* u, int count, const char* what)
{
    Vec3d unit[4];
    for (int i = 0; i < count; ++i)
        unit[i] = u[i] / norm(u[i]);
    for (int i = 0; i < count; ++i)  // every pair: the fourth point's ray too
        for (int j = i + 1; j < count; ++j)
            if (!(norm(unit[i] - unit[j]) > 1e-12))
                CV_Error(Error::StsBadArg,
                         format("%s: two image points coincide (points %d and %d)", what, i, j));
    if (!(std::abs(unit[0].dot(unit[1].cross(unit[2]))) > 1e-12))
        CV_Error(Error::StsBadArg,
                 format("%s: the three image points are collinear (coplanar rays)", what));
}

void pointFrame(const double* X, int count, Vec3d& centre, double& scale)
{
    centre = Vec3d();
    for (int i = 0; i < count; ++i)
        centre += Vec3d(X[3 * i], X[3 * i + 1], X[3 * i + 2]) * (1.0 / count);
    scale = 0.0;
    for (int i = 0; i < count; ++i)
        for (int k = 0; k < 3; ++k)
            scale = std::max(scale, std::abs(X[3 * i + k] - centre[k]));
}

void checkFloatOutput(OutputArray out, const char* name)
{
    if (!out.needed() || !out.fixedType())
        return;
    if (out.depth() != CV_32F && out.depth() != CV_64F)
        CV_Error(Error::StsUnsupportedFormat,
                 format("%s has the fixed type %s: results are CV_32F or CV_64F", name,
                        typeName(out.type()).c_str()));
}

void writeMatrix(OutputArray out, const double* data, int rows, int cols, const char* name,
                 bool packChannels)
{
    if (!out.needed())
        return;
    checkFloatOutput(out, name);
    const int depth = out.fixedType() ? out.depth() : CV_64F;
    int r = rows, c = cols, cn = 1;
    if (out.fixedType() && out.channels() != 1)
    {
        if (out.channels() != cols)
            CV_Error(Error::StsUnsupportedFormat,
                     format("%s has %d channels: a result of %d columns fits 1 or %d", name,
                            out.channels(), cols, cols));
        c = 1;
        cn = cols;
    }
    else if (packChannels && !out.fixedType())
    {
        c = 1;
        cn = cols;
    }
    if (out.fixedSize())
    {
        const Size s = out.size();
        const bool same = s == Size(c, r), transposed = (r == 1 || c == 1) && s == Size(r, c);
        if (!same && !transposed)
            CV_Error(Error::StsBadSize,
                     format("%s is a fixed-size %dx%d output, the result is %dx%d", name, s.height,
                            s.width, r, c));
        if (transposed)
            std::swap(r, c);
    }
    checkFloatRange(data, static_cast<size_t>(rows) * cols, depth, name);
    out.create(r, c, CV_MAKETYPE(depth, cn));
    if (rows == 0 || cols == 0)
        return;
    Mat dst = out.getMat();  // a std::vector<Point3d> comes back as 1 x rows
    CV_Assert(dst.total() * dst.channels() == static_cast<size_t>(rows) * cols);
    sourceFor(dst, data).convertTo(dst, depth);  // in place: ROIs and pre-allocated outputs too
}

void writeVectors(OutputArrayOfArrays out, const Vec3d* v, int count, const char* name)
{
    checkFloatOutput(out, name);
    const int depth = out.fixedType() ? out.depth() : CV_64F;
    const _InputArray::KindFlag kind = out.kind();
    if (kind == _InputArray::STD_VECTOR_MAT || kind == _InputArray::STD_ARRAY_MAT ||
        kind == _InputArray::STD_VECTOR_UMAT)  // the UMat one: cv2's UMat variant of solveP3P
    {
        if (kind == _InputArray::STD_ARRAY_MAT && static_cast<int>(out.total()) < count)
            CV_Error(Error::StsBadSize, format("%s is a std::array of %d Mat, %d results", name,
                                               static_cast<int>(out.total()), count));
        for (int i = 0; i < count; ++i)
            checkFloatRange(v[i].val, 3, depth, name);
        out.create(count, 1, CV_MAKETYPE(depth, 1));
        for (int i = 0; i < count; ++i)
        {
            out.create(3, 1, depth, i, true);
            const Mat src(3, 1, CV_64F, const_cast<double*>(v[i].val));
            if (kind == _InputArray::STD_VECTOR_UMAT)
            {
                UMat dst = out.getUMat(i);  // shares the element's buffer, already 3x1 of depth
                src.convertTo(dst, depth);
            }
            else
                src.convertTo(out.getMatRef(i), depth);
        }
        return;
    }
    if (count == 0 && !out.fixedSize())
    {
        out.release();
        return;
    }
    writeMatrix(out, count > 0 ? v[0].val : nullptr, count, 3, name, true);
}

void writeVector(OutputArray out, const Vec3d& v, const char* name)
{
    writeMatrix(out, v.val, 3, 1, name);
}

void checkIndexOutput(OutputArray out, const char* name)
{
    if (out.needed() && out.fixedType() && out.type() != CV_32SC1)
        CV_Error(Error::StsUnsupportedFormat, format("%s has the fixed type %s: indices are CV_32S",
                                                     name, typeName(out.type()).c_str()));
}

void writeIndices(OutputArray out, const std::vector<int>& indices, const char* name)
{
    if (!out.needed())
        return;
    checkIndexOutput(out, name);
    const int m = static_cast<int>(indices.size());
    if (out.fixedSize() && out.size() != Size(1, m) && out.size() != Size(m, 1))
        CV_Error(Error::StsBadSize, format("%s is a fixed-size %dx%d output, %d indices", name,
                                           out.size().height, out.size().width, m));
    out.create(m, 1, CV_32S);
    if (m == 0)
        return;
    Mat dst = out.getMat();  // Mx1, or 1xM for a std::vector<int>
    Mat(dst.size(), CV_32S, const_cast<int*>(indices.data())).copyTo(dst);
}

void clearOutput(OutputArray out)
{
    if (out.needed() && !out.fixedSize())
        out.release();
}

void checkFlagOutput(OutputArray out, const char* name)
{
    if (out.needed() && out.fixedType() && out.depth() != CV_8U)
        CV_Error(Error::StsUnsupportedFormat,
                 format("%s: the output must be CV_8U, got depth %d", name, out.depth()));
}

void writeFlags(OutputArray out, const std::vector<uchar>& flags)
{
    if (!out.needed())
        return;
    if (flags.empty())
    {
        clearOutput(out);
        return;
    }
    out.create(static_cast<int>(flags.size()), 1, CV_8U);
    Mat m = out.getMat();
    for (size_t i = 0; i < flags.size(); ++i)
        m.at<uchar>(static_cast<int>(i)) = flags[i];
}

}  // namespace detail
}  // namespace resection
}  // namespace cv
