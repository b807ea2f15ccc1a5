#include "vtr/map/route_catalog.hpp"

#include <algorithm>
#include <map>

#include "vtr/map/map_store.hpp"
#include "vtr/map/route_chain.hpp"

namespace vtr::map {
namespace {

void describeStore(const MapStore& store, RouteInfo& r) {
  const MapMetadata& m = store.metadata();
  r.state = m.state;
  r.complete = m.state == "complete";
  r.created_utc = m.created_utc;
  r.completed_utc = m.completed_utc;
  r.source = m.source;
  r.format_version = store.formatVersion();
  r.bytes = store.fileBytes();
  for (const SubmapInfo& s : store.listSubmaps()) {
    ++r.submaps;
    r.landmarks += static_cast<std::size_t>(s.landmark_count);
  }
  std::map<std::int64_t, std::size_t> per_pass;
  for (const ExperienceInfo& e : store.listExperiences()) {
    ++per_pass[e.pass.value];
    ++r.experiences;
  }
  for (const PassInfo& p : store.listPasses()) {
    const auto found = per_pass.find(p.id.value);
    r.passes.push_back({p, found == per_pass.end() ? 0 : found->second});
  }
  // The teach pass's length along the reference once saved; before, the same measured now.
  const bool taught = !r.passes.empty() && r.passes.front().info.kind == PassKind::kTeach &&
                      r.passes.front().info.length_m > 0.0;
  r.length_m = taught ? r.passes.front().info.length_m : store.referenceLengthM();
  try {
    routeChain(store);
  } catch (const MapStoreError& e) {
    r.unusable = e.what();
  }
}

}  // namespace

RouteInfo describeRoute(const std::filesystem::path& file) {
  RouteInfo r;
  r.file = file;
  r.name = file.stem().string();
  try {
    describeStore(MapStore::open(file), r);
  } catch (const std::exception& e) {
    RouteInfo bad;
    bad.file = file;
    bad.name = r.name;
    bad.error = e.what();
    std::error_code ec;
    const auto size = std::filesystem::file_size(file, ec);
    bad.bytes = ec ? 0 : static_cast<std::int64_t>(size);
    return bad;
  }
  return r;
}

std::vector<RouteInfo> listRoutes(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
    if (entry.path().extension() == ".vtrmap" && entry.is_regular_file(ec))
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<RouteInfo> routes;
  for (const auto& f : files) routes.push_back(describeRoute(f));
  return routes;
}

std::string outcomeText(const PassInfo& pass) {
  switch (pass.state) {
    case PassState::kFinished:
      return "completed";
    case PassState::kRunning:
      return "running";
    case PassState::kAborted:
      return pass.note.empty() ? std::string("stopped") : "stopped: " + pass.note;
  }
  return "unknown";
}

}  // namespace vtr::map
