#pragma once
// A teach or repeat pass as the runtime drives it (runtime.hpp): frames in, what the pass
// knows after each frame out. Passes are single-threaded; the runtime calls them from its
// processing thread only. PassFactory makes them, so tests can drive the runtime with fakes.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/navigation/executor.hpp"
#include "vtr/navigation/repeat_types.hpp"
#include "vtr/navigation/teach_frame.hpp"
#include "vtr/navigation/teach_pipeline.hpp"
#include "vtr/runtime/command.hpp"
#include "vtr/runtime/runtime_config.hpp"
#include "vtr/runtime/snapshot.hpp"

namespace vtr::runtime {

/// What a pass says about one frame.
struct PassFrame {
  /// The pass's record of the frame, handed on to the snapshot as it is.
  std::shared_ptr<const navigation::RepeatFrame> repeat;
  std::shared_ptr<const navigation::TeachFrame> teach;
  bool sends_command = false;        ///< repeat passes command the vehicle; teach passes do not
  control::VelocityCommand command;  ///< to send (zero while starting, held or stopped)
  StageTimes times;                  ///< pipeline stages only
  enum class End { kRunning, kComplete, kStopped };
  End end = End::kRunning;
  StopCode stop_code = StopCode::kNone;  ///< when kStopped
  std::string stop_reason;               ///< when kStopped
  bool turn_back = false;                ///< the pass asks to turn back (TurnBack) ...
  std::string turn_back_reason;          ///< ... for this
};

class Pass {
 public:
  virtual ~Pass() = default;
  /// One frame; dt = seconds since the previous one. Throws for a frame the pass cannot use
  /// (wrong size, a refused start, a failed map write): the runtime stops the pass with it.
  virtual PassFrame process(const StereoInput& input, double dt) = 0;
  /// Paused: frames are still tracked, nothing is added to a map, the command is zero.
  virtual void setHold(bool hold) = 0;
  /// Safety stop on request: a repeat stops, a teach keeps what it has stored.
  virtual void stop(const std::string& why) = 0;
  /// Teach: closes and saves the route. Returns what happened in a line.
  virtual std::string finish(std::optional<navigation::TeachSummary>& summary) = 0;
  /// Teach: ends without completing (discard: remove the store, else keep it as it is).
  virtual std::string abandon(bool discard) = 0;
  /// What the pass was asked to store in the map and could not (a repeat's experiences: a
  /// read-only map, a full disk), in words; read when the pass ends.
  virtual std::vector<std::string> storeErrors() const { return {}; }
};

class PassFactory {
 public:
  virtual ~PassFactory() = default;
  /// Throws with a message naming the file when the pass cannot begin (the store exists,
  /// the map is corrupt, another rig, a start off the route).
  virtual std::unique_ptr<Pass> makeTeach(const TeachRequest& request,
                                          const std::filesystem::path& store) = 0;
  virtual std::unique_ptr<Pass> makeRepeat(const RepeatRequest& request,
                                           const std::filesystem::path& store) = 0;
};

/// The real passes: navigation::TeachPipeline / RepeatPipeline behind a FrontEnd. The repeat
/// preloads its next submap on `preload` (the runtime's worker; empty: at once).
std::unique_ptr<PassFactory> makePipelineFactory(const camera::StereoRig& rig,
                                                 const geometry::Transform& T_v_c,
                                                 const Config& config,
                                                 navigation::Executor preload = {});

}  // namespace vtr::runtime
