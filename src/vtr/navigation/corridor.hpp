#pragma once
// The taught path ahead of the vehicle as the obstacle check sees it: the teach's vehicle
// poses (z up from the ground they stood on, x along the path) in the current submap's frame
// m, each with its distance along the route. A point is placed by the nearest pose: how far
// along the route, how far to the left of the path and how high above the ground the teach
// drove on, so a hill, a ramp or a 27 degree slope ahead is ground, not an obstacle.
//
//     route_s = s_k + x,  lateral = y,  height = z   of p_v = T_v_m(k) p_m
#include <cstddef>
#include <optional>
#include <vector>

#include "vtr/geometry/se3.hpp"

namespace vtr::navigation {

struct CorridorPose {
  geometry::Transform T_m_v = geometry::Transform::Identity();
  double route_s = 0.0;  ///< m along the route (driving direction)
};

/// A point in the corridor's terms.
struct CorridorPlace {
  double route_s = 0.0;
  double lateral = 0.0;  ///< m, + left of the path
  double height = 0.0;   ///< m above the taught ground
};

class Corridor {
 public:
  Corridor() = default;
  /// Poses in order of route_s (increasing). Throws std::invalid_argument otherwise.
  explicit Corridor(std::vector<CorridorPose> poses);

  bool empty() const { return poses_.empty(); }
  double begin() const { return poses_.empty() ? 0.0 : poses_.front().route_s; }
  double end() const { return poses_.empty() ? 0.0 : poses_.back().route_s; }
  /// Where p_m lies; none when its nearest pose is an end pose and it lies beyond it.
  std::optional<CorridorPlace> locate(const geometry::Vec3& p_m) const;
  /// The point at a place (its nearest pose by route_s). Requires !empty().
  geometry::Vec3 pointAt(const CorridorPlace& place) const;

 private:
  std::vector<CorridorPose> poses_;
  std::vector<geometry::Transform> T_v_m_;
};

}  // namespace vtr::navigation
