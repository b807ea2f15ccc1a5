// Map store benchmark: how fast loadSubmap() reads a realistic submap, how big
// submaps are on disk, and that the teach pass's peak memory does not grow
// with route length (a child process per route length, peak RSS from wait4).
//
//   vtr_bench_map_store [--quick] [--keep DIR]   (--keep: leave the route stores in DIR)
#include "vtr/map/map_store.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <vector>

#include "vtr/map/testing/synthetic_route.hpp"
#include "vtr/navigation/teach_pipeline.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using vtr::map::SubmapId;

double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

vtr::map::MapMetadata benchMetadata() {
  vtr::map::MapMetadata m;
  m.rig = {718.856, 718.856, 607.19, 185.22, 0.537, 1241, 376};
  m.T_v_c = vtr::map::testing::SyntheticRouteConfig::defaultMount();
  m.source = "benchmark";
  return m;
}

void benchLoad(const fs::path& dir, int landmarks, int submaps, int loads) {
  const fs::path file = dir / ("load_" + std::to_string(landmarks) + ".vtrmap");
  std::vector<double> write_ms;
  {
    vtr::map::MapStore store = vtr::map::MapStore::create(file, benchMetadata(), true);
    for (int i = 0; i < submaps; ++i) {
      const vtr::map::Submap s = vtr::map::testing::syntheticSubmap(SubmapId{i}, landmarks);
      const auto t0 = Clock::now();
      store.writeSubmap(s);
      write_ms.push_back(ms(t0, Clock::now()));
    }
    store.finish();
  }
  const vtr::map::MapStore store = vtr::map::MapStore::open(file);
  std::mt19937 rng(1);
  std::vector<double> load_ms;
  std::size_t checksum = 0;
  for (int i = 0; i < loads; ++i) {
    const SubmapId id{static_cast<std::int64_t>(rng() % static_cast<unsigned>(submaps))};
    const auto t0 = Clock::now();
    const vtr::map::Submap s = store.loadSubmap(id);
    load_ms.push_back(ms(t0, Clock::now()));
    checksum += s.landmarkCount();
  }
  const auto bytes = static_cast<double>(fs::file_size(file));
  std::printf("%9d %8d %11.3f %10.3f %11.3f %12.1f %11.1f   (%zu)\n", landmarks, submaps,
              quantile(load_ms, 0.5), quantile(load_ms, 0.95), quantile(write_ms, 0.5),
              static_cast<double>(store.listSubmaps().front().bytes) / 1e3, bytes / submaps / 1e3,
              checksum / static_cast<std::size_t>(loads));
}

struct TeachRun {
  double length_m = 0, mb_per_km = 0, ms_per_frame = 0;
  std::size_t submaps = 0, frames = 0;
  long peak_rss_kb = 0;
};

/// Teaches a synthetic route of `length_m` in a child process; the parent reads its peak RSS.
TeachRun teachInChild(const fs::path& dir, double length_m) {
  int fds[2];
  if (::pipe(fds) != 0) std::exit(1);
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(fds[0]);
    vtr::map::testing::SyntheticRouteConfig c;
    c.length_m = length_m;
    c.step_m = 0.25;
    c.landmark_spacing_m = 0.01;  // ~1000-1500 features per frame
    const vtr::map::testing::SyntheticRoute route(c);
    vtr::map::MapMetadata m = benchMetadata();
    m.T_v_c = c.T_v_c;
    vtr::navigation::TeachPipeline teach(
        dir / ("route_" + std::to_string(int(length_m)) + ".vtrmap"), m, {}, true);
    const auto t0 = Clock::now();
    for (std::size_t k = 0; k < route.frameCount(); ++k) {
      const vtr::map::testing::SyntheticFrame f = route.frame(k);
      teach.process(f.frame, f.estimate);
    }
    const vtr::navigation::TeachSummary s = teach.finish();
    TeachRun run;
    run.length_m = s.length_m;
    run.mb_per_km = s.mb_per_km;
    run.submaps = s.submaps;
    run.frames = s.frames;
    run.ms_per_frame = s.stages[0].mean_ms + s.stages[1].mean_ms;
    (void)t0;
    if (::write(fds[1], &run, sizeof(run)) != sizeof(run)) ::_exit(2);
    ::_exit(0);
  }
  ::close(fds[1]);
  TeachRun run;
  if (::read(fds[0], &run, sizeof(run)) != sizeof(run)) std::fprintf(stderr, "child failed\n");
  ::close(fds[0]);
  int status = 0;
  rusage usage{};
  ::wait4(child, &status, 0, &usage);
  run.peak_rss_kb = usage.ru_maxrss;
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  fs::path keep;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0)
      quick = true;
    else if (std::strcmp(argv[i], "--keep") == 0 && i + 1 < argc)
      keep = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--quick] [--keep DIR]\n", argv[0]);
      return 2;
    }
  }
  const fs::path dir = keep.empty() ? fs::temp_directory_path() /
                                          ("vtr_bench_map_store_" + std::to_string(::getpid()))
                                    : keep;
  fs::create_directories(dir);
  std::printf("loadSubmap (random ids, store in the page cache), writeSubmap (synchronous=FULL)\n");
  std::printf(
      "landmarks  submaps  load p50 ms  load p95 ms  write p50 ms  row KB  file KB/submap\n");
  for (int landmarks : {500, 1600, 3000, 6000})
    benchLoad(dir, landmarks, quick ? 20 : 60, quick ? 200 : 1000);

  std::printf(
      "\nteach pass peak memory (child process per route, synthetic route, default config)\n");
  std::printf("  route m  frames  submaps  MB/km  builder+store ms/frame  peak RSS MB\n");
  for (double length :
       quick ? std::vector<double>{200.0, 600.0} : std::vector<double>{200.0, 2000.0}) {
    const TeachRun run = teachInChild(dir, length);
    std::printf("  %7.0f  %6zu  %7zu  %5.1f  %22.3f  %11.1f\n", run.length_m, run.frames,
                run.submaps, run.mb_per_km, run.ms_per_frame,
                static_cast<double>(run.peak_rss_kb) / 1024.0);
  }
  if (keep.empty()) fs::remove_all(dir);
  return 0;
}
