#include "vtr/sim/appearance.hpp"

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "vtr/sim/route.hpp"

namespace vtr::sim {

AppearanceConfig parseChanges(const std::string& list, std::uint64_t seed) {
  AppearanceConfig c;
  c.seed = seed;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty() || item == "none") continue;
    if (item == "lighting")
      c.lighting = true;
    else if (item == "gravel")
      c.gravel = true;
    else if (item == "gravel-all")
      c.gravel_all = true;
    else if (item == "objects")
      c.objects = true;
    else if (item == "blur")
      c.blur = true;
    else if (item == "lowlight" || item == "low-light")
      c.low_light = true;
    else if (item == "obstacle")
      c.obstacle = true;
    else if (item == "obstacle-side")
      c.obstacle_side = true;
    else if (item == "obstacle-clears")
      c.obstacle_clears = true;
    else
      throw std::invalid_argument("unknown appearance change '" + item +
                                  "' (known: lighting, gravel, gravel-all, objects, blur, "
                                  "lowlight, obstacle, obstacle-side, obstacle-clears)");
  }
  return c;
}

WorldSpec applyAppearance(WorldSpec spec, const AppearanceConfig& changes) {
  std::mt19937_64 rng(changes.seed * 0x9E3779B97F4A7C15ULL + 17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  if (changes.lighting) {
    const double azimuth = M_PI * u(rng);
    const double elevation = 0.35 + 0.25 * (u(rng) + 1.0);  // 20 to 49 degrees
    spec.lighting.sun_direction_w =
        geometry::Vec3(std::cos(azimuth) * std::cos(elevation),
                       std::sin(azimuth) * std::cos(elevation), std::sin(elevation));
    spec.lighting.sun *= 1.0 + 0.3 * u(rng);
    spec.lighting.ambient *= 1.0 + 0.2 * u(rng);
    spec.lighting.indoor *= 1.0 + 0.15 * u(rng);
  }
  if (changes.low_light) spec.lighting.exposure *= 0.5;
  if (changes.objects) {
    for (Object& o : spec.objects) {
      if (!o.movable) continue;
      o.centre += 0.3 * Vec2(u(rng), u(rng));
      o.yaw += 0.35 * u(rng);
    }
  }
  if (changes.sun) {
    spec.lighting.sun_direction_w = sunDirection(*changes.sun);
    spec.lighting.sun = changes.sun->sun;
    spec.lighting.ambient = changes.sun->ambient;
  }
  for (const ObjectMove& m : changes.object_moves) {
    if (m.index >= spec.objects.size())
      throw std::invalid_argument("world " + spec.name + ": appearance moves object " +
                                  std::to_string(m.index) + " but the world has " +
                                  std::to_string(spec.objects.size()) + " objects");
    Object& o = spec.objects[m.index];
    o.centre += Vec2(m.dx, m.dy);
    o.yaw += m.dyaw;
  }
  return spec;
}

std::vector<Obstacle> passObstacles(const World& world, const AppearanceConfig& changes) {
  std::vector<Obstacle> out;
  if (changes.obstacle || changes.obstacle_side || changes.obstacle_clears)
    out.push_back(seededObstacle(world, changes.seed, changes.obstacle_side && !changes.obstacle,
                                 changes.obstacle_clears));
  out.insert(out.end(), changes.obstacles.begin(), changes.obstacles.end());
  return out;
}

geometry::Vec3 sunDirection(const SunSetting& sun) {
  const double a = sun.azimuth_deg * M_PI / 180.0;
  const double e = sun.elevation_deg * M_PI / 180.0;
  return {std::cos(a) * std::cos(e), std::sin(a) * std::cos(e), std::sin(e)};
}

StereoCameraConfig applyAppearance(StereoCameraConfig camera, const AppearanceConfig& changes) {
  if (changes.blur) {
    camera.exposure_time = 0.04;
    camera.blur_subframes = 5;
  }
  if (changes.low_light) camera.noise_sigma = 4.0;
  return camera;
}

namespace {

bool inside(const MaterialRegion& r, const Vec2& p) {
  return p.x() >= r.min.x() && p.y() >= r.min.y() && p.x() <= r.max.x() && p.y() <= r.max.y();
}

bool onGravel(const WorldSpec& spec, const Vec2& p) {
  for (const MaterialRegion& r : spec.gravel_regions)
    if (inside(r, p)) return true;
  return false;
}

}  // namespace

// Axis-aligned boxes around route pieces of patch_length whose middle is on gravel.
std::vector<TextureShift> gravelTrackPatches(const WorldSpec& spec, const GravelDisturbance& d) {
  std::vector<TextureShift> patches;
  if (spec.route_waypoints.size() < 2 || spec.gravel_regions.empty()) return patches;
  const Route route(spec.route_waypoints);
  for (double s0 = 0.0; s0 < route.length(); s0 += d.patch_length) {
    const double s1 = std::min(route.length(), s0 + d.patch_length);
    const RoutePoint mid = route.at(0.5 * (s0 + s1));
    if (!onGravel(spec, {mid.x, mid.y})) continue;
    Vec2 lo = Vec2::Constant(1e300), hi = Vec2::Constant(-1e300);
    for (double s = s0; s <= s1 + 1e-9; s += 0.25 * d.patch_length) {
      const RoutePoint p = route.at(std::min(s, s1));
      lo = lo.cwiseMin(Vec2(p.x, p.y));
      hi = hi.cwiseMax(Vec2(p.x, p.y));
    }
    lo -= Vec2::Constant(d.track_half_width);
    hi += Vec2::Constant(d.track_half_width);
    patches.push_back({lo.x(), lo.y(), hi.x(), hi.y(), 0.0, 0.0});
  }
  return patches;
}

namespace {

void checkPatchCount(const WorldSpec& spec, std::size_t n) {
  if (n > kMaxTextureShifts)
    throw std::invalid_argument("world " + spec.name + ": the gravel change needs " +
                                std::to_string(n) + " texture patches, at most " +
                                std::to_string(kMaxTextureShifts) +
                                " are supported (fewer gravel regions or a longer patch_length)");
}

}  // namespace

std::vector<TextureShift> gravelShifts(const WorldSpec& spec, const AppearanceConfig& changes,
                                       const GravelDisturbance& disturbance) {
  if (!changes.gravel_laid.empty()) {
    checkPatchCount(spec, changes.gravel_laid.size());
    return changes.gravel_laid;
  }
  std::vector<TextureShift> shifts;
  if (changes.gravel_all) {
    for (const MaterialRegion& r : spec.gravel_regions)
      shifts.push_back({r.min.x(), r.min.y(), r.max.x(), r.max.y(), 0.0, 0.0});
  } else if (changes.gravel) {
    shifts = gravelTrackPatches(spec, disturbance);
  }
  checkPatchCount(spec, shifts.size());
  std::mt19937_64 rng(changes.seed * 0xC2B2AE3D27D4EB4FULL + 5);
  std::uniform_real_distribution<double> magnitude(disturbance.min_shift, disturbance.max_shift);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (TextureShift& t : shifts) {
    const double m = magnitude(rng), a = angle(rng);
    t.dx = m * std::cos(a);
    t.dy = m * std::sin(a);
  }
  return shifts;
}

}  // namespace vtr::sim
