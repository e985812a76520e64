// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// adjustBundle(): the participants of the adjustment and its datum (bundle_network.hpp).
#include "precomp.hpp"

#include <cmath>
#include <map>

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>

#include "absolute_orientation_core.hpp"
#include "bundle_network.hpp"

namespace cv {
namespace resection {
namespace bundle {
namespace {

using Eigen::Vector3d;

void require(bool ok, const std::string& message)
{
    if (!ok)
        CV_Error(Error::StsBadArg, "adjustBundle: " + message);
}

//! Camera index of every photograph.
std::vector<int> cameraOfImages(const BundleOptions& o, int images, int cameras)
{
    std::vector<int> cam(images, 0);
    if (!o.imageCameras.empty())
    {
        require((int)o.imageCameras.size() == images,
                format("options.imageCameras has %d entries for %d photographs",
                       (int)o.imageCameras.size(), images));
        for (int i = 0; i < images; ++i)
        {
            require(o.imageCameras[i] >= 0 && o.imageCameras[i] < cameras,
                    format("options.imageCameras[%d] = %d is not a camera index in [0, %d)", i,
                           o.imageCameras[i], cameras));
            cam[i] = o.imageCameras[i];
        }
        return cam;
    }
    require(cameras == 1 || cameras == images,
            format("cameras has %d entries; 1 (shared), one per photograph (%d), or "
                   "options.imageCameras",
                   cameras, images));
    for (int i = 0; i < images && cameras > 1; ++i)
        cam[i] = i;
    return cam;
}

//! The approximations of the points: id -> coordinates.
std::map<int, Vector3d> approximatePoints(InputArray pointIds, InputArray points)
{
    Mat ids = pointIds.getMat(), X = points.getMat();
    const int n = (int)ids.total();
    require(ids.empty() || ids.channels() == 1, "pointIds must be a single-channel vector");
    if (!X.empty() && X.channels() == 3)
        X = X.reshape(1, (int)X.total());
    require((X.empty() && n == 0) || (X.rows == n && X.cols == 3 && X.channels() == 1),
            format("points is %d x %d (%d channels) for %d pointIds; N x 3 expected", X.rows,
                   X.cols, X.channels(), n));
    Mat idsD, XD;
    ids.reshape(1, n).convertTo(idsD, CV_64F);
    X.convertTo(XD, CV_64F);
    std::map<int, Vector3d> out;
    for (int i = 0; i < n; ++i)
    {
        const double id = idsD.at<double>(i);
        require(id == std::floor(id) && std::abs(id) < 2147483647.0,
                format("pointIds[%d] = %g is not an integer", i, id));
        const double* p = XD.ptr<double>(i);
        require(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]),
                format("points row %d (id %d) = (%g, %g, %g) is not finite", i, (int)id, p[0], p[1],
                       p[2]));
        out[(int)id] = Vector3d(p[0], p[1], p[2]);
    }
    return out;
}

bool usableApproximation(const BlockImage& a)
{
    if (!a.oriented)
        return false;
    const Matx33d RtR = a.R.t() * a.R;
    return std::abs(determinant(a.R) - 1) < 1e-6 && norm(RtR - Matx33d::eye()) < 1e-6 &&
           std::isfinite(a.centre[0]) && std::isfinite(a.centre[1]) && std::isfinite(a.centre[2]);
}

/** Photographs and points that take part: a point needs minRays rays from usable photographs, a
 *  photograph 3 points that take part (iterated until nothing changes). */
void selectParticipants(const block::Tracks& t, const std::vector<bool>& imageUsable,
                        const std::vector<bool>& pointKnown, int minRays,
                        std::vector<bool>& imageIn, std::vector<bool>& pointIn)
{
    imageIn = imageUsable;
    pointIn = pointKnown;
    for (bool changed = true; changed;)
    {
        changed = false;
        for (size_t p = 0; p < t.ofPoint.size(); ++p)
        {
            int rays = 0;
            for (int o : t.ofPoint[p])
                rays += imageIn[t.obs[o].image];
            if (pointIn[p] && rays < minRays)
                pointIn[p] = false, changed = true;
        }
        for (int i = 0; i < t.images; ++i)
        {
            int seen = 0;
            for (int o : t.ofImage[i])
                seen += pointIn[t.obs[o].point];
            if (imageIn[i] && seen < 3)
                imageIn[i] = false, changed = true;
        }
    }
}

//! Control rows (id, X, Y, Z) of points in the network: index into net.points, coordinates.
void readControl(InputArray controlPoints, Network& net)
{
    if (controlPoints.empty())
        return;
    Mat c = controlPoints.getMat();
    if (c.channels() == 4)
        c = c.reshape(1, (int)c.total());
    require(c.cols == 4 && c.channels() == 1 && (c.depth() == CV_32F || c.depth() == CV_64F),
            format("controlPoints is %d x %d with %d channels of depth %d; M x 4 (id, X, Y, Z) "
                   "CV_32F or CV_64F expected",
                   c.rows, c.cols, c.channels(), c.depth()));
    Mat d;
    c.convertTo(d, CV_64F);
    for (int r = 0; r < d.rows; ++r)
    {
        const double* v = d.ptr<double>(r);
        require(v[0] == std::floor(v[0]) && std::abs(v[0]) < 2147483647.0,
                format("controlPoints row %d: id = %g is not an integer", r, v[0]));
        require(std::isfinite(v[1]) && std::isfinite(v[2]) && std::isfinite(v[3]),
                format("controlPoints row %d (id %d) = (%g, %g, %g) is not finite", r, (int)v[0],
                       v[1], v[2], v[3]));
        auto it = std::lower_bound(net.pointId.begin(), net.pointId.end(), (int)v[0]);
        if (it == net.pointId.end() || *it != (int)v[0])
            continue;
        net.controlPoint.push_back((int)(it - net.pointId.begin()));
        net.controlXYZ.push_back({v[1], v[2], v[3]});
    }
}

Vector3d vec(const std::array<double, 3>& a) { return Vector3d(a[0], a[1], a[2]); }

//! The pair of points farthest apart and the third that best fixes the rotation about their line.
Vec3i chooseMinimalPoints(const Network& net)
{
    const int n = (int)net.points.size();
    // The farthest pair: the point farthest from the centroid, then the point farthest from it.
    Vector3d centroid = Vector3d::Zero();
    for (const auto& X : net.points)
        centroid += vec(X) / n;
    auto farthestFrom = [&](const Vector3d& q) {
        int best = 0;
        for (int p = 1; p < n; ++p)
            if ((vec(net.points[p]) - q).norm() > (vec(net.points[best]) - q).norm())
                best = p;
        return best;
    };
    const int i = farthestFrom(centroid), j = farthestFrom(vec(net.points[i]));
    const Vector3d a = (vec(net.points[j]) - vec(net.points[i])).normalized();
    // Z of k fixes the rotation about the line ij when the motion of k about it, a x w, moves Z.
    int k = -1;
    double best = 0;
    for (int p = 0; p < n; ++p)
    {
        const Vector3d w = vec(net.points[p]) - vec(net.points[i]);
        const double dz = std::abs(a.cross(w - a.dot(w) * a).z());
        if (p != i && p != j && dz > best)
            best = dz, k = p;
    }
    return Vec3i(i, j, k);
}

//! The network at the approximations, the control points read, nothing fixed yet.
Network initialNetwork(const block::Tracks& t, const std::vector<InteriorOrientation>& cameras,
                       const std::vector<BlockImage>& approximations,
                       const std::map<int, Vector3d>& approx, const BundleOptions& o,
                       std::vector<bool>& pointIn, std::vector<int>& weakPoints)
{
    const std::vector<int> camOf = cameraOfImages(o, t.images, (int)cameras.size());
    std::vector<bool> usable(t.images), known(t.pointId.size()), imageIn;
    for (int i = 0; i < t.images; ++i)
        usable[i] = usableApproximation(approximations[i]);
    for (size_t p = 0; p < t.pointId.size(); ++p)
        known[p] = approx.count(t.pointId[p]) > 0;
    selectParticipants(t, usable, known, o.minRays, imageIn, pointIn);
    Network net;
    net.cameras = cameras;
    for (const InteriorOrientation& io : cameras)
    {
        net.interior.emplace_back();
        packInterior(io, net.interior.back().data());
        net.freeInterior.push_back(o.calibrate);
    }
    std::vector<int> imageAt(t.images, -1), pointAt(t.pointId.size(), -1);
    for (int i = 0; i < t.images; ++i)
    {
        if (!imageIn[i])
            continue;
        imageAt[i] = (int)net.pose.size();
        Vec3d rvec;
        Rodrigues(approximations[i].R, rvec);
        const Vec3d& C = approximations[i].centre;
        net.pose.push_back({rvec[0], rvec[1], rvec[2], C[0], C[1], C[2]});
        net.imageIndex.push_back(i);
        net.imageCamera.push_back(camOf[i]);
    }
    for (size_t p = 0; p < t.pointId.size(); ++p)
    {
        if (!pointIn[p])
        {
            weakPoints.push_back(t.pointId[p]);
            continue;
        }
        pointAt[p] = (int)net.points.size();
        const Vector3d& X = approx.at(t.pointId[p]);
        net.points.push_back({X.x(), X.y(), X.z()});
        net.pointId.push_back(t.pointId[p]);
    }
    for (size_t r = 0; r < t.obs.size(); ++r)
    {
        const block::Observation& ob = t.obs[r];
        if (imageAt[ob.image] < 0 || pointAt[ob.point] < 0)
            continue;
        const InteriorOrientation& io = cameras[camOf[ob.image]];
        net.obs.push_back({(int)r, imageAt[ob.image], pointAt[ob.point],
                           photoCoordinates(io, Point2d(ob.pixel.x(), ob.pixel.y()))});
    }
    return net;
}

//! X' = s R X + t on every point and photograph of the network.
void transformNetwork(Network& net, const core::Similarity& s)
{
    for (auto& X : net.points)
    {
        const Vector3d Y = s.scale * (s.R * vec(X)) + s.t;
        X = {Y.x(), Y.y(), Y.z()};
    }
    for (auto& pose : net.pose)
    {
        Matx33d R;
        Rodrigues(Vec3d(pose[0], pose[1], pose[2]), R);
        Eigen::Matrix3d Re;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                Re(r, c) = R(r, c);
        const Eigen::Matrix3d Rn = Re * s.R.transpose();
        Matx33d Rc;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                Rc(r, c) = Rn(r, c);
        Vec3d rvec;
        Rodrigues(Rc, rvec);
        const Vector3d C = s.scale * (s.R * Vector3d(pose[3], pose[4], pose[5])) + s.t;
        pose = {rvec[0], rvec[1], rvec[2], C.x(), C.y(), C.z()};
    }
}

//! The control datum: >= 3 control points not on a line; the network moved onto them.
bool controlDatum(Network& net, const BundleOptions& o)
{
    const int m = (int)net.controlPoint.size();
    std::vector<Vector3d> model(m), object(m);
    for (int k = 0; k < m; ++k)
    {
        model[k] = vec(net.points[net.controlPoint[k]]);
        object[k] = vec(net.controlXYZ[k]);
    }
    core::Similarity s;
    if (m < 3 || !core::similarityFit(model.data(), object.data(), nullptr, nullptr, m, s))
        return false;
    transformNetwork(net, s);
    net.controlSigma = o.controlSigma;
    if (o.controlSigma == 0)
        for (int k = 0; k < m; ++k)
            net.points[net.controlPoint[k]] = net.controlXYZ[k];
    return true;
}

int freeInteriorCount(const Network& net)
{
    int n = 0;
    for (int bits : net.freeInterior)
        for (int j = 0; j < kInteriorSize; ++j)
            n += (bits & kInteriorBits[j]) != 0;
    return n;
}

}  // namespace

void checkOptions(const BundleOptions& o)
{
    auto bad = [](const char* field, double v, const char* expected) {
        CV_Error(Error::StsBadArg,
                 format("adjustBundle: options.%s = %g; %s expected", field, v, expected));
    };
    if (o.calibrate < 0 || (o.calibrate & ~INTERIOR_ALL))
        bad("calibrate", o.calibrate, "a combination of InteriorParameter bits");
    if (o.datum < BUNDLE_DATUM_AUTO || o.datum > BUNDLE_DATUM_FREE)
        bad("datum", o.datum, "a BundleDatum");
    if (!(o.controlSigma >= 0 && o.controlSigma <= 1e150))
        bad("controlSigma", o.controlSigma, "0 (fixed) or a positive finite sigma");
    if (!(o.imageSigma >= 1e-6 && o.imageSigma <= 1e6))
        bad("imageSigma", o.imageSigma, "a sigma in [1e-6, 1e6] pixels");
    if (o.loss < BUNDLE_LOSS_NONE || o.loss > BUNDLE_LOSS_CAUCHY)
        bad("loss", o.loss, "a BundleLoss");
    if (!std::isfinite(o.lossScale))
        bad("lossScale", o.lossScale, "a finite scale (pixels; <= 0: 3 imageSigma)");
    if (!(o.outlierSigmas > 0 && std::isfinite(o.outlierSigmas)))
        bad("outlierSigmas", o.outlierSigmas, "a positive finite multiple of sigma0");
    if (o.minRays < 2 || o.minRays > 1000000)
        bad("minRays", o.minRays, "an integer >= 2");
    if (o.maxIterations < 1 || o.maxIterations > 100000)
        bad("maxIterations", o.maxIterations, "an integer in [1, 100000]");
    if (!(o.functionTolerance > 0 && o.functionTolerance < 1))
        bad("functionTolerance", o.functionTolerance, "a value in (0, 1)");
    if (o.linearSolver < BUNDLE_SOLVER_AUTO || o.linearSolver > BUNDLE_SOLVER_SPARSE_SCHUR)
        bad("linearSolver", o.linearSolver, "a BundleLinearSolver");
    if (o.threads < 1 || o.threads > 256)
        bad("threads", o.threads, "an integer in [1, 256]");
    if (!(o.correlationLimit > 0 && o.correlationLimit <= 1))
        bad("correlationLimit", o.correlationLimit, "a value in (0, 1]");
    if (o.angleOrder < ANGLE_ORDER_ADAPTIVE || o.angleOrder > ANGLE_ORDER_KAPPA_OMEGA_PHI)
        bad("angleOrder", o.angleOrder, "ANGLE_ORDER_ADAPTIVE or an AngleOrder");
}

Setup buildNetwork(const block::Tracks& t, const std::vector<InteriorOrientation>& cameras,
                   InputArray controlPoints, const std::vector<BlockImage>& approximations,
                   InputArray pointIds, InputArray points, const BundleOptions& o)
{
    Setup s;
    std::vector<bool> pointIn;
    s.net = initialNetwork(t, cameras, approximations, approximatePoints(pointIds, points), o,
                           pointIn, s.weakPoints);
    Network& net = s.net;
    require(net.pose.size() >= 2 && net.points.size() >= 3,
            format("%d photographs and %d points have enough rays (>= 2 oriented photographs "
                   "with >= 3 points each, points with >= %d rays)",
                   (int)net.pose.size(), (int)net.points.size(), o.minRays));
    net.imageSigma = o.imageSigma;
    net.loss = o.loss;
    net.lossScale = o.lossScale > 0 ? o.lossScale : 3 * o.imageSigma;
    readControl(controlPoints, net);  // checked whatever the datum (left out below if not used)
    s.datum = o.datum == BUNDLE_DATUM_AUTO
                  ? (controlDatum(net, o) ? BUNDLE_DATUM_CONTROL : BUNDLE_DATUM_FREE)
                  : o.datum;
    if (o.datum == BUNDLE_DATUM_CONTROL)
        require(controlDatum(net, o),
                format("options.datum = BUNDLE_DATUM_CONTROL, but %d control points are in the "
                       "adjustment (>= 3 not on a line needed): the network would be free",
                       (int)net.controlPoint.size()));
    if (s.datum != BUNDLE_DATUM_CONTROL)
    {
        net.controlPoint.clear();
        net.controlXYZ.clear();
        Vec3i m = chooseMinimalPoints(net);
        if (o.datum == BUNDLE_DATUM_MINIMAL && o.minimalPoints != Vec3i(-1, -1, -1))
            for (int k = 0; k < 3; ++k)
            {
                auto it =
                    std::lower_bound(net.pointId.begin(), net.pointId.end(), o.minimalPoints[k]);
                require(it != net.pointId.end() && *it == o.minimalPoints[k],
                        format("options.minimalPoints[%d] = %d is not an adjusted point", k,
                               o.minimalPoints[k]));
                m[k] = (int)(it - net.pointId.begin());
            }
        require(m[2] >= 0 && m[0] != m[1] && m[1] != m[2] && m[0] != m[2],
                "the points give no minimal datum (they lie on a vertical line)");
        net.fixedPoints = {m[0], m[1]};
        net.heightPoint = m[2];
    }
    const int fixedCoordinates = s.datum == BUNDLE_DATUM_CONTROL
                                     ? (o.controlSigma > 0 ? 0 : 3 * (int)net.controlPoint.size())
                                     : 7;
    s.unknowns = freeInteriorCount(net) + 6 * (int)net.pose.size() + 3 * (int)net.points.size() -
                 fixedCoordinates;
    const int controlObservations = o.controlSigma > 0 ? 3 * (int)net.controlPoint.size() : 0;
    s.redundancy = 2 * (int)net.obs.size() + controlObservations - s.unknowns;
    require(s.redundancy > 0, format("no redundancy: %d image points for %d unknowns",
                                     (int)net.obs.size(), s.unknowns));
    return s;
}

void alignToReference(Network& net, const std::vector<std::array<double, 3>>& reference)
{
    const int n = (int)net.points.size();
    std::vector<Vector3d> model(n), object(n);
    for (int p = 0; p < n; ++p)
    {
        model[p] = vec(net.points[p]);
        object[p] = vec(reference[p]);
    }
    core::Similarity s;
    if (core::similarityFit(model.data(), object.data(), nullptr, nullptr, n, s))
        transformNetwork(net, s);
}

}  // namespace bundle
}  // namespace resection
}  // namespace cv
