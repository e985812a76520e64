// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Generators of bundle.hpp: interiorToOpenCV / interiorFromOpenCV on interior orientations and
// OpenCV models from the tape (ordinary cameras, and every field out of its documented range), and
// adjustBundle on small ring blocks with perturbed approximations and their hostile variants
// (camera fields and counts, options, observation edits, approximations, points, control points).
#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fuzz_block.hpp"

namespace rfuzz {

namespace r = cv::resection;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr unsigned kBundleThrows =
    kBadInputs | BAD_PARAM | BAD_ENUM | BAD_COUNT | BAD_MISMATCH | BAD_CAMERA;

//! The values of an interior orientation (for the finiteness check).
std::vector<double> interiorValues(const r::InteriorOrientation& io)
{
    return {io.c, io.x0, io.y0, io.K1, io.K2, io.K3, io.P1, io.P2, io.B1, io.B2};
}

// ---- adjustBundle ---------------------------------------------------------------------------

struct BundleCase
{
    int images = 0, points = 0;
    std::vector<cv::Vec3d> X;
    std::vector<cv::Matx33d> R;
    std::vector<cv::Vec3d> C;
    std::vector<double> rows;  // (image, id, x, y) * n
    std::vector<r::InteriorOrientation> cameras;
    std::vector<r::BlockImage> approx;
    std::vector<double> ids, xyz;
    cv::Mat control;
    r::BundleOptions options;
};

//! A ring of photographs around a point cloud, pinhole projections with 0.3 px noise (or none).
void buildBundleScene(Tape& t, Call& c, BundleCase& b, Rng& rng)
{
    b.images = 4 + t.pick(5);
    b.points = 15 + t.pick(26);
    const bool noisy = t.pick(2) == 1;
    for (int i = 0; i < b.points; ++i)
        b.X.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const cv::Matx33d K(1000, 0, 500, 0, 1000, 400, 0, 0, 1);
    for (int j = 0; j < b.images; ++j)
    {
        const double a = 2 * 3.14159265358979 * j / b.images;
        const cv::Vec3d C(5 * std::cos(a), 5 * std::sin(a), rng.uniform(0.5, 1.5));
        b.R.push_back(lookAtOrigin(C, rng.uniform(-0.3, 0.3)));
        b.C.push_back(C);
        std::vector<cv::Point2d> px;
        cv::projectPoints(b.X, rotationVectorOf(b.R[j]), -(b.R[j] * C), K, cv::noArray(), px);
        for (int i = 0; i < b.points; ++i)
        {
            const double n = noisy ? 0.3 : 0.0;
            b.rows.insert(b.rows.end(), {double(j), double(i + 1), px[i].x + n * rng.uniform(-1, 1),
                                         px[i].y + n * rng.uniform(-1, 1)});
        }
    }
    c.note("bundle{" + std::to_string(b.images) + " photos, " + std::to_string(b.points) +
           " points" + (noisy ? ", 0.3 px" : "") + "}");
}

//! Approximations: the truth perturbed (0.01 rad, 0.05 and 0.02 object units); hostile variants.
void pickApproximations(Tape& t, Call& c, BundleCase& b, Rng& rng)
{
    for (int j = 0; j < b.images; ++j)
    {
        r::BlockImage im;
        im.oriented = true;
        im.R = rotationOf(randomRotationVector(rng, 0.01)) * b.R[j];
        im.centre = b.C[j] + cv::Vec3d(rng.uniform(-1, 1), rng.uniform(-1, 1), 0) * 0.05;
        b.approx.push_back(im);
    }
    for (int i = 0; i < b.points; ++i)
    {
        b.ids.push_back(i + 1);
        for (int k = 0; k < 3; ++k)
            b.xyz.push_back(b.X[i][k] + 0.02 * rng.uniform(-1, 1));
    }
    const int choice = t.choose(16, 10);
    c.note("approximations:" + std::to_string(choice));
    switch (choice)
    {
    case 10:
        b.approx.pop_back(), c.bad(BAD_PARAM, "an image index beyond the approximations");
        break;
    case 11: b.approx.clear(), c.bad(BAD_COUNT, "no approximations"); break;
    case 12: b.approx[0].oriented = false; break;  // valid: the photograph stays out
    case 13: b.approx[1].R(0, 0) = kNaN; break;    // valid: not a rotation, stays out
    case 14: b.xyz[4] = kNaN, c.bad(BAD_NONFINITE, "point approximation NaN"); break;
    case 15: b.xyz.resize(b.xyz.size() - 3), c.bad(BAD_MISMATCH, "points vs pointIds"); break;
    default: break;
    }
}

//! Options: the default and valid variants; hostile: one field out of its range.
void pickBundleOptions(Tape& t, Call& c, BundleCase& b)
{
    r::BundleOptions& o = b.options;
    const int choice = t.choose(24, 12);
    c.note("options:" + std::to_string(choice));
    switch (choice)
    {
    case 1: o.calibrate = r::INTERIOR_PAPER; break;
    case 2: o.calibrate = r::INTERIOR_ALL; break;
    case 3: o.loss = r::BUNDLE_LOSS_HUBER; break;
    case 4: o.loss = r::BUNDLE_LOSS_CAUCHY, o.lossScale = 1; break;
    case 5: o.linearSolver = r::BUNDLE_SOLVER_DENSE_SCHUR; break;
    case 6: o.linearSolver = r::BUNDLE_SOLVER_SPARSE_SCHUR, o.threads = 2; break;
    case 7: o.datum = r::BUNDLE_DATUM_MINIMAL; break;
    case 8: o.precisions = false, o.maxIterations = 3; break;
    case 9: o.angleOrder = r::ANGLE_ORDER_KAPPA_PHI_OMEGA, o.minRays = 3; break;
    case 10: o.imageCameras.assign(b.images, 0); break;
    case 11: o.calibrate = r::INTERIOR_NONE; break;
    case 12: o.calibrate = -1, c.bad(BAD_PARAM, "calibrate -1"); break;
    case 13: o.calibrate = 1 << 12, c.bad(BAD_PARAM, "calibrate 1 << 12"); break;
    case 14: o.datum = 7, c.bad(BAD_PARAM, "datum 7"); break;
    case 15: o.imageSigma = 0, c.bad(BAD_PARAM, "imageSigma 0"); break;
    case 16: o.loss = 9, c.bad(BAD_PARAM, "loss 9"); break;
    case 17: o.lossScale = kNaN, c.bad(BAD_NONFINITE, "lossScale NaN"); break;
    case 18: o.minRays = 1, c.bad(BAD_PARAM, "minRays 1"); break;
    case 19: o.maxIterations = 0, c.bad(BAD_PARAM, "maxIterations 0"); break;
    case 20: o.threads = 0, c.bad(BAD_PARAM, "threads 0"); break;
    case 21: o.correlationLimit = 2, c.bad(BAD_PARAM, "correlationLimit 2"); break;
    case 22: o.angleOrder = 5, c.bad(BAD_PARAM, "angleOrder 5"); break;
    default:
        if (choice == 23)
            o.imageCameras.assign(b.images, 3), c.bad(BAD_PARAM, "imageCameras 3");
        break;
    }
}

//! Cameras: one for all (mostly) or one per photograph; hostile: none, two for many.
void pickBundleCameras(Tape& t, Call& c, BundleCase& b)
{
    const int choice = t.choose(8, 6);
    const r::InteriorOrientation io = pickInterior(t, c, "camera");
    if (b.options.imageCameras.empty() && choice == 5)
        b.cameras.assign(b.images, io);
    else if (choice == 6)
        c.bad(BAD_COUNT, "no cameras");
    else if (choice == 7 && b.options.imageCameras.empty())
        b.cameras.assign(2, io), c.bad(BAD_COUNT, "2 cameras for more photographs");
    else
        b.cameras.assign(1, io);
}

//! Observation edits (hostile) and control points (none, 4 true ones; hostile NaN).
void pickRowsAndControl(Tape& t, Call& c, BundleCase& b)
{
    const int edit = t.choose(8, 5);
    c.note("rows:" + std::to_string(edit));
    if (edit == 5)
        b.rows[2] = kNaN, c.bad(BAD_NONFINITE, "observation NaN");
    if (edit == 6)
        b.rows[0] = b.images + 5, c.bad(BAD_PARAM, "image index beyond the approximations");
    if (edit == 7)
        b.rows.insert(b.rows.end(), b.rows.begin(), b.rows.begin() + 4),
            c.bad(BAD_PARAM, "duplicate observation");
    const int control = t.choose(4, 3);
    c.note("control:" + std::to_string(control));
    if (control == 0)
        return;
    b.control = cv::Mat(4, 4, CV_64F);
    for (int k = 0; k < 4; ++k)
    {
        const int p = k * (b.points - 1) / 3;
        b.control.at<double>(k, 0) = p + 1;
        for (int j = 0; j < 3; ++j)
            b.control.at<double>(k, 1 + j) = b.X[p][j];
    }
    if (control == 3)
        b.control.at<double>(1, 2) = kNaN, c.bad(BAD_NONFINITE, "control NaN");
}

void checkBundleOutputs(Call& c, const BundleCase& b, double sigma0,
                        const std::vector<r::InteriorOrientation>& cal,
                        const std::vector<r::BundleImage>& images, const cv::Mat& ids,
                        const cv::Mat& X, const cv::Mat& S, const r::BundleReport& rep)
{
    c.finite("sigma0", sigma0);
    c.contract(sigma0 == rep.sigma0 && sigma0 >= 0, "sigma0 is report.sigma0 and >= 0");
    c.contract(cal.size() == b.cameras.size(), "one calibrated camera per camera");
    for (const r::InteriorOrientation& io : cal)
    {
        const std::vector<double> v = interiorValues(io);
        c.finite("calibrated", v.data(), v.size());
    }
    c.contract(images.size() == b.approx.size(), "one BundleImage per approximation");
    for (const r::BundleImage& im : images)
    {
        if (!im.adjusted)
            continue;
        c.contract(isRotation(im.R.val, 1e-9), "BundleImage.R is a rotation");
        c.finite("centre", im.centre.val, 3);
        c.finite("angles", im.angles.val, 3);
        c.finite("anglesSigma", im.anglesSigma.val, 3);
        c.finite("centreSigma", im.centreSigma.val, 3);
    }
    c.contract(ids.total() == static_cast<size_t>(X.rows) && X.rows == S.rows,
               "ids, points and sigmas of the same length");
    for (int k = 0; k + 1 < static_cast<int>(ids.total()); ++k)
        c.contract(ids.at<int>(k) < ids.at<int>(k + 1), "adjustedPointIds ascending");
    if (!X.empty())
        c.finite("adjustedPoints", X.ptr<double>(), X.total());
    if (!S.empty())
        c.finite("pointSigmas", S.ptr<double>(), S.total());
    c.finite("rmsError", rep.rmsError);
}

}  // namespace

r::InteriorOrientation pickInterior(Tape& t, Call& c, const char* name)
{
    r::InteriorOrientation io;
    io.imageSize = cv::Size(1000, 800);
    const bool mm = t.pick(2) == 1;
    io.pixelSize = mm ? cv::Vec2d(0.005, 0.005) : cv::Vec2d(0, 0);
    io.c = mm ? 5.0 : 1000.0;
    const double s = 0.5 * std::hypot(1000.0, 800.0) * (mm ? 0.005 : 1.0), eps = 0.02;
    io.x0 = 0.01 * s, io.y0 = -0.02 * s;
    io.K1 = eps / (s * s), io.K2 = -0.3 * eps / std::pow(s, 4), io.P1 = 1e-3 / s;
    const int field = t.choose(20, 10);
    static const char* const names[20] = {
        "",     "",         "",           "",       "",         "",         "",
        "",     "",         "",           "c=0",    "c=NaN",    "c=-1",     "c=1e300",
        "px<0", "size 0x0", "K1=1e10/s2", "B1=0.7", "x0=1e300", "px=1e-300"};
    c.note(std::string(name) + "{" + (mm ? "mm" : "px") + (field >= 10 ? " " : "") + names[field] +
           "}");
    switch (field)
    {
    case 10: io.c = 0, c.bad(BAD_PARAM, "c = 0"); break;
    case 11: io.c = kNaN, c.bad(BAD_NONFINITE, "c NaN"); break;
    case 12: io.c = -1, c.bad(BAD_PARAM, "c < 0"); break;
    case 13: io.c = 1e300, c.bad(BAD_PARAM, "c = 1e300"); break;
    case 14: io.pixelSize = cv::Vec2d(-0.005, 0.005), c.bad(BAD_PARAM, "pixelSize < 0"); break;
    case 15: io.imageSize = cv::Size(0, 0), c.bad(BAD_PARAM, "imageSize 0"); break;
    case 16: io.K1 = 1e10 / (s * s), c.bad(BAD_PARAM, "K1 out of range"); break;
    case 17: io.B1 = 0.7, c.bad(BAD_PARAM, "B1 = 0.7"); break;
    case 18: io.x0 = 1e300, c.bad(BAD_PARAM, "x0 = 1e300"); break;
    case 19: io.pixelSize = cv::Vec2d(1e-300, 1e-300), c.bad(BAD_PARAM, "pixelSize 1e-300"); break;
    default: break;
    }
    return io;
}

void fuzzInteriorToOpenCV(Tape& t, Call& c)
{
    const r::InteriorOrientation io = pickInterior(t, c, "io");
    cv::Mat K, d;
    double rms = -7;
    if (!c.run([&] { rms = r::interiorToOpenCV(io, K, d); }))
        return;
    c.expectRejected(kBundleThrows);
    c.finite("rms", rms);
    c.contract(K.rows == 3 && K.cols == 3 && K.type() == CV_64F, "cameraMatrix 3x3 CV_64F");
    c.contract(d.total() == 5 && d.type() == CV_64F, "distCoeffs 1x5 CV_64F");
    if (K.total() == 9)
        c.finite("cameraMatrix", K.ptr<double>(), 9);
    if (d.total() == 5)
        c.finite("distCoeffs", d.ptr<double>(), 5);
}

void fuzzInteriorFromBlockCamera(Tape& t, Call& c)
{
    r::BlockCamera cam;
    cam.imageSize = cv::Size(1000, 800);
    cam.principalDistance = 1000;
    const int choice = t.choose(12, 6);
    c.note("blockCamera:" + std::to_string(choice));
    switch (choice)
    {
    case 1: cam.pixelSize = cv::Vec2d(0.005, 0.005), cam.principalDistance = 5; break;
    case 2: cam.principalPoint = cv::Point2d(512.5, 390.25); break;
    case 3: cam.pixelSize = cv::Vec2d(0.005, 0.0051), cam.principalDistance = 5; break;
    case 6: cam.principalDistance = 0, c.bad(BAD_PARAM, "principalDistance 0"); break;
    case 7: cam.principalDistance = kNaN, c.bad(BAD_NONFINITE, "principalDistance NaN"); break;
    case 8: cam.imageSize = cv::Size(-3, 800), c.bad(BAD_PARAM, "imageSize -3x800"); break;
    case 9: cam.pixelSize = cv::Vec2d(-1, 0.005), c.bad(BAD_PARAM, "pixelSize < 0"); break;
    case 10: cam.principalPoint = cv::Point2d(1e300, 0), c.bad(BAD_PARAM, "pp 1e300"); break;
    case 11: cam.principalDistance = 1e300, c.bad(BAD_PARAM, "principalDistance 1e300"); break;
    default: break;
    }
    r::InteriorOrientation io;
    if (!c.run([&] { io = r::interiorFromBlockCamera(cam); }))
        return;
    c.expectRejected(kBundleThrows);
    const std::vector<double> v = interiorValues(io);
    c.finite("io", v.data(), v.size());
    c.contract(io.c == cam.principalDistance && io.K1 == 0 && io.P1 == 0,
               "c is the principal distance, no distortion");
}

void fuzzInteriorFromOpenCV(Tape& t, Call& c)
{
    Rng rng(t.u32());
    const double f = rng.uniform(300, 3000);
    cv::Mat K = (cv::Mat_<double>(3, 3) << f, 0, 500, 0, f * rng.uniform(0.99, 1.01), 400, 0, 0, 1);
    cv::Mat d = (cv::Mat_<double>(1, 5) << rng.uniform(-0.3, 0.3), rng.uniform(-0.1, 0.1),
                 1e-3 * rng.uniform(-1, 1), 1e-3 * rng.uniform(-1, 1), 0);
    cv::Size size(1000, 800);
    cv::Vec2d pixel = t.pick(2) ? cv::Vec2d(0.005, 0.005) : cv::Vec2d(0, 0);
    const int choice = t.choose(16, 9);
    c.note("opencv{f " + num(f) + ", " + std::to_string(choice) + "}");
    switch (choice)
    {
    case 9: K.at<double>(0, 0) = 0, c.bad(BAD_CAMERA, "fx 0"); break;
    case 10: K.at<double>(1, 2) = kNaN, c.bad(BAD_NONFINITE, "cy NaN"); break;
    case 11: K = cv::Mat::eye(2, 2, CV_64F), c.bad(BAD_CAMERA, "2x2 camera matrix"); break;
    case 12: d = d.colRange(0, 3).clone(), c.bad(BAD_DIST, "3 coefficients"); break;
    case 13: d.at<double>(1) = kNaN, c.bad(BAD_NONFINITE, "k2 NaN"); break;
    case 14: size = cv::Size(0, 800), c.bad(BAD_PARAM, "imageSize 0"); break;
    case 15: pixel = cv::Vec2d(-1, 0.005), c.bad(BAD_PARAM, "pixelSize < 0"); break;
    default:
        if (choice >= 6)
            d = cv::Mat();  // valid: no distortion
        break;
    }
    r::InteriorOrientation io;
    double rms = -7;
    if (!c.run([&] { rms = r::interiorFromOpenCV(K, d, size, pixel, io); }))
        return;
    c.expectRejected(kBundleThrows);
    c.finite("rms", rms);
    const std::vector<double> v = interiorValues(io);
    c.finite("io", v.data(), v.size());
}

void fuzzAdjustBundle(Tape& t, Call& c)
{
    BundleCase b;
    Rng rng(t.u32());
    buildBundleScene(t, c, b, rng);
    pickApproximations(t, c, b, rng);
    pickBundleOptions(t, c, b);
    pickBundleCameras(t, c, b);
    pickRowsAndControl(t, c, b);
    const cv::Mat obs = cv::Mat(b.rows, true).reshape(1, static_cast<int>(b.rows.size() / 4));
    const cv::Mat ids(b.ids, true), X = cv::Mat(b.xyz, true).reshape(1, (int)b.xyz.size() / 3);
    std::vector<r::InteriorOrientation> cal;
    std::vector<r::BundleImage> images;
    cv::Mat outIds, outX, outS;
    r::BundleReport rep;
    double sigma0 = -7;
    if (!c.run([&] {
            sigma0 = r::adjustBundle(obs, b.cameras, b.control, b.approx, ids, X, cal, images,
                                     outIds, outX, outS, rep, b.options);
        }))
        return;
    c.expectRejected(kBundleThrows);
    checkBundleOutputs(c, b, sigma0, cal, images, outIds, outX, outS, rep);
}

}  // namespace rfuzz
