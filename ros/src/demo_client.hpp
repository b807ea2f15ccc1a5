#pragma once
// vtr_ros_demo: teach and repeat over ROS only (docs/ros.md). It talks to a running vtr_ros
// node and vtr_sim_ros through their topics, actions and services, like any other client:
//   sim ~reset, ~set_mode pilot ─ teach goal ─ (pilot drives) ─ end_teach
//   sim ~reset ─ set_mode cmd_vel ─ repeat goal ─ ... ─ repeat goal (reverse)
// and measures every repeat against the teach's ground truth (the sim's ground_truth topic,
// paired with vtr's status by stamp), writing the report and summary.json that `vtr demo`
// writes (same fields).
#include <filesystem>
#include <string>

namespace vtr::ros_edge {

struct DemoClientOptions {
  std::filesystem::path out = "ros-demo";
  std::string route = "paper-route";
  double teach_length_m = 0.0;  ///< > 0: teach only this far along the route
  bool reverse = true;          ///< also repeat the route in reverse
  double timeout_s = 900.0;     ///< per pass (wall)
  std::string vtr_ns = "vtr";   ///< the vtr_ros node's namespace (actions, services)
  std::string sim_ns = "vtr_sim";
  /// > 0: the vtr_ros process, whose CPU time per frame the repeats measure (/proc).
  int vtr_pid = 0;
};

/// Runs the demo; returns the number of repeats that did not complete. Throws
/// std::runtime_error when a server does not come up or a pass times out or is refused.
int runDemoClient(const DemoClientOptions& options);

}  // namespace vtr::ros_edge
