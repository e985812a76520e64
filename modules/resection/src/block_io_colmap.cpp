// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The COLMAP text model (cameras.txt, images.txt, points3D.txt) of the oriented photographs of a
// block (block_io.hpp, doc/block_io.md). Every error names the argument and the offending value.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <locale>
#include <sstream>
#include <string>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>
#include <opencv2/core/eigen.hpp>

#include "block_io_detail.hpp"
#include "numerics.hpp"
#include "opencv2/resection/block.hpp"
#include "opencv2/resection/block_io.hpp"
#include "precomp.hpp"

namespace cv {
namespace resection {

// ---- COLMAP text model ----------------------------------------------------------------------

namespace blockio {
namespace {

// A rotation of the result must be orthonormal to this (COLMAP's quaternion is taken from it).
constexpr double kRotationTolerance = 1e-6;

// Unit quaternion (w, x, y, z), w >= 0, of a rotation matrix (Shepperd's method: the largest of
// the four squared components is taken first, so no division by a small number).
Vec4d rotationToQuaternion(const Matx33d& R)
{
    const double t = R(0, 0) + R(1, 1) + R(2, 2);
    Vec4d q;
    if (t >= R(0, 0) && t >= R(1, 1) && t >= R(2, 2))
    {
        const double s = 2.0 * std::sqrt(1.0 + t);
        q = Vec4d(0.25 * s, (R(2, 1) - R(1, 2)) / s, (R(0, 2) - R(2, 0)) / s,
                  (R(1, 0) - R(0, 1)) / s);
    }
    else if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2))
    {
        const double s = 2.0 * std::sqrt(1.0 + R(0, 0) - R(1, 1) - R(2, 2));
        q = Vec4d((R(2, 1) - R(1, 2)) / s, 0.25 * s, (R(0, 1) + R(1, 0)) / s,
                  (R(0, 2) + R(2, 0)) / s);
    }
    else if (R(1, 1) >= R(2, 2))
    {
        const double s = 2.0 * std::sqrt(1.0 + R(1, 1) - R(0, 0) - R(2, 2));
        q = Vec4d((R(0, 2) - R(2, 0)) / s, (R(0, 1) + R(1, 0)) / s, 0.25 * s,
                  (R(1, 2) + R(2, 1)) / s);
    }
    else
    {
        const double s = 2.0 * std::sqrt(1.0 + R(2, 2) - R(0, 0) - R(1, 1));
        q = Vec4d((R(1, 0) - R(0, 1)) / s, (R(0, 2) + R(2, 0)) / s, (R(1, 2) + R(2, 1)) / s,
                  0.25 * s);
    }
    q *= (q[0] < 0 ? -1.0 : 1.0) / norm(q);
    return q;
}

void checkRotation(const Matx33d& R, const Ctx& c, const std::string& key)
{
    Eigen::Matrix3d e;
    cv2eigen(R, e);
    if (!core::isRotationMatrix(e, kRotationTolerance))
        c.fail(key, format("is not a rotation (|R R^T - I| = %g, det R = %g)",
                           core::orthogonalityDefect(e), e.determinant()));
}

// Focal lengths in pixels of the approximations' camera (block.hpp: mm / mm, else pixels).
Vec2d focalPixels(const BlockCamera& cam)
{
    if (cam.pixelSize[0] > 0 && cam.pixelSize[1] > 0)
        return Vec2d(cam.principalDistance / cam.pixelSize[0],
                     cam.principalDistance / cam.pixelSize[1]);
    return Vec2d(cam.principalDistance, cam.principalDistance);
}

// The principal point in pixels (block.hpp: principalPoint, (-1, -1) the image centre).
Point2d principalPixels(const BlockCamera& cam)
{
    return cam.principalPoint != kCentreMarker
               ? cam.principalPoint
               : Point2d(0.5 * cam.imageSize.width, 0.5 * cam.imageSize.height);
}

void writeText(const char* function, const std::filesystem::path& path, const std::string& text)
{
    std::ofstream f(path, std::ios::binary);
    f << text;
    f.close();
    if (!f)
        CV_Error(Error::StsError,
                 format("%s: cannot write the file '%s'", function, path.string().c_str()));
}

// One observation in the COLMAP model: its POINT3D_ID (-1: none) and squared reprojection error.
struct Colmap2D
{
    int row;
    long long point3D;
    double error2;
};

// The tracks: per oriented image its 2D points (file order), per placed point its
// (IMAGE_ID, POINT2D_IDX) and squared errors.
struct ColmapTracks
{
    std::vector<std::vector<Colmap2D>> points2D;          // per image index
    std::vector<std::vector<std::pair<int, int>>> track;  // per point (index into pointIds)
    std::vector<double> sumError2;                        // per point
};

ColmapTracks colmapTracks(const Mat& obs, const std::vector<ColmapView>& images,
                          const std::vector<double>& ids, const std::vector<double>& xyz,
                          double threshold, long long idOffset, const ColmapProjector& project)
{
    std::unordered_map<long long, int> pointIndex;
    for (int k = 0; k < static_cast<int>(ids.size()); ++k)
        pointIndex.emplace(static_cast<long long>(ids[k]), k);
    ColmapTracks t;
    t.points2D.resize(images.size());
    t.track.resize(ids.size());
    t.sumError2.assign(ids.size(), 0.0);
    for (int r = 0; r < obs.rows; ++r)
    {
        const double* o = obs.ptr<double>(r);
        const int i = static_cast<int>(o[0]);
        if (!images[i].oriented)
            continue;
        Colmap2D p{r, -1, 0.0};
        const auto it = pointIndex.find(static_cast<long long>(o[1]));
        if (it != pointIndex.end())
        {
            const int k = it->second;
            const Vec3d X(xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]);
            const Vec3d x = images[i].R * (X - images[i].centre);  // x_cam = R (X - C)
            const Point2d uv = x[2] > 0 ? project(i, x) : Point2d();
            const double e2 = (uv.x - o[2]) * (uv.x - o[2]) + (uv.y - o[3]) * (uv.y - o[3]);
            if (x[2] > 0 && std::isfinite(e2) && (threshold <= 0 || e2 <= threshold * threshold))
            {
                p.point3D = static_cast<long long>(ids[k]) + idOffset;
                p.error2 = e2;
                t.track[k].push_back({i + 1, static_cast<int>(t.points2D[i].size())});
                t.sumError2[k] += e2;
            }
        }
        t.points2D[i].push_back(p);
    }
    return t;
}

std::string colmapCameras(const std::vector<std::string>& lines)
{
    std::ostringstream s = textStream();
    s << "# Camera list with one line of data per camera:\n"
      << "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
      << "# Number of cameras: " << lines.size() << "\n";
    for (size_t k = 0; k < lines.size(); ++k)
        s << k + 1 << " " << lines[k] << "\n";
    return s.str();
}

//! The line of a distortion-free camera: SIMPLE_PINHOLE f cx cy, or PINHOLE fx fy cx cy.
std::string pinholeLine(const BlockCamera& cam)
{
    std::ostringstream s = textStream();
    const Vec2d f = focalPixels(cam);
    s << (f[0] == f[1] ? "SIMPLE_PINHOLE " : "PINHOLE ") << cam.imageSize.width << " "
      << cam.imageSize.height << " " << f[0];
    if (f[0] != f[1])
        s << " " << f[1];
    const Point2d pp = principalPixels(cam);
    s << " " << pp.x << " " << pp.y;
    return s.str();
}

std::string colmapImages(const Mat& obs, const std::vector<ColmapView>& images,
                         const std::vector<String>& names, const ColmapTracks& t)
{
    std::ostringstream s = textStream();
    const long oriented = std::count_if(images.begin(), images.end(),
                                        [](const ColmapView& im) { return im.oriented; });
    s << "# Image list with two lines of data per image:\n"
      << "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
      << "#   POINTS2D[] as (X, Y, POINT3D_ID)\n"
      << "# Number of images: " << oriented << " (oriented ones only; IMAGE_ID = index + 1)\n";
    for (size_t i = 0; i < images.size(); ++i)
    {
        if (!images[i].oriented)
            continue;
        const Vec4d q = rotationToQuaternion(images[i].R);
        const Vec3d tr = -(images[i].R * images[i].centre);  // t = -R C
        s << i + 1 << " " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << " " << tr[0]
          << " " << tr[1] << " " << tr[2] << " " << images[i].camera + 1 << " "
          << imageName(names, static_cast<int>(i)) << "\n";
        // The block's pixel origin is the top-left image corner, as COLMAP's: x, y unchanged.
        for (size_t j = 0; j < t.points2D[i].size(); ++j)
        {
            const Colmap2D& p = t.points2D[i][j];
            s << (j ? " " : "") << obs.at<double>(p.row, 2) << " " << obs.at<double>(p.row, 3)
              << " " << p.point3D;
        }
        s << "\n";
    }
    return s.str();
}

std::string colmapPoints(const std::vector<double>& ids, const std::vector<double>& xyz,
                         const ColmapTracks& t, long long idOffset)
{
    std::ostringstream s = textStream();
    const long placed =
        std::count_if(t.track.begin(), t.track.end(),
                      [](const std::vector<std::pair<int, int>>& tr) { return !tr.empty(); });
    s << "# 3D point list with one line of data per point:\n"
      << "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n"
      << "# Number of points: " << placed << " (POINT3D_ID = point id + " << idOffset
      << "; ERROR = RMS reprojection error over the track, pixels)\n";
    for (size_t k = 0; k < ids.size(); ++k)
    {
        if (t.track[k].empty())
            continue;
        s << static_cast<long long>(ids[k]) + idOffset << " " << xyz[3 * k] << " " << xyz[3 * k + 1]
          << " " << xyz[3 * k + 2] << " 128 128 128 "
          << std::sqrt(t.sumError2[k] / t.track[k].size());
        for (const std::pair<int, int>& e : t.track[k])
            s << " " << e.first << " " << e.second;
        s << "\n";
    }
    return s.str();
}

void checkColmapImages(const std::vector<ColmapView>& images, const std::vector<String>& names,
                       const Ctx& c)
{
    for (size_t i = 0; i < images.size(); ++i)
    {
        if (!images[i].oriented)
            continue;
        const std::string key = sub("images", static_cast<int>(i));
        checkRotation(images[i].R, c, key + ".R");
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(images[i].centre[k]))
                c.fail(key + ".centre",
                       format("element %d is %g: NaN or Inf", k, images[i].centre[k]));
        const std::string name = imageName(names, static_cast<int>(i));
        if (std::any_of(name.begin(), name.end(), [](char ch) { return std::isspace(ch); }))
            c.fail(sub("imageNames", static_cast<int>(i)),
                   "\"" + name + "\" contains white space, which COLMAP's images.txt cannot hold");
    }
}

}  // namespace

std::ostringstream textStream()
{
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s.precision(17);
    return s;
}

void writeColmapFiles(const char* function, const String& directory, const Mat& obs,
                      const std::vector<std::string>& cameraLines,
                      const std::vector<ColmapView>& views, const std::vector<String>& names,
                      const std::vector<double>& ids, const std::vector<double>& xyz,
                      double threshold, const ColmapProjector& project)
{
    checkColmapImages(views, names, Ctx{std::string(function) + ": argument"});
    const double minId = ids.empty() ? 1.0 : *std::min_element(ids.begin(), ids.end());
    const long long idOffset = minId >= 1.0 ? 0 : static_cast<long long>(1.0 - minId);
    const ColmapTracks t = colmapTracks(obs, views, ids, xyz, threshold, idOffset, project);
    std::error_code ec;
    const std::filesystem::path dir(directory);
    std::filesystem::create_directories(dir, ec);
    if (!std::filesystem::is_directory(dir))
        CV_Error(Error::StsError,
                 format("%s: cannot create the directory '%s'%s%s", function, directory.c_str(),
                        ec ? ": " : "", ec ? ec.message().c_str() : ""));
    writeText(function, dir / "cameras.txt", colmapCameras(cameraLines));
    writeText(function, dir / "images.txt", colmapImages(obs, views, names, t));
    writeText(function, dir / "points3D.txt", colmapPoints(ids, xyz, t, idOffset));
}

}  // namespace blockio

void writeColmapModel(const String& directory, InputArray observations,
                      const std::vector<BlockCamera>& cameras,
                      const std::vector<String>& imageNames, const std::vector<BlockImage>& images,
                      InputArray pointIds, InputArray points, double inlierThreshold)
{
    CV_INSTRUMENT_REGION();
    const blockio::Ctx c{"writeColmapModel: argument"};
    const int imageCount = static_cast<int>(images.size());
    if (imageCount == 0)
        c.fail("images", "is empty");
    blockio::checkCameraCount(cameras, imageCount, c);
    blockio::checkNames(imageNames, imageCount, c);
    if (!std::isfinite(inlierThreshold))
        c.fail("inlierThreshold", format("%g: NaN or Inf", inlierThreshold));
    const Mat obs = blockio::requiredTable(observations, c, "observations");
    blockio::checkObservations(obs, imageCount, c, "observations");
    std::vector<BlockCamera> distinct;
    const std::vector<int> cameraOf = blockio::distinctCameras(cameras, imageCount, distinct);
    std::vector<blockio::ColmapView> views(images.size());
    for (size_t i = 0; i < images.size(); ++i)
        views[i] = {images[i].oriented, images[i].R, images[i].centre, cameraOf[i]};
    std::vector<double> ids, xyz, ray;
    blockio::readPointOutputs(pointIds, points, noArray(), c, ids, xyz, ray);
    std::vector<std::string> lines;
    for (const BlockCamera& cam : distinct)
        lines.push_back(blockio::pinholeLine(cam));
    const auto project = [&](int i, const Vec3d& x) {
        const BlockCamera& cam = distinct[cameraOf[i]];
        const Vec2d f = blockio::focalPixels(cam);
        const Point2d pp = blockio::principalPixels(cam);
        return Point2d(f[0] * x[0] / x[2] + pp.x, f[1] * x[1] / x[2] + pp.y);
    };
    blockio::writeColmapFiles("writeColmapModel", directory, obs, lines, views, imageNames, ids,
                              xyz, inlierThreshold, project);
}

}  // namespace resection
}  // namespace cv
