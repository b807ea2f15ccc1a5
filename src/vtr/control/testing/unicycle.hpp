#pragma once
// Test helpers for the control module: an exact unicycle integrator, sampled reference
// paths (straight line, circular arc) and a closed-loop runner. Header-only, used by the
// control and navigation tests; not part of the library.
#include <cmath>
#include <cstddef>
#include <vector>

#include "vtr/control/path_tracker.hpp"
#include "vtr/control/pose2d.hpp"
#include "vtr/control/velocity_command.hpp"

namespace vtr::control::testing {

/// Pose after holding (v, omega) for dt, integrated exactly (straight line or circular arc).
inline Pose2D integrateUnicycle(const Pose2D& p, const VelocityCommand& u, double dt) {
  const double dth = u.omega * dt;
  const double ds = u.v * dt;
  // Chord of the arc: length ds * sinc(dth/2), direction theta + dth/2.
  const double half = 0.5 * dth;
  const double chord = std::abs(half) < 1e-9 ? ds : ds * std::sin(half) / half;
  return {p.x + chord * std::cos(p.theta + half), p.y + chord * std::sin(p.theta + half),
          p.theta + dth};
}

/// Poses every `spacing` metres along the x-axis from the origin, heading 0.
inline std::vector<Pose2D> straightPath(double length, double spacing = 0.5) {
  std::vector<Pose2D> poses;
  const auto n = static_cast<std::size_t>(std::llround(length / spacing));
  for (std::size_t i = 0; i <= n; ++i) poses.push_back({double(i) * spacing, 0.0, 0.0});
  return poses;
}

/// Poses every `spacing` metres of arc length on a circle of radius `radius` starting at
/// the origin with heading 0, turning left (radius > 0) or right (radius < 0).
inline std::vector<Pose2D> arcPath(double radius, double length, double spacing = 0.5) {
  std::vector<Pose2D> poses;
  const auto n = static_cast<std::size_t>(std::llround(length / spacing));
  for (std::size_t i = 0; i <= n; ++i) {
    const double phi = double(i) * spacing / radius;  // heading, signed
    poses.push_back({radius * std::sin(phi), radius * (1.0 - std::cos(phi)), phi});
  }
  return poses;
}

/// Path from a start pose and one curvature per segment (1/m), poses `spacing` apart:
/// piecewise circular arcs, headings tangent to the path.
inline std::vector<Pose2D> pathFromCurvatures(const std::vector<double>& kappas,
                                              double spacing = 0.5, Pose2D start = {}) {
  std::vector<Pose2D> poses{start};
  for (const double kappa : kappas) {
    poses.push_back(integrateUnicycle(poses.back(), {spacing, kappa * spacing}, 1.0));
  }
  return poses;
}

struct LoopSample {
  Pose2D pose;            // vehicle pose before the command
  TrackerOutput output;   // tracker output at that pose
  double distance = 0.0;  // metres driven before this sample
};

/// Runs the tracker against a perfect unicycle at 1/dt Hz until it reports done or
/// max_steps pass. Returns one sample per step.
inline std::vector<LoopSample> runClosedLoop(PathTracker& tracker, Pose2D start, double dt,
                                             std::size_t max_steps) {
  std::vector<LoopSample> log;
  Pose2D pose = start;
  double distance = 0.0;
  for (std::size_t k = 0; k < max_steps; ++k) {
    const TrackerOutput out = tracker.step(pose, dt);
    log.push_back({pose, out, distance});
    if (out.done) break;
    distance += std::abs(out.command.v) * dt;
    pose = integrateUnicycle(pose, out.command, dt);
  }
  return log;
}

}  // namespace vtr::control::testing
