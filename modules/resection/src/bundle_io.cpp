// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The files of the bundle adjustment (bundle_io.hpp, doc/block_io.md): the result report and the
// COLMAP model of an adjusted block. Every error names the argument and the offending value.
#include "precomp.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "array_io.hpp"
#include "block_io_detail.hpp"
#include "bundle_model.hpp"
#include "opencv2/resection/bundle_io.hpp"

namespace cv {
namespace resection {
namespace blockio {
namespace {

constexpr double kDeg = CV_PI / 180.0;
const char* const kBundleDatumNames[] = {"control", "minimal", "free"};

std::string bundleDatumName(int datum)
{
    return datum >= 0 && datum <= 2 ? kBundleDatumNames[datum] : format("datum_%d", datum);
}

//! The checks both writers share: images, names, cameras, and the camera of each image.
void checkBundleOutputs(const std::vector<String>& names,
                        const std::vector<InteriorOrientation>& calibrated,
                        const std::vector<BundleImage>& images, const Ctx& c)
{
    if (images.empty())
        c.fail("images", "is empty");
    if (calibrated.empty())
        c.fail("calibrated", "is empty");
    checkNames(names, static_cast<int>(images.size()), c);
    for (size_t k = 0; k < calibrated.size(); ++k)
        bundle::checkInterior(calibrated[k], sub("calibrated", static_cast<int>(k)).c_str());
    for (size_t i = 0; i < images.size(); ++i)
        if (images[i].adjusted &&
            (images[i].camera < 0 || images[i].camera >= static_cast<int>(calibrated.size())))
            c.fail(sub(sub("images", static_cast<int>(i)), "camera"),
                   format("is %d for %d calibrated camera(s)", images[i].camera,
                          static_cast<int>(calibrated.size())));
}

//! The values of an interior orientation that writeInteriorValues() writes.
std::vector<std::pair<const char*, double>> interiorValues(const InteriorOrientation& io)
{
    return {{"c", io.c},   {"x0", io.x0}, {"y0", io.y0}, {"K1", io.K1}, {"K2", io.K2},
            {"K3", io.K3}, {"P1", io.P1}, {"P2", io.P2}, {"B1", io.B1}, {"B2", io.B2}};
}

//! Every number of the images and of the report that writeBundleResult() writes is finite (the
//! file holds no NaN or Inf), naming the photograph and the field.
void checkResultValues(const std::vector<String>& names, const std::vector<BundleImage>& images,
                       const BundleReport& r, const Ctx& c)
{
    for (int i = 0; i < static_cast<int>(images.size()); ++i)
    {
        const BundleImage& im = images[i];
        const std::string key = sub("images", i);
        const std::string of = "photograph '" + imageName(names, i) + "'";
        checkFinitePose(c, key, of, im.R, im.centre, im.angles, im.rmsError);
        checkFinite(c, sub(key, "centreSigma"), im.centreSigma.val, 3, of);
        checkFinite(c, sub(key, "anglesSigma"), im.anglesSigma.val, 3, of);
    }
    checkFiniteFields(c, {{"report.sigma0", r.sigma0},
                          {"report.rmsError", r.rmsError},
                          {"report.initialRmsError", r.initialRmsError},
                          {"report.controlRms", r.controlRms},
                          {"report.seconds", r.seconds}});
    checkFinite(c, "report.pointRms", r.pointRms.data(), static_cast<int>(r.pointRms.size()));
    for (size_t k = 0; k < r.cameraSigmas.size(); ++k)
        for (const auto& v : interiorValues(r.cameraSigmas[k]))
            checkFinite(c, sub(sub("report.cameraSigmas", static_cast<int>(k)), v.first), &v.second,
                        1);
}

void writeInteriorValues(FileStorage& fs, const InteriorOrientation& io)
{
    for (const auto& v : interiorValues(io))
        fs << v.first << v.second;
}

void writeBundleCamera(FileStorage& fs, const InteriorOrientation& io,
                       const InteriorOrientation* sigma)
{
    fs << "{"
       << "image_size"
       << "[" << io.imageSize.width << io.imageSize.height << "]";
    fs << "pixel_size"
       << "[" << io.pixelSize[0] << io.pixelSize[1] << "]";
    writeInteriorValues(fs, io);
    fs << "sigma"
       << "{";
    writeInteriorValues(fs, sigma ? *sigma : InteriorOrientation());
    fs << "}";
    Mat K, d;
    const double fitRms = interiorToOpenCV(io, K, d);
    fs << "camera_matrix" << K << "dist_coeffs" << d << "opencv_fit_rms_px" << fitRms << "}";
}

void writeBundleImage(FileStorage& fs, const std::string& name, const BundleImage& im)
{
    fs << "{"
       << "name" << name << "adjusted" << static_cast<int>(im.adjusted) << "camera" << im.camera;
    fs << "R" << Mat(im.R);
    fs << "centre"
       << "[" << im.centre[0] << im.centre[1] << im.centre[2] << "]";
    fs << "angles_deg"
       << "[" << im.angles[0] / kDeg << im.angles[1] / kDeg << im.angles[2] / kDeg << "]";
    fs << "angle_order" << orderName(im.angleOrder);
    fs << "centre_sigma"
       << "[" << im.centreSigma[0] << im.centreSigma[1] << im.centreSigma[2] << "]";
    fs << "angles_sigma_deg"
       << "[" << im.anglesSigma[0] / kDeg << im.anglesSigma[1] / kDeg << im.anglesSigma[2] / kDeg
       << "]";
    fs << "rms_px" << im.rmsError << "observations" << im.observations << "outliers" << im.outliers
       << "}";
}

void writeInts(FileStorage& fs, const char* key, const std::vector<int>& v)
{
    fs << key << "[";
    for (int x : v)
        fs << x;
    fs << "]";
}

void writeBundleReport(FileStorage& fs, const BundleReport& r)
{
    fs << "report"
       << "{";
    fs << "converged" << static_cast<int>(r.converged) << "message" << r.message;
    fs << "iterations" << r.iterations << "datum" << bundleDatumName(r.datum);
    fs << "linear_solver" << r.linearSolver << "sigma0_px" << r.sigma0 << "rms_px" << r.rmsError;
    fs << "initial_rms_px" << r.initialRmsError << "observations" << r.observations;
    fs << "unknowns" << r.unknowns << "redundancy" << r.redundancy;
    fs << "correlations"
       << "[";
    for (const std::string& line : r.correlations)
        fs << line;
    fs << "]";
    writeInts(fs, "outliers", r.outliers);
    writeInts(fs, "weak_points", r.weakPoints);
    fs << "control_rms" << r.controlRms;
    fs << "precisions_computed" << static_cast<int>(r.precisionsComputed);
    fs << "seconds" << r.seconds << "}";
}

//! The rows (id, X, Y, Z, sX, sY, sZ, rays, rms_px) of the adjusted points.
Mat pointTable(InputArray pointIds, InputArray points, InputArray pointSigmas,
               const BundleReport& report, const Ctx& c)
{
    std::vector<double> ids, xyz, unused;
    readPointOutputs(pointIds, points, noArray(), c, ids, xyz, unused);
    std::vector<double> s;
    if (!pointSigmas.empty())
        s = detail::readPointList(pointSigmas, 3, "pointSigmas");
    if (!s.empty() && s.size() != xyz.size())
        c.fail("pointSigmas", format("%d rows for %d points", static_cast<int>(s.size() / 3),
                                     static_cast<int>(ids.size())));
    s.resize(xyz.size(), 0.0);
    const size_t n = ids.size();
    if ((!report.pointRays.empty() && report.pointRays.size() != n) ||
        (!report.pointRms.empty() && report.pointRms.size() != n))
        c.fail("report.pointRays",
               format("%d rays and %d RMS values for %d points",
                      static_cast<int>(report.pointRays.size()),
                      static_cast<int>(report.pointRms.size()), static_cast<int>(n)));
    Mat table(static_cast<int>(n), 9, CV_64F);
    for (int k = 0; k < table.rows; ++k)
    {
        double* row = table.ptr<double>(k);
        row[0] = ids[k];
        for (int j = 0; j < 3; ++j)
        {
            row[1 + j] = xyz[3 * k + j];
            row[4 + j] = s[3 * k + j];
        }
        row[7] = report.pointRays.empty() ? 0 : report.pointRays[k];
        row[8] = report.pointRms.empty() ? 0 : report.pointRms[k];
    }
    return table;
}

//! The cameras.txt line of a calibrated camera: OPENCV or FULL_OPENCV, no skew.
std::string colmapCameraLine(const Matx33d& K, const Mat& d, const Size& size)
{
    std::ostringstream s = textStream();
    const double* k = d.ptr<double>();
    const bool full = k[4] != 0;
    s << (full ? "FULL_OPENCV " : "OPENCV ") << size.width << " " << size.height << " " << K(0, 0)
      << " " << K(1, 1) << " " << K(0, 2) << " " << K(1, 2) << " " << k[0] << " " << k[1] << " "
      << k[2] << " " << k[3];
    if (full)
        s << " " << k[4] << " 0 0 0";
    return s.str();
}

}  // namespace
}  // namespace blockio

void writeBundleResult(const String& filename, const std::vector<String>& imageNames,
                       const std::vector<InteriorOrientation>& calibrated,
                       const std::vector<BundleImage>& images, InputArray pointIds,
                       InputArray points, InputArray pointSigmas, const BundleReport& report)
{
    CV_INSTRUMENT_REGION();
    using namespace blockio;
    const Ctx c{"writeBundleResult: argument"};
    checkBundleOutputs(imageNames, calibrated, images, c);
    checkStorableNames(imageNames, c);
    if (!report.cameraSigmas.empty() && report.cameraSigmas.size() != calibrated.size())
        c.fail("report.cameraSigmas", format("has %d entries for %d calibrated camera(s)",
                                             static_cast<int>(report.cameraSigmas.size()),
                                             static_cast<int>(calibrated.size())));
    checkResultValues(imageNames, images, report, c);
    const Mat table = pointTable(pointIds, points, pointSigmas, report, c);
    FileStorage fs;
    openWrite(fs, filename, "writeBundleResult");
    fs << "cameras"
       << "[";
    for (size_t k = 0; k < calibrated.size(); ++k)
        writeBundleCamera(fs, calibrated[k],
                          report.cameraSigmas.empty() ? nullptr : &report.cameraSigmas[k]);
    fs << "]";
    fs << "images"
       << "[";
    for (size_t i = 0; i < images.size(); ++i)
        writeBundleImage(fs, imageName(imageNames, static_cast<int>(i)), images[i]);
    fs << "]";
    fs << "points" << table;
    writeBundleReport(fs, report);
    fs.release();
}

void writeBundleColmap(const String& directory, InputArray observations,
                       const std::vector<InteriorOrientation>& calibrated,
                       const std::vector<String>& imageNames,
                       const std::vector<BundleImage>& images, InputArray pointIds,
                       InputArray points, double inlierThreshold)
{
    CV_INSTRUMENT_REGION();
    using namespace blockio;
    const Ctx c{"writeBundleColmap: argument"};
    checkBundleOutputs(imageNames, calibrated, images, c);
    if (!std::isfinite(inlierThreshold))
        c.fail("inlierThreshold", format("%g: NaN or Inf", inlierThreshold));
    const Mat obs = requiredTable(observations, c, "observations");
    checkObservations(obs, static_cast<int>(images.size()), c, "observations");
    std::vector<double> ids, xyz, unused;
    readPointOutputs(pointIds, points, noArray(), c, ids, xyz, unused);
    std::vector<Matx33d> K(calibrated.size());
    std::vector<Mat> d(calibrated.size());
    std::vector<std::string> lines;
    for (size_t k = 0; k < calibrated.size(); ++k)
    {
        Mat Km;
        interiorToOpenCV(calibrated[k], Km, d[k]);
        K[k] = Matx33d(Km);
        K[k](0, 1) = 0;  // COLMAP has no skew
        lines.push_back(colmapCameraLine(K[k], d[k], calibrated[k].imageSize));
    }
    std::vector<ColmapView> views(images.size());
    for (size_t i = 0; i < images.size(); ++i)
        views[i] = {images[i].adjusted, images[i].R, images[i].centre, images[i].camera};
    const auto project = [&](int i, const Vec3d& x) {
        const int k = images[i].camera;
        std::vector<Point2d> uv;
        projectPoints(std::vector<Point3d>{Point3d(x[0], x[1], x[2])}, Vec3d(), Vec3d(), K[k], d[k],
                      uv);
        return uv[0];
    };
    writeColmapFiles("writeBundleColmap", directory, obs, lines, views, imageNames, ids, xyz,
                     inlierThreshold, project);
}

}  // namespace resection
}  // namespace cv
