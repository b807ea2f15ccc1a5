#pragma once
// How a pass ended, typed (runtime.hpp): every pass has an id, and when it ends the runtime
// tells every observer once (Observer::onOutcome) and keeps it as the last outcome in its
// snapshots. A machine reads the kind and the code, a person the reason beside them, so an
// action server or a page can tell "route complete" from "safety stop: watchdog" without
// parsing English (actionlib's GoalStatus plays the same part in ROS).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "vtr/core/strong_id.hpp"
#include "vtr/navigation/route_types.hpp"

namespace vtr::runtime {

/// A pass of this runtime: 1, 2, ... in the order they started; 0 is none.
struct PassIdTag {};
using PassId = StrongId<PassIdTag, std::uint64_t>;

enum class PassKind { kTeach, kRepeat };

enum class OutcomeKind {
  kCompleted,  ///< a repeat reached the end of its route; a teach was ended and saved
  kStopped,    ///< stopped before its end, for the StopCode
  kCancelled,  ///< a teach cancelled by the operator
};

enum class StopCode {
  kNone,              ///< not stopped
  kOperator,          ///< the stop command (an operator, a signal)
  kWatchdog,          ///< no camera frame for too long while repeating
  kSensorFault,       ///< frames bad (black, frozen, missing) or stamps out of order too long
  kLocalizationLost,  ///< driven too far on visual odometry alone
  kOffPath,           ///< lateral or heading error past the route manager's limits
  kStartFailed,       ///< the start was not localized, or is too far from the path
  kMapUnusable,       ///< a submap could not be loaded or handed over to
  kError,             ///< anything else that went wrong (a failed write, an observer failed)
  kShutdown,          ///< the runtime shut down during the pass
  kSourceEnded,       ///< the frame source ended (a recording's last frame) before the route
  kObstacle,          ///< something stayed in the way ahead (navigation/obstacle_guard.hpp)
  kTurnedBack,        ///< turned back (TurnBack): a repeat the other way takes over from there
};

/// "teach", "repeat"; "completed", "stopped", "cancelled"; "none", "operator", "watchdog",
/// "sensor_fault", "localization_lost", "off_path", "start_failed", "map_unusable", "error",
/// "shutdown", "source_ended", "obstacle", "turned_back".
std::string_view toString(PassKind kind);
std::string_view toString(OutcomeKind kind);
std::string_view toString(StopCode code);

/// The stop code of a route manager's stop reason.
StopCode stopCodeOf(navigation::StopReason reason);

/// What a pass did, from what the runtime saw (no ground truth: eval measures that).
struct PassSummary {
  std::size_t frames = 0;    ///< frames the pass processed (skipped faulty frames not counted)
  double first_stamp = 0.0;  ///< of its first and last processed frame (s)
  double last_stamp = 0.0;
  double wall_s = 0.0;      ///< from the start command to the end
  double distance_m = 0.0;  ///< teach: taught length (VO); repeat: driven (VO)
  // Repeat only:
  double localized_fraction = 0.0;   ///< of the distance driven, localized against the map
  double longest_dropout_m = 0.0;    ///< the longest stretch on visual odometry alone
  double max_lateral_error_m = 0.0;  ///< estimated, |lateral error| after the start
  double route_distance_m = 0.0;     ///< along the route when it ended (driving direction)
  double route_length_m = 0.0;
  std::size_t handoffs = 0;
  std::size_t experiences_stored = 0;
  /// What storing the pass's experiences in the map failed at (empty: all stored, or none
  /// asked for): the map is read-only, the disk full, ...
  std::vector<std::string> store_errors;
  // Teach only:
  std::size_t submaps = 0;  ///< written
};

struct PassOutcome {
  PassId pass;
  PassKind kind = PassKind::kRepeat;
  std::string route;
  OutcomeKind outcome = OutcomeKind::kCompleted;
  StopCode code = StopCode::kNone;
  std::string reason;  ///< what happened, in words
  PassSummary summary;
};

}  // namespace vtr::runtime
