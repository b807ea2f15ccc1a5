#pragma once
// Whether the rover fits along a world's route: every object it would hit (a box or rock
// whose footprint comes closer to the route's centre line than the rover's half-width plus
// a margin, and whose height overlaps the rover's) is an obstruction. A route through a box
// makes the teach pilot drive through it and the camera see its inside; loading a world
// refuses one (world_file.hpp), and the generator never places one (route_generator.hpp).
//
//          object footprint (box: its rotated rectangle; rock: a disc)
//             +------+
//             |      |   distance: from the route's polyline to the footprint
//             +------+   (0 when the route passes through it)
//                ^
//   -------------|------------------> route, s metres along it at the closest point
//                v  needs: half_width + margin
//
// Objects whose bottom is above the rover (roofs, door lintels) are passed under.
#include <optional>
#include <string>
#include <vector>

#include "vtr/sim/rover.hpp"
#include "vtr/sim/world.hpp"

namespace vtr::sim {

struct RouteClearanceConfig {
  double half_width = 0.5 * RoverConfig{}.track;  ///< metres, the rover's half-width
  double margin = 0.3;        ///< metres more: wheels, the teach weave and repeat tracking error
  double rover_height = 1.5;  ///< metres; objects whose bottom is higher are passed under
  double required() const { return half_width + margin; }
};

/// How close the route comes to one object.
struct RouteApproach {
  double s = 0.0;         ///< metres along the route of the closest point (the first one)
  double distance = 0.0;  ///< metres from the route to the footprint; 0: passes through it
};

struct RouteObstruction {
  std::string object;  ///< "objects[3] (box at [10, 0.4])", "zone 'hall' wall (box at ...)"
  std::optional<std::size_t> index;  ///< in WorldSpec::objects; none for a zone's wall
  RouteApproach approach;
};

/// Every object the rover would hit along the route, ordered by distance along the route.
std::vector<RouteObstruction> routeObstructions(const World& world,
                                                const RouteClearanceConfig& config = {});

/// Throws std::invalid_argument naming the world's source, the first obstruction along the
/// route, its distance from the route and the distance along it.
void requireClearRoute(const World& world, const RouteClearanceConfig& config = {});

}  // namespace vtr::sim
