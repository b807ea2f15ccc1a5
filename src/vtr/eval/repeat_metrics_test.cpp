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

}  // namespace
}  // namespace vtr::eval
