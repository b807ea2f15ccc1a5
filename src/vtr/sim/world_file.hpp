#pragma once
// Reading worlds: a YAML world file (format in docs/simulator.md and
// config/worlds/paper-route.yaml), a built-in world by name (a file in
// config/worlds), or "generated:<metres>[:<seed>]" for a procedural route.
// Errors name the file and the key that is wrong.
#include <string>

#include "vtr/sim/world.hpp"

namespace vtr::sim {

/// Reads a world file; throws std::invalid_argument naming `path` and the key. Only reads:
/// loadWorld also checks that the rover fits along the route.
WorldSpec loadWorldFile(const std::string& path);

/// "paper-route" (any file in the built-in worlds folder, without .yaml),
/// a path to a .yaml file, or "generated:2000" / "generated:2000:7". Throws
/// std::invalid_argument when the world cannot be read or its route passes through or too
/// close to an object (route_clearance.hpp: the object and the distance along the route).
WorldSpec loadWorld(const std::string& name);

/// Folder holding the built-in world files.
std::string builtInWorldsDir();

Material parseMaterial(const std::string& name, const std::string& where);
const char* materialName(Material m);

}  // namespace vtr::sim
