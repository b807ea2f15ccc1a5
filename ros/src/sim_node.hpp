#pragma once
// vtr_sim_ros (docs/ros.md): the simulator as a ROS robot. Every frame of the simulated
// rover is published at the simulated rate, on simulated time:
//   /clock                       rosgraph_msgs/Clock (nodes with use_sim_time follow it)
//   left|right/image_rect        sensor_msgs/Image mono8, rectified
//   left|right/camera_info       sensor_msgs/CameraInfo, P of the rectified pair
//   ground_truth                 nav_msgs/Odometry, true vehicle pose in world_frame
//   tf                           world_frame -> truth_frame (true), and static
//                                base_frame -> camera_frame (the mount)
//   sim_status                   vtr_msgs/SimStatus
// and the rover is driven, by ~mode: "pilot" (the world's teach pilot drives its route),
// "cmd_vel" (the newest cmd_vel, geometry_msgs/Twist; zero once older than ~cmd_timeout_s),
// "still". Services ~reset (vtr_msgs/SimReset) and ~set_mode (vtr_msgs/SimMode).
#include <geometry_msgs/Twist.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>

#include "vtr/sources/sim_robot.hpp"

namespace vtr::ros_edge {

struct SimNodeParams {
  std::string world = "paper-route";
  std::string mode = "still";
  double rate = 10.0;
  double pace = 1.0;
  double pilot_stop_m = 0.0;      ///< > 0: the pilot is done this far along the route
  double cmd_timeout_s = 0.5;     ///< a cmd_vel older than this drives zero
  double cmd_wait_s = 0.05;       ///< wall time a frame waits for the cmd_vel it caused
  double clock_offset_s = 100.0;  ///< simulated time 0 is this ROS time (0 means "no time")
  std::string world_frame = "world", truth_frame = "base_link_truth";
  std::string base_frame = "base_link", camera_frame = "camera_optical";
  std::string changes = "none";
  int seed = 1;
};

SimNodeParams readSimParams(const ros::NodeHandle& private_nh);

class SimNode {
 public:
  SimNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh, SimNodeParams params);
  /// Stops the callbacks first (~Subscriber waits for one in flight): they use the members
  /// declared after them.
  ~SimNode();
  SimNode(const SimNode&) = delete;
  SimNode& operator=(const SimNode&) = delete;
  /// Renders, publishes and drives until ROS shuts down.
  void run();

 private:
  void publish(const runtime::StereoInput& in);
  void publishCamera(const runtime::StereoInput& in, const ros::Time& stamp);
  void publishTruth(const runtime::StereoInput& in, const ros::Time& stamp);
  /// The command for the frame just published (cmd_vel mode), waiting a little for it.
  control::VelocityCommand command();
  void onCmdVel(const geometry_msgs::Twist& twist);
  void advertiseServices(ros::NodeHandle& private_nh);

  SimNodeParams params_;
  std::shared_ptr<sources::SimRobot> robot_;
  image_transport::ImageTransport it_;
  image_transport::Publisher left_, right_;
  ros::Publisher left_info_, right_info_, clock_, truth_, status_;
  ros::Subscriber cmd_vel_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  std::vector<ros::ServiceServer> services_;

  std::mutex mutex_;
  std::condition_variable cmd_arrived_;
  std::string mode_;
  control::VelocityCommand cmd_;
  ros::WallTime cmd_at_;
  std::uint64_t cmd_count_ = 0;
};

}  // namespace vtr::ros_edge
