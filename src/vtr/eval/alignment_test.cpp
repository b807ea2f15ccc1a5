#include "vtr/eval/alignment.hpp"

#include <gtest/gtest.h>

#include <random>

namespace vtr::eval {
namespace {

using geometry::Vec3;

TEST(Alignment, RecoversAKnownRigidTransformExactly) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  std::vector<Vec3> b;
  for (int i = 0; i < 40; ++i) b.emplace_back(u(rng), u(rng), 0.1 * u(rng));
  const geometry::Transform T_a_b =
      geometry::expSE3((geometry::Vec6() << 5.0, -2.0, 1.0, 0.3, -0.2, 2.5).finished());
  std::vector<Vec3> a;
  for (const Vec3& p : b) a.push_back(T_a_b * p);
  const geometry::Transform T = alignRigid(a, b);
  EXPECT_LT((T.matrix() - T_a_b.matrix()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(alignedRmse(a, b, T), 1e-9);
}

TEST(Alignment, RmseOfAKnownOffset) {
  // a is the square b lifted into the saddle z = x * y (+-1): no rigid motion
  // reduces that, so the alignment is the identity and the RMSE is 1.
  std::vector<Vec3> a, b;
  for (double x : {-1.0, 1.0}) {
    for (double y : {-1.0, 1.0}) {
      b.emplace_back(x, y, 0.0);
      a.emplace_back(x, y, x * y);
    }
  }
  const geometry::Transform T = alignRigid(a, b);
  EXPECT_LT((T.matrix() - Eigen::Matrix4d::Identity()).norm(), 1e-9);
  EXPECT_NEAR(alignedRmse(a, b, T), 1.0, 1e-9);
}

TEST(Alignment, RejectsMismatchedSizes) {
  EXPECT_THROW(alignRigid({Vec3::Zero(), Vec3::Ones()}, {Vec3::Zero()}), std::invalid_argument);
}

}  // namespace
}  // namespace vtr::eval
