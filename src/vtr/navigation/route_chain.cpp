// The route as a chain of submaps: order, edges between neighbours, 2D reference paths.
#include <map>
#include <set>

#include "vtr/map/projection_frame.hpp"
#include "vtr/navigation/repeat_pipeline.hpp"

namespace vtr::navigation {

std::vector<map::SubmapId> routeChain(const map::MapStore& store) {
  const std::vector<map::SubmapInfo> infos = store.listSubmaps();
  if (infos.empty()) throw RepeatRefused("map " + store.file().string() + " holds no submap");
  std::map<map::SubmapId, map::SubmapId> next;
  std::set<map::SubmapId> has_previous;
  for (const map::SubmapEdge& e : store.edges()) {
    if (!next.emplace(e.from, e.to).second || !has_previous.insert(e.to).second)
      throw RepeatRefused("map " + store.file().string() + ": the route branches at submap " +
                          std::to_string(e.from.value));
  }
  std::vector<map::SubmapId> chain;
  for (const map::SubmapInfo& info : infos)
    if (!has_previous.contains(info.id)) chain.push_back(info.id);
  if (chain.size() != 1)
    throw RepeatRefused("map " + store.file().string() + ": the submaps do not form one chain (" +
                        std::to_string(chain.size()) + " starts)");
  for (auto it = next.find(chain.back()); it != next.end() && chain.size() <= infos.size();
       it = next.find(chain.back()))
    chain.push_back(it->second);
  if (chain.size() != infos.size())
    throw RepeatRefused("map " + store.file().string() + ": the edges link " +
                        std::to_string(chain.size()) + " of " + std::to_string(infos.size()) +
                        " submaps");
  return chain;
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
