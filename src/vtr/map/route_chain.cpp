#include "vtr/map/route_chain.hpp"

#include <map>
#include <set>
#include <string>

namespace vtr::map {
namespace {

std::string idList(const std::vector<SubmapId>& ids) {
  std::string text;
  for (std::size_t i = 0; i < ids.size() && i < 5; ++i)
    text += (i == 0 ? "" : ", ") + std::to_string(ids[i].value);
  return ids.size() > 5 ? text + ", ..." : text;
}

}  // namespace

std::vector<SubmapId> routeChain(const MapStore& store) {
  const std::string name = "map " + store.file().string();
  const auto fail = [&](const std::string& problem) { throw MapStoreError(name + ": " + problem); };
  const std::vector<SubmapInfo> infos = store.listSubmaps();
  if (infos.empty()) throw MapStoreError(name + " holds no submap");
  std::set<SubmapId> known;
  for (const SubmapInfo& info : infos) known.insert(info.id);
  std::map<SubmapId, SubmapId> next;
  std::set<SubmapId> has_previous;
  for (const SubmapEdge& e : store.edges()) {
    for (const SubmapId end : {e.from, e.to})
      if (!known.contains(end))
        fail("an edge joins submap " + std::to_string(e.from.value) + " to " +
             std::to_string(e.to.value) + ", and the store holds no submap " +
             std::to_string(end.value));
    if (!next.emplace(e.from, e.to).second)
      fail("the route branches at submap " + std::to_string(e.from.value) +
           " (two edges leave it)");
    if (!has_previous.insert(e.to).second)
      fail("the route branches at submap " + std::to_string(e.to.value) +
           " (two edges lead into it)");
  }
  std::vector<SubmapId> starts;
  for (const SubmapInfo& info : infos)
    if (!has_previous.contains(info.id)) starts.push_back(info.id);
  if (starts.empty()) fail("the edges make a cycle: no submap starts the route");
  if (starts.size() > 1)
    fail("the route has a gap: the submaps do not form one chain (" +
         std::to_string(starts.size()) + " starts: submaps " + idList(starts) + ")");
  std::vector<SubmapId> chain = starts;
  for (auto it = next.find(chain.back()); it != next.end() && chain.size() <= infos.size();
       it = next.find(chain.back()))
    chain.push_back(it->second);
  if (chain.size() != infos.size())
    fail("the edges link " + std::to_string(chain.size()) + " of " + std::to_string(infos.size()) +
         " submaps in a chain; the others make a cycle");
  return chain;
}

}  // namespace vtr::map
