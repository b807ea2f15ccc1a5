// Console overhead benchmark: what the browser console costs navigation. The same closed-loop
// repeat of paper-route's first metres runs with and without the console attached to its
// session, two clients reading the live stream (state at 10 Hz, camera JPEG with features at
// 5 Hz) while it runs. The simulator is deterministic (lockstep), so both runs process the
// same frames; the runs alternate (without, with, without, with, ...) so that a machine
// getting busier touches both alike. Navigation per frame is the pass's processing
// (pipeline_ms) plus the runtime's own work with its inline observers (runtime_ms).
//
//   vtr_bench_console_overhead [--length M] [--rounds N]     (defaults 20 m, 2 rounds)
#include <atomic>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "console/console_server.hpp"
#include "vtr/eval/repeat_metrics.hpp"
#include "vtr/passes/sim_passes.hpp"
#include "vtr/sim/world_file.hpp"

// After Eigen: httplib.h brings <resolv.h>, whose macro _res breaks Eigen's headers.
#include <httplib.h>

namespace {

using namespace vtr;

/// Navigation milliseconds of every repeat frame after the start.
class NavigationCost final : public runtime::Observer {
 public:
  void onSnapshot(const runtime::SnapshotPtr& s) override {
    if (!s->frame || !s->repeat || s->repeat->starting) return;
    pipeline.push_back(s->times.pipeline_ms);
    runtime.push_back(s->times.runtime_ms);
  }
  std::vector<double> pipeline, runtime;
};

/// The console on the pass's session and two clients that watch it.
struct Watched {
  std::unique_ptr<console::ConsoleServer> server;
  std::atomic<bool> quit{false};
  std::atomic<long> events{0}, bytes{0};
  std::vector<std::thread> clients;
  ~Watched() {
    quit = true;
    for (auto& c : clients) c.join();
    server.reset();
  }
};

std::shared_ptr<void> attachConsole(session::Session& session, sources::SimRobot& robot) {
  auto w = std::make_shared<Watched>();
  console::ConsoleContext context;
  context.session = &session;
  context.robot = &robot;
  context.world = "paper-route";
  console::ConsoleOptions options;
  options.port = 0;
  w->server =
      std::make_unique<console::ConsoleServer>(context, std::vector<io::StampedPose>{}, options);
  const int port = w->server->start();
  for (int k = 0; k < 2; ++k)
    w->clients.emplace_back([w = w.get(), port] {
      httplib::Client c("127.0.0.1", port);
      c.Get("/api/stream", [w](const char* data, std::size_t size) {
        w->bytes += static_cast<long>(size);
        for (std::size_t i = 0; i + 1 < size; ++i)
          w->events += data[i] == '\n' && data[i + 1] == '\n';
        return !w->quit.load();
      });
    });
  return w;
}

struct Run {
  bool console = false;
  double pipeline_median = 0, navigation_median = 0, navigation_mean = 0;
  std::size_t frames = 0;
  double lateral_rms = 0;
};

Run repeatOnce(const sim::WorldSpec& world, const passes::SimTeachResult& teach,
               const std::filesystem::path& map, bool with_console) {
  passes::SimRepeatOptions o;
  o.name = with_console ? "with console" : "without";
  o.map = map;
  o.progress = false;
  o.config.repeat.experiences.record = false;  // every run on the same map
  if (with_console) o.attach = attachConsole;
  auto cost = std::make_shared<NavigationCost>();
  const observers::RepeatResult r = passes::repeatInSim(world, teach.gt, o, {cost});
  Run run;
  run.console = with_console;
  std::vector<double> navigation;
  for (std::size_t i = 0; i < cost->pipeline.size(); ++i)
    navigation.push_back(cost->pipeline[i] + cost->runtime[i]);
  run.frames = navigation.size();
  run.pipeline_median = eval::quantile(cost->pipeline, 0.5);
  run.navigation_median = eval::quantile(navigation, 0.5);
  double sum = 0;
  for (double x : navigation) sum += x;
  run.navigation_mean = navigation.empty() ? 0 : sum / double(navigation.size());
  run.lateral_rms = r.summary.lateral.rms;
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  double length = 20.0;
  int rounds = 2;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--length")) length = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--rounds")) rounds = std::atoi(argv[i + 1]);
  }
  const auto dir = std::filesystem::temp_directory_path() / "vtr_bench_console";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const sim::WorldSpec world = sim::loadWorld("paper-route");
  passes::SimTeachOptions teach_options;
  teach_options.max_length_m = length;
  teach_options.progress = false;
  const passes::SimTeachResult teach =
      passes::teachInSim(world, dir / "bench.vtrmap", teach_options);
  std::printf("console overhead: paper-route, first %.0f m, %d rounds of (without, with)\n", length,
              rounds);
  std::vector<double> without, with;
  for (int k = 0; k < rounds; ++k)
    for (bool console : {false, true}) {
      const Run r = repeatOnce(world, teach, dir / "bench.vtrmap", console);
      std::printf(
          "  %-14s %4zu frames  navigation median %6.2f ms (pass %6.2f), mean %6.2f ms, "
          "lateral RMS %.3f m\n",
          console ? "with console" : "without", r.frames, r.navigation_median, r.pipeline_median,
          r.navigation_mean, r.lateral_rms);
      (console ? with : without).push_back(r.navigation_median);
    }
  const double a = eval::quantile(without, 0.5), b = eval::quantile(with, 0.5);
  std::printf(
      "navigation ms per frame: %.2f without, %.2f with the console and 2 clients: "
      "ratio %.3f (bar: at most 1.05)\n",
      a, b, b / a);
  std::filesystem::remove_all(dir);
  return 0;
}
