#include "vtr/sim/obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

std::string describeObstacle(const World& world, const Obstacle& o) {
  const RoutePoint at = world.route().at(o.route_s);
  const Vec2 normal(-std::sin(at.heading), std::cos(at.heading));
  const double lateral = normal.dot(o.object.centre - Vec2(at.x, at.y));
  const RoutePoint a = world.route().at(std::max(0.0, o.route_s - 1.0));
  const RoutePoint b = world.route().at(std::min(world.route().length(), o.route_s + 1.0));
  const double grade = std::atan2(std::abs(b.z - a.z), std::max(1e-9, b.s - a.s)) * 180.0 / M_PI;
  char buf[200];
  if (o.object.kind == Object::Kind::kRock)
    std::snprintf(buf, sizeof buf, "rock of radius %.2f m", o.object.size.x());
  else
    std::snprintf(buf, sizeof buf, "box %.2f x %.2f x %.2f m", o.object.size.x(), o.object.size.y(),
                  o.object.size.z());
  std::string out = buf;
  std::snprintf(buf, sizeof buf, " at %.1f m along the route, %.2f m %s of it, ground %.0f deg%s",
                o.route_s, std::abs(lateral), lateral >= 0 ? "left" : "right", grade,
                o.clears ? ", removed after the rover stands by it" : "");
  return out + buf;
}

}  // namespace vtr::sim
