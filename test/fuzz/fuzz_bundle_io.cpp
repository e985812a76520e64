// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Generators of bundle_io.hpp: writeBundleResult and writeBundleColmap on adjusted photographs of a
// PhotoScene with interior orientations from the tape (hostile fields, counts, names, files); after
// a normal return the files exist and hold no NaN or infinity.
#include <cmath>

#include "fuzz_block.hpp"
#include "fuzz_files.hpp"

namespace rfuzz {

namespace r = cv::resection;

namespace {

const unsigned kBundleIoThrows = kBadInputs | BAD_COUNT | BAD_MISMATCH | BAD_NAME | BAD_PARAM;

//! The outputs of adjustBundle for a PhotoScene: calibrated cameras, images, sigmas, report.
struct BundleResult
{
    PhotoScene s;
    std::vector<r::InteriorOrientation> calibrated;
    std::vector<r::BundleImage> images;
    InputArg sigmas;
    r::BundleReport report;
};

//! One camera for all (most) or one each; hostile: none, an image on a camera that is not there.
void pickCalibrated(Tape& t, Call& c, BundleResult& b)
{
    const int k = t.choose(6, 4);
    const int count = k == 4 ? 0 : (k == 3 ? b.s.images : 1);
    for (int i = 0; i < count; ++i)
        b.calibrated.push_back(
            pickInterior(t, c, ("calibrated[" + std::to_string(i) + "]").c_str()));
    if (count == 0)
        c.bad(BAD_COUNT, "no calibrated camera");
    Rng rng(t.u32());
    for (int j = 0; j < b.s.images; ++j)
    {
        r::BundleImage im;
        im.adjusted = b.s.oriented[j];
        im.camera = count > 1 ? j : 0;
        if (im.adjusted)
        {
            im.R = b.s.R[j], im.centre = b.s.C[j], im.angleOrder = rng.below(3);
            im.angles = cv::Vec3d(rng.uniform(-3, 3), rng.uniform(-1.5, 1.5), rng.uniform(-3, 3));
            im.anglesSigma = cv::Vec3d(1e-4, 2e-4, 3e-4),
            im.centreSigma = cv::Vec3d(1e-3, 1e-3, 2e-3);
            im.rmsError = rng.uniform(0, 1), im.observations = rng.below(200);
            im.outliers = rng.below(im.observations + 1);
        }
        b.images.push_back(im);
    }
    if (k == 5)
        b.images[0].camera = count, b.images[0].adjusted = true,
        c.bad(BAD_MISMATCH, "images[0].camera beyond the cameras");
}

void pickBundleReport(Tape& t, Call& c, BundleResult& b)
{
    r::BundleReport& rep = b.report;
    rep.converged = true, rep.message = "CONVERGENCE", rep.iterations = 7;
    rep.linearSolver = "DENSE_SCHUR", rep.sigma0 = 0.4, rep.rmsError = 0.35;
    rep.initialRmsError = 12.5, rep.observations = static_cast<int>(b.s.rows.size() / 4);
    rep.unknowns = 6 * b.s.images + 3 * b.s.points, rep.redundancy = 2 * rep.observations;
    rep.pointRays.assign(b.s.points, 2), rep.pointRms.assign(b.s.points, 0.3);
    rep.precisionsComputed = true, rep.seconds = 0.25;
    const int k = t.choose(8, 5);
    static const char* const what[8] = {
        "", "", "", "", "", "sigma0 NaN", "pointRays n+1", "cameraSigmas n+1"};
    if (k >= 5)
        c.note(std::string("report:") + what[k]);
    if (k == 5)
        rep.sigma0 = std::nan(""), c.bad(BAD_NONFINITE, "report.sigma0 NaN");
    if (k == 6)
        rep.pointRays.push_back(2), c.bad(BAD_MISMATCH, "report.pointRays n+1");
    if (k == 7)
        rep.cameraSigmas.resize(b.calibrated.size() + 1), c.bad(BAD_MISMATCH, "cameraSigmas n+1");
    std::vector<double> sigmas(3 * static_cast<size_t>(b.s.points), 1e-3);
    if (t.choose(4, 3) == 3)
        b.sigmas = noneArg(), c.note("pointSigmas{none}");
    else
        b.sigmas = pointsArg(t, c, "pointSigmas", sigmas, 3);
    if (b.sigmas.count > 0 && b.sigmas.count != b.s.points)
        c.bad(BAD_MISMATCH, "pointSigmas for another number of points");
}

//! The photographs and cameras; the report and the point sigmas only for writeBundleResult.
void pickBundleResult(Tape& t, Call& c, BundleResult& b, bool withReport)
{
    b.s = pickPhotoScene(t, c);
    pickCalibrated(t, c, b);
    if (withReport)
        pickBundleReport(t, c, b);
}

}  // namespace

void fuzzWriteBundleResult(Tape& t, Call& c)
{
    BundleResult b;
    pickBundleResult(t, c, b, true);
    bool plain = false;
    const std::vector<cv::String> names = pickImageNames(t, c, b.s.images, true, true);
    markStorableNames(c, names);
    const std::string file = pickFileName(t, c, plain);
    if (!c.run([&] {
            r::writeBundleResult(file, names, b.calibrated, b.images, b.s.idsArg.in(),
                                 b.s.pointsArg.in(), b.sigmas.in(), b.report);
        }))
        return;
    c.expectRejected(kBundleIoThrows);
    if (c.badMask() == 0)
    {
        const std::string text = readText(file);
        c.contract(!text.empty(), "no file after a normal return");
        checkTextFinite(c, "the bundle result file", text);
    }
}

void fuzzWriteBundleColmap(Tape& t, Call& c)
{
    BundleResult b;
    pickBundleResult(t, c, b, false);
    bool plain = false;
    const std::vector<cv::String> names = pickImageNames(t, c, b.s.images, true, true);
    markColmapInputs(c, b.s, names);
    const std::string dir = pickDirectory(t, c, plain);
    const double threshold = pickInlierThreshold(t, c);
    if (!c.run([&] {
            r::writeBundleColmap(dir, b.s.obs.in(), b.calibrated, names, b.images, b.s.idsArg.in(),
                                 b.s.pointsArg.in(), threshold);
        }))
        return;
    c.expectRejected(kBundleIoThrows);
    if (c.badMask() == 0)
        checkColmapFiles(c, dir);
}

}  // namespace rfuzz
