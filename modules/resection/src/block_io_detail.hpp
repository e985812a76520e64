// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The shared internals of the block files (block_io.hpp, doc/block_io.md): the block file
// (block_io.cpp), the result file (block_result_io.cpp), the COLMAP model (block_io_colmap.cpp) and
// the files of the bundle adjustment (bundle_io.cpp).
// Internal, not exported. Every error names the function, the file (or argument), the key and the
// offending value.
#ifndef OPENCV_RESECTION_BLOCK_IO_DETAIL_HPP
#define OPENCV_RESECTION_BLOCK_IO_DETAIL_HPP

#include <opencv2/core.hpp>

#include <functional>
#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "opencv2/resection/block.hpp"

namespace cv {
namespace resection {
namespace blockio {

// BlockCamera::principalPoint: (-1, -1) stands for the image centre; a given one lies within this.
inline const Point2d kCentreMarker(-1, -1);
constexpr double kPrincipalPointLimit = 1e9;

// ---- names ----------------------------------------------------------------------------------

extern const char* const kRouteNames[4];       //!< BlockRoute 0 .. 3
extern const char* const kDatumNames[2];       //!< BlockDatum 0 .. 1
extern const char* const kAngleOrderNames[4];  //!< AngleOrder -1 .. 2

std::string routeName(int route);  //!< a name of kRouteNames, else "route_<n>"
std::string datumName(int datum);  //!< a name of kDatumNames, else "datum_<n>"
std::string orderName(int order);  //!< a name of kAngleOrderNames, else "order_<n>"

// ---- errors ---------------------------------------------------------------------------------

// Where a value comes from: "readBlock: file 'a.yml'" or "writeBlock: argument", and the key.
struct Ctx
{
    std::string where;

    [[noreturn]] void fail(const std::string& key, const std::string& what) const
    {
        CV_Error(Error::StsBadArg,
                 format("%s: key '%s': %s", where.c_str(), key.c_str(), what.c_str()));
    }
};

Ctx fileCtx(const char* function, const String& filename);   //!< "<function>: file '<name>'"
std::string sub(const std::string& key, const char* child);  //!< "key.child"
std::string sub(const std::string& key, int index);          //!< "key[index]"
std::string describe(const FileNode& n);  //!< "the string \"abc\"", "a map", ... for messages

//! Every one of the `count` values finite, else fails naming `key`, the element (when count > 1),
//! the value and `of` (e.g. "of photograph 'IMG_1.JPG'") when it is given: what the readers refuse.
void checkFinite(const Ctx& c, const std::string& key, const double* v, int count,
                 const std::string& of = std::string());
//! checkFinite() of each named value (key, value).
void checkFiniteFields(const Ctx& c, std::initializer_list<std::pair<const char*, double>> fields);
//! checkFinite() of the pose fields shared by BlockImage and BundleImage, keys "<key>.R",
//! "<key>.centre", "<key>.angles", "<key>.rmsError", messages naming `of` (the photograph).
void checkFinitePose(const Ctx& c, const std::string& key, const std::string& of, const Matx33d& R,
                     const Vec3d& centre, const Vec3d& angles, double rmsError);

// ---- scalar readers: each throws naming the key and what was found ---------------------------

double readNumber(const FileNode& n, const Ctx& c, const std::string& key);    //!< finite
double readPositive(const FileNode& n, const Ctx& c, const std::string& key);  //!< > 0
int readInt(const FileNode& n, const Ctx& c, const std::string& key);          //!< 32 bits
std::string readString(const FileNode& n, const Ctx& c, const std::string& key);
//! Exactly `count` numbers (count < 0: any length).
std::vector<double> readNumbers(const FileNode& n, const Ctx& c, const std::string& key, int count);
std::vector<int> readInts(const FileNode& n, const Ctx& c, const std::string& key, int count);
bool readBool(const FileNode& n, const Ctx& c, const std::string& key);       //!< 0/1, true/false
int readAngleOrder(const FileNode& n, const Ctx& c, const std::string& key);  //!< name or -1 .. 2

// ---- tables (observations, control points) --------------------------------------------------

//! An opencv-matrix map of the file, its header (integer rows and cols) checked against the size of
//! its data before cv::read() allocates it; fails naming `key` and `expected` ("a 3 x 3 ...").
Mat readMatrix(const FileNode& n, const Ctx& c, const std::string& key,
               const std::string& expected);
//! An N x 4 table of the file (opencv-matrix or sequence of sequences), CV_64F, finite.
Mat readTable(const FileNode& n, const Ctx& c, const std::string& key, const char* columns);
//! Rows (image index, point id, x, y): every value finite and at most 1e150 in magnitude (the rules
//! of opencv2/resection.hpp), indices in [0, imageCount), no (image, point) twice.
void checkObservations(const Mat& obs, int imageCount, const Ctx& c, const std::string& key);
//! Rows (id, X, Y, Z): values as checkObservations(), integral ids, none twice.
void checkControl(const Mat& cp, const Ctx& c, const std::string& key);
//! An InputArray table (N x 4 1-channel or N x 1 4-channel, CV_32F/CV_64F) as CV_64F; empty fails.
Mat requiredTable(InputArray a, const Ctx& c, const char* name);
//! requiredTable() that accepts an empty table (0 x 4).
Mat optionalTable(InputArray a, const Ctx& c, const char* name);

// ---- cameras --------------------------------------------------------------------------------

//! The names of the fields of a camera in the messages of checkCamera(): the keys of the file
//! (readBlock) or the BlockCamera fields of an argument (writeBlock, writeColmapModel).
struct CameraKeys
{
    std::string imageSize, pixelSize, principalDistance, principalPoint;
    static CameraKeys ofArgument(const std::string& camera);  //!< "cameras[k].imageSize", ...
};
/** The one check of a camera, of readBlock (on what it read) and of the writers (so that what
they write reads back): image size positive; pixel size (0, 0) (a principal distance in pixels) or
both positive, at most 1e150; principal distance in [1e-150, 1e150] (the rules of resection.hpp);
principal point (-1, -1) (the image centre) or within 1e9 pixels. Every value finite. */
void checkCamera(const BlockCamera& cam, const Ctx& c, const CameraKeys& keys);
//! A camera map of the block file, checked by checkCamera().
BlockCamera readCamera(const FileNode& n, const Ctx& c, const std::string& key);
void writeCamera(FileStorage& fs, const BlockCamera& cam);
bool sameCamera(const BlockCamera& a, const BlockCamera& b);
//! Indices of the distinct cameras (first appearance) of each photograph, and the distinct ones.
std::vector<int> distinctCameras(const std::vector<BlockCamera>& cameras, int imageCount,
                                 std::vector<BlockCamera>& distinct);
//! One camera for all or one each, each passing checkCamera() ("cameras[k].<field>").
void checkCameraCount(const std::vector<BlockCamera>& cameras, int imageCount, const Ctx& c);

// ---- files and names ------------------------------------------------------------------------

/** Throws StsBadArg naming `function`, the argument `filename` and its value when cv::FileStorage
would write XML to that name (`.xml`, or `.xml.gz`, in any case: its rule): the readers read
YAML and JSON only (an empty sequence of XML reads as a missing key, a sequence of one as a number),
so the files of block_io.hpp and bundle_io.hpp are YAML (`.yml`, `.yaml`, or any other name) or
JSON (`.json`), also gzipped (`.gz`). */
void checkFileName(const String& filename, const char* function);
/** Opens for reading; checkFileName() first; a parse error or a missing file is reported with the
file name, a file of XML content is refused (StsBadArg). */
void openRead(FileStorage& fs, const String& filename, const char* function);
//! Opens for writing: checkFileName() first; a file that cannot be written is reported.
void openWrite(FileStorage& fs, const String& filename, const char* function);
//! names[i], or "image_<i>" when no names are given.
std::string imageName(const std::vector<String>& names, int i);
//! None or one per photograph, none empty, none twice.
void checkNames(const std::vector<String>& names, int imageCount, const Ctx& c);
/** A string the cv::FileStorage writers can write so that it reads back unchanged, else fails
naming `key` and the string: cv::FileStorage (OpenCV 4.6, YAML and JSON) takes a string whose first
and last characters are the same quote character (" or ', also a lone quote) for one already
quoted, writes it without escaping, and reads it back without those quotes (or, for a lone quote or
single quotes in JSON, not at all). Every other string (quotes, backslashes inside) it escapes. */
void checkStorableString(const Ctx& c, const std::string& key, const std::string& s);
//! checkStorableString() of each name ("imageNames[i]"): for the writers of cv::FileStorage files.
void checkStorableNames(const std::vector<String>& names, const Ctx& c);
//! The outputs of orientBlock() as doubles: ids (N), points (3N), rays (N; zeros when absent).
void readPointOutputs(InputArray pointIds, InputArray points, InputArray rays, const Ctx& c,
                      std::vector<double>& ids, std::vector<double>& xyz, std::vector<double>& ray);

// ---- COLMAP text model (block_io_colmap.cpp) ---------------------------------------------------

//! A photograph of a COLMAP model: written when oriented, with CAMERA_ID camera + 1.
struct ColmapView
{
    bool oriented = false;
    Matx33d R;     //!< world -> camera (OpenCV axes)
    Vec3d centre;  //!< projection centre
    int camera = 0;
};

//! The pixel of a point x_cam = R (X - C) (x_cam[2] > 0) on the camera of photograph `image`.
using ColmapProjector = std::function<Point2d(int image, const Vec3d& xCam)>;

//! A stream for COLMAP's text files: classic locale, 17 significant digits.
std::ostringstream textStream();

/** cameras.txt (one line "MODEL WIDTH HEIGHT PARAMS..." per camera, CAMERA_ID = index + 1),
images.txt and points3D.txt in `directory` (created if missing); observations farther than
`threshold` pixels from their projection (threshold > 0) are not in the tracks. Errors are
reported as "<function>: ...". */
void writeColmapFiles(const char* function, const String& directory, const Mat& obs,
                      const std::vector<std::string>& cameraLines,
                      const std::vector<ColmapView>& views, const std::vector<String>& names,
                      const std::vector<double>& ids, const std::vector<double>& xyz,
                      double threshold, const ColmapProjector& project);

}  // namespace blockio
}  // namespace resection
}  // namespace cv

#endif
