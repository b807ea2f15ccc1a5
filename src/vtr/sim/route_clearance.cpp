#include "vtr/sim/route_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <unordered_map>

#include "vtr/sim/object_footprint.hpp"

namespace vtr::sim {
namespace {

constexpr double kCell = 5.0;  ///< metres, cells of the route's segment grid

/// The route's segments (point i to i + 1) bucketed by the grid cells of their ends.
class SegmentGrid {
 public:
  explicit SegmentGrid(const Route& route) : route_(route) {
    const auto& p = route.points();
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      const long long a = key(p[i].x, p[i].y), b = key(p[i + 1].x, p[i + 1].y);
      cells_[a].push_back(i);
      if (b != a) cells_[b].push_back(i);
    }
  }

  /// Indices of the segments that may come within `reach` of `centre`, in route order.
  std::vector<std::size_t> near(const Vec2& centre, double reach) const {
    const long x0 = cell(centre.x() - reach), x1 = cell(centre.x() + reach);
    const long y0 = cell(centre.y() - reach), y1 = cell(centre.y() + reach);
    std::vector<std::size_t> out;
    const double cells = (static_cast<double>(x1 - x0) + 1.0) * (static_cast<double>(y1 - y0) + 1);
    if (cells > static_cast<double>(route_.points().size())) {  // a huge object: every segment
      for (std::size_t i = 0; i + 1 < route_.points().size(); ++i) out.push_back(i);
      return out;
    }
    for (long x = x0; x <= x1; ++x) {
      for (long y = y0; y <= y1; ++y) {
        const auto it = cells_.find(pack(x, y));
        if (it != cells_.end()) out.insert(out.end(), it->second.begin(), it->second.end());
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

 private:
  static long cell(double v) { return static_cast<long>(std::floor(v / kCell)); }
  static long long pack(long x, long y) {
    return (static_cast<long long>(x) << 32) ^ (static_cast<long long>(y) & 0xffffffffLL);
  }
  static long long key(double x, double y) { return pack(cell(x), cell(y)); }

  const Route& route_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

/// Closest approach of the route to the object's footprint, when within `reach` of it.
std::optional<RouteApproach> closestApproach(const Route& route, const SegmentGrid& grid,
                                             const Object& o, double reach) {
  const auto& p = route.points();
  std::optional<RouteApproach> best;
  const double radius = footprintRadius(o);
  // A segment within reach has an end within reach + its length (0.1 m by default).
  for (std::size_t i : grid.near(o.centre, radius + reach + 1.0)) {
    const Vec2 a(p[i].x, p[i].y), b(p[i + 1].x, p[i + 1].y);
    const SegmentApproach c = segmentToObject(o, a, b);
    if (c.distance >= reach || (best && c.distance >= best->distance)) continue;
    best = RouteApproach{p[i].s + c.t * (p[i + 1].s - p[i].s), c.distance};
  }
  return best;
}

/// True when the object's height range overlaps the rover's at `s` along the route.
bool inTheWay(const World& world, const Object& o, double s, const RouteClearanceConfig& c) {
  const double ground = world.route().at(s).z;
  const HeightRange h = objectHeightRange(world, o);
  return h.bottom < ground + c.rover_height && h.top > ground;
}

std::string number(const char* format, double x) {
  char buf[48];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

std::string describe(const std::string& name, const Object& o) {
  return name + " (" + (o.kind == Object::Kind::kRock ? "rock" : "box") + " at [" +
         number("%g", o.centre.x()) + ", " + number("%g", o.centre.y()) + "])";
}

}  // namespace

std::vector<RouteObstruction> routeObstructions(const World& world,
                                                const RouteClearanceConfig& config) {
  const SegmentGrid grid(world.route());
  std::vector<RouteObstruction> out;
  auto check = [&](const Object& o, const std::string& name, std::optional<std::size_t> index) {
    const auto a = closestApproach(world.route(), grid, o, config.required());
    if (a && inTheWay(world, o, a->s, config)) out.push_back({describe(name, o), index, *a});
  };
  const std::vector<Object>& objects = world.spec().objects;
  for (std::size_t i = 0; i < objects.size(); ++i)
    check(objects[i], "objects[" + std::to_string(i) + "]", i);
  for (const Zone& z : world.spec().zones) {
    const std::vector<Object> parts = zoneStructure(z);
    for (std::size_t k = 0; k < parts.size(); ++k)
      check(parts[k], "zone '" + z.name + "' " + (k + 1 == parts.size() ? "roof" : "wall"),
            std::nullopt);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const RouteObstruction& a, const RouteObstruction& b) {
                     return a.approach.s < b.approach.s;
                   });
  return out;
}

void requireClearRoute(const World& world, const RouteClearanceConfig& config) {
  const std::vector<RouteObstruction> found = routeObstructions(world, config);
  if (found.empty()) return;
  const RouteObstruction& first = found.front();
  const std::string how = first.approach.distance <= 0.0
                              ? "passes through "
                              : "passes " + number("%.2f", first.approach.distance) + " m from ";
  const std::string more =
      found.size() > 1 ? " (and " + std::to_string(found.size() - 1) + " more objects)" : "";
  throw std::invalid_argument(
      world.spec().source + ": route: " + how + first.object + " at " +
      number("%.1f", first.approach.s) + " m along the route" + more + "; the rover needs " +
      number("%.2f", config.required()) + " m clear of every object (half-width " +
      number("%.2f", config.half_width) + " m + margin " + number("%.2f", config.margin) + " m)");
}

}  // namespace vtr::sim
