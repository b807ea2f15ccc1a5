#pragma once
// Frame rate and speed of `vtr demo`'s passes (--rate, --speed). The paper processed an image
// every ~0.2 m, so the long run (--long) goes at 5 Hz and 1 m/s: a fifth of the frames of the
// default 10 Hz at 0.5 m/s for the same route.
#include <optional>

#include "vtr/runtime/runtime_config.hpp"

namespace vtr::cli {

struct DemoPace {
  double rate = 10.0;           ///< frames per second of every pass
  std::optional<double> speed;  ///< m/s; none: the teach pilot's default and the config's tracker
};

/// From the flags (0: not given): 10 Hz and the config's speed, or 5 Hz and 1 m/s for the
/// long run.
DemoPace demoPace(double rate, double speed, bool long_run);

/// `config` with the repeat's path tracker at the pace's speed (nominal_speed); its ramps and
/// curvature schedule are kept (the steering gains are per metre, so speed-independent).
runtime::Config pacedConfig(runtime::Config config, const DemoPace& pace);

}  // namespace vtr::cli
