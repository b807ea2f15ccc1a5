// Experience store benchmark: how many MB per km one stored experience of a route costs,
// how long appending one (one transaction, synchronous=FULL) and loading a submap's
// experiences take, and that the cap bounds the file as passes accumulate.
//
// A synthetic route is taught (TeachPipeline, default config); then each pass stores one
// experience per teach submap with as many landmarks as that submap (random positions and
// descriptors: the BLOB sizes are what matters, and they do not compress).
//
//   vtr_bench_experience_store [--length M] [--passes N] [--cap N] [--keep DIR]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "vtr/map/map_store.hpp"
#include "vtr/map/testing/synthetic_route.hpp"
#include "vtr/navigation/teach_pipeline.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace vtr;

double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

double fileMb(const fs::path& file) {
  double bytes = 0.0;
  for (const char* suffix : {"", "-wal"}) {
    std::error_code ec;
    const auto size = fs::file_size(file.string() + suffix, ec);
    if (!ec) bytes += static_cast<double>(size);
  }
  return bytes / 1e6;
}

navigation::TeachSummary teach(const fs::path& file, double length_m) {
  map::testing::SyntheticRouteConfig c;
  c.length_m = length_m;
  c.step_m = 0.25;
  c.landmark_spacing_m = 0.01;  // ~1000-1500 features per frame, as map_store's benchmark
  const map::testing::SyntheticRoute route(c);
  map::MapMetadata m;
  m.rig = {718.856, 718.856, 607.19, 185.22, 0.537, 1241, 376};
  m.T_v_c = c.T_v_c;
  m.source = "benchmark";
  navigation::TeachPipeline pipeline(file, m, {}, true);
  for (std::size_t k = 0; k < route.frameCount(); ++k) {
    const map::testing::SyntheticFrame f = route.frame(k);
    pipeline.process(f.frame, f.estimate);
  }
  return pipeline.finish();
}

struct Options {
  double length_m = 500.0;
  int passes = 10;
  int cap = 8;
  fs::path keep;
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (std::strcmp(argv[i], "--length") == 0 && has_value)
      o.length_m = std::stod(argv[++i]);
    else if (std::strcmp(argv[i], "--passes") == 0 && has_value)
      o.passes = std::stoi(argv[++i]);
    else if (std::strcmp(argv[i], "--cap") == 0 && has_value)
      o.cap = std::stoi(argv[++i]);
    else if (std::strcmp(argv[i], "--keep") == 0 && has_value)
      o.keep = argv[++i];
    else
      return false;
  }
  return o.length_m > 0 && o.passes > 0 && o.cap > 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr, "usage: %s [--length M] [--passes N] [--cap N] [--keep DIR]\n", argv[0]);
    return 2;
  }
  const fs::path dir = o.keep.empty() ? fs::temp_directory_path() /
                                            ("vtr_bench_experience_" + std::to_string(::getpid()))
                                      : o.keep;
  fs::create_directories(dir);
  const fs::path file = dir / "route.vtrmap";
  const navigation::TeachSummary taught = teach(file, o.length_m);
  map::MapStore store = map::MapStore::openForExperiences(file, {o.cap});
  const std::vector<map::SubmapInfo> submaps = store.listSubmaps();
  double landmarks = 0.0;
  for (const map::SubmapInfo& s : submaps) landmarks += static_cast<double>(s.landmark_count);
  landmarks /= static_cast<double>(submaps.size());
  const double km = taught.length_m / 1000.0;
  std::printf(
      "teach: %.1f m, %zu submaps (one per %.2f m), %.0f landmarks per submap, %.1f MB/km\n",
      taught.length_m, submaps.size(), taught.length_m / static_cast<double>(submaps.size()),
      landmarks, fileMb(file) / km);
  std::printf("\npass  experiences  file MB  added MB  MB/km added  append p50 ms  p95 ms\n");
  double before = fileMb(file);
  for (int p = 0; p < o.passes; ++p) {
    map::PassInfo info;
    info.label = "bench " + std::to_string(p + 1);
    const map::PassId pass = store.beginPass(info);
    std::vector<double> append_ms;
    for (const map::SubmapInfo& s : submaps) {
      const map::SubmapExperience e =
          map::testing::syntheticExperience(s.id, pass, static_cast<int>(s.landmark_count));
      const auto t0 = Clock::now();
      store.appendExperience(e);
      append_ms.push_back(ms(t0, Clock::now()));
    }
    store.finishPass(pass, {taught.length_m, 1.0});
    const double after = fileMb(file);
    std::printf("%4d  %11zu  %7.2f  %8.2f  %11.1f  %13.2f  %6.2f\n", p + 1,
                store.listExperiences().size(), after, after - before, (after - before) / km,
                quantile(append_ms, 0.5), quantile(append_ms, 0.95));
    before = after;
  }
  std::vector<double> load_ms;
  std::size_t loaded = 0;
  for (const map::SubmapInfo& s : submaps) {
    const auto t0 = Clock::now();
    loaded += store.loadExperiences(s.id).size();
    load_ms.push_back(ms(t0, Clock::now()));
  }
  std::int64_t blob_bytes = 0;
  for (const map::ExperienceInfo& e : store.listExperiences()) blob_bytes += e.bytes;
  const double per_experience = static_cast<double>(blob_bytes) / static_cast<double>(loaded);
  std::printf(
      "\nloadExperiences: %.1f experiences per submap, p50 %.2f ms, p95 %.2f ms\n"
      "per stored experience of a submap: %.1f KB of BLOBs (%.0f landmarks x 46 B); "
      "per experience of the whole route: %.1f MB/km of BLOBs\n",
      static_cast<double>(loaded) / static_cast<double>(submaps.size()), quantile(load_ms, 0.5),
      quantile(load_ms, 0.95), per_experience / 1e3, per_experience / 46.0,
      per_experience * static_cast<double>(submaps.size()) / 1e6 / km);
  if (o.keep.empty()) fs::remove_all(dir);
  return 0;
}
