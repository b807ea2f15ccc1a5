#include "vtr/sim/route_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <unordered_map>

namespace vtr::sim {
namespace {

/// A rock's mesh reaches 1.2 radii sideways and 0.84 radii up and down from its centre,
/// which sits 0.3 radii above the ground (scene_streamer.cpp, mesh.cpp appendRock).
constexpr double kRockReach = 1.2;
constexpr double kRockHalfHeight = 0.84;
constexpr double kRockCentreHeight = 0.3;
constexpr double kCell = 5.0;  ///< metres, cells of the route's segment grid

/// Where along a segment (t in [0, 1]) it comes closest to a footprint, and how close.
struct SegmentApproach {
  double t = 0.0;
  double distance = 0.0;
};

double pointToRectangle(const Vec2& p, const Vec2& half) {
  return (p.cwiseAbs() - half).cwiseMax(0.0).norm();
}

SegmentApproach pointToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return {t, (a + t * ab - p).norm()};
}

/// Liang-Barsky: the first t at which segment a-b is inside the rectangle |x| <= half.
std::optional<double> entersRectangle(const Vec2& a, const Vec2& b, const Vec2& half) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  for (int i = 0; i < 2; ++i) {
    for (double side : {-1.0, 1.0}) {  // inside: side * (a + t d)_i <= half_i
      const double q = half(i) - side * a(i);
      const double p = side * d(i);
      if (std::abs(p) < 1e-15) {
        if (q < 0.0) return std::nullopt;
        continue;
      }
      const double t = q / p;
      if (p < 0.0) t0 = std::max(t0, t);
      if (p > 0.0) t1 = std::min(t1, t);
    }
  }
  if (t0 > t1) return std::nullopt;
  return t0;
}

SegmentApproach segmentToBox(const Object& box, Vec2 a, Vec2 b) {
  const Eigen::Rotation2Dd C_b_w(-box.yaw);
  a = C_b_w * (a - box.centre);
  b = C_b_w * (b - box.centre);
  const Vec2 half(0.5 * box.size.x(), 0.5 * box.size.y());
  if (const auto t = entersRectangle(a, b, half)) return {*t, 0.0};
  SegmentApproach best{0.0, pointToRectangle(a, half)};
  if (const double d = pointToRectangle(b, half); d < best.distance) best = {1.0, d};
  for (double x : {-half.x(), half.x()}) {
    for (double y : {-half.y(), half.y()}) {
      const SegmentApproach c = pointToSegment(Vec2(x, y), a, b);
      if (c.distance < best.distance) best = c;
    }
  }
  return best;
}

SegmentApproach segmentToDisc(const Vec2& centre, double radius, const Vec2& a, const Vec2& b) {
  const SegmentApproach c = pointToSegment(centre, a, b);
  if (c.distance >= radius) return {c.t, c.distance - radius};
  // Inside: the first t with |a + t (b - a) - centre| = radius (or 0 when a is inside).
  const Vec2 d = b - a, f = a - centre;
  const double qa = std::max(d.squaredNorm(), 1e-12), qb = 2.0 * f.dot(d);
  const double qc = f.squaredNorm() - radius * radius;
  const double t = (-qb - std::sqrt(std::max(qb * qb - 4.0 * qa * qc, 0.0))) / (2.0 * qa);
  return {std::clamp(t, 0.0, 1.0), 0.0};
}

double footprintRadius(const Object& o) {
  return o.kind == Object::Kind::kRock ? kRockReach * o.size.x()
                                       : 0.5 * std::hypot(o.size.x(), o.size.y());
}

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
    const SegmentApproach c = o.kind == Object::Kind::kRock ? segmentToDisc(o.centre, radius, a, b)
                                                            : segmentToBox(o, a, b);
    if (c.distance >= reach || (best && c.distance >= best->distance)) continue;
    best = RouteApproach{p[i].s + c.t * (p[i + 1].s - p[i].s), c.distance};
  }
  return best;
}

/// True when the object's height range overlaps the rover's at `s` along the route.
bool inTheWay(const World& world, const Object& o, double s, const RouteClearanceConfig& c) {
  const double ground = world.route().at(s).z;
  const double at_object = world.groundHeight(o.centre.x(), o.centre.y());
  double bottom = o.on_ground ? at_object : o.base_z;
  double top = bottom + o.size.z();
  if (o.kind == Object::Kind::kRock) {
    const double centre = at_object + kRockCentreHeight * o.size.x();
    bottom = centre - kRockHalfHeight * o.size.x();
    top = centre + kRockHalfHeight * o.size.x();
  }
  return bottom < ground + c.rover_height && top > ground;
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
