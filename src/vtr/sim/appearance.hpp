#pragma once
// Appearance changes between passes (paper section V: lighting, gravel that
// changes, blur, low light), each switchable and seeded so a pass is
// reproducible: "lighting" moves the sun (time of day) and changes its
// strength, "gravel" shifts the gravel texture inside the world's gravel
// regions, "objects" moves the movable objects, "blur" turns on motion blur,
// "lowlight" darkens the image and adds noise.
#include <cstdint>
#include <string>
#include <vector>

#include "vtr/sim/renderer.hpp"
#include "vtr/sim/stereo_camera.hpp"
#include "vtr/sim/world.hpp"

namespace vtr::sim {

struct AppearanceConfig {
  bool lighting = false;
  bool gravel = false;
  bool objects = false;
  bool blur = false;
  bool low_light = false;
  std::uint64_t seed = 1;
};

/// Parses "lighting,gravel,objects,blur,lowlight" (or "none"); throws
/// std::invalid_argument naming an unknown change.
AppearanceConfig parseChanges(const std::string& list, std::uint64_t seed);

/// The world as seen in this pass (objects moved, lighting changed).
WorldSpec applyAppearance(WorldSpec spec, const AppearanceConfig& changes);
/// The camera as used in this pass (blur, low-light noise).
StereoCameraConfig applyAppearance(StereoCameraConfig camera, const AppearanceConfig& changes);
/// Texture shifts for the gravel regions (empty unless `gravel`).
std::vector<TextureShift> gravelShifts(const WorldSpec& spec, const AppearanceConfig& changes);

}  // namespace vtr::sim
