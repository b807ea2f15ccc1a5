#include "vtr/control/path_tracker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>

#include "vtr/control/testing/unicycle.hpp"

namespace vtr::control {
namespace {

using testing::arcPath;
using testing::LoopSample;
using testing::runClosedLoop;
using testing::straightPath;
constexpr double kDeg = std::numbers::pi / 180.0;

// Metres driven until |e| stays below `bound` for the rest of the run (e: true error).
template <typename ErrorFn>
double settlingDistance(const std::vector<LoopSample>& log, double bound, ErrorFn error) {
  double settled_at = 0.0;
  for (const LoopSample& s : log) {
    if (std::abs(error(s.pose)) >= bound) settled_at = s.distance;
  }
  return settled_at;
}

// True lateral error to a circle through the origin with centre (0, radius): + left.
double arcLateralError(const Pose2D& p, double radius) {
  const double dist = std::hypot(p.x, p.y - radius);
  return std::copysign(1.0, radius) * (std::abs(radius) - dist);
}

void expectCommandLimits(const std::vector<LoopSample>& log, const PathTrackerConfig& c,
                         double dt) {
  double prev_speed = 0.0;
  for (const LoopSample& s : log) {
    const double speed = std::abs(s.output.command.v);
    EXPECT_LE(std::abs(s.output.command.omega), c.max_omega + 1e-12);
    EXPECT_LE(speed, c.nominal_speed + 1e-12);
    EXPECT_LE(speed - prev_speed, c.max_accel * dt + 1e-12);
    if (!s.output.done) {
      EXPECT_LE(prev_speed - speed, c.max_decel * dt + 1e-12);
    }
    prev_speed = speed;
  }
}

struct OffsetCase {
  double lateral;
  double heading_deg;
  double dt;
};

void PrintTo(const OffsetCase& c, std::ostream* os) {
  *os << "{e_y " << c.lateral << " m, e_theta " << c.heading_deg << " deg, dt " << c.dt << " s}";
}

class StraightConvergence : public ::testing::TestWithParam<OffsetCase> {};

TEST_P(StraightConvergence, ForwardFromOffsetConvergesWithoutOvershoot) {
  const OffsetCase c = GetParam();
  PathTracker tracker;
  tracker.setPath(ReferencePath(straightPath(20.0)), Direction::kForward);
  const auto log = runClosedLoop(tracker, {0.0, c.lateral, c.heading_deg * kDeg}, c.dt, 2000);
  ASSERT_TRUE(log.back().output.done);
  const auto e_y = [](const Pose2D& p) { return p.y; };
  EXPECT_LE(settlingDistance(log, 0.05, e_y), 4.0);
  double overshoot = 0.0;  // furthest excursion on the other side of the path
  for (const LoopSample& s : log)
    overshoot = std::max(overshoot, -std::copysign(1.0, c.lateral) * s.pose.y);
  EXPECT_LT(overshoot, 0.1);
  EXPECT_LT(std::abs(log.back().pose.y), 0.01);
  expectCommandLimits(log, tracker.config(), c.dt);
}

TEST_P(StraightConvergence, ReverseFromOffsetConvergesWithoutOvershoot) {
  const OffsetCase c = GetParam();
  PathTracker tracker;
  tracker.setPath(ReferencePath(straightPath(20.0)), Direction::kReverse);
  // At the end of the path, facing the taught direction (+x), driving backwards.
  const auto log = runClosedLoop(tracker, {20.0, c.lateral, c.heading_deg * kDeg}, c.dt, 2000);
  ASSERT_TRUE(log.back().output.done);
  for (const LoopSample& s : log) EXPECT_LE(s.output.command.v, 0.0);
  const auto e_y = [](const Pose2D& p) { return p.y; };
  EXPECT_LE(settlingDistance(log, 0.05, e_y), 4.0);
  double overshoot = 0.0;
  for (const LoopSample& s : log)
    overshoot = std::max(overshoot, -std::copysign(1.0, c.lateral) * s.pose.y);
  EXPECT_LT(overshoot, 0.1);
  // Stopped at the first pose, still facing the taught direction.
  EXPECT_LT(std::hypot(log.back().pose.x, log.back().pose.y), 0.1);
  EXPECT_LT(std::abs(log.back().pose.theta), 2.0 * kDeg);
  expectCommandLimits(log, tracker.config(), c.dt);
}

INSTANTIATE_TEST_SUITE_P(Offsets, StraightConvergence,
                         ::testing::Values(OffsetCase{0.3, 10.0, 0.1}, OffsetCase{0.3, -10.0, 0.1},
                                           OffsetCase{-0.3, 10.0, 0.05},
                                           OffsetCase{-0.3, -10.0, 0.05}));

void expectFollowsArc(double radius, Direction direction, double dt) {
  PathTracker tracker;
  const double length = 15.0;
  const ReferencePath path(arcPath(radius, length));
  tracker.setPath(path, direction);
  const Pose2D start = direction == Direction::kForward ? path.pose(0) : path.poses().back();
  const auto log = runClosedLoop(tracker, start, dt, 4000);
  ASSERT_TRUE(log.back().output.done);
  int checked = 0;
  for (const LoopSample& s : log) {
    const double driven = s.distance;
    if (driven < 2.0 || driven > length - 2.0) continue;
    EXPECT_LT(std::abs(arcLateralError(s.pose, radius)), 0.05) << "at " << driven << " m";
    const VelocityCommand& u = s.output.command;
    ASSERT_GT(std::abs(u.v), 0.1);
    EXPECT_NEAR(u.omega / u.v, 1.0 / radius, 0.02) << "at " << driven << " m";
    ++checked;
  }
  EXPECT_GT(checked, 100);
  const Pose2D goal = direction == Direction::kForward ? path.poses().back() : path.pose(0);
  EXPECT_LT(std::hypot(log.back().pose.x - goal.x, log.back().pose.y - goal.y), 0.1);
}

TEST(PathTracker, FollowsArcForward) {
  expectFollowsArc(5.0, Direction::kForward, 0.1);
  expectFollowsArc(-5.0, Direction::kForward, 0.05);
}

TEST(PathTracker, FollowsArcInReverse) {
  expectFollowsArc(5.0, Direction::kReverse, 0.1);
  expectFollowsArc(-5.0, Direction::kReverse, 0.05);
}

TEST(PathTracker, ConvergesOnArcFromOffset) {
  for (const Direction d : {Direction::kForward, Direction::kReverse}) {
    PathTracker tracker;
    const ReferencePath path(arcPath(5.0, 15.0));
    tracker.setPath(path, d);
    Pose2D start = d == Direction::kForward ? path.pose(0) : path.poses().back();
    start.y -= 0.3 * std::cos(start.theta);  // 0.3 m to the right of the path
    start.x += 0.3 * std::sin(start.theta);
    start.theta += 10.0 * kDeg;
    const auto log = runClosedLoop(tracker, start, 0.1, 4000);
    const auto e_y = [](const Pose2D& p) { return arcLateralError(p, 5.0); };
    EXPECT_LE(settlingDistance(log, 0.05, e_y), 4.0) << toString(d);
    double overshoot = 0.0;
    for (const LoopSample& s : log) overshoot = std::max(overshoot, e_y(s.pose));
    EXPECT_LT(overshoot, 0.1) << toString(d);
  }
}

TEST(PathTracker, LargeOffsetConvergesWithinTheSafetyLimits) {
  // From 0.6 m off (the route manager stops at 0.75 m / 30 deg) the heading swing stays
  // well inside the heading limit and the vehicle does not cross over.
  for (const double heading_deg : {0.0, -10.0, 10.0}) {
    PathTracker tracker;
    tracker.setPath(ReferencePath(straightPath(20.0)), Direction::kForward);
    const auto log = runClosedLoop(tracker, {0.0, 0.6, heading_deg * kDeg}, 0.1, 2000);
    double max_heading = 0.0;
    double min_y = 1.0;
    for (const LoopSample& s : log) {
      max_heading = std::max(max_heading, std::abs(s.output.heading_error));
      min_y = std::min(min_y, s.pose.y);
    }
    EXPECT_LT(max_heading, 25.0 * kDeg) << heading_deg;
    EXPECT_GT(min_y, -0.05) << heading_deg;
    const auto e_y = [](const Pose2D& p) { return p.y; };
    EXPECT_LE(settlingDistance(log, 0.05, e_y), 5.0) << heading_deg;
  }
}

TEST(PathTracker, StaysCloseWithNoisyPoses) {
  // Localization noise of 2 cm and 1 deg (independent per frame) on the pose fed in.
  for (const Direction d : {Direction::kForward, Direction::kReverse}) {
    std::mt19937 rng(7);
    std::normal_distribution<double> pos(0.0, 0.02);
    std::normal_distribution<double> ang(0.0, 1.0 * kDeg);
    PathTracker tracker;
    const ReferencePath path(arcPath(5.0, 20.0));
    tracker.setPath(path, d);
    Pose2D pose = d == Direction::kForward ? path.pose(0) : path.poses().back();
    double sum_sq = 0.0;
    int n = 0;
    double driven = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const Pose2D noisy{pose.x + pos(rng), pose.y + pos(rng), pose.theta + ang(rng)};
      const TrackerOutput out = tracker.step(noisy, 0.1);
      if (out.done) break;
      driven += std::abs(out.command.v) * 0.1;
      pose = testing::integrateUnicycle(pose, out.command, 0.1);
      if (driven > 2.0) {
        sum_sq += std::pow(arcLateralError(pose, 5.0), 2);
        ++n;
      }
    }
    ASSERT_GT(n, 300) << toString(d);
    EXPECT_LT(std::sqrt(sum_sq / n), 0.01) << toString(d);  // measured 0.005
  }
}

TEST(PathTracker, RampsUpAndStopsSmoothlyAtTheEnd) {
  PathTracker tracker;
  const double dt = 0.1;
  tracker.setPath(ReferencePath(straightPath(10.0)), Direction::kForward);
  const auto log = runClosedLoop(tracker, {0.0, 0.0, 0.0}, dt, 2000);
  ASSERT_TRUE(log.back().output.done);
  EXPECT_EQ(log.back().output.command.v, 0.0);
  EXPECT_EQ(log.back().output.command.omega, 0.0);
  EXPECT_LT(std::abs(log.back().pose.x - 10.0), 0.1);
  EXPECT_NEAR(log.front().output.command.v, tracker.config().max_accel * dt, 1e-12);
  double top = 0.0;
  for (const LoopSample& s : log) top = std::max(top, s.output.command.v);
  EXPECT_NEAR(top, tracker.config().nominal_speed, 1e-12);
  // The last command before the stop is slow (no jump from cruise to zero).
  EXPECT_LT(log[log.size() - 2].output.command.v, 0.1);
  expectCommandLimits(log, tracker.config(), dt);
  // Once done it stays done.
  EXPECT_TRUE(tracker.step(log.back().pose, dt).done);
}

TEST(PathTracker, SlowsDownOnASharpCurve) {
  // 8 m straight, then a 1 m radius left turn for 4 m, then 4 m straight.
  std::vector<double> kappas(16, 0.0);
  kappas.insert(kappas.end(), 8, 1.0);
  kappas.insert(kappas.end(), 8, 0.0);
  const ReferencePath path(testing::pathFromCurvatures(kappas));
  PathTracker tracker;
  tracker.setPath(path, Direction::kForward);
  const auto log = runClosedLoop(tracker, path.pose(0), 0.1, 4000);
  ASSERT_TRUE(log.back().output.done);
  double straight_speed = 0.0;
  double curve_speed = 0.0;
  for (const LoopSample& s : log) {
    const double sref = path.project(s.pose).s;
    if (sref > 3.0 && sref < 5.0) straight_speed = std::max(straight_speed, s.output.command.v);
    if (sref > 8.0 && sref < 11.0) {  // on the arc (s 8 to 12), before its exit
      curve_speed = std::max(curve_speed, s.output.command.v);
      EXPECT_LT(std::abs(path.project(s.pose).lateral_error), 0.05);
    }
  }
  EXPECT_NEAR(straight_speed, 0.5, 1e-9);
  // sqrt(max_lateral_accel / kappa) = sqrt(0.1 / 1) = 0.316 m/s.
  EXPECT_LE(curve_speed, std::sqrt(0.1) + 1e-9);
  EXPECT_GT(curve_speed, 0.25);
}

TEST(PathTracker, SlowsDownForLargeErrors) {
  PathTracker small;
  PathTracker large;
  small.setPath(ReferencePath(straightPath(20.0)), Direction::kForward);
  large.setPath(ReferencePath(straightPath(20.0)), Direction::kForward);
  double v_small = 0.0;
  double v_large = 0.0;
  for (int k = 0; k < 50; ++k) {  // hold the poses: the rate limiter reaches the targets
    v_small = small.step({5.0, 0.02, 0.0}, 0.1).command.v;
    v_large = large.step({5.0, 0.4, 20.0 * kDeg}, 0.1).command.v;
  }
  EXPECT_NEAR(v_small, 0.5 * (1.0 - 0.02), 1e-9);
  EXPECT_NEAR(v_large, 0.5 * (1.0 - 0.4) * (1.0 - 20.0 * kDeg / 0.8), 1e-9);
}

TEST(PathTracker, KeepsSpeedAcrossSetPath) {
  // A handoff: the same straight line expressed in another frame (rotated, shifted).
  PathTracker tracker;
  tracker.setPath(ReferencePath(straightPath(10.0)), Direction::kForward, PathEnd::kContinue);
  const auto log = runClosedLoop(tracker, {0.0, 0.0, 0.0}, 0.1, 60);
  const double v_before = log.back().output.command.v;
  ASSERT_NEAR(v_before, 0.5, 1e-9);
  const double yaw = 0.7;
  const Pose2D p = log.back().pose;
  std::vector<Pose2D> moved;
  for (const Pose2D& q : straightPath(10.0)) {
    const double x = q.x - 2.5;
    moved.push_back({std::cos(yaw) * x, std::sin(yaw) * x, yaw});
  }
  tracker.setPath(ReferencePath(moved), Direction::kForward);
  const Pose2D p_new{std::cos(yaw) * (p.x - 2.5) - std::sin(yaw) * p.y,
                     std::sin(yaw) * (p.x - 2.5) + std::cos(yaw) * p.y, p.theta + yaw};
  const TrackerOutput out = tracker.step(p_new, 0.1);
  EXPECT_NEAR(out.command.v, v_before, 1e-9);
  EXPECT_NEAR(out.lateral_error, log.back().output.lateral_error, 1e-9);
}

TEST(PathTracker, ContinueDoesNotStopAtThePathEnd) {
  PathTracker tracker;
  tracker.setPath(ReferencePath(straightPath(5.0)), Direction::kForward, PathEnd::kContinue);
  const auto log = runClosedLoop(tracker, {0.0, 0.0, 0.0}, 0.1, 140);  // 14 s, past the end
  EXPECT_FALSE(log.back().output.done);
  EXPECT_NEAR(log.back().output.command.v, 0.5, 1e-9);
  EXPECT_LT(log.back().output.distance_to_end, 0.0);
}

TEST(PathTracker, RejectsBadConfigAndUse) {
  PathTrackerConfig bad;
  bad.nominal_speed = -1.0;
  try {
    PathTracker tracker(bad);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("nominal_speed"), std::string::npos) << e.what();
  }
  PathTracker tracker;
  EXPECT_THROW(tracker.step({0.0, 0.0, 0.0}, 0.1), std::logic_error);
  tracker.setPath(ReferencePath(straightPath(5.0)), Direction::kForward);
  EXPECT_THROW(tracker.step({0.0, 0.0, 0.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(tracker.step({std::nan(""), 0.0, 0.0}, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace vtr::control
