// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The block file of the block orientation (block_io.hpp, doc/block_io.md): cameras, images,
// observations, control points and options in and out (cv::FileStorage YAML/JSON).
// Every error names the function, the file (or argument), the key and the offending value.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <locale>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "array_io.hpp"
#include "block_io_detail.hpp"
#include "opencv2/resection/block.hpp"
#include "opencv2/resection/block_io.hpp"
#include "precomp.hpp"

namespace cv {
namespace resection {

namespace blockio {
namespace {

constexpr double kMaxExactInteger = 9007199254740992.0;  // 2^53: doubles hold integers exactly

// ---- images ---------------------------------------------------------------------------------

// `images`: names (strings), or maps {name, camera}; camera indices into `cameras` (-1: none).
std::vector<String> readImages(const FileNode& n, const Ctx& c, int cameraCount,
                               std::vector<int>& cameraOfImage)
{
    if (!n.isSeq() || n.size() == 0)
        c.fail("images", "expected a non-empty sequence of image names, found " + describe(n));
    std::vector<String> names;
    std::map<std::string, int> seen;
    for (int i = 0; i < static_cast<int>(n.size()); ++i)
    {
        const std::string key = sub("images", i);
        const FileNode e = n[i];
        int camera = -1;
        const std::string name =
            e.isMap() ? readString(e["name"], c, sub(key, "name")) : readString(e, c, key);
        if (e.isMap() && !e["camera"].empty())
        {
            camera = readInt(e["camera"], c, sub(key, "camera"));
            if (camera < 0 || camera >= cameraCount)
                c.fail(sub(key, "camera"), format("camera index %d is out of range: there are "
                                                  "%d cameras (0-based)",
                                                  camera, cameraCount));
        }
        if (name.empty())
            c.fail(key, "an image name must not be empty");
        if (!seen.emplace(name, i).second)
            c.fail(key,
                   format("the name \"%s\" is also that of images[%d]", name.c_str(), seen[name]));
        names.push_back(name);
        cameraOfImage.push_back(camera);
    }
    return names;
}

// The cameras of the block: `camera` (one map) or `cameras` (a sequence), one for all or expanded.
std::vector<BlockCamera> readCameras(const FileStorage& fs, const Ctx& c,
                                     std::vector<String>& names)
{
    const FileNode one = fs["camera"], many = fs["cameras"];
    if (one.empty() == many.empty())
        c.fail("camera", one.empty() ? "missing: give `camera` (a map) or `cameras` (a sequence)"
                                     : "both `camera` and `cameras` are given: give one of them");
    std::vector<BlockCamera> list;
    if (!one.empty())
        list.push_back(readCamera(one, c, "camera"));
    else
    {
        if (!many.isSeq() || many.size() == 0)
            c.fail("cameras",
                   "expected a non-empty sequence of camera maps, found " + describe(many));
        for (int k = 0; k < static_cast<int>(many.size()); ++k)
            list.push_back(readCamera(many[k], c, sub("cameras", k)));
    }
    std::vector<int> cameraOfImage;
    names = readImages(fs["images"], c, static_cast<int>(list.size()), cameraOfImage);
    if (list.size() == 1 &&
        std::all_of(cameraOfImage.begin(), cameraOfImage.end(), [](int k) { return k <= 0; }))
        return list;
    std::vector<BlockCamera> perImage;
    for (size_t i = 0; i < names.size(); ++i)
    {
        if (cameraOfImage[i] < 0)
            c.fail(sub("images", static_cast<int>(i)),
                   "with several cameras every image needs its `camera` index: {name: ..., "
                   "camera: k}");
        perImage.push_back(list[cameraOfImage[i]]);
    }
    return perImage;
}

// ---- options --------------------------------------------------------------------------------

const char* const kOptionKeys[] = {"reference_pair",
                                   "order",
                                   "routes",
                                   "min_common_points",
                                   "min_model_points",
                                   "ransac_iterations",
                                   "max_convergence_deg",
                                   "min_intersection_angle_deg",
                                   "inlier_threshold_px",
                                   "seed",
                                   "refinement_rounds",
                                   "angle_order",
                                   "verbose"};

// An int64 seed: an integer, an integral number up to 2^53, or a decimal string (any int64).
int64 readSeed(const FileNode& n, const Ctx& c, const std::string& key)
{
    if (n.isString())
    {
        const std::string s = n;
        std::istringstream in(s);
        in.imbue(std::locale::classic());
        long long v = 0;
        if (!(in >> v) || !in.eof())
            c.fail(key, "\"" + s + "\" is not a decimal 64-bit integer");
        return static_cast<int64>(v);
    }
    const double v = readNumber(n, c, key);
    if (v != std::floor(v) || std::abs(v) > kMaxExactInteger)
        c.fail(key, format("%.17g: an integer is needed (beyond 2^53 write it as a string)", v));
    return static_cast<int64>(v);
}

// BlockOptions::routes: 0 "both", BLOCK_ROUTE_MODEL_CONNECTION, BLOCK_ROUTE_RESECTION.
std::string routesName(int routes) { return routes == 0 ? std::string("both") : routeName(routes); }

int readRoutes(const FileNode& n, const Ctx& c, const std::string& key)
{
    const int routes = n.isString() ? -1 : readInt(n, c, key);
    for (const int r : {0, static_cast<int>(BLOCK_ROUTE_MODEL_CONNECTION),
                        static_cast<int>(BLOCK_ROUTE_RESECTION)})
        if (n.isString() ? static_cast<std::string>(n) == routesName(r) : routes == r)
            return r;
    c.fail(key, describe(n) +
                    " is not a choice of routes (both, model_connection, resection, "
                    "or 0, 2, 3)");
}

void checkImageIndex(int index, int imageCount, const Ctx& c, const std::string& key)
{
    if (index < 0 || index >= imageCount)
        c.fail(key, format("image index %d is out of range: there are %d images (0-based)", index,
                           imageCount));
}

void readOrderOptions(const FileNode& n, const Ctx& c, int imageCount, BlockOptions& o)
{
    if (!n["reference_pair"].empty())
    {
        const std::vector<int> p = readInts(n["reference_pair"], c, "options.reference_pair", 2);
        if (!(p[0] == -1 && p[1] == -1))
        {
            checkImageIndex(p[0], imageCount, c, "options.reference_pair[0]");
            checkImageIndex(p[1], imageCount, c, "options.reference_pair[1]");
            if (p[0] == p[1])
                c.fail("options.reference_pair", format("[%d, %d]: two different images are "
                                                        "needed ([-1, -1]: automatic)",
                                                        p[0], p[1]));
        }
        o.referencePair = Vec2i(p[0], p[1]);
    }
    if (!n["order"].empty())
    {
        o.order = readInts(n["order"], c, "options.order", -1);
        for (size_t i = 0; i < o.order.size(); ++i)
            checkImageIndex(o.order[i], imageCount, c, sub("options.order", static_cast<int>(i)));
    }
}

// The names of the real-valued options in the messages of checkOptionValues(): the keys of the
// file (readBlock) or the BlockOptions fields of the argument (writeBlock).
struct OptionKeys
{
    const char* maxConvergenceDeg;
    const char* minIntersectionAngleDeg;
    const char* inlierThreshold;
};
const OptionKeys kFileOptionKeys{"options.max_convergence_deg",
                                 "options.min_intersection_angle_deg",
                                 "options.inlier_threshold_px"};
const OptionKeys kArgumentOptionKeys{"options.maxConvergenceDeg", "options.minIntersectionAngleDeg",
                                     "options.inlierThreshold"};

// The one check of the options, of readBlock (on what it read) and of writeBlock (so that what it
// writes reads back): every real-valued option finite and at most 1e150 in magnitude (the rules of
// opencv2/resection.hpp). The ranges of orientBlock (e.g. minCommonPoints >= 8) are its own: a
// block file may hold options that orientBlock refuses.
void checkOptionValues(const BlockOptions& o, const Ctx& c, const OptionKeys& keys)
{
    for (const auto& field :
         {std::make_pair(keys.maxConvergenceDeg, o.maxConvergenceDeg),
          std::make_pair(keys.minIntersectionAngleDeg, o.minIntersectionAngleDeg),
          std::make_pair(keys.inlierThreshold, o.inlierThreshold)})
    {
        checkFinite(c, field.first, &field.second, 1);
        if (std::abs(field.second) > detail::kMaxMagnitude)
            c.fail(field.first, format("%.17g: beyond the supported magnitude 1e150 "
                                       "(opencv2/resection.hpp)",
                                       field.second));
    }
}

void readOptions(const FileNode& n, const Ctx& c, int imageCount, BlockOptions& o)
{
    o = BlockOptions();
    if (n.empty())
        return;
    if (!n.isMap())
        c.fail("options", "expected a map, found " + describe(n));
    for (const String& k : n.keys())
        if (std::find_if(std::begin(kOptionKeys), std::end(kOptionKeys),
                         [&](const char* known) { return k == known; }) == std::end(kOptionKeys))
            c.fail("options." + k,
                   "unknown option (known: reference_pair, order, routes, "
                   "min_common_points, min_model_points, ransac_iterations, max_convergence_deg, "
                   "min_intersection_angle_deg, inlier_threshold_px, seed, "
                   "refinement_rounds, angle_order, verbose)");
    readOrderOptions(n, c, imageCount, o);
    if (!n["routes"].empty())
        o.routes = readRoutes(n["routes"], c, "options.routes");
    const auto has = [&](const char* k) { return !n[k].empty(); };
    const auto key = [](const char* k) { return std::string("options.") + k; };
    if (has("min_common_points"))
        o.minCommonPoints = readInt(n["min_common_points"], c, key("min_common_points"));
    if (has("min_model_points"))
        o.minModelPoints = readInt(n["min_model_points"], c, key("min_model_points"));
    if (has("ransac_iterations"))
        o.ransacIterations = readInt(n["ransac_iterations"], c, key("ransac_iterations"));
    if (has("max_convergence_deg"))
        o.maxConvergenceDeg = readNumber(n["max_convergence_deg"], c, key("max_convergence_deg"));
    if (has("min_intersection_angle_deg"))
        o.minIntersectionAngleDeg =
            readNumber(n["min_intersection_angle_deg"], c, key("min_intersection_angle_deg"));
    if (has("inlier_threshold_px"))
        o.inlierThreshold = readNumber(n["inlier_threshold_px"], c, key("inlier_threshold_px"));
    if (has("seed"))
        o.seed = readSeed(n["seed"], c, key("seed"));
    if (has("refinement_rounds"))
        o.refinementRounds = readInt(n["refinement_rounds"], c, key("refinement_rounds"));
    if (has("angle_order"))
        o.angleOrder = readAngleOrder(n["angle_order"], c, key("angle_order"));
    if (has("verbose"))
        o.verbose = readBool(n["verbose"], c, key("verbose"));
    checkOptionValues(o, c, kFileOptionKeys);
}

void writeOptions(FileStorage& fs, const BlockOptions& o)
{
    fs << "options"
       << "{";
    fs << "reference_pair"
       << "[" << o.referencePair[0] << o.referencePair[1] << "]";
    fs << "order"
       << "[";
    for (int i : o.order)
        fs << i;
    fs << "]";
    fs << "routes" << routesName(o.routes);
    fs << "min_common_points" << o.minCommonPoints << "min_model_points" << o.minModelPoints;
    fs << "ransac_iterations" << o.ransacIterations;
    fs << "max_convergence_deg" << o.maxConvergenceDeg;
    fs << "min_intersection_angle_deg" << o.minIntersectionAngleDeg;
    fs << "inlier_threshold_px" << o.inlierThreshold;
    if (o.seed >= std::numeric_limits<int>::min() && o.seed <= std::numeric_limits<int>::max())
        fs << "seed" << static_cast<int>(o.seed);
    else
        fs << "seed" << std::to_string(static_cast<long long>(o.seed));
    fs << "refinement_rounds" << o.refinementRounds;
    fs << "angle_order" << orderName(o.angleOrder);
    fs << "verbose" << static_cast<int>(o.verbose);
    fs << "}";
}

}  // namespace
}  // namespace blockio

// ---- the block file -------------------------------------------------------------------------

void readBlock(const String& filename, Mat& observations, std::vector<BlockCamera>& cameras,
               Mat& controlPoints, std::vector<String>& imageNames, BlockOptions& options)
{
    CV_INSTRUMENT_REGION();
    FileStorage fs;
    blockio::openRead(fs, filename, "readBlock");
    const blockio::Ctx c = blockio::fileCtx("readBlock", filename);
    std::vector<String> names;
    std::vector<BlockCamera> cams = blockio::readCameras(fs, c, names);
    const int imageCount = static_cast<int>(names.size());
    const FileNode on = fs["observations"];
    if (on.empty())
        c.fail("observations",
               "missing: an N x 4 opencv-matrix of rows (image index, point id, "
               "x, y) is needed");
    Mat obs = blockio::readTable(on, c, "observations", "image index, point id, x, y");
    if (obs.rows == 0)
        c.fail("observations", "has no rows");
    blockio::checkObservations(obs, imageCount, c, "observations");
    Mat cp(0, 4, CV_64F);
    if (!fs["control_points"].empty())
    {
        cp = blockio::readTable(fs["control_points"], c, "control_points", "id, X, Y, Z");
        blockio::checkControl(cp, c, "control_points");
    }
    BlockOptions o;
    blockio::readOptions(fs["options"], c, imageCount, o);
    observations = obs;
    cameras = cams;
    controlPoints = cp;
    imageNames = names;
    options = o;
}

void writeBlock(const String& filename, InputArray observations,
                const std::vector<BlockCamera>& cameras, InputArray controlPoints,
                const std::vector<String>& imageNames, const BlockOptions& options)
{
    CV_INSTRUMENT_REGION();
    const blockio::Ctx c{"writeBlock: argument"};
    const int imageCount = static_cast<int>(imageNames.size());
    if (imageCount == 0)
        c.fail("imageNames", "is empty: one name per photograph is needed");
    blockio::checkCameraCount(cameras, imageCount, c);
    blockio::checkNames(imageNames, imageCount, c);
    blockio::checkStorableNames(imageNames, c);
    blockio::checkOptionValues(options, c, blockio::kArgumentOptionKeys);
    const Mat obs = blockio::requiredTable(observations, c, "observations");
    blockio::checkObservations(obs, imageCount, c, "observations");
    const Mat cp = blockio::optionalTable(controlPoints, c, "controlPoints");
    blockio::checkControl(cp, c, "controlPoints");
    std::vector<BlockCamera> distinct;
    const std::vector<int> cameraOf = blockio::distinctCameras(cameras, imageCount, distinct);
    FileStorage fs;
    blockio::openWrite(fs, filename, "writeBlock");
    if (distinct.size() == 1)
    {
        fs << "camera";
        blockio::writeCamera(fs, distinct[0]);
    }
    else
    {
        fs << "cameras"
           << "[";
        for (const BlockCamera& cam : distinct)
            blockio::writeCamera(fs, cam);
        fs << "]";
    }
    fs << "images"
       << "[";
    for (int i = 0; i < imageCount; ++i)
        if (distinct.size() == 1)
            fs << imageNames[i];
        else
            fs << "{"
               << "name" << imageNames[i] << "camera" << cameraOf[i] << "}";
    fs << "]";
    if (cp.rows > 0)
        fs << "control_points" << cp;
    fs << "observations" << obs;
    blockio::writeOptions(fs, options);
}

}  // namespace resection
}  // namespace cv
