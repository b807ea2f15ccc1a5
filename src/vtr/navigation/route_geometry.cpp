#include "vtr/navigation/route_geometry.hpp"

#include <algorithm>
#include <map>
#include <string>

#include "vtr/navigation/repeat_pipeline.hpp"

namespace vtr::navigation {

RouteGeometry::RouteGeometry(const map::MapStore& store, const std::vector<map::SubmapId>& chain,
                             control::Direction direction)
    : direction_(direction) {
  std::map<map::SubmapId, double> path_length;
  for (const map::SubmapInfo& info : store.listSubmaps()) path_length[info.id] = info.path_length_m;
  // m is the camera at a submap's first reference pose, so its vehicle sits at T_c_v there.
  const geometry::Transform T_c_v = store.metadata().T_v_c.inverse();
  std::map<std::pair<map::SubmapId, map::SubmapId>, double> chord;
  for (const map::SubmapEdge& e : store.edges()) {
    const double d = ((e.T_from_to * T_c_v).translation() - T_c_v.translation()).norm();
    chord[{e.from, e.to}] = d;
    chord[{e.to, e.from}] = d;
  }
  double offset = 0.0;
  for (std::size_t k = 0; k < chain.size(); ++k) {
    if (k > 0) {
      const auto it = chord.find({chain[k - 1], chain[k]});
      if (it == chord.end())
        throw RepeatRefused("map " + store.file().string() + ": no edge between submaps " +
                            std::to_string(chain[k - 1].value) + " and " +
                            std::to_string(chain[k].value));
      offset += it->second;
    }
    offsets_.push_back(offset);
    lengths_.push_back(path_length[chain[k]]);
  }
  length_ = offsets_.empty() ? 0.0 : offsets_.back() + lengths_.back();
}

double RouteGeometry::distanceAlong(std::size_t index, double s) const {
  const double teach = offsets_.at(index) + s;
  return direction_ == control::Direction::kForward ? teach : length_ - teach;
}

double RouteGeometry::startOf(std::size_t index) const {
  return direction_ == control::Direction::kForward ? distanceAlong(index, 0.0)
                                                    : distanceAlong(index, lengths_.at(index));
}

RouteGeometry::Place RouteGeometry::placeAt(double distance) const {
  const double d = std::clamp(distance, 0.0, length_);
  if (direction_ == control::Direction::kForward) {
    // The last submap starting at or before d: d lies in its first half (or past its middle
    // on the last submap).
    std::size_t k = 0;
    while (k + 1 < offsets_.size() && offsets_[k + 1] <= d) ++k;
    return {k, std::min(d - offsets_[k], lengths_[k])};
  }
  // Reverse: the first submap (teach order) whose path reaches the teach position.
  const double x = length_ - d;
  std::size_t k = offsets_.size() - 1;
  while (k > 0 && offsets_[k - 1] + lengths_[k - 1] >= x) --k;
  return {k, std::clamp(x - offsets_[k], 0.0, lengths_[k])};
}

}  // namespace vtr::navigation
