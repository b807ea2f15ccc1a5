#pragma once
// The route a world is taught along: a smooth 2D curve through the world's
// waypoints (centripetal Catmull-Rom, sampled every `spacing` metres) with
// arc length and ground height, so others can measure lateral error in
// ground truth (design.md section 7: signed distance to the teach path).
#include <Eigen/Core>
#include <vector>

#include "vtr/geometry/se3.hpp"

namespace vtr::sim {

struct RoutePoint {
  double s = 0.0;  ///< metres along the route
  double x = 0.0, y = 0.0, z = 0.0;
  double heading = 0.0;  ///< radians, direction of travel in the x-y plane
};

/// Closest point on the route to a position: s, and the signed lateral
/// offset (positive to the left of the direction of travel).
struct RouteProjection {
  double s = 0.0;
  double lateral = 0.0;
  double heading = 0.0;
};

/// Longest route a world may have (a YAML one or a generated one): its samples take ~1 GB.
inline constexpr double kMaxRouteLengthM = 1e6;

class Route {
 public:
  Route() = default;
  /// Throws std::invalid_argument if fewer than 2 distinct waypoints, a waypoint is not
  /// finite or the route is longer than kMaxRouteLengthM.
  explicit Route(const std::vector<Eigen::Vector2d>& waypoints, double spacing = 0.1);

  double length() const { return points_.empty() ? 0.0 : points_.back().s; }
  const std::vector<RoutePoint>& points() const { return points_; }
  const std::vector<Eigen::Vector2d>& waypoints() const { return waypoints_; }
  /// Interpolated point at arc length s (clamped to the route).
  RoutePoint at(double s) const;
  RouteProjection project(double x, double y) const;
  /// Sets z of every sample from a height function.
  template <typename HeightFn>
  void setHeights(HeightFn height) {
    for (RoutePoint& p : points_) p.z = height(p.x, p.y);
  }

 private:
  std::vector<Eigen::Vector2d> waypoints_;
  std::vector<RoutePoint> points_;
};

}  // namespace vtr::sim
