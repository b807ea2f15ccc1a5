// Unit tests of TrackWindow: observations sum per segment, merge() averages them over the
// window with the latest descriptor, filters on the frames seen overall and sorts by id,
// and dropFront() keeps the remaining segments' observations exactly.
#include "vtr/map/track_window.hpp"

#include <gtest/gtest.h>

#include <array>
#include <stdexcept>

namespace vtr::map {
namespace {

using geometry::Vec3;
using odometry::TrackId;

constexpr int kBytes = 4;

/// Observes track `id` at p_o with a descriptor of four copies of `tag`.
void see(TrackWindow& w, std::uint64_t id, const Vec3& p_o, std::uint8_t tag) {
  const std::array<std::uint8_t, kBytes> d{tag, tag, tag, tag};
  w.observe(TrackId{id}, p_o, d.data(), kBytes);
}

Segment segment(std::int64_t frame) {
  Segment s;
  s.frame_index = frame;
  s.timestamp = 0.1 * static_cast<double>(frame);
  return s;
}

TEST(TrackWindow, ObserveNeedsASegment) {
  TrackWindow w;
  EXPECT_THROW(see(w, 1, Vec3::Zero(), 0), std::logic_error);
}

TEST(TrackWindow, ObservationsSumWithinASegmentAndKeepTheLatestDescriptor) {
  TrackWindow w;
  w.startSegment(segment(0));
  see(w, 7, Vec3(1, 2, 3), 10);
  see(w, 7, Vec3(3, 2, 1), 11);
  see(w, 8, Vec3(0, 0, 5), 20);
  const Segment& s = w.segments().front();
  ASSERT_EQ(s.tracks.size(), 2u);
  const TrackAccumulator& a = s.tracks.at(TrackId{7});
  EXPECT_EQ(a.sum_p_o, Vec3(4, 4, 4));
  EXPECT_EQ(a.count, 2u);
  EXPECT_EQ(s.descriptors.size(), 2u * kBytes);  // one slot per track, overwritten in place
  EXPECT_EQ(s.descriptors[a.descriptor_offset], 11);
  EXPECT_EQ(s.descriptors[s.tracks.at(TrackId{8}).descriptor_offset], 20);
}

TEST(TrackWindow, MergeAveragesOverSegmentsSortsByIdAndTakesTheLatestDescriptor) {
  TrackWindow w;
  w.startSegment(segment(0));
  see(w, 9, Vec3(1, 0, 0), 1);
  see(w, 3, Vec3(0, 0, 10), 5);
  w.startSegment(segment(1));
  see(w, 9, Vec3(2, 0, 0), 2);
  see(w, 9, Vec3(3, 0, 0), 3);
  const std::vector<MergedTrack> all = w.merge(1);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].id, TrackId{3});
  EXPECT_EQ(all[0].mean_p_o, Vec3(0, 0, 10));
  EXPECT_EQ(all[0].count, 1u);
  EXPECT_EQ(all[0].descriptor[0], 5);
  EXPECT_EQ(all[1].id, TrackId{9});
  EXPECT_EQ(all[1].mean_p_o, Vec3(2, 0, 0));  // (1 + 2 + 3) / 3
  EXPECT_EQ(all[1].count, 3u);
  EXPECT_EQ(all[1].frames_seen, 3u);
  EXPECT_EQ(all[1].descriptor[0], 3);
  const std::vector<MergedTrack> seen_twice = w.merge(2);
  ASSERT_EQ(seen_twice.size(), 1u);
  EXPECT_EQ(seen_twice[0].id, TrackId{9});
  EXPECT_TRUE(w.merge(4).empty());
}

TEST(TrackWindow, DropFrontKeepsTheRestAndCountsFramesSeenBeforeTheWindow) {
  TrackWindow w;
  for (std::int64_t k = 0; k < 4; ++k) {
    w.startSegment(segment(k));
    see(w, 1, Vec3(static_cast<double>(k), 0, 0), static_cast<std::uint8_t>(k));  // every segment
    if (k < 2) see(w, 2, Vec3(0, 1, 0), 50);                                      // first half only
  }
  w.dropFront(2);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w.segments().front().frame_index, 2);
  const std::vector<MergedTrack> kept = w.merge(1);
  ASSERT_EQ(kept.size(), 1u);  // track 2 is forgotten with its segments
  EXPECT_EQ(kept[0].id, TrackId{1});
  EXPECT_EQ(kept[0].count, 2u);                  // frames 2 and 3 in the window
  EXPECT_EQ(kept[0].frames_seen, 4u);            // and frames 0, 1 before it
  EXPECT_EQ(kept[0].mean_p_o, Vec3(2.5, 0, 0));  // only the window's positions
  EXPECT_EQ(w.merge(4).size(), 1u);              // min_frames counts frames overall
  EXPECT_TRUE(w.merge(5).empty());
  w.startSegment(segment(4));
  see(w, 2, Vec3(0, 1, 0), 51);  // track 2 seen again: counted afresh
  const std::vector<MergedTrack> again = w.merge(1);
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(again[1].id, TrackId{2});
  EXPECT_EQ(again[1].frames_seen, 1u);
}

TEST(TrackWindow, DropFrontBeyondTheSizeEmptiesTheWindow) {
  TrackWindow w;
  w.startSegment(segment(0));
  see(w, 1, Vec3::Zero(), 0);
  w.dropFront(5);
  EXPECT_EQ(w.size(), 0u);
  EXPECT_TRUE(w.merge(0).empty());
}

}  // namespace
}  // namespace vtr::map
