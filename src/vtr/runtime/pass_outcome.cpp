#include "vtr/runtime/pass_outcome.hpp"

namespace vtr::runtime {

std::string_view toString(PassKind kind) { return kind == PassKind::kTeach ? "teach" : "repeat"; }

std::string_view toString(OutcomeKind kind) {
  switch (kind) {
    case OutcomeKind::kCompleted:
      return "completed";
    case OutcomeKind::kStopped:
      return "stopped";
    case OutcomeKind::kCancelled:
      return "cancelled";
  }
  return "unknown";
}

std::string_view toString(StopCode code) {
  switch (code) {
    case StopCode::kNone:
      return "none";
    case StopCode::kOperator:
      return "operator";
    case StopCode::kWatchdog:
      return "watchdog";
    case StopCode::kSensorFault:
      return "sensor_fault";
    case StopCode::kLocalizationLost:
      return "localization_lost";
    case StopCode::kOffPath:
      return "off_path";
    case StopCode::kStartFailed:
      return "start_failed";
    case StopCode::kMapUnusable:
      return "map_unusable";
    case StopCode::kError:
      return "error";
    case StopCode::kShutdown:
      return "shutdown";
    case StopCode::kSourceEnded:
      return "source_ended";
    case StopCode::kObstacle:
      return "obstacle";
    case StopCode::kTurnedBack:
      return "turned_back";
  }
  return "unknown";
}

StopCode stopCodeOf(navigation::StopReason reason) {
  using navigation::StopReason;
  switch (reason) {
    case StopReason::kNone:
      return StopCode::kNone;
    case StopReason::kLocalizationLost:
      return StopCode::kLocalizationLost;
    case StopReason::kLateralError:
    case StopReason::kHeadingError:
      return StopCode::kOffPath;
    case StopReason::kHandoffNotDone:
    case StopReason::kMapUnusable:
      return StopCode::kMapUnusable;
    case StopReason::kRequested:
      return StopCode::kOperator;
    case StopReason::kInvalidPose:
      return StopCode::kError;
    case StopReason::kObstacle:
      return StopCode::kObstacle;
  }
  return StopCode::kError;
}

}  // namespace vtr::runtime
