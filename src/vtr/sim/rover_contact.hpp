#pragma once
// Objects are solid to the rover: its body (a rectangle around the vehicle origin) may not
// overlap the footprint of an object whose height range overlaps the body's (roofs and
// lintels above it are passed under). The simulator checks every physics step; a step that
// would overlap is not taken (the rover stops where it touched) and counted as a collision.
#include <vector>

#include "vtr/sim/object_footprint.hpp"
#include "vtr/sim/world.hpp"

namespace vtr::sim {

struct ContactConfig {
  Vec2 body_half = Vec2(0.5, 0.4);  ///< m, half length and half width of the body
  double ground_clearance = 0.05;   ///< m, objects lower than this are driven over
  double body_height = 1.5;         ///< m, objects whose bottom is higher are passed under
};

/// An object with its height range, for contact checks.
struct SolidObject {
  const Object* object = nullptr;
  HeightRange height;
};

/// The world's objects (and walls) as solids.
std::vector<SolidObject> solidObjects(const World& world);

/// Whether the body at (x, y, yaw) overlaps any of `solids`.
bool bodyTouches(const World& world, const std::vector<SolidObject>& solids, double x, double y,
                 double yaw, const ContactConfig& config = {});

/// Distance from the body at (x, y, yaw) to the object's footprint (0: touching).
double bodyDistance(double x, double y, double yaw, const Object& o,
                    const ContactConfig& config = {});

}  // namespace vtr::sim
