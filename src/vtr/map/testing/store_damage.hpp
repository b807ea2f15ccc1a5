#pragma once
// Test helper (vtr_map_testing): damage a stored route the way a bad disk or a stray write
// would, to check that readers notice and say which submap is unusable.
#include <filesystem>

#include "vtr/map/submap_id.hpp"

namespace vtr::map::testing {

/// Overwrites the first coordinate of submap `id`'s first landmark in its landmark_positions
/// BLOB with a NaN, through SQLite (the store stays a valid database). Throws
/// std::runtime_error when the row is missing or has no landmarks.
void putNanInLandmarks(const std::filesystem::path& store, SubmapId id);

}  // namespace vtr::map::testing
