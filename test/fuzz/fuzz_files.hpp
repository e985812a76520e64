// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// What the generators of the file functions (block_io.hpp, bundle_io.hpp) share: a scratch
// directory per process, file and directory names, image names, damaged files, and the checks of
// what a writer left on disk.
#ifndef RESECTION_FUZZ_FILES_HPP
#define RESECTION_FUZZ_FILES_HPP

#include <opencv2/core.hpp>
#include <opencv2/resection.hpp>

#include <functional>
#include <string>
#include <vector>

#include "fuzz_args.hpp"
#include "fuzz_oracle.hpp"
#include "fuzz_tape.hpp"

namespace rfuzz {

//! A directory of this process for the files of the calls (created once, removed at exit; the
//! forked runners of the driver share their supervisor's).
const std::string& scratchDir();

/** A file name in scratchDir() for a writer: `.yml` (most), `.json`, `.yaml`, `.xml` (refused by
the writers: marked BAD_NAME), `.json.gz`; hostile: "", a file in a missing directory, the scratch
directory itself, 300 characters (marked BAD_NAME), a name with white space and quotes. Notes the
choice; `plain` is true for the five ordinary ones. */
std::string pickFileName(Tape& t, Call& c, bool& plain);

/** A directory for a COLMAP writer: a fresh one (most), an existing one, a nested missing one;
hostile: "", a path that is a file (marked BAD_NAME). Notes the choice; `plain` as in
pickFileName(). */
std::string pickDirectory(Tape& t, Call& c, bool& plain);

/** Names of `n` photographs: "IMG_<i>.JPG" (most), none (when `noneAllowed`: the writers then
use "image_<i>"); hostile: n - 1 or n + 1 names (marked BAD_MISMATCH when `countMatters`), an empty
one, a duplicate (marked BAD_NAME), and names with white space, quotes, a colon or non-ASCII UTF-8
(not marked: markColmapInputs() and markStorableNames() mark what their writers refuse). n - 1
names for n = 1 photograph are none, not a mismatch. */
std::vector<cv::String> pickImageNames(Tape& t, Call& c, int n, bool noneAllowed,
                                       bool countMatters);

/** What the writers of cv::FileStorage files (writeBlock, writeBlockResult, writeBundleResult)
refuse, as their headers say: a name whose first and last characters are the same quote character
(" or '), which cv::FileStorage writes unescaped and does not read back as written (BAD_NAME). */
void markStorableNames(Call& c, const std::vector<cv::String>& names);

/** Damages the text file `path` for a reader (none for the zero byte): truncation, a byte
replaced, a line deleted or doubled, a number replaced by NaN, Inf, 1e999, -1, 0.5, 2^31, a
string, a sequence or a map; or the file replaced by an empty one, binary junk, a directory.
Returns false when the file is unchanged. */
bool damageFile(Tape& t, Call& c, const std::string& path);

/** The file of a reader: scratchDir()/<stem>.json or .yml (from the tape), written by `write` (a
cv::Exception: not written, noted) from arguments the generator built on `writer` (whose marks
are not the reader's), then damaged (damageFile). */
struct ReaderFile
{
    std::string path;
    bool written = false, damaged = false;
};
ReaderFile prepareReaderFile(Tape& t, Call& c, const Call& writer, const char* stem,
                             const std::function<void(const std::string&)>& write);

//! The text of a file ("" if unreadable).
std::string readText(const std::string& path);

/** K_NONFINITE (K_NANPROP when the call was given a non-finite value) for a token of the text
that a reader takes for NaN or an infinity: .nan, nan, .inf, inf (any case). */
void checkTextFinite(Call& c, const std::string& what, const std::string& text);

/** Oriented photographs for the writers of results: the truth (rotations world -> camera, centres
on a ring looking at the points, points), the pixel observations of a 1000 x 800 camera with a
principal distance of 1000 pixels, and the point arguments (ids, points, rays) in hostile layouts. */
struct PhotoScene
{
    int images = 0, points = 0;
    std::vector<cv::Matx33d> R;
    std::vector<cv::Vec3d> C, X;
    std::vector<bool> oriented;
    std::vector<double> rows;  //!< (image, id, x, y) per observation
    std::vector<double> ids, xyz, rays;
    InputArg obs, idsArg, pointsArg, raysArg;
};

/** 1-8 photographs (some not oriented), 0-40 points with ids 1, 2, ... (or from 1000 in steps of 7),
observations of every point in front; then hostile edits of one value (NaN, Inf, 1e300 in a point
or a pixel), and the arguments: ids (CV_32S, CV_64F, a row; non-integral, Nx2, missing: marked),
points (pointsArg). */
PhotoScene pickPhotoScene(Tape& t, Call& c);
//! The rays argument of a PhotoScene: CV_32S Nx1 (most), none; hostile: one too many (marked).
void pickRays(Tape& t, Call& c, PhotoScene& s);

//! The inlierThreshold of the COLMAP writers: 0 (most), 2, -1, 0.5, 1e300; NaN (marked).
double pickInlierThreshold(Tape& t, Call& c);

//! What the COLMAP writers read and the others do not: the observations (marked BAD_NONFINITE /
//! BAD_RANGE), white space in the name of an oriented photograph (BAD_NAME).
void markColmapInputs(Call& c, const PhotoScene& s, const std::vector<cv::String>& names);

//! After a COLMAP writer returned: cameras.txt, images.txt, points3D.txt are in `dir`, not empty,
//! without NaN or infinity.
void checkColmapFiles(Call& c, const std::string& dir);

}  // namespace rfuzz

#endif
