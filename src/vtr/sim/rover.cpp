#include "vtr/sim/rover.hpp"

#include <algorithm>
#include <cmath>

namespace vtr::sim {

using geometry::Vec3;

namespace {

double approach(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

}  // namespace

geometry::Transform settleOnGround(const Rover::HeightFn& ground, double x, double y, double yaw,
                                   double wheelbase, double track) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  // Fit z = a + gx * dx + gy * dy to the contacts (dx, dy relative to the centre).
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (int fx = -1; fx <= 1; fx += 2) {
    for (int fy = -1; fy <= 1; fy += 2) {
      const double lx = 0.5 * fx * wheelbase;
      const double ly = 0.5 * fy * track;
      const double dx = c * lx - s * ly;
      const double dy = s * lx + c * ly;
      const Eigen::Vector3d row(1.0, dx, dy);
      A += row * row.transpose();
      b += row * ground(x + dx, y + dy);
    }
  }
  const Eigen::Vector3d plane = A.ldlt().solve(b);
  const Vec3 n = Vec3(-plane.y(), -plane.z(), 1.0).normalized();
  const Vec3 heading(c, s, 0.0);
  const Vec3 x_v = (heading - heading.dot(n) * n).normalized();
  const Vec3 y_v = n.cross(x_v);
  geometry::Transform T_w_v = geometry::Transform::Identity();
  T_w_v.linear().col(0) = x_v;
  T_w_v.linear().col(1) = y_v;
  T_w_v.linear().col(2) = n;
  T_w_v.translation() = Vec3(x, y, plane.x());
  return T_w_v;
}

Rover::Rover(RoverConfig config, HeightFn ground)
    : config_(config), ground_(std::move(ground)), rng_(config.seed) {}

void Rover::place(double x, double y, double yaw) { state_ = RoverState{x, y, yaw, 0.0, 0.0}; }

void Rover::step(double v_cmd, double omega_cmd, double dt) {
  if (dt <= 0.0) return;
  const double v_target = std::clamp(v_cmd, -config_.max_speed, config_.max_speed);
  const double w_target = std::clamp(omega_cmd, -config_.max_yaw_rate, config_.max_yaw_rate);
  state_.v = approach(state_.v, v_target, config_.max_accel * dt);
  state_.omega = approach(state_.omega, w_target, config_.max_yaw_accel * dt);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double v = state_.v * (1.0 + config_.slip_speed_sigma * unit(rng_));
  const double omega = state_.omega + config_.slip_yaw_sigma * unit(rng_);
  const double creep = std::abs(state_.v) > 1e-3 ? config_.lateral_creep_sigma * unit(rng_) : 0.0;
  // Distance along the ground is v dt; in the plane it shrinks with the slope.
  const geometry::Transform T_w_v = pose();
  const double planar = std::hypot(T_w_v.linear()(0, 0), T_w_v.linear()(1, 0));
  const double mid_yaw = state_.yaw + 0.5 * omega * dt;
  const double ds = v * dt * planar;
  state_.x += ds * std::cos(mid_yaw) - creep * dt * std::sin(mid_yaw);
  state_.y += ds * std::sin(mid_yaw) + creep * dt * std::cos(mid_yaw);
  state_.yaw = std::remainder(state_.yaw + omega * dt, 2.0 * M_PI);
}

geometry::Transform Rover::pose() const {
  return settleOnGround(ground_, state_.x, state_.y, state_.yaw, config_.wheelbase, config_.track);
}

}  // namespace vtr::sim
