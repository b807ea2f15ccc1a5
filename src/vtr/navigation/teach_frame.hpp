#pragma once
// What the teach pass knows about one frame, as the runtime's snapshot carries it (the
// teach counterpart of RepeatFrame, repeat_types.hpp): how much of the route is taught, where
// visual odometry puts the vehicle, and the features it tracked.
#include <cstddef>
#include <optional>
#include <vector>

#include "vtr/geometry/se3.hpp"
#include "vtr/localization/submap_localizer.hpp"
#include "vtr/map/submap_id.hpp"

namespace vtr::navigation {

struct TeachFrame {
  std::size_t index = 0;  ///< frames of the pass before this one
  double timestamp = 0.0;
  std::size_t submaps_written = 0;
  std::optional<map::SubmapId> submap_written;  ///< finished and stored on this frame
  double length_m = 0.0;                        ///< vehicle path length from odometry
  bool tracked = true;  ///< visual odometry measured this frame (not predicted)
  int vo_matches = 0, vo_inliers = 0;
  /// Vehicle pose in v0, the vehicle at the teach's first frame (x forward, y left, z up), from
  /// VO: T_v0_v = T_v_c T_o_c T_c_v, o being the first camera.
  geometry::Transform T_v0_v = geometry::Transform::Identity();
  /// The frame's features; inlier: it continues a VO track from the previous frame.
  std::vector<localization::MatchedFeature> features;
};

}  // namespace vtr::navigation
