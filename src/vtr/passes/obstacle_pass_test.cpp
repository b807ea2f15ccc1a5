// Closed loop through the rendered images: a box across the taught path (no room to go
// around within obstacles.detour.max_offset) stops the repeat before it (never touching it)
// and the repeat drives on and completes once the box is removed; a box that stays ends the
// pass, stopped for the obstacle, after obstacles.wait_timeout_s, or, with on_blocked
// return_home, turns the rover back to the start; a box that leaves room is driven around
// and the rover is back on the taught path soon after it; a turn back half way brings it
// back to the start on the taught path.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <iostream>

#include "vtr/passes/sim_passes.hpp"
#include "vtr/passes/testing/shared_teach.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::passes {
namespace {

namespace fs = std::filesystem;
constexpr double kTeachLength = 24.0;
constexpr double kBoxAt = 15.0;  // m along the route

struct Taught {
  sim::WorldSpec world = sim::loadWorld("paper-route");
  testing::SharedTeach teach = testing::sharedTeach(
      "paper-route", kTeachLength,
      fs::temp_directory_path() / ("vtr_obstacle_pass_" + std::to_string(::getpid()) + ".vtrmap"));
};

const Taught& taught() {
  static const Taught t;
  return t;
}

/// A box 0.6 m along the route, `width` across, its centre `left` of the route.
sim::Obstacle boxOnTheRoute(const sim::WorldSpec& spec, bool clears, double width = 1.3,
                            double left = 0.0) {
  const sim::World world(spec);
  const sim::RoutePoint at = world.route().at(kBoxAt);
  sim::Obstacle o;
  o.object.kind = sim::Object::Kind::kBox;
  o.object.centre =
      sim::Vec2(at.x - std::sin(at.heading) * left, at.y + std::cos(at.heading) * left);
  o.object.yaw = at.heading;
  o.object.size = {0.6, width, 0.5};  // across: 0.65 m either side needs a 1.4 m offset
  o.object.surface.material = sim::Material::kConcrete;
  o.route_s = kBoxAt;
  o.clears = clears;
  o.clear_after_s = 3.0;
  return o;
}

observers::RepeatResult repeatWithBox(bool clears, bool return_home = false) {
  const Taught& t = taught();
  SimRepeatOptions o;
  o.map = t.teach.map;
  o.changes = clears ? "obstacle-clears (test box)" : "obstacle (test box)";
  sim::AppearanceConfig appearance;
  appearance.obstacles = {boxOnTheRoute(t.world, clears)};
  o.appearance = appearance;
  o.progress = false;
  o.config.repeat.obstacles.wait_timeout_s = 4.0;
  if (return_home) o.config.repeat.obstacles.on_blocked = navigation::ObstacleReaction::kReturnHome;
  return repeatInSim(t.world, t.teach.gt, o);
}

/// The true distance from the route's start where the repeat ended.
double endFromStart(const observers::RepeatResult& r, const Taught& t) {
  return (r.gt.back().T.translation() - t.teach.gt.front().T.translation()).head<2>().norm();
}

TEST(ObstaclePass, StopsBeforeABoxAndCompletesOnceItIsRemoved) {
  const eval::RepeatSummary s = repeatWithBox(true).summary;
  std::cout << "box that clears: " << s.outcome << ", " << s.obstacle_stops
            << " stops, closest approach " << s.closest_approach_m.value_or(-1) << " m\n";
  EXPECT_TRUE(s.completed) << s.outcome;
  EXPECT_EQ(s.obstacle_stops, 1u);
  EXPECT_EQ(s.collisions, 0u);
  ASSERT_TRUE(s.closest_approach_m.has_value());
  EXPECT_GE(*s.closest_approach_m, 0.5);  // stopped at least 0.5 m before contact ...
  EXPECT_LE(*s.closest_approach_m, 1.2);  // ... for the box, not far off
  EXPECT_LT(s.lateral.max, 0.4);
}

TEST(ObstaclePass, ABoxThatStaysEndsThePassStoppedForTheObstacle) {
  const eval::RepeatSummary s = repeatWithBox(false).summary;
  EXPECT_FALSE(s.completed);
  EXPECT_NE(s.outcome.find("obstacle"), std::string::npos) << s.outcome;
  EXPECT_EQ(s.obstacle_stops, 1u);
  EXPECT_EQ(s.collisions, 0u);
  ASSERT_TRUE(s.closest_approach_m.has_value());
  EXPECT_GE(*s.closest_approach_m, 0.5);
  EXPECT_NEAR(s.distance_m, kBoxAt - 0.3 - 0.5 - 0.8, 0.5);  // its face, the front, the stop
}

TEST(ObstaclePass, ABoxThatStaysTurnsTheRoverBackHomeWithReturnHome) {
  const observers::RepeatResult r = repeatWithBox(false, true);
  const eval::RepeatSummary& s = r.summary;
  std::cout << "return home: " << s.outcome << ", " << s.distance_m << " m, lateral RMS "
            << s.lateral.rms << " m, ended " << endFromStart(r, taught()) << " m from the start\n";
  EXPECT_TRUE(s.completed) << s.outcome;  // the repeat back reached the route's start
  EXPECT_EQ(s.collisions, 0u);
  EXPECT_GE(s.closest_approach_m.value_or(0.0), 0.5);
  EXPECT_NEAR(s.distance_m, 2.0 * (kBoxAt - 0.3 - 0.5 - 0.8), 1.0);
  EXPECT_LT(endFromStart(r, taught()), 0.3);
  EXPECT_LT(s.lateral.max, 0.4);
}

TEST(ObstaclePass, ABoxThatLeavesRoomIsDrivenAroundAndTheRoverRejoinsThePath) {
  const Taught& t = taught();
  SimRepeatOptions o;
  o.map = t.teach.map;
  o.changes = "obstacle-side (test box)";
  sim::AppearanceConfig appearance;
  appearance.obstacles = {boxOnTheRoute(t.world, false, 0.5, 0.45)};  // near edge 0.2 m left
  o.appearance = appearance;
  o.progress = false;
  const observers::RepeatResult r = repeatInSim(t.world, t.teach.gt, o);
  const eval::RepeatSummary& s = r.summary;
  std::cout << "detour: " << s.outcome << ", " << s.detours << " detours, closest approach "
            << s.closest_approach_m.value_or(-1) << " m, back on the path "
            << s.rejoin_m.value_or(-1) << " m past it, lateral max " << s.lateral.max << " m\n";
  EXPECT_TRUE(s.completed) << s.outcome;
  EXPECT_EQ(s.detours, 1u);
  EXPECT_EQ(s.obstacle_stops, 0u);
  EXPECT_EQ(s.collisions, 0u);
  ASSERT_TRUE(s.closest_approach_m.has_value());
  EXPECT_GE(*s.closest_approach_m, 0.15);  // planned 0.35 m from the nearest point seen
  EXPECT_GE(s.lateral.max, 0.4);           // it did go around (planned 0.2 + 0.4 + 0.35)
  EXPECT_LE(s.lateral.max, 1.1);           // within obstacles.detour.max_offset and a margin
  ASSERT_TRUE(s.rejoin_m.has_value());
  EXPECT_LE(*s.rejoin_m, 5.0);  // back within 0.10 m of the taught path 5 m past it
}

TEST(ObstaclePass, ATurnBackHalfWayBringsTheRoverBackToTheStart) {
  const Taught& t = taught();
  SimRepeatOptions o;
  o.map = t.teach.map;
  o.progress = false;
  o.turn_back_at = 0.5;
  const observers::RepeatResult r = repeatInSim(t.world, t.teach.gt, o);
  const eval::RepeatSummary& s = r.summary;
  EXPECT_TRUE(s.completed) << s.outcome;
  EXPECT_NEAR(s.distance_m, kTeachLength, 1.5);  // half way and back
  EXPECT_LT(endFromStart(r, t), 0.3);
  EXPECT_LT(s.lateral.rms, 0.12);
  EXPECT_LT(s.lateral.max, 0.4);
}

}  // namespace
}  // namespace vtr::passes
