// Obstacles of a pass and solid objects: the rover stops where its body touches an object
// (one collision per push), a seeded obstacle stands on the route, one that clears goes once
// the rover has stood by it, and the teach pilot drives paper-route without touching anything.
#include <gtest/gtest.h>

#include <cmath>

#include "vtr/sim/appearance.hpp"
#include "vtr/sim/simulator.hpp"
#include "vtr/sim/teach_pilot.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::sim {
namespace {

WorldSpec flatStraight() {
  WorldSpec spec;
  spec.name = "flat-straight";
  spec.terrain.roughness = 0.0;
  spec.route_waypoints = {{0, 0}, {60, 0}};
  return spec;
}

SimulatorConfig smallConfig() {
  SimulatorConfig c;
  c.renderer.texture_size = 512;
  c.camera.rig.width = 160;
  c.camera.rig.height = 120;
  c.camera.rig.fx = c.camera.rig.fy = 100;
  c.camera.rig.cx = 80;
  c.camera.rig.cy = 60;
  c.rover.slip_speed_sigma = c.rover.slip_yaw_sigma = c.rover.lateral_creep_sigma = 0.0;
  return c;
}

Obstacle boxAt(double x, double y, bool clears = false) {
  Obstacle o;
  o.object.kind = Object::Kind::kBox;
  o.object.centre = Vec2(x, y);
  o.object.size = {0.6, 0.6, 0.5};
  o.route_s = x;
  o.clears = clears;
  return o;
}

/// Drives straight ahead at 0.5 m/s for `seconds`.
void driveAhead(Simulator& sim, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds / 0.02); ++i) sim.advance(0.5, 0.0, 0.02);
}

TEST(ObstacleSim, TheRoverStopsWhereItsBodyTouchesAnObstacleAndCountsOneCollision) {
  SimulatorConfig c = smallConfig();
  c.appearance.obstacles = {boxAt(10.0, 0.0)};
  Simulator sim(flatStraight(), c);
  driveAhead(sim, 40.0);  // 20 m of commands: it would pass the box at 10 m
  // Body front 0.5 m ahead of the origin, box face 0.3 m before its centre.
  EXPECT_NEAR(sim.state().x, 10.0 - 0.3 - 0.5, 0.05);
  EXPECT_EQ(sim.collisions(), 1u);
  const StepResult r = sim.render();
  ASSERT_TRUE(r.obstacle_clearance_m.has_value());
  EXPECT_LT(*r.obstacle_clearance_m, 0.02);
  EXPECT_EQ(r.collisions, 1u);
}

TEST(ObstacleSim, ARoverBesideAnObstacleDrivesPastIt) {
  SimulatorConfig c = smallConfig();
  c.appearance.obstacles = {boxAt(10.0, 0.75)};  // its edge 0.45 m left, the body's 0.4 m
  Simulator sim(flatStraight(), c);
  driveAhead(sim, 40.0);
  EXPECT_GT(sim.state().x, 18.0);
  EXPECT_EQ(sim.collisions(), 0u);
}

TEST(ObstacleSim, AnObstacleThatClearsGoesOnceTheRoverHasStoodByIt) {
  SimulatorConfig c = smallConfig();
  c.appearance.obstacles = {boxAt(10.0, 0.0, true)};
  c.appearance.obstacles[0].clear_after_s = 3.0;
  Simulator sim(flatStraight(), c);
  driveAhead(sim, 17.0);  // ~8.4 m and 0.12 m of braking: its front 0.7 m from the box
  for (int i = 0; i < 100; ++i) sim.advance(0.0, 0.0, 0.02);  // 2 s standing
  EXPECT_EQ(sim.standingObstacles(), 1u);
  for (int i = 0; i < 100; ++i) sim.advance(0.0, 0.0, 0.02);  // 4 s in all (0.5 s braking)
  EXPECT_EQ(sim.standingObstacles(), 0u);
  driveAhead(sim, 10.0);
  EXPECT_GT(sim.state().x, 11.0);
  EXPECT_EQ(sim.collisions(), 0u);
  sim.render();  // the clearance of the drive up to it, before it went
  driveAhead(sim, 1.0);
  EXPECT_FALSE(sim.render().obstacle_clearance_m.has_value());  // none stands
}

TEST(ObstacleSim, SeededObstaclesStandOnTheRouteOrBesideItAndAreReproducible) {
  const World world(loadWorld("paper-route"));
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Obstacle on = seededObstacle(world, seed, false, false);
    EXPECT_GE(on.route_s, 0.3 * world.route().length());
    EXPECT_LE(on.route_s, 0.75 * world.route().length());
    const RouteProjection p = world.route().project(on.object.centre.x(), on.object.centre.y());
    EXPECT_LE(std::abs(p.lateral), 0.15 + 1e-9) << "seed " << seed;
    const Obstacle side = seededObstacle(world, seed, true, false);
    const RoutePoint at = world.route().at(side.route_s);
    const Vec2 normal(-std::sin(at.heading), std::cos(at.heading));
    const double lateral = normal.dot(side.object.centre - Vec2(at.x, at.y));
    EXPECT_GT(std::abs(lateral), 0.2) << "seed " << seed;   // off the centre line ...
    EXPECT_LT(std::abs(lateral), 0.85) << "seed " << seed;  // ... but in the rover's way
    EXPECT_EQ(seededObstacle(world, seed, true, false).object.centre, side.object.centre);
  }
  AppearanceConfig changes = parseChanges("obstacle-clears", 4);
  ASSERT_EQ(passObstacles(world, changes).size(), 1u);
  EXPECT_TRUE(passObstacles(world, changes).front().clears);
  EXPECT_THROW(parseChanges("obstacles-everywhere", 1), std::invalid_argument);
}

TEST(ObstacleSim, TheTeachPilotDrivesPaperRouteWithoutTouchingAnything) {
  SimulatorConfig c = smallConfig();
  c.rover = RoverConfig{};  // with its slip
  Simulator sim(loadWorld("paper-route"), c);
  TeachPilot pilot(sim.route());
  for (int i = 0; i < 20000; ++i) {
    const PilotCommand cmd = pilot.command(sim.state(), 0.05);
    if (cmd.done) break;
    sim.advance(cmd.v, cmd.omega, 0.05);
  }
  EXPECT_GT(pilot.progress(), sim.route().length() - 0.5);
  EXPECT_EQ(sim.collisions(), 0u);
}

}  // namespace
}  // namespace vtr::sim
