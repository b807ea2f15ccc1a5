// vtr_ros: the teach & repeat node (docs/ros.md). A thin adapter on one session: the stereo
// topics are its frame source, cmd_vel its command sink, status/odom/tf/path its observers,
// the teach and repeat actions and the services its commands. No navigation here.
#include <ros/ros.h>

#include <csignal>
#include <filesystem>

#include "vtr_node.hpp"

namespace {
volatile std::sig_atomic_t g_signal = 0;
void onSignal(int signal) { g_signal = signal; }
}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "vtr", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  int code = 0;
  {
    ros::AsyncSpinner spinner(3);
    spinner.start();
    try {
      vtr::ros_edge::VtrNode node;
      while (g_signal == 0 && ros::ok()) ros::WallDuration(0.05).sleep();
      node.shutdown("the node is ending");
    } catch (const std::exception& e) {
      ROS_FATAL("vtr: %s", e.what());
      code = 1;
    }
    spinner.stop();
  }
  ros::shutdown();
  return code;
}
