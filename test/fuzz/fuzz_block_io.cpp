// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Generators of block_io.hpp: the writers on the blocks of orientBlock's generator and on oriented
// photographs (hostile arguments, names, files), each checked by reading its file back; the readers
// on files their writer wrote from valid arguments, damaged.
#include <algorithm>
#include <cmath>
#include <set>

#include "fuzz_block.hpp"
#include "fuzz_files.hpp"

namespace rfuzz {

namespace r = cv::resection;

namespace {

const double kPi = 3.14159265358979323846;

//! Marks BAD_MISMATCH for rows writeBlock must refuse: an image index that is not an integer of
//! [0, photos), a point id that is not an int32 integer, an (image, id) pair twice.
void markRows(Call& c, const BlockCase& b, int photos)
{
    std::set<std::pair<double, double>> pairs;
    for (int r = 0; r < b.seenRows; ++r)
    {
        const double* v = &b.seen[4 * static_cast<size_t>(r)];
        if (!(v[0] >= 0 && v[0] < photos && v[0] == std::floor(v[0])) ||
            !(v[1] == std::floor(v[1]) && std::abs(v[1]) <= 2147483647.0) ||
            !pairs.insert({v[0], v[1]}).second)
            return c.bad(BAD_MISMATCH, "row " + std::to_string(r) + " of no photograph");
    }
}

bool sameCamera(const r::BlockCamera& a, const r::BlockCamera& b)
{
    return a.imageSize == b.imageSize && a.pixelSize == b.pixelSize &&
           a.principalDistance == b.principalDistance && a.principalPoint == b.principalPoint;
}

bool sameOptions(const r::BlockOptions& a, const r::BlockOptions& b)
{
    return a.referencePair == b.referencePair && a.order == b.order && a.routes == b.routes &&
           a.minCommonPoints == b.minCommonPoints && a.minModelPoints == b.minModelPoints &&
           a.ransacIterations == b.ransacIterations && a.maxConvergenceDeg == b.maxConvergenceDeg &&
           a.minIntersectionAngleDeg == b.minIntersectionAngleDeg &&
           a.inlierThreshold == b.inlierThreshold && a.seed == b.seed &&
           a.refinementRounds == b.refinementRounds && a.angleOrder == b.angleOrder &&
           a.verbose == b.verbose;
}

//! The values of an array as CV_64F, row by row (none for an empty one).
std::vector<double> matValues(const cv::Mat& m)
{
    if (m.empty())
        return {};
    cv::Mat d;
    m.convertTo(d, CV_64F);
    d = d.clone();
    return std::vector<double>(d.ptr<double>(), d.ptr<double>() + d.total() * d.channels());
}

//! What readBlock returns, checked against its documentation; `expected` (if any) is what
//! writeBlock was given.
struct BlockFile
{
    cv::Mat obs, control;
    std::vector<r::BlockCamera> cameras;
    std::vector<cv::String> names;
    r::BlockOptions options;
};

void checkBlockFile(Call& c, const BlockFile& f)
{
    const int n = static_cast<int>(f.names.size());
    c.contract(n > 0, "readBlock returned no photographs");
    c.contract(f.obs.type() == CV_64F && f.obs.cols == 4 && f.obs.rows > 0,
               "observations are " + std::to_string(f.obs.rows) + "x" + std::to_string(f.obs.cols) +
                   " of type " + std::to_string(f.obs.type()));
    if (f.obs.type() == CV_64F && f.obs.cols == 4)
    {
        std::set<std::pair<double, double>> pairs;
        for (int i = 0; i < f.obs.rows; ++i)
        {
            const double* v = f.obs.ptr<double>(i);
            if (!c.finite("observations row " + std::to_string(i), v, 4))
                break;
            c.contract(v[0] >= 0 && v[0] < n && v[0] == std::floor(v[0]) &&
                           v[1] == std::floor(v[1]) && pairs.insert({v[0], v[1]}).second,
                       "observations row " + std::to_string(i) + ": image " + num(v[0]) + ", id " +
                           num(v[1]));
        }
    }
    c.contract(
        f.cameras.size() == 1 || static_cast<int>(f.cameras.size()) == n,
        std::to_string(f.cameras.size()) + " cameras for " + std::to_string(n) + " photographs");
    for (const r::BlockCamera& k : f.cameras)
        c.contract(std::isfinite(k.principalDistance) && k.principalDistance > 0 &&
                       std::isfinite(k.principalPoint.x) && std::isfinite(k.principalPoint.y),
                   "a camera with principal distance " + num(k.principalDistance));
    c.contract(f.control.empty() || (f.control.cols == 4 && f.control.type() == CV_64F),
               "controlPoints of " + std::to_string(f.control.cols) + " columns");
    if (!f.control.empty())
        c.finite("controlPoints", f.control.ptr<double>(), f.control.total());
}

//! writeBlock's arguments read back unchanged (cameras: the one of each photograph).
void compareBlockFile(Call& c, const BlockFile& f, const BlockCase& b,
                      const std::vector<cv::String>& names)
{
    c.contract(f.names == names, "imageNames differ from those written");
    c.contract(f.obs.type() == CV_64F && matValues(f.obs) == b.seen,
               "observations differ from those written");
    c.contract(matValues(f.control) == matValues(b.control.in().getMat()),
               "controlPoints differ from those written");
    for (size_t i = 0; i < names.size() && !f.cameras.empty(); ++i)
        if (!sameCamera(f.cameras[f.cameras.size() == 1 ? 0 : i],
                        b.cameras[b.cameras.size() == 1 ? 0 : i]))
            return c.find(K_CONTRACT, "the camera of photograph " + std::to_string(i) +
                                          " differs from the one written");
    c.contract(sameOptions(f.options, b.options), "options differ from those written");
}

//! Reads a block file; a cv::Exception is returned as false (with the message noted).
bool readBlockFile(const std::string& file, BlockFile& f, std::string& error)
{
    try
    {
        r::readBlock(file, f.obs, f.cameras, f.control, f.names, f.options);
        return true;
    }
    catch (const cv::Exception& e)
    {
        error = e.err;
        return false;
    }
}

}  // namespace

void fuzzWriteBlock(Tape& t, Call& c)
{
    BlockCase b;
    pickBlock(t, c, b);
    bool plain = false;
    const std::vector<cv::String> names = pickImageNames(t, c, b.images, false, false);
    markStorableNames(c, names);
    const std::string file = pickFileName(t, c, plain);
    markRows(c, b, static_cast<int>(names.size()));
    if (b.cameras.size() != 1 && b.cameras.size() != names.size())
        c.bad(BAD_MISMATCH, "cameras for another number of photographs");
    if (names.empty())
        c.bad(BAD_COUNT, "no image names");
    if (!c.run(
            [&] { r::writeBlock(file, b.obs.in(), b.cameras, b.control.in(), names, b.options); }))
        return;
    c.expectRejected(kBadInputs | BAD_COUNT | BAD_MISMATCH | BAD_NAME);
    if (c.badMask() != 0)
        return;  // the file of knowingly bad arguments is not checked further
    BlockFile f;
    std::string error;
    if (!readBlockFile(file, f, error))
        return c.find(K_CONTRACT, "readBlock refuses what writeBlock wrote: " + error);
    checkBlockFile(c, f);
    compareBlockFile(c, f, b, names);
}

void fuzzReadBlock(Tape& t, Call& c)
{
    // The file: writeBlock of a generated block (its marks are the writer's, not kept here).
    Call writer;
    BlockCase b;
    pickBlock(t, writer, b);
    std::vector<cv::String> names;
    for (int i = 0; i < b.images; ++i)
        names.push_back("IMG_" + std::to_string(i) + ".JPG");
    const ReaderFile file = prepareReaderFile(t, c, writer, "read", [&](const std::string& path) {
        r::writeBlock(path, b.obs.in(), b.cameras, b.control.in(), names, b.options);
    });
    BlockFile f;
    f.obs = cv::Mat(2, 2, CV_8U, cv::Scalar(7));
    f.names = {"junk"};
    if (!c.run([&] { r::readBlock(file.path, f.obs, f.cameras, f.control, f.names, f.options); }))
        return;
    c.contract(file.written, "readBlock returned for a file writeBlock refused to write");
    checkBlockFile(c, f);
    if (file.written && !file.damaged && writer.badMask() == 0)
        compareBlockFile(c, f, b, names);
}

// ---- the result of orientBlock --------------------------------------------------------------

namespace {

//! orientBlock's results for a PhotoScene: images (oriented ones with the truth), report; up to
//! one hostile field. For the result file (`resultFile`) the rays too, and every field is read;
//! the COLMAP writer reads oriented, R and centre only.
struct BlockResult
{
    PhotoScene s;
    std::vector<r::BlockImage> images;
    r::BlockReport report;
};

void pickBlockResult(Tape& t, Call& c, BlockResult& br, bool resultFile)
{
    br.s = pickPhotoScene(t, c);
    if (resultFile)
        pickRays(t, c, br.s);
    Rng rng(t.u32());
    const int n = br.s.images;
    for (int j = 0; j < n; ++j)
    {
        r::BlockImage im;
        im.observations = rng.below(100);
        if (br.s.oriented[j])
        {
            im.oriented = true;
            im.R = br.s.R[j], im.centre = br.s.C[j];
            im.angles =
                cv::Vec3d(rng.uniform(-kPi, kPi), rng.uniform(-1.5, 1.5), rng.uniform(-kPi, kPi));
            im.angleOrder = rng.below(3), im.route = 1 + rng.below(3), im.partner = rng.below(n);
            im.rmsError = rng.uniform(0, 2), im.inliers = rng.below(im.observations + 1);
        }
        else
        {
            im.reason = "not connected to the oriented photographs";
            br.report.unoriented.push_back(j);
        }
        if (im.oriented)
            br.report.order.push_back(j), br.report.connectionRms.push_back(rng.uniform(0, 1));
        br.images.push_back(im);
    }
    r::BlockReport& rep = br.report;
    rep.referencePair = cv::Vec2i(0, std::min(1, n - 1));
    rep.imageRms = rng.uniform(0, 1), rep.inlierThreshold = 2, rep.seconds = rng.uniform(0, 5);
    rep.unplacedPoints = {3, 17};
    const int k = t.choose(12, 6);
    static const char* const what[12] = {"",
                                         "",
                                         "",
                                         "",
                                         "",
                                         "",
                                         "R NaN",
                                         "centre Inf",
                                         "rms NaN",
                                         "reason with a newline and quotes",
                                         "angleOrder 7",
                                         "route 9"};
    if (k >= 6)
        c.note(std::string("images[0]:") + what[k]);
    r::BlockImage& im = br.images[0];
    switch (k)
    {
    case 6: im.R(1, 1) = std::nan(""), c.bad(BAD_NONFINITE, "R NaN"); break;
    case 7: im.centre[2] = HUGE_VAL, c.bad(BAD_NONFINITE, "centre Inf"); break;
    case 8:
        im.rmsError = std::nan("");
        if (resultFile)
            c.bad(BAD_NONFINITE, "rmsError NaN");
        break;
    case 9: im.reason = "line one\n\"two\": 'three' # four"; break;
    case 10: im.angleOrder = 7, c.bad(BAD_ENUM, "angleOrder 7"); break;
    case 11: im.route = 9, c.bad(BAD_ENUM, "route 9"); break;
    default: break;
    }
}

bool sameImage(const r::BlockImage& a, const r::BlockImage& b)
{
    const double dAngles = cv::norm(a.angles - b.angles, cv::NORM_INF);
    return a.oriented == b.oriented && a.R == b.R && a.centre == b.centre && dAngles <= 1e-14 &&
           a.angleOrder == b.angleOrder && a.route == b.route && a.partner == b.partner &&
           a.rmsError == b.rmsError && a.observations == b.observations && a.inliers == b.inliers &&
           a.reason == b.reason;
}

bool sameReport(const r::BlockReport& a, const r::BlockReport& b)
{
    return a.datum == b.datum && a.referencePair == b.referencePair && a.order == b.order &&
           a.connectionRms == b.connectionRms && a.imageRms == b.imageRms &&
           a.inlierThreshold == b.inlierThreshold && a.controlScale == b.controlScale &&
           a.controlRms == b.controlRms && a.controlPoints == b.controlPoints &&
           a.controlReflection == b.controlReflection && a.unoriented == b.unoriented &&
           a.unplacedPoints == b.unplacedPoints && a.seconds == b.seconds;
}

//! The outputs of readBlockResult: documented types and sizes, finite values.
void checkResultOutputs(Call& c, const std::vector<r::BlockImage>& images,
                        const std::vector<cv::Mat>& ids, const std::vector<cv::Mat>& pts,
                        const std::vector<cv::Mat>& rays)
{
    for (size_t i = 0; i < images.size(); ++i)
    {
        const std::string name = "images[" + std::to_string(i) + "]";
        c.finite(name + ".R", images[i].R.val, 9) &&
            c.finite(name + ".centre", images[i].centre.val, 3) &&
            c.finite(name + ".angles", images[i].angles.val, 3) &&
            c.finite(name + ".rmsError", images[i].rmsError);
    }
    if (ids.size() == 1 && pts.size() == 1 && rays.size() == 1)
        c.contract(pts[0].total() == 3 * ids[0].total() && rays[0].total() == ids[0].total(),
                   std::to_string(ids[0].total()) + " ids, " + std::to_string(pts[0].total()) +
                       " point values, " + std::to_string(rays[0].total()) + " rays");
}

//! The result file read back as written (names: "image_<i>" for none).
void compareResult(Call& c, const BlockResult& br, const std::vector<cv::String>& names,
                   const std::vector<cv::String>& readNames,
                   const std::vector<r::BlockImage>& images, const cv::Mat& ids, const cv::Mat& pts,
                   const cv::Mat& rays, const r::BlockReport& report)
{
    std::vector<cv::String> expected = names;
    for (int i = 0; names.empty() && i < br.s.images; ++i)
        expected.push_back("image_" + std::to_string(i));
    c.contract(readNames == expected, "imageNames differ from those written");
    c.contract(images.size() == br.images.size(), "another number of images");
    for (size_t i = 0; i < images.size() && i < br.images.size(); ++i)
        if (!sameImage(images[i], br.images[i]))
            return c.find(K_CONTRACT, "images[" + std::to_string(i) +
                                          "] differs from the one "
                                          "written");
    // no pointIds (then no points, else the writer refused): no points
    const std::vector<double> expectIds =
        br.s.idsArg.holder == InputArg::H_NONE ? std::vector<double>() : br.s.ids;
    c.contract(matValues(ids) == expectIds, "pointIds differ");
    c.contract(matValues(pts) == br.s.pointsArg.values, "points differ");
    const std::vector<double> expectRays = br.s.raysArg.holder == InputArg::H_NONE
                                               ? std::vector<double>(expectIds.size(), 0.0)
                                               : br.s.rays;
    c.contract(matValues(rays) == expectRays, "rays differ");
    c.contract(sameReport(report, br.report), "report differs from the one written");
}

}  // namespace

void fuzzWriteBlockResult(Tape& t, Call& c)
{
    BlockResult br;
    pickBlockResult(t, c, br, true);
    bool plain = false;
    const std::vector<cv::String> names = pickImageNames(t, c, br.s.images, true, true);
    markStorableNames(c, names);
    const std::string file = pickFileName(t, c, plain);
    if (!c.run([&] {
            r::writeBlockResult(file, names, br.images, br.s.idsArg.in(), br.s.pointsArg.in(),
                                br.s.raysArg.in(), br.report);
        }))
        return;
    c.expectRejected(kBadInputs | BAD_MISMATCH | BAD_NAME | BAD_PARAM);
    if (c.badMask() != 0)
        return;
    checkTextFinite(c, "the result file", readText(file));
    std::vector<cv::String> readNames;
    std::vector<r::BlockImage> images;
    cv::Mat ids, pts, rays;
    r::BlockReport report;
    try
    {
        r::readBlockResult(file, readNames, images, ids, pts, rays, report);
    }
    catch (const cv::Exception& e)
    {
        return c.find(K_CONTRACT, "readBlockResult refuses what writeBlockResult wrote: " + e.err);
    }
    compareResult(c, br, names, readNames, images, ids, pts, rays, report);
}

void fuzzReadBlockResult(Tape& t, Call& c)
{
    Call writer;
    BlockResult br;
    pickBlockResult(t, writer, br, true);
    const ReaderFile file = prepareReaderFile(t, c, writer, "result", [&](const std::string& path) {
        r::writeBlockResult(path, {}, br.images, br.s.idsArg.in(), br.s.pointsArg.in(),
                            br.s.raysArg.in(), br.report);
    });
    OutputArg ids(t, c, "pointIds", br.s.points, 1, true), pts(t, c, "points", br.s.points, 3);
    OutputArg rays(t, c, "rays", br.s.points, 1, true);
    std::vector<cv::String> names = {"junk"};
    std::vector<r::BlockImage> images(2);
    r::BlockReport report;
    if (!c.run([&] {
            r::readBlockResult(file.path, names, images, ids.out(), pts.out(), rays.out(), report);
        }))
        return;
    c.contract(file.written,
               "readBlockResult returned for a file writeBlockResult refused to write");
    const std::vector<cv::Mat> vi = ids.check(c, true), vp = pts.check(c, true),
                               vr = rays.check(c, true);
    checkResultOutputs(c, images, vi, vp, vr);
    c.finite("report",
             std::vector<double>{report.imageRms, report.inlierThreshold, report.controlScale,
                                 report.controlRms, report.seconds}
                 .data(),
             5);
    if (file.written && !file.damaged && writer.badMask() == 0)
        c.contract(names.size() == br.images.size() && images.size() == br.images.size(),
                   "another number of photographs than written");
}

// ---- the COLMAP model -------------------------------------------------------------------------

namespace {

//! images.txt names the oriented photographs, and no other.
void checkColmapImages(Call& c, const std::string& dir, const std::vector<cv::String>& names,
                       const std::vector<bool>& oriented)
{
    const std::string text = readText(dir + "/images.txt");
    for (size_t i = 0; i < names.size() && i < oriented.size(); ++i)
        c.contract((text.find(" " + names[i]) != std::string::npos) == oriented[i],
                   "images.txt " + std::string(oriented[i] ? "lacks" : "holds") + " photograph " +
                       std::to_string(i));
}

}  // namespace

void fuzzWriteColmapModel(Tape& t, Call& c)
{
    BlockResult br;
    pickBlockResult(t, c, br, false);
    std::vector<r::BlockCamera> cameras(t.choose(4, 3) == 3 ? br.s.images + 1 : 1);
    for (r::BlockCamera& k : cameras)
        k.imageSize = cv::Size(1000, 800), k.principalDistance = 1000;
    if (cameras.size() > 1)
        c.note("one camera too many"), c.bad(BAD_MISMATCH, "cameras n+1");
    bool plain = false;
    const std::vector<cv::String> names = pickImageNames(t, c, br.s.images, true, true);
    markColmapInputs(c, br.s, names);
    const std::string dir = pickDirectory(t, c, plain);
    const double threshold = pickInlierThreshold(t, c);
    if (!c.run([&] {
            r::writeColmapModel(dir, br.s.obs.in(), cameras, names, br.images, br.s.idsArg.in(),
                                br.s.pointsArg.in(), threshold);
        }))
        return;
    c.expectRejected(kBadInputs | BAD_MISMATCH | BAD_NAME | BAD_PARAM);
    if (c.badMask() != 0)
        return;
    checkColmapFiles(c, dir);
    checkColmapImages(c, dir, names, br.s.oriented);
}

}  // namespace rfuzz
