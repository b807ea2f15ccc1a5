#pragma once
// The vtr_ros node's parameters (private namespace ~, docs/ros.md) and how it finds its
// camera: the rig from `~rig_file` or the camera_info pair, the mount from the rig file or tf
// (base_link -> the camera_info's frame).
#include <ros/ros.h>

#include <filesystem>
#include <optional>
#include <string>

#include "ros_outputs.hpp"
#include "stereo_topics_source.hpp"
#include "vtr/camera/stereo_rig.hpp"
#include "vtr/runtime/runtime_config.hpp"

namespace vtr::ros_edge {

struct NodeParams {
  std::string config;                   ///< ~config: the runtime's YAML (empty: defaults)
  std::filesystem::path maps = "maps";  ///< ~maps: the map folder (created if missing)
  std::string rig_file;                 ///< ~rig_file: rig.yaml instead of camera_info (+ mount)
  StereoTopics topics;                  ///< ~image_transport, ~sync_queue (names: remap)
  FrameIds frames;                      ///< ~odom_frame, ~base_frame, ~submap_frame, ~publish_tf
  std::string camera_frame;             ///< ~camera_frame: override the camera_info's frame_id
  double watchdog_s = -1.0;             ///< ~watchdog_s: > 0 overrides the config's
  double wait_s = 30.0;                 ///< ~wait_for_camera_s: camera_info and tf
  bool cmd_vel_stamped = true;          ///< ~cmd_vel_stamped: also publish TwistStamped
  int console_port = -1;                ///< ~console_port: >= 0 serves the console (0: any)
  std::string console_bind = "127.0.0.1";
  std::string console_token;
};

/// Reads ~ parameters; throws std::invalid_argument for a bad value (naming it).
NodeParams readParams(const ros::NodeHandle& private_nh);

/// The runtime's config: the file's (or defaults), live delivery, the watchdog override.
runtime::Config runtimeConfig(const NodeParams& params);

struct Camera {
  camera::StereoRig rig;
  std::optional<geometry::Transform> T_v_c;
  std::string frame;       ///< the camera's tf frame (from camera_info)
  std::string rig_source;  ///< "rig file F" or "camera_info TOPICS"
  std::string mount_source;
};

/// Waits (at most params.wait_s, logging every 5 s) for what it needs. Throws
/// std::runtime_error naming the topic or frames that never came, std::invalid_argument for
/// a camera_info pair or rig file that is not a rectified rig.
Camera findCamera(ros::NodeHandle& nh, const NodeParams& params);

}  // namespace vtr::ros_edge
