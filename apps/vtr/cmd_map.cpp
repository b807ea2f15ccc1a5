// vtr map: look at a taught route's map store.
//   vtr map info ROUTE              metadata and the submap list
//   vtr map show ROUTE --out DIR    figures like the paper's Fig. 4 and Fig. 5
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>

#include "commands.hpp"
#include "vtr/geometry/rotations.hpp"
#include "vtr/map/map_store.hpp"
#include "vtr/report/map_figures.hpp"

namespace vtr::cli {
namespace {

/// A number after "key": in the stored config text, or `fallback`.
double configNumber(const std::string& text, const std::string& key, double fallback) {
  const auto at = text.find("\"" + key + "\"");
  if (at == std::string::npos) return fallback;
  const auto colon = text.find(':', at);
  if (colon == std::string::npos) return fallback;
  try {
    return std::stod(text.substr(colon + 1));
  } catch (const std::exception&) {
    return fallback;
  }
}

void printMetadata(const map::MapStore& store) {
  const map::MapMetadata& m = store.metadata();
  const camera::StereoRig& r = m.rig;
  const geometry::YawPitchRoll ypr = geometry::toYawPitchRoll(m.T_v_c.linear());
  const double deg = 180.0 / std::numbers::pi;
  std::printf("map store  %s (format %d, %.2f MB)\n", store.file().c_str(), map::kMapFormatVersion,
              static_cast<double>(store.fileBytes()) / 1e6);
  std::printf("state      %s (created %s%s%s)%s\n", m.state.c_str(), m.created_utc.c_str(),
              m.completed_utc.empty() ? "" : ", completed ", m.completed_utc.c_str(),
              m.state == "complete"
                  ? ""
                  : ": teach interrupted or still running, holds the submaps finished so far");
  std::printf("source     %s\n", m.source.c_str());
  std::printf("rig        fx %.3f fy %.3f cx %.3f cy %.3f baseline %.4f m, %dx%d\n", r.fx, r.fy,
              r.cx, r.cy, r.baseline, r.width, r.height);
  std::printf("mount      T_v_c: r = (%.3f %.3f %.3f) m, yaw %.2f pitch %.2f roll %.2f deg\n",
              m.T_v_c.translation().x(), m.T_v_c.translation().y(), m.T_v_c.translation().z(),
              ypr.yaw * deg, ypr.pitch * deg, ypr.roll * deg);
  std::printf("features   %s, %d-byte descriptors\n", vision::toString(m.feature_type),
              m.descriptor_bytes);
  std::printf("config     %s\n", m.config.c_str());
}

void printSubmaps(const map::MapStore& store) {
  const std::vector<map::SubmapInfo> list = store.listSubmaps();
  const std::vector<map::SubmapEdge> edges = store.edges();
  double length = 0.0, bytes = 0.0, landmarks = 0.0;
  std::printf(
      "\n    id  path m  poses  landmarks     KB  plane normal n (m frame)  weighted  plane "
      "method\n");
  for (const map::SubmapInfo& s : list) {
    std::printf("%6lld  %6.2f  %5lld  %9lld  %5.1f  (%+.3f %+.3f %+.3f)  %8lld  %s\n",
                static_cast<long long>(s.id.value), s.path_length_m,
                static_cast<long long>(s.pose_count), static_cast<long long>(s.landmark_count),
                static_cast<double>(s.bytes) / 1e3, s.plane_n.x(), s.plane_n.y(), s.plane_n.z(),
                static_cast<long long>(s.plane_weighted), map::toString(s.plane_method));
    length += s.path_length_m;
    bytes += static_cast<double>(s.bytes);
    landmarks += static_cast<double>(s.landmark_count);
  }
  const double n = list.empty() ? 1.0 : static_cast<double>(list.size());
  std::printf(
      "\n%zu submaps, %zu edges, summed path %.1f m (~%.1f m of route at 50%% overlap), "
      "%.0f landmarks and %.1f KB per submap\n",
      list.size(), edges.size(), length, length / 2.0, landmarks / n, bytes / n / 1e3);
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

void showFigures(const std::string& route, const std::string& out, long long submap, int count) {
  const map::MapStore store = map::MapStore::open(route);
  const std::size_t n = store.submapCount();
  if (n == 0) throw std::runtime_error("map store " + route + ": holds no submaps");
  const map::SubmapId id{submap >= 0 ? submap : static_cast<long long>(n / 2)};
  std::filesystem::create_directories(out);
  map::GroundPlaneConfig plane;
  plane.sigma_m = configNumber(store.metadata().config, "sigma_m", plane.sigma_m);
  plane.tau_m = configNumber(store.metadata().config, "tau_m", plane.tau_m);
  const map::Submap one = store.loadSubmap(id);
  const auto fig4 = std::filesystem::path(out) / ("submap_" + std::to_string(id.value) + ".png");
  report::drawSubmapFigure(one, store.metadata(), plane, fig4);
  std::vector<map::Submap> run;
  for (map::SubmapId next : chainFrom(store, id, count)) run.push_back(store.loadSubmap(next));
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
  info->callback([route] {
    const map::MapStore store = map::MapStore::open(*route);
    printMetadata(store);
    printSubmaps(store);
  });
  struct ShowOptions {
    std::string out;
    long long submap = -1;
    int count = 6;
  };
  auto opt = std::make_shared<ShowOptions>();
  auto* show =
      cmd->add_subcommand("show", "Figures of one submap (Fig. 4) and a run of submaps (Fig. 5)");
  show->add_option("route", *route, "Map store file of the route")->required();
  show->add_option("--out", opt->out, "Folder for the PNG figures")->required();
  show->add_option("--submap", opt->submap, "Submap to draw (default: the middle one)");
  show->add_option("--count", opt->count, "Submaps in the Fig. 5 run")->check(CLI::Range(1, 50));
  show->callback([route, opt] { showFigures(*route, opt->out, opt->submap, opt->count); });
}

}  // namespace vtr::cli
