// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The bindings of angles.hpp: rotationToAngles, anglesToRotation and their OpenCV-frame forms
// rotationToAnglesCv, anglesToRotationCv.
#include <opencv2/core.hpp>
#include <opencv2/resection.hpp>

#include "bindings.hpp"
#include "call.hpp"
#include "convert.hpp"

namespace rs = cv::resection;

namespace resection_py {

void registerAngles(ImplMap& f)
{
    auto toAngles = [](Call& c, bool opencv) {
        cv::Mat M = c.in(opencv ? "R" : "M");
        int order = c.i32("order", rs::ANGLE_ORDER_ADAPTIVE);
        cv::Vec3d angles;
        int r = callCv([&] {
            return opencv ? rs::rotationToAnglesCv(M, angles, order)
                          : rs::rotationToAngles(M, angles, order);
        });
        c.set("retval", py::int_(r));
        c.set("angles", vecToTuple(angles));
    };
    auto toRotation = [](Call& c, bool opencv) {
        cv::Matx31d a = toMatx(c.arg("angles"), "angles", cv::Matx31d());
        cv::Vec3d angles(a.val);
        int order = c.i32("order");
        cv::Matx33d R = callCv([&] {
            return opencv ? rs::anglesToRotationCv(angles, order)
                          : rs::anglesToRotation(angles, order);
        });
        c.set("retval", matxToPy(R));
    };
    f["rotationToAngles"] = {[toAngles](Call& c) { toAngles(c, false); }};
    f["rotationToAnglesCv"] = {[toAngles](Call& c) { toAngles(c, true); }};
    f["anglesToRotation"] = {[toRotation](Call& c) { toRotation(c, false); }};
    f["anglesToRotationCv"] = {[toRotation](Call& c) { toRotation(c, true); }};
}

}  // namespace resection_py
