// Closed loop over a chain of submaps: RouteManager + PathTracker + a perfect unicycle,
// with the vehicle pose carried into each new submap's frame at the handoff (here through
// the fake's ground truth; the repeat pipeline uses what the two submaps share).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "vtr/control/path_tracker.hpp"
#include "vtr/control/testing/unicycle.hpp"
#include "vtr/navigation/route_manager.hpp"
#include "vtr/navigation/testing/fake_route.hpp"

namespace vtr::navigation {
namespace {

using control::Direction;
using control::PathTracker;
using control::Pose2D;
using testing::bendyCurvatures;
using testing::FakeRoute;
constexpr double kDeg = std::numbers::pi / 180.0;

struct RunResult {
  RouteStatus final_status;
  int handoffs = 0;
  double max_abs_lateral_after_4m = 0.0;  // true error against the route
  double min_speed_mid_route = 1e9;       // |v| between 3 m and 3 m before the end
  double distance = 0.0;
  Pose2D final_pose_w;
  double speed_after_stop = 0.0;   // max |v| commanded after a stop
  double last_moving_speed = 0.0;  // last non-zero |v| sent
};

// localized(distance driven) says whether the frame localized.
RunResult drive(
    const FakeRoute& route, Direction d, Pose2D start_w,
    const std::function<bool(double)>& localized = [](double) { return true; }) {
  const double dt = 0.1;
  RouteManager manager(route.ids(), d);
  const std::size_t k0 = route.indexOf(manager.firstSubmap());
  manager.start(manager.firstSubmap(), route.submaps()[k0].path_p);
  PathTracker tracker;
  tracker.setPath(manager.currentPath(), d, manager.currentPathEnd());
  RunResult r;
  Pose2D pose_w = start_w;
  double step = 0.0;
  int frames_after_finish = 0;
  for (int i = 0; i < 3000; ++i) {
    std::size_t k = route.indexOf(manager.status().submap);
    const RouteStatus& st =
        manager.update({route.toSubmap(k, pose_w), localized(r.distance), step});
    if (st.state == RouteState::kHandoffDue) {
      const std::size_t next = route.indexOf(*st.next);
      manager.completeHandoff(*st.next, route.submaps()[next].path_p);
      tracker.setPath(manager.currentPath(), d, manager.currentPathEnd());
      ++r.handoffs;
      k = next;
    }
    const control::TrackerOutput out = tracker.step(route.toSubmap(k, pose_w), dt);
    const control::VelocityCommand cmd = manager.gate(out.command);
    if (cmd.v != 0.0) r.last_moving_speed = std::abs(cmd.v);
    if (manager.finished()) r.speed_after_stop = std::max(r.speed_after_stop, std::abs(cmd.v));
    if (r.distance > 4.0) {
      const double e_y = route.path_w().project(pose_w).lateral_error;
      r.max_abs_lateral_after_4m = std::max(r.max_abs_lateral_after_4m, std::abs(e_y));
    }
    if (r.distance > 3.0 && r.distance < route.length() - 3.0) {
      r.min_speed_mid_route = std::min(r.min_speed_mid_route, std::abs(cmd.v));
    }
    if (manager.finished() && ++frames_after_finish > 20) break;  // keep feeding a while
    step = std::abs(cmd.v) * dt;
    r.distance += step;
    pose_w = control::testing::integrateUnicycle(pose_w, cmd, dt);
  }
  r.final_status = manager.status();
  r.final_pose_w = pose_w;
  return r;
}

Pose2D offsetStart(const FakeRoute& route, double s, double left, double dheading) {
  Pose2D p = route.poseAt(s, left);
  p.theta += dheading;
  return p;
}

TEST(RouteFollowing, ForwardCompletesAcrossAllHandoffs) {
  const FakeRoute route(bendyCurvatures());
  const RunResult r = drive(route, Direction::kForward, offsetStart(route, 0.0, 0.3, 5.0 * kDeg));
  EXPECT_EQ(r.final_status.state, RouteState::kComplete) << r.final_status.message;
  EXPECT_EQ(r.handoffs, 6);
  EXPECT_LT(r.max_abs_lateral_after_4m, 0.05);
  EXPECT_GT(r.min_speed_mid_route, 0.3);  // handoffs do not slow the vehicle down
  EXPECT_LT(r.last_moving_speed, 0.05);   // a smooth stop, not cut short by the manager
  const Pose2D end = route.poseAt(route.length());
  EXPECT_LT(std::hypot(r.final_pose_w.x - end.x, r.final_pose_w.y - end.y), 0.1);
}

TEST(RouteFollowing, ReverseCompletesAcrossAllHandoffs) {
  const FakeRoute route(bendyCurvatures());
  const RunResult r =
      drive(route, Direction::kReverse, offsetStart(route, route.length(), -0.3, -5.0 * kDeg));
  EXPECT_EQ(r.final_status.state, RouteState::kComplete) << r.final_status.message;
  EXPECT_EQ(r.final_status.submap, route.ids().front());
  EXPECT_EQ(r.handoffs, 6);
  EXPECT_LT(r.max_abs_lateral_after_4m, 0.05);
  EXPECT_GT(r.min_speed_mid_route, 0.3);
  EXPECT_LT(r.last_moving_speed, 0.05);
  const Pose2D first = route.poseAt(0.0);
  EXPECT_LT(std::hypot(r.final_pose_w.x - first.x, r.final_pose_w.y - first.y), 0.1);
}

TEST(RouteFollowing, StopsAndStaysStoppedWhenLocalizationIsLost) {
  const FakeRoute route(bendyCurvatures());
  // Localization drops out after 3 m driven and never comes back.
  const RunResult r = drive(route, Direction::kForward, route.poseAt(0.0),
                            [](double driven) { return driven < 3.0; });
  EXPECT_EQ(r.final_status.state, RouteState::kStopped);
  EXPECT_EQ(r.final_status.stop_reason, StopReason::kLocalizationLost);
  const double limit = RouteManagerConfig{}.max_unlocalized_distance;
  ASSERT_LT(3.0 + limit, route.length() - 1.0);
  // 3 m + the limit on VO alone, within a frame (the count starts at the last localized one)
  EXPECT_GT(r.distance, 2.9 + limit);
  EXPECT_LT(r.distance, 3.1 + limit);
  EXPECT_EQ(r.speed_after_stop, 0.0);
}

}  // namespace
}  // namespace vtr::navigation
