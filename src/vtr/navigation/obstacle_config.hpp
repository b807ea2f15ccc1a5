#pragma once
// Tuning of the obstacle check of a forward repeat (obstacle_guard.hpp): the vehicle's size,
// the corridor ahead it looks into, what counts as in the way, how it slows and stops, what
// it does when the way stays blocked, and how it goes around what leaves room (detour_planner.hpp).
#include <optional>
#include <string>

namespace vtr::navigation {

/// What a repeat does once an obstacle has kept it stopped for wait_timeout_s.
enum class ObstacleReaction {
  kWait,        ///< goes on waiting for it to clear (an operator decides)
  kStop,        ///< ends the pass, stopped for the obstacle
  kReturnHome,  ///< turns back: the route is repeated back to its start from there
};

/// Going around an obstacle that leaves room beside the taught path (detour_planner.hpp).
struct DetourConfig {
  bool enabled = true;
  double max_offset = 1.0;      ///< m either side of the taught path the vehicle may leave it
  double clearance = 0.35;      ///< m planned from the vehicle's side to the nearest point seen
  double ramp_in = 4.0;         ///< m along the route to move out to the offset, at most
  double ramp_out = 3.0;        ///< m along the route to move back onto the taught path
  double along_margin = 0.3;    ///< m at full offset before the obstacle and after it
  double assumed_depth = 0.8;   ///< m the obstacle may reach beyond the farthest point seen
  double max_slope_deg = 25.0;  ///< steepest angle of the offset path to the taught one
  double max_speed = 0.3;       ///< m/s while on the detour
  double step = 0.05;           ///< m between the offsets tried
};

struct ObstacleConfig {
  bool enabled = true;
  double vehicle_half_width = 0.4;  ///< m, from the vehicle origin to its side
  double vehicle_front = 0.5;       ///< m, from the vehicle origin to its front
  double vehicle_rear = 0.5;        ///< m, from the vehicle origin to its back
  double margin = 0.15;             ///< m added to the half-width either side
  double look_ahead = 6.0;          ///< m ahead of the front, along the route
  double min_height = 0.15;         ///< m above the taught path's ground: lower is ground
  double max_height = 1.6;          ///< m: higher is passed under (roofs, lintels, branches)
  double cell = 0.25;               ///< m, evidence cells along and across the route
  int min_points = 2;               ///< stereo points a cell needs on a frame to be hit
  /// Only points the frame before saw at the same place, carried over by VO's motion, within
  /// 3 sigma of their stereo depth and at least persist_m: a stereo mismatch (many in the
  /// dark) moves with the camera, a surface does not.
  bool persistent_only = true;
  double persist_m = 0.02;
  int confirm_frames = 2;        ///< frames a cell must be hit in to block
  int clear_frames = 5;          ///< frames a blocking cell must be seen empty to clear
  double stop_distance = 0.8;    ///< m, front to obstacle, where the vehicle stands
  double decel = 0.25;           ///< m/s^2, the speed limit's braking towards it
  double wait_timeout_s = 30.0;  ///< s stopped before on_blocked applies
  ObstacleReaction on_blocked = ObstacleReaction::kStop;
  DetourConfig detour;

  double halfCorridor() const { return vehicle_half_width + margin; }
};

/// Describes the first bad value, or nothing.
std::optional<std::string> validationError(const ObstacleConfig& config);

}  // namespace vtr::navigation
