#pragma once
// New objects on the route for one repeat (the "obstacle" appearance changes): something the
// teach never saw, standing where the rover will drive. Seeded, so a pass is reproducible:
//
//   "obstacle"         one box or rock on the route (centred within +-centre_jitter)
//   "obstacle-side"    the same off to one side, leaving room to go around on the other
//   "obstacle-clears"  as "obstacle", removed once the rover has stood within clear_radius
//                      of it for clear_after_s seconds (a person who steps off the path)
//
// The simulator makes them solid (rover_contact.hpp) and measures how close the rover's body
// comes to them.
#include <cstdint>
#include <string>
#include <vector>

#include "vtr/sim/world.hpp"

namespace vtr::sim {

struct ObstaclePlacement {
  double first_fraction = 0.3;  ///< where along the route (fraction of its length) ...
  double last_fraction = 0.75;  ///< ... the obstacle may stand
  double min_from_ends = 12.0;  ///< metres from the route's start and end, at least
  double centre_jitter = 0.15;  ///< m, "obstacle": the centre this far either side at most
  double side_gap_min = 0.05;   ///< m, "obstacle-side": its near edge this far from the
  double side_gap_max = 0.25;   ///< route's centre line, on a random side (the rover must
                                ///< still swerve ~0.6-0.8 m to pass)
  double clear_after_s = 6.0;   ///< "obstacle-clears"
  double clear_radius = 3.0;    ///< m, body to object
};

/// An object put on the route for a pass.
struct Obstacle {
  Object object;
  double route_s = 0.0;  ///< metres along the route of its centre
  bool clears = false;   ///< removed once the rover has stood within clear_radius of it ...
  double clear_after_s = ObstaclePlacement{}.clear_after_s;  ///< ... for this long
};

/// The seeded obstacle of a pass: `side` leaves room on one side, `clears` marks it removable.
/// Throws std::invalid_argument naming the world when its route is too short for one.
Obstacle seededObstacle(const World& world, std::uint64_t seed, bool side, bool clears,
                        const ObstaclePlacement& placement = {});

/// "box 0.62 x 0.55 x 0.71 m at 54.3 m along the route, 0.08 m left of it, ground 12 deg".
std::string describeObstacle(const World& world, const Obstacle& obstacle);

}  // namespace vtr::sim
