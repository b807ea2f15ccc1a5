#include "vtr/eval/repeat_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace vtr::eval {
namespace {

TEST(GroundTrack, SignedLateralAndArcLengthOnAnLShape) {
  const GroundTrack track({{0, 0}, {10, 0}, {10, 10}});
  EXPECT_DOUBLE_EQ(track.length(), 20.0);
  const auto left = track.project({4, 0.3});
  EXPECT_NEAR(left.lateral, 0.3, 1e-12);
  EXPECT_NEAR(left.s, 4.0, 1e-12);
  const auto right = track.project({10.2, 5});  // right of the northbound leg
  EXPECT_NEAR(right.lateral, -0.2, 1e-12);
  EXPECT_NEAR(right.s, 15.0, 1e-12);
  EXPECT_NEAR(right.heading, std::numbers::pi / 2, 1e-12);
  const auto before = track.project({-1, 0.5});  // first segment extended backwards
  EXPECT_NEAR(before.lateral, 0.5, 1e-12);
  EXPECT_NEAR(before.s, -1.0, 1e-12);
}

TEST(GroundTrack, RejectsADegenerateTrack) {
  EXPECT_THROW(GroundTrack({{1, 1}, {1, 1}}), std::invalid_argument);
}

TEST(RepeatMetrics, ErrorStatsAndDropouts) {
  std::vector<RepeatSample> samples;
  for (int i = 0; i < 100; ++i) {
    RepeatSample s;
    s.distance = 0.1 * i;
    s.lateral_true = (i % 2 ? 0.1 : -0.1);
    s.localized = !(i >= 20 && i < 30);  // a dropout from 1.9 m (last localized) to 3.0 m
    s.processing_ms = i;
    samples.push_back(s);
  }
  samples[50].lateral_true = 0.5;
  RepeatSummary summary;
  summarizeRepeat(samples, summary);
  EXPECT_EQ(summary.frames, 100u);
  EXPECT_NEAR(summary.lateral.max, 0.5, 1e-12);
  EXPECT_NEAR(summary.lateral.rms, std::sqrt((99 * 0.01 + 0.25) / 100), 1e-12);
  EXPECT_NEAR(summary.lateral.p95, 0.1, 1e-12);
  EXPECT_NEAR(summary.localized_percent, 100.0 * 8.9 / 9.9, 1e-9);  // 1.0 m of 9.9 m on VO
  EXPECT_NEAR(summary.longest_dropout_m, 1.0,
              1e-9);  // first unlocalized at 2.0 m, relocalized at 3.0 m
  EXPECT_NEAR(summary.median_ms, 49.5, 1e-12);
}

}  // namespace
}  // namespace vtr::eval

namespace vtr::eval {
namespace {

TEST(RepeatMetrics, FramesStandingStillAtTheStartDoNotCountAgainstLocalization) {
  std::vector<RepeatSample> samples(30);
  for (int i = 0; i < 30; ++i) {
    samples[i].distance = i < 20 ? 0.0 : 0.1 * (i - 19);  // 20 frames searching the start
    samples[i].localized = i >= 19;
  }
  RepeatSummary summary;
  summarizeRepeat(samples, summary);
  EXPECT_NEAR(summary.localized_percent, 100.0, 1e-9);
  EXPECT_NEAR(summary.longest_dropout_m, 0.0, 1e-12);
}

TEST(RepeatMetrics, VoStatesAndTheTrackedHeadingErrorAfterEachSubmapsFrameIsTurnedOntoTheWorld) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  auto rot = [](double yaw_deg, double pitch_deg) {
    return Eigen::Matrix3d(Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(pitch_deg * kDeg, Eigen::Vector3d::UnitY()));
  };
  // Submap 1's frame is the world turned 30 degrees; submap 2's is tilted 20 degrees (a slope):
  // a yaw compared in the plane would read its tilt as heading error, the attitudes do not.
  const Eigen::Matrix3d R_w_m1 = rot(30, 0), R_w_m2 = rot(-170, 20);
  auto sample = [](std::int64_t submap, const Eigen::Matrix3d& R_w_m, const Eigen::Matrix3d& R_w_v,
                   double error_deg, bool localized) {
    RepeatSample s;
    s.localized = localized;
    s.submap = submap;
    s.R_w_v = R_w_v;
    s.R_m_v = R_w_m.transpose() * R_w_v *
              Eigen::Matrix3d(Eigen::AngleAxisd(error_deg * kDeg, Eigen::Vector3d::UnitZ()));
    return s;
  };
  std::vector<RepeatSample> samples = {
      sample(1, R_w_m1, rot(0, 0), 0.0, true), sample(1, R_w_m1, rot(10, 2), 0.0, true),
      sample(2, R_w_m2, rot(60, 5), 0.0, true), sample(2, R_w_m2, rot(80, -3), 0.0, true),
      sample(2, R_w_m2, rot(95, 0), 3.5, false)};  // tracked, unlocalized, 3.5 degrees off
  RepeatSample predicted = sample(2, R_w_m2, rot(95, 0), 30.0, false);
  predicted.vo_predicted = true;  // 30 degrees off, but predicted: not counted
  samples.push_back(predicted);
  RepeatSample starting = sample(1, R_w_m1, rot(0, 0), 40.0, false);
  starting.started = false;  // before the start was localized
  samples.push_back(starting);
  RepeatSummary s;
  summarizeRepeat(samples, s);
  EXPECT_EQ(s.vo_predicted, 1u);
  EXPECT_EQ(s.vo_lost, 0u);
  // Only localized frames make a submap's rotation: the worst is the tracked frame's 3.5.
  EXPECT_NEAR(s.max_tracked_heading_error_deg, 3.5, 1e-6);
}

}  // namespace
}  // namespace vtr::eval
