#include "vtr/map/projection_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "vtr/geometry/rotations.hpp"

namespace vtr::map {
namespace {

using geometry::Mat3;
using geometry::Transform;
using geometry::Vec3;

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(ProjectionFrame, RotationIsOrthonormalWithThirdColumnN) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const Vec3 n = Vec3(u(rng), u(rng), u(rng)).normalized();
    const Mat3 C_m_v0 = geometry::expSO3(Vec3(3 * u(rng), 3 * u(rng), 3 * u(rng)));
    const Mat3 C_m_p = projectionRotation(projectionAngles(n, C_m_v0));
    EXPECT_LT((C_m_p.transpose() * C_m_p - Mat3::Identity()).norm(), 1e-12);
    EXPECT_NEAR(C_m_p.determinant(), 1.0, 1e-12);
    EXPECT_LT((C_m_p.col(2) - n).norm(), 1e-12) << "trial " << trial;
  }
}

TEST(ProjectionFrame, AnglesMatchEquationsSevenAndEight) {
  const Vec3 n = Vec3(0.2, -0.3, 0.9).normalized();
  const ProjectionAngles a = projectionAngles(n, Mat3::Identity());
  EXPECT_NEAR(a.beta, std::asin(-n.x()), 1e-15);
  EXPECT_NEAR(a.gamma, std::atan2(std::cos(a.beta) * n.y(), std::cos(a.beta) * n.z()), 1e-15);
  // The passive product's third column, written out: [-sin b, cos b sin g, cos b cos g].
  const Vec3 third(-std::sin(a.beta), std::cos(a.beta) * std::sin(a.gamma),
                   std::cos(a.beta) * std::cos(a.gamma));
  EXPECT_LT((third - n).norm(), 1e-12);
}

TEST(ProjectionFrame, FirstReferenceHeadingIsZero) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    // A vehicle pitched and rolled up to ~30 degrees on a plane tilted up to ~30 degrees.
    const Mat3 C_m_g = geometry::fromYawPitchRoll({3 * u(rng), 0.5 * u(rng), 0.5 * u(rng)});
    const Mat3 C_g_v = geometry::fromYawPitchRoll({3 * u(rng), 0.2 * u(rng), 0.2 * u(rng)});
    const Transform T_m_v0 = geometry::makeTransform(C_m_g * C_g_v, Vec3(u(rng), u(rng), u(rng)));
    const Transform T_m_p = projectionFrame(C_m_g.col(2), T_m_v0);
    const Transform T_p_v0 = toProjectionFrame(T_m_p, T_m_v0);
    EXPECT_LT(T_p_v0.translation().norm(), 1e-12);
    const Vec3 x_v0_in_p = T_p_v0.linear().col(0);
    EXPECT_NEAR(x_v0_in_p.y(), 0.0, 1e-12);
    EXPECT_GT(x_v0_in_p.x(), 0.0);
    EXPECT_NEAR(toPose2(T_p_v0).theta, 0.0, 1e-12);
  }
}

TEST(ProjectionFrame, ProjectsAVehiclePoseToTwoD) {
  // Flat ground, v_0 heading 30 deg in m: p's x axis follows v_0's heading.
  const Transform T_m_v0 =
      geometry::makeTransform(geometry::fromYawPitchRoll({30 * kDeg, 0, 0}), Vec3(1, 2, 0.3));
  const Transform T_m_p = projectionFrame(Vec3::UnitZ(), T_m_v0);
  const Vec3 ahead(std::cos(30 * kDeg), std::sin(30 * kDeg), 0.0);
  const Vec3 left(-std::sin(30 * kDeg), std::cos(30 * kDeg), 0.0);
  const Transform T_m_v =
      geometry::makeTransform(geometry::fromYawPitchRoll({40 * kDeg, 0.1, -0.05}),
                              T_m_v0.translation() + 2.0 * ahead + 0.5 * left + Vec3(0, 0, 0.25));
  const geometry::Pose2D pose = projectTo2d(T_m_p, T_m_v);
  EXPECT_NEAR(pose.x, 2.0, 1e-12);
  EXPECT_NEAR(pose.y, 0.5, 1e-12);
  EXPECT_NEAR(pose.theta, 10 * kDeg, 1e-12);
  EXPECT_NEAR(toProjectionFrame(T_m_p, T_m_v).translation().z(), 0.25, 1e-12);
}

TEST(ProjectionFrame, ReferencePathInPIsRelativeToTheFirstPose) {
  // Eq. (9) as intended: r_p_k = C_m_p^T (r_m_v_k - r_m_v_0), C_p_v_k = C_m_p^T C_m_v_k.
  const Vec3 n = Vec3(0.1, -0.95, 0.05).normalized();
  const Transform T_m_v0 =
      geometry::makeTransform(geometry::expSO3(Vec3(1.5, 0.1, 0.2)), Vec3(0, 1.2, 0));
  const Transform T_m_vk =
      geometry::makeTransform(geometry::expSO3(Vec3(1.4, 0.2, 0.1)), Vec3(0.3, 1.1, 4));
  const Transform T_m_p = projectionFrame(n, T_m_v0);
  const Transform T_p_vk = toProjectionFrame(T_m_p, T_m_vk);
  const Mat3 C_m_p = T_m_p.linear();
  EXPECT_LT(
      (T_p_vk.translation() - C_m_p.transpose() * (T_m_vk.translation() - T_m_v0.translation()))
          .norm(),
      1e-12);
  EXPECT_LT((T_p_vk.linear() - C_m_p.transpose() * T_m_vk.linear()).norm(), 1e-12);
  EXPECT_LT(((T_m_p * T_p_vk).matrix() - T_m_vk.matrix()).norm(), 1e-12);
}

}  // namespace
}  // namespace vtr::map
