#pragma once
// Where each submap of a route lies along it, from the store's listing and edges alone (no
// submap is loaded, so it costs the same for any route length up front and nothing per frame):
//
//   offset(0) = 0,  offset(k+1) = offset(k) + |r_mk(v0 of k+1) - r_mk(v0 of k)|
//
// the chord from the first reference vehicle pose of submap k to that of submap k+1, through
// the edge T_mk_mk+1 (2.5 m apart
// with the teach's 50 % overlap, so the chord is within millimetres of the arc). The route's
// length is offset(last) + path length(last). Distances along the route are counted in the
// driving direction: from the first pose forward, from the last pose in reverse.
#include <cstddef>
#include <vector>

#include "vtr/control/velocity_command.hpp"
#include "vtr/map/map_store.hpp"

namespace vtr::navigation {

class RouteGeometry {
 public:
  /// chain: the store's submap ids in teach order (routeChain()). Throws RepeatRefused naming
  /// the store when an edge between neighbours is missing.
  RouteGeometry(const map::MapStore& store, const std::vector<map::SubmapId>& chain,
                control::Direction direction);

  double length() const { return length_; }
  std::size_t size() const { return offsets_.size(); }
  /// Distance along the route (driving direction) of arc length s on chain submap `index`.
  double distanceAlong(std::size_t index, double s) const;
  /// The chain index to start on for a distance along the route (driving direction), and
  /// the arc length on that submap's path where that distance lies.
  struct Place {
    std::size_t index = 0;
    double s = 0.0;
  };
  Place placeAt(double distance) const;
  /// The distance along the route of the start of chain submap `index` (driving direction).
  double startOf(std::size_t index) const;

 private:
  control::Direction direction_;
  std::vector<double> offsets_;  ///< teach order, from the first pose of the route
  std::vector<double> lengths_;
  double length_ = 0.0;
};

}  // namespace vtr::navigation
