#pragma once
// A scripted driver for teach passes that follows the world's route from
// ground truth the way a person with a joystick would: pure pursuit on a
// look-ahead point, about 0.5 m/s, smoothed commands, and a small seeded
// weave (two slow sinusoids) across the route.
#include <cstdint>

#include "vtr/sim/route.hpp"
#include "vtr/sim/rover.hpp"

namespace vtr::sim {

struct TeachPilotConfig {
  double speed = 0.5;             ///< m/s cruise
  double lookahead = 1.5;         ///< metres
  double weave_amplitude = 0.08;  ///< metres
  double weave_wavelength = 9.0;  ///< metres
  double smoothing = 0.3;         ///< seconds, joystick low-pass time constant
  double stop_distance = 0.3;     ///< metres from the end: done
  std::uint64_t seed = 1;
};

struct PilotCommand {
  double v = 0.0;
  double omega = 0.0;
  bool done = false;
};

class TeachPilot {
 public:
  TeachPilot(const Route& route, TeachPilotConfig config = {});
  PilotCommand command(const RoverState& state, double dt);
  /// Progress along the route of the last command, metres.
  double progress() const { return s_; }

 private:
  const Route& route_;
  TeachPilotConfig config_;
  double phase1_ = 0.0;
  double phase2_ = 0.0;
  double s_ = 0.0;
  PilotCommand last_;
};

}  // namespace vtr::sim
