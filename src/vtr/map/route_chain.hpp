#pragma once
// The route as the teach wrote it: one chain of submaps, k -> k+1, in the `edges` table
// (docs/map-format.md). The one check of that chain: the repeat refuses a store that fails
// it (navigation::routeChain), `vtr map info` and the route catalogue report the same reason.
//
//   one chain    0 -> 1 -> 2 -> 3
//   a gap        0 -> 1    2 -> 3        two submaps start the route
//   a cycle      0 -> 1 -> 2 -> 0        none does
//   a branch     0 -> 1, 0 -> 2          two edges leave (or enter) one submap
#include <vector>

#include "vtr/map/map_store.hpp"

namespace vtr::map {

/// The store's submap ids in route order, following its edges. Throws MapStoreError naming
/// the file when the store holds no submap or its edges are not one chain through every
/// submap (a gap, a cycle, a branch, an edge to a submap it does not hold).
std::vector<SubmapId> routeChain(const MapStore& store);

}  // namespace vtr::map
