#pragma once
// Compiles and links the terrain/object shader program (GLSL 330 core).
//
// Shading: reflectance = albedo * (0.6 fine + 0.4 coarse) where fine and coarse
// sample the material's baked texture in world coordinates at two scales and
// orientations; light = ambient + sun * max(n.l, 0) outdoors, a dim lamp
// indoors; value = exposure * reflectance * light + sensor noise (a per-pixel
// hash of the frame seed, deterministic).
#include <cstdint>

namespace vtr::sim {

/// Returns the GL program name; throws std::runtime_error with the compile log.
std::uint32_t buildSceneProgram();

}  // namespace vtr::sim
