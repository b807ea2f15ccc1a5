// vtr map: look at a taught route's map store.
//   vtr map info ROUTE              metadata, passes, the submap list and experiences
//   vtr map show ROUTE --out DIR    figures like the paper's Fig. 4 and Fig. 5 (a non-empty
//                                   DIR only with --overwrite: output_folder.hpp)
//   vtr map upgrade ROUTE           upgrade an older map format in place
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "output_folder.hpp"
#include "vtr/geometry/rotations.hpp"
#include "vtr/map/map_store.hpp"
#include "vtr/map/route_catalog.hpp"
#include "vtr/report/map_figures.hpp"

namespace vtr::cli {
namespace {

/// A number of the stored builder config (JSON, `plane.sigma_m` for a nested key), or
/// `fallback` when the text is not JSON or has no such number.
double configNumber(const std::string& text, const std::string& section, const std::string& key,
                    double fallback) {
  const nlohmann::json config = nlohmann::json::parse(text, nullptr, false);
  if (config.is_discarded() || !config.is_object()) return fallback;
  const nlohmann::json& in = section.empty() ? config : config.value(section, nlohmann::json());
  if (!in.is_object() || !in.contains(key) || !in[key].is_number()) return fallback;
  return in[key].get<double>();
}

void printPasses(const map::RouteInfo& route) {
  std::printf("passes     %zu\n", route.passes.size());
  std::printf(
      "  pass  kind    state     started               direction  length m  localized  "
      "experiences  label\n");
  for (const map::RoutePass& rp : route.passes) {
    const map::PassInfo& p = rp.info;
    std::string text = p.label.empty() ? "-" : p.label;
    if (!p.changes.empty()) text += "  changes: " + p.changes;
    if (!p.note.empty()) text += "  note: " + p.note;
    const std::string count =
        p.kind == map::PassKind::kTeach ? std::string("(submaps)") : std::to_string(rp.experiences);
    std::printf("  %4lld  %-6s  %-8s  %-20s  %-9s  %8.1f  %7.1f %%  %11s  %s\n",
                static_cast<long long>(p.id.value), map::toString(p.kind), map::toString(p.state),
                p.started_utc.c_str(), map::toString(p.direction), p.length_m,
                100.0 * p.localized_fraction, count.c_str(), text.c_str());
  }
}

void printMetadata(const map::MapStore& store, const map::RouteInfo& route) {
  const map::MapMetadata& m = store.metadata();
  const camera::StereoRig& r = m.rig;
  const geometry::YawPitchRoll ypr = geometry::toYawPitchRoll(m.T_v_c.linear());
  const double deg = 180.0 / std::numbers::pi;
  std::printf("map store  %s (format %d, %.2f MB)%s\n", store.file().c_str(), store.formatVersion(),
              static_cast<double>(store.fileBytes()) / 1e6,
              store.formatVersion() < map::kMapFormatVersion
                  ? ": older format, no experiences (`vtr map upgrade` upgrades it)"
                  : "");
  std::printf("state      %s (created %s%s%s)%s\n", m.state.c_str(), m.created_utc.c_str(),
              m.completed_utc.empty() ? "" : ", completed ", m.completed_utc.c_str(),
              m.state == "complete"
                  ? ""
                  : ": teach interrupted or still running, holds the submaps finished so far");
  std::printf("source     %s\n", m.source.c_str());
  printPasses(route);
  std::printf("rig        fx %.3f fy %.3f cx %.3f cy %.3f baseline %.4f m, %dx%d\n", r.fx, r.fy,
              r.cx, r.cy, r.baseline, r.width, r.height);
  std::printf("mount      T_v_c: r = (%.3f %.3f %.3f) m, yaw %.2f pitch %.2f roll %.2f deg\n",
              m.T_v_c.translation().x(), m.T_v_c.translation().y(), m.T_v_c.translation().z(),
              ypr.yaw * deg, ypr.pitch * deg, ypr.roll * deg);
  std::printf("features   %s, %d-byte descriptors\n", vision::toString(m.feature_type),
              m.descriptor_bytes);
  std::printf("config     %s\n", m.config.c_str());
}

/// Stored experiences per submap id.
std::map<std::int64_t, int> experienceCounts(const std::vector<map::ExperienceInfo>& experiences) {
  std::map<std::int64_t, int> counts;
  for (const map::ExperienceInfo& e : experiences) ++counts[e.submap.value];
  return counts;
}

void printExperiences(const std::vector<map::ExperienceInfo>& experiences, std::size_t submaps,
                      double route_m) {
  double bytes = 0.0;
  for (const map::ExperienceInfo& e : experiences) bytes += static_cast<double>(e.bytes);
  std::map<int, std::size_t> histogram;  // experiences -> submaps holding that many
  const std::map<std::int64_t, int> counts = experienceCounts(experiences);
  for (const auto& [id, count] : counts) ++histogram[count];
  if (submaps > counts.size()) histogram[0] += submaps - counts.size();
  std::string text;
  for (const auto& [count, n] : histogram)
    text += (text.empty() ? "" : ", ") + std::to_string(n) + " with " + std::to_string(count);
  std::printf("%zu experiences, %.2f MB (%.1f MB/km of route); submaps: %s\n", experiences.size(),
              bytes / 1e6, route_m > 0.0 ? bytes / 1e6 / (route_m / 1000.0) : 0.0, text.c_str());
}

void printSubmaps(const map::MapStore& store, const map::RouteInfo& route) {
  const std::vector<map::SubmapInfo> list = store.listSubmaps();
  const std::vector<map::SubmapEdge> edges = store.edges();
  const std::vector<map::ExperienceInfo> experiences = store.listExperiences();
  const std::map<std::int64_t, int> counts = experienceCounts(experiences);
  double length = 0.0, bytes = 0.0, landmarks = 0.0;
  std::printf(
      "\n    id  path m  poses  landmarks     KB  plane normal n (m frame)  weighted  plane "
      "method        experiences\n");
  for (const map::SubmapInfo& s : list) {
    const auto found = counts.find(s.id.value);
    std::printf("%6lld  %6.2f  %5lld  %9lld  %5.1f  (%+.3f %+.3f %+.3f)  %8lld  %-20s  %d\n",
                static_cast<long long>(s.id.value), s.path_length_m,
                static_cast<long long>(s.pose_count), static_cast<long long>(s.landmark_count),
                static_cast<double>(s.bytes) / 1e3, s.plane_n.x(), s.plane_n.y(), s.plane_n.z(),
                static_cast<long long>(s.plane_weighted), map::toString(s.plane_method),
                found == counts.end() ? 0 : found->second);
    length += s.path_length_m;
    bytes += static_cast<double>(s.bytes);
    landmarks += static_cast<double>(s.landmark_count);
  }
  const double n = list.empty() ? 1.0 : static_cast<double>(list.size());
  std::printf(
      "\n%zu submaps, %zu edges, %.1f m of route (summed submap paths %.1f m, overlaps "
      "included), %.0f landmarks and %.1f KB per submap\n",
      list.size(), edges.size(), route.length_m, length, landmarks / n, bytes / n / 1e3);
  printExperiences(experiences, list.size(), route.length_m);
}

/// `vtr map info`: everything the store holds, then, when a repeat would refuse the route,
/// why (exit 1, as for a store that does not open).
void printInfo(const std::string& file) {
  const map::MapStore store = map::MapStore::open(file);
  const map::RouteInfo route = map::describeRoute(file);
  printMetadata(store, route);
  printSubmaps(store, route);
  if (!route.unusable.empty())
    throw std::runtime_error(route.unusable + " (a repeat refuses this map)");
}

void upgradeStore(const std::string& route) {
  const map::StoreUpgrade done = map::MapStore::upgrade(route);
  if (!done.changed()) {
    std::printf("%s is map format %d already: nothing to do\n", route.c_str(), done.to_version);
    return;
  }
  const map::MapStore store = map::MapStore::open(route);
  std::printf(
      "upgraded %s in place from map format %d to %d: added the passes and experiences tables "
      "and the teach pass (pass 1); %zu submaps and %zu edges unchanged\n",
      route.c_str(), done.from_version, done.to_version, store.submapCount(), store.edges().size());
}

/// Up to `count` submap ids following the edges from `start`.
std::vector<map::SubmapId> chainFrom(const map::MapStore& store, map::SubmapId start, int count) {
  const std::vector<map::SubmapEdge> edges = store.edges();
  std::vector<map::SubmapId> ids{start};
  while (static_cast<int>(ids.size()) < count) {
    bool found = false;
    for (const map::SubmapEdge& e : edges)
      if (e.from == ids.back()) {
        ids.push_back(e.to);
        found = true;
        break;
      }
    if (!found) break;
  }
  return ids;
}

struct ShowOptions {
  std::string out;
  long long submap = -1;
  int count = 6;
  bool overwrite = false;
};

void showFigures(const std::string& route, const ShowOptions& opt) {
  const map::MapStore store = map::MapStore::open(route);
  const std::size_t n = store.submapCount();
  if (n == 0) throw std::runtime_error("map store " + route + ": holds no submaps");
  const map::SubmapId id{opt.submap >= 0 ? opt.submap : static_cast<long long>(n / 2)};
  prepareOutputFolder(opt.out, {{"submap_[0-9]*.png", "submaps_[0-9]*.png"}, {}}, opt.overwrite);
  const std::string& out = opt.out;
  std::filesystem::create_directories(out);
  map::GroundPlaneConfig plane;
  plane.sigma_m = configNumber(store.metadata().config, "plane", "sigma_m", plane.sigma_m);
  plane.tau_m = configNumber(store.metadata().config, "plane", "tau_m", plane.tau_m);
  const map::Submap one = store.loadSubmap(id);
  const auto fig4 = std::filesystem::path(out) / ("submap_" + std::to_string(id.value) + ".png");
  report::drawSubmapFigure(one, store.metadata(), plane, fig4);
  std::vector<map::Submap> run;
  for (map::SubmapId next : chainFrom(store, id, opt.count)) run.push_back(store.loadSubmap(next));
  const auto fig5 = std::filesystem::path(out) / ("submaps_" + std::to_string(id.value) + ".png");
  report::drawSubmapRunFigure(run, fig5);
  std::cout << "wrote " << fig4.string() << " (Fig. 4) and " << fig5.string() << " (Fig. 5, "
            << run.size() << " submaps)\n";
}

}  // namespace

void addMapCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("map", "Inspect a taught route's map store");
  cmd->require_subcommand(1);
  auto route = std::make_shared<std::string>();
  auto* info = cmd->add_subcommand("info", "Metadata and submap list of a map store");
  info->add_option("route", *route, "Map store file of the route")->required();
  info->callback([route] { printInfo(*route); });
  auto opt = std::make_shared<ShowOptions>();
  auto* show =
      cmd->add_subcommand("show", "Figures of one submap (Fig. 4) and a run of submaps (Fig. 5)");
  show->add_option("route", *route, "Map store file of the route")->required();
  show->add_option("--out", opt->out,
                   "Folder for the PNG figures (new or empty, unless --overwrite)")
      ->required();
  show->add_flag("--overwrite", opt->overwrite,
                 "Write into a non-empty --out, deleting first the figures map show wrote there "
                 "(other files are kept)");
  show->add_option("--submap", opt->submap, "Submap to draw (default: the middle one)");
  show->add_option("--count", opt->count, "Submaps in the Fig. 5 run")->check(CLI::Range(1, 50));
  show->callback([route, opt] { showFigures(*route, *opt); });
  auto* upgrade = cmd->add_subcommand(
      "upgrade", "Upgrade a map store of an older format in place (one transaction)");
  upgrade->add_option("route", *route, "Map store file of the route")->required();
  upgrade->callback([route] { upgradeStore(*route); });
  addMapFileCommands(*cmd);
}

}  // namespace vtr::cli
