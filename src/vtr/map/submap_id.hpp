#pragma once
// Strong type for a submap id: the key of a submap in its route's map store.
// Ids are assigned in teach order starting at 0, but the route topology is the
// explicit edge list (SubmapEdge), never "id + 1".
#include <cstdint>

#include "vtr/core/strong_id.hpp"

namespace vtr::map {

struct SubmapIdTag {};
using SubmapId = StrongId<SubmapIdTag, std::int64_t>;

}  // namespace vtr::map
