// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The shared internals of the block files (block_io_detail.hpp): names, error context, the
// readers and checkers of scalars and tables, the cameras, the file opening.
#include "block_io_detail.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <utility>

#include "array_io.hpp"
#include "precomp.hpp"

namespace cv {
namespace resection {
namespace blockio {

namespace {

// A pixel size and a sensor size / image size that disagree by more than this are an error.
constexpr double kPixelSizeTolerance = 0.01;

}  // namespace

// ---- names ----------------------------------------------------------------------------------

const char* const kRouteNames[] = {"none", "reference", "model_connection", "resection"};
const char* const kDatumNames[] = {"model", "control"};
const char* const kAngleOrderNames[] = {"adaptive", "omega-phi-kappa", "kappa-phi-omega",
                                        "kappa-omega-phi"};  // ANGLE_ORDER_ADAPTIVE = -1 first

std::string routeName(int route)
{
    return route >= 0 && route <= 3 ? kRouteNames[route] : format("route_%d", route);
}

std::string datumName(int datum)
{
    return datum >= 0 && datum <= 1 ? kDatumNames[datum] : format("datum_%d", datum);
}

std::string orderName(int order)
{
    return order >= -1 && order <= 2 ? kAngleOrderNames[order + 1] : format("order_%d", order);
}

// ---- errors ---------------------------------------------------------------------------------

Ctx fileCtx(const char* function, const String& filename)
{
    return Ctx{format("%s: file '%s'", function, filename.c_str())};
}

std::string sub(const std::string& key, const char* child) { return key + "." + child; }
std::string sub(const std::string& key, int index) { return format("%s[%d]", key.c_str(), index); }

// "a string \"abc\"", "the number 3", "a map", ... for the messages.
std::string describe(const FileNode& n)
{
    if (n.empty() || n.isNone())
        return "nothing (the key is missing)";
    if (n.isInt())
        return format("the integer %d", static_cast<int>(n));
    if (n.isReal())
        return format("the number %.17g", static_cast<double>(n));
    if (n.isString())
        return format("the string \"%s\"", static_cast<std::string>(n).c_str());
    if (n.isSeq())
        return format("a sequence of %d element(s)", static_cast<int>(n.size()));
    if (n.isMap())
        return "a map";
    return "a value of unknown type";
}

void checkFinite(const Ctx& c, const std::string& key, const double* v, int count,
                 const std::string& of)
{
    for (int i = 0; i < count; ++i)
        if (!std::isfinite(v[i]))
            c.fail(key, (of.empty() ? std::string() : of + ": ") +
                            (count > 1 ? format("element %d is %g", i, v[i]) : format("%g", v[i])) +
                            ": NaN or Inf is not accepted");
}

void checkFiniteFields(const Ctx& c, std::initializer_list<std::pair<const char*, double>> fields)
{
    for (const auto& field : fields)
        checkFinite(c, field.first, &field.second, 1);
}

void checkFinitePose(const Ctx& c, const std::string& key, const std::string& of, const Matx33d& R,
                     const Vec3d& centre, const Vec3d& angles, double rmsError)
{
    checkFinite(c, sub(key, "R"), R.val, 9, of);
    checkFinite(c, sub(key, "centre"), centre.val, 3, of);
    checkFinite(c, sub(key, "angles"), angles.val, 3, of);
    checkFinite(c, sub(key, "rmsError"), &rmsError, 1, of);
}

// ---- scalar readers -------------------------------------------------------------------------

double readNumber(const FileNode& n, const Ctx& c, const std::string& key)
{
    if (!n.isInt() && !n.isReal())
        c.fail(key, "expected a number, found " + describe(n));
    const double v = static_cast<double>(n);
    if (!std::isfinite(v))
        c.fail(key, format("%g: NaN or Inf is not accepted", v));
    return v;
}

double readPositive(const FileNode& n, const Ctx& c, const std::string& key)
{
    const double v = readNumber(n, c, key);
    if (!(v > 0.0))
        c.fail(key, format("%.17g: a positive value is needed", v));
    return v;
}

int readInt(const FileNode& n, const Ctx& c, const std::string& key)
{
    const double v = readNumber(n, c, key);
    if (v != std::floor(v) || std::abs(v) > std::numeric_limits<int>::max())
        c.fail(key, format("%.17g: an integer (32 bits) is needed", v));
    return static_cast<int>(v);
}

std::string readString(const FileNode& n, const Ctx& c, const std::string& key)
{
    if (!n.isString())
        c.fail(key,
               "expected a string (quote a name that looks like a number), found " + describe(n));
    return static_cast<std::string>(n);
}

// A sequence of exactly `count` numbers (count < 0: any length).
std::vector<double> readNumbers(const FileNode& n, const Ctx& c, const std::string& key, int count)
{
    if (!n.isSeq() || (count >= 0 && static_cast<int>(n.size()) != count))
        c.fail(key, (count >= 0 ? format("expected a sequence of %d numbers, found ", count)
                                : std::string("expected a sequence of numbers, found ")) +
                        describe(n));
    std::vector<double> v;
    for (int i = 0; i < static_cast<int>(n.size()); ++i)
        v.push_back(readNumber(n[i], c, sub(key, i)));
    return v;
}

std::vector<int> readInts(const FileNode& n, const Ctx& c, const std::string& key, int count)
{
    const std::vector<double> v = readNumbers(n, c, key, count);
    std::vector<int> out;
    for (int i = 0; i < static_cast<int>(v.size()); ++i)
        out.push_back(readInt(n[i], c, sub(key, i)));
    return out;
}

// 0/1, or the strings true/false (cv::FileStorage has no boolean type).
bool readBool(const FileNode& n, const Ctx& c, const std::string& key)
{
    if (n.isString())
    {
        const std::string s = n;
        if (s == "true" || s == "false")
            return s == "true";
    }
    else if (n.isInt() && (static_cast<int>(n) == 0 || static_cast<int>(n) == 1))
        return static_cast<int>(n) == 1;
    c.fail(key, "expected 0, 1, true or false, found " + describe(n));
}

// A name of kAngleOrderNames or its AngleOrder value.
int readAngleOrder(const FileNode& n, const Ctx& c, const std::string& key)
{
    if (n.isString())
    {
        const std::string s = n;
        for (int k = -1; k <= 2; ++k)
            if (s == kAngleOrderNames[k + 1])
                return k;
        c.fail(key, "unknown angle order \"" + s +
                        "\" (adaptive, omega-phi-kappa, kappa-phi-omega, kappa-omega-phi)");
    }
    const int v = readInt(n, c, key);
    if (v < -1 || v > 2)
        c.fail(key, format("%d is not an AngleOrder (-1 .. 2, or a name)", v));
    return v;
}

// ---- tables (observations, control points) --------------------------------------------------

// An opencv-matrix map, its header checked against its data before anything is allocated:
// cv::read() allocates rows x cols as the header says (a header of 10^9 rows, or a `cols` that is
// not a number and so reads as INT_MAX, would be allocated as such).
Mat readMatrix(const FileNode& n, const Ctx& c, const std::string& key, const std::string& expected)
{
    if (!n.isMap())
        c.fail(key, "expected " + expected + ", found " + describe(n));
    const FileNode rows = n["rows"], cols = n["cols"], data = n["data"];
    if (!rows.isInt() || !cols.isInt() || !data.isSeq())
        c.fail(key, "expected " + expected + " (integer rows and cols, a data sequence), found " +
                        "rows " + describe(rows) + ", cols " + describe(cols) + ", data " +
                        describe(data));
    const double cells = (double)(int)rows * (double)(int)cols;
    const double held = (double)data.size();  // 1 to 4 channels
    if (!((int)rows >= 0 && (int)cols >= 0 && cells <= held && held <= 4.0 * cells))
        c.fail(key, format("the opencv-matrix header says %d x %d but its data has %.0f values",
                           (int)rows, (int)cols, held));
    Mat m;
    try
    {
        n >> m;
    }
    catch (const cv::Exception& e)
    {
        c.fail(key, "not an opencv-matrix: " + e.msg);
    }
    return m;
}

// An N x 4 table: an opencv-matrix (N x 4 1-channel or N x 1 4-channel, any depth) or a sequence
// of sequences of 4 numbers (hand-written JSON). Returned CV_64F, finite.
Mat readTable(const FileNode& n, const Ctx& c, const std::string& key, const char* columns)
{
    Mat m;
    if (n.isSeq())
    {
        m.create(static_cast<int>(n.size()), 4, CV_64F);
        for (int i = 0; i < m.rows; ++i)
        {
            const std::vector<double> row = readNumbers(n[i], c, sub(key, i), 4);
            std::copy(row.begin(), row.end(), m.ptr<double>(i));
        }
        return m;
    }
    m = readMatrix(n, c, key, std::string("an N x 4 opencv-matrix of rows (") + columns + ")");
    if (m.dims == 2 && m.cols == 1 && m.channels() == 4)
        m = m.reshape(1, m.rows);
    if (m.dims != 2 || m.cols != 4 || m.channels() != 1)
        c.fail(key, format("is %d x %d with %d channel(s): it must be N x 4 (%s)", m.rows, m.cols,
                           m.channels(), columns));
    m.convertTo(m, CV_64F);
    return m;
}

namespace {

// Finite values of magnitude at most 1e150 (the rules of opencv2/resection.hpp), integral ids in
// column `idColumn`; names row, column and value.
void checkTable(const Mat& m, const Ctx& c, const std::string& key, const char* const* colNames,
                int idColumn)
{
    for (int i = 0; i < m.rows; ++i)
        for (int j = 0; j < 4; ++j)
        {
            const double v = m.at<double>(i, j);
            if (!std::isfinite(v))
                c.fail(key, format("row %d, column %d (%s) is %g: every value must be finite", i, j,
                                   colNames[j], v));
            if (std::abs(v) > detail::kMaxMagnitude)
                c.fail(key, format("row %d, column %d (%s) is %.17g: beyond the supported "
                                   "magnitude 1e150 (opencv2/resection.hpp)",
                                   i, j, colNames[j], v));
            const bool integral = j <= idColumn;
            if (integral && (v != std::floor(v) || std::abs(v) > std::numeric_limits<int>::max()))
                c.fail(key, format("row %d, column %d (%s) is %.17g: an integer is needed", i, j,
                                   colNames[j], v));
        }
}

const char* const kObservationColumns[] = {"image index", "point id", "x", "y"};
const char* const kControlColumns[] = {"id", "X", "Y", "Z"};

}  // namespace

// Image indices in [0, imageCount), no (image, point) twice.
void checkObservations(const Mat& obs, int imageCount, const Ctx& c, const std::string& key)
{
    checkTable(obs, c, key, kObservationColumns, 1);
    std::vector<std::pair<std::pair<int, int>, int>> keys(obs.rows);
    for (int i = 0; i < obs.rows; ++i)
    {
        const int image = static_cast<int>(obs.at<double>(i, 0));
        if (image < 0 || image >= imageCount)
            c.fail(key, format("row %d: image index %d is out of range: there are %d images "
                               "(0-based indices)",
                               i, image, imageCount));
        keys[i] = {{image, static_cast<int>(obs.at<double>(i, 1))}, i};
    }
    std::sort(keys.begin(), keys.end());
    for (size_t i = 1; i < keys.size(); ++i)
        if (keys[i].first == keys[i - 1].first)
            c.fail(key, format("rows %d and %d both hold point %d in image %d", keys[i - 1].second,
                               keys[i].second, keys[i].first.second, keys[i].first.first));
}

void checkControl(const Mat& cp, const Ctx& c, const std::string& key)
{
    checkTable(cp, c, key, kControlColumns, 0);
    std::vector<std::pair<int, int>> ids(cp.rows);
    for (int i = 0; i < cp.rows; ++i)
        ids[i] = {static_cast<int>(cp.at<double>(i, 0)), i};
    std::sort(ids.begin(), ids.end());
    for (size_t i = 1; i < ids.size(); ++i)
        if (ids[i].first == ids[i - 1].first)
            c.fail(key, format("rows %d and %d both hold control point %d", ids[i - 1].second,
                               ids[i].second, ids[i].first));
}

// An InputArray table (N x 4 1-channel or N x 1 4-channel, CV_32F/CV_64F) as CV_64F.
Mat optionalTable(InputArray a, const Ctx& c, const char* name)
{
    return a.getMat().empty() ? Mat(0, 4, CV_64F) : requiredTable(a, c, name);
}

Mat requiredTable(InputArray a, const Ctx& c, const char* name)
{
    Mat m = a.getMat();
    if (m.empty())
        c.fail(name, "is empty");
    if (m.depth() != CV_32F && m.depth() != CV_64F)
        c.fail(name, "has type " + typeToString(m.type()) + ": CV_32F or CV_64F is needed");
    if (m.dims == 2 && m.cols == 1 && m.channels() == 4)
        m = m.reshape(1, m.rows);
    if (m.dims != 2 || m.cols != 4 || m.channels() != 1)
        c.fail(name, format("is %d x %d with %d channel(s): it must be N x 4", m.rows, m.cols,
                            m.channels()));
    Mat out;
    m.convertTo(out, CV_64F);
    return out;
}

// ---- cameras --------------------------------------------------------------------------------

namespace {

const char* const kFocalKeysMm[] = {"nominal_focal_length_mm", "principal_distance_mm"};
const char* const kFocalKeysPx[] = {"principal_distance_px", "focal_length_px"};

// The one principal-distance key of a camera map; `inMm` tells its unit.
std::string focalKey(const FileNode& n, const Ctx& c, const std::string& key, bool& inMm)
{
    std::vector<std::string> found;
    for (const char* k : kFocalKeysMm)
        if (!n[k].empty())
            found.push_back(k), inMm = true;
    for (const char* k : kFocalKeysPx)
        if (!n[k].empty())
            found.push_back(k), inMm = false;
    if (found.size() != 1)
        c.fail(key, found.empty()
                        ? std::string("no principal distance: give one of "
                                      "nominal_focal_length_mm, principal_distance_mm (with "
                                      "pixel_size_mm or sensor_size_mm), principal_distance_px, "
                                      "focal_length_px")
                        : "two principal distances (" + found[0] + ", " + found[1] +
                              "): give exactly one");
    return found[0];
}

// The pixel size (mm) of pixel_size_mm, else sensor_size_mm / image_size, else (0, 0).
Vec2d pixelSizeOf(const FileNode& n, const Ctx& c, const std::string& key, const Size& size)
{
    Vec2d pixel(0, 0), fromSensor(0, 0);
    if (!n["pixel_size_mm"].empty())
    {
        const std::string pk = sub(key, "pixel_size_mm");
        readNumbers(n["pixel_size_mm"], c, pk, 2);
        for (int k = 0; k < 2; ++k)
            pixel[k] = readPositive(n["pixel_size_mm"][k], c, sub(pk, k));
    }
    if (!n["sensor_size_mm"].empty())
    {
        const std::string sk = sub(key, "sensor_size_mm");
        readNumbers(n["sensor_size_mm"], c, sk, 2);
        const Vec2d sensor(readPositive(n["sensor_size_mm"][0], c, sub(sk, 0)),
                           readPositive(n["sensor_size_mm"][1], c, sub(sk, 1)));
        if (size.width > 0 && size.height > 0)  // else checkCamera() names the image size
            fromSensor = Vec2d(sensor[0] / size.width, sensor[1] / size.height);
    }
    if (pixel[0] > 0 && fromSensor[0] > 0)
        for (int k = 0; k < 2; ++k)
            if (std::abs(pixel[k] / fromSensor[k] - 1.0) > kPixelSizeTolerance)
                c.fail(sub(key, "pixel_size_mm"),
                       format("pixel size %.9g mm disagrees with sensor_size_mm / image_size = "
                              "%.9g mm by more than 1 %%: give one of them",
                              pixel[k], fromSensor[k]));
    return pixel[0] > 0 ? pixel : fromSensor;
}

}  // namespace

CameraKeys CameraKeys::ofArgument(const std::string& camera)
{
    return {sub(camera, "imageSize"), sub(camera, "pixelSize"), sub(camera, "principalDistance"),
            sub(camera, "principalPoint")};
}

void checkCamera(const BlockCamera& cam, const Ctx& c, const CameraKeys& keys)
{
    if (cam.imageSize.width <= 0 || cam.imageSize.height <= 0)
        c.fail(keys.imageSize, format("[%d, %d]: width and height must be positive",
                                      cam.imageSize.width, cam.imageSize.height));
    const Vec2d& px = cam.pixelSize;
    if (!(px[0] == 0 && px[1] == 0) && !(px[0] > 0 && px[1] > 0 && px[0] <= detail::kMaxMagnitude &&
                                         px[1] <= detail::kMaxMagnitude))
        c.fail(keys.pixelSize, format("[%.17g, %.17g] mm: both positive and at most 1e150 are "
                                      "needed (or [0, 0]: a principal distance in pixels)",
                                      px[0], px[1]));
    const double f = cam.principalDistance;
    if (!(f >= detail::kMinFocal && f <= detail::kMaxMagnitude))
        c.fail(keys.principalDistance,
               format("%.17g: a principal distance in [1e-150, 1e150] is needed", f));
    const Point2d& pp = cam.principalPoint;
    if (pp != kCentreMarker &&
        !(std::abs(pp.x) < kPrincipalPointLimit && std::abs(pp.y) < kPrincipalPointLimit))
        c.fail(keys.principalPoint, format("[%.17g, %.17g]: a pixel position within 1e9 is needed "
                                           "(or [-1, -1]: the image centre)",
                                           pp.x, pp.y));
}

BlockCamera readCamera(const FileNode& n, const Ctx& c, const std::string& key)
{
    if (!n.isMap())
        c.fail(key,
               "expected a camera map (image_size, a principal distance), found " + describe(n));
    const std::string sk = sub(key, "image_size");
    const std::vector<int> size = readInts(n["image_size"], c, sk, 2);
    BlockCamera cam;
    cam.imageSize = Size(size[0], size[1]);
    bool inMm = false;
    const std::string fk = focalKey(n, c, key, inMm);
    cam.principalDistance = readNumber(n[fk], c, sub(key, fk.c_str()));
    cam.pixelSize = inMm ? pixelSizeOf(n, c, key, cam.imageSize) : Vec2d(0, 0);
    const std::string pk = sub(key, "principal_point_px");
    if (!n["principal_point_px"].empty())
    {
        const std::vector<double> pp = readNumbers(n["principal_point_px"], c, pk, 2);
        cam.principalPoint = Point2d(pp[0], pp[1]);
    }
    const char* pixelKey = n["pixel_size_mm"].empty() ? "sensor_size_mm" : "pixel_size_mm";
    checkCamera(cam, c, {sk, sub(key, pixelKey), sub(key, fk.c_str()), pk});
    if (inMm && !(cam.pixelSize[0] > 0))
        c.fail(sub(key, fk.c_str()),
               "a principal distance in mm needs pixel_size_mm or "
               "sensor_size_mm (else give principal_distance_px)");
    return cam;
}

void writeCamera(FileStorage& fs, const BlockCamera& cam)
{
    fs << "{"
       << "image_size"
       << "[" << cam.imageSize.width << cam.imageSize.height << "]";
    if (cam.pixelSize[0] > 0 || cam.pixelSize[1] > 0)
        fs << "pixel_size_mm"
           << "[" << cam.pixelSize[0] << cam.pixelSize[1] << "]"
           << "principal_distance_mm" << cam.principalDistance;
    else
        fs << "principal_distance_px" << cam.principalDistance;
    if (cam.principalPoint != kCentreMarker)
        fs << "principal_point_px"
           << "[" << cam.principalPoint.x << cam.principalPoint.y << "]";
    fs << "}";
}

bool sameCamera(const BlockCamera& a, const BlockCamera& b)
{
    return a.imageSize == b.imageSize && a.pixelSize == b.pixelSize &&
           a.principalDistance == b.principalDistance && a.principalPoint == b.principalPoint;
}

// Indices of the distinct cameras (first appearance) of each photograph, and the distinct ones.
std::vector<int> distinctCameras(const std::vector<BlockCamera>& cameras, int imageCount,
                                 std::vector<BlockCamera>& distinct)
{
    std::vector<int> index(imageCount, 0);
    distinct.clear();
    for (int i = 0; i < imageCount; ++i)
    {
        const BlockCamera& cam = cameras[cameras.size() == 1 ? 0 : i];
        int k = 0;
        while (k < static_cast<int>(distinct.size()) && !sameCamera(distinct[k], cam))
            ++k;
        if (k == static_cast<int>(distinct.size()))
            distinct.push_back(cam);
        index[i] = k;
    }
    if (distinct.empty() && !cameras.empty())
        distinct.push_back(cameras[0]);
    return index;
}

// One camera for all or one each, each one what readBlock accepts (checkCamera), so that a
// written file reads back.
void checkCameraCount(const std::vector<BlockCamera>& cameras, int imageCount, const Ctx& c)
{
    if (cameras.size() != 1 && static_cast<int>(cameras.size()) != imageCount)
        c.fail("cameras", format("%d cameras for %d photographs: give one for all or one each",
                                 static_cast<int>(cameras.size()), imageCount));
    for (size_t k = 0; k < cameras.size(); ++k)
        checkCamera(cameras[k], c, CameraKeys::ofArgument(sub("cameras", static_cast<int>(k))));
}

// ---- files and names ------------------------------------------------------------------------

namespace {

// cv::FileStorage's choice of XML for writing (persistence.cpp of OpenCV 4.6, FORMAT_AUTO): the
// name without its "?parameters" (none when it holds a newline) and without a compression
// suffix ".gz" or ".gz<digit>"; then its last suffix, or the last two when the last is ".gz" (any
// case); XML when that is ".xml" or ".xml.gz", in any case. openWrite() checks the format
// cv::FileStorage chose too.
bool writesXml(const String& filename)
{
    std::string name = filename;
    const size_t query = name.rfind('?');
    if (name.find('\n') == std::string::npos && query != std::string::npos)
        name.erase(query);
    const auto lower = [](std::string s) {
        for (char& ch : s)
            ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        return s;
    };
    size_t dot = name.rfind('.');
    if (dot != std::string::npos && name.compare(dot, 3, ".gz") == 0 &&
        (name.size() == dot + 3 ||
         (name.size() == dot + 4 && std::isdigit(static_cast<unsigned char>(name[dot + 3])))))
        name.erase(dot + 3);  // ".gz<digit>": the digit is the compression level
    dot = name.rfind('.');
    if (dot != std::string::npos && dot > 0 && lower(name.substr(dot)) == ".gz" &&
        name.rfind('.', dot - 1) != std::string::npos)
        dot = name.rfind('.', dot - 1);
    if (dot == std::string::npos)
        return false;
    const std::string suffix = lower(name.substr(dot));
    return suffix == ".xml" || suffix == ".xml.gz";
}

[[noreturn]] void refuseXml(const String& filename, const char* function)
{
    Ctx{format("%s: argument", function)}.fail(
        "filename", format("'%s': .xml is not supported: use .yml, .yaml or .json (optionally "
                           "with .gz); cv::FileStorage would write XML, which the readers do not "
                           "read back",
                           filename.c_str()));
}

}  // namespace

void checkFileName(const String& filename, const char* function)
{
    if (writesXml(filename))
        refuseXml(filename, function);
}

// Opens for reading; a parse error or a missing file is reported with the file name.
void openRead(FileStorage& fs, const String& filename, const char* function)
{
    checkFileName(filename, function);
    try
    {
        fs.open(filename, FileStorage::READ);
    }
    catch (const cv::Exception& e)
    {
        CV_Error(Error::StsParseError,
                 format("%s: file '%s' is not a valid cv::FileStorage YAML/JSON/XML file: %s",
                        function, filename.c_str(), e.msg.c_str()));
    }
    if (!fs.isOpened())
        CV_Error(Error::StsError,
                 format("%s: cannot open the file '%s'", function, filename.c_str()));
    if (fs.getFormat() == FileStorage::FORMAT_XML)
        CV_Error(Error::StsBadArg,
                 format("%s: file '%s' holds XML, which is not supported: YAML or JSON is needed "
                        "(write it as .yml, .yaml or .json)",
                        function, filename.c_str()));
}

void openWrite(FileStorage& fs, const String& filename, const char* function)
{
    checkFileName(filename, function);
    if (!fs.open(filename, FileStorage::WRITE))
        CV_Error(Error::StsError,
                 format("%s: cannot write the file '%s'", function, filename.c_str()));
    if (fs.getFormat() == FileStorage::FORMAT_XML)  // should checkFileName() miss a rule of OpenCV
    {
        fs.release();
        std::remove(filename.c_str());
        refuseXml(filename, function);
    }
}

std::string imageName(const std::vector<String>& names, int i)
{
    return names.empty() ? format("image_%d", i) : names[i];
}

void checkNames(const std::vector<String>& names, int imageCount, const Ctx& c)
{
    if (!names.empty() && static_cast<int>(names.size()) != imageCount)
        c.fail("imageNames",
               format("%d names for %d photographs", static_cast<int>(names.size()), imageCount));
    std::map<std::string, int> seen;
    for (int i = 0; i < static_cast<int>(names.size()); ++i)
    {
        if (names[i].empty())
            c.fail(sub("imageNames", i), "an image name must not be empty");
        if (!seen.emplace(names[i], i).second)
            c.fail(sub("imageNames", i), format("the name \"%s\" is also that of imageNames[%d]",
                                                names[i].c_str(), seen[names[i]]));
    }
}

void checkStorableString(const Ctx& c, const std::string& key, const std::string& s)
{
    if (!s.empty() && (s.front() == '"' || s.front() == '\'') && s.back() == s.front())
        c.fail(key, format("\"%s\": a string that begins and ends with the same quote character "
                           "(\" or ') is not supported: cv::FileStorage writes it unescaped, as "
                           "one already quoted, and does not read it back as written",
                           s.c_str()));
}

void checkStorableNames(const std::vector<String>& names, const Ctx& c)
{
    for (int i = 0; i < static_cast<int>(names.size()); ++i)
        checkStorableString(c, sub("imageNames", i), names[i]);
}

// The outputs of orientBlock() as doubles: ids (N), points (3N), rays (N).
void readPointOutputs(InputArray pointIds, InputArray points, InputArray rays, const Ctx& c,
                      std::vector<double>& ids, std::vector<double>& xyz, std::vector<double>& ray)
{
    const auto column = [&](InputArray a, const char* name, std::vector<double>& out) {
        Mat m = a.getMat();
        if (!m.empty() && !m.isContinuous())
            m = m.clone();
        if (!m.empty() && (m.channels() != 1 || (m.rows != 1 && m.cols != 1)))
            c.fail(name, format("is %d x %d with %d channel(s): a vector is needed", m.rows, m.cols,
                                m.channels()));
        Mat d;
        if (!m.empty())
            m.convertTo(d, CV_64F);
        out.assign(d.ptr<double>(), d.ptr<double>() + d.total());
        for (size_t i = 0; i < out.size(); ++i)
            if (!std::isfinite(out[i]) || out[i] != std::floor(out[i]))
                c.fail(name, format("element %d is %.17g: an integer is needed",
                                    static_cast<int>(i), out[i]));
    };
    column(pointIds, "pointIds", ids);
    xyz = points.empty() ? std::vector<double>() : detail::readPointList(points, 3, "points");
    if (xyz.size() != 3 * ids.size())
        c.fail("points", format("%d points for %d pointIds", static_cast<int>(xyz.size() / 3),
                                static_cast<int>(ids.size())));
    if (!rays.empty())
        column(rays, "rays", ray);
    if (!ray.empty() && ray.size() != ids.size())
        c.fail("rays", format("%d rays for %d pointIds", static_cast<int>(ray.size()),
                              static_cast<int>(ids.size())));
    ray.resize(ids.size(), 0.0);
}

}  // namespace blockio
}  // namespace resection
}  // namespace cv
