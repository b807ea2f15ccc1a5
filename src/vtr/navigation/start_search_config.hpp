#pragma once
// Tuning of the repeat's start search (start_search.hpp).
#include <optional>
#include <string>

namespace vtr::navigation {

struct StartSearchConfig {
  int max_frames = 40;            ///< frames standing still before the start is refused
  int hypotheses_per_frame = 10;  ///< searches per frame
  int neighbours = 1;             ///< submaps either side of the start submap also tried
  double lateral_m = 0.25;        ///< hypotheses moved across the path in steps of this
  int lateral_steps = 4;          ///< steps either side (+-1.0 m)
  double heading_deg = 5.0;       ///< and turned in steps of this
  int heading_steps = 3;          ///< steps either way (+-15 deg)
  int agree_min_inliers = 25;     ///< inliers of each of two agreeing estimates
  double agree_m = 0.05;          ///< two estimates agree within this translation
  double agree_deg = 1.0;         ///< and this rotation
};

/// Describes the first bad value, or nothing.
std::optional<std::string> validationError(const StartSearchConfig& config);

}  // namespace vtr::navigation
