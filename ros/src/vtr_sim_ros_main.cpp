// vtr_sim_ros: the simulator as a ROS robot (sim_node.hpp, docs/ros.md).
#include <ros/ros.h>

#include "sim_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "vtr_sim");
  ros::NodeHandle nh, pnh("~");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  try {
    vtr::ros_edge::SimNode node(nh, pnh, vtr::ros_edge::readSimParams(pnh));
    ROS_INFO("vtr_sim: publishing");
    node.run();
  } catch (const std::exception& e) {
    ROS_FATAL("vtr_sim: %s", e.what());
    return 1;
  }
  return 0;
}
