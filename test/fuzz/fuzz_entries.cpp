// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
#include "fuzz_entries.hpp"

#include "fuzz_block.hpp"

#include <climits>
#include <cmath>
#include <cstring>
#include <limits>

namespace rfuzz {

using cv::resection::ExteriorOrientation;
using cv::resection::RansacParams;
using cv::resection::RansacReport;

const std::vector<Entry>& entries()
{
    // The order is part of the tape format: append only.
    static const std::vector<Entry> table = {
        {"spaceResection", fuzzSpaceResection},
        {"solveP3P", fuzzSolveP3P},
        {"popeToRotationMatrix", fuzzPopeToRotationMatrix},
        {"rotationMatrixToPope", fuzzRotationMatrixToPope},
        {"exteriorOrientationToRvecTvec", fuzzExteriorOrientationToRvecTvec},
        {"exteriorOrientationFromRvecTvec", fuzzExteriorOrientationFromRvecTvec},
        {"criticalConic", fuzzCriticalConic},
        {"criticalCurveAngle", fuzzCriticalCurveAngle},
        {"criticalConicPixels", fuzzCriticalConicPixels},
        {"criticalCurveAnglePixels", fuzzCriticalCurveAnglePixels},
        {"solvePnPRansac", fuzzSolvePnPRansac},
        {"solvePnPRansac+report", fuzzSolvePnPRansacReport},
        {"relativeOrientation", fuzzRelativeOrientation},
        {"relativeOrientation+report", fuzzRelativeOrientationReport},
        {"relativeOrientationPhotogrammetric", fuzzRelativeOrientationPhotogrammetric},
        {"findRelativeOrientation", fuzzFindRelativeOrientation},
        {"findRelativeOrientation+report", fuzzFindRelativeOrientationReport},
        {"relativeOrientationToRt", fuzzRelativeOrientationToRt},
        {"relativeOrientationFromRt", fuzzRelativeOrientationFromRt},
        {"relativeOrientationFromAngles", fuzzRelativeOrientationFromAngles},
        {"knownPointDistances", fuzzKnownPointDistances},
        {"intersectTwinP4P", fuzzIntersectTwinP4P},
        {"intersectBarycentric", fuzzIntersectBarycentric},
        {"intersectTwinP4PTheodolite", fuzzIntersectTwinP4PTheodolite},
        {"barycentricCoordinates", fuzzBarycentricCoordinates},
        // the block stage (fuzz_block.hpp)
        {"estimateSimilarity3D", fuzzEstimateSimilarity3D},
        {"estimateSimilarity3D+report", fuzzEstimateSimilarity3DReport},
        {"estimateSimilarity3DRansac", fuzzEstimateSimilarity3DRansac},
        {"estimateSimilarity3DRansac+report", fuzzEstimateSimilarity3DRansacReport},
        {"rotationToAngles", fuzzRotationToAngles},
        {"anglesToRotation", fuzzAnglesToRotation},
        {"rotationToAnglesCv", fuzzRotationToAnglesCv},
        {"anglesToRotationCv", fuzzAnglesToRotationCv},
        {"orientBlock", fuzzOrientBlock},
        // the bundle adjustment (fuzz_block.hpp)
        {"interiorToOpenCV", fuzzInteriorToOpenCV},
        {"interiorFromOpenCV", fuzzInteriorFromOpenCV},
        {"adjustBundle", fuzzAdjustBundle},
        {"interiorFromBlockCamera", fuzzInteriorFromBlockCamera},
        // the files of the block and the bundle adjustment (fuzz_block.hpp)
        {"readBlock", fuzzReadBlock},
        {"writeBlock", fuzzWriteBlock},
        {"writeBlockResult", fuzzWriteBlockResult},
        {"readBlockResult", fuzzReadBlockResult},
        {"writeColmapModel", fuzzWriteColmapModel},
        {"writeBundleResult", fuzzWriteBundleResult},
        {"writeBundleColmap", fuzzWriteBundleColmap},
    };
    return table;
}

int entryIndex(const char* name)
{
    const std::vector<Entry>& e = entries();
    for (size_t i = 0; i < e.size(); ++i)
        if (std::strcmp(e[i].name, name) == 0)
            return static_cast<int>(i);
    return -1;
}

int runTape(const uint8_t* data, size_t size, Call& call)
{
    Tape t(data, size);
    call.tape = &t;
    const int entry = t.u8() % static_cast<int>(entries().size());
    t.setLevel(t.u8());
    call.note("level=" + std::to_string(t.level()));
    entries()[entry].run(t, call);
    call.tape = nullptr;
    return entry;
}

int pickCount(Tape& t, const int (&table)[16], int good)
{
    const int v = table[t.choose(16, good)];
    return v >= 0 ? v : t.between(-v, std::min(1000, -3 * v + 10));
}

void classifyCounts(Call& c, const InputArg& a, const InputArg& b, int lo, int hi)
{
    for (const InputArg* x : {&a, &b})
        if (x->count >= 0 && (x->count < lo || x->count > hi))
        {
            c.bad(BAD_COUNT, std::to_string(x->count) + " points");
            break;
        }
    if (a.count >= 0 && b.count >= 0 && a.count != b.count)
        c.bad(BAD_MISMATCH, std::to_string(a.count) + " vs " + std::to_string(b.count));
}

void maybeMismatch(Tape& t, Call& c, std::vector<double>& coords, int dims)
{
    if (t.choose(16, 15) != 15)
        return;
    if (t.pick(2) == 0 && coords.size() >= static_cast<size_t>(dims))
        coords.resize(coords.size() - dims);
    else
        coords.insert(coords.end(), dims, 1.0);
    c.note("size-mismatch");
}

namespace {

void markSlopeValues(Call& c, const std::vector<double>& v, int count, double fx, double fy,
                     double cx, double cy, double skew, const std::string& name)
{
    if (count <= 0 || v.size() < 2 * static_cast<size_t>(count) || !(fx > 0) || !(fy > 0))
        return;
    for (int i = 0; i < count; ++i)
    {
        const double y = (v[2 * i + 1] - cy) / fy, x = (v[2 * i] - cx - skew * y) / fx;
        if ((std::isfinite(x) && std::abs(x) > 10 * kMaxSlope) ||
            (std::isfinite(y) && std::abs(y) > 10 * kMaxSlope))
        {
            c.bad(BAD_RANGE, name + " ray slope " + num(std::max(std::abs(x), std::abs(y))));
            return;
        }
    }
}

}  // namespace

void markSlopes(Call& c, const InputArg& pixels, const InputArg& K, const InputArg& dist,
                const std::string& name)
{
    for (double d : dist.values)
        if (d != 0.0)
            return;
    const std::vector<double>& k = K.values;
    if (k.size() == 9)
        markSlopeValues(c, pixels.values, pixels.count, k[0], k[4], k[2], k[5], k[1], name);
}

void markSlopes(Call& c, const InputArg& coords, double f, const std::string& name)
{
    markSlopeValues(c, coords.values, coords.count, f, f, 0, 0, 0, name);
}

std::vector<double> photoCoords(const Scene& s, int view)
{
    std::vector<double> out;
    for (const cv::Point2d& p : s.px[view])
    {
        out.push_back(p.x);
        out.push_back(-p.y);
    }
    return out;
}

bool isRotation(const double* R, double tol)
{
    const cv::Matx33d M(R);
    const cv::Matx33d E = M * M.t() - cv::Matx33d::eye();
    double err = 0;
    for (double e : E.val)
        err = std::max(err, std::abs(e));
    return err <= tol && cv::determinant(M) > 0;
}

double pickPrincipalDistance(Tape& t, Call& c, const char* name, double& project)
{
    const double f0 = t.uniform(1.0, 5000.0);
    // Invalid, beyond the supported range [1e-150, 1e150], at its limits and inside it.
    static const double special[6] = {0.0,   -1.0,   std::numeric_limits<double>::quiet_NaN(),
                                      1e300, 1e-300, std::numeric_limits<double>::denorm_min()};
    static const double limits[6] = {1e-150, 1e150, 1e-140, 1e140, 1e-100, 1e100};
    const int choice = t.choose(16, 10);
    double f = choice < 10 ? f0 : (choice == 11 ? -f0 : special[choice - 10]);
    if (choice >= 13 && t.pick(2) == 1)
        f = limits[2 * (choice - 13) + t.pick(2)];
    project = std::isfinite(f) && f > 0 ? f : f0;
    c.note(std::string(name) + "=" + num(f));
    if (!std::isfinite(f))
        c.bad(BAD_NONFINITE, name);
    else if (!(f > 0))
        c.bad(BAD_FOCAL, name);
    else if (f < kMinFocal || f > kMaxFocal)
        c.bad(BAD_RANGE, name);
    return f;
}

double pickScale(Tape& t)
{
    static const double scales[16] = {1, 1, 1,     1,      1,     1,      1,     1,
                                      1, 1, 1e140, 1e-140, 1e150, 1e-150, 1e300, 1e-300};
    return scales[t.choose(16, 10)];
}

cv::Matx33d pickRotationMatrix(Tape& t, Call& c, Rng& rng, bool& valid)
{
    const cv::Vec3d axis = cv::normalize(randomRotationVector(rng, 1.0) + cv::Vec3d(0, 0, 1e-3));
    static const char* const names[8] = {"180deg",        "180deg-1e-9", "identity",
                                         "diag(1,-1,-1)", "x(1+1e-7)",   "reflection",
                                         "random matrix", "x1e300"};
    const int choice = t.choose(16, 8);
    valid = choice < 13;
    if (choice < 8)
        return rotationOf(randomRotationVector(rng, 3.14159265358979323846));
    c.note(std::string("R:") + names[choice - 8]);
    switch (choice)
    {
    case 8: return rotationOf(axis * 3.14159265358979323846);
    case 9: return rotationOf(axis * (3.14159265358979323846 - 1e-9));
    case 10: return cv::Matx33d::eye();
    case 11: return cv::Matx33d(1, 0, 0, 0, -1, 0, 0, 0, -1);
    case 12: return rotationOf(axis) * (1 + 1e-7);
    case 13: return rotationOf(axis) * cv::Matx33d(1, 0, 0, 0, 1, 0, 0, 0, -1);
    case 14: {
        cv::Matx33d M;
        for (double& v : M.val)
            v = rng.uniform(-1, 1);
        return M;
    }
    default: return rotationOf(axis) * 1e300;
    }
}

ExteriorOrientation randomExteriorOrientation(Rng& rng)
{
    ExteriorOrientation eo;
    eo.R = rotationOf(randomRotationVector(rng, 3.14159265358979));
    consistentPope(eo);
    eo.station = cv::Vec3d(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10));
    eo.n = 0;
    eo.fourthPointError = -1;
    return eo;
}

void consistentPope(ExteriorOrientation& eo)
{
    try
    {
        eo.pope =
            cv::resection::rotationMatrixToPope(eo.R);  // "R equals popeToRotationMatrix(pope)"
    }
    catch (const cv::Exception&)
    {
        eo.pope = cv::Vec4d(1, 0, 0, 0);
    }
}

std::vector<double> eoValues(const ExteriorOrientation& eo)
{
    std::vector<double> v(eo.station.val, eo.station.val + 3);
    v.insert(v.end(), eo.R.val, eo.R.val + 9);
    v.insert(v.end(), eo.pope.val, eo.pope.val + 4);
    v.push_back(eo.n);
    v.push_back(eo.fourthPointError);
    return v;
}

void setEoValues(ExteriorOrientation& eo, const std::vector<double>& v)
{
    std::copy(v.begin(), v.begin() + 3, eo.station.val);
    std::copy(v.begin() + 3, v.begin() + 12, eo.R.val);
    std::copy(v.begin() + 12, v.begin() + 16, eo.pope.val);
    eo.n = v[16];
    eo.fourthPointError = v[17];
}

SingleView pickSingleView(Tape& t, Call& c, const int (&counts)[16], int good,
                          const std::string& objectName, const std::string& objectTag)
{
    const int n = pickCount(t, counts, good);
    cv::Matx33d Kp;
    const cv::Matx33d K = pickCamera(t, c, "K", Kp);
    std::vector<double> distProject;
    InputArg dist;
    pickDistortion(t, c, "dist", distProject, dist);
    Scene s = makeScene(t, c, n, 1, &Kp, &distProject);
    std::vector<double> obj = s.objectCoords(), img = s.pixelCoords(0);
    injectSpecials(t, c, obj, objectTag);
    injectSpecials(t, c, img, "img");
    maybeMismatch(t, c, img, 2);
    InputArg o = pointsArg(t, c, objectName, obj, 3);
    InputArg im = pointsArg(t, c, "imagePoints", img, 2);
    InputArg k = cameraArg(t, c, "cameraMatrix", K);
    return SingleView{std::move(s),  std::move(obj), std::move(o),
                      std::move(im), std::move(k),   std::move(dist)};
}

void markExteriorOrientation(Call& c, const ExteriorOrientation& eo, const std::string& name)
{
    // Only station and pope are read (opencv2/resection.hpp); pope may have any finite magnitude.
    const std::vector<double> v = eoValues(eo);
    markValues(c, name + ".station", std::vector<double>(v.begin(), v.begin() + 3));
    markPope(c, name + ".pope", std::vector<double>(v.begin() + 12, v.begin() + 16));
}

void checkExteriorOrientation(Call& c, const ExteriorOrientation& eo, const std::string& name,
                              int fourthPoint)
{
    const std::vector<double> v = eoValues(eo);
    if (!c.finite(name + ".station/R/pope/n", v.data(), 17))  // fourthPointError: below
        return;
    const double fpe = eo.fourthPointError;
    if (fourthPoint)
        c.contract(fpe >= 0 && (std::isfinite(fpe) || fpe > 0),
                   name + ".fourthPointError = " + num(fpe) + " (>= 0 or +inf expected)");
    else
        c.contract(fpe == -1, name + ".fourthPointError = " + num(fpe) + " without a fourth point");
    const double norm = cv::norm(eo.pope);
    c.contract(
        std::abs(norm - 1) < 1e-9 && eo.pope[0] >= 0,
        name + ".pope not unit with d >= 0: |pope| = " + num(norm) + " d = " + num(eo.pope[0]));
    c.contract(isRotation(eo.R.val, 1e-9), name + ".R is not a rotation");
}

RansacParams pickRansacParams(Tape& t, Call& c)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const double denorm = std::numeric_limits<double>::denorm_min();
    static const double thresholds[8] = {0.0, 1e300, 1e-300, 0.0, -1.0, nan, inf, denorm};
    static const double confidences[8] = {0.5, 0.0, 1.0, 0.0, denorm, -0.1, nan, 0.99};
    static const int iterations[8] = {INT_MAX, 0, -1, INT_MIN, 1, 100, INT_MAX, 50000};
    RansacParams p;
    const int th = t.choose(16, 8), co = t.choose(16, 8), it = t.choose(16, 8);
    if (th >= 8)
        p.threshold = th == 8 ? t.uniform(0.1, 10.0) : thresholds[th - 8];
    if (co >= 8)
        p.confidence = co == 11 ? std::nextafter(1.0, 0.0) : confidences[co - 8];
    if (it >= 8)
        p.maxIterations = iterations[it - 8];
    p.seed = static_cast<int64_t>(t.u64());
    static const int scores[8] = {0, 0, 0, 0, 1, 1, 2, -1};
    p.score = scores[t.choose(8, 6)];
    const int flags = t.u8();
    p.localOptimization = (flags & 1) ? !p.localOptimization : p.localOptimization;
    p.refine = (flags & 2) ? !p.refine : p.refine;
    p.fourthPointCheck = (flags & 4) ? !p.fourthPointCheck : p.fourthPointCheck;
    c.note("ransac{thr=" + num(p.threshold) + " conf=" + num(p.confidence) +
           " maxIt=" + std::to_string(p.maxIterations) + " score=" + std::to_string(p.score) +
           " lo/refine/4th=" + std::to_string(flags & 7) + "}");
    if (!(p.threshold > 0) || !std::isfinite(p.threshold))
        c.bad(BAD_PARAM, "threshold");
    if (!(p.confidence > 0 && p.confidence < 1))
        c.bad(BAD_PARAM, "confidence");
    if (p.maxIterations <= 0)
        c.bad(BAD_PARAM, "maxIterations");
    if (p.score != 0 && p.score != 1)
        c.bad(BAD_ENUM, "score");
    return p;
}

int checkInliers(Call& c, const std::vector<cv::Mat>& arrays, int n, int minCount)
{
    if (arrays.size() != 1)
        return -1;
    const cv::Mat& m = arrays[0];
    const double* v = m.ptr<double>();
    const int count = static_cast<int>(m.total());
    c.contract(count >= minCount, "only " + std::to_string(count) + " inliers returned");
    for (int i = 0; i < count; ++i)
        if (!(v[i] >= 0 && v[i] < n && (i == 0 || v[i] > v[i - 1])))
        {
            c.find(K_CONTRACT, "inliers not ascending in [0, " + std::to_string(n) + "): [" +
                                   std::to_string(i) + "] = " + num(v[i]));
            break;
        }
    return count;
}

void checkRansacReport(Call& c, const RansacReport& r, bool ok, int inliers)
{
    c.contract(r.success == ok, "report.success differs from the result");
    if (!ok)
        return;
    c.finite("report.rmsError", r.rmsError);
    if (inliers >= 0)
        c.contract(r.inlierCount == inliers, "report.inlierCount " + std::to_string(r.inlierCount) +
                                                 " != inliers " + std::to_string(inliers));
}

}  // namespace rfuzz
