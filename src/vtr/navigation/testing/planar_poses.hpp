#pragma once
// Planar poses for the tests of the start search and the localization policy: a pose at
// (x, y) turned by yaw about z, and the distance between two. Header-only, tests only.
#include <cmath>

#include "vtr/geometry/se3.hpp"

namespace vtr::navigation::testing {

inline geometry::Transform planarPose(double x, double y, double yaw_deg) {
  geometry::Transform T = geometry::Transform::Identity();
  T.linear() =
      Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, geometry::Vec3::UnitZ()).toRotationMatrix();
  T.translation() = geometry::Vec3(x, y, 0.0);
  return T;
}

/// |r| of a^-1 b (m).
inline double distanceBetween(const geometry::Transform& a, const geometry::Transform& b) {
  return (a.inverse() * b).translation().norm();
}

}  // namespace vtr::navigation::testing
