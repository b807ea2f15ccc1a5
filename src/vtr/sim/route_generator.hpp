#pragma once
// Procedural worlds for long routes (scale tests): a seeded, smoothly curving
// route with hills, ramps, banked slopes, ditches, rocks, boxes and short
// corridors placed along it, and ground materials changing every few tens of
// metres. No object comes within the rover's clearance of the route (route_clearance.hpp)
// plus 0.5 m. The spec is a few bytes per metre; meshes are streamed in tiles by
// SceneStreamer, so rendering memory does not grow with length.
#include <cstdint>
#include <string>

#include "vtr/sim/world.hpp"

namespace vtr::sim {

struct GeneratedWorldConfig {
  double length = 2000.0;  ///< metres of route
  std::uint64_t seed = 1;
  double waypoint_spacing = 5.0;
  double feature_spacing = 22.0;  ///< metres between terrain features on the route
  double max_slope_deg = 26.0;
};

/// "generated:<metres>[:<seed>]"; throws std::invalid_argument otherwise.
GeneratedWorldConfig parseGeneratedName(const std::string& name);

WorldSpec generateWorld(const GeneratedWorldConfig& config);

}  // namespace vtr::sim
