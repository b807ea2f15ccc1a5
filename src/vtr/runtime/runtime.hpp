#pragma once
// The navigation runtime (design.md section 6): one object per robot session that owns the
// mode, takes commands and frames from any thread, runs the teach and repeat pipelines on a
// processing thread of its own, sends velocity commands to a sink and hands a snapshot per
// frame to observers. The CLI, a ROS node and the browser console are edges on it.
//
//   camera thread ── push(frame) ──> [newest-wins slot] ──> processing thread
//   operator ── startRepeat / pause / stop ... ──> [command queue] ─┘   │
//                      (executed between frames, answered)              ├─> CommandSink (v, omega)
//                                                                       └─> observers (snapshot)
//
// Modes: idle ─startTeach─> teaching ─endTeach / cancelTeach─> idle
//        idle ─startRepeat─> repeating ─end of route─> idle
//        teaching / repeating ─pause─> paused ─resume─> (back)
//        teaching / repeating / paused ─stop, safety stop, watchdog, error─> stopped
//        stopped ─startTeach / startRepeat─> (a new pass)
// A command that does not fit the mode is refused with a reason (CommandResult), never
// ignored. The command sink gets zero on every stop, pause, end of route and error, and
// never a NaN.
//
// Frames: FrameDelivery::kNewestWins (a live camera) never blocks push(); a frame arriving
// while another waits replaces it (counted as dropped), so at most one frame waits.
// kEveryFrame (a recording, the deterministic simulator) makes push() wait until the
// previous frame has been taken, and flush() waits until every pushed frame is processed.
// Stamps that do not increase are rejected and counted. While repeating, no frame for
// RuntimeConfig::watchdog_s is a safety stop.
//
// Threads: the runtime starts, names and joins its threads: the processing thread and one
// per kLatest observer. Every wait has a timeout. Commands wait for the processing thread,
// so they take effect between frames (at most one frame's processing late).
#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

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

struct CommandResult {
  bool accepted = false;
  std::string reason;                             ///< why refused, or what happened
  std::optional<navigation::TeachSummary> teach;  ///< endTeach: the finished route
  explicit operator bool() const { return accepted; }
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
  /// Stops any pass (zero command), then joins every thread.
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  CommandResult startTeach(const TeachRequest& request);
  CommandResult endTeach();
  /// discard: remove the partial route; otherwise keep its finished submaps, marked unfinished.
  CommandResult cancelTeach(bool discard = true);
  CommandResult startRepeat(const RepeatRequest& request);
  CommandResult pause();
  CommandResult resume();
  CommandResult stop(const std::string& why = "stop requested by the operator");

  /// Any thread.
  PushResult push(StereoInput input);
  /// Waits until every pushed frame has been processed; false on timeout.
  bool flush(double timeout_s = 30.0);

  /// Observers may be added at any time, from any thread.
  void addObserver(std::shared_ptr<Observer> observer);
  /// The newest snapshot (never null: an idle one before the first frame).
  SnapshotPtr latest() const;
  Mode mode() const;
  /// Route names in the map folder.
  std::vector<std::string> routes() const;
  /// The store file of a route: `maps/<name>.vtrmap`, or the name itself if it is a path.
  std::filesystem::path routeFile(const std::string& route) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtr::runtime
