// This file is part of the resection module (OpenCV-contrib style).
#include "input_arrays.hpp"

#include <opencv2/calib3d.hpp>

#include <cmath>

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

bool allFinite(const double* v, int n)
{
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(v[i]))
            return false;
    return true;
}

}  // namespace

namespace {

// The points as a continuous CV_32F/CV_64F matrix with `count` points of `dims` coordinates.
Mat pointMatrix(InputArray points, int dims, const char* name, int& count)
{
    Mat m = points.getMat();
    if (m.empty())
        CV_Error(Error::StsBadArg, format("%s is empty", name));
    if (m.depth() != CV_32F && m.depth() != CV_64F)
        CV_Error(Error::StsUnsupportedFormat, format("%s must be CV_32F or CV_64F", name));
    if (!m.isContinuous())
        m = m.clone();
    count = m.checkVector(dims);
    if (count < 0)
        CV_Error(Error::StsBadSize,
                 format("%s must be Nx%d 1-channel, 1xN/Nx1 %d-channel or a vector of points", name,
                        dims, dims));
    return m;
}

void copyPoints(const Mat& m, int count, int dims, double* out, const char* name)
{
    if (m.depth() == CV_32F)
        copyRows<float>(m, count, dims, out);
    else
        copyRows<double>(m, count, dims, out);
    if (!allFinite(out, count * dims))
        CV_Error(Error::StsBadArg, format("%s contain NaN or Inf", name));
}

}  // namespace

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

Matx33d readCameraMatrix(InputArray cameraMatrix)
{
    Mat m = cameraMatrix.getMat();
    if (m.rows != 3 || m.cols != 3 || m.channels() != 1)
        CV_Error(Error::StsBadSize, "cameraMatrix must be 3x3 1-channel");
    if (m.depth() != CV_32F && m.depth() != CV_64F)
        CV_Error(Error::StsUnsupportedFormat, "cameraMatrix must be CV_32F or CV_64F");
    Matx33d K;
    m.convertTo(Mat(3, 3, CV_64F, K.val), CV_64F);
    if (!allFinite(K.val, 9))
        CV_Error(Error::StsBadArg, "cameraMatrix contains NaN or Inf");
    if (!(K(0, 0) > 0.0 && K(1, 1) > 0.0))
        CV_Error(Error::StsBadArg, "cameraMatrix: the focal lengths fx and fy must be positive");
    if (K(1, 0) != 0.0 || K(2, 0) != 0.0 || K(2, 1) != 0.0 || K(2, 2) != 1.0)
        CV_Error(Error::StsBadArg, "cameraMatrix must be [fx s cx; 0 fy cy; 0 0 1]");
    return K;
}

bool readDistortion(InputArray distCoeffs)
{
    if (distCoeffs.empty())
        return false;
    Mat m = distCoeffs.getMat();
    if (m.depth() != CV_32F && m.depth() != CV_64F)
        CV_Error(Error::StsUnsupportedFormat, "distCoeffs must be CV_32F or CV_64F");
    if (!m.isContinuous())
        m = m.clone();
    const int count = m.checkVector(1);
    if (count != 4 && count != 5 && count != 8 && count != 12 && count != 14)
        CV_Error(Error::StsBadSize, "distCoeffs must have 4, 5, 8, 12 or 14 elements");
    double k[14];
    if (m.depth() == CV_32F)
        copyRows<float>(m, count, 1, k);
    else
        copyRows<double>(m, count, 1, k);
    if (!allFinite(k, count))
        CV_Error(Error::StsBadArg, "distCoeffs contain NaN or Inf");
    for (int i = 0; i < count; ++i)
        if (k[i] != 0.0)
            return true;
    return false;
}

void normalisePixels(double* xy, int count, const Matx33d& K, InputArray distCoeffs, bool distorted)
{
    if (distorted)
    {
        Mat src(count, 1, CV_64FC2, xy);
        Mat dst;
        undistortPoints(src, dst, Mat(K), distCoeffs);
        dst.reshape(1, count).copyTo(Mat(count, 2, CV_64F, xy));
        return;
    }
    // K^-1 of the upper-triangular camera matrix.
    for (int i = 0; i < count; ++i)
    {
        const double y = (xy[2 * i + 1] - K(1, 2)) / K(1, 1);
        xy[2 * i] = (xy[2 * i] - K(0, 2) - K(0, 1) * y) / K(0, 0);
        xy[2 * i + 1] = y;
    }
}

Vec3d readVector3(InputArray v, const char* name)
{
    Mat m = v.getMat();
    if (m.total() * m.channels() != 3 || (m.depth() != CV_32F && m.depth() != CV_64F))
        CV_Error(Error::StsBadArg, format("%s must be a 3-vector of CV_32F or CV_64F", name));
    Vec3d out;
    m.reshape(1, 3).convertTo(Mat(3, 1, CV_64F, out.val), CV_64F);
    if (!allFinite(out.val, 3))
        CV_Error(Error::StsBadArg, format("%s contains NaN or Inf", name));
    return out;
}

void checkControlTriangle(const Vec3d* X, const char* what)
{
    double scale = 0.0;
    for (int i = 0; i < 3; ++i)
        scale = std::max(scale, norm(X[i] - X[(i + 1) % 3]));
    for (int i = 0; i < 3; ++i)
        if (norm(X[i] - X[(i + 1) % 3]) <= 1e-12 * scale || scale == 0.0)
            CV_Error(Error::StsBadArg, format("%s: two control points coincide", what));
    if (norm((X[1] - X[0]).cross(X[2] - X[0])) <= 1e-10 * scale * scale)
        CV_Error(Error::StsBadArg, format("%s: the three control points are collinear", what));
}

void checkRayTriple(const Vec3d* u, const char* what)
{
    Vec3d unit[3];
    for (int i = 0; i < 3; ++i)
        unit[i] = u[i] / norm(u[i]);
    for (int i = 0; i < 3; ++i)
        if (norm(unit[i] - unit[(i + 1) % 3]) <= 1e-12)
            CV_Error(Error::StsBadArg, format("%s: two image points coincide", what));
    if (std::abs(unit[0].dot(unit[1].cross(unit[2]))) <= 1e-12)
        CV_Error(Error::StsBadArg,
                 format("%s: the three image points are collinear (coplanar rays)", what));
}

void writeVectors(OutputArrayOfArrays out, const Vec3d* v, int count)
{
    const int depth = out.fixedType() ? out.depth() : CV_64F;
    if (depth != CV_32F && depth != CV_64F)
        CV_Error(Error::StsUnsupportedFormat, "output vectors must be CV_32F or CV_64F");
    const _InputArray::KindFlag kind = out.kind();
    if (kind == _InputArray::STD_VECTOR_MAT || kind == _InputArray::STD_ARRAY_MAT)
    {
        out.create(count, 1, CV_MAKETYPE(depth, 1));
        for (int i = 0; i < count; ++i)
        {
            out.create(3, 1, depth, i, true);
            Mat(3, 1, CV_64F, const_cast<double*>(v[i].val)).convertTo(out.getMatRef(i), depth);
        }
        return;
    }
    if (kind == _InputArray::STD_VECTOR_UMAT)  // e.g. cv2's UMat variant of solveP3P
    {
        out.create(count, 1, CV_MAKETYPE(depth, 1));
        for (int i = 0; i < count; ++i)
        {
            out.create(3, 1, depth, i, true);
            UMat dst = out.getUMat(i);  // shares the element's buffer, already 3x1 of depth
            Mat(3, 1, CV_64F, const_cast<double*>(v[i].val)).convertTo(dst, depth);
        }
        return;
    }
    if (count == 0)
    {
        out.release();
        return;
    }
    out.create(count, 1, CV_MAKETYPE(depth, 3));
    Mat m = out.getMat();  // a std::vector<Vec3d> comes back as 1 x count
    CV_Assert(m.total() == static_cast<size_t>(count) && m.isContinuous());
    Mat(m.size(), CV_64FC3, const_cast<double*>(v[0].val)).convertTo(m, depth);
}

void writeVector(OutputArray out, const Vec3d& v)
{
    const int depth = out.fixedType() ? out.depth() : CV_64F;
    out.create(3, 1, depth);
    Mat(3, 1, CV_64F, const_cast<double*>(v.val)).convertTo(out.getMat(), depth);
}

void writeIndices(OutputArray out, const std::vector<int>& indices)
{
    if (!out.needed())
        return;
    out.create(static_cast<int>(indices.size()), 1, CV_32S);
    Mat dst = out.getMat();  // Mx1, or 1xM for a std::vector<int>
    Mat(dst.size(), CV_32S, const_cast<int*>(indices.data())).copyTo(dst);
}

void clearOutput(OutputArray out)
{
    if (out.needed() && !out.fixedSize())
        out.release();
}

}  // namespace detail
}  // namespace resection
}  // namespace cv
