#pragma once
// Configuration of the PathTracker (plain struct with defaults; validated by
// PathTracker's constructor with a message naming the field).
#include <cstddef>
#include <optional>
#include <string>

namespace vtr::control {

struct PathTrackerConfig {
  // Speed.
  double nominal_speed = 0.5;  // m/s, |v| on a straight path with small errors
  double min_speed = 0.05;     // m/s, floor of the schedule while not stopping at the end
  double max_accel = 0.25;     // m/s^2, limit on increasing |v| (start ramp)
  double max_decel = 0.5;      // m/s^2, limit on decreasing |v|
  double stop_decel = 0.25;    // m/s^2, deceleration of the stop profile at the path end
  double max_omega = 0.8;      // rad/s, |omega| limit
  // Speed schedule for curvature: |v| <= sqrt(max_lateral_accel / |kappa|), with the largest
  // |kappa| from the closest point to curvature_lookahead ahead (in the driving direction).
  double max_lateral_accel = 0.1;    // m/s^2
  double curvature_lookahead = 1.5;  // m
  // Speed schedule for errors: factor (1 - |e_y|/lateral_slowdown)(1 - |e_theta|/heading_slowdown)
  // clamped to [min_error_speed_factor, 1].
  double lateral_slowdown = 1.0;  // m
  double heading_slowdown = 0.8;  // rad
  double min_error_speed_factor = 0.3;
  // Steering gains of the law in path_tracker.hpp (per metre driven, so speed-independent).
  // Linearised error dynamics e_y'' + k_heading e_y' + k_lateral e_y = 0 in arc length:
  // k_heading = 2 sqrt(k_lateral) is critical damping (no overshoot from rest).
  double k_lateral = 2.25;                 // 1/m^2
  double k_heading = 3.0;                  // 1/m
  double min_curvature_denominator = 0.2;  // clamp of (1 - kappa e_y) near the singularity
  // End of the path: done when the distance to the end is below goal_tolerance; the stop
  // profile reaches zero speed there.
  double goal_tolerance = 0.03;    // m
  std::size_t search_window = 10;  // segments searched either side of the last closest one
};

/// Describes the first bad value ("min_speed must be in [0, nominal_speed], got 2"), or nothing.
std::optional<std::string> validationError(const PathTrackerConfig& config);

}  // namespace vtr::control
