#pragma once
// The vtr_ros node's parts on one session (vtr_ros_main.cpp runs it).
#include <ros/ros.h>

#include <memory>
#include <optional>

#include "cmd_vel_sink.hpp"
#include "console/console_server.hpp"
#include "node_params.hpp"
#include "pass_actions.hpp"
#include "path_publisher.hpp"
#include "ros_outputs.hpp"
#include "stereo_topics_source.hpp"
#include "vtr/session/session.hpp"

namespace vtr::ros_edge {

class VtrNode {
 public:
  /// Reads ~ parameters, waits for the camera, starts the session and serves. Throws what
  /// readParams and findCamera throw, and std::invalid_argument for a bad config.
  VtrNode();
  ~VtrNode();
  /// Stops a pass (zero on cmd_vel) while ROS still carries it, then ends the console.
  void shutdown(const std::string& why);

 private:
  ros::NodeHandle nh_, pnh_{"~"};
  NodeParams params_;
  std::shared_ptr<StereoTopicsSource> source_;
  std::shared_ptr<CmdVelSink> sink_;
  std::unique_ptr<session::Session> session_;
  std::shared_ptr<OutcomeBoard> board_;
  std::unique_ptr<PassActions> actions_;
  std::unique_ptr<console::ConsoleServer> console_;
  bool shut_down_ = false;
};

}  // namespace vtr::ros_edge
