#include "vtr/navigation/route_types.hpp"

#include <cmath>
#include <sstream>
#include <utility>

namespace vtr::navigation {

std::optional<std::string> validationError(const RouteManagerConfig& c) {
  const std::pair<const char*, double> positive[] = {
      {"max_unlocalized_distance", c.max_unlocalized_distance},
      {"max_lateral_error", c.max_lateral_error},
      {"max_approach_error", c.max_approach_error},
      {"max_approach_heading_error", c.max_approach_heading_error},
      {"max_heading_error", c.max_heading_error},
      {"end_tolerance", c.end_tolerance}};
  for (const auto& [name, value] : positive) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      std::ostringstream out;
      out << name << " must be a positive number, got " << value;
      return out.str();
    }
  }
  if (c.search_window == 0) return "search_window must be at least 1, got 0";
  return std::nullopt;
}

std::string_view toString(RouteState state) {
  switch (state) {
    case RouteState::kFollowing:
      return "following";
    case RouteState::kHandoffDue:
      return "handoff due";
    case RouteState::kComplete:
      return "complete";
    case RouteState::kStopped:
      return "stopped";
  }
  return "unknown";
}

std::string_view toString(StopReason reason) {
  switch (reason) {
    case StopReason::kNone:
      return "none";
    case StopReason::kLocalizationLost:
      return "localization lost";
    case StopReason::kLateralError:
      return "lateral error";
    case StopReason::kHeadingError:
      return "heading error";
    case StopReason::kHandoffNotDone:
      return "handoff not done";
    case StopReason::kInvalidPose:
      return "invalid pose";
    case StopReason::kRequested:
      return "requested";
    case StopReason::kMapUnusable:
      return "map unusable";
    case StopReason::kObstacle:
      return "obstacle";
  }
  return "unknown";
}

}  // namespace vtr::navigation
