#pragma once
// Figures of a taught map, after the paper's Fig. 4 and Fig. 5 (PNG, Cairo).
//
// Fig. 4, one submap in its projection frame p: a side view (x-z: x along the
// first heading, z = the ground normal) and a top view (x-y), with the
// vehicle frames at the reference poses (x red, z blue), the camera frames
// (optical axis z green), the landmarks coloured by their plane-fit weight
// (grey: beyond tau) and the fitted ground plane.
//
// Fig. 5, a run of consecutive submaps placed by the teach odometry (T_o_m,
// for display only): each submap's ground-plane patch around its reference
// path, in an oblique 3D view and a top view, coloured by submap.
#include <filesystem>
#include <vector>

#include "vtr/map/map_metadata.hpp"
#include "vtr/map/submap.hpp"
#include "vtr/map/submap_builder_config.hpp"

namespace vtr::report {

/// Writes Fig. 4 for `submap` to `png`; throws std::runtime_error naming the file on failure.
void drawSubmapFigure(const map::Submap& submap, const map::MapMetadata& metadata,
                      const map::GroundPlaneConfig& plane_config, const std::filesystem::path& png);

/// Writes Fig. 5 for consecutive submaps (at least one) to `png`.
void drawSubmapRunFigure(const std::vector<map::Submap>& submaps, const std::filesystem::path& png);

}  // namespace vtr::report
