#pragma once
// What the node publishes of every snapshot (an observer on the processing thread, kInline:
// it must see every frame to keep the odometry continuous, and publishing only queues):
//   status        vtr_msgs/Status, every snapshot
//   odom          nav_msgs/Odometry from visual odometry, and tf odom -> base_link
//   tf            submap -> odom while repeating: the localized pose relative to the current
//                 submap is T_m_v, so T_m_odom = T_m_v T_odom_v^-1 (REP 105: the localizer
//                 publishes the correction, odometry stays continuous)
// The taught path of the current submap and the route list come from PathPublisher
// (path_publisher.hpp), which reads the map on a thread of its own.
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <mutex>

#include "vtr/runtime/observer.hpp"

namespace vtr::ros_edge {

struct FrameIds {
  std::string odom = "odom";
  std::string base = "base_link";
  std::string submap = "vtr_submap";  ///< the current submap's frame m
  bool publish_tf = true;
};

class RosOutputs final : public runtime::Observer {
 public:
  /// odom on `nh` (relative: remappable), status on `private_nh` (~status).
  RosOutputs(ros::NodeHandle& nh, ros::NodeHandle& private_nh, FrameIds frames);
  void onSnapshot(const runtime::SnapshotPtr& snapshot) override;
  runtime::ObserverDelivery delivery() const override { return runtime::ObserverDelivery::kInline; }

  /// The odometry pose T_odom_v now.
  geometry::Transform odomPose() const;

 private:
  void integrate(const runtime::Snapshot& s);
  void publishOdometry(const runtime::Snapshot& s);
  void publishSubmap(const runtime::Snapshot& s);

  FrameIds frames_;
  ros::Publisher status_, odom_;
  tf2_ros::TransformBroadcaster tf_;
  mutable std::mutex mutex_;
  geometry::Transform T_odom_v_ = geometry::Transform::Identity();
  geometry::Transform T_odom_v0_ = geometry::Transform::Identity();  ///< teach start
  geometry::Vec3 velocity_ = geometry::Vec3::Zero();                 ///< v, 0, omega
  std::uint64_t teach_pass_ = 0;
  double last_stamp_ = 0.0;
};

}  // namespace vtr::ros_edge
