#pragma once
// A skid-steer rover driven by unicycle commands (v, omega): commands are
// limited in speed and acceleration, corrupted by seeded slip (a speed
// scale error, a yaw-rate bias and lateral creep), and integrated in the
// ground plane. The body then settles on the terrain: a plane is fitted to
// the ground under the four wheels, its normal is the vehicle z axis, and
// pitch and roll follow (frame v: x forward, y left, z up, origin on the
// ground between the wheels).
#include <cstdint>
#include <functional>
#include <random>

#include "vtr/geometry/se3.hpp"

namespace vtr::sim {

struct RoverConfig {
  double wheelbase = 0.8;              ///< front-to-rear wheel distance, metres
  double track = 0.7;                  ///< left-to-right wheel distance, metres
  double max_speed = 1.5;              ///< m/s
  double max_yaw_rate = 1.2;           ///< rad/s
  double max_accel = 1.0;              ///< m/s^2
  double max_yaw_accel = 3.0;          ///< rad/s^2
  double slip_speed_sigma = 0.02;      ///< relative speed error (fraction)
  double slip_yaw_sigma = 0.01;        ///< rad/s yaw-rate noise
  double lateral_creep_sigma = 0.005;  ///< m/s sideways slip noise
  std::uint64_t seed = 1;
};

/// Planar state: position on the ground, heading, executed velocities.
struct RoverState {
  double x = 0.0, y = 0.0, yaw = 0.0;
  double v = 0.0, omega = 0.0;
};

class Rover {
 public:
  using HeightFn = std::function<double(double, double)>;
  Rover(RoverConfig config, HeightFn ground);

  void place(double x, double y, double yaw);
  /// Applies (v, omega) for dt seconds (limits, slip, integration).
  void step(double v_cmd, double omega_cmd, double dt);

  const RoverState& state() const { return state_; }
  /// 3D pose of the vehicle frame, settled on the terrain.
  geometry::Transform pose() const;

 private:
  RoverConfig config_;
  HeightFn ground_;
  RoverState state_;
  std::mt19937_64 rng_;
};

/// Vehicle pose settled on the ground at planar (x, y, yaw): least-squares
/// plane through the four wheel contact points.
geometry::Transform settleOnGround(const Rover::HeightFn& ground, double x, double y, double yaw,
                                   double wheelbase, double track);

}  // namespace vtr::sim
