// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The result file of the block orientation (block_io.hpp, doc/block_io.md): the oriented
// photographs, the placed points and the report in and out (cv::FileStorage YAML/JSON).
// Every error names the function, the file (or argument), the key and the offending value.
#include <algorithm>
#include <string>
#include <vector>

#include "array_io.hpp"
#include "block_io_detail.hpp"
#include "opencv2/resection/block.hpp"
#include "opencv2/resection/block_io.hpp"
#include "precomp.hpp"

namespace cv {
namespace resection {

// ---- the result file ------------------------------------------------------------------------

namespace blockio {
namespace {

constexpr double kDeg = CV_PI / 180.0;

void writeImageResult(FileStorage& fs, const std::string& name, const BlockImage& im)
{
    fs << "{"
       << "name" << name << "oriented" << static_cast<int>(im.oriented);
    fs << "R" << Mat(im.R);
    fs << "centre"
       << "[" << im.centre[0] << im.centre[1] << im.centre[2] << "]";
    fs << "angles_deg"
       << "[" << im.angles[0] / kDeg << im.angles[1] / kDeg << im.angles[2] / kDeg << "]";
    fs << "angle_order" << orderName(im.angleOrder) << "route" << routeName(im.route);
    fs << "partner" << im.partner << "rms_px" << im.rmsError;
    fs << "observations" << im.observations << "inliers" << im.inliers;
    fs << "reason" << im.reason << "}";
}

void writeReport(FileStorage& fs, const BlockReport& r)
{
    fs << "report"
       << "{";
    fs << "datum" << datumName(r.datum);
    fs << "reference_pair"
       << "[" << r.referencePair[0] << r.referencePair[1] << "]";
    fs << "order" << r.order << "connection_rms" << r.connectionRms;
    fs << "image_rms_px" << r.imageRms << "inlier_threshold_px" << r.inlierThreshold;
    fs << "control_scale" << r.controlScale << "control_rms" << r.controlRms;
    fs << "control_points" << r.controlPoints;
    fs << "control_reflection" << static_cast<int>(r.controlReflection);
    fs << "unoriented" << r.unoriented << "unplaced_points" << r.unplacedPoints;
    fs << "seconds" << r.seconds << "}";
}

int readName(const FileNode& n, const Ctx& c, const std::string& key, const char* const* names,
             int first, int last)
{
    const std::string s = readString(n, c, key);
    for (int k = first; k <= last; ++k)
        if (s == names[k - first])
            return k;
    c.fail(key, "unknown name \"" + s + "\"");
}

BlockImage readImageResult(const FileNode& n, const Ctx& c, const std::string& key,
                           std::string& name)
{
    if (!n.isMap())
        c.fail(key, "expected a map, found " + describe(n));
    BlockImage im;
    name = readString(n["name"], c, sub(key, "name"));
    im.oriented = readBool(n["oriented"], c, sub(key, "oriented"));
    Mat R = readMatrix(n["R"], c, sub(key, "R"), "a 3 x 3 opencv-matrix");
    if (R.rows != 3 || R.cols != 3 || R.channels() != 1)
        c.fail(sub(key, "R"), format("is %d x %d with %d channel(s): a 3 x 3 opencv-matrix is "
                                     "needed",
                                     R.rows, R.cols, R.channels()));
    R.convertTo(R, CV_64F);
    im.R = Matx33d(R);
    checkFinite(c, sub(key, "R"), im.R.val, 9);
    const std::vector<double> centre = readNumbers(n["centre"], c, sub(key, "centre"), 3);
    const std::vector<double> angles = readNumbers(n["angles_deg"], c, sub(key, "angles_deg"), 3);
    for (int k = 0; k < 3; ++k)
        im.centre[k] = centre[k], im.angles[k] = angles[k] * kDeg;
    im.angleOrder = readAngleOrder(n["angle_order"], c, sub(key, "angle_order"));
    im.route = readName(n["route"], c, sub(key, "route"), kRouteNames, 0, 3);
    im.partner = readInt(n["partner"], c, sub(key, "partner"));
    im.rmsError = readNumber(n["rms_px"], c, sub(key, "rms_px"));
    im.observations = readInt(n["observations"], c, sub(key, "observations"));
    im.inliers = readInt(n["inliers"], c, sub(key, "inliers"));
    im.reason =
        n["reason"].empty() ? std::string() : readString(n["reason"], c, sub(key, "reason"));
    return im;
}

// Every value writeImageResult() and writeReport() write finite (as the readers require), naming
// the photograph and the field.
void checkResultValues(const std::vector<String>& names, const std::vector<BlockImage>& images,
                       const BlockReport& r, const Ctx& c)
{
    for (int i = 0; i < static_cast<int>(images.size()); ++i)
    {
        const BlockImage& im = images[i];
        const std::string key = sub("images", i);
        checkFinitePose(c, key, "photograph '" + imageName(names, i) + "'", im.R, im.centre,
                        im.angles, im.rmsError);
        checkStorableString(c, sub(key, "reason"), im.reason);
    }
    checkFinite(c, "report.connectionRms", r.connectionRms.data(),
                static_cast<int>(r.connectionRms.size()));
    checkFiniteFields(c, {{"report.imageRms", r.imageRms},
                          {"report.inlierThreshold", r.inlierThreshold},
                          {"report.controlScale", r.controlScale},
                          {"report.controlRms", r.controlRms},
                          {"report.seconds", r.seconds}});
}

BlockReport readReport(const FileNode& n, const Ctx& c)
{
    if (!n.isMap())
        c.fail("report", "expected a map, found " + describe(n));
    BlockReport r;
    const auto key = [](const char* k) { return std::string("report.") + k; };
    r.datum = readName(n["datum"], c, key("datum"), kDatumNames, 0, 1);
    const std::vector<int> pair = readInts(n["reference_pair"], c, key("reference_pair"), 2);
    r.referencePair = Vec2i(pair[0], pair[1]);
    r.order = readInts(n["order"], c, key("order"), -1);
    r.connectionRms = readNumbers(n["connection_rms"], c, key("connection_rms"), -1);
    r.imageRms = readNumber(n["image_rms_px"], c, key("image_rms_px"));
    r.inlierThreshold = readNumber(n["inlier_threshold_px"], c, key("inlier_threshold_px"));
    r.controlScale = readNumber(n["control_scale"], c, key("control_scale"));
    r.controlRms = readNumber(n["control_rms"], c, key("control_rms"));
    r.controlPoints = readInt(n["control_points"], c, key("control_points"));
    r.controlReflection = readBool(n["control_reflection"], c, key("control_reflection"));
    r.unoriented = readInts(n["unoriented"], c, key("unoriented"), -1);
    r.unplacedPoints = readInts(n["unplaced_points"], c, key("unplaced_points"), -1);
    r.seconds = readNumber(n["seconds"], c, key("seconds"));
    return r;
}

}  // namespace
}  // namespace blockio

void writeBlockResult(const String& filename, const std::vector<String>& imageNames,
                      const std::vector<BlockImage>& images, InputArray pointIds, InputArray points,
                      InputArray rays, const BlockReport& report)
{
    CV_INSTRUMENT_REGION();
    const blockio::Ctx c{"writeBlockResult: argument"};
    const int imageCount = static_cast<int>(images.size());
    blockio::checkNames(imageNames, imageCount, c);
    blockio::checkStorableNames(imageNames, c);
    blockio::checkResultValues(imageNames, images, report, c);
    std::vector<double> ids, xyz, ray;
    blockio::readPointOutputs(pointIds, points, rays, c, ids, xyz, ray);
    Mat table(static_cast<int>(ids.size()), 5, CV_64F);
    for (int i = 0; i < table.rows; ++i)
    {
        double* row = table.ptr<double>(i);
        row[0] = ids[i], row[4] = ray[i];
        std::copy(&xyz[3 * i], &xyz[3 * i] + 3, row + 1);
    }
    FileStorage fs;
    blockio::openWrite(fs, filename, "writeBlockResult");
    fs << "images"
       << "[";
    for (int i = 0; i < imageCount; ++i)
        blockio::writeImageResult(fs, blockio::imageName(imageNames, i), images[i]);
    fs << "]";
    // rows (id, X, Y, Z, rays); an empty sequence when no point is placed
    if (table.rows > 0)
        fs << "points" << table;
    else
        fs << "points"
           << "["
           << "]";
    blockio::writeReport(fs, report);
}

void readBlockResult(const String& filename, std::vector<String>& imageNames,
                     std::vector<BlockImage>& images, OutputArray pointIds, OutputArray points,
                     OutputArray rays, BlockReport& report)
{
    CV_INSTRUMENT_REGION();
    FileStorage fs;
    blockio::openRead(fs, filename, "readBlockResult");
    const blockio::Ctx c = blockio::fileCtx("readBlockResult", filename);
    const FileNode in = fs["images"];
    if (!in.isSeq())
        c.fail("images", "expected a sequence of image maps, found " + blockio::describe(in));
    std::vector<String> names(in.size());
    std::vector<BlockImage> ims(in.size());
    for (int i = 0; i < static_cast<int>(in.size()); ++i)
        ims[i] = blockio::readImageResult(in[i], c, blockio::sub("images", i), names[i]);
    const FileNode pn = fs["points"];
    Mat table(0, 5, CV_64F);
    if (!(pn.isSeq() && pn.size() == 0))
    {
        table = blockio::readMatrix(pn, c, "points", "an N x 5 opencv-matrix");
        if (table.cols != 5 || table.channels() != 1)
            c.fail("points", format("is %d x %d: rows (id, X, Y, Z, rays) are needed", table.rows,
                                    table.cols));
        table.convertTo(table, CV_64F);
    }
    const BlockReport r = blockio::readReport(fs["report"], c);
    // Row by row: a table without rows (`points: []`) has none (no Mat iterator over it).
    std::vector<int> ids(table.rows), rayCount(table.rows);
    std::vector<double> xyz(3 * static_cast<size_t>(table.rows));
    for (int i = 0; i < table.rows; ++i)
    {
        const double* row = table.ptr<double>(i);
        blockio::checkFinite(c, blockio::sub("points", i), row, 5);
        ids[i] = saturate_cast<int>(row[0]);
        std::copy(row + 1, row + 4, &xyz[3 * static_cast<size_t>(i)]);
        rayCount[i] = saturate_cast<int>(row[4]);
    }
    imageNames = names;
    images = ims;
    detail::writeIndices(pointIds, ids, "pointIds");
    detail::writeMatrix(points, xyz.data(), table.rows, 3, "points");
    detail::writeIndices(rays, rayCount, "rays");
    report = r;
}

}  // namespace resection
}  // namespace cv
