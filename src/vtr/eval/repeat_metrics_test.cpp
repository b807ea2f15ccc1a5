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
  auto sample = [](std::int64_t submap, double est_deg, double true_deg, bool localized) {
    RepeatSample s;
    s.localized = localized;
    s.submap = submap;
    s.estimate_heading = est_deg * kDeg;
    s.true_yaw = true_deg * kDeg;
    return s;
  };
  // Submap 1's frame is turned 30 degrees from the world, submap 2's -170 (across +-pi).
  std::vector<RepeatSample> samples = {sample(1, 30, 0, true),    sample(1, 40, 10, true),
                                       sample(1, 31, 0, true),    sample(2, -170, 0, true),
                                       sample(2, 178, -15, true), sample(2, 173, -15, false)};
  RepeatSample predicted = sample(2, 150, -15, false);  // 32 degrees off, but predicted
  predicted.vo_predicted = true;
  samples.push_back(predicted);
  RepeatSample starting = sample(1, 0, 0, false);  // before the start was localized
  starting.started = false;
  samples.push_back(starting);
  RepeatSummary s;
  summarizeRepeat(samples, s);
  EXPECT_EQ(s.vo_predicted, 1u);
  EXPECT_EQ(s.vo_lost, 0u);
  // Submap 2's offset is the median of -170, -167: -168.5; the unlocalized frame at 173
  // - (-15) = 188 = -172 is 3.5 off; submap 1's median 30 leaves 1.
  EXPECT_NEAR(s.max_tracked_heading_error_deg, 3.5, 1e-9);
}

}  // namespace
}  // namespace vtr::eval
