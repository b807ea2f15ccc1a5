#pragma once
// Test helper (vtr_map_testing): finished stores of synthetic submaps whose edges are not the
// chain a teach writes, and meta rows changed behind the store's back, for the checks that
// refuse them (route_chain.hpp, map_schema.hpp).
#include <filesystem>
#include <string>

#include "vtr/map/map_metadata.hpp"

namespace vtr::map::testing {

/// The edges of a store of n submaps (route_chain.hpp draws them):
enum class RouteGraph {
  kChain,   ///< 0 -> 1 -> ... -> n-1, as a teach writes them
  kGap,     ///< the chain without 1 -> 2
  kCycle,   ///< the chain and n-1 -> 0
  kBranch,  ///< the chain with 0 -> 2 instead of 1 -> 2
};

/// Metadata a store accepts (a KITTI-like rig, the synthetic route's mount).
MapMetadata syntheticMetadata();

/// Writes and finishes a new store at `file` of `submaps` (>= 4) synthetic submaps
/// (syntheticSubmap, 11 reference poses each) whose edges make `graph`.
void writeRouteGraph(const std::filesystem::path& file, RouteGraph graph, int submaps = 5);

/// Sets the `meta` row `key` of `store` to `value` through SQLite, as another program could.
void setMetaRow(const std::filesystem::path& store, const std::string& key,
                const std::string& value);

}  // namespace vtr::map::testing
