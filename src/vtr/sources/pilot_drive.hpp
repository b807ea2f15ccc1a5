#pragma once
// The one loop that drives the simulator's teach pilot along a world's route (for the teach
// pass in sim_driver.cpp and for recording a dataset with `vtr sim record`): render a frame,
// hand it to the caller, then step the rover's physics with the pilot's commands until the
// next frame.
#include <cstddef>
#include <functional>

#include "vtr/sim/simulator.hpp"
#include "vtr/sim/teach_pilot.hpp"

namespace vtr::sources {

struct PilotDriveLimits {
  double rate = 10.0;           ///< frames per second of simulated time, (0, 100]
  int substeps = 5;             ///< physics steps per frame
  double max_progress_m = 0.0;  ///< > 0: stop once the pilot is this far along the route
  double max_odometer_m = 0.0;  ///< > 0: stop once the rover has driven this far
  std::size_t max_frames = 0;   ///< > 0: at most this many frames
};

struct PilotDriveSummary {
  std::size_t frames = 0;
  double odometer_m = 0.0;                         ///< distance driven (|v| dt summed)
  double max_abs_pitch = 0.0, max_abs_roll = 0.0;  ///< rad, of the rendered poses
};

/// Calls on_frame(frame, render_ms) for every rendered frame. Throws std::invalid_argument
/// for a rate outside (0, 100].
PilotDriveSummary driveTeachPilot(
    sim::Simulator& sim, sim::TeachPilot& pilot, const PilotDriveLimits& limits,
    const std::function<void(sim::StepResult& frame, double render_ms)>& on_frame);

}  // namespace vtr::sources
