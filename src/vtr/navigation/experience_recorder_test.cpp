#include "vtr/navigation/experience_recorder.hpp"

#include <gtest/gtest.h>

namespace vtr::navigation {
namespace {

constexpr int kBytes = 32;

/// Features 0..n-1 at fixed points in front of the camera, track ids = index + 100, each
/// descriptor filled with its track's byte and `salt` in the last byte.
struct TestFrame {
  vision::StereoFrame frame;
  std::vector<odometry::TrackId> ids;
};

TestFrame makeFrame(int n, std::uint8_t salt = 0) {
  TestFrame t;
  t.frame.descriptors = cv::Mat(n, kBytes, CV_8UC1);
  for (int i = 0; i < n; ++i) {
    vision::StereoFeature f;
    f.p_c = geometry::Vec3(0.1 * i, 0.05 * i, 5.0 + i);
    t.frame.features.push_back(f);
    t.frame.descriptors.row(i).setTo(static_cast<std::uint8_t>(i));
    t.frame.descriptors.at<std::uint8_t>(i, kBytes - 1) = salt;
    t.ids.push_back(odometry::TrackId{static_cast<std::uint64_t>(100 + i)});
  }
  return t;
}

geometry::Transform along(double x) {
  geometry::Transform T = geometry::Transform::Identity();
  T.translation() = geometry::Vec3(x, 0.0, 0.0);
  return T;
}

ExperienceConfig smallConfig() {
  ExperienceConfig c;
  c.min_landmarks = 3;
  c.dead_reckon_limit_m = 1.0;
  c.max_reacquire_correction_m = 0.1;
  return c;
}

struct Feeder {
  ExperienceRecorder recorder{smallConfig(), kBytes};
  std::int64_t index = 0;
  void add(std::int64_t submap, const TestFrame& t, double x, bool localized,
           double correction = 0.0, double step = 0.5) {
    ExperienceFrame f;
    f.submap = map::SubmapId{submap};
    f.index = index++;
    f.frame = &t.frame;
    f.track_ids = &t.ids;
    f.T_m_c = along(x);
    f.localized = localized;
    f.correction_m = correction;
    f.distance_step = step;
    recorder.add(f);
  }
};

TEST(ExperienceRecorder, LandmarksInTheSubmapFrameOnceTheSubmapIsLeft) {
  Feeder feed;
  const TestFrame a = makeFrame(5, 1), b = makeFrame(5, 2);
  feed.add(0, a, 0.0, true);
  feed.add(0, b, 0.2, true);
  EXPECT_TRUE(feed.recorder.takeFinished().empty());  // still in submap 0
  feed.add(1, a, 0.0, true);
  const std::vector<map::SubmapExperience> done = feed.recorder.takeFinished();
  ASSERT_EQ(done.size(), 1u);
  const map::SubmapExperience& e = done[0];
  EXPECT_EQ(e.submap.value, 0);
  ASSERT_EQ(e.landmarkCount(), 5u);
  EXPECT_EQ(e.first_frame, 0);
  EXPECT_EQ(e.frame_count, 2);
  EXPECT_DOUBLE_EQ(e.localized_fraction, 1.0);
  // Sorted by observations then track id: landmark j is feature j, mean of x and x + 0.2.
  for (int j = 0; j < 5; ++j) {
    EXPECT_NEAR(e.landmarks_m(0, j), 0.1 * j + 0.1, 1e-6);
    EXPECT_NEAR(e.landmarks_m(2, j), 5.0 + j, 1e-6);
    EXPECT_EQ(e.observations[static_cast<std::size_t>(j)], 2);
    EXPECT_EQ(e.descriptors.at<std::uint8_t>(j, 0), j);
    EXPECT_EQ(e.descriptors.at<std::uint8_t>(j, kBytes - 1), 2);  // the latest
  }
}

TEST(ExperienceRecorder, DeadReckonedFramesKeptOnlyWhenTheNextLocalizationConfirmsThem) {
  for (const double correction : {0.05, 0.5}) {
    Feeder feed;
    const TestFrame t = makeFrame(4);
    feed.add(0, t, 0.0, true);
    feed.add(0, t, 0.5, false);  // 0.5 m on VO
    feed.add(0, t, 1.0, false);  // 1.0 m: still inside the limit
    feed.add(0, t, 1.5, true, correction);
    const std::vector<map::SubmapExperience> done = feed.recorder.flush();
    ASSERT_EQ(done.size(), 1u);
    const int expected = correction < 0.1 ? 4 : 2;
    EXPECT_EQ(done[0].observations[0], expected) << "correction " << correction;
    EXPECT_DOUBLE_EQ(done[0].localized_fraction, 0.5);
    EXPECT_EQ(feed.recorder.stats().frames_dropped, correction < 0.1 ? 0u : 2u);
  }
}

TEST(ExperienceRecorder, FramesPastTheDeadReckonLimitAndBeforeTheFirstLocalizationAreDropped) {
  Feeder feed;
  const TestFrame t = makeFrame(4);
  feed.add(0, t, 0.0, false);  // before the pass first localized: never
  feed.add(0, t, 0.0, true);
  feed.add(0, t, 0.6, false, 0.0, 0.6);
  feed.add(0, t, 1.2, false, 0.0, 0.6);  // 1.2 m > 1.0 m
  feed.add(0, t, 1.8, true, 0.01);
  const std::vector<map::SubmapExperience> done = feed.recorder.flush();
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].observations[0], 3);  // localized twice and the one frame within 1 m
  EXPECT_EQ(done[0].frame_count, 5);
}

TEST(ExperienceRecorder, ASubmapWithTooFewUsableFramesIsSkippedWithTheReason) {
  Feeder feed;
  const TestFrame t = makeFrame(4);
  feed.add(0, t, 0.0, true);
  feed.add(0, t, 0.1, true);
  for (int k = 0; k < 5; ++k) feed.add(1, t, 0.6 * k, false, 0.0, 0.6);  // mostly past the limit
  feed.add(2, t, 0.0, true, 1.0);  // and the dropout ends with a large correction
  feed.recorder.takeFinished();
  const ExperienceRecorderStats& s = feed.recorder.stats();
  ASSERT_EQ(s.skipped.size(), 1u);
  EXPECT_EQ(s.skipped[0], "submap 1: 0 % of frames usable (need 50 %)");
  EXPECT_EQ(s.experiences, 1u);  // submap 0
}

TEST(ExperienceRecorder, HeldFramesKeepTheirSubmapOpenAcrossAHandoff) {
  Feeder feed;
  const TestFrame t = makeFrame(4);
  feed.add(0, t, 0.0, true);
  feed.add(0, t, 0.3, false, 0.0, 0.3);
  feed.add(1, t, 0.0, false, 0.0, 0.3);               // handoff during the dropout
  EXPECT_TRUE(feed.recorder.takeFinished().empty());  // submap 0 waits for the outcome
  feed.add(1, t, 0.3, true, 0.02);
  const std::vector<map::SubmapExperience> done = feed.recorder.takeFinished();
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].observations[0], 2);
}

TEST(ExperienceRecorder, RejectsFramesWhoseTrackIdsDoNotFit) {
  Feeder feed;
  TestFrame t = makeFrame(4);
  t.ids.pop_back();
  EXPECT_THROW(feed.add(0, t, 0.0, true), std::invalid_argument);
  ExperienceConfig bad;
  bad.max_landmarks = 2;
  EXPECT_THROW(ExperienceRecorder(bad, kBytes), std::invalid_argument);
}

}  // namespace
}  // namespace vtr::navigation
