#pragma once
// Planar pose of the vehicle in a submap's projection frame p (design.md section 4): the one
// 2D pose type of vtr, used by the map's projection (map::projectTo2d), the path tracker and
// the route manager.
//
// (x, y) is the vehicle origin in the x-y plane of p (the fitted ground plane) and theta
// the yaw of the yaw-pitch-roll decomposition of C_p_v (paper section III-B, eqs. 9-11).
// Reference paths are vectors of these, about 0.5 m apart, in teach order.
#include <cmath>

namespace vtr::geometry {

struct Pose2D {
  double x = 0.0;      // m
  double y = 0.0;      // m
  double theta = 0.0;  // rad, heading of the vehicle x-axis from the p x-axis

  bool isFinite() const { return std::isfinite(x) && std::isfinite(y) && std::isfinite(theta); }
};

}  // namespace vtr::geometry
