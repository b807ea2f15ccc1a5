#pragma once
// Appearance that drifts over a series of passes (issue 10, part 3): pass 0 is the
// teach (the world as it is), passes 1..N move step by step away from it, all from one
// seed, each pass a plain AppearanceConfig in explicit numbers:
//   * the sun sweeps from the world's sun through the afternoon into dusk: its azimuth
//     turns by `azimuth_sweep_deg`, its elevation falls linearly to `dusk_elevation_deg`
//     and its strength and the sky light fall to `dusk_sun_scale` / `dusk_ambient_scale`
//     of the world's (low light at the last pass);
//   * gravel is re-laid where the rover drove: each pass re-lays a fraction of the
//     route's gravel patches (the rest lie as the last pass left them), the fraction
//     growing from `first_relaid_fraction` to 1 and the band from `first_half_width` to
//     `last_half_width` either side of the route;
//   * movable objects wander: each pass moves each one a step in a random direction
//     (and turns it a little), the step growing from `first_object_step` to
//     `last_object_step`.
// Pass k depends on passes 1..k-1 (what the last pass left), so neighbouring passes look
// more alike than far ones, as repeats of a real route do.
//
//   const auto series = driftSeries(loadWorld("paper-route"), {.passes = 8, .seed = 3});
//   config.appearance = series[k];   // k = 1..8 for the repeats, series[0] = teach
#include <cstdint>
#include <vector>

#include "vtr/sim/appearance.hpp"
#include "vtr/sim/world.hpp"

namespace vtr::sim {

struct DriftSeriesConfig {
  int passes = 8;  ///< repeats after the teach
  std::uint64_t seed = 1;
  double azimuth_sweep_deg = -100.0;        ///< sun azimuth change by the last pass
  double dusk_elevation_deg = 9.0;          ///< sun elevation at the last pass
  double dusk_sun_scale = 0.6;              ///< direct sunlight at the last pass / the world's
  double dusk_ambient_scale = 0.6;          ///< sky light at the last pass / the world's
  double sun_jitter_deg = 2.0;              ///< random azimuth jitter per pass
  double first_relaid_fraction = 0.3;       ///< of the driven gravel patches, pass 1
  double first_half_width = 1.0;            ///< re-laid band either side of the route, pass 1, m
  double last_half_width = 2.5;             ///< ... at the last pass, m
  double patch_length = 2.0;                ///< metres of route per gravel patch
  double min_shift = 0.5, max_shift = 3.0;  ///< texture offset of a re-laid patch, m
  double first_object_step = 0.05;          ///< object move per pass, pass 1, m
  double last_object_step = 0.3;            ///< ... at the last pass, m
  double object_turn_deg = 10.0;            ///< most turn per pass at the last pass
};

/// passes + 1 appearances: [0] the teach's (no change), [k] pass k. Throws
/// std::invalid_argument on a bad config (passes < 1, fractions outside [0, 1], ...)
/// or when the world's gravel needs more than kMaxTextureShifts patches.
std::vector<AppearanceConfig> driftSeries(const WorldSpec& world, const DriftSeriesConfig& config);

/// Pass `pass` (0..config.passes) of the series.
AppearanceConfig driftPass(const WorldSpec& world, int pass, const DriftSeriesConfig& config);

/// The world's own sun as a SunSetting (azimuth and elevation of its direction).
SunSetting worldSun(const Lighting& lighting);

}  // namespace vtr::sim
