// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// resection_block: orients a block of photographs from its image points (cv::resection::orientBlock,
// Hattori & Seki 4.) and writes the approximations; with --adjust it goes on to the
// self-calibrating bundle adjustment (cv::resection::adjustBundle, eq. 36) and writes its report.
// doc/block_io.md has the file schemas.
//
// Usage: resection_block INPUT.yml OUTPUT.yml [--adjust] [--calibrate LIST] [--control-sigma S]
//                        [--loss NAME] [--report FILE] [--colmap DIR] [--seed N] [--reference I,J]
//                        [--quiet]
// Exit codes: 0 every photograph oriented (and, with --adjust, the adjustment converged), 1 some
// photographs not oriented or the adjustment did not converge (the results are written), 2 bad
// usage, a bad input file or an output that cannot be written (message on stderr).
#include <opencv2/core.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "opencv2/resection/block.hpp"
#include "opencv2/resection/block_io.hpp"
#include "opencv2/resection/bundle.hpp"
#include "opencv2/resection/bundle_io.hpp"

namespace rs = cv::resection;

namespace {

constexpr int kExitOk = 0;
constexpr int kExitUnoriented = 1;
constexpr int kExitBad = 2;

const char* const kUsage =
    "Usage: resection_block INPUT.yml OUTPUT.yml [--adjust] [--calibrate LIST]\n"
    "                       [--control-sigma S] [--loss NAME] [--report FILE] [--colmap DIR]\n"
    "                       [--seed N] [--reference I,J] [--quiet]\n"
    "Orients every photograph of a block from its image points, without approximate values\n"
    "(Hattori & Seki: independent models, model connection, space resection, absolute\n"
    "orientation onto >= 3 control points).\n"
    "  INPUT.yml        block file (cv::FileStorage YAML, or JSON for *.json): camera(s), images,\n"
    "                   observations, optional control_points and options (doc/block_io.md)\n"
    "  OUTPUT.yml       result: per image R, centre, angles, route, residuals; points; report\n"
    "  --adjust         then the self-calibrating bundle adjustment from these approximations\n"
    "                   (Brown's model, eq. 36); its report goes to --report\n"
    "  --calibrate LIST interior parameters to estimate: comma-separated of c,x0,y0,K1,K2,K3,P1,\n"
    "                   P2,B1,B2, or paper (c,x0,y0,K1,K2,P1,P2; the default), all, none\n"
    "  --control-sigma S  standard deviation of the control coordinates (object units); 0, the\n"
    "                   default: held fixed\n"
    "  --loss NAME      none (default), huber or cauchy\n"
    "  --report FILE    the adjustment's report (default: OUTPUT with _bundle before the suffix)\n"
    "  --colmap DIR     also write a COLMAP text model (cameras.txt, images.txt, points3D.txt),\n"
    "                   of the adjusted block with --adjust\n"
    "  --seed N         seed of every RANSAC (overrides options.seed)\n"
    "  --reference I,J  image indices (0-based) of the reference model (overrides the file)\n"
    "  --quiet          no progress on stderr\n"
    "  --help           this text\n"
    "Exit codes: 0 all photographs oriented (and adjusted), 1 some not oriented or no\n"
    "            convergence (results written),\n"
    "            2 bad usage, bad input, or an output that cannot be written.\n";

struct Arguments
{
    std::string input, output, colmap, report;
    bool hasSeed = false, hasReference = false, quiet = false, help = false, adjust = false;
    int calibrate = rs::INTERIOR_PAPER, loss = rs::BUNDLE_LOSS_NONE;
    double controlSigma = 0;
    long long seed = 0;
    int reference[2] = {-1, -1};
};

bool parseInteger(const std::string& s, long long& v)
{
    if (s.empty())
        return false;
    char* end = nullptr;
    errno = 0;
    v = std::strtoll(s.c_str(), &end, 10);
    return errno == 0 && end && *end == '\0';
}

bool parsePair(const std::string& s, int* pair)
{
    const size_t comma = s.find(',');
    long long a = 0, b = 0;
    if (comma == std::string::npos || !parseInteger(s.substr(0, comma), a) ||
        !parseInteger(s.substr(comma + 1), b) || a < -1 || b < -1 || a > 1000000000 ||
        b > 1000000000)
        return false;
    pair[0] = static_cast<int>(a);
    pair[1] = static_cast<int>(b);
    return true;
}

// The InteriorParameter bits of a --calibrate list; false for an unknown name.
bool parseCalibrate(const std::string& list, int& bits)
{
    static const char* const names[] = {"c", "x0", "y0", "K1", "K2", "K3", "P1", "P2", "B1", "B2"};
    if (list == "paper" || list == "all" || list == "none")
        return bits = list == "paper" ? rs::INTERIOR_PAPER
                                      : (list == "all" ? rs::INTERIOR_ALL : rs::INTERIOR_NONE),
               true;
    bits = 0;
    size_t start = 0;
    while (start <= list.size())
    {
        const size_t comma = std::min(list.find(',', start), list.size());
        const std::string name = list.substr(start, comma - start);
        int k = 0;
        while (k < 10 && name != names[k])
            ++k;
        if (k == 10)
            return false;
        bits |= 1 << k;  // INTERIOR_C = 1, INTERIOR_X0 = 2, ... in this order (bundle.hpp)
        start = comma + 1;
    }
    return true;
}

bool parseLoss(const std::string& name, int& loss)
{
    const bool known = name == "none" || name == "huber" || name == "cauchy";
    loss = name == "huber" ? rs::BUNDLE_LOSS_HUBER
                           : (name == "cauchy" ? rs::BUNDLE_LOSS_CAUCHY : rs::BUNDLE_LOSS_NONE);
    return known;
}

bool parseNonNegative(const std::string& s, double& v)
{
    char* end = nullptr;
    errno = 0;
    v = std::strtod(s.c_str(), &end);
    return !s.empty() && errno == 0 && end && *end == '\0' && std::isfinite(v) && v >= 0;
}

// An option of the adjustment (--adjust, --calibrate, --control-sigma, --loss, --report): 1 taken,
// 0 not one of them, -1 bad value (message on stderr).
int parseBundleOption(int argc, char** argv, int& i, Arguments& a)
{
    const std::string arg = argv[i];
    if (arg == "--adjust")
        return a.adjust = true, 1;
    if (i + 1 >= argc)
        return 0;
    const std::string value = argv[i + 1];
    bool ok = true;
    if (arg == "--calibrate")
        ok = parseCalibrate(value, a.calibrate);
    else if (arg == "--control-sigma")
        ok = parseNonNegative(value, a.controlSigma);
    else if (arg == "--loss")
        ok = parseLoss(value, a.loss);
    else if (arg == "--report")
        a.report = value;
    else
        return 0;
    ++i;
    if (!ok)
        std::fprintf(stderr, "resection_block: %s %s: %s\n", arg.c_str(), value.c_str(),
                     arg == "--calibrate"       ? "expected c,x0,y0,K1,K2,K3,P1,P2,B1,B2 names, "
                                                  "paper, all or none"
                     : arg == "--control-sigma" ? "expected a number >= 0"
                                                : "expected none, huber or cauchy");
    return ok ? 1 : -1;
}

// false (with a message on stderr) on bad usage.
bool parseArguments(int argc, char** argv, Arguments& a)
{
    std::vector<std::string> positional;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        const bool hasValue = i + 1 < argc;
        const int bundleOption = parseBundleOption(argc, argv, i, a);
        if (bundleOption < 0)
            return false;
        if (bundleOption > 0)
            continue;
        if (arg == "--help" || arg == "-h")
            a.help = true;
        else if (arg == "--quiet" || arg == "-q")
            a.quiet = true;
        else if (arg == "--colmap" && hasValue)
            a.colmap = argv[++i];
        else if (arg == "--seed" && hasValue)
        {
            a.hasSeed = true;
            if (!parseInteger(argv[++i], a.seed))
                return std::fprintf(stderr, "resection_block: --seed %s: not an integer\n",
                                    argv[i]),
                       false;
        }
        else if (arg == "--reference" && hasValue)
        {
            a.hasReference = true;
            if (!parsePair(argv[++i], a.reference))
                return std::fprintf(stderr, "resection_block: --reference %s: expected I,J\n",
                                    argv[i]),
                       false;
        }
        else if (arg.size() > 1 && arg[0] == '-')
            return std::fprintf(stderr, "resection_block: unknown option or missing value: %s\n",
                                arg.c_str()),
                   false;
        else
            positional.push_back(arg);
    }
    if (a.help)
        return true;
    if (positional.size() != 2)
        return std::fprintf(stderr,
                            "resection_block: expected INPUT and OUTPUT, got %d file "
                            "argument(s)\n",
                            static_cast<int>(positional.size())),
               false;
    a.input = positional[0];
    a.output = positional[1];
    return true;
}

void printSummary(const std::vector<rs::BlockImage>& images, int oriented, int points,
                  const rs::BlockReport& r)
{
    std::fprintf(stderr,
                 "resection_block: %d of %d photographs oriented, %d points placed, "
                 "image RMS %.3f px (threshold %.3f px), %.2f s\n",
                 oriented, static_cast<int>(images.size()), points, r.imageRms, r.inlierThreshold,
                 r.seconds);
    if (r.datum == rs::BLOCK_DATUM_CONTROL)
        std::fprintf(stderr, "resection_block: datum: %d control points, scale %.6g, RMS %.6g%s\n",
                     r.controlPoints, r.controlScale, r.controlRms,
                     r.controlReflection ? " (the best fit was a reflection)" : "");
    else
        std::fprintf(stderr, "resection_block: datum: model frame of the reference pair %d, %d\n",
                     r.referencePair[0], r.referencePair[1]);
    for (size_t i = 0; i < images.size(); ++i)
        if (!images[i].oriented)
            std::fprintf(stderr, "resection_block: image %d not oriented: %s\n",
                         static_cast<int>(i), images[i].reason.c_str());
}

// OUTPUT with "_bundle" before its suffix: result.yml -> result_bundle.yml.
std::string defaultReportPath(const std::string& output)
{
    const size_t slash = output.find_last_of('/'), dot = output.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash) || dot == 0)
        return output + "_bundle.yml";
    return output.substr(0, dot) + "_bundle" + output.substr(dot);
}

void printBundleSummary(const std::vector<rs::InteriorOrientation>& calibrated,
                        const rs::BundleReport& r, const std::string& reportPath)
{
    std::fprintf(stderr,
                 "resection_block: bundle adjustment %s after %d iterations (%s, %s datum): "
                 "sigma0 %.3f px, image RMS %.3f px (approximations %.3f px), %.2f s\n",
                 r.converged ? "converged" : "did NOT converge", r.iterations,
                 r.linearSolver.c_str(),
                 r.datum == rs::BUNDLE_DATUM_CONTROL
                     ? "control"
                     : (r.datum == rs::BUNDLE_DATUM_MINIMAL ? "minimal" : "free network"),
                 r.sigma0, r.rmsError, r.initialRmsError, r.seconds);
    for (size_t k = 0; k < calibrated.size(); ++k)
    {
        const rs::InteriorOrientation& io = calibrated[k];
        const rs::InteriorOrientation sd =
            k < r.cameraSigmas.size() ? r.cameraSigmas[k] : rs::InteriorOrientation();
        const char* unit = io.pixelSize == cv::Vec2d(0, 0) ? "px" : "mm";
        std::fprintf(stderr,
                     "resection_block: camera %d: c %.5f +- %.5f, x0 %.5f +- %.5f, y0 %.5f +- "
                     "%.5f %s\n",
                     static_cast<int>(k), io.c, sd.c, io.x0, sd.x0, io.y0, sd.y0, unit);
    }
    for (const std::string& line : r.correlations)
        std::fprintf(stderr, "resection_block: correlation above the limit: %s\n", line.c_str());
    if (!r.precisionsComputed)
        std::fprintf(stderr, "resection_block: no standard deviations: %s\n", r.message.c_str());
    std::fprintf(stderr, "resection_block: %zu outlier(s), %zu weak point(s); report: %s\n",
                 r.outliers.size(), r.weakPoints.size(), reportPath.c_str());
}

// The interior orientations to start from: one per distinct camera of the block, and the camera
// of each photograph.
std::vector<rs::InteriorOrientation> startingCameras(const std::vector<rs::BlockCamera>& cameras,
                                                     std::vector<int>& imageCameras)
{
    std::vector<rs::InteriorOrientation> distinct;
    std::vector<rs::BlockCamera> seen;
    imageCameras.clear();
    for (const rs::BlockCamera& cam : cameras)
    {
        size_t k = 0;
        while (k < seen.size() &&
               !(seen[k].imageSize == cam.imageSize && seen[k].pixelSize == cam.pixelSize &&
                 seen[k].principalDistance == cam.principalDistance &&
                 seen[k].principalPoint == cam.principalPoint))
            ++k;
        if (k == seen.size())
        {
            seen.push_back(cam);
            distinct.push_back(rs::interiorFromBlockCamera(cam));
        }
        imageCameras.push_back(static_cast<int>(k));
    }
    if (cameras.size() == 1)
        imageCameras.clear();  // one camera for all photographs
    return distinct;
}

// The adjustment from orientBlock()'s approximations; returns whether it converged.
bool adjust(const Arguments& a, const cv::Mat& observations,
            const std::vector<rs::BlockCamera>& cameras, const cv::Mat& controlPoints,
            const std::vector<cv::String>& names, const std::vector<rs::BlockImage>& approx,
            const cv::Mat& approxIds, const cv::Mat& approxPoints)
{
    rs::BundleOptions options;
    options.calibrate = a.calibrate;
    options.controlSigma = a.controlSigma;
    options.loss = a.loss;
    const std::vector<rs::InteriorOrientation> start =
        startingCameras(cameras, options.imageCameras);
    std::vector<rs::InteriorOrientation> calibrated;
    std::vector<rs::BundleImage> images;
    cv::Mat ids, points, sigmas;
    rs::BundleReport report;
    rs::adjustBundle(observations, start, controlPoints, approx, approxIds, approxPoints,
                     calibrated, images, ids, points, sigmas, report, options);
    const std::string reportPath = a.report.empty() ? defaultReportPath(a.output) : a.report;
    rs::writeBundleResult(reportPath, names, calibrated, images, ids, points, sigmas, report);
    if (!a.colmap.empty())
        rs::writeBundleColmap(a.colmap, observations, calibrated, names, images, ids, points);
    if (!a.quiet)
        printBundleSummary(calibrated, report, reportPath);
    return report.converged;
}

// The whole run; throws cv::Exception on a bad file or option.
int run(const Arguments& a)
{
    cv::Mat observations, controlPoints;
    std::vector<rs::BlockCamera> cameras;
    std::vector<cv::String> names;
    rs::BlockOptions options;
    rs::readBlock(a.input, observations, cameras, controlPoints, names, options);
    if (a.hasSeed)
        options.seed = static_cast<int64>(a.seed);
    if (a.hasReference)
        options.referencePair = cv::Vec2i(a.reference[0], a.reference[1]);
    options.verbose = !a.quiet;

    std::vector<rs::BlockImage> images;
    cv::Mat pointIds, points, rays;
    rs::BlockReport report;
    const int oriented = rs::orientBlock(observations, cameras, controlPoints, images, pointIds,
                                         points, rays, report, options);
    rs::writeBlockResult(a.output, names, images, pointIds, points, rays, report);
    if (!a.colmap.empty() && !a.adjust)
        rs::writeColmapModel(a.colmap, observations, cameras, names, images, pointIds, points,
                             report.inlierThreshold);
    if (!a.quiet)
        printSummary(images, oriented, pointIds.rows * pointIds.cols, report);
    const bool converged = !a.adjust || adjust(a, observations, cameras, controlPoints, names,
                                               images, pointIds, points);
    return oriented == static_cast<int>(images.size()) && converged ? kExitOk : kExitUnoriented;
}

}  // namespace

int main(int argc, char** argv)
{
    Arguments a;
    if (!parseArguments(argc, argv, a))
    {
        std::fputs(kUsage, stderr);
        return kExitBad;
    }
    if (a.help)
    {
        std::fputs(kUsage, stdout);
        return kExitOk;
    }
    try
    {
        return run(a);
    }
    catch (const cv::Exception& e)
    {
        std::fprintf(stderr, "resection_block: %s\n", e.msg.c_str());
        return kExitBad;
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "resection_block: %s\n", e.what());
        return kExitBad;
    }
}
