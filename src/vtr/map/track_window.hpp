#pragma once
// The frames of the submap being built, grouped by reference pose: a segment
// holds one reference pose and the landmark observations of the frames from it
// up to the next reference pose. Dropping the first segments keeps the second
// half of a finished submap (the 50% overlap) with exactly its observations.
// Used by SubmapBuilder; positions are kept in the odometry frame o.
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <vector>

#include "vtr/geometry/se3.hpp"
#include "vtr/odometry/track_id.hpp"

namespace vtr::map {

struct TrackAccumulator {
  geometry::Vec3 sum_p_o = geometry::Vec3::Zero();  ///< sum of observed positions in o
  std::uint32_t count = 0;                          ///< frames it was seen in
  std::uint32_t descriptor_offset = 0;              ///< latest descriptor in the segment's bytes
};

struct Segment {
  geometry::Transform T_o_c = geometry::Transform::Identity();  ///< camera at the reference pose
  geometry::Transform T_o_v = geometry::Transform::Identity();  ///< vehicle at the reference pose
  std::int64_t frame_index = 0;
  double timestamp = 0.0;
  std::unordered_map<odometry::TrackId, TrackAccumulator> tracks;
  std::vector<std::uint8_t> descriptors;  ///< descriptor_bytes per track entry
};

/// A landmark merged over all segments of the window.
struct MergedTrack {
  odometry::TrackId id;
  geometry::Vec3 mean_p_o = geometry::Vec3::Zero();
  std::uint32_t count = 0;                   ///< frames in the window
  std::uint32_t frames_seen = 0;             ///< frames overall (also before the window)
  const std::uint8_t* descriptor = nullptr;  ///< latest observation, valid until the window changes
};

class TrackWindow {
 public:
  void startSegment(Segment segment);
  /// Adds one observation to the latest segment (there must be one).
  void observe(odometry::TrackId id, const geometry::Vec3& p_o, const std::uint8_t* descriptor,
               int descriptor_bytes);
  /// Tracks seen in at least min_frames frames, sorted by id.
  std::vector<MergedTrack> merge(int min_frames) const;
  /// Drops segments [0, count) and forgets tracks no longer observed in the window.
  void dropFront(std::size_t count);

  const std::deque<Segment>& segments() const { return segments_; }
  std::size_t size() const { return segments_.size(); }

 private:
  std::deque<Segment> segments_;
  std::unordered_map<odometry::TrackId, std::uint32_t> frames_seen_;
};

}  // namespace vtr::map
