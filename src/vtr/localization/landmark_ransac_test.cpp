#include "vtr/localization/landmark_ransac.hpp"

#include <gtest/gtest.h>

#include <set>

#include "vtr/localization/testing/synthetic_map.hpp"

namespace vtr::localization {
namespace {

using namespace vtr::localization::testing;

// Correspondences landmark -> current feature from T_m_c, the first
// `outliers` of them paired with a wrong feature.
std::vector<odometry::Correspondence> correspondences(const geometry::Transform& T_m_c, int n,
                                                      int outliers, unsigned seed) {
  const camera::StereoRig rig = testRig();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-8, 8), y(-2, 1.5), z(3, 30);
  std::normal_distribution<double> noise(0.0, 0.2);
  std::vector<odometry::Correspondence> cs;
  while (static_cast<int>(cs.size()) < n) {
    const geometry::Vec3 p_c(x(rng), y(rng), z(rng));
    camera::StereoObservation o = camera::project(rig, p_c);
    o.u += noise(rng);
    o.v += noise(rng);
    o.d += noise(rng);
    odometry::Correspondence c;
    c.p_r = T_m_c * p_c;
    c.obs_c = o;
    c.p_c = camera::triangulate(rig, o);
    cs.push_back(c);
  }
  for (int i = 0; i < outliers; ++i) std::swap(cs[i].p_r, cs[(i + 7) % outliers].p_r);
  return cs;
}

TEST(LandmarkRansac, RecoversThePoseWithHalfOutliers) {
  const geometry::Transform T_m_c = truePose();
  const auto cs = correspondences(T_m_c, 400, 200, 1);
  std::mt19937 rng(3);
  const LandmarkRansacResult r =
      estimateLandmarkPose(testRig(), cs, offsetPose(T_m_c, 0.5, 5.0).inverse(), {}, rng);
  ASSERT_GE(r.inliers.size(), 190u);
  const std::set<int> inliers(r.inliers.begin(), r.inliers.end());
  int wrong = 0;
  for (int i : inliers) wrong += i < 200;
  EXPECT_LE(wrong, 2);
  const geometry::Transform error = r.T_c_m * T_m_c;
  EXPECT_LT(error.translation().norm(), 0.02);
  EXPECT_LT(geometry::rotationAngle(error), 0.2 * M_PI / 180.0);
  EXPECT_LE(r.iterations, LandmarkRansacConfig{}.max_iterations);
}

TEST(LandmarkRansac, StopsEarlyWhenAlmostAllAreInliers) {
  const auto cs = correspondences(truePose(), 300, 0, 2);
  std::mt19937 rng(3);
  const LandmarkRansacResult r = estimateLandmarkPose(testRig(), cs, truePose().inverse(), {}, rng);
  EXPECT_GE(r.inliers.size(), 295u);
  EXPECT_EQ(r.iterations, LandmarkRansacConfig{}.min_iterations);
}

TEST(LandmarkRansac, TooFewCorrespondencesGiveNoInliers) {
  const auto cs = correspondences(truePose(), 2, 0, 2);
  std::mt19937 rng(3);
  EXPECT_TRUE(estimateLandmarkPose(testRig(), cs, truePose().inverse(), {}, rng).inliers.empty());
}

TEST(LandmarkRansac, OneSidedInliersUseOnlyTheCurrentObservation) {
  auto cs = correspondences(truePose(), 50, 0, 4);
  for (auto& c : cs) c.obs_r = {-1e6, -1e6, 1.0};  // garbage on the reference side
  EXPECT_EQ(oneSidedInliers(testRig(), truePose().inverse(), cs, 2.0).size(), 50u);
  EXPECT_EQ(oneSidedInliers(testRig(), offsetPose(truePose(), 0.5, 0).inverse(), cs, 2.0).size(),
            0u);
}

}  // namespace
}  // namespace vtr::localization
