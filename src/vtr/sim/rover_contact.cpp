#include "vtr/sim/rover_contact.hpp"

namespace vtr::sim {

std::vector<SolidObject> solidObjects(const World& world) {
  std::vector<SolidObject> out;
  out.reserve(world.allObjects().size());
  for (const Object& o : world.allObjects()) out.push_back({&o, objectHeightRange(world, o)});
  return out;
}

double bodyDistance(double x, double y, double yaw, const Object& o, const ContactConfig& c) {
  return footprintDistance(Footprint{Vec2(x, y), yaw, c.body_half}, o);
}

bool bodyTouches(const World& world, const std::vector<SolidObject>& solids, double x, double y,
                 double yaw, const ContactConfig& c) {
  const Vec2 p(x, y);
  const double reach = c.body_half.norm();
  const double ground = world.groundHeight(x, y);
  for (const SolidObject& s : solids) {
    if ((s.object->centre - p).norm() > footprintRadius(*s.object) + reach) continue;
    if (s.height.bottom >= ground + c.body_height || s.height.top <= ground + c.ground_clearance)
      continue;
    if (bodyDistance(x, y, yaw, *s.object, c) <= 0.0) return true;
  }
  return false;
}

}  // namespace vtr::sim
