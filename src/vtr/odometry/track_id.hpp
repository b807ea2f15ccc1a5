#pragma once
// Strong type for a landmark track: the same id on features of different
// frames means the same physical landmark, tracked by visual odometry.
#include <cstdint>
#include <functional>

namespace vtr::odometry {

struct TrackId {
  std::uint64_t value = 0;
  friend bool operator==(TrackId a, TrackId b) { return a.value == b.value; }
  friend auto operator<=>(TrackId a, TrackId b) { return a.value <=> b.value; }
};

}  // namespace vtr::odometry

template <>
struct std::hash<vtr::odometry::TrackId> {
  std::size_t operator()(vtr::odometry::TrackId id) const noexcept {
    return std::hash<std::uint64_t>{}(id.value);
  }
};
