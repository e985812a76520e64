// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The files of the bundle adjustment (bundle_io.hpp): the result report read back with
// cv::FileStorage holds every output of adjustBundle() and OpenCV's form of each camera; the COLMAP
// model of the adjusted block parses back to the same cameras, orientations and tracks, with
// reprojection errors at the level of the OpenCV fit; bad arguments are named; and the program
// resection_block --adjust on the synthetic calibration block of Hattori & Seki (Table 2 truth).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "calibration_block.hpp"
#include "opencv2/resection.hpp"
#include "test_files.hpp"

namespace {

// The message of the cv::Exception f throws ("no exception" when it returns); with expectedCode,
// the exception's code is checked too.
std::string thrownMessage(const std::function<void()>& f, int expectedCode = 0)
{
    try
    {
        f();
    }
    catch (const cv::Exception& e)
    {
        if (expectedCode != 0)
        {
            EXPECT_EQ(e.code, expectedCode) << e.msg;
        }
        return e.msg;
    }
    return std::string("no exception");
}

using namespace cv;
using namespace cv::resection;
using resection_test::CalibrationBlock;
using resection_test::slurp;
using resection_test::TempDir;

BlockCamera nominalCamera(const CalibrationBlock& b)
{
    BlockCamera cam;
    cam.imageSize = b.imageSize;
    cam.pixelSize = Vec2d(b.pixelSizeMm, b.pixelSizeMm);
    cam.principalDistance = b.nominalPrincipalDistanceMm;
    return cam;
}

std::vector<String> photoNames(int n)
{
    std::vector<String> names;
    for (int i = 0; i < n; ++i)
        names.push_back(format("photo_%02d.tif", i + 1));
    return names;
}

//! The noise-free Table 2 block, approximated by orientBlock() and adjusted (free network).
struct AdjustedBlock
{
    CalibrationBlock b = resection_test::makeCalibrationBlock(0.0, true, 1);
    std::vector<InteriorOrientation> cal;
    std::vector<BundleImage> images;
    Mat ids, points, sigmas;
    BundleReport report;

    AdjustedBlock()
    {
        std::vector<BlockImage> approx;
        Mat aIds, aPoints, rays;
        BlockReport br;
        BlockOptions bo;
        bo.referencePair = Vec2i(2, 7);
        orientBlock(b.observations, {nominalCamera(b)}, noArray(), approx, aIds, aPoints, rays, br,
                    bo);
        adjustBundle(b.observations, {interiorFromBlockCamera(nominalCamera(b))}, noArray(), approx,
                     aIds, aPoints, cal, images, ids, points, sigmas, report);
    }
};

const AdjustedBlock& adjusted()
{
    static const AdjustedBlock a;  // built once, read only
    return a;
}

void expectInteriorNode(const FileNode& n, const InteriorOrientation& io)
{
    EXPECT_EQ((double)n["c"], io.c);
    EXPECT_EQ((double)n["x0"], io.x0);
    EXPECT_EQ((double)n["y0"], io.y0);
    EXPECT_EQ((double)n["K1"], io.K1);
    EXPECT_EQ((double)n["K2"], io.K2);
    EXPECT_EQ((double)n["K3"], io.K3);
    EXPECT_EQ((double)n["P1"], io.P1);
    EXPECT_EQ((double)n["P2"], io.P2);
    EXPECT_EQ((double)n["B1"], io.B1);
    EXPECT_EQ((double)n["B2"], io.B2);
}

TEST(BundleIo, ResultFileHoldsEveryOutputAndOpenCVsForm)
{
    const AdjustedBlock& a = adjusted();
    ASSERT_TRUE(a.report.converged) << a.report.message;
    TempDir dir;
    for (const char* name : {"bundle.yml", "bundle.json"})
    {
        const std::string path = dir.file(name);
        writeBundleResult(path, photoNames(a.b.images()), a.cal, a.images, a.ids, a.points,
                          a.sigmas, a.report);
        FileStorage fs(path, FileStorage::READ);
        ASSERT_TRUE(fs.isOpened()) << path;
        const FileNode cam = fs["cameras"][0];
        ASSERT_EQ(fs["cameras"].size(), 1u);
        expectInteriorNode(cam, a.cal[0]);
        expectInteriorNode(cam["sigma"], a.report.cameraSigmas[0]);
        Mat K, d, Kf, df;
        const double fitRms = interiorToOpenCV(a.cal[0], K, d);
        cam["camera_matrix"] >> Kf;
        cam["dist_coeffs"] >> df;
        EXPECT_EQ(norm(K, Kf, NORM_INF), 0.0) << name;
        EXPECT_EQ(norm(d, df, NORM_INF), 0.0) << name;
        EXPECT_EQ((double)cam["opencv_fit_rms_px"], fitRms);
        ASSERT_EQ(fs["images"].size(), a.images.size());
        for (int i = 0; i < a.b.images(); ++i)
        {
            const FileNode im = fs["images"][i];
            EXPECT_EQ((std::string)im["name"], photoNames(a.b.images())[i]);
            Mat R;
            im["R"] >> R;
            EXPECT_EQ(norm(R, Mat(a.images[i].R), NORM_INF), 0.0) << i;
            EXPECT_EQ((double)im["rms_px"], a.images[i].rmsError);
            EXPECT_EQ((int)im["observations"], a.images[i].observations);
        }
        Mat table;
        fs["points"] >> table;
        ASSERT_EQ(table.rows, a.points.rows);
        ASSERT_EQ(table.cols, 9);
        for (int k = 0; k < table.rows; ++k)
        {
            for (int j = 0; j < 3; ++j)
            {
                EXPECT_EQ(table.at<double>(k, 1 + j), a.points.at<double>(k, j));
                EXPECT_EQ(table.at<double>(k, 4 + j), a.sigmas.at<double>(k, j));
            }
            EXPECT_EQ(table.at<double>(k, 7), a.report.pointRays[k]);
            EXPECT_EQ(table.at<double>(k, 8), a.report.pointRms[k]);
        }
        const FileNode r = fs["report"];
        EXPECT_EQ((double)r["sigma0_px"], a.report.sigma0);
        EXPECT_EQ((double)r["rms_px"], a.report.rmsError);
        EXPECT_EQ((int)r["iterations"], a.report.iterations);
        EXPECT_EQ((std::string)r["datum"], "free");
        EXPECT_EQ((int)r["redundancy"], a.report.redundancy);
        EXPECT_EQ(r["correlations"].size(), a.report.correlations.size());
    }
}

//! Rotation of a unit quaternion (w, x, y, z).
Matx33d quaternionRotation(double w, double x, double y, double z)
{
    return Matx33d(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                   2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                   2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y));
}

//! The data lines of a COLMAP text file (comments dropped).
std::vector<std::string> dataLines(const std::string& path)
{
    std::istringstream in(slurp(path));
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
        if (!line.empty() && line[0] != '#')
            lines.push_back(line);
    return lines;
}

TEST(BundleIo, ColmapModelOfTheAdjustedBlockParsesBack)
{
    const AdjustedBlock& a = adjusted();
    TempDir dir;
    writeBundleColmap(dir.file("colmap"), a.b.observations, a.cal, photoNames(a.b.images()),
                      a.images, a.ids, a.points);
    Mat K, d;
    const double fitRms = interiorToOpenCV(a.cal[0], K, d);
    const std::vector<std::string> cams = dataLines(dir.file("colmap/cameras.txt"));
    ASSERT_EQ(cams.size(), 1u);
    std::istringstream cam(cams[0]);
    int id = 0, w = 0, h = 0;
    std::string model;
    double p[12] = {};
    cam >> id >> model >> w >> h;
    const bool full = d.at<double>(4) != 0;
    EXPECT_EQ(model, full ? "FULL_OPENCV" : "OPENCV");
    const int nParams = full ? 12 : 8;
    for (int k = 0; k < nParams; ++k)
        cam >> p[k];
    ASSERT_FALSE(cam.fail()) << cams[0];
    EXPECT_EQ(Size(w, h), a.b.imageSize);
    const double expect[12] = {K.at<double>(0, 0), K.at<double>(1, 1), K.at<double>(0, 2),
                               K.at<double>(1, 2), d.at<double>(0),    d.at<double>(1),
                               d.at<double>(2),    d.at<double>(3),    d.at<double>(4)};
    for (int k = 0; k < nParams; ++k)
        EXPECT_NEAR(p[k], expect[k], 1e-14 * std::max(1.0, std::abs(expect[k]))) << k;
    // images.txt: two lines per photograph, the quaternion of R and t = -R C
    const std::vector<std::string> ims = dataLines(dir.file("colmap/images.txt"));
    ASSERT_EQ(ims.size(), 2u * a.images.size());
    for (size_t i = 0; i < a.images.size(); ++i)
    {
        std::istringstream s(ims[2 * i]);
        int imageId = 0;
        double q[4], t[3];
        s >> imageId >> q[0] >> q[1] >> q[2] >> q[3] >> t[0] >> t[1] >> t[2];
        EXPECT_EQ(imageId, static_cast<int>(i) + 1);
        EXPECT_LT(norm(quaternionRotation(q[0], q[1], q[2], q[3]) - a.images[i].R, NORM_INF),
                  1e-12);
        EXPECT_LT(norm(Vec3d(t[0], t[1], t[2]) + a.images[i].R * a.images[i].centre), 1e-9);
    }
    // points3D.txt: every point with its whole track; noise-free, so the error is the OpenCV fit's
    const std::vector<std::string> pts = dataLines(dir.file("colmap/points3D.txt"));
    ASSERT_EQ(static_cast<int>(pts.size()), a.points.rows);
    double worst = 0;
    size_t tracks = 0;
    for (const std::string& line : pts)
    {
        std::istringstream s(line);
        double pid, X, Y, Z, r, g, bl, error;
        s >> pid >> X >> Y >> Z >> r >> g >> bl >> error;
        worst = std::max(worst, error);
        for (int img, idx; s >> img >> idx;)
            ++tracks;
    }
    EXPECT_EQ(static_cast<int>(tracks), a.b.observations.rows);
    std::printf(
        "[ stats    ] COLMAP of the adjusted Table 2 block: OpenCV fit RMS %.2g px, "
        "worst point error %.2g px\n",
        fitRms, worst);
    EXPECT_LT(worst, 10 * fitRms + 1e-9);
}

TEST(BundleIo, BadArgumentsAreNamedWithTheirValue)
{
    const AdjustedBlock& a = adjusted();
    TempDir dir;
    const auto message = [](const std::function<void()>& f) { return thrownMessage(f); };
    std::vector<BundleImage> images = a.images;
    images[3].camera = 2;
    std::string m = message([&] {
        writeBundleResult(dir.file("r.yml"), {}, a.cal, images, a.ids, a.points, a.sigmas,
                          a.report);
    });
    EXPECT_NE(m.find("'images[3].camera'"), std::string::npos) << m;
    EXPECT_NE(m.find("is 2 for 1"), std::string::npos) << m;
    std::vector<InteriorOrientation> cal = a.cal;
    cal[0].c = -1;
    m = message([&] {
        writeBundleColmap(dir.file("c"), a.b.observations, cal, {}, a.images, a.ids, a.points);
    });
    EXPECT_NE(m.find("calibrated[0].c = -1"), std::string::npos) << m;
    std::vector<String> names = photoNames(a.b.images());
    names[1] = "photo 2.tif";
    m = message([&] {
        writeBundleColmap(dir.file("c"), a.b.observations, a.cal, names, a.images, a.ids, a.points);
    });
    EXPECT_NE(m.find("white space"), std::string::npos) << m;
    m = message([&] {
        writeBundleResult(dir.file("r.yml"), {}, a.cal, a.images, a.ids, a.points.rowRange(0, 5),
                          a.sigmas, a.report);
    });
    EXPECT_NE(m.find("'points'"), std::string::npos) << m;
}

// A NaN or infinite report field (or image value) is refused, naming the field, and no file is
// written: the bundle result file holds finite numbers only.
TEST(BundleIo, NonFiniteReportFieldsAreRefusedByName)
{
    const AdjustedBlock& a = adjusted();
    TempDir dir;
    const std::string path = dir.file("r.yml");
    const auto message = [&](const std::vector<BundleImage>& images, const BundleReport& r) {
        std::remove(path.c_str());
        try
        {
            writeBundleResult(path, {}, a.cal, images, a.ids, a.points, a.sigmas, r);
        }
        catch (const cv::Exception& e)
        {
            EXPECT_EQ(e.code, cv::Error::StsBadArg) << e.msg;
            EXPECT_TRUE(slurp(path).empty()) << "a file was written";
            return e.msg;
        }
        return std::string("no exception");
    };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    struct Case
    {
        const char* key;
        void (*spoil)(BundleReport&, double);
        double value;
    };
    const std::vector<Case> cases = {
        {"'report.sigma0'", [](BundleReport& r, double v) { r.sigma0 = v; }, nan},
        {"'report.rmsError'", [](BundleReport& r, double v) { r.rmsError = v; }, inf},
        {"'report.initialRmsError'", [](BundleReport& r, double v) { r.initialRmsError = v; },
         -inf},
        {"'report.controlRms'", [](BundleReport& r, double v) { r.controlRms = v; }, nan},
        {"'report.seconds'", [](BundleReport& r, double v) { r.seconds = v; }, nan},
        {"'report.pointRms'", [](BundleReport& r, double v) { r.pointRms.back() = v; }, nan},
        {"'report.cameraSigmas[0].K1'",
         [](BundleReport& r, double v) {
             r.cameraSigmas.resize(1);
             r.cameraSigmas[0].K1 = v;
         },
         inf},
    };
    ASSERT_FALSE(a.report.pointRms.empty());
    for (const Case& c : cases)
    {
        SCOPED_TRACE(c.key);
        BundleReport r = a.report;
        c.spoil(r, c.value);
        const std::string m = message(a.images, r);
        EXPECT_NE(m.find(c.key), std::string::npos) << m;
        EXPECT_NE(m.find(format("%g", c.value)), std::string::npos) << m;
    }
    std::vector<BundleImage> images = a.images;
    images[4].centreSigma[1] = nan;
    std::string m = message(images, a.report);
    EXPECT_NE(m.find("'images[4].centreSigma'"), std::string::npos) << m;
    images = a.images;
    images[2].R(0, 0) = inf;
    m = message(images, a.report);
    EXPECT_NE(m.find("'images[2].R'"), std::string::npos) << m;
    EXPECT_NE(m.find("image_2"), std::string::npos) << m;
}

// cv::FileStorage would write XML to a .xml name: refused, as by the writers of block_io.hpp.
TEST(BundleIo, XmlFileNamesAreRefusedByName)
{
    const AdjustedBlock& a = adjusted();
    TempDir dir;
    for (const char* name : {"r.xml", "r.xml.gz"})
    {
        const std::string path = dir.file(name);
        try
        {
            writeBundleResult(path, {}, a.cal, a.images, a.ids, a.points, a.sigmas, a.report);
            ADD_FAILURE() << "no exception for " << name;
        }
        catch (const cv::Exception& e)
        {
            EXPECT_EQ(e.code, cv::Error::StsBadArg) << e.msg;
            EXPECT_NE(e.msg.find("'filename'"), std::string::npos) << e.msg;
            EXPECT_NE(e.msg.find(".xml is not supported"), std::string::npos) << e.msg;
        }
        EXPECT_TRUE(slurp(path).empty()) << "a file was written: " << name;
    }
}

// The writers' checks of block_io.hpp: an observation beyond the supported magnitude 1e150 is
// refused naming the row and the column (fuzz writeBundleColmap call 790); a name that begins and
// ends with the same quote character, which cv::FileStorage does not read back as written, is
// refused by writeBundleResult, naming the index and the name (the COLMAP model holds it); one name
// for one photograph too few is a mismatch (fuzz writeBundleColmap call 630: for one photograph
// n - 1 names are none, which is valid).
TEST(BundleIo, RangeOfObservationsNamesInQuotesAndNameCounts)
{
    const AdjustedBlock& a = adjusted();
    TempDir dir;
    const auto message = [](const std::function<void()>& f) {
        return thrownMessage(f, cv::Error::StsBadArg);
    };
    Mat obs = a.b.observations.clone();
    obs.at<double>(7, 3) = -1e300;
    std::string m = message(
        [&] { writeBundleColmap(dir.file("c"), obs, a.cal, {}, a.images, a.ids, a.points); });
    EXPECT_NE(m.find("'observations'"), std::string::npos) << m;
    EXPECT_NE(m.find("row 7, column 3 (y)"), std::string::npos) << m;
    EXPECT_NE(m.find("e+300"), std::string::npos) << m;
    std::vector<String> names = photoNames(a.b.images());
    names[4] = "\"photo_05.tif\"";
    const std::string path = dir.file("q.json");
    m = message([&] {
        writeBundleResult(path, names, a.cal, a.images, a.ids, a.points, a.sigmas, a.report);
    });
    EXPECT_NE(m.find("'imageNames[4]'"), std::string::npos) << m;
    EXPECT_NE(m.find("\"\"photo_05.tif\"\""), std::string::npos) << m;
    EXPECT_TRUE(slurp(path).empty()) << "a file was written";
    EXPECT_EQ(message([&] {
                  writeBundleColmap(dir.file("q"), a.b.observations, a.cal, names, a.images, a.ids,
                                    a.points);
              }),
              "no exception");
    names.pop_back();
    m = message([&] {
        writeBundleColmap(dir.file("n"), a.b.observations, a.cal, names, a.images, a.ids, a.points);
    });
    EXPECT_NE(m.find("'imageNames'"), std::string::npos) << m;
}

TEST(BundleCli, AdjustSyntheticBlockEndToEnd)
{
#ifndef RESECTION_BLOCK_APP
    GTEST_SKIP() << "resection_block not built (RESECTION_BUILD_APPS=OFF)";
#else
    const CalibrationBlock b = resection_test::makeCalibrationBlock(0.0, true, 1);
    TempDir dir;
    const std::string in = dir.file("block.yml"), out = dir.file("result.yml");
    BlockOptions bo;
    bo.referencePair = Vec2i(2, 7);
    writeBlock(in, b.observations, {nominalCamera(b)}, noArray(), photoNames(b.images()), bo);
    const std::string log = dir.file("log");
    ASSERT_EQ(resection_test::runBlockApp(
                  "'" + in + "' '" + out + "' --adjust --colmap '" + dir.file("colmap") + "'", log),
              0)
        << slurp(log);
    EXPECT_NE(slurp(log).find("bundle adjustment converged"), std::string::npos) << slurp(log);
    FileStorage fs(dir.file("result_bundle.yml"), FileStorage::READ);
    ASSERT_TRUE(fs.isOpened()) << slurp(log);
    const FileNode cam = fs["cameras"][0];
    // noise-free: the Table 2 truth, in the image units of the block (mm)
    EXPECT_NEAR((double)cam["c"], b.c, 1e-7 * b.c);
    EXPECT_NEAR((double)cam["K1"], b.K1, 1e-6 * std::abs(b.K1));
    EXPECT_NEAR((double)cam["P1"], b.P1, 1e-6 * std::abs(b.P1));
    EXPECT_EQ((double)cam["K3"], 0.0);  // not in --calibrate paper (the default)
    EXPECT_LT((double)fs["report"]["sigma0_px"], 1e-6);
    EXPECT_EQ(dataLines(dir.file("colmap/cameras.txt")).size(), 1u);
    EXPECT_EQ(
        resection_test::runBlockApp("'" + in + "' '" + out + "' --adjust --calibrate c,k9", log),
        2);
    EXPECT_NE(slurp(log).find("--calibrate c,k9"), std::string::npos) << slurp(log);
    EXPECT_EQ(resection_test::runBlockApp("'" + in + "' '" + out + "' --adjust --loss l2", log), 2);
    EXPECT_NE(slurp(log).find("--loss l2"), std::string::npos) << slurp(log);
#endif
}

}  // namespace
