#include "vtr/sources/pilot_drive.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "vtr/geometry/rotations.hpp"

namespace vtr::sources {

PilotDriveSummary driveTeachPilot(
    sim::Simulator& sim, sim::TeachPilot& pilot, const PilotDriveLimits& l,
    const std::function<void(sim::StepResult& frame, double render_ms)>& on_frame) {
  if (!(l.rate > 0.0 && l.rate <= 100.0))
    throw std::invalid_argument("--rate must be in (0, 100] frames per second");
  const double dt = (1.0 / l.rate) / l.substeps;  // as 0.1 / 5: the passes stay bit-identical
  PilotDriveSummary s;
  for (bool done = false; !done && (l.max_frames == 0 || s.frames < l.max_frames); ++s.frames) {
    const auto start = std::chrono::steady_clock::now();
    sim::StepResult r = sim.render();
    const double render_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const geometry::YawPitchRoll ypr = geometry::toYawPitchRoll(r.T_w_v.linear());
    s.max_abs_pitch = std::max(s.max_abs_pitch, std::abs(ypr.pitch));
    s.max_abs_roll = std::max(s.max_abs_roll, std::abs(ypr.roll));
    on_frame(r, render_ms);
    for (int k = 0; k < l.substeps && !done; ++k) {
      const sim::PilotCommand cmd = pilot.command(sim.state(), dt);
      done = cmd.done || (l.max_progress_m > 0 && pilot.progress() >= l.max_progress_m) ||
             (l.max_odometer_m > 0 && s.odometer_m >= l.max_odometer_m);
      sim.advance(cmd.v, cmd.omega, dt);
      s.odometer_m += std::abs(sim.state().v) * dt;
    }
  }
  return s;
}

}  // namespace vtr::sources
