#include "sim_node.hpp"

#include <cv_bridge/cv_bridge.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <vtr_msgs/SimMode.h>
#include <vtr_msgs/SimReset.h>
#include <vtr_msgs/SimStatus.h>

#include <chrono>
#include <stdexcept>

#include "ros_geometry.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::ros_edge {

SimNodeParams readSimParams(const ros::NodeHandle& p) {
  SimNodeParams s;
  p.param<std::string>("world", s.world, s.world);
  p.param<std::string>("mode", s.mode, s.mode);
  p.param("rate", s.rate, s.rate);
  p.param("pace", s.pace, s.pace);
  p.param("pilot_stop_m", s.pilot_stop_m, s.pilot_stop_m);
  p.param("cmd_timeout_s", s.cmd_timeout_s, s.cmd_timeout_s);
  p.param("cmd_wait_s", s.cmd_wait_s, s.cmd_wait_s);
  p.param("clock_offset_s", s.clock_offset_s, s.clock_offset_s);
  p.param<std::string>("world_frame", s.world_frame, s.world_frame);
  p.param<std::string>("truth_frame", s.truth_frame, s.truth_frame);
  p.param<std::string>("base_frame", s.base_frame, s.base_frame);
  p.param<std::string>("camera_frame", s.camera_frame, s.camera_frame);
  p.param<std::string>("changes", s.changes, s.changes);
  p.param("seed", s.seed, s.seed);
  if (s.mode != "pilot" && s.mode != "cmd_vel" && s.mode != "still")
    throw std::invalid_argument("~mode must be pilot, cmd_vel or still, got '" + s.mode + "'");
  if (!(s.cmd_timeout_s > 0.0) || !(s.cmd_wait_s >= 0.0) || !(s.clock_offset_s > 0.0))
    throw std::invalid_argument("~cmd_timeout_s and ~clock_offset_s must be > 0, ~cmd_wait_s >= 0");
  return s;
}

namespace {

sensor_msgs::CameraInfo cameraInfo(const camera::StereoRig& rig, bool right,
                                   const std_msgs::Header& header) {
  sensor_msgs::CameraInfo info;
  info.header = header;
  info.width = static_cast<std::uint32_t>(rig.width);
  info.height = static_cast<std::uint32_t>(rig.height);
  info.distortion_model = "plumb_bob";
  info.D = {0.0, 0.0, 0.0, 0.0, 0.0};
  info.K = {rig.fx, 0.0, rig.cx, 0.0, rig.fy, rig.cy, 0.0, 0.0, 1.0};
  info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  info.P = {rig.fx, 0.0,    rig.cx, right ? -rig.fx * rig.baseline : 0.0,
            0.0,    rig.fy, rig.cy, 0.0,
            0.0,    0.0,    1.0,    0.0};
  return info;
}

sources::SimRobotConfig robotConfig(const SimNodeParams& p) {
  sources::SimRobotConfig c;
  c.rate = p.rate;
  c.pace = p.pace;
  c.max_pilot_progress_m = p.pilot_stop_m;
  return c;
}

}  // namespace

SimNode::~SimNode() {
  cmd_vel_.shutdown();
  for (ros::ServiceServer& service : services_) service.shutdown();
}

SimNode::SimNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, SimNodeParams params)
    : params_(std::move(params)),
      robot_(
          std::make_shared<sources::SimRobot>(sim::loadWorld(params_.world), robotConfig(params_))),
      it_(nh),
      mode_(params_.mode) {
  left_ = it_.advertise("left/image_rect", 2);
  right_ = it_.advertise("right/image_rect", 2);
  left_info_ = nh.advertise<sensor_msgs::CameraInfo>("left/camera_info", 2, true);
  right_info_ = nh.advertise<sensor_msgs::CameraInfo>("right/camera_info", 2, true);
  clock_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 2);
  truth_ = nh.advertise<nav_msgs::Odometry>("ground_truth", 20);
  status_ = nh.advertise<vtr_msgs::SimStatus>("sim_status", 5, true);
  cmd_vel_ =
      nh.subscribe("cmd_vel", 5, &SimNode::onCmdVel, this, ros::TransportHints().tcpNoDelay());
  if (params_.changes != "none" && !params_.changes.empty()) {
    robot_->setChanges(params_.changes, static_cast<std::uint64_t>(params_.seed));
    robot_->reset({});
  }
  const geometry::Transform T_v_c = robot_->mount().value_or(geometry::Transform::Identity());
  static_tf_.sendTransform(
      transformMsg(T_v_c, params_.clock_offset_s, params_.base_frame, params_.camera_frame));
  advertiseServices(pnh);
}

void SimNode::onCmdVel(const geometry_msgs::Twist& t) {
  std::lock_guard lock(mutex_);
  cmd_.v = std::isfinite(t.linear.x) ? t.linear.x : 0.0;
  cmd_.omega = std::isfinite(t.angular.z) ? t.angular.z : 0.0;
  cmd_at_ = ros::WallTime::now();
  ++cmd_count_;
  cmd_arrived_.notify_all();
}

void SimNode::advertiseServices(ros::NodeHandle& pnh) {
  services_.push_back(
      pnh.advertiseService<vtr_msgs::SimReset::Request, vtr_msgs::SimReset::Response>(
          "reset", [this](vtr_msgs::SimReset::Request& q, vtr_msgs::SimReset::Response& r) {
            try {
              if (!q.changes.empty()) robot_->setChanges(q.changes, q.seed);
              sources::SimReset where{q.at_end != 0, q.along_m, q.lateral_m, q.heading_deg};
              std::future<void> done = robot_->reset(where);
              if (done.wait_for(std::chrono::seconds(30)) != std::future_status::ready)
                throw std::runtime_error("the simulator did not reset in 30 s");
              done.get();
              r.ok = true;
            } catch (const std::exception& e) {
              r.ok = false;
              r.error = e.what();
            }
            return true;
          }));
  services_.push_back(pnh.advertiseService<vtr_msgs::SimMode::Request, vtr_msgs::SimMode::Response>(
      "set_mode", [this](vtr_msgs::SimMode::Request& q, vtr_msgs::SimMode::Response& r) {
        r.ok = q.mode == "pilot" || q.mode == "cmd_vel" || q.mode == "still";
        if (!r.ok) {
          r.error = "mode must be pilot, cmd_vel or still, got '" + q.mode + "'";
          return true;
        }
        std::lock_guard lock(mutex_);
        mode_ = q.mode;
        cmd_ = {};
        return true;
      }));
}

void SimNode::publishCamera(const runtime::StereoInput& in, const ros::Time& stamp) {
  std_msgs::Header header;
  header.stamp = stamp;
  header.frame_id = params_.camera_frame;
  const camera::StereoRig rig = robot_->rig();
  left_info_.publish(cameraInfo(rig, false, header));
  right_info_.publish(cameraInfo(rig, true, header));
  left_.publish(cv_bridge::CvImage(header, "mono8", in.pair.left).toImageMsg());
  right_.publish(cv_bridge::CvImage(header, "mono8", in.pair.right).toImageMsg());
}

void SimNode::publishTruth(const runtime::StereoInput& in, const ros::Time& stamp) {
  if (!in.truth) return;
  nav_msgs::Odometry odom;
  odom.header.stamp = stamp;
  odom.header.frame_id = params_.world_frame;
  odom.child_frame_id = params_.truth_frame;
  odom.pose.pose = poseMsg(in.truth->T_w_v);
  const sources::SimRobotStatus s = robot_->status();
  odom.twist.twist.linear.x = s.v;
  odom.twist.twist.angular.z = s.omega;
  truth_.publish(odom);
  tf_.sendTransform(
      transformMsg(in.truth->T_w_v, stamp.toSec(), params_.world_frame, params_.truth_frame));
  vtr_msgs::SimStatus st;
  st.header.stamp = stamp;
  st.header.frame_id = params_.world_frame;
  st.world = s.world;
  {
    std::lock_guard lock(mutex_);
    st.mode = mode_;
  }
  st.driver = s.driver;
  st.x = s.x;
  st.y = s.y;
  st.yaw = s.yaw;
  st.route_s = s.route_s;
  st.route_lateral_m = s.route_lateral;
  st.route_length_m = s.route_length;
  st.pilot_done = s.pilot_done;
  st.frames = s.frames;
  st.render_ms = s.render_ms;
  status_.publish(st);
}

void SimNode::publish(const runtime::StereoInput& in) {
  const ros::Time stamp(params_.clock_offset_s + in.pair.stamp);
  rosgraph_msgs::Clock clock;
  clock.clock = stamp;
  clock_.publish(clock);
  publishCamera(in, stamp);
  publishTruth(in, stamp);
}

control::VelocityCommand SimNode::command() {
  std::unique_lock lock(mutex_);
  if (mode_ != "cmd_vel") return {};
  const std::uint64_t before = cmd_count_;
  cmd_arrived_.wait_for(lock, std::chrono::duration<double>(params_.cmd_wait_s * params_.pace),
                        [&] { return cmd_count_ != before; });
  if (cmd_count_ == 0 || (ros::WallTime::now() - cmd_at_).toSec() > params_.cmd_timeout_s)
    return {};
  return cmd_;
}

void SimNode::run() {
  while (ros::ok()) {
    std::optional<runtime::StereoInput> in = robot_->next();
    if (!in) break;
    publish(*in);
    runtime::Snapshot drive;
    std::string mode;
    {
      std::lock_guard lock(mutex_);
      mode = mode_;
    }
    drive.mode = mode == "pilot"     ? runtime::Mode::kTeaching
                 : mode == "cmd_vel" ? runtime::Mode::kRepeating
                                     : runtime::Mode::kIdle;
    drive.command = command();
    robot_->afterFrame(drive);
  }
  robot_->close();
}

}  // namespace vtr::ros_edge
