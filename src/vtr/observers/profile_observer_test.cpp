#include "vtr/observers/profile_observer.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

namespace vtr::observers {
namespace {

/// A processed repeat frame with the vehicle at x on a straight line.
runtime::SnapshotPtr repeatFrame(double x, std::size_t handoffs, bool waited, double ms) {
  auto s = std::make_shared<runtime::Snapshot>();
  s->processed = true;
  s->truth = runtime::GroundTruth{};
  s->truth->T_w_v.translation() = geometry::Vec3(x, 0, 0);
  auto r = std::make_shared<navigation::RepeatFrame>();
  r->handoffs = handoffs;
  r->handoff_waited = waited;
  s->repeat = r;
  s->times.pipeline_ms = ms;
  return s;
}

TEST(ProfileObserver, SamplesEveryFewMetresWithMemoryCostAndSubmaps) {
  double rss = 100.0;
  ProfileObserver observer("plain-1", {.every_m = 10.0}, [&rss] { return rss += 1.0; });
  // 0.25 m per frame for 45 m; a handoff every 2.5 m, one of them (at 20 m) waited.
  for (int k = 0; k <= 180; ++k) {
    const double x = 0.25 * k;
    observer.onSnapshot(repeatFrame(x, std::size_t(x / 2.5), k == 80, x < 20 ? 10.0 : 20.0));
  }
  const eval::PassProfile p = observer.profile();
  EXPECT_EQ(p.name, "plain-1");
  ASSERT_EQ(p.samples.size(), 6u);  // 0, 10, 20, 30, 40 and the end at 45 m
  for (std::size_t i = 0; i + 1 < p.samples.size(); ++i)
    EXPECT_NEAR(p.samples[i].distance_m, 10.0 * double(i), 1e-6) << i;
  EXPECT_NEAR(p.samples.back().distance_m, 45.0, 1e-6);
  EXPECT_DOUBLE_EQ(p.samples[0].rss_mb, 101.0);
  EXPECT_DOUBLE_EQ(p.samples[5].rss_mb, 106.0);
  EXPECT_NEAR(p.samples[1].ms_per_frame, 10.0, 1e-9);  // frames after 0 m up to 10 m
  EXPECT_NEAR(p.samples[3].ms_per_frame, 20.0, 1e-9);
  EXPECT_EQ(p.samples[2].submaps, 9u);  // 8 handoffs at 20 m, plus the first submap
  EXPECT_EQ(p.samples[1].handoff_waits, 0u);
  EXPECT_EQ(p.samples[2].handoff_waits, 1u);
  EXPECT_EQ(p.samples.back().frames, 181u);
}

TEST(ProfileObserver, CountsTheDistanceOfSkippedFramesButNotTheirCost) {
  ProfileObserver observer("teach", {.every_m = 1.0}, [] { return 5.0; });
  observer.onSnapshot(repeatFrame(0.0, 0, false, 10.0));
  auto skipped = std::make_shared<runtime::Snapshot>(*repeatFrame(0.6, 0, false, 1000.0));
  skipped->processed = false;
  observer.onSnapshot(skipped);
  observer.onSnapshot(repeatFrame(1.2, 0, false, 30.0));
  const eval::PassProfile p = observer.profile();
  ASSERT_EQ(p.samples.size(), 2u);
  EXPECT_NEAR(p.samples[1].distance_m, 1.2, 1e-9);
  EXPECT_NEAR(p.samples[1].ms_per_frame, 30.0, 1e-9);
  EXPECT_EQ(p.samples[1].frames, 2u);
}

TEST(ProfileObserver, TakesTheEndSampleWhenThePassEndsNotWhenAsked) {
  double rss = 300.0;
  ProfileObserver observer("plain-1", {.every_m = 10.0}, [&rss] { return rss; });
  for (int k = 0; k <= 20; ++k) observer.onSnapshot(repeatFrame(0.25 * k, 0, false, 10.0));
  observer.onOutcome(runtime::PassOutcome{});
  rss = 100.0;  // the pass's state freed afterwards
  const eval::PassProfile p = observer.profile();
  ASSERT_EQ(p.samples.size(), 2u);
  EXPECT_NEAR(p.samples[1].distance_m, 5.0, 1e-9);
  EXPECT_DOUBLE_EQ(p.samples[1].rss_mb, 300.0);
  EXPECT_EQ(observer.profile().samples.size(), 2u);
}

TEST(ProfileObserver, RefusesANonPositiveSpacing) {
  EXPECT_THROW(ProfileObserver("x", {.every_m = 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace vtr::observers
