// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// orientBlock() (block.hpp): the whole procedure of Hattori & Seki 4., from the observations to
// the approximations of every photograph and point in the datum frame.
#include "precomp.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <Eigen/Core>
#include <opencv2/core/eigen.hpp>

#include "absolute_orientation_core.hpp"
#include "angles_core.hpp"
#include "array_io.hpp"
#include "block_procedure.hpp"
#include "numerics.hpp"
#include "opencv2/resection/angles.hpp"

namespace cv {
namespace resection {

BlockCamera::BlockCamera()
    : imageSize(0, 0), pixelSize(0, 0), principalDistance(0), principalPoint(-1, -1)
{
}

BlockOptions::BlockOptions()
    : referencePair(-1, -1),
      routes(0),
      minCommonPoints(8),
      minModelPoints(6),
      maxConvergenceDeg(75),
      minIntersectionAngleDeg(1),
      inlierThreshold(0),
      ransacIterations(1000),
      seed(0),
      refinementRounds(3),
      angleOrder(ANGLE_ORDER_ADAPTIVE),
      verbose(false)
{
}

BlockImage::BlockImage()
    : oriented(false),
      R(Matx33d::zeros()),
      centre(0, 0, 0),
      angles(0, 0, 0),
      angleOrder(-1),
      route(BLOCK_ROUTE_NONE),
      partner(-1),
      rmsError(0),
      observations(0),
      inliers(0)
{
}

BlockReport::BlockReport()
    : datum(BLOCK_DATUM_MODEL),
      referencePair(-1, -1),
      imageRms(0),
      inlierThreshold(0),
      controlScale(0),
      controlRms(0),
      controlPoints(0),
      controlReflection(false),
      seconds(0)
{
}

namespace block {
namespace {

// X' = scale * R * X + t applied to the whole model.
void transformModel(Model& m, const core::Similarity& s)
{
    for (size_t i = 0; i < m.pose.size(); ++i)
    {
        if (!m.oriented[i])
            continue;
        m.pose[i].C = s.scale * (s.R * m.pose[i].C) + s.t;
        m.pose[i].R = m.pose[i].R * s.R.transpose();
    }
    for (size_t p = 0; p < m.X.size(); ++p)
        if (m.placed[p])
            m.X[p] = s.scale * (s.R * m.X[p]) + s.t;
}

// The model frame of 4.(1): origin at the left photograph's centre, its photogrammetric axes
// (F = diag(1, -1, -1) of its OpenCV axes), the base of the reference model 1.
void modelDatum(Model& m, const Vec2i& ref)
{
    const Pose& left = m.pose[ref[0]];
    const double base = (m.pose[ref[1]].C - left.C).norm();
    core::Similarity s;
    s.R = core::photogrammetricFlip() * left.R;
    s.scale = 1.0 / base;
    s.t = -s.scale * (s.R * left.C);
    transformModel(m, s);
}

// The control-point frame through the absolute orientation of the unified model (4.(2)).
bool controlDatum(const Tracks& t, Model& m, InputArray controlPoints, BlockReport& report)
{
    if (controlPoints.empty())
        return false;
    const std::vector<double> cp = detail::readPointList(
        controlPoints.getMat().reshape(1, 0).colRange(1, 4), 3, "controlPoints");
    const Mat ids = controlPoints.getMat().reshape(1, 0).col(0);
    std::vector<Eigen::Vector3d> model, object;
    for (int k = 0; k < ids.rows; ++k)
    {
        const double id = ids.depth() == CV_64F ? ids.at<double>(k) : ids.at<float>(k);
        const int p = id == std::floor(id) && std::abs(id) < 2147483647.0 ? t.indexOf((int)id) : -1;
        if (p < 0 || !m.placed[p])
            continue;
        model.push_back(m.X[p]);
        object.emplace_back(cp[3 * k], cp[3 * k + 1], cp[3 * k + 2]);
    }
    report.controlPoints = (int)model.size();
    core::Similarity s;
    if (model.size() < 3 ||
        !core::similarityFit(model.data(), object.data(), nullptr, nullptr, (int)model.size(), s))
        return false;
    transformModel(m, s);
    report.controlScale = s.scale;
    report.controlRms = s.rms;
    report.controlReflection = s.reflection;
    return true;
}

void checkControlPoints(InputArray controlPoints)
{
    if (controlPoints.empty())
        return;
    const Mat c = controlPoints.getMat();
    if (!(c.dims == 2 && c.channels() == 1 && c.cols == 4) ||
        (c.depth() != CV_32F && c.depth() != CV_64F))
        CV_Error(Error::StsBadSize,
                 format("orientBlock: controlPoints is %d x %d with %d channels of depth %d; M x "
                        "4 (id, X, Y, Z) CV_32F or CV_64F expected",
                        c.rows, c.cols, c.channels(), c.depth()));
}

}  // namespace
}  // namespace block

namespace block {
namespace {

// Final statistics and the public form of one photograph.
BlockImage imageResult(const Tracks& t, const std::vector<Camera>& cams, const Settings& s,
                       const Model& m, int i, int angleOrder, double& sum, int& count)
{
    BlockImage b = m.info[i];
    b.observations = (int)t.ofImage[i].size();
    if (!m.oriented[i])
        return b;
    b.oriented = true;
    b.reason.clear();
    eigen2cv(m.pose[i].R, b.R);
    b.centre = Vec3d(m.pose[i].C.x(), m.pose[i].C.y(), m.pose[i].C.z());
    // M = R^T F: photogrammetric camera -> object rotation of 4.(3).
    const Eigen::Matrix3d M = m.pose[i].R.transpose() * core::photogrammetricFlip();
    Eigen::Vector3d a;
    b.angleOrder = core::rotationToAngles(M, a, angleOrder);
    b.angles = Vec3d(a.x(), a.y(), a.z());
    b.inliers = countInliers(t, cams[i], m, i, m.pose[i], s.threshold, b.rmsError);
    sum += b.rmsError * b.rmsError * b.inliers;
    count += b.inliers;
    return b;
}

void writePoints(const Tracks& t, const std::vector<Camera>& cams, const Settings& s,
                 const Model& m, OutputArray pointIds, OutputArray points, OutputArray rays,
                 BlockReport& report)
{
    std::vector<int> ids, nrays;
    std::vector<double> xyz;
    for (size_t p = 0; p < m.placed.size(); ++p)
    {
        if (!m.placed[p])
        {
            report.unplacedPoints.push_back(t.pointId[p]);
            continue;
        }
        int n = 0;
        for (int o : t.ofPoint[p])
        {
            const int i = t.obs[o].image;
            n += m.oriented[i] &&
                 reprojectionError(cams[i], m.pose[i], m.X[p], t.obs[o].pixel) <= s.threshold;
        }
        ids.push_back(t.pointId[p]);
        nrays.push_back(n);
        xyz.insert(xyz.end(), {m.X[p].x(), m.X[p].y(), m.X[p].z()});
    }
    detail::writeIndices(pointIds, ids, "pointIds");
    detail::writeMatrix(points, xyz.data(), (int)ids.size(), 3, "points");
    detail::writeIndices(rays, nrays, "rays");
}

// The argument checks of orientBlock() that need no reading of the arrays.
void checkArguments(const std::vector<BlockCamera>& cameras, InputArray controlPoints,
                    OutputArray pointIds, OutputArray points, OutputArray rays,
                    const BlockOptions& options)
{
    if (cameras.empty())
        CV_Error(Error::StsBadSize,
                 "orientBlock: cameras has 0 entries; 1 (shared) or one per "
                 "photograph expected");
    if (options.angleOrder < ANGLE_ORDER_ADAPTIVE ||
        options.angleOrder > ANGLE_ORDER_KAPPA_OMEGA_PHI)
        CV_Error(Error::StsBadArg,
                 format("orientBlock: options.angleOrder = %d is not an AngleOrder",
                        options.angleOrder));
    if (options.refinementRounds < 0 || options.refinementRounds > 100)
        CV_Error(Error::StsBadArg, format("orientBlock: options.refinementRounds = %d outside "
                                          "[0, 100]",
                                          options.refinementRounds));
    detail::checkFloatOutput(points, "points");
    detail::checkIndexOutput(pointIds, "pointIds");
    detail::checkIndexOutput(rays, "rays");
    checkControlPoints(controlPoints);
}

// The number of photographs: one camera each, or (shared camera) the largest image index + 1.
int photographCount(InputArray observations, const std::vector<BlockCamera>& cameras)
{
    if (cameras.size() != 1)
        return (int)cameras.size();
    Mat o = observations.getMat();
    const Mat col = (o.channels() == 4 ? o.reshape(1, (int)o.total()) : o);
    double hi = 0;
    if (!col.empty() && col.cols >= 1)
        minMaxLoc(col.col(0), nullptr, &hi);
    return std::isfinite(hi) && hi >= 0 && hi < 1e6 ? (int)hi + 1 : 1;
}

// The reference model of the pair report.referencePair, as the start of the block.
Model startBlock(const Tracks& t, const std::vector<Camera>& cams, const Settings& s,
                 const BlockOptions& options, BlockReport& report)
{
    Model m = startReference(t, cams, s, options.referencePair, report.referencePair);
    const Vec2i ref = report.referencePair;
    m.info[ref[0]].route = m.info[ref[1]].route = BLOCK_ROUTE_REFERENCE;
    m.info[ref[0]].partner = ref[1];
    m.info[ref[1]].partner = ref[0];
    report.order = {ref[0], ref[1]};
    report.connectionRms = {-1, -1};
    return m;
}

// Connects the photographs one by one, in options.order or (empty) the best next first.
void connectPhotographs(const Tracks& t, const std::vector<Camera>& cams, const Settings& s,
                        const BlockOptions& options, int imageCount, Model& m, BlockReport& report)
{
    for (size_t k = 0;; ++k)
    {
        int j;
        if (!options.order.empty())
        {
            if (k >= options.order.size())
                break;
            j = options.order[k];
            if (j < 0 || j >= imageCount)
                CV_Error(Error::StsBadArg, format("orientBlock: options.order[%d] = %d is not a "
                                                  "photograph in [0, %d)",
                                                  (int)k, j, imageCount));
            if (m.oriented[j])
                continue;
        }
        else if ((j = nextPhotograph(t, m, s)) < 0)
            break;
        double connection = -1;
        if (addPhotograph(t, cams, s, m, j, connection))
        {
            report.order.push_back(j);
            report.connectionRms.push_back(connection);
        }
    }
}

// The per-photograph results and the block's image RMS; returns the number oriented.
int imageResults(const Tracks& t, const std::vector<Camera>& cams, const Settings& s,
                 const Model& m, int imageCount, int angleOrder, std::vector<BlockImage>& images,
                 BlockReport& report)
{
    images.assign(imageCount, BlockImage());
    double sum = 0;
    int count = 0, oriented = 0;
    for (int i = 0; i < imageCount; ++i)
    {
        images[i] = imageResult(t, cams, s, m, i, angleOrder, sum, count);
        if (!images[i].oriented)
        {
            if (images[i].reason.empty())
                images[i].reason =
                    t.ofImage[i].empty()
                        ? "no observations"
                        : "no route reached it (not connected to the oriented block)";
            report.unoriented.push_back(i);
        }
        oriented += images[i].oriented;
    }
    report.imageRms = count > 0 ? std::sqrt(sum / count) : 0;
    return oriented;
}

}  // namespace
}  // namespace block

int orientBlock(InputArray observations, const std::vector<BlockCamera>& cameras,
                InputArray controlPoints, std::vector<BlockImage>& images, OutputArray pointIds,
                OutputArray points, OutputArray rays, BlockReport& report,
                const BlockOptions& options)
{
    const auto start = std::chrono::steady_clock::now();
    block::checkArguments(cameras, controlPoints, pointIds, points, rays, options);
    const int imageCount = block::photographCount(observations, cameras);
    const block::Tracks t = block::readTracks(observations, imageCount);
    const std::vector<block::Camera> cams = block::readCameras(cameras, imageCount);
    const block::Settings s = block::readSettings(options, cams);
    report = BlockReport();
    report.inlierThreshold = s.threshold;
    block::Model m = block::startBlock(t, cams, s, options, report);
    block::connectPhotographs(t, cams, s, options, imageCount, m, report);
    block::refineBlock(t, cams, s, m, options.refinementRounds);
    if (block::controlDatum(t, m, controlPoints, report))
        report.datum = BLOCK_DATUM_CONTROL;
    else
        block::modelDatum(m, report.referencePair);
    const int oriented =
        block::imageResults(t, cams, s, m, imageCount, options.angleOrder, images, report);
    block::writePoints(t, cams, s, m, pointIds, points, rays, report);
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return oriented;
}

}  // namespace resection
}  // namespace cv
