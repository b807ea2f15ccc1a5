#pragma once
// The motion the vehicle was commanded to make since the last frame, and how far its true
// motion may lie from it: a unicycle (v, omega) held over dt, with tolerances for slip,
// terrain and the command's change during the interval, in the vehicle frame v (x forward,
// y left, z up). Visual odometry searches around it, refuses a fit that disagrees with it and
// predicts by it through a bad frame (visual_odometry.hpp). Vertical motion, pitch and roll are
// not predicted (the terrain moves them) and not checked.
#include <string>

#include "vtr/geometry/se3.hpp"

namespace vtr::odometry {

struct MotionPrior {
  geometry::Transform T_v_c = geometry::Transform::Identity();  ///< the camera on the vehicle
  double along_m = 0.0;  ///< forward distance (v dt; < 0 backwards)
  double yaw_rad = 0.0;  ///< heading change (omega dt, + left)
  double along_tolerance_m = 0.0;
  double lateral_tolerance_m = 0.0;
  double yaw_tolerance_rad = 0.0;

  /// The vehicle's motion on the arc: T_vprev_v.
  geometry::Transform T_vprev_v() const;
  /// The camera's: T_prev_c = T_c_v T_vprev_v T_v_c.
  geometry::Transform T_prev_c() const;
};

/// How a measured camera motion T_prev_c lies from the prior, in the vehicle frame.
struct MotionDisagreement {
  double along_m = 0.0;    ///< measured - predicted forward distance
  double lateral_m = 0.0;  ///< measured sideways motion (the arc's own is predicted)
  double yaw_rad = 0.0;    ///< measured - predicted heading change
  /// The largest of |difference| / tolerance over the three: > 1 disagrees.
  double ratio = 0.0;
  /// "2.1 x its tolerance from the commanded motion (along +0.4 cm, sideways -0.1 cm, yaw
  /// +2.3 deg)".
  std::string text() const;
};

MotionDisagreement compare(const MotionPrior& prior, const geometry::Transform& T_prev_c);

}  // namespace vtr::odometry
