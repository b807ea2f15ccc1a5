#include "vtr/map/route_poses.hpp"

#include <map>
#include <string>

#include "vtr/map/route_chain.hpp"

namespace vtr::map {

std::vector<ChainedSubmapPose> chainedSubmapPoses(const MapStore& store) {
  const std::vector<SubmapId> chain = routeChain(store);
  std::map<SubmapId, geometry::Transform> T_prev_m;  // edge into each submap, by its `to`
  for (const SubmapEdge& e : store.edges()) T_prev_m.emplace(e.to, e.T_from_to);
  std::vector<ChainedSubmapPose> poses;
  poses.reserve(chain.size());
  geometry::Transform T_m0_m = geometry::Transform::Identity();
  geometry::Transform T_v0_m0 = geometry::Transform::Identity();
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const Submap submap = store.loadSubmap(chain[k]);
    if (k == 0) {
      T_v0_m0 = submap.T_m_v(0).inverse();
    } else {
      const auto edge = T_prev_m.find(chain[k]);
      if (edge == T_prev_m.end())  // routeChain() found it: only a store changed meanwhile
        throw MapStoreError("map " + store.file().string() + ": no edge into submap " +
                            std::to_string(chain[k].value));
      T_m0_m = T_m0_m * edge->second;
    }
    const ReferencePose& first = submap.reference.front();
    poses.push_back(
        {chain[k], first.timestamp, first.frame_index, T_v0_m0 * T_m0_m * submap.T_m_v(0)});
  }
  return poses;
}

}  // namespace vtr::map
