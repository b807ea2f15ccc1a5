#pragma once
// PassTrack: one teach or repeat pass as the report sees it, in ground truth (the
// simulator's): positions, distance driven, errors to the teach track, localization,
// what the obstacle check did (detours, stops) and where the pass turned back, pitch and
// roll, and the mean processing cost per stage. Plain data; the figures that draw it are in
// vtr/report/repeat_report.hpp.
#include <string>
#include <utility>
#include <vector>

namespace vtr::eval {

/// One pass as the figures see it (ground truth of the simulator).
struct PassTrack {
  std::string name;
  std::vector<double> x, y;         ///< vehicle position, world, m
  std::vector<double> distance;     ///< m driven
  std::vector<double> lateral;      ///< m, to the teach track (repeats)
  std::vector<double> heading_deg;  ///< deg (repeats)
  std::vector<bool> localized;      ///< repeats
  /// Repeats, per frame: driving a detour around an obstacle (the check's state detouring,
  /// or off the taught path by a detour's offset).
  std::vector<bool> detouring;
  std::vector<double> obstacle_stops_m;  ///< m driven where the pass stopped for an obstacle
  /// m driven where the pass turned back (its frames after are the repeat back).
  std::vector<double> turn_backs_m;
  std::vector<double> pitch_deg, roll_deg;
  std::vector<std::pair<std::string, double>> stage_mean_ms;  ///< per stage
};

}  // namespace vtr::eval
