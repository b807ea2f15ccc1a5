#include "stopped_line.hpp"

#include <filesystem>

#include "vtr/map/map_store.hpp"
#include "vtr/map/route_catalog.hpp"

namespace vtr::cli {

std::string stoppedTeachLine(const std::string& why, const std::string& map, bool replacing) {
  if (replacing)
    return why + "; map " + map + " was not replaced: it holds the old route as it was";
  if (!std::filesystem::exists(map)) return why + "; no map was written (" + map + ")";
  try {
    const map::MapStore store = map::MapStore::open(map);
    const std::size_t n = store.submapCount();
    return why + "; map " + map + " keeps " + std::to_string(n) + " finished submap" +
           (n == 1 ? "" : "s") + " (state '" + store.metadata().state + "': teach interrupted)";
  } catch (const std::exception& e) {
    return why + "; map " + map + " does not open: " + e.what();
  }
}

std::string stoppedRepeatLine(const std::string& why, const std::string& map, bool recording) {
  if (!recording) return why + "; repeat of map " + map + " aborted, nothing stored in the map";
  const map::RouteInfo route = map::describeRoute(map);
  if (!route.error.empty()) return why + "; map " + map + " does not open: " + route.error;
  if (route.passes.empty() || route.passes.back().info.kind != map::PassKind::kRepeat)
    return why + "; repeat of map " + map + " aborted before its pass began, nothing stored";
  const map::PassInfo& pass = route.passes.back().info;
  const std::size_t kept = route.passes.back().experiences;
  return why + "; map " + map + ": repeat pass " + std::to_string(pass.id.value) + " " +
         map::toString(pass.state) + (pass.note.empty() ? "" : " ('" + pass.note + "')") + ", " +
         std::to_string(kept) + " submap experience" + (kept == 1 ? "" : "s") + " kept";
}

}  // namespace vtr::cli
