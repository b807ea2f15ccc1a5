#pragma once
// The calibration a bag carries: the rectified stereo rig from a camera_info pair, and the
// camera mount from /tf_static.
//
// Rig (sensor_msgs/CameraInfo, rectified projection P = K' [I | t]):
//   fx = P[0], fy = P[5], cx = P[2], cy = P[6],  baseline = -P_right[3] / P_right[0]
// (P_right[3] = -fx b), both cameras sharing fx, fy, cx, cy, the left one's P[3] zero.
//
// Mount: /tf_static holds parent -> child transforms T_parent_child; the chain from the
// vehicle frame (base_link: x forward, y left, z up) down to the camera_info's frame_id (an
// optical frame: x right, y down, z forward, the camera frame of vtr) composes to T_v_cam.
// The rectified camera is turned from that camera by the camera_info's R (p_rect = R p_cam):
//   T_v_c = T_v_cam * [R^T | 0].
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bag/ros_messages.hpp"
#include "vtr/camera/stereo_rig.hpp"
#include "vtr/geometry/se3.hpp"

namespace vtr::rosbag_io {

/// The rectified rig of a camera_info pair; throws io::DatasetError "<where>: <problem>"
/// (P not a rectified pair, intrinsics that differ, a rig camera::validateOrThrow refuses).
camera::StereoRig rigFromCameraInfo(const msg::CameraInfo& left, const msg::CameraInfo& right,
                                    const std::string& where);

/// One parent -> child transform of a TF tree (frame names without a leading '/').
struct FrameLink {
  std::string parent;
  geometry::Transform T_parent_child = geometry::Transform::Identity();
};

/// child -> its link to the parent, as /tf_static gives it.
using FrameTree = std::map<std::string, FrameLink>;

/// "/a/b" -> "a/b": tf2 frame names have no leading slash, old tf ones had.
std::string frameName(const std::string& frame_id);

/// T_base_frame along the chain of parents from `frame` up to `base`; nullopt when the
/// chain does not reach `base` (or loops).
std::optional<geometry::Transform> chainTransform(const FrameTree& tree, const std::string& base,
                                                  const std::string& frame);

/// [R^T | 0]: the camera_info's raw camera frame to its rectified one (identity when R is
/// all zeros, as an uncalibrated driver leaves it).
geometry::Transform T_cam_rect(const msg::CameraInfo& info);

}  // namespace vtr::rosbag_io
