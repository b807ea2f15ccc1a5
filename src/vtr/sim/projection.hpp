#pragma once
// OpenGL clip-space matrices from a pinhole camera, so that a point p_c in the
// camera frame (x right, y down, z forward) lands exactly on the pixel
// (u, v) = (fx x/z + cx, fy y/z + cy) of the rendered image, with pixel centres
// at integer coordinates (OpenCV convention) and image row 0 first in memory.
//
//   x_clip = (2 fx / W) x + ((2 cx + 1) / W - 1) z     -> window x = u + 0.5
//   y_clip = (2 fy / H) y + ((2 cy + 1) / H - 1) z     -> window y = v + 0.5
//   w_clip = z
//
// Window row y is read back as image row y, so no flip is needed.
#include <Eigen/Core>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/geometry/se3.hpp"

namespace vtr::sim {

/// Clip coordinates from camera coordinates, depth in [near, far] metres.
Eigen::Matrix4d clipFromCamera(const camera::StereoRig& rig, double near, double far);

/// Clip coordinates from world coordinates for a camera at T_w_c.
Eigen::Matrix4d clipFromWorld(const camera::StereoRig& rig, const geometry::Transform& T_w_c,
                              double near, double far);

/// Whether a sphere (centre c_w, radius r) lies wholly outside the view frustum of a
/// camera at T_c_w, or beyond `far` metres (conservative: false when in doubt).
bool sphereOutsideView(const camera::StereoRig& rig, const geometry::Transform& T_c_w,
                       const geometry::Vec3& c_w, double r, double far);

/// Pose of the right camera: the left one moved `baseline` along its own +x.
geometry::Transform rightCameraPose(const camera::StereoRig& rig, const geometry::Transform& T_w_c);

}  // namespace vtr::sim
