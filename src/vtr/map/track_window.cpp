#include "vtr/map/track_window.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace vtr::map {

void TrackWindow::startSegment(Segment segment) { segments_.push_back(std::move(segment)); }

void TrackWindow::observe(odometry::TrackId id, const geometry::Vec3& p_o,
                          const std::uint8_t* descriptor, int descriptor_bytes) {
  if (segments_.empty()) throw std::logic_error("TrackWindow::observe: no segment started");
  Segment& segment = segments_.back();
  auto [it, inserted] = segment.tracks.try_emplace(id);
  TrackAccumulator& acc = it->second;
  if (inserted) {
    acc.descriptor_offset = static_cast<std::uint32_t>(segment.descriptors.size());
    segment.descriptors.resize(segment.descriptors.size() + descriptor_bytes);
  }
  std::memcpy(segment.descriptors.data() + acc.descriptor_offset, descriptor, descriptor_bytes);
  acc.sum_p_o += p_o;
  ++acc.count;
  ++frames_seen_[id];
}

std::vector<MergedTrack> TrackWindow::merge(int min_frames) const {
  std::unordered_map<odometry::TrackId, MergedTrack> merged;
  for (const Segment& segment : segments_) {
    for (const auto& [id, acc] : segment.tracks) {
      MergedTrack& m = merged[id];
      m.id = id;
      m.mean_p_o += acc.sum_p_o;  // a sum until divided below
      m.count += acc.count;
      m.descriptor = segment.descriptors.data() + acc.descriptor_offset;  // later segments win
    }
  }
  std::vector<MergedTrack> out;
  out.reserve(merged.size());
  for (auto& [id, m] : merged) {
    const auto seen = frames_seen_.find(id);
    m.frames_seen = seen == frames_seen_.end() ? m.count : seen->second;
    if (static_cast<int>(m.frames_seen) < min_frames) continue;
    m.mean_p_o /= static_cast<double>(m.count);
    out.push_back(m);
  }
  std::sort(out.begin(), out.end(),
            [](const MergedTrack& a, const MergedTrack& b) { return a.id < b.id; });
  return out;
}

void TrackWindow::dropFront(std::size_t count) {
  count = std::min(count, segments_.size());
  segments_.erase(segments_.begin(), segments_.begin() + static_cast<std::ptrdiff_t>(count));
  std::unordered_map<odometry::TrackId, std::uint32_t> kept;
  for (const Segment& segment : segments_) {
    for (const auto& entry : segment.tracks) {
      const auto seen = frames_seen_.find(entry.first);
      if (seen != frames_seen_.end()) kept.insert(*seen);
    }
  }
  frames_seen_ = std::move(kept);
}

}  // namespace vtr::map
