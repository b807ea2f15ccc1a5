#include "vtr/control/reference_path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "vtr/control/testing/unicycle.hpp"

namespace vtr::control {
namespace {

using testing::arcPath;
using testing::pathFromCurvatures;
using testing::straightPath;
constexpr double kDeg = std::numbers::pi / 180.0;

TEST(ReferencePath, ArcLengthAndStraightProjection) {
  const ReferencePath path(straightPath(5.0));
  ASSERT_EQ(path.size(), 11u);
  EXPECT_DOUBLE_EQ(path.length(), 5.0);
  EXPECT_DOUBLE_EQ(path.arcLength(4), 2.0);
  const PathProjection p = path.project({2.3, 0.4, 0.1});
  EXPECT_EQ(p.segment, 4u);
  EXPECT_EQ(p.closest_pose, 5u);
  EXPECT_NEAR(p.t, 0.6, 1e-12);
  EXPECT_NEAR(p.s, 2.3, 1e-12);
  EXPECT_NEAR(p.lateral_error, 0.4, 1e-12);
  EXPECT_NEAR(p.heading_error, 0.1, 1e-12);
  EXPECT_NEAR(p.distance_to_path, 0.4, 1e-12);
  EXPECT_NEAR(p.curvature, 0.0, 1e-12);
  // Right of the path is negative.
  EXPECT_NEAR(path.project({1.0, -0.25, 0.0}).lateral_error, -0.25, 1e-12);
}

TEST(ReferencePath, EndsAreExtended) {
  const ReferencePath path(straightPath(5.0));
  const PathProjection before = path.project({-0.5, 0.1, 0.0});
  EXPECT_EQ(before.segment, 0u);
  EXPECT_NEAR(before.s, -0.5, 1e-12);
  EXPECT_NEAR(before.lateral_error, 0.1, 1e-12);
  EXPECT_NEAR(before.distance_to_path, std::hypot(0.5, 0.1), 1e-12);
  const PathProjection after = path.project({5.7, -0.2, 0.0});
  EXPECT_EQ(after.segment, 9u);
  EXPECT_NEAR(after.s, 5.7, 1e-12);
  EXPECT_NEAR(after.lateral_error, -0.2, 1e-12);
}

TEST(ReferencePath, ArcCurvatureAndErrors) {
  const double radius = 5.0;
  const ReferencePath left(arcPath(radius, 10.0));
  for (std::size_t i = 0; i < left.size(); ++i) {
    EXPECT_NEAR(left.curvatureAtPose(i), 1.0 / radius, 1e-9) << i;
  }
  const ReferencePath right(arcPath(-radius, 10.0));
  EXPECT_NEAR(right.curvatureAt(3.3), -1.0 / radius, 1e-9);
  // A pose 0.2 m inside the left arc at arc length 4.25 m, heading along the tangent + 5 deg.
  const double phi = 4.25 / radius;
  const double r = radius - 0.2;
  const Pose2D pose{r * std::sin(phi), radius - r * std::cos(phi), phi + 5.0 * kDeg};
  const PathProjection p = left.project(pose);
  EXPECT_EQ(p.segment, 8u);
  // The chord lies inside the arc by at most the sagitta R (1 - cos(0.05)) = 6.2 mm.
  EXPECT_NEAR(p.lateral_error, 0.2, 0.007);
  EXPECT_NEAR(p.heading_error, 5.0 * kDeg, 0.002);
  EXPECT_NEAR(p.s, 4.25, 0.01);
  EXPECT_NEAR(p.curvature, 0.2, 1e-9);
}

TEST(ReferencePath, HeadingIsInterpolatedAndWrapped) {
  const ReferencePath path({{0.0, 0.0, 0.0}, {1.0, 0.0, 0.2}});
  EXPECT_NEAR(path.project({0.5, 0.0, 0.1}).heading_error, 0.0, 1e-12);
  const ReferencePath back(
      {{0.0, 0.0, std::numbers::pi - 0.01}, {-1.0, 0.0, -std::numbers::pi + 0.01}});
  // Reference heading at t = 0.5 is pi; the vehicle at -pi + 0.05 is 0.05 rad left of it.
  EXPECT_NEAR(back.project({-0.5, 0.0, -std::numbers::pi + 0.05}).heading_error, 0.05, 1e-9);
}

TEST(ReferencePath, HintWindowKeepsTheCurrentLegOfAHairpin) {
  // Out 10 m along x, a semicircle of radius 0.5 m to the left, back 10 m at y = 1.
  std::vector<Pose2D> poses = straightPath(10.0);
  const std::vector<double> semi(10, 1.0 / 0.5);  // 10 arcs of pi/20 m each
  const auto turn = pathFromCurvatures(semi, std::numbers::pi * 0.5 / 10.0, poses.back());
  poses.insert(poses.end(), turn.begin() + 1, turn.end());
  std::vector<double> straight_back(20, 0.0);
  const auto back = pathFromCurvatures(straight_back, 0.5, poses.back());
  poses.insert(poses.end(), back.begin() + 1, back.end());
  const ReferencePath path(poses);
  ASSERT_NEAR(poses.back().y, 1.0, 1e-9);
  ASSERT_NEAR(poses.back().x, 0.0, 1e-9);
  const Pose2D q{1.2, 0.6, 0.0};
  // Globally the return leg (0.4 m away) is closest; with a hint on the outward leg the
  // window keeps the outward leg (0.6 m away).
  EXPECT_NEAR(std::abs(path.project(q).lateral_error), 0.4, 1e-9);
  const PathProjection hinted = path.project(q, std::size_t{2}, 5);
  EXPECT_EQ(hinted.segment, 2u);
  EXPECT_NEAR(hinted.lateral_error, 0.6, 1e-9);
}

TEST(ReferencePath, MaxAbsCurvatureOverAnInterval) {
  std::vector<double> kappas(10, 0.0);
  kappas.insert(kappas.end(), 4, -0.5);  // a right turn from s = 5 m to 7 m
  const ReferencePath path(pathFromCurvatures(kappas));
  EXPECT_NEAR(path.maxAbsCurvature(0.0, 3.5), 0.0, 1e-12);
  EXPECT_NEAR(path.maxAbsCurvature(4.0, 6.0), 0.5, 1e-9);
  EXPECT_NEAR(path.maxAbsCurvature(6.0, 4.0), 0.5, 1e-9);
  // Half way between the last straight pose (s = 4.5) and the first turning pose, whose
  // curvature is that of the arc through its neighbours: 2 sin(0.125) / chord ~ -0.25.
  EXPECT_NEAR(path.curvatureAt(4.75), -0.125, 2e-4);
}

TEST(ReferencePath, RejectsBadInput) {
  EXPECT_THROW(ReferencePath({{0.0, 0.0, 0.0}}), std::invalid_argument);
  EXPECT_THROW(ReferencePath({{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}}), std::invalid_argument);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  try {
    ReferencePath({{0.0, 0.0, 0.0}, {1.0, nan, 0.0}});
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pose 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vtr::control
