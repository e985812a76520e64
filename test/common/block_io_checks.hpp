// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Shared by the block file tests (test_block_io*.cpp): a synthetic block with its truth, and the
// check of a COLMAP text model against a block (a small parser of the model's three files).
//
// The synthetic block: cameras on an arc about 10 units from a 3D point cloud of radius 3, looking at
// its centre with random roll; observations are exact projections (pixel origin at the top-left
// image corner, principal point at the image centre, as block.hpp states).
#ifndef RESECTION_TEST_BLOCK_IO_CHECKS_HPP
#define RESECTION_TEST_BLOCK_IO_CHECKS_HPP

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "opencv2/resection/block.hpp"
#include "test_files.hpp"

namespace blockiotest {

namespace rs = cv::resection;
namespace fs = std::filesystem;

using resection_test::slurp;
using resection_test::spit;
using resection_test::TempDir;

// ---- the synthetic block ------------------------------------------------------------------------

struct Block
{
    std::vector<rs::BlockCamera> cameras;
    std::vector<cv::String> names;
    std::vector<rs::BlockImage> images;  // the truth, as orientBlock would report it
    std::vector<int> ids;
    cv::Mat points;        // N x 3
    cv::Mat observations;  // rows (image, id, x, y)
    cv::Mat control;       // rows (id, X, Y, Z)
};

inline cv::Matx33d lookAt(const cv::Vec3d& C, const cv::Vec3d& target, double roll)
{
    const cv::Vec3d z = cv::normalize(target - C);
    const cv::Vec3d x = cv::normalize(z.cross(cv::Vec3d(0, 0, 1)));
    const cv::Vec3d y = z.cross(x);
    const cv::Matx33d R0(x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2]);
    const cv::Matx33d Rz(std::cos(roll), -std::sin(roll), 0, std::sin(roll), std::cos(roll), 0, 0,
                         0, 1);
    return Rz * R0;
}

inline cv::Matx33d cameraMatrix(const rs::BlockCamera& cam)
{
    const double fx =
        cam.pixelSize[0] > 0 ? cam.principalDistance / cam.pixelSize[0] : cam.principalDistance;
    const double fy =
        cam.pixelSize[1] > 0 ? cam.principalDistance / cam.pixelSize[1] : cam.principalDistance;
    const bool centre = cam.principalPoint == cv::Point2d(-1, -1);
    const double cx = centre ? 0.5 * cam.imageSize.width : cam.principalPoint.x;
    const double cy = centre ? 0.5 * cam.imageSize.height : cam.principalPoint.y;
    return cv::Matx33d(fx, 0, cx, 0, fy, cy, 0, 0, 1);
}

// cv::projectPoints of world points through image i of the block.
inline std::vector<cv::Point2d> project(const Block& b, int i, const std::vector<cv::Point3d>& X)
{
    const rs::BlockImage& im = b.images[i];
    cv::Mat rvec;
    cv::Rodrigues(cv::Mat(im.R), rvec);
    const cv::Vec3d t = -(im.R * im.centre);
    std::vector<cv::Point2d> x;
    cv::projectPoints(X, rvec, cv::Mat(t),
                      cv::Mat(cameraMatrix(b.cameras[b.cameras.size() == 1 ? 0 : i])),
                      cv::noArray(), x);
    return x;
}

inline Block makeBlock(int imageCount, int pointCount, uint64_t seed, bool twoCameras)
{
    cv::RNG rng(seed);
    Block b;
    rs::BlockCamera cam;
    cam.imageSize = cv::Size(1000, 800);
    cam.pixelSize = cv::Vec2d(0.005, 0.0051);  // PINHOLE: fx != fy
    cam.principalDistance = 4.5;
    cam.principalPoint = cv::Point2d(512.25, 391.625);  // known, off the centre (500, 400)
    b.cameras.push_back(cam);
    if (twoCameras)
    {
        rs::BlockCamera other;
        other.imageSize = cv::Size(1200, 900);
        other.pixelSize = cv::Vec2d(0, 0);
        other.principalDistance = 1100.0;  // pixels: SIMPLE_PINHOLE; principal point: centre
        b.cameras.assign(imageCount, cam);
        for (int i = 1; i < imageCount; i += 2)
            b.cameras[i] = other;
    }
    b.points.create(pointCount, 3, CV_64F);
    for (int k = 0; k < pointCount; ++k)
    {
        b.ids.push_back(10 + 3 * k);
        for (int j = 0; j < 3; ++j)
            b.points.at<double>(k, j) = rng.uniform(-3.0, 3.0);
    }
    const cv::Mat packed = b.points.reshape(3);
    const std::vector<cv::Point3d> X(packed.begin<cv::Point3d>(), packed.end<cv::Point3d>());
    std::vector<double> rows;
    for (int i = 0; i < imageCount; ++i)
    {
        const double a = 2.0 * CV_PI * i / imageCount;
        rs::BlockImage im;
        im.oriented = true;
        im.centre = cv::Vec3d(10 * std::cos(a), 10 * std::sin(a), rng.uniform(2.0, 5.0));
        im.R = lookAt(im.centre, cv::Vec3d(rng.uniform(-0.5, 0.5), 0, 0), rng.uniform(-3.0, 3.0));
        im.route = i < 2 ? rs::BLOCK_ROUTE_REFERENCE : rs::BLOCK_ROUTE_RESECTION;
        im.partner = i == 0 ? 1 : (i == 1 ? 0 : -1);
        im.angleOrder = i % 3;
        im.angles =
            cv::Vec3d(rng.uniform(-3.0, 3.0), rng.uniform(-1.5, 1.5), rng.uniform(-3.0, 3.0));
        im.rmsError = rng.uniform(0.0, 2.0);
        im.observations = pointCount;
        im.inliers = pointCount - i % 2;
        b.images.push_back(im);
        b.names.push_back(cv::format("IMG_%04d.JPG", i));
        const std::vector<cv::Point2d> x = project(b, i, X);
        for (int k = 0; k < pointCount; ++k)
            rows.insert(rows.end(), {double(i), double(b.ids[k]), x[k].x, x[k].y});
    }
    b.observations = cv::Mat(rows, true).reshape(1, static_cast<int>(rows.size() / 4));
    b.control.create(5, 4, CV_64F);  // five distinct points spread over the ids (pointCount >= 5)
    for (int k = 0; k < 5; ++k)
    {
        const int p = k * pointCount / 5;
        b.control.at<double>(k, 0) = b.ids[p];
        for (int j = 0; j < 3; ++j)
            b.control.at<double>(k, j + 1) = b.points.at<double>(p, j);
    }
    return b;
}

inline bool sameMat(const cv::Mat& a, const cv::Mat& b)
{
    return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

// ---- the COLMAP model ---------------------------------------------------------------------------

// Non-comment lines of a file; images.txt keeps its (possibly empty) POINTS2D lines.
inline std::vector<std::string> dataLines(const std::string& path)
{
    std::ifstream f(path);
    std::vector<std::string> lines;
    std::string line;
    while (std::getline(f, line))
        if (line.empty() || line[0] != '#')
            lines.push_back(line);
    return lines;
}

struct ColmapImage
{
    cv::Vec4d q;
    cv::Vec3d t;
    int camera;
    std::string name;
    std::vector<cv::Point2d> xy;
    std::vector<long long> point3D;
};

struct ColmapPoint
{
    cv::Vec3d X;
    double error;
    std::vector<std::pair<int, int>> track;
};

struct ColmapModel
{
    std::map<int, std::vector<double>> cameras;  // id -> (model 0/1, w, h, params...)
    std::map<int, ColmapImage> images;
    std::map<long long, ColmapPoint> points;
};

inline ColmapModel parseColmap(const std::string& dir)
{
    ColmapModel m;
    for (const std::string& line : dataLines(dir + "/cameras.txt"))
    {
        std::istringstream s(line);
        int id, w, h;
        std::string model;
        s >> id >> model >> w >> h;
        std::vector<double> v = {model == "PINHOLE" ? 1.0 : 0.0, double(w), double(h)};
        double p;
        while (s >> p)
            v.push_back(p);
        EXPECT_TRUE(model == "PINHOLE" || model == "SIMPLE_PINHOLE") << model;
        EXPECT_EQ(v.size(), model == "PINHOLE" ? 7u : 6u) << line;
        EXPECT_TRUE(m.cameras.emplace(id, v).second) << "camera id twice: " << id;
    }
    const std::vector<std::string> lines = dataLines(dir + "/images.txt");
    EXPECT_EQ(lines.size() % 2, 0u);
    for (size_t k = 0; k + 1 < lines.size(); k += 2)
    {
        std::istringstream s(lines[k]), p(lines[k + 1]);
        int id;
        ColmapImage im;
        s >> id >> im.q[0] >> im.q[1] >> im.q[2] >> im.q[3] >> im.t[0] >> im.t[1] >> im.t[2] >>
            im.camera >> im.name;
        double x, y;
        long long pid;
        while (p >> x >> y >> pid)
            im.xy.emplace_back(x, y), im.point3D.push_back(pid);
        EXPECT_TRUE(m.images.emplace(id, im).second) << "image id twice: " << id;
    }
    for (const std::string& line : dataLines(dir + "/points3D.txt"))
    {
        std::istringstream s(line);
        long long id;
        int r, g, b;
        ColmapPoint pt;
        s >> id >> pt.X[0] >> pt.X[1] >> pt.X[2] >> r >> g >> b >> pt.error;
        EXPECT_TRUE(r == 128 && g == 128 && b == 128) << line;
        int image, index;
        while (s >> image >> index)
            pt.track.emplace_back(image, index);
        EXPECT_TRUE(m.points.emplace(id, pt).second) << "point id twice: " << id;
    }
    return m;
}

inline cv::Matx33d quaternionToRotation(const cv::Vec4d& q)
{
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    return cv::Matx33d(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                       2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                       2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y));
}

// The model of `dir` against the block: ids, poses, observations and tracks, ERROR against
// cv::projectPoints. `threshold` as given to writeColmapModel; ids offset by `idOffset`.
inline void checkColmap(const std::string& dir, const Block& b, double threshold,
                        long long idOffset)
{
    const ColmapModel m = parseColmap(dir);
    int oriented = 0;
    for (size_t i = 0; i < b.images.size(); ++i)
    {
        const int id = static_cast<int>(i) + 1;
        if (!b.images[i].oriented)
        {
            EXPECT_EQ(m.images.count(id), 0u) << "unoriented image " << i << " exported";
            continue;
        }
        ++oriented;
        ASSERT_EQ(m.images.count(id), 1u) << "image " << i << " missing";
        const ColmapImage& im = m.images.at(id);
        EXPECT_EQ(im.name, b.names[i]);
        ASSERT_EQ(m.cameras.count(im.camera), 1u);
        const rs::BlockCamera& cam = b.cameras[b.cameras.size() == 1 ? 0 : i];
        const std::vector<double>& cp = m.cameras.at(im.camera);
        const cv::Matx33d K = cameraMatrix(cam);
        EXPECT_EQ(cp[1], cam.imageSize.width);
        EXPECT_EQ(cp[2], cam.imageSize.height);
        EXPECT_NEAR(cp[3], K(0, 0), 1e-12 * K(0, 0));
        EXPECT_NEAR(cp[cp.size() - 2], K(0, 2), 0.0);
        EXPECT_NEAR(cp[cp.size() - 1], K(1, 2), 0.0);
        EXPECT_NEAR(cv::norm(im.q), 1.0, 1e-15);
        EXPECT_LE(cv::norm(quaternionToRotation(im.q) - b.images[i].R, cv::NORM_INF), 1e-12);
        const cv::Vec3d C = -(b.images[i].R.t() * im.t);
        EXPECT_LE(cv::norm(C - b.images[i].centre), 1e-12 * cv::norm(b.images[i].centre));
        // POINTS2D: every observation of the image, in file order, coordinates unchanged.
        std::vector<int> rows;
        for (int r = 0; r < b.observations.rows; ++r)
            if (b.observations.at<double>(r, 0) == static_cast<double>(i))
                rows.push_back(r);
        ASSERT_EQ(im.xy.size(), rows.size());
        for (size_t j = 0; j < rows.size(); ++j)
        {
            EXPECT_EQ(im.xy[j].x, b.observations.at<double>(rows[j], 2));
            EXPECT_EQ(im.xy[j].y, b.observations.at<double>(rows[j], 3));
            const long long pid = im.point3D[j];
            if (pid == -1)
                continue;
            EXPECT_EQ(pid,
                      static_cast<long long>(b.observations.at<double>(rows[j], 1)) + idOffset);
            ASSERT_EQ(m.points.count(pid), 1u) << "point " << pid << " not in points3D.txt";
            const std::vector<std::pair<int, int>>& tr = m.points.at(pid).track;
            EXPECT_NE(std::find(tr.begin(), tr.end(), std::make_pair(id, int(j))), tr.end());
        }
    }
    EXPECT_EQ(static_cast<int>(m.images.size()), oriented);
    // points3D: coordinates, tracks pointing back, ERROR = RMS of cv::projectPoints residuals.
    for (const auto& [pid, pt] : m.points)
    {
        const auto it = std::find(b.ids.begin(), b.ids.end(), pid - idOffset);
        ASSERT_NE(it, b.ids.end()) << pid;
        const int k = static_cast<int>(it - b.ids.begin());
        EXPECT_EQ(pt.X, cv::Vec3d(b.points.at<double>(k, 0), b.points.at<double>(k, 1),
                                  b.points.at<double>(k, 2)));
        ASSERT_FALSE(pt.track.empty());
        double sum = 0;
        for (const auto& [image, index] : pt.track)
        {
            ASSERT_EQ(m.images.count(image), 1u);
            const ColmapImage& im = m.images.at(image);
            ASSERT_LT(index, static_cast<int>(im.point3D.size()));
            EXPECT_EQ(im.point3D[index], pid);
            const cv::Point2d x = project(b, image - 1, {cv::Point3d(pt.X)})[0];
            const double e2 = (x.x - im.xy[index].x) * (x.x - im.xy[index].x) +
                              (x.y - im.xy[index].y) * (x.y - im.xy[index].y);
            if (threshold > 0)
            {
                EXPECT_LE(std::sqrt(e2), threshold);
            }
            sum += e2;
        }
        EXPECT_NEAR(pt.error, std::sqrt(sum / pt.track.size()), 1e-9);
    }
}

}  // namespace blockiotest

#endif
