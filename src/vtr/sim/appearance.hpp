#pragma once
// Appearance changes between passes (paper section V: lighting, gravel that
// changes, blur, low light), each switchable and seeded so a pass is
// reproducible: "lighting" moves the sun (time of day) and changes its
// strength, "gravel" disturbs the gravel where the rover drove (paper: "gravel
// that moved as the rover drove over them"): inside the world's gravel regions,
// a band of +-track_half_width around the route is re-laid in patches, each
// patch's texture shifted by its own random offset; "gravel-all" re-lays the
// whole of every gravel region (harsher than the paper), "objects" moves the
// movable objects, "blur" turns on motion blur, "lowlight" darkens the image
// and adds noise.
#include <cstdint>
#include <string>
#include <vector>

#include "vtr/sim/renderer.hpp"
#include "vtr/sim/stereo_camera.hpp"
#include "vtr/sim/world.hpp"

namespace vtr::sim {

struct AppearanceConfig {
  bool lighting = false;
  bool gravel = false;      ///< the band the rover drove over
  bool gravel_all = false;  ///< every gravel region, wholly
  bool objects = false;
  bool blur = false;
  bool low_light = false;
  std::uint64_t seed = 1;
};

/// Where "gravel" disturbs the ground: patches of patch_length along the route,
/// +-track_half_width across it (the rover's wheels are 0.7 m apart).
struct GravelDisturbance {
  double track_half_width = 1.0;
  double patch_length = 2.0;
  double min_shift = 0.5, max_shift = 3.0;  ///< metres, per patch
};

/// Parses "lighting,gravel,gravel-all,objects,blur,lowlight" (or "none"); throws
/// std::invalid_argument naming an unknown change.
AppearanceConfig parseChanges(const std::string& list, std::uint64_t seed);

/// The world as seen in this pass (objects moved, lighting changed).
WorldSpec applyAppearance(WorldSpec spec, const AppearanceConfig& changes);
/// The camera as used in this pass (blur, low-light noise).
StereoCameraConfig applyAppearance(StereoCameraConfig camera, const AppearanceConfig& changes);
/// Texture shifts of the disturbed gravel (empty unless `gravel` or `gravel_all`), at
/// most kMaxTextureShifts. Throws std::invalid_argument if the world's gravel would
/// need more patches than that.
std::vector<TextureShift> gravelShifts(const WorldSpec& spec, const AppearanceConfig& changes,
                                       const GravelDisturbance& disturbance = {});

}  // namespace vtr::sim
