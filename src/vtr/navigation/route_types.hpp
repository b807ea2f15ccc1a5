#pragma once
// Plain types of the route manager (route_manager.hpp): submap key, states, stop reasons,
// configuration, per-frame observation and status.
#include <compare>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>

#include "vtr/control/pose2d.hpp"
#include "vtr/core/strong_id.hpp"

namespace vtr::navigation {

/// Key of a submap in the route. Deliberately independent of how submaps are stored: the
/// repeat pipeline builds it from the map store's id, RouteSubmapId{map_id.value}.
struct RouteSubmapIdTag {};
using RouteSubmapId = StrongId<RouteSubmapIdTag, std::int64_t>;

enum class RouteState {
  kFollowing,   // driving on the current submap
  kHandoffDue,  // passed the middle of the current path: load and swap in the next submap
  kComplete,    // reached the last pose of the route: zero velocity from now on
  kStopped,     // safety stop: zero velocity from now on, see StopReason
};

enum class StopReason {
  kNone,
  kLocalizationLost,  // driven too far on VO alone
  kLateralError,      // too far from the reference path
  kHeadingError,      // heading too far from the reference heading
  kHandoffNotDone,    // reached the end of a path while the next submap was still missing
  kInvalidPose,       // a non-finite pose or a negative distance step was fed in
  kRequested,         // RouteManager::stop() (operator or pipeline)
  kMapUnusable,       // a submap of the route could not be loaded (corrupt, unreadable)
  kObstacle,          // something stayed in the way ahead (obstacle_guard.hpp)
};

std::string_view toString(RouteState state);
std::string_view toString(StopReason reason);

struct RouteManagerConfig {
  // m driven on VO alone before a stop. VO drifts 1-1.5 % on paper-route (docs/benchmarks.md),
  // so 15 m of VO alone stays within ~0.2 m, half of max_lateral_error; the paper's rover was
  // carried through the hills (gravel moved, blur) by VO the same way (~9 m dropouts here).
  double max_unlocalized_distance = 15.0;
  double max_lateral_error = 0.75;  // m from the reference path
  // m from it at the start (repeat.max_start_distance_m): from a start farther off than
  // max_lateral_error the limit closes in behind the vehicle as it converges.
  double max_approach_error = 1.5;
  // rad from the path's heading while approaching it from such a start (the tracker turns in
  // to the path at up to ~35 degrees from 1 m off); then max_heading_error again.
  double max_approach_heading_error = 50.0 * std::numbers::pi / 180.0;
  double max_heading_error = 30.0 * std::numbers::pi / 180.0;  // rad
  // m before the route's last pose that counts as arrived. Keep it >= the path tracker's
  // goal_tolerance (its stop profile reaches zero speed there), so the end is not cut short.
  double end_tolerance = 0.03;
  std::size_t search_window = 10;  // segments searched either side of the last closest one
};

/// Describes the first bad value ("end_tolerance must be a positive number, got 0"), or nothing.
std::optional<std::string> validationError(const RouteManagerConfig& config);

/// What the repeat pipeline knows about the vehicle this frame.
struct RouteObservation {
  control::Pose2D pose_p;      // vehicle in the current submap's projection frame p
  bool localized = true;       // localized against the current submap (false: VO only)
  double distance_step = 0.0;  // m driven since the previous observation (from VO), >= 0
  // The path followed is the reference path moved sideways by a detour (detour_profile.hpp):
  // its offset at the vehicle (m, + left) and its angle to the reference (rad). The lateral
  // and heading limits hold against it.
  double path_offset = 0.0;
  double path_offset_heading = 0.0;
};

struct RouteStatus {
  RouteState state = RouteState::kFollowing;
  RouteSubmapId submap;               // current submap: the frame of pose_p
  std::size_t route_index = 0;        // its position in the route (teach order)
  std::optional<RouteSubmapId> next;  // the submap to hand over to, when kHandoffDue
  std::size_t closest_pose = 0;       // closest reference pose of the current path
  double s = 0.0;                     // arc length of the closest point on the current path
  double lateral_error = 0.0;         // m, + left of the path
  double heading_error = 0.0;         // rad
  double distance_to_path = 0.0;      // m, to the path polyline
  double path_offset = 0.0;           // m, + left: a detour's offset from it (0 on the path)
  double distance_to_path_end = 0.0;  // m left on the current path in the driving direction
  double unlocalized_distance = 0.0;  // m driven since the last localized frame
  StopReason stop_reason = StopReason::kNone;
  std::string message;  // why it stopped, for the log
};

}  // namespace vtr::navigation
