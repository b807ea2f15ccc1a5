#include "vtr/odometry/visual_odometry.hpp"

#include <gtest/gtest.h>

#include <numbers>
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

// A ramp's edge at 0.2 m a frame: the camera pitches 8 degrees (70 px at f = 500) in one
// frame, beyond the narrow window around the constant-velocity prior. The frame is matched
// again in the wide window and tracked, not predicted through with the pitch missed.
TEST(VisualOdometry, TracksASuddenPitchInTheWideWindowOnTheSameFrame) {
  const auto rig = testing::testRig();
  const auto scene = testing::makeScene(3000, 13);
  std::mt19937 rng(4);
  const auto pose = [](int k) {
    const double pitch = k >= 6 ? 8.0 * std::numbers::pi / 180.0 : 0.0;
    return geometry::makeTransform(geometry::expSO3(geometry::Vec3(pitch, 0, 0)),
                                   geometry::Vec3(0, 0, 0.2 * k));
  };
  VisualOdometry vo(rig);
  FrameEstimate est;
  for (int k = 0; k < 10; ++k) {
    est = vo.process(testing::observe(scene, rig, pose(k), 0.2, rng));
    if (k > 0) {
      EXPECT_EQ(est.status, TrackingStatus::kTracked) << "frame " << k;
    }
  }
  const Transform error = (pose(0).inverse() * pose(9)).inverse() * est.T_o_c;
  EXPECT_LT(geometry::rotationAngle(error) * 180.0 / std::numbers::pi, 0.2);
  EXPECT_LT(error.translation().norm(), 0.03);
}

// Features of sparse grid cells (vision::StereoFeature::fill) continue their tracks but
// take no part in the motion: a third of the features are fill, half of those 15 px off
// in u and in disparity each frame; the poses equal those of VO on the frames without
// any of them.
TEST(VisualOdometry, FillFeaturesKeepTracksButDoNotMoveTheEstimate) {
  const auto rig = testing::testRig();
  const auto scene = testing::makeScene(3000, 13);
  std::mt19937 rng(4);
  VisualOdometry with_fill(rig), strong_only(rig);
  std::unordered_map<std::uint64_t, int> good_fill_seen, bad_fill_seen;
  FrameEstimate a, b;
  for (int k = 0; k < 15; ++k) {
    std::vector<int> landmark;
    vision::StereoFrame frame = testing::observe(scene, rig, poseAt(k), 0.2, rng, &landmark);
    vision::StereoFrame strong;
    std::vector<int> rows;
    for (std::size_t i = 0; i < frame.size(); ++i) {
      vision::StereoFeature& f = frame.features[i];
      f.fill = landmark[i] % 3 == 0;
      if (landmark[i] % 6 == 0) {
        const double off = k % 2 == 0 ? 15.0 : -15.0;
        f.obs.u += off;
        f.obs.d = std::max(1.0, f.obs.d + off);
        f.p_c = camera::triangulate(rig, f.obs);
      }
      if (!f.fill) {
        strong.features.push_back(f);
        rows.push_back(static_cast<int>(i));
      }
    }
    strong.descriptors.create(static_cast<int>(rows.size()), 32, CV_8U);
    for (std::size_t r = 0; r < rows.size(); ++r)
      frame.descriptors.row(rows[r]).copyTo(strong.descriptors.row(static_cast<int>(r)));
    a = with_fill.process(frame);
    b = strong_only.process(strong);
    ASSERT_EQ(a.status, b.status) << "frame " << k;
    EXPECT_EQ(a.inliers, b.inliers) << "frame " << k;
    EXPECT_LT((a.T_o_c.matrix() - b.T_o_c.matrix()).norm(), 1e-12) << "frame " << k;
    for (std::size_t i = 0; i < frame.size(); ++i)
      if (frame.features[i].fill)
        ++(landmark[i] % 6 == 0 ? bad_fill_seen : good_fill_seen)[a.track_ids[i].value];
  }
  int good_multi = 0, bad_multi = 0;
  for (const auto& [id, n] : good_fill_seen) good_multi += n > 1;
  for (const auto& [id, n] : bad_fill_seen) bad_multi += n > 1;
  EXPECT_GT(good_multi, 100);             // fill features consistent with the motion keep their ids
  EXPECT_LT(bad_multi, good_multi / 10);  // 15 px off: (almost) never continued
}

}  // namespace
}  // namespace vtr::odometry
