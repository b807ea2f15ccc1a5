#pragma once
// Strong type for a landmark track: the same id on features of different
// frames means the same physical landmark, tracked by visual odometry.
#include <cstdint>

#include "vtr/core/strong_id.hpp"

namespace vtr::odometry {

struct TrackIdTag {};
using TrackId = StrongId<TrackIdTag, std::uint64_t>;

}  // namespace vtr::odometry
