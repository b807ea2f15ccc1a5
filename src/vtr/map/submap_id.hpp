#pragma once
// Strong type for a submap id: the key of a submap in its route's map store.
// Ids are assigned in teach order starting at 0, but the route topology is the
// explicit edge list (SubmapEdge), never "id + 1".
#include <cstdint>
#include <functional>

namespace vtr::map {

struct SubmapId {
  std::int64_t value = 0;
  friend bool operator==(SubmapId a, SubmapId b) { return a.value == b.value; }
  friend auto operator<=>(SubmapId a, SubmapId b) { return a.value <=> b.value; }
};

}  // namespace vtr::map

template <>
struct std::hash<vtr::map::SubmapId> {
  std::size_t operator()(vtr::map::SubmapId id) const noexcept {
    return std::hash<std::int64_t>{}(id.value);
  }
};
