// Peak memory of the repeat pass against route length (issue 5: a 2 km route within 5%
// of a 200 m one, since only one submap is in memory and the next one loading). Teaches
// synthetic routes (map/testing/synthetic_route.hpp) into map stores, then repeats each open
// loop on the same synthetic frames through RepeatPipeline, with the peak RSS (VmHWM)
// reset before each repeat.
//   vtr_bench_repeat_memory [short_m=200] [long_m=2000]
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "vtr/map/testing/synthetic_route.hpp"
#include "vtr/navigation/repeat_pipeline.hpp"
#include "vtr/navigation/teach_pipeline.hpp"

namespace {

using namespace vtr;
const camera::StereoRig kRig{500, 500, 320, 240, 0.24, 640, 480};

long procStatusKb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(std::string(key).size()));
  return -1;
}

void resetPeak() { std::ofstream("/proc/self/clear_refs") << "5"; }

struct Result {
  long peak_kb = 0;
  std::size_t frames = 0, localized = 0, submaps = 0;
  double ms_per_frame = 0;
};

Result run(double length, const std::filesystem::path& store) {
  map::testing::SyntheticRouteConfig c;
  c.length_m = length;
  c.landmark_spacing_m = 0.05;
  const map::testing::SyntheticRoute route(c);
  {
    map::MapMetadata m;
    m.rig = kRig;
    m.T_v_c = c.T_v_c;
    navigation::TeachPipeline teach(store, m, {}, true);
    for (std::size_t k = 0; k < route.frameCount(); ++k) {
      const map::testing::SyntheticFrame f = route.frame(k);
      teach.process(f.frame, f.estimate);
    }
    teach.finish();
  }
  resetPeak();
  Result r;
  navigation::RepeatPipeline repeat(navigation::openRepeatStore(store), kRig,
                                    control::Direction::kForward);
  r.submaps = repeat.route().size();
  geometry::Transform T_o_prev = geometry::Transform::Identity();
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < route.frameCount() && !repeat.finished(); ++k) {
    map::testing::SyntheticFrame f = route.observedFrame(k, kRig);
    f.estimate.T_prev_c = T_o_prev.inverse() * f.estimate.T_o_c;
    T_o_prev = f.estimate.T_o_c;
    r.localized += repeat.process({f.frame, f.estimate}, 0.1).localized;
    ++r.frames;
  }
  r.ms_per_frame =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
      double(std::max<std::size_t>(1, r.frames));
  r.peak_kb = procStatusKb("VmHWM:");
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const double short_m = argc > 1 ? std::stod(argv[1]) : 200.0;
  const double long_m = argc > 2 ? std::stod(argv[2]) : 2000.0;
  const auto dir =
      std::filesystem::temp_directory_path() / ("vtr_bench_repeat_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::printf("route m   submaps   frames  localized %%  ms/frame  peak RSS MB\n");
  long peaks[2] = {0, 0};
  int i = 0;
  for (double length : {short_m, long_m}) {
    const Result r = run(length, dir / ("route_" + std::to_string(int(length)) + ".vtrmap"));
    std::printf("%7.0f  %8zu  %7zu  %11.1f  %8.2f  %11.1f\n", length, r.submaps, r.frames,
                100.0 * double(r.localized) / double(std::max<std::size_t>(1, r.frames)),
                r.ms_per_frame, double(r.peak_kb) / 1024.0);
    peaks[i++] = r.peak_kb;
  }
  std::printf("peak RSS long/short: %.3f (target <= 1.05)\n", double(peaks[1]) / double(peaks[0]));
  std::filesystem::remove_all(dir);
  return 0;
}
