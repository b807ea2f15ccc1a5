#pragma once
// Configuration of the navigation runtime (runtime.hpp) and the one configuration of a
// whole robot session: every stage's config struct, as `vtr config` prints it and
// `--config FILE` reads it (vtr/config/config_file.hpp reads it at the edge).
#include "vtr/navigation/front_end.hpp"
#include "vtr/navigation/repeat_types.hpp"
#include "vtr/navigation/teach_pipeline.hpp"
#include "vtr/runtime/sensor_health.hpp"

namespace vtr::runtime {

/// How pushed frames reach the processing thread.
enum class FrameDelivery {
  /// A live camera: push() never waits; a frame arriving while the last is still being
  /// processed replaces the waiting one, which is counted as dropped.
  kNewestWins,
  /// A recording or the deterministic simulator: push() waits until the previous frame
  /// has been processed, so every frame is processed, in order.
  kEveryFrame,
};

struct RuntimeConfig {
  FrameDelivery delivery = FrameDelivery::kNewestWins;
  /// Safety stop when no frame arrived for this long while repeating (s, wall clock); 0 = off.
  double watchdog_s = 0.5;
  /// > 0: every frame is this far apart for the path tracker (a source with a fixed, known
  /// period, e.g. the simulator); 0: dt from the frames' stamps.
  double fixed_frame_dt_s = 0.0;
  /// dt given to the path tracker for the first frame after a start or resume (s).
  double default_frame_dt_s = 0.1;
  /// Longest gap between frames given to the tracker as dt (s); a longer one is clamped.
  double max_frame_dt_s = 1.0;
  /// Longest a command (start, pause, ...) waits for the processing thread (s); a command it
  /// has not begun by then is refused and never runs (stop and pause: they run when it can).
  double command_timeout_s = 10.0;
  /// Longest the shutdown waits for the processing thread to stop its pass (s); observer
  /// threads get 0.4 s more. A thread still busy then is left to end on its own.
  double shutdown_timeout_s = 1.0;
  /// Frames checked before a pass sees them (sensor_health.hpp): skipped, then a stop.
  SensorFaultConfig sensor_faults;
};

/// Every config struct of a session, one section each in the YAML file.
struct Config {
  navigation::FrontEndConfig front_end;  ///< sections `extractor`, `odometry`
  navigation::TeachConfig teach;         ///< section `submap_builder`
  navigation::RepeatConfig
      repeat;             ///< sections `localization`, `tracker`, `route_manager`, `repeat`
  RuntimeConfig runtime;  ///< section `runtime`
};

}  // namespace vtr::runtime
