#include "demo_recorder.hpp"

#include <geometry_msgs/TwistStamped.h>
#include <sensor_msgs/CameraInfo.h>

#include "ros_geometry.hpp"
#include "vtr/observers/repeat_observers.hpp"
#include "vtr/observers/truth_track.hpp"

namespace vtr::ros_edge {

DemoRecorder::DemoRecorder(ros::NodeHandle& nh, const std::string& vtr_ns) {
  truth_sub_ = nh.subscribe<nav_msgs::Odometry>(
      "ground_truth", 100, [this](const nav_msgs::Odometry::ConstPtr& m) {
        std::lock_guard lock(mutex_);
        truth_[m->header.stamp.toSec()] = transformOf(m->pose.pose);
      });
  status_sub_ = nh.subscribe<vtr_msgs::Status>(vtr_ns + "/status", 100,
                                               [this](const vtr_msgs::Status::ConstPtr& m) {
                                                 std::lock_guard lock(mutex_);
                                                 status_ = *m;
                                                 if (m->frame && m->mode == "repeating")
                                                   frames_.push_back(*m);
                                               });
  info_sub_ = nh.subscribe<sensor_msgs::CameraInfo>(
      "left/camera_info", 10,
      [this](const sensor_msgs::CameraInfo::ConstPtr& m) {
        std::lock_guard lock(mutex_);
        info_wall_[m->header.stamp.toSec()] = ros::WallTime::now().toSec();
        while (info_wall_.size() > 200) info_wall_.erase(info_wall_.begin());
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  cmd_sub_ = nh.subscribe<geometry_msgs::TwistStamped>(
      "cmd_vel_stamped", 10,
      [this](const geometry_msgs::TwistStamped::ConstPtr& m) {
        const double now = ros::WallTime::now().toSec();
        std::lock_guard lock(mutex_);
        const auto it = info_wall_.find(m->header.stamp.toSec());
        if (it != info_wall_.end()) latencies_.push_back(now - it->second);
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  sim_sub_ = nh.subscribe<vtr_msgs::SimStatus>("sim_status", 10,
                                               [this](const vtr_msgs::SimStatus::ConstPtr& m) {
                                                 std::lock_guard lock(mutex_);
                                                 sim_ = *m;
                                               });
}

void DemoRecorder::clear() {
  std::lock_guard lock(mutex_);
  truth_.clear();
  frames_.clear();
  latencies_.clear();
}

std::vector<io::StampedPose> DemoRecorder::truth() const {
  std::lock_guard lock(mutex_);
  std::vector<io::StampedPose> out;
  for (const auto& [t, T] : truth_) out.push_back({t, T});
  return out;
}

std::vector<eval::RepeatSample> DemoRecorder::samples(
    std::uint32_t pass, const std::vector<io::StampedPose>& teach) const {
  const eval::GroundTrack track = observers::groundTrack(teach);
  observers::TruthProjector projector(track);
  std::lock_guard lock(mutex_);
  std::vector<eval::RepeatSample> out;
  double driven = 0.0;
  std::optional<geometry::Vec3> last;
  for (const vtr_msgs::Status& s : frames_) {
    if (s.pass != pass) continue;
    const auto truth = truth_.find(s.header.stamp.toSec());
    if (truth == truth_.end()) continue;  // a frame whose truth was not received
    const observers::FrameTruth t = projector.project(truth->second);
    const geometry::Vec3 p = truth->second.translation();
    if (last) driven += (p - *last).norm();
    last = p;
    out.push_back({driven, p.x(), p.y(), t.projection.lateral, t.heading_error, s.localized != 0,
                   s.pipeline_ms, false});
  }
  return out;
}

std::vector<double> DemoRecorder::latencies() const {
  std::lock_guard lock(mutex_);
  return latencies_;
}

vtr_msgs::SimStatus DemoRecorder::simStatus() const {
  std::lock_guard lock(mutex_);
  return sim_;
}

vtr_msgs::Status DemoRecorder::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

}  // namespace vtr::ros_edge
