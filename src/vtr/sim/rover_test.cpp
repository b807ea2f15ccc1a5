#include "vtr/sim/rover.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "vtr/geometry/rotations.hpp"

namespace vtr::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(Rover, OnA25DegreeSlopeReports25DegreesOfPitch) {
  const double slope = std::tan(25.0 * kDeg);
  Rover rover({}, [slope](double x, double) { return slope * x; });
  rover.place(3.0, 1.0, 0.0);  // facing uphill
  const geometry::YawPitchRoll up = geometry::toYawPitchRoll(rover.pose().linear());
  // Nose up is a negative rotation about the vehicle's y (left) axis.
  EXPECT_NEAR(up.pitch, -25.0 * kDeg, 0.5 * kDeg);
  EXPECT_NEAR(up.roll, 0.0, 0.5 * kDeg);
  EXPECT_NEAR(rover.pose().translation().z(), slope * 3.0, 1e-9);
  rover.place(3.0, 1.0, M_PI / 2);  // across the slope: uphill is on the right
  const geometry::YawPitchRoll across = geometry::toYawPitchRoll(rover.pose().linear());
  EXPECT_NEAR(std::abs(across.roll), 25.0 * kDeg, 0.5 * kDeg);
  EXPECT_NEAR(across.pitch, 0.0, 0.5 * kDeg);
}

TEST(Rover, RespectsSpeedAndAccelerationLimits) {
  RoverConfig config;
  config.slip_speed_sigma = 0.0;
  config.slip_yaw_sigma = 0.0;
  config.lateral_creep_sigma = 0.0;
  Rover rover(config, [](double, double) { return 0.0; });
  rover.place(0, 0, 0);
  rover.step(5.0, 0.0, 0.1);
  EXPECT_NEAR(rover.state().v, config.max_accel * 0.1, 1e-12);
  for (int i = 0; i < 100; ++i) rover.step(5.0, 0.0, 0.1);
  EXPECT_NEAR(rover.state().v, config.max_speed, 1e-12);
  EXPECT_NEAR(rover.state().y, 0.0, 1e-12);
}

TEST(Rover, DrivesACircleOfRadiusVOverOmega) {
  RoverConfig config;
  config.slip_speed_sigma = 0.0;
  config.slip_yaw_sigma = 0.0;
  config.lateral_creep_sigma = 0.0;
  config.max_accel = 1e6;
  config.max_yaw_accel = 1e6;
  Rover rover(config, [](double, double) { return 0.0; });
  rover.place(0, 0, 0);
  const double v = 0.5, omega = 0.25;  // radius 2 m, centre (0, 2)
  for (int i = 0; i < 400; ++i) {
    rover.step(v, omega, 0.05);
    EXPECT_NEAR(std::hypot(rover.state().x, rover.state().y - 2.0), 2.0, 1e-3);
  }
}

TEST(Rover, SlipIsSeeded) {
  auto run = [](std::uint64_t seed) {
    RoverConfig config;
    config.seed = seed;
    Rover rover(config, [](double, double) { return 0.0; });
    rover.place(0, 0, 0);
    for (int i = 0; i < 100; ++i) rover.step(0.5, 0.1, 0.1);
    return rover.state();
  };
  EXPECT_EQ(run(4).x, run(4).x);
  EXPECT_NE(run(4).x, run(5).x);
  EXPECT_NEAR(run(4).x, run(5).x, 0.5);
}

}  // namespace
}  // namespace vtr::sim
