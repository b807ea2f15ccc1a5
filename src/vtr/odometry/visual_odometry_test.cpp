#include "vtr/odometry/visual_odometry.hpp"

#include <gtest/gtest.h>

#include <unordered_map>

#include "vtr/odometry/testing/synthetic_scene.hpp"

namespace vtr::odometry {
namespace {

using geometry::Transform;

Transform poseAt(int k) {
  // Forward along z at 0.5 m per frame with a gentle turn and some bounce.
  geometry::Vec6 xi;
  xi << 0.0, 0.02 * std::sin(0.3 * k), 0.5 * k, 0.0, 0.01 * k, 0.0;
  return geometry::makeTransform(geometry::expSO3(xi.tail<3>()), xi.head<3>());
}

TEST(VisualOdometry, TracksSyntheticSequenceAndKeepsTrackIds) {
  const auto rig = testing::testRig();
  const auto scene = testing::makeScene(3000, 11);
  std::mt19937 rng(2);
  VisualOdometry vo(rig);
  std::unordered_map<std::uint64_t, int> seen;
  FrameEstimate last;
  for (int k = 0; k < 20; ++k) {
    const auto frame = testing::observe(scene, rig, poseAt(k), 0.2, rng);
    last = vo.process(frame);
    EXPECT_EQ(last.track_ids.size(), frame.size());
    for (const auto& id : last.track_ids) ++seen[id.value];
    if (k > 0) {
      EXPECT_EQ(last.status, TrackingStatus::kTracked) << "frame " << k;
    }
  }
  const Transform truth = poseAt(0).inverse() * poseAt(19);
  EXPECT_LT((last.T_o_c.translation() - truth.translation()).norm(), 0.05);  // of 9.5 m
  int multi = 0;
  for (const auto& [id, n] : seen) multi += n > 1;
  EXPECT_GT(multi, 500);  // landmarks tracked across frames keep their id
}

TEST(VisualOdometry, PredictsThroughABadFrameAndRecovers) {
  const auto rig = testing::testRig();
  const auto scene = testing::makeScene(3000, 12);
  std::mt19937 rng(3);
  VisualOdometry vo(rig);
  FrameEstimate est;
  for (int k = 0; k < 12; ++k) {
    vision::StereoFrame frame = testing::observe(scene, rig, poseAt(k), 0.2, rng);
    if (k == 6) frame = vision::StereoFrame{};  // a blurred frame: nothing matched
    est = vo.process(frame);
    if (k == 6) {
      EXPECT_EQ(est.status, TrackingStatus::kPredicted);
      EXPECT_FALSE(est.failure_reason.empty());
      // Constant-velocity prediction: close to the truth on this smooth path.
      EXPECT_LT((est.T_o_c.translation() - (poseAt(0).inverse() * poseAt(6)).translation()).norm(),
                0.1);
    } else if (k > 0) {
      EXPECT_EQ(est.status, TrackingStatus::kTracked) << "frame " << k;
    }
  }
  const Transform truth = poseAt(0).inverse() * poseAt(11);
  EXPECT_LT((est.T_o_c.translation() - truth.translation()).norm(), 0.08);
  EXPECT_TRUE(est.T_o_c.matrix().allFinite());
}

}  // namespace
}  // namespace vtr::odometry
