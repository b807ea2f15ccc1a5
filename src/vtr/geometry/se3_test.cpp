#include "vtr/geometry/se3.hpp"

#include <gtest/gtest.h>

#include <random>

#include "vtr/geometry/rotations.hpp"

namespace vtr::geometry {
namespace {

Vec6 randomTwist(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vec6 xi;
  for (int i = 0; i < 6; ++i) xi(i) = u(rng);
  return xi;
}

TEST(Se3, ExpLogRoundTrip) {
  std::mt19937 rng(1);
  for (int i = 0; i < 200; ++i) {
    const Vec6 xi = randomTwist(rng, 1.5);
    EXPECT_LT((logSE3(expSE3(xi)) - xi).norm(), 1e-9);
  }
}

TEST(Se3, ExpLogNearIdentity) {
  Vec6 xi;
  xi << 1e-12, -2e-12, 3e-12, 1e-13, 0, -1e-13;
  EXPECT_LT((logSE3(expSE3(xi)) - xi).norm(), 1e-15);
  EXPECT_LT((expSE3(Vec6::Zero()).matrix() - Eigen::Matrix4d::Identity()).norm(), 1e-15);
}

TEST(Se3, CompositionMatchesMatrixProduct) {
  std::mt19937 rng(2);
  const Transform T_a_b = expSE3(randomTwist(rng, 1.0));
  const Transform T_b_c = expSE3(randomTwist(rng, 1.0));
  const Vec3 p_c(0.3, -1.2, 4.0);
  const Vec3 p_a = (T_a_b * T_b_c) * p_c;
  const Vec3 expected =
      T_a_b.linear() * (T_b_c.linear() * p_c + T_b_c.translation()) + T_a_b.translation();
  EXPECT_LT((p_a - expected).norm(), 1e-12);
  EXPECT_LT(((T_a_b * T_a_b.inverse()).matrix() - Eigen::Matrix4d::Identity()).norm(), 1e-12);
}

TEST(Se3, LeftJacobianInverse) {
  const Vec3 phi(0.4, -0.9, 1.3);
  EXPECT_LT((leftJacobianSO3(phi) * leftJacobianInvSO3(phi) - Mat3::Identity()).norm(), 1e-12);
}

TEST(Se3, ExpMatchesFiniteComposition) {
  // exp(xi) equals the limit of (I + xi/N)^N; check against many small steps.
  Vec6 xi;
  xi << 0.5, -0.2, 1.0, 0.3, 0.2, -0.6;
  Transform T = Transform::Identity();
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    Transform step = Transform::Identity();
    step.linear() = Mat3::Identity() + skew(xi.tail<3>() / n);
    step.translation() = xi.head<3>() / n;
    T = step * T;
  }
  EXPECT_LT((T.matrix() - expSE3(xi).matrix()).norm(), 1e-3);
}

TEST(Rotations, YawPitchRollRoundTrip) {
  const YawPitchRoll in{0.7, -0.4, 0.25};
  const YawPitchRoll out = toYawPitchRoll(fromYawPitchRoll(in));
  EXPECT_NEAR(out.yaw, in.yaw, 1e-12);
  EXPECT_NEAR(out.pitch, in.pitch, 1e-12);
  EXPECT_NEAR(out.roll, in.roll, 1e-12);
}

TEST(Rotations, PositivePitchIsNoseDown) {
  // Vehicle x forward, z up: positive pitch about y (left) tips x downwards.
  const Mat3 C = fromYawPitchRoll({0.0, 0.3, 0.0});
  EXPECT_LT((C * Vec3::UnitX()).z(), 0.0);
}

TEST(Rotations, WrapAngle) {
  EXPECT_NEAR(wrapAngle(3.5 * M_PI), -0.5 * M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(0.2), 0.2, 1e-15);
}

}  // namespace
}  // namespace vtr::geometry
