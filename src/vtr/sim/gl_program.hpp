#pragma once
// Compiles and links the terrain/object shader program (GLSL 330 core) and the
// depth-only program of the shadow pass.
//
// Shading: reflectance = albedo * (0.6 fine + 0.4 coarse) where fine and coarse
// sample the material's baked texture in world coordinates at two scales and
// orientations; light = ambient + sun * max(n.l, 0) outdoors, a dim lamp
// indoors, the sun's term times the fraction of the sun seen through the shadow
// map (4-tap PCF, receivers lifted along their normal); value = exposure * reflectance * light +
// sensor noise (a per-pixel hash of the frame seed, deterministic).
#include <cstdint>

namespace vtr::sim {

/// Which shadow code the scene program has (the plain one has none, so a frame
/// without shadows costs what it did before shadows existed).
struct SceneProgramOptions {
  bool shadows = false;       ///< samples the sun's depth map (u_shadow_map, unit 1)
  bool rover_shadow = false;  ///< traces the sun's ray against the rover's boxes
  int shadow_taps = 1;        ///< 1 or 4 PCF taps
};

/// Returns the GL program name; throws std::runtime_error with the compile log, and
/// std::invalid_argument unless shadow_taps is 1 or 4.
std::uint32_t buildSceneProgram(const SceneProgramOptions& options);
/// Depth only: u_clip_from_model, attribute 0 (position).
std::uint32_t buildDepthProgram();

}  // namespace vtr::sim
