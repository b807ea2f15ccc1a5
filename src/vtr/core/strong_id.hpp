#pragma once
// Strong id types: an integer key that does not mix with other ids or plain integers
// (a SubmapId is not a TrackId), ordered, hashable and aggregate-initialised,
// `SubmapId{7}`, with the raw number in `.value`.
//
//   struct SubmapIdTag {};
//   using SubmapId = vtr::StrongId<SubmapIdTag, std::int64_t>;
#include <compare>
#include <cstddef>
#include <functional>

namespace vtr {

template <typename Tag, typename T>
struct StrongId {
  using value_type = T;
  T value = 0;
  friend bool operator==(StrongId a, StrongId b) { return a.value == b.value; }
  friend auto operator<=>(StrongId a, StrongId b) { return a.value <=> b.value; }
};

}  // namespace vtr

template <typename Tag, typename T>
struct std::hash<vtr::StrongId<Tag, T>> {
  std::size_t operator()(vtr::StrongId<Tag, T> id) const noexcept {
    return std::hash<T>{}(id.value);
  }
};
