#pragma once
// The route catalogue: what the routes of a map folder hold, from their stores alone (no
// submap is decoded): length, submaps, complete or unfinished, the passes driven on each with
// their outcome and the experiences they left, the size on disk. One description for
// `vtr map info`, the console's route list and the ROS node's route service.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "vtr/map/experience.hpp"

namespace vtr::map {

/// A pass driven on the route, as its store keeps it.
struct RoutePass {
  PassInfo info;
  std::size_t experiences = 0;  ///< submap experiences of this pass still in the map
};

struct RouteInfo {
  std::string name;  ///< the file name without .vtrmap
  std::filesystem::path file;
  std::string state;      ///< "complete", or "teaching" (interrupted, or being taught now)
  bool complete = false;  ///< the teach finished and saved the route
  double length_m = 0.0;  ///< along the taught path (the overlap of submaps counted once)
  std::size_t submaps = 0;
  std::size_t landmarks = 0;      ///< summed over submaps
  std::vector<RoutePass> passes;  ///< the teach first
  std::size_t experiences = 0;
  std::int64_t bytes = 0;  ///< on disk: the file and any WAL
  int format_version = 0;
  std::string created_utc, completed_utc, source;
  std::string error;  ///< not empty: the store does not open, for this reason (the rest unset)
  /// Not empty: the store opens but a repeat refuses it, for this reason (its edges are not
  /// one chain: map::routeChain).
  std::string unusable;
};

/// Describes the route stored in `file` (opened read-only; a teach writing it meanwhile is
/// fine). A store that does not open is described by its error, never thrown.
RouteInfo describeRoute(const std::filesystem::path& file);

/// Every route of `folder` (its *.vtrmap files), by name; an unreadable folder gives none.
std::vector<RouteInfo> listRoutes(const std::filesystem::path& folder);

/// "completed", "running", or "stopped: NOTE" for a pass's state.
std::string outcomeText(const PassInfo& pass);

}  // namespace vtr::map
