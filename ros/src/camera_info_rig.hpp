#pragma once
// The rectified stereo rig of a camera_info pair (what stereo_image_proc publishes): the
// projection matrices P of the rectified images give fx, fy, cx, cy, and the right camera's
// P[3] = -fx * baseline gives the baseline.
#include <sensor_msgs/CameraInfo.h>

#include <string>

#include "vtr/camera/stereo_rig.hpp"

namespace vtr::ros_edge {

/// Throws std::invalid_argument naming the topics and the problem (P all zero: not
/// rectified or not calibrated; intrinsics that differ between the two; no baseline; a size
/// that differs) and what camera::validateOrThrow refuses.
camera::StereoRig rigFromCameraInfo(const sensor_msgs::CameraInfo& left,
                                    const sensor_msgs::CameraInfo& right,
                                    const std::string& topics);

}  // namespace vtr::ros_edge
