#include "vtr/odometry/motion_ransac.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "vtr/odometry/pose_refiner.hpp"
#include "vtr/odometry/testing/synthetic_scene.hpp"

namespace vtr::odometry {
namespace {

using geometry::Transform;
using geometry::Vec6;

Transform knownMotion() {
  Vec6 xi;
  xi << 0.05, -0.02, 0.8, 0.01, 0.03, -0.02;  // ~0.8 m forward, ~2 degrees
  return geometry::expSE3(xi);
}

// Correspondences of a scene seen before (r) and after (c) a motion, with a
// share of them replaced by random wrong matches.
std::vector<Correspondence> makeCorrespondences(const Transform& T_c_r, double outlier_share,
                                                double sigma_px, unsigned seed) {
  const auto rig = testing::testRig();
  const auto scene = testing::makeScene(400, seed);
  std::mt19937 rng(seed);
  const auto ref = testing::observe(scene, rig, Transform::Identity(), sigma_px, rng);
  std::vector<Correspondence> cs;
  std::normal_distribution<double> noise(0.0, sigma_px);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (const auto& f : ref.features) {
    const geometry::Vec3 p_c_true = T_c_r * f.p_c;
    if (p_c_true.z() < 1.0) continue;
    camera::StereoObservation o = camera::project(rig, p_c_true);
    if (u01(rng) < outlier_share) {  // a wrong match somewhere else in the image
      o = {u01(rng) * rig.width, u01(rng) * rig.height, 1.0 + 40.0 * u01(rng)};
    }
    o.u += noise(rng);
    o.v += noise(rng);
    o.d += noise(rng);
    cs.push_back({0, 0, f.p_c, f.obs, camera::triangulate(rig, o), o});
  }
  return cs;
}

double translationError(const Transform& a, const Transform& b) {
  return (a.inverse() * b).translation().norm();
}
double rotationErrorDeg(const Transform& a, const Transform& b) {
  return geometry::rotationAngle(a.inverse() * b) * 180.0 / M_PI;
}

TEST(FitRigid, RecoversExactTransform) {
  const Transform T = knownMotion();
  std::vector<geometry::Vec3> a{{1, 2, 5}, {-2, 0.5, 8}, {0.3, -1, 12}, {4, 1, 20}}, b;
  for (const auto& p : a) b.push_back(T * p);
  const auto fit = fitRigid(a, b);
  ASSERT_TRUE(fit);
  EXPECT_LT((fit->matrix() - T.matrix()).norm(), 1e-9);
  EXPECT_FALSE(fitRigid({{0, 0, 1}, {0, 0, 2}, {0, 0, 3}}, {{0, 0, 1}, {0, 0, 2}, {0, 0, 3}}));
}

TEST(MotionRansac, FindsMotionWithFortyPercentOutliers) {
  const Transform T = knownMotion();
  const auto cs = makeCorrespondences(T, 0.4, 0.3, 3);
  std::mt19937 rng(1);
  const auto result = estimateMotionRansac(testing::testRig(), cs, std::nullopt,
                                           RansacConfig{200, 2.0, 12, 0}, rng);
  ASSERT_TRUE(result);
  // About 60% inliers; outliers that fall inside 2 px by chance are rare.
  const double share = double(result->inliers.size()) / cs.size();
  EXPECT_GT(share, 0.5);
  EXPECT_LT(share, 0.7);
  EXPECT_LT(translationError(result->T_c_r, T), 0.05);
  EXPECT_LT(rotationErrorDeg(result->T_c_r, T), 0.5);
}

TEST(MotionRansac, RefusesPureNoise) {
  const auto cs = makeCorrespondences(knownMotion(), 1.0, 0.3, 4);
  std::mt19937 rng(1);
  EXPECT_FALSE(estimateMotionRansac(testing::testRig(), cs, std::nullopt,
                                    RansacConfig{200, 1.0, 40, 0}, rng));
}

TEST(PoseRefiner, RecoversKnownMotionFromPerturbedStart) {
  const Transform T = knownMotion();
  const auto cs = makeCorrespondences(T, 0.0, 0.2, 5);
  std::vector<int> all(cs.size());
  std::iota(all.begin(), all.end(), 0);
  Vec6 kick;
  kick << 0.1, -0.05, 0.2, 0.02, -0.02, 0.03;
  const RefineResult r =
      refinePose(testing::testRig(), geometry::expSE3(kick) * T, cs, all, RefineConfig{});
  EXPECT_LT(translationError(r.T_c_r, T), 0.01);
  EXPECT_LT(rotationErrorDeg(r.T_c_r, T), 0.05);
  EXPECT_LT(r.rms_px, 0.6);  // noise of 0.2 px on three coordinates, both directions
}

TEST(PoseRefiner, CauchyLossResistsGrossOutliers) {
  const Transform T = knownMotion();
  const auto cs = makeCorrespondences(T, 0.1, 0.2, 6);
  std::vector<int> all(cs.size());
  std::iota(all.begin(), all.end(), 0);
  const RefineResult r = refinePose(testing::testRig(), T, cs, all, RefineConfig{20, 1.0});
  EXPECT_LT(translationError(r.T_c_r, T), 0.03);
}

}  // namespace
}  // namespace vtr::odometry
