#pragma once
// Teach and repeat passes in the simulator, for `vtr teach --sim`, `vtr repeat --sim`,
// `vtr demo`, the tests and the benchmarks: a session (session/session.hpp) on the simulator
// robot (sources/sim_robot.hpp) for the length of one pass, the same session `vtr console`
// runs for as long as it lives. The robot renders each frame, the runtime processes it
// (lockstep, FrameDelivery::kEveryFrame: the passes are deterministic), and the rover drives
// by the result before the next frame is rendered.
//
//   teach:  TeachPilot ──> rover ──> render ──> Runtime (teach) ──> map store
//   repeat: render ──> Runtime (repeat) ──> (v, omega) ──> rover ──> render ...
//           observers: metrics (eval), CSV log, progress line
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vtr/navigation/teach_pipeline.hpp"
#include "vtr/observers/repeat_observers.hpp"
#include "vtr/passes/stop_check.hpp"
#include "vtr/runtime/runtime_config.hpp"
#include "vtr/session/session.hpp"
#include "vtr/sim/appearance.hpp"
#include "vtr/sim/world.hpp"
#include "vtr/sources/frame_faults.hpp"
#include "vtr/sources/sim_robot.hpp"

namespace vtr::passes {

using Observers = std::vector<std::shared_ptr<runtime::Observer>>;

struct SimTeachOptions {
  double max_length_m = 0.0;   ///< > 0: teach only the route's first metres
  std::size_t max_frames = 0;  ///< > 0: at most this many frames
  double speed = 0.5;          ///< teach pilot speed, m/s
  double rate = 10.0;          ///< frames per second
  std::string label = "teach";
  bool replace = true;   ///< overwrite an existing map store
  bool progress = true;  ///< progress line on stderr
  runtime::Config config;
  StopPtr stop;  ///< checked between frames: stops the teach, keeping its finished submaps
};

struct SimTeachResult {
  navigation::TeachSummary summary;
  std::vector<io::StampedPose> gt;  ///< true T_w_v per frame
  eval::PassTrack track;
  double wall_s = 0.0;
};

/// Teaches `world` into `map`. Throws std::runtime_error (or MapStoreError) naming the file
/// when the teach cannot start or fails, runtime::Interrupted when stopped by options.stop.
SimTeachResult teachInSim(const sim::WorldSpec& world, const std::filesystem::path& map,
                          const SimTeachOptions& options, const Observers& observers = {});

struct SimRepeatOptions {
  std::string name = "repeat";
  std::filesystem::path map;
  std::string changes = "none";
  std::optional<sim::AppearanceConfig> appearance;  ///< when set, used instead of `changes`
                                                    ///< (e.g. a pass of sim::driftSeries)
  std::uint64_t seed = 2;
  double rate = 10.0;  ///< frames per second (the repeat's speed is config.repeat.tracker)
  bool reverse = false;
  /// Turn back (runtime::TurnBack) once this far along the route, as a fraction of its
  /// length: the pass goes on as the repeat back, and completes back at its start.
  std::optional<double> turn_back_at;
  double start_lateral = 0.3;      ///< m to the left of the route's start
  double start_heading_deg = 5.0;  ///< degrees
  std::filesystem::path log_csv;   ///< per-frame log, empty: none
  bool progress = true;
  runtime::Config config;
  StopPtr stop;  ///< checked between frames: aborts the pass (runtime::Interrupted)
  /// Between the renderer and the runtime (e.g. a sources::FaultInjector).
  sources::FrameFilter filter;
  /// Attaches an edge to the pass's session before the repeat starts (a console, for the
  /// overhead benchmark); what it returns lives until the pass has ended.
  std::function<std::shared_ptr<void>(session::Session&, sources::SimRobot&)> attach;
};

/// Repeats `options.map` closed loop in `world`, measured against the teach ground truth.
/// Throws navigation::RepeatRefused when the repeat is refused before it starts (missing or
/// corrupt map, another rig); a start that does not localize ends the pass as a stop.
/// Throws runtime::Interrupted when stopped by options.stop.
observers::RepeatResult repeatInSim(const sim::WorldSpec& world,
                                    const std::vector<io::StampedPose>& teach_gt,
                                    const SimRepeatOptions& options,
                                    const Observers& observers = {});

}  // namespace vtr::passes
