// The obstacle check on synthetic depth: stereo points of an object in and out of the
// corridor, on a slope, at the look-ahead limit; a single noisy frame; the stop, the wait and
// the clearing once the place is seen empty (and not while it is out of view).
#include "vtr/navigation/obstacle_guard.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "vtr/geometry/rotations.hpp"

namespace vtr::navigation {
namespace {

const camera::StereoRig kRig{400, 400, 320, 240, 0.24, 640, 480};

/// Camera 1 m above the vehicle origin, 0.3 m ahead, looking along x, pitched 12 deg down.
geometry::Transform T_v_c() {
  geometry::Mat3 C_v_c;  // columns: camera x (right), y (down), z (forward) in v
  C_v_c << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const double tilt = 12.0 * M_PI / 180.0;
  geometry::Transform T = geometry::Transform::Identity();
  T.linear() = Eigen::AngleAxisd(tilt, geometry::Vec3::UnitY()).toRotationMatrix() * C_v_c;
  T.translation() = geometry::Vec3(0.3, 0.0, 1.0);
  return T;
}

/// Taught poses every 0.1 m along x; from x = slope_from on they climb at `slope` rad.
Corridor path(double slope_from = 1e9, double slope = 0.0) {
  std::vector<CorridorPose> poses;
  for (int k = 0; k <= 200; ++k) {
    const double s = 0.1 * k;
    geometry::Transform T = geometry::Transform::Identity();
    if (s <= slope_from) {
      T.translation() = geometry::Vec3(s, 0.0, 0.0);
    } else {
      const double d = s - slope_from;
      T.translation() = geometry::Vec3(slope_from + d * std::cos(slope), 0.0, d * std::sin(slope));
      T.linear() = Eigen::AngleAxisd(-slope, geometry::Vec3::UnitY()).toRotationMatrix();
    }
    poses.push_back({T, s});
  }
  return Corridor(std::move(poses));
}

/// A frame seeing the points (in m) from the vehicle at x = vehicle_s on the flat start.
struct Scene {
  geometry::Transform T_m_c;
  vision::StereoFrame frame;
};
Scene seen(const std::vector<geometry::Vec3>& points_m, double vehicle_s, double stamp) {
  geometry::Transform T_m_v = geometry::Transform::Identity();
  T_m_v.translation().x() = vehicle_s;
  Scene out{T_m_v * T_v_c(), {}};
  out.frame.timestamp = stamp;
  for (const geometry::Vec3& p : points_m) {
    vision::StereoFeature f;
    f.p_c = out.T_m_c.inverse() * p;
    out.frame.features.push_back(f);
  }
  return out;
}

/// Points on the faces of a box standing on the ground at along x, lateral y.
std::vector<geometry::Vec3> box(double x, double y, double ground = 0.0, double size = 0.5) {
  std::vector<geometry::Vec3> p;
  for (double a = -0.5; a <= 0.5; a += 0.1)
    for (double h = 0.05; h <= 1.0; h += 0.1)
      p.push_back({x, y + a * size, ground + h * size});  // its near face
  return p;
}

/// Ground points every 0.2 m ahead, over the corridor and beyond.
std::vector<geometry::Vec3> ground(const Corridor& c, double from, double to) {
  std::vector<geometry::Vec3> p;
  for (double s = from; s < to; s += 0.2)
    for (double y = -1.5; y <= 1.5; y += 0.3) p.push_back(c.pointAt({s, y, 0.0}));
  return p;
}

/// The stop alone (detours have tests of their own).
ObstacleConfig noDetours() {
  ObstacleConfig c;
  c.detour.enabled = false;
  return c;
}

struct Check {
  ObstacleConfig config = noDetours();
  ObstacleGuard guard{config, kRig};
  Corridor corridor = path();
  double stamp = 0.0;
  const ObstacleStatus& frame(std::vector<geometry::Vec3> points, double vehicle_s = 0.0,
                              double lateral_error = 0.0) {
    const Scene s = seen(points, vehicle_s, stamp += 0.1);
    const auto in = obstaclePoints(s.frame, s.T_m_c, corridor, vehicle_s, lateral_error, config);
    return guard.update(in, corridor, s.T_m_c, vehicle_s, lateral_error, s.frame.timestamp);
  }
};

std::vector<geometry::Vec3> plus(std::vector<geometry::Vec3> a,
                                 const std::vector<geometry::Vec3>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(ObstacleGuard, ABoxInTheCorridorBlocksAfterTwoFramesAndLimitsTheSpeed) {
  Check r;
  const auto scene = plus(ground(r.corridor, 0.5, 9.0), box(4.0, 0.1));
  EXPECT_EQ(r.frame(scene).state, ObstacleState::kClear);  // one frame: not yet confirmed
  const ObstacleStatus& s = r.frame(scene);
  EXPECT_EQ(s.state, ObstacleState::kSlowing);
  ASSERT_TRUE(s.distance_m);
  EXPECT_NEAR(*s.distance_m, 4.0 - 0.5, 0.26);  // front 0.5 m ahead; cells of 0.25 m
  EXPECT_NEAR(s.speed_limit, std::sqrt(2.0 * 0.25 * (*s.distance_m - 0.8)), 1e-9);
  EXPECT_GT(s.points, 30);
  EXPECT_DOUBLE_EQ(r.guard.limit(0.5), 0.5);  // 1.16 m/s allowed: far enough to brake
  EXPECT_DOUBLE_EQ(r.guard.limit(2.0), s.speed_limit);
}

TEST(ObstacleGuard, ABoxBesideTheCorridorOrBeyondTheLookAheadIsNotInTheWay) {
  Check r;
  const auto ground_only = ground(r.corridor, 0.5, 9.0);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(r.frame(ground_only).state, ObstacleState::kClear);
  Check side;  // its near edge 0.3 m beyond the corridor's 0.55 m
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(side.frame(plus(ground_only, box(3.0, 0.85 + 0.25))).state, ObstacleState::kClear);
  Check far;  // front at 0.5 m, look-ahead 6 m: the corridor ends at 6.5 m
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(far.frame(plus(ground_only, box(6.7, 0.0))).state, ObstacleState::kClear);
  Check near_limit;
  near_limit.frame(plus(ground_only, box(6.3, 0.0)));
  EXPECT_EQ(near_limit.frame(plus(ground_only, box(6.3, 0.0))).state, ObstacleState::kSlowing);
}

TEST(ObstacleGuard, TheCorridorWidensToWhereTheVehicleIsWhenItIsOffThePath) {
  Check r;
  const auto scene = plus(ground(r.corridor, 0.5, 9.0), box(3.0, 0.95, 0.0, 0.3));
  r.frame(scene);
  EXPECT_EQ(r.frame(scene).state, ObstacleState::kClear);  // 0.8 m left: beside the path
  Check off;  // the vehicle 0.4 m left of the path: its body sweeps up to 0.95 m
  off.frame(scene, 0.0, 0.4);
  EXPECT_EQ(off.frame(scene, 0.0, 0.4).state, ObstacleState::kSlowing);
}

TEST(ObstacleGuard, ASlopeAheadIsGroundAndABoxOnItIsAnObstacle) {
  Check r;
  r.corridor = path(2.0, 27.0 * M_PI / 180.0);
  const auto slope = ground(r.corridor, 0.5, 9.0);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(r.frame(slope).state, ObstacleState::kClear);
  // The same points judged by the flat plane of the vehicle would be up to 2.3 m high.
  const geometry::Vec3 top = r.corridor.pointAt({5.5, 0.0, 0.0});
  EXPECT_GT(top.z(), 1.5);
  std::vector<geometry::Vec3> on_slope;
  for (double a = -0.25; a <= 0.25; a += 0.05)
    for (double h = 0.2; h <= 0.5; h += 0.05) on_slope.push_back(r.corridor.pointAt({4.0, a, h}));
  r.frame(plus(slope, on_slope));
  const ObstacleStatus& s = r.frame(plus(slope, on_slope));
  EXPECT_EQ(s.state, ObstacleState::kSlowing);
  EXPECT_NEAR(*s.distance_m, 3.5, 0.26);
}

TEST(ObstacleGuard, OneFrameOfNoisePointsDoesNotBlock) {
  Check r;
  const auto ground_only = ground(r.corridor, 0.5, 9.0);
  std::vector<geometry::Vec3> noise = ground_only;
  for (int i = 0; i < 6; ++i) noise.push_back({2.0 + 0.6 * i, 0.1 * i - 0.3, 0.4});  // scattered
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r.frame(noise).state, ObstacleState::kClear);  // one point per cell: no hit
    EXPECT_EQ(r.frame(ground_only).state, ObstacleState::kClear);
  }
}

TEST(ObstacleGuard, StopsBeforeItWaitsAndClearsOnceThePlaceIsSeenEmpty) {
  Check r;
  r.config.wait_timeout_s = 1.0;
  r.guard = ObstacleGuard(r.config, kRig);
  const auto ground_only = ground(r.corridor, 0.5, 9.0);
  const auto blocked = plus(ground_only, box(2.2, 0.0));  // front at 0.5: 1.7 m to its face
  r.frame(blocked, 0.5);
  const ObstacleStatus& s = r.frame(blocked, 0.5);  // 0.5 + 0.5 front: 1.2 m, 0.4 m of room
  EXPECT_EQ(s.state, ObstacleState::kSlowing);
  EXPECT_EQ(r.frame(blocked, 0.9).state, ObstacleState::kStopped);  // 0.8 m: the stop distance
  EXPECT_EQ(r.guard.limit(0.5), 0.0);
  EXPECT_EQ(r.guard.status().stops, 1u);
  for (int i = 0; i < 10; ++i) r.frame(blocked, 0.9);
  EXPECT_TRUE(r.guard.status().timed_out);  // 1.1 s standing
  EXPECT_EQ(r.guard.status().stops, 1u);    // one stop, however long
  for (int i = 0; i < r.config.clear_frames - 1; ++i)
    EXPECT_EQ(r.frame(ground_only, 0.9).state, ObstacleState::kStopped);
  EXPECT_EQ(r.frame(ground_only, 0.9).state, ObstacleState::kClear);
  EXPECT_FALSE(r.guard.status().timed_out);
}

TEST(ObstacleGuard, ABlockingCellOutOfViewIsKept) {
  Check r;
  const auto ground_only = ground(r.corridor, 0.5, 9.0);
  const auto blocked = plus(ground_only, box(1.75, 0.0, 0.0, 0.2));  // low and close
  r.frame(blocked, 0.0);
  r.frame(blocked, 0.0);
  EXPECT_EQ(r.guard.status().state, ObstacleState::kSlowing);
  // The vehicle rolled on to 0.9 m: the box (0.2 m high, 0.55 m ahead of the camera, which
  // sees the ground from 1.07 m on) is under its view; its points are gone, it has not cleared.
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(r.frame(ground(r.corridor, 2.0, 9.0), 0.9).state, ObstacleState::kStopped);
}

TEST(ObstacleGuard, ABoxThatLeavesRoomIsGoneAroundAndOneAcrossThePathIsStoppedFor) {
  Check r;
  r.config = ObstacleConfig{};  // detours on
  r.guard = ObstacleGuard(r.config, kRig);
  const auto ground_only = ground(r.corridor, 0.5, 9.0);
  const auto beside = plus(ground_only, box(5.0, 0.3));  // 0.05 to 0.55 m left
  r.frame(beside);
  const ObstacleStatus& s = r.frame(beside);
  EXPECT_EQ(s.state, ObstacleState::kDetouring);
  EXPECT_FALSE(s.distance_m);                   // nothing in the way of the detour
  EXPECT_LE(s.detour_peak, 0.05 - 0.4 - 0.35);  // right, its side 0.35 m clear of the box
  EXPECT_GE(s.detour_peak, -1.0);
  EXPECT_EQ(s.detours, 1u);
  EXPECT_DOUBLE_EQ(s.speed_limit, r.config.detour.max_speed);
  EXPECT_FALSE(r.guard.detour().empty());
  EXPECT_NEAR(r.guard.detour().offsetAt(4.25), s.detour_peak, 1e-9);  // full, 0.8 m before its face
  Check across;
  across.config = ObstacleConfig{};
  across.guard = ObstacleGuard(across.config, kRig);
  const auto blocked = plus(ground_only, box(5.0, 0.0, 0.0, 2.2));  // 1.1 m either side
  across.frame(blocked);
  const ObstacleStatus& a = across.frame(blocked);
  EXPECT_EQ(a.state, ObstacleState::kSlowing);
  EXPECT_TRUE(a.no_room);
  EXPECT_EQ(a.detours, 0u);
  EXPECT_TRUE(across.guard.detour().empty());
}

TEST(ObstacleGuard, SparsePointsBesideAnObstacleWidenItForTheDetour) {
  Check r;
  r.config = ObstacleConfig{};
  r.guard = ObstacleGuard(r.config, kRig);
  // A box 0.05 to 0.55 m left, and its edge towards the path seen by one point a frame
  // (too few to hit a cell of its own) at 0.1 m right.
  auto scene = plus(ground(r.corridor, 0.5, 9.0), box(5.0, 0.3));
  scene.push_back({5.0, -0.1, 0.3});
  r.frame(scene);
  const ObstacleStatus& s = r.frame(scene);
  EXPECT_EQ(s.state, ObstacleState::kDetouring);
  EXPECT_LE(s.detour_peak, -0.1 - 0.4 - 0.35);  // clear of the sparse edge too
}

/// Through check(): a box's points seen from a camera that moved 5 cm between frames
/// persist; points matched at a wrong disparity that move with the camera (a stereo mismatch
/// at a fixed offset from the camera) never block, however many frames in a row.
TEST(ObstacleGuardPersistence, ASurfaceSeenTwiceBlocksAPointThatMovesWithTheCameraDoesNot) {
  const ObstacleConfig config = noDetours();
  const Corridor corridor = path();
  auto drive = [&](ObstacleGuard& guard, bool phantom) {
    ObstacleState state = ObstacleState::kClear;
    geometry::Transform T_m_c_prev = seen({}, 0.0, 0.0).T_m_c;
    for (int k = 0; k < 6; ++k) {
      const double s = 0.05 * k;
      // The phantom: always 1.5 m ahead of the vehicle, 0.4 m up, in the corridor.
      const auto points = phantom ? std::vector<geometry::Vec3>{{s + 1.8, 0.0, 0.4},
                                                                {s + 1.8, 0.1, 0.45},
                                                                {s + 1.85, 0.05, 0.5}}
                                  : box(3.0, 0.1);
      Scene scene = seen(plus(ground(corridor, 0.5, 9.0), points), s, 0.1 * (k + 1));
      for (vision::StereoFeature& f : scene.frame.features)
        f.cov_c = geometry::Mat3::Identity() * 1e-6;  // 1 mm per axis
      const geometry::Transform T_prev_c = T_m_c_prev.inverse() * scene.T_m_c;
      T_m_c_prev = scene.T_m_c;
      state =
          guard.check(scene.frame, T_prev_c, corridor, scene.T_m_c, s, 0.0, scene.frame.timestamp)
              .state;
    }
    return state;
  };
  ObstacleGuard box_guard(config, kRig), phantom_guard(config, kRig);
  EXPECT_EQ(drive(box_guard, false), ObstacleState::kSlowing);
  EXPECT_EQ(drive(phantom_guard, true), ObstacleState::kClear);
  ObstacleConfig off = config;  // the rule off: the phantom blocks
  off.persistent_only = false;
  ObstacleGuard unfiltered(off, kRig);
  EXPECT_NE(drive(unfiltered, true), ObstacleState::kClear);
}

}  // namespace
}  // namespace vtr::navigation
