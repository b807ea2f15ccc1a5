#include "vtr/map/testing/route_graphs.hpp"

#include <sqlite3.h>

#include <stdexcept>

#include "vtr/map/map_store.hpp"
#include "vtr/map/testing/synthetic_route.hpp"

namespace vtr::map::testing {

MapMetadata syntheticMetadata() {
  MapMetadata m;
  m.rig = {718.856, 718.8561, 607.1928, 185.2157, 0.5371657, 1241, 376};
  m.T_v_c = SyntheticRouteConfig::defaultMount();
  m.config = R"({"min_spacing_m": 0.5})";
  m.source = "synthetic";
  return m;
}

void writeRouteGraph(const std::filesystem::path& file, RouteGraph graph, int submaps) {
  if (submaps < 4) throw std::invalid_argument("writeRouteGraph: needs at least 4 submaps");
  MapStore store = MapStore::create(file, syntheticMetadata());
  for (int i = 0; i < submaps; ++i) {
    Submap s = syntheticSubmap(SubmapId{i}, 50);  // with the edge (i-1) -> i of the chain
    if (i == 2 && graph == RouteGraph::kGap) s.edges.clear();
    if (i == 2 && graph == RouteGraph::kBranch) s.edges.front().from = SubmapId{0};
    if (i == submaps - 1 && graph == RouteGraph::kCycle)
      s.edges.push_back({s.id, SubmapId{0}, s.edges.front().T_from_to.inverse()});
    store.writeSubmap(s);
  }
  store.finish();
}

void setMetaRow(const std::filesystem::path& store, const std::string& key,
                const std::string& value) {
  sqlite3* db = nullptr;
  if (sqlite3_open(store.c_str(), &db) != SQLITE_OK) {
    sqlite3_close(db);
    throw std::runtime_error("cannot open " + store.string());
  }
  sqlite3_stmt* update = nullptr;
  sqlite3_prepare_v2(db, "UPDATE meta SET value = ?2 WHERE key = ?1", -1, &update, nullptr);
  sqlite3_bind_text(update, 1, key.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(update, 2, value.c_str(), -1, SQLITE_TRANSIENT);
  const int rc = sqlite3_step(update);
  sqlite3_finalize(update);
  const int changed = sqlite3_changes(db);
  sqlite3_close(db);
  if (rc != SQLITE_DONE || changed != 1)
    throw std::runtime_error("cannot set meta " + key + " in " + store.string());
}

}  // namespace vtr::map::testing
