#include "ros_outputs.hpp"

#include <geometry_msgs/TransformStamped.h>
#include <vtr_msgs/Status.h>

#include <cmath>

#include "messages.hpp"
#include "ros_geometry.hpp"

namespace vtr::ros_edge {

RosOutputs::RosOutputs(ros::NodeHandle& nh, ros::NodeHandle& private_nh, FrameIds frames)
    : frames_(std::move(frames)),
      status_(private_nh.advertise<vtr_msgs::Status>("status", 20)),
      odom_(nh.advertise<nav_msgs::Odometry>("odom", 20)) {}

geometry::Transform RosOutputs::odomPose() const {
  std::lock_guard lock(mutex_);
  return T_odom_v_;
}

void RosOutputs::integrate(const runtime::Snapshot& s) {
  const double dt = last_stamp_ > 0.0 ? s.stamp - last_stamp_ : 0.0;
  geometry::Transform step = geometry::Transform::Identity();
  if (s.repeat) {
    step = s.repeat->T_vprev_v;
    T_odom_v_ = T_odom_v_ * step;
  } else if (s.teach) {
    if (s.pass.value != teach_pass_) {  // a new teach: v0 is where the vehicle is now
      teach_pass_ = s.pass.value;
      T_odom_v0_ = T_odom_v_;
    }
    const geometry::Transform T_odom_v = T_odom_v0_ * s.teach->T_v0_v;
    step = T_odom_v_.inverse() * T_odom_v;
    T_odom_v_ = T_odom_v;
  }
  velocity_.setZero();
  if (dt > 0.0 && dt < 1.0) {
    velocity_.x() = step.translation().x() / dt;
    velocity_.z() = std::atan2(step.rotation()(1, 0), step.rotation()(0, 0)) / dt;
  }
  last_stamp_ = s.stamp;
}

void RosOutputs::publishOdometry(const runtime::Snapshot& s) {
  nav_msgs::Odometry odom;
  odom.header.stamp.fromSec(s.stamp);
  odom.header.frame_id = frames_.odom;
  odom.child_frame_id = frames_.base;
  odom.pose.pose = poseMsg(T_odom_v_);
  odom.twist.twist.linear.x = velocity_.x();
  odom.twist.twist.angular.z = velocity_.z();
  odom_.publish(odom);
  if (frames_.publish_tf)
    tf_.sendTransform(transformMsg(T_odom_v_, s.stamp, frames_.odom, frames_.base));
}

void RosOutputs::publishSubmap(const runtime::Snapshot& s) {
  if (!frames_.publish_tf || !s.repeat || s.repeat->starting) return;
  const geometry::Transform T_m_odom = s.repeat->T_m_v * T_odom_v_.inverse();
  tf_.sendTransform(transformMsg(T_m_odom, s.stamp, frames_.submap, frames_.odom));
}

void RosOutputs::onSnapshot(const runtime::SnapshotPtr& snapshot) {
  const runtime::Snapshot& s = *snapshot;
  status_.publish(statusOf(s, frames_.base));
  if (!s.frame || !(s.stamp > 0.0)) return;
  std::lock_guard lock(mutex_);
  integrate(s);
  publishOdometry(s);
  publishSubmap(s);
}

}  // namespace vtr::ros_edge
