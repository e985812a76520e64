// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The inputs of orientBlock(): observations grouped into tracks, cameras; the model container.
#include "precomp.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "block_core.hpp"

namespace cv {
namespace resection {
namespace block {

namespace {

// The observations as an N x 4 CV_64F matrix, from N x 4 1-channel or N x 1 / 1 x N 4-channel.
Mat observationMatrix(InputArray observations, const char* fn)
{
    Mat m = observations.getMat();
    if (m.empty())
        CV_Error(Error::StsBadSize,
                 format("%s: observations is empty (need rows image, id, x, y)", fn));
    if (m.depth() != CV_32F && m.depth() != CV_64F)
        CV_Error(Error::StsUnsupportedFormat,
                 format("%s: observations has depth %d; CV_32F or CV_64F expected", fn, m.depth()));
    if (m.channels() == 4 && (m.cols == 1 || m.rows == 1))
        m = m.reshape(1, (int)m.total());
    else if (!(m.channels() == 1 && m.cols == 4 && m.dims == 2))
        CV_Error(Error::StsBadSize,
                 format("%s: observations is %d x %d with %d channels; N x 4 (image, id, "
                        "x, y) or N x 1 4-channel expected",
                        fn, m.rows, m.cols, m.channels()));
    Mat d;
    m.convertTo(d, CV_64F);
    return d;
}

int integerField(double v, int row, const char* what, double lo, double hi, const char* fn)
{
    if (!(v >= lo && v <= hi) || v != std::floor(v))
        CV_Error(Error::StsBadArg,
                 format("%s: observations row %d: %s = %.17g is not an integer in [%.0f, "
                        "%.0f]",
                        fn, row, what, v, lo, hi));
    return (int)v;
}

}  // namespace

int Tracks::commonCount(int a, int b) const
{
    const std::vector<int>&pa = pointsOf[a], &pb = pointsOf[b];
    int n = 0;
    for (size_t i = 0, j = 0; i < pa.size() && j < pb.size();)
    {
        if (pa[i] < pb[j])
            ++i;
        else if (pb[j] < pa[i])
            ++j;
        else
            ++n, ++i, ++j;
    }
    return n;
}

int Tracks::indexOf(int id) const
{
    auto it = std::lower_bound(pointId.begin(), pointId.end(), id);
    return it != pointId.end() && *it == id ? (int)(it - pointId.begin()) : -1;
}

Tracks readTracks(InputArray observations, int imageCount, const char* fn)
{
    const Mat m = observationMatrix(observations, fn);
    Tracks t;
    t.images = imageCount;
    std::map<int, int> ids;
    std::map<std::pair<int, int>, int> seen;  // (image, id) -> row
    std::vector<int> rowId(m.rows);
    for (int r = 0; r < m.rows; ++r)
    {
        const double* v = m.ptr<double>(r);
        for (int k = 2; k < 4; ++k)
            if (!std::isfinite(v[k]) || std::abs(v[k]) > 1e9)
                CV_Error(Error::StsBadArg,
                         format("%s: observations row %d: %s = %g is not a finite pixel "
                                "coordinate within 1e9",
                                fn, r, k == 2 ? "x" : "y", v[k]));
        const int image = integerField(v[0], r, "image index", 0, imageCount - 1.0, fn);
        const int id = integerField(v[1], r, "point id", -2147483647.0, 2147483647.0, fn);
        auto dup = seen.emplace(std::make_pair(image, id), r);
        if (!dup.second)
            CV_Error(Error::StsBadArg,
                     format("%s: observations rows %d and %d both measure point %d in "
                            "image %d (one row per image and point)",
                            fn, dup.first->second, r, id, image));
        ids.emplace(id, 0);
        rowId[r] = id;
    }
    for (auto& kv : ids)
    {
        kv.second = (int)t.pointId.size();
        t.pointId.push_back(kv.first);
    }
    t.ofImage.resize(imageCount);
    t.ofPoint.resize(t.pointId.size());
    t.obs.resize(m.rows);
    for (int r = 0; r < m.rows; ++r)
    {
        const double* v = m.ptr<double>(r);
        Observation& o = t.obs[r];
        o.image = (int)v[0];
        o.point = ids[rowId[r]];
        o.pixel = Eigen::Vector2d(v[2], v[3]);
        t.ofImage[o.image].push_back(r);
        t.ofPoint[o.point].push_back(r);
    }
    t.pointsOf.resize(imageCount);
    for (int i = 0; i < imageCount; ++i)
    {
        for (int o : t.ofImage[i])
            t.pointsOf[i].push_back(t.obs[o].point);
        std::sort(t.pointsOf[i].begin(), t.pointsOf[i].end());
    }
    return t;
}

std::vector<Camera> readCameras(const std::vector<BlockCamera>& cameras, int imageCount)
{
    if (cameras.empty() || (cameras.size() != 1 && (int)cameras.size() != imageCount))
        CV_Error(Error::StsBadSize,
                 format("orientBlock: cameras has %d entries; 1 (shared) or one per photograph "
                        "(%d) expected",
                        (int)cameras.size(), imageCount));
    std::vector<Camera> out(imageCount);
    for (int i = 0; i < imageCount; ++i)
    {
        const int k = cameras.size() == 1 ? 0 : i;
        const BlockCamera& c = cameras[k];
        if (c.imageSize.width <= 0 || c.imageSize.height <= 0)
            CV_Error(Error::StsBadArg,
                     format("orientBlock: cameras[%d].imageSize = %d x %d is not positive", k,
                            c.imageSize.width, c.imageSize.height));
        const bool mm = c.pixelSize[0] != 0 || c.pixelSize[1] != 0;
        if (mm && !(c.pixelSize[0] > 0 && c.pixelSize[1] > 0 && c.pixelSize[0] < 1e6 &&
                    c.pixelSize[1] < 1e6))
            CV_Error(Error::StsBadArg,
                     format("orientBlock: cameras[%d].pixelSize = (%g, %g): both positive and "
                            "finite, or (0, 0) when unknown",
                            k, c.pixelSize[0], c.pixelSize[1]));
        if (!(c.principalDistance > 0 && c.principalDistance < 1e12))
            CV_Error(Error::StsBadArg,
                     format("orientBlock: cameras[%d].principalDistance = %g is not a positive "
                            "finite length",
                            k, c.principalDistance));
        const double fx = mm ? c.principalDistance / c.pixelSize[0] : c.principalDistance;
        const double fy = mm ? c.principalDistance / c.pixelSize[1] : c.principalDistance;
        // Origin at the top-left corner of the image (not of a pixel centre): centre (w/2, h/2).
        Point2d pp(0.5 * c.imageSize.width, 0.5 * c.imageSize.height);
        if (c.principalPoint != Point2d(-1, -1))
        {
            if (!(std::abs(c.principalPoint.x) < 1e9 && std::abs(c.principalPoint.y) < 1e9))
                CV_Error(Error::StsBadArg,
                         format("orientBlock: cameras[%d].principalPoint = (%g, %g) is not a "
                                "finite pixel position within 1e9 (or (-1, -1): the centre)",
                                k, c.principalPoint.x, c.principalPoint.y));
            pp = c.principalPoint;
        }
        out[i].K = Matx33d(fx, 0, pp.x, 0, fy, pp.y, 0, 0, 1);
        out[i].diagonal = std::hypot((double)c.imageSize.width, (double)c.imageSize.height);
    }
    return out;
}

Model::Model(int images, int points)
    : oriented(images, 0),
      pose(images),
      placed(points, 0),
      X(points, Eigen::Vector3d::Zero()),
      info(images)
{
}

std::vector<int> Model::placedObservations(const Tracks& t, int image) const
{
    std::vector<int> out;
    for (int o : t.ofImage[image])
        if (placed[t.obs[o].point])
            out.push_back(o);
    return out;
}

std::vector<std::pair<int, int>> commonObservations(const Tracks& t, int a, int b)
{
    std::map<int, int> ofA;
    for (int o : t.ofImage[a])
        ofA.emplace(t.obs[o].point, o);
    std::vector<std::pair<int, int>> out;
    for (int o : t.ofImage[b])
    {
        auto it = ofA.find(t.obs[o].point);
        if (it != ofA.end())
            out.emplace_back(it->second, o);
    }
    return out;
}

}  // namespace block
}  // namespace resection
}  // namespace cv
