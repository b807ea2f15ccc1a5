#pragma once
// The runtime's velocity commands on cmd_vel (geometry_msgs/Twist, REP 103: linear.x m/s,
// angular.z rad/s), once per processed repeat frame and zero on every stop, pause, end of
// route and error (runtime.hpp guarantees both, and never a NaN). With `stamped`, also
// cmd_vel_stamped (geometry_msgs/TwistStamped) carrying the stamp of the image the command
// was made from: what the latency benchmark measures, and what a base that checks for stale
// commands wants.
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <ros/ros.h>

#include "vtr/runtime/observer.hpp"

namespace vtr::ros_edge {

class CmdVelSink final : public runtime::CommandSink {
 public:
  CmdVelSink(ros::NodeHandle& nh, bool stamped, std::string vehicle_frame)
      : twist_(nh.advertise<geometry_msgs::Twist>("cmd_vel", 10)),
        frame_(std::move(vehicle_frame)) {
    if (stamped) stamped_ = nh.advertise<geometry_msgs::TwistStamped>("cmd_vel_stamped", 10);
  }

  void send(const control::VelocityCommand& command, double stamp) override {
    geometry_msgs::Twist t;
    t.linear.x = command.v;
    t.angular.z = command.omega;
    twist_.publish(t);
    if (stamped_) {
      geometry_msgs::TwistStamped s;
      if (stamp > 0.0) s.header.stamp.fromSec(stamp);
      s.header.frame_id = frame_;
      s.twist = t;
      stamped_.publish(s);
    }
  }

  /// Zero, once more: the node is ending.
  void zero() { send({}, 0.0); }

 private:
  ros::Publisher twist_, stamped_;
  std::string frame_;
};

}  // namespace vtr::ros_edge
