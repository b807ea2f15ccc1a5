#pragma once
// The ROS 1 message types the bag reader uses, made usable from C++20.
//
// Debian 12's ROS 1 message headers do not compile in C++20 as installed (they name
// std::allocator<void>::rebind, which C++20 removed); the build generates them again with
// Debian's gencpp 0.7 (ros/cmake/VtrRosMessages.cmake), first on the include path, so the
// standard types work as they are.
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Header.h>
#include <tf2_msgs/TFMessage.h>

#include <string>

namespace vtr::rosbag_io {

namespace msg {
using Header = std_msgs::Header;
using Image = sensor_msgs::Image;
using CameraInfo = sensor_msgs::CameraInfo;
using Odometry = nav_msgs::Odometry;
using PoseStamped = geometry_msgs::PoseStamped;
using Pose = geometry_msgs::Pose;
using Point = geometry_msgs::Point;
using Quaternion = geometry_msgs::Quaternion;
using Transform = geometry_msgs::Transform;
using TransformStamped = geometry_msgs::TransformStamped;
using TFMessage = tf2_msgs::TFMessage;
}  // namespace msg

/// A message's string as a std::string.
template <class String>
std::string str(const String& s) {
  return std::string(s.data(), s.size());
}

}  // namespace vtr::rosbag_io
