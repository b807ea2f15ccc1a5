#include "vtr/sim/route_generator.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "vtr/sim/route_clearance.hpp"
#include "vtr/sim/top_down_map.hpp"

namespace vtr::sim {
namespace {

struct Frame2 {
  Vec2 p;
  double heading;
  Vec2 forward() const { return {std::cos(heading), std::sin(heading)}; }
  Vec2 left() const { return {-std::sin(heading), std::cos(heading)}; }
};

// Keeps the route from coming back near itself (features placed for one pass
// would otherwise be crossed at odd angles on another).
class VisitedGrid {
 public:
  explicit VisitedGrid(double clearance) : clearance_(clearance) {}
  bool clear(const Vec2& p, std::size_t newest_allowed) const {
    const auto [cx, cy] = cell(p);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (const auto& [index, q] : it->second) {
          if (index < newest_allowed && (q - p).norm() < clearance_) return false;
        }
      }
    }
    return true;
  }
  void add(std::size_t index, const Vec2& p) {
    const auto [cx, cy] = cell(p);
    cells_[key(cx, cy)].emplace_back(index, p);
  }

 private:
  std::pair<long, long> cell(const Vec2& p) const {
    return {static_cast<long>(std::floor(p.x() / clearance_)),
            static_cast<long>(std::floor(p.y() / clearance_))};
  }
  static long long key(long x, long y) {
    return (static_cast<long long>(x) << 32) ^ (y & 0xffffffffLL);
  }
  double clearance_;
  std::unordered_map<long long, std::vector<std::pair<std::size_t, Vec2>>> cells_;
};

std::vector<Frame2> randomWalk(const GeneratedWorldConfig& c, std::mt19937_64& rng) {
  std::normal_distribution<double> turn(0.0, 0.12);
  std::vector<Frame2> path{{Vec2::Zero(), 0.0}};
  constexpr double kClearance = 25.0;
  const std::size_t recent = static_cast<std::size_t>(2.0 * kClearance / c.waypoint_spacing) + 2;
  VisitedGrid visited(kClearance);
  visited.add(0, path[0].p);
  double rate = 0.0;
  const int n = static_cast<int>(std::ceil(c.length / c.waypoint_spacing));
  // A slowly swinging preferred heading keeps the walk heading outwards
  // instead of spiralling into its own past.
  const double phase = std::uniform_real_distribution<double>(0.0, 2.0 * M_PI)(rng);
  for (int i = 0; i < n; ++i) {
    const double s = i * c.waypoint_spacing;
    const double preferred = 1.2 * std::sin(2.0 * M_PI * s / 1500.0 + phase);
    const double pull = 0.08 * std::remainder(preferred - path.back().heading, 2.0 * M_PI);
    const double wanted = std::clamp(0.7 * rate + pull + turn(rng), -0.3, 0.3);
    const std::size_t older = path.size() > recent ? path.size() - recent : 0;
    // Try the wanted turn, then gradually harder turns either way.
    Frame2 next = path.back();
    for (int attempt = 0; attempt < 13; ++attempt) {
      const double delta = 0.05 * ((attempt + 1) / 2) * (attempt % 2 == 0 ? 1.0 : -1.0);
      rate = std::clamp(wanted + delta, -0.3, 0.3);
      next = path.back();
      next.heading += rate;
      next.p += c.waypoint_spacing * next.forward();
      if (visited.clear(next.p, older)) break;
    }
    visited.add(path.size(), next.p);
    path.push_back(next);
  }
  return path;
}

/// Arc length of each waypoint along the route through them: the nearest sample, searched
/// forward from the previous waypoint's (the curve passes through every waypoint).
std::vector<double> waypointArcLengths(const Route& route, const std::vector<Vec2>& waypoints) {
  const std::vector<RoutePoint>& p = route.points();
  std::vector<double> out;
  std::size_t from = 0;
  for (const Vec2& waypoint : waypoints) {
    double best = 1e300;
    for (std::size_t j = from; j < p.size(); ++j) {
      const double d = (Vec2(p[j].x, p[j].y) - waypoint).norm();
      if (d < best) {
        best = d;
        from = j;
      } else if (d > best + 1.0) {
        break;  // past it
      }
    }
    out.push_back(p[from].s);
  }
  return out;
}

/// Walls along both sides of the route at arc length s, in 2 m pieces that follow its bends
/// (one straight 8 m wall cut into the route on a bend).
void addCorridor(WorldSpec& w, const Route& route, double s, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double side : {-1.0, 1.0}) {
    const double offset = 1.6 + 0.4 * u(rng);
    for (double along : {-3.0, -1.0, 1.0, 3.0}) {
      const RoutePoint p = route.at(s + along);
      Object wall;
      wall.centre =
          Vec2(p.x, p.y) + side * offset * Vec2(-std::sin(p.heading), std::cos(p.heading));
      wall.yaw = p.heading;
      wall.size = geometry::Vec3(2.1, 0.25, 2.2);
      wall.surface = {Material::kWall, 0.9, false};
      w.objects.push_back(wall);
    }
  }
}

/// A route point: where a feature goes.
struct RoutePlace {
  Frame2 f;            ///< the waypoint
  const Route& route;  ///< the smoothed route through all waypoints
  double s = 0.0;      ///< the waypoint's arc length on it
};

void addFeature(WorldSpec& w, const RoutePlace& at, const GeneratedWorldConfig& c,
                std::mt19937_64& rng) {
  const Frame2& f = at.f;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double max_tan = std::tan(c.max_slope_deg * M_PI / 180.0);
  const int kind = static_cast<int>(u(rng) * 5.0);
  if (kind == 0) {  // hill on the route
    const double sigma = 3.0 + 3.0 * u(rng);
    const double height = std::min(0.8 + 2.0 * u(rng), max_tan * sigma / 0.607);
    w.terrain.hills.push_back({f.p + (u(rng) - 0.5) * 2.0 * f.left(), height, sigma});
  } else if (kind == 1) {  // ramp up and down
    Mesa m;
    m.centre = f.p;
    m.yaw = f.heading;
    m.height = 0.5 + 0.8 * u(rng);
    m.length = 3.0 + 4.0 * u(rng);
    m.width = 4.0;
    m.ramp_front = m.ramp_back = std::max(m.height / max_tan, 1.5 + 2.0 * u(rng));
    m.ramp_left = m.ramp_right = std::max(1.0, m.height / max_tan);
    w.terrain.mesas.push_back(m);
  } else if (kind == 2) {  // banked side slope: the route runs along a ramp
    Mesa m;
    m.yaw = f.heading;
    m.height = 0.8 + 0.6 * u(rng);
    const double ramp = std::max(m.height / max_tan, 2.5);
    const double side = u(rng) < 0.5 ? 1.0 : -1.0;
    m.width = 3.0;
    m.centre = f.p + side * (0.5 * m.width + 0.5 * ramp) * f.left();
    m.length = 8.0;
    m.ramp_front = m.ramp_back = 3.0;
    m.ramp_left = m.ramp_right = ramp;
    w.terrain.mesas.push_back(m);
  } else if (kind == 3) {  // shallow ditch across the route
    w.terrain.ditches.push_back(
        {f.p - 3.0 * f.left(), f.p + 3.0 * f.left(), 0.15 + 0.15 * u(rng), 1.5 + u(rng)});
  } else {
    addCorridor(w, at.route, at.s, rng);
  }
}

void addClutter(WorldSpec& w, const Frame2& f, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int count = static_cast<int>(u(rng) * 4.0);
  for (int i = 0; i < count; ++i) {
    Object o;
    const double side = u(rng) < 0.5 ? -1.0 : 1.0;
    o.centre = f.p + (u(rng) - 0.5) * 4.0 * f.forward() + side * (2.2 + 3.0 * u(rng)) * f.left();
    o.movable = true;
    if (u(rng) < 0.6) {
      o.kind = Object::Kind::kRock;
      o.size.x() = 0.2 + 0.4 * u(rng);
      o.surface = {Material::kRock, 0.9, false};
    } else {
      o.size = geometry::Vec3(0.4 + 0.8 * u(rng), 0.4 + 0.8 * u(rng), 0.3 + 0.8 * u(rng));
      o.yaw = u(rng) * M_PI;
      o.surface = {u(rng) < 0.5 ? Material::kConcrete : Material::kWall, 0.8 + 0.3 * u(rng), false};
    }
    w.objects.push_back(o);
  }
}

// Removes terrain features near route points where the settled vehicle would
// tilt beyond the limit (overlapping features, or a feature on a bend).
bool pruneSteepFeatures(WorldSpec& w, double max_tilt) {
  const World world(w);
  std::vector<Vec2> bad;
  for (const AttitudeSample& a : attitudeAlongRoute(world, RoverConfig{}, 0.5)) {
    if (std::abs(a.pitch) <= max_tilt && std::abs(a.roll) <= max_tilt) continue;
    const RoutePoint p = world.route().at(a.s);
    bad.emplace_back(p.x, p.y);
  }
  if (bad.empty()) return false;
  auto near = [&bad](const Vec2& c, double reach) {
    return std::any_of(bad.begin(), bad.end(),
                       [&](const Vec2& b) { return (b - c).norm() < reach; });
  };
  TerrainConfig& t = w.terrain;
  std::erase_if(t.hills, [&](const Hill& h) { return near(h.centre, 3.0 * h.sigma); });
  std::erase_if(t.mesas, [&](const Mesa& m) {
    return near(m.centre, 0.5 * std::hypot(m.length, m.width) +
                              std::max({m.ramp_front, m.ramp_back, m.ramp_left, m.ramp_right}));
  });
  std::erase_if(t.ditches, [&](const Ditch& d) {
    return near(0.5 * (d.from + d.to), 0.5 * (d.to - d.from).norm() + d.width);
  });
  return true;
}

// Drops every object that comes within the load check's clearance (route_clearance.hpp) plus
// kObjectRoom of the route: clutter placed for one stretch where the route comes back near
// itself. The room is for the "objects" appearance change, which moves movable ones up to
// 0.3 sqrt(2) m.
void dropObjectsInTheWay(WorldSpec& w) {
  constexpr double kObjectRoom = 0.5;
  RouteClearanceConfig roomy;
  roomy.margin += kObjectRoom;
  std::vector<bool> drop(w.objects.size(), false);
  for (const RouteObstruction& o : routeObstructions(World(w), roomy))
    if (o.index) drop[*o.index] = true;
  std::vector<Object> kept;
  for (std::size_t i = 0; i < w.objects.size(); ++i)
    if (!drop[i]) kept.push_back(w.objects[i]);
  w.objects = std::move(kept);
}

}  // namespace

GeneratedWorldConfig parseGeneratedName(const std::string& name) {
  GeneratedWorldConfig c;
  try {
    const std::string rest = name.substr(std::string("generated:").size());
    const auto colon = rest.find(':');
    c.length = std::stod(rest.substr(0, colon));
    if (colon != std::string::npos) c.seed = std::stoull(rest.substr(colon + 1));
  } catch (const std::exception&) {
    throw std::invalid_argument("world '" + name + "': expected generated:<metres>[:<seed>]");
  }
  if (!(c.length >= 10.0) || c.length > kMaxRouteLengthM)
    throw std::invalid_argument("world '" + name + "': length must be 10 m to 1000 km");
  return c;
}

WorldSpec generateWorld(const GeneratedWorldConfig& c) {
  std::mt19937_64 rng(c.seed * 0x2545F4914F6CDD1DULL + 11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  WorldSpec w;
  w.name = "generated-" + std::to_string(static_cast<long>(c.length)) + "m";
  w.source =
      "generated:" + std::to_string(static_cast<long>(c.length)) + ":" + std::to_string(c.seed);
  w.seed = c.seed;
  w.terrain.seed = c.seed;
  w.terrain.roughness = 0.05;
  w.terrain.default_material = Material::kGrass;
  const std::vector<Frame2> path = randomWalk(c, rng);
  for (const Frame2& f : path) w.route_waypoints.push_back(f.p);
  const Route route(w.route_waypoints);
  const std::vector<double> arc = waypointArcLengths(route, w.route_waypoints);
  static const Material ground[] = {Material::kGravel, Material::kSoil, Material::kGrass,
                                    Material::kConcrete, Material::kAsphalt};
  double next_feature = 15.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Frame2& f = path[i];
    const double s = i * c.waypoint_spacing;
    if (i % 6 == 0) {  // a ground patch every 30 m
      const Material m = ground[static_cast<int>(u(rng) * 5.0) % 5];
      const Vec2 half = Vec2::Constant(14.0 + 6.0 * u(rng));
      w.terrain.materials.push_back({m, f.p - half, f.p + half});
      if (m == Material::kGravel) w.gravel_regions.push_back({m, f.p - half, f.p + half});
    }
    if (s >= next_feature && s < c.length - 10.0) {
      addFeature(w, {f, route, arc[i]}, c, rng);
      next_feature += c.feature_spacing * (0.7 + 0.6 * u(rng));
    }
    if (i > 2) addClutter(w, f, rng);
  }
  const double max_tilt = (c.max_slope_deg + 2.0) * M_PI / 180.0;
  for (int pass = 0; pass < 10 && pruneSteepFeatures(w, max_tilt); ++pass) {
  }
  dropObjectsInTheWay(w);
  return w;
}

}  // namespace vtr::sim
