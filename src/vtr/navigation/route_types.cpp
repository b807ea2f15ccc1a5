#include "vtr/navigation/route_types.hpp"

namespace vtr::navigation {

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
  }
  return "unknown";
}

}  // namespace vtr::navigation
