#pragma once
// What vtr_ros_demo measures of a pass, from topics only: the simulator's ground truth by
// stamp, vtr's status by stamp, paired.
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <vtr_msgs/SimStatus.h>
#include <vtr_msgs/Status.h>

#include <map>
#include <mutex>
#include <vector>

#include "vtr/eval/repeat_metrics.hpp"
#include "vtr/io/trajectory_io.hpp"

namespace vtr::ros_edge {

class DemoRecorder {
 public:
  /// The simulator's topics (ground_truth, sim_status, left/camera_info) as the sim publishes
  /// them; vtr's status under `vtr_ns`.
  DemoRecorder(ros::NodeHandle& nh, const std::string& vtr_ns);

  /// Ground truth and status of frames from now on only.
  void clear();
  /// The true track since clear(), in stamp order.
  std::vector<io::StampedPose> truth() const;
  /// Repeat samples of pass `pass` since clear(): status frames paired with the truth of
  /// the same stamp, measured against `teach`.
  std::vector<eval::RepeatSample> samples(std::uint32_t pass,
                                          const std::vector<io::StampedPose>& teach) const;
  vtr_msgs::SimStatus simStatus() const;
  /// Wall seconds from a frame's camera_info arriving here to its cmd_vel_stamped arriving
  /// here, per repeat frame since clear().
  std::vector<double> latencies() const;
  vtr_msgs::Status status() const;

 private:
  std::map<double, double> info_wall_;  ///< stamp -> wall arrival
  std::vector<double> latencies_;
  mutable std::mutex mutex_;
  std::map<double, geometry::Transform> truth_;
  std::vector<vtr_msgs::Status> frames_;
  vtr_msgs::Status status_;
  vtr_msgs::SimStatus sim_;
  // Last, so destroyed first: ~Subscriber waits for a callback in flight, and the callbacks
  // use everything above (declared first, they outlived it: a callback running while the
  // client ended wrote into a destroyed map and the demo hung at its end).
  ros::Subscriber truth_sub_, status_sub_, sim_sub_, info_sub_, cmd_sub_;
};

}  // namespace vtr::ros_edge
