#include "vtr/runtime/sensor_health.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vtr::runtime {
namespace {

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// A textured pair (mean about 127), different for every seed.
StereoInput pair(double stamp, int seed) {
  StereoInput in;
  cv::RNG rng(seed);
  in.pair.left = cv::Mat(24, 32, CV_8U);
  in.pair.right = cv::Mat(24, 32, CV_8U);
  rng.fill(in.pair.left, cv::RNG::UNIFORM, 0, 256);
  rng.fill(in.pair.right, cv::RNG::UNIFORM, 0, 256);
  in.pair.stamp = stamp;
  return in;
}

StereoInput filled(double stamp, int grey) {
  StereoInput in = pair(stamp, 1);
  in.pair.left.setTo(grey);
  in.pair.right.setTo(grey);
  return in;
}

TEST(ClassifyFrame, NamesEachFaultAndTheCamera) {
  const SensorFaultConfig c;
  const StereoInput good = pair(0.0, 1);
  EXPECT_FALSE(classifyFrame(good, nullptr, c));
  EXPECT_FALSE(classifyFrame(pair(0.1, 2), &good, c)) << "a new pair is not frozen";

  StereoInput no_right = pair(0.1, 2);
  no_right.pair.right = cv::Mat();
  EXPECT_EQ(describe(classifyFrame(no_right, &good, c)), "right camera missing");
  StereoInput no_left = pair(0.1, 2);
  no_left.pair.left = cv::Mat();
  EXPECT_EQ(classifyFrame(no_left, &good, c).fault, FrameFault::kLeftMissing);
  StereoInput none;
  EXPECT_EQ(describe(classifyFrame(none, &good, c)), "both cameras missing");

  const FrameVerdict black = classifyFrame(filled(0.1, 0), &good, c);
  EXPECT_EQ(describe(black), "images black");
  EXPECT_DOUBLE_EQ(black.mean, 0.0);
  StereoInput dark_left = pair(0.1, 2);
  dark_left.pair.left.setTo(5);  // mean 5 < 8
  EXPECT_EQ(describe(classifyFrame(dark_left, &good, c)), "left image black");
  StereoInput dim = pair(0.1, 2);
  dim.pair.left.setTo(9);  // mean 9: dark, not black
  dim.pair.right.setTo(9);
  EXPECT_FALSE(classifyFrame(dim, &good, c));

  const FrameVerdict white = classifyFrame(filled(0.1, 255), &good, c);
  EXPECT_EQ(describe(white), "images saturated");
  EXPECT_DOUBLE_EQ(white.mean, 255.0);

  StereoInput same = good;  // shared buffers
  EXPECT_EQ(describe(classifyFrame(same, &good, c)), "camera frozen");
  StereoInput copy{{good.pair.left.clone(), good.pair.right.clone(), 0.1, {}}, std::nullopt, 0.0};
  EXPECT_EQ(describe(classifyFrame(copy, &good, c)), "camera frozen") << "byte-identical copy";
  StereoInput right_frozen = pair(0.1, 3);
  right_frozen.pair.right = good.pair.right.clone();
  EXPECT_EQ(describe(classifyFrame(right_frozen, &good, c)), "right camera frozen");
  StereoInput one_pixel = copy;
  one_pixel.pair.left.at<std::uint8_t>(23, 31) ^= 1;
  one_pixel.pair.right.at<std::uint8_t>(0, 0) ^= 1;
  EXPECT_FALSE(classifyFrame(one_pixel, &good, c)) << "one grey level in one pixel differs";
  SensorFaultConfig no_frozen;
  no_frozen.detect_frozen = false;
  EXPECT_FALSE(classifyFrame(copy, &good, no_frozen));
}

TEST(SensorHealth, SkipsShortFaultsAndCountsThem) {
  SensorHealth health;
  EXPECT_TRUE(health.check(pair(0.0, 1)).use);
  const FrameDecision black = health.check(filled(0.1, 0));
  EXPECT_FALSE(black.use);
  EXPECT_FALSE(black.stop);
  EXPECT_TRUE(health.check(pair(0.2, 2)).use);
  const StereoInput last = pair(0.3, 3);
  EXPECT_TRUE(health.check(last).use);
  EXPECT_FALSE(health.check(last).use) << "frozen";
  EXPECT_FALSE(health.check(last).use) << "frozen";
  EXPECT_TRUE(health.check(pair(0.6, 4)).use);
  const SensorFaultCounts& n = health.counts();
  EXPECT_EQ(n.black, 1u);
  EXPECT_EQ(n.frozen, 2u);
  EXPECT_EQ(n.skipped(), 3u);
  EXPECT_EQ(n.longest_run, 2u);
  EXPECT_EQ(describe(n), "3 frames skipped (1 black, 2 frozen; at most 2 in a row)");
  health.reset();
  EXPECT_FALSE(health.counts().any());
}

TEST(SensorHealth, StopsOnTheFrameAfterMaxBadFrames) {
  SensorFaultConfig c;
  c.max_bad_frames = 3;
  c.max_bad_s = 10.0;
  SensorHealth health(c);
  for (int i = 1; i <= 10; ++i) ASSERT_TRUE(health.check(pair(0.1 * i, i)).use);
  const StereoInput frozen = pair(1.0, 10);  // frame 10 repeated from frame 11 on
  for (int i = 11; i <= 13; ++i) {
    StereoInput again = frozen;
    again.pair.stamp = 0.1 * i;
    const FrameDecision d = health.check(again);
    EXPECT_FALSE(d.use);
    EXPECT_FALSE(d.stop) << "frame " << i;
  }
  StereoInput again = frozen;
  again.pair.stamp = 1.4;
  const FrameDecision d = health.check(again);
  ASSERT_TRUE(d.stop);
  EXPECT_EQ(*d.stop, "camera frozen for 0.4 s (frames 11-14 identical to the one before)");
}

TEST(SensorHealth, StopsOnceBadFramesLastMaxBadSeconds) {
  SensorFaultConfig c;
  c.max_bad_frames = 100;
  c.max_bad_s = 0.5;
  SensorHealth health(c);
  ASSERT_TRUE(health.check(pair(1.0, 1)).use);
  StereoInput no_right = pair(1.3, 2);
  no_right.pair.right = cv::Mat();
  EXPECT_FALSE(health.check(no_right).stop) << "0.3 s";
  no_right.pair.stamp = 1.6;
  const FrameDecision d = health.check(no_right);
  ASSERT_TRUE(d.stop) << "0.6 s since the last good frame";
  EXPECT_EQ(*d.stop, "right camera missing for 0.6 s (frames 2-3 without a right image)");
}

TEST(SensorHealth, NamesEveryKindOfAMixedRun) {
  SensorFaultConfig c;
  c.max_bad_frames = 2;
  SensorHealth health(c);
  ASSERT_TRUE(health.check(pair(0.0, 1)).use);
  EXPECT_FALSE(health.check(filled(0.1, 0)).stop);
  EXPECT_FALSE(health.check(filled(0.2, 255)).stop);
  const FrameDecision d = health.check(filled(0.3, 0));
  ASSERT_TRUE(d.stop);
  EXPECT_EQ(*d.stop, "sensor faults for 0.3 s (frames 2-4: 2 black, 1 saturated)");
  const FrameDecision white =
      SensorHealth(SensorFaultConfig{.max_bad_frames = 0}).check(filled(0.0, 255));
  ASSERT_TRUE(white.stop);
  EXPECT_TRUE(has(*white.stop, "images saturated for 0.0 s (frames 1-1, mean grey 255.0 > 250)"))
      << *white.stop;
}

TEST(SensorHealth, DisabledChecksNothing) {
  SensorHealth health(SensorFaultConfig{.enabled = false});
  EXPECT_TRUE(health.check(filled(0.0, 0)).use);
  EXPECT_TRUE(health.check(StereoInput{}).use);
}

TEST(StampCheck, GivesTheStopReasonOnceAfterMaxBadStamps) {
  StampCheck check(2);
  EXPECT_FALSE(check.refused(1.0, 2.0));
  check.accepted();
  EXPECT_FALSE(check.refused(1.0, 2.0));
  EXPECT_FALSE(check.refused(2.0, 2.0));
  const auto why = check.refused(1.5, 2.0);
  ASSERT_TRUE(why);
  EXPECT_EQ(*why,
            "timestamps out of order: 3 frames in a row refused (stamp 1.500 s not after 2.000 s)");
  EXPECT_FALSE(check.refused(1.6, 2.0)) << "said once";
  EXPECT_EQ(check.refusedCount(), 5u);
  EXPECT_TRUE(has(*StampCheck(0).refused(NAN, 1.0), "stamp not finite"));
}

TEST(SensorFaultConfig, RejectsContradictoryThresholds) {
  EXPECT_FALSE(validationError(SensorFaultConfig{}));
  SensorFaultConfig c;
  c.black_mean = 200;
  c.saturated_mean = 100;
  ASSERT_TRUE(validationError(c));
  EXPECT_TRUE(has(*validationError(c), "saturated_mean must be > black_mean"));
}

}  // namespace
}  // namespace vtr::runtime
