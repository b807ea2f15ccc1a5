#include "vtr/sim/appearance.hpp"

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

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
    else if (item == "objects")
      c.objects = true;
    else if (item == "blur")
      c.blur = true;
    else if (item == "lowlight" || item == "low-light")
      c.low_light = true;
    else
      throw std::invalid_argument("unknown appearance change '" + item +
                                  "' (known: lighting, gravel, objects, blur, lowlight)");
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
  return spec;
}

StereoCameraConfig applyAppearance(StereoCameraConfig camera, const AppearanceConfig& changes) {
  if (changes.blur) {
    camera.exposure_time = 0.04;
    camera.blur_subframes = 5;
  }
  if (changes.low_light) camera.noise_sigma = 4.0;
  return camera;
}

std::vector<TextureShift> gravelShifts(const WorldSpec& spec, const AppearanceConfig& changes) {
  std::vector<TextureShift> shifts;
  if (!changes.gravel) return shifts;
  std::mt19937_64 rng(changes.seed * 0xC2B2AE3D27D4EB4FULL + 5);
  std::uniform_real_distribution<double> u(0.5, 3.0);
  for (const MaterialRegion& r : spec.gravel_regions) {
    if (shifts.size() == 4) break;
    shifts.push_back({r.min.x(), r.min.y(), r.max.x(), r.max.y(), u(rng), u(rng)});
  }
  return shifts;
}

}  // namespace vtr::sim
