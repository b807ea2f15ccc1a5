// The detour's offset profile (Hermite knots, its slope and curvature) and the planner on
// synthetic obstacle cells: the side with room, the smallest offset that clears, a wall that
// rules one side out, no room at all, too late to swerve, and a detour that keeps its side.
#include "vtr/navigation/detour_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace vtr::navigation {
namespace {

ObstacleCell cell(double s0, double s1, double lat0, double lat1) { return {s0, s1, lat0, lat1}; }

TEST(DetourProfile, PassesThroughItsKnotsWithSlopeAndCurvatureOfItsCubics) {
  const DetourProfile p({{1.0, 0.0, 0.0}, {5.0, -0.8, 0.0}, {7.0, -0.8, 0.0}, {10.0, 0.0, 0.0}});
  EXPECT_DOUBLE_EQ(p.offsetAt(0.0), 0.0);  // before the first knot: its offset
  EXPECT_NEAR(p.offsetAt(5.0), -0.8, 1e-12);
  EXPECT_NEAR(p.offsetAt(6.0), -0.8, 1e-12);
  EXPECT_NEAR(p.offsetAt(3.0), -0.4, 1e-12);             // a smoothstep is half way at its middle
  EXPECT_DOUBLE_EQ(p.offsetAt(10.5), 0.0);               // back on the path after the last
  EXPECT_NEAR(p.slopeAt(3.0), -1.5 * 0.8 / 4.0, 1e-12);  // steepest: 1.5 x the mean
  for (double s = 1.05; s < 10.0; s += 0.37) {           // derivatives against finite differences
    const double h = 1e-5;
    EXPECT_NEAR(p.slopeAt(s), (p.offsetAt(s + h) - p.offsetAt(s - h)) / (2 * h), 1e-6) << s;
    EXPECT_NEAR(p.curvatureAt(s), (p.slopeAt(s + h) - p.slopeAt(s - h)) / (2 * h), 1e-5) << s;
  }
  const auto [lo, hi] = p.range(2.0, 8.0);
  EXPECT_NEAR(lo, -0.8, 1e-9);
  EXPECT_NEAR(hi, p.offsetAt(2.0), 1e-9);
  EXPECT_DOUBLE_EQ(p.peak(), -0.8);
  EXPECT_THROW(DetourProfile({{1.0, 0.0, 0.0}, {1.0, 0.5, 0.0}, {2.0, 0.0, 0.0}}),
               std::invalid_argument);
  EXPECT_THROW(DetourProfile({{1.0, 0.0, 0.0}, {2.0, 0.5, 0.0}}), std::invalid_argument);
}

/// The default geometry with a clearance of 0.25 m (the figures below use it).
ObstacleConfig geometry() {
  ObstacleConfig c;
  c.detour.clearance = 0.25;
  return c;
}

struct Plan {
  ObstacleConfig config = geometry();
  DetourPlanner planner{config};
  /// One frame with the vehicle at s: the cells it holds; those meeting the current path block.
  const DetourProfile& frame(const std::vector<ObstacleCell>& cells, double s) {
    std::vector<ObstacleCell> blocking;
    const BodyBand band{config.halfCorridor(), 0.0, 0.0};
    for (const ObstacleCell& c : cells)
      if (c.s_min >= s + config.vehicle_front &&
          bodyMeets(c, planner.profile(), config.vehicle_front, config.vehicle_rear, band, s))
        blocking.push_back(c);
    return planner.update(cells, blocking, s);
  }
};

/// Whether the body (half width + clearance) stays clear of every cell on the whole profile.
bool clearOfAll(const DetourProfile& p, const std::vector<ObstacleCell>& cells,
                const ObstacleConfig& c) {
  const BodyBand band{c.vehicle_half_width + c.detour.clearance - 1e-9, 0.0, 0.0};
  for (const ObstacleCell& x : cells)
    if (bodyMeets(x, p, c.vehicle_front, c.vehicle_rear, band, -1e9)) return false;
  return true;
}

TEST(DetourPlanner, GoesAroundOnTheSideWithRoomByTheSmallestOffsetThatClears) {
  Plan r;
  const std::vector<ObstacleCell> box{cell(5.0, 5.2, -0.12, 0.3)};  // mostly left of the path
  const DetourProfile& p = r.frame(box, 0.0);
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(r.planner.detours(), 1u);
  // Right: its near edge at -0.12, half width 0.4, clearance 0.25: -0.77, so -0.8 (steps of
  // 0.05).
  EXPECT_NEAR(p.peak(), -0.8, 1e-9);
  EXPECT_TRUE(clearOfAll(p, box, r.config));
  // Full offset from 0.8 m before its face (front 0.5, margin 0.3) to past its assumed back.
  EXPECT_NEAR(p.offsetAt(5.0 - 0.8), -0.8, 1e-9);
  EXPECT_NEAR(p.offsetAt(5.2 + 0.8 + 0.5 + 0.3), -0.8, 1e-9);
  EXPECT_NEAR(p.end(), 5.2 + 0.8 + 0.5 + 0.3 + 3.0, 1e-9);  // back on the path 3 m on
  double steepest = 0.0;
  for (double s = 0.0; s < p.end(); s += 0.05)
    steepest = std::max(steepest, std::abs(p.slopeAt(s)));
  EXPECT_LE(steepest, std::tan(25.0 * M_PI / 180.0) * 1.05);
  // Nothing new in the way: the same detour on the next frames, counted once.
  const double at_3 = p.offsetAt(3.0);
  r.frame(box, 0.3);
  EXPECT_DOUBLE_EQ(r.planner.profile().offsetAt(3.0), at_3);
  EXPECT_EQ(r.planner.detours(), 1u);
  r.frame(box, p.end() + 0.1);  // past its end: back on the taught path
  EXPECT_FALSE(r.planner.active());
}

TEST(DetourPlanner, AWallBesideThePathRulesThatSideOut) {
  Plan r;
  const std::vector<ObstacleCell> cells{cell(5.0, 5.2, -0.28, 0.1),  // cheaper to pass left
                                        cell(2.0, 9.0, 1.0, 1.6)};   // but a wall is there
  const DetourProfile& p = r.frame(cells, 0.0);
  ASSERT_FALSE(p.empty());
  EXPECT_NEAR(p.peak(), -0.95, 1e-9);  // right: -0.28 - 0.65, in steps of 0.05
  EXPECT_TRUE(clearOfAll(p, cells, r.config));
}

TEST(DetourPlanner, NoRoomWithinTheCorridorOrTooLateToSwerveMeansNoDetour) {
  Plan wide;  // across the path: 0.9 + 0.65 either way, beyond max_offset 1.0
  EXPECT_TRUE(wide.frame({cell(5.0, 5.2, -0.9, 0.9)}, 0.0).empty());
  EXPECT_TRUE(wide.planner.noRoom());
  EXPECT_EQ(wide.planner.detours(), 0u);
  Plan late;  // 0.3 m ahead of the front: no room to move out 0.75 m at 25 degrees
  EXPECT_TRUE(late.frame({cell(0.8, 1.0, -0.1, 0.3)}, 0.0).empty());
  EXPECT_TRUE(late.planner.noRoom());
  Plan narrow;  // the same box, a narrower corridor
  narrow.config.detour.max_offset = 0.5;
  narrow.planner = DetourPlanner(narrow.config);
  EXPECT_TRUE(narrow.frame({cell(5.0, 5.2, -0.1, 0.3)}, 0.0).empty());
}

TEST(DetourPlanner, WaitsUntilTheRampMustBeginAndDropsADetourNotBegunWhenNoneFits) {
  Plan r;
  const ObstacleCell left_half = cell(6.0, 6.2, -0.65, 0.1), right_half = cell(6.0, 6.2, 0.1, 0.65);
  EXPECT_TRUE(r.frame({left_half}, 0.0).empty());  // half its face, 6 m ahead: wait
  EXPECT_FALSE(r.planner.noRoom());
  const DetourProfile& p = r.frame({left_half}, 1.0);  // its ramp begins at 1.2 m: decide
  ASSERT_FALSE(p.empty());
  EXPECT_GT(p.peak(), 0.0);  // left of what it has seen
  EXPECT_NEAR(p.begin(), 6.0 - 0.8 - 4.0, 1e-9);
  // The rest of the face before the ramp begins: 1.3 m across, no room either side.
  EXPECT_TRUE(r.frame({left_half, right_half}, 1.1).empty());
  EXPECT_TRUE(r.planner.noRoom());
  EXPECT_DOUBLE_EQ(r.planner.profile().offsetAt(3.0), 0.0);  // on the taught path, to stop
  EXPECT_EQ(r.planner.detours(), 0u);                        // none was driven
}

TEST(DetourPlanner, ADetourUnderWayKeepsItsSideAndGrowsWithWhatComesIntoView) {
  Plan r;
  std::vector<ObstacleCell> cells{cell(6.0, 6.2, -0.02, 0.3)};
  EXPECT_TRUE(r.frame(cells, 0.0).empty());  // its ramp would begin 1.2 m on: not decided yet
  EXPECT_FALSE(r.planner.noRoom());
  ASSERT_NEAR(r.frame(cells, 1.0).peak(), -0.7, 1e-9);
  r.frame(cells, 2.5);  // on the way out
  const double o = r.planner.profile().offsetAt(2.5);
  EXPECT_LT(o, -0.05);
  // More of it, further right and further on (its side seen as the vehicle comes by).
  cells.push_back(cell(6.5, 7.4, -0.22, 0.0));
  const DetourProfile& p = r.frame(cells, 2.5);
  EXPECT_NEAR(p.peak(), -0.9, 1e-9);      // the same side, wider
  EXPECT_NEAR(p.offsetAt(2.5), o, 1e-9);  // from where the vehicle is, no jump
  EXPECT_NEAR(p.offsetAt(7.4 + 0.8 + 0.5 + 0.3 - 1e-6), -0.9, 1e-6);
  EXPECT_TRUE(clearOfAll(p, cells, r.config));
  EXPECT_EQ(r.planner.detours(), 1u);
  // Something on its side that leaves no room there: no switching over mid-detour.
  cells.push_back(cell(4.5, 8.0, -1.5, -0.8));
  r.frame(cells, 2.5);
  EXPECT_TRUE(r.planner.noRoom());
  EXPECT_LT(r.planner.profile().peak(), 0.0);
}

}  // namespace
}  // namespace vtr::navigation
