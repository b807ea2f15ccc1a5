// The route as a chain of submaps: order, edges between neighbours, 2D reference paths.
#include "vtr/map/route_chain.hpp"

#include "vtr/map/projection_frame.hpp"
#include "vtr/navigation/repeat_pipeline.hpp"

namespace vtr::navigation {

std::vector<map::SubmapId> routeChain(const map::MapStore& store) {
  try {
    return map::routeChain(store);
  } catch (const map::MapStoreError& e) {
    throw RepeatRefused(e.what());
  }
}

std::optional<geometry::Transform> edgeTransform(const map::Submap& from, const map::Submap& to) {
  for (const map::Submap* s : {&from, &to}) {
    for (const map::SubmapEdge& e : s->edges) {
      if (e.from == to.id && e.to == from.id) return e.T_from_to;            // T_mto_mfrom
      if (e.from == from.id && e.to == to.id) return e.T_from_to.inverse();  // (T_mfrom_mto)^-1
    }
  }
  return std::nullopt;
}

std::vector<geometry::Pose2D> referencePath2d(const map::Submap& submap) {
  std::vector<geometry::Pose2D> path;
  for (const map::ReferencePose& r : submap.reference) path.push_back(map::toPose2(r.T_p_v));
  return path;
}

}  // namespace vtr::navigation
