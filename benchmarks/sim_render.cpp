// Simulator rendering benchmark: stereo pairs rendered per second at 640x480
// while the teach pilot drives, and peak resident memory, for the built-in
// paper-route and a generated 2 km route (design.md section 7, "Cost").
//
//   vtr_bench_sim_render [--frames N] [--generated METRES] [--world NAME]
// With --world, only that world is run (one process per world isolates peak RSS).
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include "vtr/sim/route_generator.hpp"
#include "vtr/sim/simulator.hpp"
#include "vtr/sim/teach_pilot.hpp"
#include "vtr/sim/world_file.hpp"

namespace {

double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // kB on Linux
}

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string one;
  in >> one;
  return one.empty() ? "?" : one;
}

struct Figures {
  double pairs_per_second = 0.0;
  double cpu_ms = 0.0;  // process CPU time per pair (all threads)
  double median_ms = 0.0;
  double p95_ms = 0.0;
  double metres = 0.0;
  std::size_t frames = 0;
  std::size_t tiles = 0;
};

// Drives the route at 0.5 m/s with a frame every 0.1 s; times render() only.
Figures run(const std::string& world, std::size_t max_frames, double skip_metres) {
  vtr::sim::Simulator sim(vtr::sim::loadWorld(world), {});
  vtr::sim::TeachPilot pilot(sim.route());
  std::vector<double> ms;
  Figures f;
  double cpu_ms = 0.0;
  double driven = 0.0;
  const double dt = 0.02;
  for (std::size_t frame = 0; frame < max_frames; ++frame) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const vtr::sim::StepResult r = sim.render();
    cpu_ms += 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    bool done = false;
    // Between frames drive 5 sub-steps; every `skip_metres`, jump ahead along
    // the route so a long route is covered by a short benchmark.
    for (int k = 0; k < 5 && !done; ++k) {
      const vtr::sim::PilotCommand cmd = pilot.command(sim.state(), dt);
      done = cmd.done;
      sim.advance(cmd.v, cmd.omega, dt);
      driven += std::abs(sim.state().v) * dt;
    }
    if (skip_metres > 0 && frame % 20 == 19) {
      const double s = std::min(pilot.progress() + skip_metres, sim.route().length() - 1.0);
      sim.placeAtStart({s, 0.0, 0.0});
      f.metres = s;
    }
    if (done) break;
    if (r.pair.left.empty()) return f;
  }
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  double total = 0.0;
  for (double m : ms) total += m;
  f.frames = ms.size();
  f.cpu_ms = cpu_ms / static_cast<double>(ms.size());
  f.pairs_per_second = 1000.0 * ms.size() / total;
  f.median_ms = sorted[sorted.size() / 2];
  f.p95_ms = sorted[std::min(sorted.size() - 1, sorted.size() * 95 / 100)];
  f.metres = std::max(f.metres, driven);
  return f;
}

void print(const char* label, const Figures& f) {
  std::printf(
      "%-16s %5zu pairs %6.1f pairs/s  median %5.1f ms  p95 %5.1f ms  CPU %5.1f ms/pair  "
      "%5.0f m covered  peak RSS %4.0f MB  (load %s)\n",
      label, f.frames, f.pairs_per_second, f.median_ms, f.p95_ms, f.cpu_ms, f.metres, peakRssMb(),
      loadAverage().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t frames = 300;
  double generated = 2000.0;
  std::string only;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--frames") == 0) frames = std::strtoul(argv[i + 1], nullptr, 10);
    if (std::strcmp(argv[i], "--generated") == 0) generated = std::strtod(argv[i + 1], nullptr);
    if (std::strcmp(argv[i], "--world") == 0) only = argv[i + 1];
  }
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
  std::printf("vtr_bench_sim_render: 640x480 stereo pairs (2 renders + readback each), llvmpipe\n");
  if (!only.empty()) {
    const bool generated_world = only.rfind("generated:", 0) == 0;
    const double length = generated_world ? vtr::sim::parseGeneratedName(only).length : 0.0;
    const std::size_t n = generated_world ? static_cast<std::size_t>(length / 40.0 * 20.0) : frames;
    print(only.c_str(), run(only, std::max(n, frames), generated_world ? 40.0 : 0.0));
    return 0;
  }
  print("paper-route", run("paper-route", frames, 0.0));
  // 2 km route: drive 20 frames, jump 40 m ahead, repeat (covers the whole route).
  const std::size_t long_frames =
      std::max<std::size_t>(frames, static_cast<std::size_t>(generated / 40.0 * 20.0));
  print(("generated:" + std::to_string(static_cast<int>(generated))).c_str(),
        run("generated:" + std::to_string(static_cast<int>(generated)), long_frames, 40.0));
  return 0;
}
