#pragma once
// Tuning of the obstacle check of a forward repeat (obstacle_guard.hpp): the vehicle's size,
// the corridor ahead it looks into, what counts as in the way, how it slows and stops, and
// what it does when the way stays blocked.
#include <optional>
#include <string>

namespace vtr::navigation {

/// What a repeat does once an obstacle has kept it stopped for wait_timeout_s.
enum class ObstacleReaction {
  kWait,        ///< goes on waiting for it to clear (an operator decides)
  kStop,        ///< ends the pass, stopped for the obstacle
  kReturnHome,  ///< turns back: the route is repeated back to its start from there
};

struct ObstacleConfig {
  bool enabled = true;
  double vehicle_half_width = 0.4;  ///< m, from the vehicle origin to its side
  double vehicle_front = 0.5;       ///< m, from the vehicle origin to its front
  double margin = 0.15;             ///< m added to the half-width either side
  double look_ahead = 6.0;          ///< m ahead of the front, along the route
  double min_height = 0.15;         ///< m above the taught path's ground: lower is ground
  double max_height = 1.6;          ///< m: higher is passed under (roofs, lintels, branches)
  double cell = 0.25;               ///< m, evidence cells along and across the route
  int min_points = 2;               ///< stereo points a cell needs on a frame to be hit
  int confirm_frames = 2;           ///< frames a cell must be hit in to block
  int clear_frames = 5;             ///< frames a blocking cell must be seen empty to clear
  double stop_distance = 0.8;       ///< m, front to obstacle, where the vehicle stands
  double decel = 0.25;              ///< m/s^2, the speed limit's braking towards it
  double wait_timeout_s = 30.0;     ///< s stopped before on_blocked applies
  ObstacleReaction on_blocked = ObstacleReaction::kStop;

  double halfCorridor() const { return vehicle_half_width + margin; }
};

/// Describes the first bad value, or nothing.
std::optional<std::string> validationError(const ObstacleConfig& config);

}  // namespace vtr::navigation
