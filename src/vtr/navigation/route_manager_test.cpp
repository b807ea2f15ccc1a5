#include "vtr/navigation/route_manager.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "vtr/control/testing/unicycle.hpp"
#include "vtr/navigation/testing/fake_route.hpp"

namespace vtr::navigation {
namespace {

using control::Direction;
using control::Pose2D;
using control::testing::straightPath;
using testing::bendyCurvatures;
using testing::FakeRoute;
constexpr double kDeg = std::numbers::pi / 180.0;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

struct DriveLog {
  std::vector<double> handoff_s;  // route arc length at each handoff
  std::vector<RouteSubmapId> handed_to;
  double complete_s = -1.0;
};

// Drives the fake vehicle exactly along the route (step ds, sign = direction) and hands
// over as soon as the manager asks.
DriveLog driveAlong(const FakeRoute& route, RouteManager& manager, Direction d, double ds) {
  DriveLog log;
  const double sign = control::directionSign(d);
  const double s0 = d == Direction::kForward ? 0.0 : route.length();
  for (double s = s0; s >= -0.5 && s <= route.length() + 0.5; s += sign * ds) {
    const std::size_t k = route.indexOf(manager.status().submap);
    const RouteStatus& st = manager.update({route.toSubmap(k, route.poseAt(s)), true, ds});
    EXPECT_LT(std::abs(st.lateral_error), 1e-9);
    if (st.state == RouteState::kComplete) {
      log.complete_s = s;
      break;
    }
    if (st.state != RouteState::kHandoffDue) continue;
    const RouteSubmapId next = *st.next;
    log.handoff_s.push_back(s);
    log.handed_to.push_back(next);
    manager.completeHandoff(next, route.submaps()[route.indexOf(next)].path_p);
  }
  return log;
}

TEST(RouteManager, ForwardHandsOverAtEachMiddleAndEndsAtTheLastPose) {
  const FakeRoute route(bendyCurvatures());
  ASSERT_EQ(route.submaps().size(), 7u);
  RouteManager manager(route.ids(), Direction::kForward);
  ASSERT_EQ(manager.firstSubmap(), route.ids().front());
  manager.start(route.ids().front(), route.submaps()[0].path_p);
  EXPECT_EQ(manager.currentPathEnd(), control::PathEnd::kContinue);
  const double ds = 0.01;
  const DriveLog log = driveAlong(route, manager, Direction::kForward, ds);
  ASSERT_EQ(log.handoff_s.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(log.handed_to[k], route.ids()[k + 1]);
    // The first frame at or past the middle of submap k's path.
    EXPECT_GE(log.handoff_s[k], route.middleOf(k) - 1e-9) << k;
    EXPECT_LT(log.handoff_s[k], route.middleOf(k) + ds) << k;
  }
  EXPECT_TRUE(manager.onLastSubmap());
  EXPECT_EQ(manager.currentPathEnd(), control::PathEnd::kStop);
  EXPECT_EQ(manager.status().state, RouteState::kComplete);
  EXPECT_GE(log.complete_s, route.length() - 0.03 - 1e-9);
  EXPECT_LT(log.complete_s, route.length() - 0.03 + ds);
  const control::VelocityCommand zero = manager.gate({0.4, 0.1});
  EXPECT_EQ(zero.v, 0.0);
  EXPECT_EQ(zero.omega, 0.0);
}

TEST(RouteManager, ReverseIteratesSubmapsBackwardsAndEndsAtTheFirstPose) {
  const FakeRoute route(bendyCurvatures());
  RouteManager manager(route.ids(), Direction::kReverse);
  ASSERT_EQ(manager.firstSubmap(), route.ids().back());
  manager.start(route.ids().back(), route.submaps().back().path_p);
  const double ds = 0.01;
  const DriveLog log = driveAlong(route, manager, Direction::kReverse, ds);
  ASSERT_EQ(log.handoff_s.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    const std::size_t k = 6 - i;  // handing over from submap k to k-1
    EXPECT_EQ(log.handed_to[i], route.ids()[k - 1]);
    EXPECT_LE(log.handoff_s[i], route.middleOf(k) + 1e-9) << k;
    EXPECT_GT(log.handoff_s[i], route.middleOf(k) - ds) << k;
  }
  EXPECT_EQ(manager.status().state, RouteState::kComplete);
  EXPECT_EQ(manager.status().submap, route.ids().front());
  EXPECT_LE(log.complete_s, 0.03 + 1e-9);
  EXPECT_GT(log.complete_s, 0.03 - ds);
}

TEST(RouteManager, HandoffIsDueExactlyAtTheMiddle) {
  const RouteSubmapId a{7};
  const RouteSubmapId b{9};
  RouteManager manager({a, b}, Direction::kForward);
  manager.start(a, straightPath(5.0));  // 11 poses, middle at x = 2.5
  EXPECT_EQ(manager.update({{2.499, 0.1, 0.0}, true, 0.1}).state, RouteState::kFollowing);
  const RouteStatus& st = manager.update({{2.5, 0.1, 0.0}, true, 0.001});
  EXPECT_EQ(st.state, RouteState::kHandoffDue);
  EXPECT_EQ(st.closest_pose, 5u);
  ASSERT_TRUE(st.next.has_value());
  EXPECT_EQ(*st.next, b);
  // Still due (and still driving) while the next submap loads.
  EXPECT_EQ(manager.update({{2.7, 0.1, 0.0}, true, 0.2}).state, RouteState::kHandoffDue);
  EXPECT_EQ(manager.gate({0.5, 0.0}).v, 0.5);
  manager.completeHandoff(b, straightPath(5.0));
  EXPECT_EQ(manager.status().submap, b);
  EXPECT_EQ(manager.update({{0.2, 0.1, 0.0}, true, 0.0}).state, RouteState::kFollowing);
}

TEST(RouteManager, ReverseHandoffIsDueExactlyAtTheMiddle) {
  RouteManager manager({RouteSubmapId{1}, RouteSubmapId{2}}, Direction::kReverse);
  manager.start(RouteSubmapId{2}, straightPath(5.0));
  EXPECT_EQ(manager.update({{4.9, 0.0, 0.0}, true, 0.1}).distance_to_path_end, 4.9);
  EXPECT_EQ(manager.update({{2.501, 0.0, 0.0}, true, 0.1}).state, RouteState::kFollowing);
  const RouteStatus& st = manager.update({{2.5, 0.0, 0.0}, true, 0.001});
  EXPECT_EQ(st.state, RouteState::kHandoffDue);
  EXPECT_EQ(*st.next, RouteSubmapId{1});
}

RouteManager straightRoute(RouteManagerConfig config = {}) {
  RouteManager manager({RouteSubmapId{3}}, Direction::kForward, config);
  manager.start(RouteSubmapId{3}, straightPath(20.0));
  return manager;
}

TEST(RouteManager, StopsAfterDrivingTooFarUnlocalized) {
  RouteManagerConfig config;
  config.max_unlocalized_distance = 3.0;
  RouteManager manager = straightRoute(config);
  double x = 0.0;
  for (int i = 0; i < 12; ++i) {  // 12 x 0.25 m = 3.0 m: at the limit, not past it
    x += 0.25;
    EXPECT_EQ(manager.update({{x, 0.0, 0.0}, false, 0.25}).state, RouteState::kFollowing);
  }
  EXPECT_DOUBLE_EQ(manager.status().unlocalized_distance, 3.0);
  const RouteStatus& st = manager.update({{x + 0.25, 0.0, 0.0}, false, 0.25});
  EXPECT_EQ(st.state, RouteState::kStopped);
  EXPECT_EQ(st.stop_reason, StopReason::kLocalizationLost);
  EXPECT_TRUE(contains(st.message, "3.25 m")) << st.message;
  // Final: relocalizing does not restart it, and no command gets through.
  EXPECT_EQ(manager.update({{x + 0.5, 0.0, 0.0}, true, 0.25}).state, RouteState::kStopped);
  EXPECT_EQ(manager.gate({0.5, 0.2}).v, 0.0);
  EXPECT_EQ(manager.gate({0.5, 0.2}).omega, 0.0);
}

TEST(RouteManager, RelocalizingResetsTheDropoutDistance) {
  RouteManager manager = straightRoute();
  double x = 0.0;
  for (int i = 0; i < 40; ++i) {  // 11 frames VO only, 1 localized, repeated
    x += 0.25;
    const bool localized = i % 12 == 11;
    EXPECT_EQ(manager.update({{x, 0.0, 0.0}, localized, 0.25}).state, RouteState::kFollowing);
  }
}

TEST(RouteManager, StopsOnLateralError) {
  for (const double side : {1.0, -1.0}) {
    RouteManager manager = straightRoute();
    EXPECT_EQ(manager.update({{3.0, side * 0.74, 0.0}, true, 0.1}).state, RouteState::kFollowing);
    const RouteStatus& st = manager.update({{3.1, side * 0.76, 0.0}, true, 0.1});
    EXPECT_EQ(st.state, RouteState::kStopped);
    EXPECT_EQ(st.stop_reason, StopReason::kLateralError);
    EXPECT_TRUE(contains(st.message, "0.76 m")) << st.message;
    EXPECT_TRUE(contains(st.message, "submap 3")) << st.message;
    EXPECT_EQ(manager.gate({0.5, 0.0}).v, 0.0);
  }
}

TEST(RouteManager, AStartFartherOffThanTheLimitClosesInAsTheVehicleConverges) {
  RouteManager manager = straightRoute();
  // 1.0 m off at the start, beyond max_lateral_error (0.75): driven on while it converges.
  EXPECT_EQ(manager.update({{0.1, 1.00, 0.0}, true, 0.1}).state, RouteState::kFollowing);
  EXPECT_EQ(manager.update({{0.3, 0.90, 0.0}, true, 0.1}).state, RouteState::kFollowing);
  // Moving away by more than 0.25 m on the approach stops it.
  RouteManager away = straightRoute();
  away.update({{0.1, 1.00, 0.0}, true, 0.1});
  away.update({{0.2, 1.10, 0.0}, true, 0.1});
  const RouteStatus& st = away.update({{0.3, 1.26, 0.0}, true, 0.1});
  EXPECT_EQ(st.stop_reason, StopReason::kLateralError);
  EXPECT_TRUE(contains(st.message, "on the approach from the start")) << st.message;
  // Turning in to the path at 40 degrees on the approach is driven on.
  EXPECT_EQ(manager.update({{0.4, 0.85, -40.0 * kDeg}, true, 0.1}).state, RouteState::kFollowing);
  // Once within both limits, the limits are max_lateral_error and max_heading_error again.
  EXPECT_EQ(manager.update({{0.5, 0.70, -20.0 * kDeg}, true, 0.1}).state, RouteState::kFollowing);
  EXPECT_EQ(manager.update({{0.7, 0.76, 0.0}, true, 0.1}).stop_reason, StopReason::kLateralError);
}

TEST(RouteManager, StopsOnHeadingError) {
  for (const double sign : {1.0, -1.0}) {
    RouteManager manager = straightRoute();
    EXPECT_EQ(manager.update({{3.0, 0.0, sign * 29.0 * kDeg}, true, 0.1}).state,
              RouteState::kFollowing);
    const RouteStatus& st = manager.update({{3.1, 0.0, sign * 31.0 * kDeg}, true, 0.1});
    EXPECT_EQ(st.state, RouteState::kStopped);
    EXPECT_EQ(st.stop_reason, StopReason::kHeadingError);
    EXPECT_TRUE(contains(st.message, "31.0 deg")) << st.message;
  }
}

TEST(RouteManager, StopsWhenTheHandoffNeverHappens) {
  RouteManager manager({RouteSubmapId{1}, RouteSubmapId{2}}, Direction::kForward);
  manager.start(RouteSubmapId{1}, straightPath(5.0));
  EXPECT_EQ(manager.update({{3.0, 0.0, 0.0}, true, 0.1}).state, RouteState::kHandoffDue);
  EXPECT_EQ(manager.update({{4.9, 0.0, 0.0}, true, 0.1}).state, RouteState::kHandoffDue);
  const RouteStatus& st = manager.update({{4.98, 0.0, 0.0}, true, 0.1});
  EXPECT_EQ(st.state, RouteState::kStopped);
  EXPECT_EQ(st.stop_reason, StopReason::kHandoffNotDone);
  // A late handoff is ignored: stopped is final.
  manager.completeHandoff(RouteSubmapId{2}, straightPath(5.0));
  EXPECT_EQ(manager.status().state, RouteState::kStopped);
  EXPECT_EQ(manager.status().submap, RouteSubmapId{1});
}

TEST(RouteManager, RefusesABadStartBeforeAnyCommand) {
  RouteManager manager = straightRoute();
  EXPECT_EQ(manager.gate({0.5, 0.0}).v, 0.5);
  const RouteStatus& st = manager.update({{-1.0, 1.3, 0.0}, true, 0.0});  // 1.64 m off
  EXPECT_EQ(st.stop_reason, StopReason::kLateralError);
  EXPECT_EQ(manager.gate({0.5, 0.0}).v, 0.0);
}

TEST(RouteManager, RequestedAndInvalidInputStops) {
  RouteManager requested = straightRoute();
  requested.stop("map store failed to load submap 4");
  EXPECT_EQ(requested.status().stop_reason, StopReason::kRequested);
  EXPECT_EQ(requested.status().message, "map store failed to load submap 4");
  EXPECT_EQ(requested.gate({0.5, 0.0}).v, 0.0);
  RouteManager nan_pose = straightRoute();
  EXPECT_EQ(nan_pose.update({{std::nan(""), 0.0, 0.0}, true, 0.1}).stop_reason,
            StopReason::kInvalidPose);
  RouteManager negative_step = straightRoute();
  EXPECT_EQ(negative_step.update({{1.0, 0.0, 0.0}, false, -0.1}).stop_reason,
            StopReason::kInvalidPose);
}

TEST(RouteManager, RejectsMisuse) {
  EXPECT_THROW(RouteManager({}, Direction::kForward), std::invalid_argument);
  RouteManagerConfig bad;
  bad.max_lateral_error = 0.0;
  EXPECT_THROW(RouteManager({RouteSubmapId{1}}, Direction::kForward, bad), std::invalid_argument);
  RouteManager manager({RouteSubmapId{1}, RouteSubmapId{2}}, Direction::kForward);
  EXPECT_EQ(manager.gate({0.5, 0.0}).v, 0.0);  // nothing before start
  EXPECT_THROW(manager.update({}), std::logic_error);
  EXPECT_THROW(manager.start(RouteSubmapId{7}, straightPath(5.0)), std::logic_error);
  try {
    manager.start(RouteSubmapId{1}, {{0.0, 0.0, 0.0}});
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), "submap 1")) << e.what();
  }
  manager.start(RouteSubmapId{1}, straightPath(5.0));
  EXPECT_THROW(manager.completeHandoff(RouteSubmapId{2}, straightPath(5.0)), std::logic_error);
  manager.update({{3.0, 0.0, 0.0}, true, 0.1});
  EXPECT_THROW(manager.completeHandoff(RouteSubmapId{3}, straightPath(5.0)), std::logic_error);
  // A corrupt next path is refused and the current submap stays in place.
  EXPECT_THROW(manager.completeHandoff(RouteSubmapId{2}, {}), std::invalid_argument);
  EXPECT_EQ(manager.status().submap, RouteSubmapId{1});
  EXPECT_EQ(manager.update({{3.1, 0.0, 0.0}, true, 0.1}).state, RouteState::kHandoffDue);
}

TEST(RouteManager, StartsPartWayAlongTheRoute) {
  RouteManager manager({RouteSubmapId{1}, RouteSubmapId{2}, RouteSubmapId{3}}, Direction::kForward);
  manager.start(RouteSubmapId{2}, straightPath(5.0));
  EXPECT_EQ(manager.status().submap, RouteSubmapId{2});
  EXPECT_EQ(manager.status().route_index, 1u);
  const RouteStatus& s = manager.update({{2.6, 0.1, 0.0}, true, 0.1});
  EXPECT_EQ(s.state, RouteState::kHandoffDue);
  ASSERT_TRUE(s.next.has_value());
  EXPECT_EQ(*s.next, RouteSubmapId{3});
  EXPECT_NEAR(manager.projection().lateral_error, 0.1, 1e-12);
  EXPECT_NEAR(manager.projection().s, 2.6, 1e-12);
  EXPECT_THROW(manager.start(RouteSubmapId{1}, straightPath(5.0)), std::logic_error);
}

}  // namespace
}  // namespace vtr::navigation
