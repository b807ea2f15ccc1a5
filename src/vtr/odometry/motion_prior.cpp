#include "vtr/odometry/motion_prior.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vtr::odometry {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

/// Heading change of a vehicle-frame motion: the rotation of its x axis about z.
double yawOf(const geometry::Transform& T_vprev_v) {
  const geometry::Vec3 x = T_vprev_v.linear().col(0);
  return std::atan2(x.y(), x.x());
}

double ratioOf(double difference, double tolerance) {
  return tolerance > 0.0 ? std::abs(difference) / tolerance : (difference != 0.0 ? 1e9 : 0.0);
}

}  // namespace

geometry::Transform MotionPrior::T_vprev_v() const {
  // The unicycle's arc: the chord at half the heading change.
  const double half = 0.5 * yaw_rad;
  geometry::Transform T = geometry::Transform::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, geometry::Vec3::UnitZ()).toRotationMatrix();
  T.translation() = geometry::Vec3(along_m * std::cos(half), along_m * std::sin(half), 0.0);
  return T;
}

geometry::Transform MotionPrior::T_prev_c() const { return T_v_c.inverse() * T_vprev_v() * T_v_c; }

MotionDisagreement compare(const MotionPrior& prior, const geometry::Transform& T_prev_c) {
  const geometry::Transform T_vprev_v = prior.T_v_c * T_prev_c * prior.T_v_c.inverse();
  const geometry::Transform predicted = prior.T_vprev_v();
  MotionDisagreement d;
  d.along_m = T_vprev_v.translation().x() - predicted.translation().x();
  d.lateral_m = T_vprev_v.translation().y() - predicted.translation().y();
  d.yaw_rad = std::remainder(yawOf(T_vprev_v) - prior.yaw_rad, 2.0 * M_PI);
  d.ratio = std::max({ratioOf(d.along_m, prior.along_tolerance_m),
                      ratioOf(d.lateral_m, prior.lateral_tolerance_m),
                      ratioOf(d.yaw_rad, prior.yaw_tolerance_rad)});
  return d;
}

std::string MotionDisagreement::text() const {
  char out[160];
  std::snprintf(out, sizeof out,
                "%.1f x its tolerance from the commanded motion (along %+.1f cm, sideways %+.1f "
                "cm, yaw %+.1f deg)",
                ratio, along_m * 100.0, lateral_m * 100.0, yaw_rad * kRadToDeg);
  return out;
}

}  // namespace vtr::odometry
