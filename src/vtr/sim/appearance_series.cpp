#include "vtr/sim/appearance_series.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace vtr::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

double lerp(double a, double b, double t) { return a + (b - a) * t; }

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("drift series: " + what);
}

void validate(const DriftSeriesConfig& c) {
  require(c.passes >= 1, "passes must be >= 1, not " + std::to_string(c.passes));
  require(c.dusk_elevation_deg > 0.0 && c.dusk_elevation_deg < 90.0,
          "dusk_elevation_deg must be in (0, 90)");
  require(c.dusk_sun_scale >= 0.0 && c.dusk_sun_scale <= 1.0, "dusk_sun_scale must be in [0, 1]");
  require(c.dusk_ambient_scale >= 0.0 && c.dusk_ambient_scale <= 1.0,
          "dusk_ambient_scale must be in [0, 1]");
  require(c.first_relaid_fraction >= 0.0 && c.first_relaid_fraction <= 1.0,
          "first_relaid_fraction must be in [0, 1]");
  require(c.first_half_width > 0.0 && c.last_half_width > 0.0, "half widths must be > 0");
  require(c.patch_length > 0.0, "patch_length must be > 0");
  require(c.min_shift >= 0.0 && c.max_shift >= c.min_shift, "need 0 <= min_shift <= max_shift");
  require(c.first_object_step >= 0.0 && c.last_object_step >= 0.0, "object steps must be >= 0");
}

// Sun of pass k: t = k / passes of the way from the world's sun to dusk.
SunSetting sunOfPass(const SunSetting& start, double t, double jitter, const DriftSeriesConfig& c) {
  SunSetting s = start;
  s.azimuth_deg = start.azimuth_deg + c.azimuth_sweep_deg * t + jitter;
  s.elevation_deg =
      lerp(start.elevation_deg, std::min(start.elevation_deg, c.dusk_elevation_deg), t);
  s.sun = start.sun * lerp(1.0, c.dusk_sun_scale, t);
  s.ambient = start.ambient * lerp(1.0, c.dusk_ambient_scale, t);
  return s;
}

// Gravel as the passes leave it: one entry per route patch; a patch re-laid in a pass
// takes that pass's band and a further random offset, the others stay as they lay.
class GravelDrift {
 public:
  GravelDrift(const WorldSpec& world, const DriftSeriesConfig& c, std::uint64_t seed)
      : world_(world), config_(c), rng_(seed) {}

  std::vector<TextureShift> pass(double s) {
    GravelDisturbance d;
    d.track_half_width = lerp(config_.first_half_width, config_.last_half_width, s);
    d.patch_length = config_.patch_length;
    const std::vector<TextureShift> band = gravelTrackPatches(world_, d);
    state_.resize(band.size());
    const double fraction = lerp(config_.first_relaid_fraction, 1.0, s);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::uniform_real_distribution<double> magnitude(config_.min_shift, config_.max_shift);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    for (std::size_t i = 0; i < band.size(); ++i) {
      const double draw = unit(rng_), m = magnitude(rng_), a = angle(rng_);
      if (draw >= fraction) continue;
      const double dx = state_[i] ? state_[i]->dx : 0.0, dy = state_[i] ? state_[i]->dy : 0.0;
      state_[i] = band[i];
      state_[i]->dx = dx + m * std::cos(a);
      state_[i]->dy = dy + m * std::sin(a);
    }
    std::vector<TextureShift> laid;
    for (const std::optional<TextureShift>& p : state_)
      if (p) laid.push_back(*p);
    return laid;
  }

 private:
  const WorldSpec& world_;
  const DriftSeriesConfig& config_;
  std::mt19937_64 rng_;
  std::vector<std::optional<TextureShift>> state_;
};

}  // namespace

SunSetting worldSun(const Lighting& lighting) {
  const geometry::Vec3 d = lighting.sun_direction_w.normalized();
  SunSetting s;
  s.azimuth_deg = std::atan2(d.y(), d.x()) / kDeg;
  s.elevation_deg = std::asin(std::clamp(d.z(), -1.0, 1.0)) / kDeg;
  s.sun = lighting.sun;
  s.ambient = lighting.ambient;
  return s;
}

std::vector<AppearanceConfig> driftSeries(const WorldSpec& world, const DriftSeriesConfig& c) {
  validate(c);
  std::vector<AppearanceConfig> series(static_cast<std::size_t>(c.passes) + 1);
  const SunSetting start = worldSun(world.lighting);
  std::mt19937_64 sun_rng(c.seed * 0x9E3779B97F4A7C15ULL + 101);
  std::mt19937_64 object_rng(c.seed * 0xBF58476D1CE4E5B9ULL + 202);
  GravelDrift gravel(world, c, c.seed * 0x94D049BB133111EBULL + 303);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<ObjectMove> moves;
  for (std::size_t i = 0; i < world.objects.size(); ++i)
    if (world.objects[i].movable) moves.push_back({i, 0.0, 0.0, 0.0});
  for (int k = 1; k <= c.passes; ++k) {
    const double t = static_cast<double>(k) / c.passes;  // of the way to dusk
    const double s = c.passes > 1 ? static_cast<double>(k - 1) / (c.passes - 1) : 1.0;
    AppearanceConfig& a = series[static_cast<std::size_t>(k)];
    a.seed = c.seed;
    a.sun = sunOfPass(start, t, c.sun_jitter_deg * u(sun_rng), c);
    a.gravel_laid = gravel.pass(s);
    const double step = lerp(c.first_object_step, c.last_object_step, s);
    for (ObjectMove& m : moves) {
      const double heading = M_PI * u(object_rng);
      m.dx += step * std::cos(heading);
      m.dy += step * std::sin(heading);
      m.dyaw += c.object_turn_deg * kDeg * s * u(object_rng);
    }
    a.object_moves = moves;
  }
  // The largest gravel state is the last; check it fits the shader once, here.
  (void)gravelShifts(world, series.back());
  return series;
}

AppearanceConfig driftPass(const WorldSpec& world, int pass, const DriftSeriesConfig& config) {
  require(pass >= 0 && pass <= config.passes,
          "pass " + std::to_string(pass) + " is not in 0.." + std::to_string(config.passes));
  return driftSeries(world, config)[static_cast<std::size_t>(pass)];
}

}  // namespace vtr::sim
