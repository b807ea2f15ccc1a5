#include "vtr/sim/obstacles.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

namespace vtr::sim {
namespace {

Object seededShape(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Object o;
  o.on_ground = true;
  if (u(rng) < 0.5) {
    o.kind = Object::Kind::kBox;
    o.size = {0.4 + 0.4 * u(rng), 0.4 + 0.4 * u(rng), 0.4 + 0.5 * u(rng)};
    o.surface.material = u(rng) < 0.5 ? Material::kConcrete : Material::kWall;
  } else {
    o.kind = Object::Kind::kRock;
    o.size = geometry::Vec3::Constant(0.28 + 0.17 * u(rng));  // radius; reaches 1.2 radii
    o.surface.material = Material::kRock;
  }
  o.surface.albedo = 0.6 + 0.5 * u(rng);
  o.yaw = M_PI * (u(rng) - 0.5);
  return o;
}

/// Half the object's width across the route (its footprint's extent along `normal`).
double halfWidthAcross(const Object& o, double route_heading) {
  if (o.kind == Object::Kind::kRock) return 1.2 * o.size.x();
  const double a = o.yaw - route_heading;  // box x axis against the route
  return 0.5 * (std::abs(std::sin(a)) * o.size.x() + std::abs(std::cos(a)) * o.size.y());
}

}  // namespace

Obstacle seededObstacle(const World& world, std::uint64_t seed, bool side, bool clears,
                        const ObstaclePlacement& p) {
  const double length = world.route().length();
  const double lo = std::max(p.first_fraction * length, p.min_from_ends);
  const double hi = std::min(p.last_fraction * length, length - p.min_from_ends);
  if (hi <= lo)
    throw std::invalid_argument("world " + world.spec().name + ": its route (" +
                                std::to_string(length) + " m) is too short for an obstacle " +
                                std::to_string(p.min_from_ends) + " m from either end");
  std::mt19937_64 rng(seed * 0xD1B54A32D192ED03ULL + 29);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Obstacle out;
  out.clears = clears;
  out.clear_after_s = p.clear_after_s;
  out.route_s = lo + (hi - lo) * u(rng);
  out.object = seededShape(rng);
  const RoutePoint at = world.route().at(out.route_s);
  double lateral = p.centre_jitter * (2.0 * u(rng) - 1.0);
  if (side) {
    const double sign = u(rng) < 0.5 ? -1.0 : 1.0;
    const double gap = p.side_gap_min + (p.side_gap_max - p.side_gap_min) * u(rng);
    lateral = sign * (gap + halfWidthAcross(out.object, at.heading));
  }
  out.object.centre =
      Vec2(at.x - std::sin(at.heading) * lateral, at.y + std::cos(at.heading) * lateral);
  return out;
}

}  // namespace vtr::sim
