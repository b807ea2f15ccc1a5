#pragma once
// The navigation runtime (design.md section 6): one object per robot session that owns the
// mode, takes commands and frames from any thread, runs the teach and repeat pipelines on a
// processing thread of its own, sends velocity commands to a sink and hands a snapshot per
// frame to observers. The CLI, a ROS node and the browser console are edges on it; a
// session (session/session.hpp) pairs it with one frame source.
//
//   camera thread ── push(frame) ──> [newest-wins slot] ──> processing thread
//   operator ── execute(Command) / submit ──> [command queue] ─┘   │
//                      (executed between frames, answered)         ├─> CommandSink (v, omega)
//                                                                  └─> observers (snapshot,
//                                                                      pass outcome)
//
// Modes: idle ─startTeach─> teaching ─endTeach / cancelTeach─> idle
//        idle ─startRepeat─> repeating ─end of route─> idle
//        teaching / repeating ─pause─> paused ─resume─> (back)
//        teaching / repeating / paused ─stop, safety stop, watchdog, error─> stopped
//        stopped ─startTeach / startRepeat─> (a new pass)
// Every pass gets an id (1, 2, ...) and ends with a typed PassOutcome (pass_outcome.hpp):
// completed, stopped with a code, or cancelled, told to every observer and kept as the last
// outcome. A command that does not fit the mode is refused with a code and a reason
// (CommandResult), never ignored, and a command runs if and only if it was answered accepted:
// one the processing thread has not begun within command_timeout_s is refused kTimedOut and
// dropped (stop and pause jump the queue and are answered accepted, pending, instead). The
// command sink gets zero on every stop, pause, end of route and error, and never a NaN.
//
// Routes are plain names (route_name.hpp), stored as `maps/NAME.vtrmap`; nothing a client
// sends reaches a file outside the map folder.
//
// Frames: FrameDelivery::kNewestWins (a live camera) never blocks push(); a frame arriving
// while another waits replaces it (counted as dropped), so at most one frame waits.
// kEveryFrame (a recording, the deterministic simulator) makes push() wait until the
// previous frame has been taken, and flush() waits until every pushed frame is processed.
// Stamps that do not increase are rejected and counted. While repeating, no frame for
// RuntimeConfig::watchdog_s is a safety stop.
//
// Threads: the runtime starts, names and joins its threads: the processing thread, one per
// kLatest observer and the preload worker of the repeat. Every wait has a timeout, and every
// join: shutdown ends within shutdown_timeout_s + 0.4 s even with an observer blocked
// forever (such a thread is left to end on its own; it owns what it touches).
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vtr/runtime/command.hpp"
#include "vtr/runtime/observer.hpp"
#include "vtr/runtime/pass.hpp"
#include "vtr/runtime/runtime_config.hpp"

namespace vtr::runtime {

struct RuntimeSetup {
  std::filesystem::path maps = ".";  ///< folder of routes, one `<route>.vtrmap` each
  camera::StereoRig rig;             ///< the rectified stereo camera
  geometry::Transform T_v_c = geometry::Transform::Identity();  ///< camera mount on the vehicle
  Config config;
  std::shared_ptr<CommandSink> sink;     ///< may be null (nothing to command, e.g. open loop)
  std::shared_ptr<PassFactory> factory;  ///< null: the real pipelines (makePipelineFactory)
};

enum class PushResult {
  kAccepted,         ///< will be processed (unless a newer frame replaces it)
  kReplacedWaiting,  ///< accepted; the frame that was waiting was dropped
  kRejectedStamp,    ///< stamp not after the previous frame's, or not finite
  kTimedOut,         ///< kEveryFrame: the previous frame was not taken in time
  kShutDown,         ///< the runtime is shutting down
};

class Runtime {
 public:
  /// Starts the processing thread. Throws std::invalid_argument for a bad config or rig.
  explicit Runtime(RuntimeSetup setup);
  /// Stops any pass (zero command), then joins every thread (bounded, see above).
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  /// Any thread: runs `command` between frames and answers; waits at most
  /// command_timeout_s (then refused kTimedOut, never run; stop and pause: pending).
  CommandResult execute(const Command& command);
  /// The same without waiting: `done` gets the answer once, on the processing thread (or on
  /// this one when the runtime is shutting down). A command the processing thread takes
  /// later than command_timeout_s after this call is answered kTimedOut and never runs.
  void submit(Command command, std::function<void(const CommandResult&)> done);

  CommandResult startTeach(const TeachRequest& request) { return execute(request); }
  CommandResult endTeach() { return execute(EndTeach{}); }
  /// discard: remove the partial route; otherwise keep its finished submaps, marked unfinished.
  CommandResult cancelTeach(bool discard = true) { return execute(CancelTeach{discard}); }
  CommandResult startRepeat(const RepeatRequest& request) { return execute(request); }
  CommandResult pause() { return execute(Pause{}); }
  CommandResult resume() { return execute(Resume{}); }
  CommandResult stop(const std::string& why = "stop requested by the operator",
                     StopCode code = StopCode::kOperator) {
    return execute(Stop{why, code});
  }
  CommandResult turnBack(const std::string& why = "turn back requested by the operator") {
    return execute(TurnBack{why});
  }

  /// Any thread.
  PushResult push(StereoInput input);
  /// Waits until every pushed frame has been processed; false on timeout.
  bool flush(double timeout_s = 30.0);

  /// Observers may be added and removed at any time, from any thread.
  ObserverId addObserver(std::shared_ptr<Observer> observer);
  /// After it returns the observer is not called again (a kLatest observer's thread is
  /// joined, or left to end on its own after 0.5 s). false: no such observer.
  bool removeObserver(ObserverId id);
  /// The newest snapshot (never null: an idle one before the first frame).
  SnapshotPtr latest() const;
  Mode mode() const;
  /// The map folder.
  const std::filesystem::path& maps() const;
  /// Route names in the map folder.
  std::vector<std::string> routes() const;
  /// The store file of a route: `maps/<name>.vtrmap`. Throws std::invalid_argument naming
  /// the problem for a name that is not a route name (route_name.hpp).
  std::filesystem::path routeFile(const std::string& name) const;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;  ///< shared with the processing thread (bounded join)
};

}  // namespace vtr::runtime
