#include "vtr/eval/reconstruction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "vtr/geometry/rotations.hpp"

namespace vtr::eval {
namespace {

using geometry::Transform;
using geometry::Vec3;

Transform at(double x, double y, double z) {
  return geometry::makeTransform(Eigen::Matrix3d::Identity(), {x, y, z});
}

TEST(Reconstruction, ExactChainHasNoErrorWhereverItStarts) {
  // The chain is in its own frame v0; the truth starts elsewhere and turned 90 degrees.
  const Transform T_w_v0 =
      geometry::makeTransform(geometry::rotZ(std::numbers::pi / 2).transpose(), {5, -2, 1});
  std::vector<ChainPair> pairs;
  for (int k = 0; k <= 10; ++k) pairs.push_back({at(k, 0, 0), T_w_v0 * at(k, 0, 0)});
  const Reconstruction r = compareReconstruction(pairs);
  EXPECT_NEAR(r.length_m, 10.0, 1e-12);
  EXPECT_NEAR(r.final_error_m, 0.0, 1e-12);
  EXPECT_NEAR(r.p_w_est.back().x(), r.p_w_true.back().x(), 1e-12);
  EXPECT_NEAR(r.p_w_est.back().y(), r.p_w_true.back().y(), 1e-12);
}

TEST(Reconstruction, PitchDriftLiftsTheChainOffTheGround) {
  // The chain climbs 1 % (a small pitch error) while the truth stays flat: 100 m -> 1 m up.
  std::vector<ChainPair> pairs;
  for (int k = 0; k <= 100; ++k) pairs.push_back({at(k, 0, 0.01 * k), at(k, 0, 0)});
  const Reconstruction r = compareReconstruction(pairs);
  EXPECT_NEAR(r.length_m, 100.0, 1e-9);
  EXPECT_NEAR(r.final_error_m, 1.0, 1e-9);
  EXPECT_NEAR(r.final_error_percent, 1.0, 1e-9);
  EXPECT_NEAR(r.final_height_error_m, 1.0, 1e-9);
  EXPECT_NEAR(r.error_m[50], 0.5, 1e-9);
  EXPECT_NEAR(r.distance_m[50], 50.0, 1e-9);
}

TEST(Reconstruction, ChainIsAnchoredAtItsFirstPose) {
  // A chain whose first pose is not the identity is re-anchored at it.
  std::vector<ChainPair> pairs{{at(3, 3, 3), at(0, 0, 0)}, {at(4, 3, 3), at(1, 0, 0)}};
  EXPECT_NEAR(compareReconstruction(pairs).final_error_m, 0.0, 1e-12);
}

TEST(Reconstruction, RefusesFewerThanTwoPoses) {
  EXPECT_THROW(compareReconstruction({}), std::invalid_argument);
  EXPECT_THROW(compareReconstruction({{}}), std::invalid_argument);
}

}  // namespace
}  // namespace vtr::eval
