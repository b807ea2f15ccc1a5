#pragma once
// The runtime's commands as values, and their answers (runtime.hpp). A command is accepted
// and runs, or is refused with a code a machine reads (an action server, the console's
// page: "busy", "no_such_route", ...) and a reason a person reads; it runs if and only if it
// was answered accepted.
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "vtr/navigation/repeat_types.hpp"
#include "vtr/navigation/teach_pipeline.hpp"
#include "vtr/runtime/pass_outcome.hpp"

namespace vtr::runtime {

/// Start a teach: the route is a plain name (route_name.hpp), stored as maps/NAME.vtrmap.
struct TeachRequest {
  std::string route;
  bool replace = false;  ///< overwrite an existing route (built beside it, swapped in at the end)
  std::string source;    ///< free text stored in the map (e.g. "dataset kitti 0001")
};

/// Start a repeat of a route in the map folder.
struct RepeatRequest {
  std::string route;
  bool reverse = false;
  navigation::RepeatStart start;  ///< default: the start of the route in the driving direction
  /// Store this pass's experiences (when the config's repeat.experiences.record is also on).
  bool record_experience = true;
  std::string label;    ///< stored with the pass ("repeat 3"); may be empty
  std::string changes;  ///< appearance changes known to the caller ("gravel,lighting")
};

struct EndTeach {};
struct CancelTeach {
  bool discard = true;  ///< remove the partial route; false: keep its finished submaps, unfinished
};
struct Pause {};
struct Resume {};
struct Stop {
  std::string why = "stop requested by the operator";
  StopCode code = StopCode::kOperator;
};

/// Turn back mid-route: the repeat stops where it stands (its pass ends stopped, code
/// turned_back) and a new repeat drives the route back from there, the other way round (a
/// forward repeat back to the route's start, the camera still facing the taught direction as
/// in a reverse repeat; a reverse one on to the route's end).
struct TurnBack {
  std::string why = "turn back requested by the operator";
};

using Command =
    std::variant<TeachRequest, EndTeach, CancelTeach, RepeatRequest, Pause, Resume, Stop, TurnBack>;

/// "start teach", "end teach", "cancel teach", "start repeat", "pause", "resume", "stop",
/// "turn back".
std::string_view commandName(const Command& command);

/// Why a command was refused.
enum class Refusal {
  kNone,            ///< accepted
  kBusy,            ///< a pass is running or paused: end, cancel or stop it first
  kNotTeaching,     ///< end or cancel teach without a teach
  kNothingToPause,  ///< no pass to pause
  kAlreadyPaused,
  kNotPaused,      ///< resume without a paused pass
  kNothingToStop,  ///< stop without a pass
  kInvalidName,    ///< a route name that is not a plain name (route_name.hpp)
  kNoSuchRoute,
  kRouteExists,   ///< teach into an existing route without replace
  kMapUnusable,   ///< the route's store cannot be made, opened or used (corrupt, other rig, busy)
  kSaveFailed,    ///< end teach: the route could not be saved (the pass is stopped)
  kTimedOut,      ///< the processing thread did not take the command in time: it never runs
  kShuttingDown,  ///< the runtime is shutting down
  kNotRepeating,  ///< turn back without a repeat driving (none, paused, still starting)
};

/// "busy", "not_teaching", "nothing_to_pause", "already_paused", "not_paused",
/// "nothing_to_stop", "invalid_name", "no_such_route", "route_exists", "map_unusable",
/// "save_failed", "timed_out", "shutting_down", "not_repeating" ("none" for kNone).
std::string_view toString(Refusal code);

struct CommandResult {
  bool accepted = false;
  Refusal code = Refusal::kNone;
  std::string reason;  ///< why refused, or what happened
  /// The pass the command started (start teach, start repeat) or acted on (0: none).
  PassId pass;
  /// Accepted while the processing thread was busy: it runs before the next frame (stop and
  /// pause only; every other command is refused kTimedOut instead).
  bool pending = false;
  std::optional<navigation::TeachSummary> teach;  ///< end teach: the finished route
  explicit operator bool() const { return accepted; }
};

CommandResult acceptedResult(std::string what, PassId pass = {});
CommandResult refusedResult(Refusal code, std::string why);

}  // namespace vtr::runtime
