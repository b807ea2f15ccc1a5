#include "vtr/sim/teach_pilot.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace vtr::sim {

TeachPilot::TeachPilot(const Route& route, TeachPilotConfig config)
    : route_(route), config_(config) {
  std::mt19937_64 rng(config_.seed * 2654435761ULL + 3);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * M_PI);
  phase1_ = phase(rng);
  phase2_ = phase(rng);
}

PilotCommand TeachPilot::command(const RoverState& state, double dt) {
  const RouteProjection here = route_.project(state.x, state.y);
  s_ = here.s;
  const double remaining = route_.length() - here.s;
  if (remaining < config_.stop_distance) return last_ = {0.0, 0.0, true};
  const double s_target = std::min(route_.length(), here.s + config_.lookahead);
  const RoutePoint target = route_.at(s_target);
  const double k = 2.0 * M_PI / config_.weave_wavelength;
  const double weave = config_.weave_amplitude * (0.7 * std::sin(k * s_target + phase1_) +
                                                  0.3 * std::sin(2.3 * k * s_target + phase2_));
  const double tx = target.x - std::sin(target.heading) * weave - state.x;
  const double ty = target.y + std::cos(target.heading) * weave - state.y;
  const double alpha = std::remainder(std::atan2(ty, tx) - state.yaw, 2.0 * M_PI);
  const double distance = std::max(std::hypot(tx, ty), 0.2);
  // Slow for sharp turns and at the end of the route.
  const double v =
      std::min({config_.speed * std::max(0.2, std::cos(alpha)), 0.6 * remaining + 0.05});
  const double omega =
      2.0 * v * std::sin(alpha) / distance + (std::abs(alpha) > 1.2 ? 0.5 * alpha : 0.0);
  const double a = dt / (config_.smoothing + dt);
  last_.v += a * (v - last_.v);
  last_.omega += a * (omega - last_.omega);
  last_.done = false;
  return last_;
}

}  // namespace vtr::sim
