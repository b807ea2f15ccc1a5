#include "vtr/sim/world.hpp"

#include <algorithm>
#include <stdexcept>

namespace vtr::sim {
namespace {

constexpr double kWallThickness = 0.2;

Object wallBox(double x0, double y0, double x1, double y1, double z0, double z1) {
  Object o;
  o.kind = Object::Kind::kBox;
  o.centre = Vec2(0.5 * (x0 + x1), 0.5 * (y0 + y1));
  o.size =
      geometry::Vec3(std::max(x1 - x0, kWallThickness), std::max(y1 - y0, kWallThickness), z1 - z0);
  o.on_ground = false;
  o.base_z = z0;
  o.surface = {Material::kWall, 0.95, true};
  return o;
}

// One wall along a side, cut into pieces around its doors (and a lintel above).
void addWall(std::vector<Object>& out, const Zone& z, Door::Side side) {
  const bool along_y = side == Door::Side::kXMin || side == Door::Side::kXMax;
  const double fixed = side == Door::Side::kXMin   ? z.min.x()
                       : side == Door::Side::kXMax ? z.max.x()
                       : side == Door::Side::kYMin ? z.min.y()
                                                   : z.max.y();
  const double lo = along_y ? z.min.y() : z.min.x();
  const double hi = along_y ? z.max.y() : z.max.x();
  std::vector<Door> doors;
  for (const Door& d : z.doors) {
    if (d.side == side) doors.push_back(d);
  }
  std::sort(doors.begin(), doors.end(), [](const Door& a, const Door& b) { return a.at < b.at; });
  auto piece = [&](double a, double b, double z0, double z1) {
    if (b - a < 0.05 || z1 - z0 < 0.05) return;
    out.push_back(along_y ? wallBox(fixed, a, fixed, b, z0, z1)
                          : wallBox(a, fixed, b, fixed, z0, z1));
  };
  double cursor = lo;
  for (const Door& d : doors) {
    const double d0 = std::max(lo, d.at - 0.5 * d.width);
    const double d1 = std::min(hi, d.at + 0.5 * d.width);
    piece(cursor, d0, z.floor_height, z.roof_height);
    piece(d0, d1, std::min(z.roof_height, d.height), z.roof_height);  // lintel
    cursor = d1;
  }
  piece(cursor, hi, z.floor_height, z.roof_height);
}

}  // namespace

std::vector<Object> zoneStructure(const Zone& zone) {
  std::vector<Object> out;
  if (!zone.indoor) return out;
  if (zone.walls) {
    for (Door::Side s :
         {Door::Side::kXMin, Door::Side::kXMax, Door::Side::kYMin, Door::Side::kYMax})
      addWall(out, zone, s);
  }
  Object roof = wallBox(zone.min.x(), zone.min.y(), zone.max.x(), zone.max.y(), zone.roof_height,
                        zone.roof_height + 0.2);
  roof.surface = {Material::kConcrete, 0.8, true};
  out.push_back(roof);
  return out;
}

World::World(WorldSpec spec) : spec_(std::move(spec)) {
  terrain_ = std::make_unique<Terrain>(spec_.terrain);
  try {
    route_ = Route(spec_.route_waypoints);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(spec_.source + ": route: " + e.what());
  }
  route_.setHeights([this](double x, double y) { return terrain_->height(x, y); });
  objects_ = spec_.objects;
  for (const Zone& z : spec_.zones) {
    const std::vector<Object> parts = zoneStructure(z);
    objects_.insert(objects_.end(), parts.begin(), parts.end());
  }
  for (Object& o : objects_) {
    if (indoor(o.centre.x(), o.centre.y())) o.surface.indoor = true;
  }
}

bool World::indoor(double x, double y) const {
  return std::any_of(spec_.zones.begin(), spec_.zones.end(),
                     [&](const Zone& z) { return z.indoor && z.contains(x, y); });
}

}  // namespace vtr::sim
