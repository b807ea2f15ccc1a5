#pragma once
// Pictures of a world for people: a top-down map (hill-shaded terrain tinted
// by material, zones, objects, the route with its start and end), and the
// vehicle's pitch and roll along the route (what design.md section 5 asks
// to look at).
#include <opencv2/core.hpp>
#include <vector>

#include "vtr/sim/rover.hpp"
#include "vtr/sim/world.hpp"

namespace vtr::sim {

/// BGR map, north up, at most `max_pixels` on its longer side.
cv::Mat drawTopDownMap(const World& world, int max_pixels = 1600);

struct AttitudeSample {
  double s = 0.0;      ///< metres along the route
  double pitch = 0.0;  ///< radians (geometry::toYawPitchRoll; nose up is negative)
  double roll = 0.0;
};

/// Vehicle attitude settled on the ground at route points every `spacing` m.
std::vector<AttitudeSample> attitudeAlongRoute(const World& world, const RoverConfig& rover,
                                               double spacing = 0.1);

}  // namespace vtr::sim
