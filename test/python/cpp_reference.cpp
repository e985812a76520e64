// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
//
// The C++ side of the bit-for-bit comparison of test/python/test_resection.py: reads a list of
// calls written by Python with cv::FileStorage (YAML; doubles as "%.16e", i.e. 17 significant
// digits, which round-trip exactly), makes every call through the public C++ API with the inputs
// exactly as read (same depth, channels and layout as the numpy arrays Python passed, since
// cv2.FileStorage converts them like cv2 does), and writes every output in the order of the tuple
// OpenCV's Python generator returns: out0 = retval (if any), then each OutputArray / CV_OUT
// argument in declaration order. A cv::Exception is written as `error` (its message).
//
//   resection_cpp_reference calls.yml results.yml
//   resection_cpp_reference --p3p-instances COUNT SEED out.yml
//
// The second form writes the instances of test/common/p3p_instances.hpp (Family::General, the
// ones perf_p3p times) for perf/bench_python.py, so Python and C++ time the same problems.
#include <opencv2/core.hpp>
#include <opencv2/resection.hpp>

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "p3p_instances.hpp"

namespace {

namespace rs = cv::resection;

// ---- reading ------------------------------------------------------------------------------------

//! A Mat as written (any type, any channels); a missing node is an empty Mat (noArray-like).
cv::Mat readMat(const cv::FileNode& node)
{
    cv::Mat m;
    if (node.empty() || node.isNone())
        return m;
    if (node.isSeq())
    {
        // a plain sequence of numbers (used for std::vector<double> fields): a column
        std::vector<double> v;
        for (const cv::FileNode& item : node)
            v.push_back(static_cast<double>(item));
        return cv::Mat(v, true);
    }
    if (node.isReal() || node.isInt())
        return cv::Mat(1, 1, CV_64F, cv::Scalar(static_cast<double>(node)));
    node >> m;
    return m;
}

double readReal(const cv::FileNode& node, double fallback = 0.0)
{
    return node.empty() ? fallback : static_cast<double>(node);
}

int readInt(const cv::FileNode& node, int fallback = 0)
{
    return node.empty() ? fallback : static_cast<int>(node);
}

template <int n>
cv::Vec<double, n> readVec(const cv::FileNode& node)
{
    cv::Mat m = readMat(node);
    CV_Assert(m.total() * m.channels() == static_cast<size_t>(n));
    m = m.reshape(1, n);
    cv::Mat d;
    m.convertTo(d, CV_64F);
    cv::Vec<double, n> v;
    for (int i = 0; i < n; ++i)
        v[i] = d.at<double>(i);
    return v;
}

cv::Matx33d readMatx33(const cv::FileNode& node)
{
    const cv::Vec<double, 9> v = readVec<9>(node);
    return cv::Matx33d(v.val);
}

cv::Point2d readPoint2(const cv::FileNode& node)
{
    const cv::Vec2d v = readVec<2>(node);
    return {v[0], v[1]};
}

std::vector<double> readDoubles(const cv::FileNode& node)
{
    const cv::Mat m = readMat(node);
    std::vector<double> v;
    if (!m.empty())
    {
        cv::Mat d;
        m.reshape(1, static_cast<int>(m.total() * m.channels())).convertTo(d, CV_64F);
        v.assign(d.begin<double>(), d.end<double>());
    }
    return v;
}

rs::ExteriorOrientation readExteriorOrientation(const cv::FileNode& node)
{
    rs::ExteriorOrientation eo;
    eo.station = readVec<3>(node["station"]);
    eo.R = readMatx33(node["R"]);
    eo.pope = readVec<4>(node["pope"]);
    eo.n = readReal(node["n"]);
    eo.fourthPointError = readReal(node["fourthPointError"]);
    eo.conditioning = readReal(node["conditioning"], eo.conditioning);
    eo.approximate = readInt(node["approximate"], eo.approximate ? 1 : 0) != 0;
    eo.rayError = readReal(node["rayError"], eo.rayError);
    return eo;
}

rs::RansacParams readRansacParams(const cv::FileNode& node)
{
    rs::RansacParams p;
    if (node.empty())
        return p;
    p.threshold = readReal(node["threshold"], p.threshold);
    p.confidence = readReal(node["confidence"], p.confidence);
    p.maxIterations = readInt(node["maxIterations"], p.maxIterations);
    p.seed = readInt(node["seed"], static_cast<int>(p.seed));
    p.score = readInt(node["score"], p.score);
    p.localOptimization = readInt(node["localOptimization"], p.localOptimization) != 0;
    p.refine = readInt(node["refine"], p.refine) != 0;
    p.fourthPointCheck = readInt(node["fourthPointCheck"], p.fourthPointCheck) != 0;
    return p;
}

rs::RelativeOrientationParams readRelativeOrientationParams(const cv::FileNode& node)
{
    rs::RelativeOrientationParams p;
    if (node.empty())
        return p;
    p.yParallaxThreshold = readReal(node["yParallaxThreshold"], p.yParallaxThreshold);
    p.hartleyNormalization = readInt(node["hartleyNormalization"], p.hartleyNormalization) != 0;
    p.svd = readInt(node["svd"], p.svd) != 0;
    p.residual = readInt(node["residual"], p.residual);
    p.selection = readInt(node["selection"], p.selection);
    p.refine = readInt(node["refine"], p.refine) != 0;
    p.maxIterations = readInt(node["maxIterations"], p.maxIterations);
    p.consistencyTolerance = readReal(node["consistencyTolerance"], p.consistencyTolerance);
    return p;
}

rs::RelativeOrientation readRelativeOrientation(const cv::FileNode& node)
{
    rs::RelativeOrientation o;
    o.phi1 = readReal(node["phi1"]);
    o.kappa1 = readReal(node["kappa1"]);
    o.omega2 = readReal(node["omega2"]);
    o.phi2 = readReal(node["phi2"]);
    o.kappa2 = readReal(node["kappa2"]);
    if (!node["m"].empty())
        o.m = readMatx33(node["m"]);
    if (!node["n"].empty())
        o.n = readMatx33(node["n"]);
    if (!node["baseDirection"].empty())
        o.baseDirection = readVec<3>(node["baseDirection"]);
    o.yParallaxRms = readReal(node["yParallaxRms"]);
    o.rmsError = readReal(node["rmsError"]);
    o.candidates = readInt(node["candidates"]);
    o.eigenvectorIndex = readInt(node["eigenvectorIndex"]);
    o.eigenvalue = readReal(node["eigenvalue"]);
    o.rankDeficiency = readInt(node["rankDeficiency"]);
    o.pointsInFront = readInt(node["pointsInFront"]);
    o.approximation = readDoubles(node["approximation"]);
    return o;
}

// ---- writing ------------------------------------------------------------------------------------

//! The key of the next value; none inside a sequence (name empty).
void key(cv::FileStorage& fs, const std::string& name)
{
    if (!name.empty())
        fs << name;
}

//! Mats as !!opencv-matrix; an empty Mat as an empty sequence (cv2 returns None for it).
void writeMat(cv::FileStorage& fs, const std::string& name, const cv::Mat& m)
{
    if (m.empty())
    {
        key(fs, name);
        fs << "["
           << "]";
        return;
    }
    key(fs, name);
    fs << m;
}

void writeDoubles(cv::FileStorage& fs, const std::string& name, const std::vector<double>& v)
{
    key(fs, name);
    fs << "[";
    for (double x : v)
        fs << x;
    fs << "]";
}

void writeInts(cv::FileStorage& fs, const std::string& name, const std::vector<int>& v)
{
    key(fs, name);
    fs << "[";
    for (int x : v)
        fs << x;
    fs << "]";
}

template <int m, int n>
void writeMatx(cv::FileStorage& fs, const std::string& name, const cv::Matx<double, m, n>& a)
{
    writeMat(fs, name, cv::Mat(a));
}

void writeExteriorOrientation(cv::FileStorage& fs, const std::string& name,
                              const rs::ExteriorOrientation& eo)
{
    key(fs, name);
    fs << "{";
    writeMatx(fs, "station", eo.station);
    writeMatx(fs, "R", eo.R);
    writeMatx(fs, "pope", eo.pope);
    fs << "n" << eo.n << "fourthPointError" << eo.fourthPointError;
    fs << "conditioning" << eo.conditioning << "approximate" << (eo.approximate ? 1 : 0)
       << "rayError" << eo.rayError;
    fs << "}";
}

void writeRansacReport(cv::FileStorage& fs, const std::string& name, const rs::RansacReport& r)
{
    key(fs, name);
    fs << "{";
    fs << "iterations" << r.iterations << "degenerateSamples" << r.degenerateSamples
       << "modelsScored" << r.modelsScored << "localOptimizations" << r.localOptimizations
       << "inlierCount" << r.inlierCount << "rmsError" << r.rmsError << "success"
       << static_cast<int>(r.success) << "stopReason" << r.stopReason << "minimumSupport"
       << r.minimumSupport;
    fs << "}";
}

void writeRansacParams(cv::FileStorage& fs, const std::string& name, const rs::RansacParams& p)
{
    key(fs, name);
    fs << "{";
    fs << "threshold" << p.threshold << "confidence" << p.confidence << "maxIterations"
       << p.maxIterations << "seed" << static_cast<double>(p.seed) << "score" << p.score
       << "localOptimization" << static_cast<int>(p.localOptimization) << "refine"
       << static_cast<int>(p.refine) << "fourthPointCheck" << static_cast<int>(p.fourthPointCheck);
    fs << "}";
}

void writeRelativeOrientationParams(cv::FileStorage& fs, const std::string& name,
                                    const rs::RelativeOrientationParams& p)
{
    key(fs, name);
    fs << "{";
    fs << "yParallaxThreshold" << p.yParallaxThreshold << "hartleyNormalization"
       << static_cast<int>(p.hartleyNormalization) << "svd" << static_cast<int>(p.svd) << "residual"
       << p.residual << "selection" << p.selection << "refine" << static_cast<int>(p.refine)
       << "maxIterations" << p.maxIterations << "consistencyTolerance" << p.consistencyTolerance;
    fs << "}";
}

void writeRelativeOrientation(cv::FileStorage& fs, const std::string& name,
                              const rs::RelativeOrientation& o)
{
    key(fs, name);
    fs << "{";
    fs << "phi1" << o.phi1 << "kappa1" << o.kappa1 << "omega2" << o.omega2 << "phi2" << o.phi2
       << "kappa2" << o.kappa2;
    writeMatx(fs, "m", o.m);
    writeMatx(fs, "n", o.n);
    writeMatx(fs, "baseDirection", o.baseDirection);
    fs << "yParallaxRms" << o.yParallaxRms << "rmsError" << o.rmsError << "candidates"
       << o.candidates << "eigenvectorIndex" << o.eigenvectorIndex << "eigenvalue" << o.eigenvalue
       << "rankDeficiency" << o.rankDeficiency << "pointsInFront" << o.pointsInFront;
    writeDoubles(fs, "approximation", o.approximation);
    fs << "}";
}

void writeRelativeOrientations(cv::FileStorage& fs, const std::string& name,
                               const std::vector<rs::RelativeOrientation>& v)
{
    key(fs, name);
    fs << "[";
    for (const rs::RelativeOrientation& o : v)
        writeRelativeOrientation(fs, "", o);
    fs << "]";
}

void writeRelativeOrientationReport(cv::FileStorage& fs, const std::string& name,
                                    const rs::RelativeOrientationReport& r)
{
    key(fs, name);
    fs << "{";
    writeDoubles(fs, "eigenvalues", r.eigenvalues);
    fs << "threshold" << r.threshold;
    writeRelativeOrientations(fs, "approximations", r.approximations);
    writeInts(fs, "approximationSolution", r.approximationSolution);
    fs << "}";
}

// ---- the calls ----------------------------------------------------------------------------------

// Runs one public function on the arguments of `c` and writes out0, out1, ... into the open map
// of the case (cv2's tuple order). Every call is made before the first write.
void runCase(const cv::FileNode& c, cv::FileStorage& out)
{
    const std::string f = static_cast<std::string>(c["func"]);
    const cv::FileNode a = c["args"];
    auto M = [&](const char* name) { return readMat(a[name]); };

    if (f == "echo")
    {
        // Round trip of the serialisation itself: every value back as read.
        int k = 0;
        for (const cv::FileNode& v : a["values"])
        {
            const std::string key = "out" + std::to_string(k++);
            if (v.isReal() || v.isInt())
                out << key << static_cast<double>(v);
            else
                writeMat(out, key, readMat(v));
        }
    }
    else if (f == "defaults")
    {
        // default-constructed structs, in the order of test_resection.py's "defaults" case
        writeRansacParams(out, "out0", rs::RansacParams());
        writeRansacReport(out, "out1", rs::RansacReport());
        writeRelativeOrientationParams(out, "out2", rs::RelativeOrientationParams());
        writeRelativeOrientation(out, "out3", rs::RelativeOrientation());
        writeRelativeOrientationReport(out, "out4", rs::RelativeOrientationReport());
        writeExteriorOrientation(out, "out5", rs::ExteriorOrientation());
    }
    else if (f == "spaceResection")
    {
        std::vector<rs::ExteriorOrientation> sol;
        const int n = rs::spaceResection(M("objectPoints"), M("imageCoordinates"),
                                         readReal(a["principalDistance"]), sol);
        out << "out0" << n << "out1"
            << "[";
        for (const rs::ExteriorOrientation& eo : sol)
            writeExteriorOrientation(out, "", eo);
        out << "]";
    }
    else if (f == "solveP3P")
    {
        std::vector<cv::Mat> rvecs, tvecs;
        const int n = rs::solveP3P(M("objectPoints"), M("imagePoints"), M("cameraMatrix"),
                                   M("distCoeffs"), rvecs, tvecs);
        out << "out0" << n;
        out << "out1" << rvecs << "out2" << tvecs;
    }
    else if (f == "popeToRotationMatrix")
    {
        writeMatx(out, "out0", rs::popeToRotationMatrix(readVec<4>(a["pope"])));
    }
    else if (f == "rotationMatrixToPope")
    {
        writeMatx(out, "out0", rs::rotationMatrixToPope(readMatx33(a["R"])));
    }
    else if (f == "exteriorOrientationToRvecTvec")
    {
        cv::Mat rvec, tvec;
        rs::exteriorOrientationToRvecTvec(readExteriorOrientation(a["eo"]), rvec, tvec);
        writeMat(out, "out0", rvec);
        writeMat(out, "out1", tvec);
    }
    else if (f == "exteriorOrientationFromRvecTvec")
    {
        writeExteriorOrientation(out, "out0",
                                 rs::exteriorOrientationFromRvecTvec(M("rvec"), M("tvec")));
    }
    else if (f == "criticalConic")
    {
        writeMatx(out, "out0",
                  rs::criticalConic(readExteriorOrientation(a["first"]),
                                    readExteriorOrientation(a["second"]),
                                    readReal(a["principalDistance"])));
    }
    else if (f == "criticalCurveAngle")
    {
        const double angle = rs::criticalCurveAngle(
            readExteriorOrientation(a["first"]), readExteriorOrientation(a["second"]),
            readPoint2(a["imagePoint"]), readReal(a["principalDistance"]));
        out << "out0" << angle;
    }
    else if (f == "criticalConicPixels")
    {
        writeMatx(out, "out0",
                  rs::criticalConicPixels(M("rvec1"), M("tvec1"), M("rvec2"), M("tvec2"),
                                          M("cameraMatrix")));
    }
    else if (f == "criticalCurveAnglePixels")
    {
        const double angle = rs::criticalCurveAnglePixels(
            M("rvec1"), M("tvec1"), M("rvec2"), M("tvec2"), M("cameraMatrix"), M("distCoeffs"),
            readPoint2(a["imagePoint"]));
        out << "out0" << angle;
    }
    else if (f == "solvePnPRansac" || f == "solvePnPRansacReport")
    {
        cv::Mat rvec, tvec, inliers;
        const rs::RansacParams p = readRansacParams(a["params"]);
        bool ok = false;
        rs::RansacReport report;
        if (f == "solvePnPRansac")
            ok = rs::solvePnPRansac(M("objectPoints"), M("imagePoints"), M("cameraMatrix"),
                                    M("distCoeffs"), rvec, tvec, inliers, p);
        else
            ok = rs::solvePnPRansac(M("objectPoints"), M("imagePoints"), M("cameraMatrix"),
                                    M("distCoeffs"), rvec, tvec, inliers, p, report);
        out << "out0" << static_cast<int>(ok);
        writeMat(out, "out1", rvec);
        writeMat(out, "out2", tvec);
        writeMat(out, "out3", inliers);
        if (f == "solvePnPRansacReport")
            writeRansacReport(out, "out4", report);
    }
    else if (f == "knownPointDistances")
    {
        writeMatx(out, "out0",
                  rs::knownPointDistances(M("knownPoints"), M("imagePoints"), M("cameraMatrix"),
                                          M("distCoeffs"), readInt(a["refine"], 1) != 0));
    }
    else if (f == "intersectTwinP4P")
    {
        cv::Mat points3d, quality, residuals;
        rs::intersectTwinP4P(M("knownPoints"), M("knownPixelsLeft"), M("knownPixelsRight"),
                             M("pixelsLeft"), M("pixelsRight"), M("cameraMatrixLeft"),
                             M("distCoeffsLeft"), M("cameraMatrixRight"), M("distCoeffsRight"),
                             points3d, readInt(a["method"], rs::TWIN_P4P_VIRTUAL_BASIS), quality,
                             residuals, readInt(a["refineDistances"], 1) != 0);
        writeMat(out, "out0", points3d);
        writeMat(out, "out1", quality);
        writeMat(out, "out2", residuals);
    }
    else if (f == "intersectBarycentric")
    {
        cv::Mat points3d, quality, residuals;
        rs::intersectBarycentric(
            M("knownPoints"), M("knownImageLeft"), M("knownImageRight"), M("imageLeft"),
            M("imageRight"), readReal(a["principalDistanceLeft"]),
            readReal(a["principalDistanceRight"]), points3d,
            readInt(a["method"], rs::TWIN_P4P_VIRTUAL_BASIS), quality, residuals,
            M("distancesLeft"), M("distancesRight"), readInt(a["refineDistances"], 1) != 0);
        writeMat(out, "out0", points3d);
        writeMat(out, "out1", quality);
        writeMat(out, "out2", residuals);
    }
    else if (f == "intersectTwinP4PTheodolite")
    {
        cv::Mat points3d, quality, residuals;
        rs::intersectTwinP4PTheodolite(M("knownPoints"), M("knownDirectionsLeft"),
                                       M("knownDirectionsRight"), M("directionsLeft"),
                                       M("directionsRight"), points3d,
                                       readInt(a["method"], rs::TWIN_P4P_VIRTUAL_BASIS), quality,
                                       residuals, readInt(a["refineDistances"], 1) != 0);
        writeMat(out, "out0", points3d);
        writeMat(out, "out1", quality);
        writeMat(out, "out2", residuals);
    }
    else if (f == "barycentricCoordinates")
    {
        cv::Mat lambdas;
        rs::barycentricCoordinates(M("points"), M("tetrahedron"), lambdas);
        writeMat(out, "out0", lambdas);
    }
    else if (f == "relativeOrientation" || f == "relativeOrientationReport")
    {
        std::vector<rs::RelativeOrientation> sol;
        const rs::RelativeOrientationParams p = readRelativeOrientationParams(a["params"]);
        rs::RelativeOrientationReport report;
        int n = 0;
        if (f == "relativeOrientation")
            n = rs::relativeOrientation(M("points1"), M("points2"), M("cameraMatrix1"),
                                        M("distCoeffs1"), M("cameraMatrix2"), M("distCoeffs2"), sol,
                                        p);
        else
            n = rs::relativeOrientation(M("points1"), M("points2"), M("cameraMatrix1"),
                                        M("distCoeffs1"), M("cameraMatrix2"), M("distCoeffs2"), sol,
                                        p, report);
        out << "out0" << n;
        writeRelativeOrientations(out, "out1", sol);
        if (f == "relativeOrientationReport")
            writeRelativeOrientationReport(out, "out2", report);
    }
    else if (f == "relativeOrientationPhotogrammetric")
    {
        std::vector<rs::RelativeOrientation> sol;
        rs::RelativeOrientationReport report;
        const int n = rs::relativeOrientationPhotogrammetric(
            M("imageCoordinates1"), M("imageCoordinates2"), readReal(a["principalDistance"]), sol,
            readRelativeOrientationParams(a["params"]), report);
        out << "out0" << n;
        writeRelativeOrientations(out, "out1", sol);
        writeRelativeOrientationReport(out, "out2", report);
    }
    else if (f == "findRelativeOrientation" || f == "findRelativeOrientationReport")
    {
        cv::Mat R, t, inliers;
        rs::RelativeOrientation o;
        rs::RansacReport report;
        const rs::RansacParams p = readRansacParams(a["params"]);
        const rs::RelativeOrientationParams rp = readRelativeOrientationParams(a["roParams"]);
        bool ok = false;
        if (f == "findRelativeOrientation")
            ok = rs::findRelativeOrientation(M("points1"), M("points2"), M("cameraMatrix1"),
                                             M("distCoeffs1"), M("cameraMatrix2"), M("distCoeffs2"),
                                             R, t, o, inliers, p, rp);
        else
            ok = rs::findRelativeOrientation(M("points1"), M("points2"), M("cameraMatrix1"),
                                             M("distCoeffs1"), M("cameraMatrix2"), M("distCoeffs2"),
                                             R, t, o, inliers, p, rp, report);
        out << "out0" << static_cast<int>(ok);
        writeMat(out, "out1", R);
        writeMat(out, "out2", t);
        writeRelativeOrientation(out, "out3", o);
        writeMat(out, "out4", inliers);
        if (f == "findRelativeOrientationReport")
            writeRansacReport(out, "out5", report);
    }
    else if (f == "relativeOrientationToRt")
    {
        cv::Mat R, t;
        rs::relativeOrientationToRt(readRelativeOrientation(a["orientation"]), R, t);
        writeMat(out, "out0", R);
        writeMat(out, "out1", t);
    }
    else if (f == "relativeOrientationFromRt")
    {
        writeRelativeOrientation(out, "out0", rs::relativeOrientationFromRt(M("R"), M("t")));
    }
    else if (f == "relativeOrientationFromAngles")
    {
        writeRelativeOrientation(
            out, "out0",
            rs::relativeOrientationFromAngles(readReal(a["phi1"]), readReal(a["kappa1"]),
                                              readReal(a["omega2"]), readReal(a["phi2"]),
                                              readReal(a["kappa2"])));
    }
    else
    {
        CV_Error(cv::Error::StsNotImplemented, "cpp_reference: unknown function " + f);
    }
}

int runCalls(const std::string& inPath, const std::string& outPath)
{
    cv::FileStorage in(inPath, cv::FileStorage::READ);
    if (!in.isOpened())
    {
        std::cerr << "cannot read " << inPath << "\n";
        return 2;
    }
    cv::FileStorage out(outPath, cv::FileStorage::WRITE);
    if (!out.isOpened())
    {
        std::cerr << "cannot write " << outPath << "\n";
        return 2;
    }
    out << "results"
        << "[";
    for (const cv::FileNode& c : in["cases"])
    {
        // runCase makes every call before it writes anything, so a throwing call leaves only the
        // error in its entry.
        out << "{"
            << "id" << static_cast<std::string>(c["id"]);
        try
        {
            runCase(c, out);
        }
        catch (const cv::Exception& e)
        {
            out << "error" << std::string(e.what());
        }
        out << "}";
    }
    out << "]";
    return 0;
}

//! The instances perf_p3p times (Family::General), for perf/bench_python.py.
int writeP3PInstances(int count, std::uint64_t seed, const std::string& outPath)
{
    cv::FileStorage out(outPath, cv::FileStorage::WRITE);
    if (!out.isOpened())
    {
        std::cerr << "cannot write " << outPath << "\n";
        return 2;
    }
    out << "seed" << std::to_string(seed) << "instances"
        << "[";
    for (int i = 0; i < count; ++i)
    {
        const resection_test::Instance in =
            resection_test::makeInstance(resection_test::Family::General, seed, i);
        out << "{";
        out << "objectPoints" << cv::Mat(resection_test::objectPointsCv(in)).reshape(1);
        out << "imagePoints" << cv::Mat(resection_test::imagePointsCv(in)).reshape(1);
        out << "cameraMatrix" << cv::Mat(resection_test::cameraMatrixCv(in));
        out << "}";
    }
    out << "]";
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    try
    {
        if (argc == 5 && std::string(argv[1]) == "--p3p-instances")
            return writeP3PInstances(std::atoi(argv[2]), std::strtoull(argv[3], nullptr, 10),
                                     argv[4]);
        if (argc == 3)
            return runCalls(argv[1], argv[2]);
    }
    catch (const std::exception& e)
    {
        std::cerr << "resection_cpp_reference: " << e.what() << "\n";
        return 1;
    }
    std::cerr << "usage: resection_cpp_reference CALLS.yml RESULTS.yml\n"
                 "       resection_cpp_reference --p3p-instances COUNT SEED OUT.yml\n";
    return 2;
}
