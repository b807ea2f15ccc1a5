#pragma once
// vtr's transforms as geometry_msgs and back.
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <geometry_msgs/TransformStamped.h>

#include <string>

#include "vtr/geometry/se3.hpp"

namespace vtr::ros_edge {

geometry_msgs::Pose poseMsg(const geometry::Transform& T);
geometry_msgs::TransformStamped transformMsg(const geometry::Transform& T_parent_child,
                                             double stamp, const std::string& parent,
                                             const std::string& child);
geometry::Transform transformOf(const geometry_msgs::Transform& msg);
geometry::Transform transformOf(const geometry_msgs::Pose& msg);

}  // namespace vtr::ros_edge
