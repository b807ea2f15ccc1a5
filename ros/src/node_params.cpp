#include "node_params.hpp"

#include <sensor_msgs/CameraInfo.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <stdexcept>

#include "camera_info_rig.hpp"
#include "ros_geometry.hpp"
#include "vtr/config/config_file.hpp"
#include "vtr/io/rig_file.hpp"

namespace vtr::ros_edge {

NodeParams readParams(const ros::NodeHandle& p) {
  NodeParams n;
  p.param<std::string>("config", n.config, "");
  std::string maps;
  p.param<std::string>("maps", maps, "maps");
  n.maps = maps;
  p.param<std::string>("rig_file", n.rig_file, "");
  p.param<std::string>("image_transport", n.topics.transport, "raw");
  p.param("sync_queue", n.topics.queue, 5);
  p.param<std::string>("odom_frame", n.frames.odom, "odom");
  p.param<std::string>("base_frame", n.frames.base, "base_link");
  p.param<std::string>("submap_frame", n.frames.submap, "vtr_submap");
  p.param("publish_tf", n.frames.publish_tf, true);
  p.param<std::string>("camera_frame", n.camera_frame, "");
  p.param("watchdog_s", n.watchdog_s, -1.0);
  p.param("wait_for_camera_s", n.wait_s, 30.0);
  p.param("cmd_vel_stamped", n.cmd_vel_stamped, true);
  p.param("console_port", n.console_port, -1);
  p.param<std::string>("console_bind", n.console_bind, "127.0.0.1");
  p.param<std::string>("console_token", n.console_token, "");
  if (n.topics.queue < 1 || n.topics.queue > 100)
    throw std::invalid_argument("~sync_queue must be in [1, 100], got " +
                                std::to_string(n.topics.queue));
  if (n.console_port > 65535) throw std::invalid_argument("~console_port must be at most 65535");
  if (!(n.wait_s > 0.0)) throw std::invalid_argument("~wait_for_camera_s must be > 0");
  return n;
}

runtime::Config runtimeConfig(const NodeParams& params) {
  runtime::Config c =
      params.config.empty() ? runtime::Config{} : config::loadConfigFile(params.config);
  c.runtime.delivery = runtime::FrameDelivery::kNewestWins;  // a live camera
  if (params.watchdog_s > 0.0) c.runtime.watchdog_s = params.watchdog_s;
  return c;
}

namespace {

sensor_msgs::CameraInfoConstPtr waitInfo(ros::NodeHandle& nh, const std::string& topic,
                                         double wait_s) {
  const std::string resolved = nh.resolveName(topic);
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wait_s);
  while (ros::ok() && ros::WallTime::now() < end) {
    if (auto info =
            ros::topic::waitForMessage<sensor_msgs::CameraInfo>(resolved, nh, ros::Duration(5.0)))
      return info;
    ROS_INFO("vtr: waiting for camera_info on %s", resolved.c_str());
  }
  throw std::runtime_error("no camera_info on " + resolved + " in " + std::to_string(wait_s) +
                           " s (give ~rig_file, or remap left/camera_info)");
}

std::optional<geometry::Transform> mountFromTf(const std::string& base, const std::string& camera,
                                               double wait_s) {
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  std::string error;
  if (!buffer.canTransform(base, camera, ros::Time(0), ros::Duration(wait_s), &error))
    throw std::runtime_error("no tf from " + base + " to the camera frame " + camera + " in " +
                             std::to_string(wait_s) + " s (" + error +
                             "); publish the mount (robot_state_publisher, static_transform_"
                             "publisher) or give it in ~rig_file");
  return transformOf(buffer.lookupTransform(base, camera, ros::Time(0)).transform);
}

}  // namespace

Camera findCamera(ros::NodeHandle& nh, const NodeParams& params) {
  Camera cam;
  if (!params.rig_file.empty()) {
    const io::RigFile file = io::readRigFile(params.rig_file);
    cam.rig = file.rig;
    cam.T_v_c = file.T_v_c;
    cam.rig_source = "rig file " + params.rig_file;
    if (cam.T_v_c) cam.mount_source = cam.rig_source;
  } else {
    const auto left = waitInfo(nh, params.topics.left_info, params.wait_s);
    const auto right = waitInfo(nh, params.topics.right_info, params.wait_s);
    const std::string topics =
        nh.resolveName(params.topics.left_info) + " + " + nh.resolveName(params.topics.right_info);
    cam.rig = rigFromCameraInfo(*left, *right, topics);
    cam.frame = left->header.frame_id;
    cam.rig_source = "camera_info " + topics;
  }
  if (!params.camera_frame.empty()) cam.frame = params.camera_frame;
  if (!cam.T_v_c) {
    if (cam.frame.empty())
      throw std::runtime_error(
          "the camera mount is unknown: camera_info has no frame_id and "
          "~rig_file gives no T_v_c (set ~camera_frame)");
    cam.T_v_c = mountFromTf(params.frames.base, cam.frame, params.wait_s);
    cam.mount_source = "tf " + params.frames.base + " -> " + cam.frame;
  }
  return cam;
}

}  // namespace vtr::ros_edge
