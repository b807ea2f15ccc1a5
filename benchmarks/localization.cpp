// Localization benchmark: milliseconds per SubmapLocalizer::localize() call.
//  * synthetic: a 640x480 rig, a submap of 2000 / 4000 landmarks, frames that
//    see most of them plus 1000 features that are not in the map; priors off
//    by 5 cm / 0.5 deg (tracking) and 1 m / 5 deg (relocalizing).
//  * KITTI (when the shared data is there): the open-loop repeat of the odd
//    frames against a map taught from the even ones (1242x375), as recorded
//    and with brightness x0.6, with the localized share and errors.
//
//   vtr_bench_localization [--radius PX] [--max-distance BITS] [--ratio R] [--no-kitti]
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "vtr/localization/testing/kitti_open_loop.hpp"
#include "vtr/localization/testing/synthetic_map.hpp"

namespace {

using namespace vtr;

// CPU time of this thread: robust to other processes loading the machine.
double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}
using namespace vtr::localization::testing;

// The map's frame plus `extra` features from an unrelated scene.
vision::StereoFrame frameWithClutter(const Scene& map_scene, const geometry::Transform& T_m_c,
                                     int extra, unsigned seed) {
  vision::StereoFrame f = observe(map_scene, T_m_c, 0.3, seed);
  flipDescriptorBits(f, 10, seed + 1);
  const vision::StereoFrame clutter = observe(makeScene(extra, seed + 2), T_m_c, 0.3, seed + 3);
  f.features.insert(f.features.end(), clutter.features.begin(), clutter.features.end());
  cv::vconcat(f.descriptors, clutter.descriptors, f.descriptors);
  return f;
}

void syntheticRun(const localization::LocalizationConfig& config, int landmarks,
                  bool relocalizing) {
  const Scene scene = makeScene(landmarks, 17);
  localization::SubmapLocalizer localizer(testRig(), config);
  localizer.setSubmap(submapFromScene(scene));
  std::vector<double> ms, cpu;
  int localized = 0, features = 0, inliers = 0;
  for (int k = 0; k < 100; ++k) {
    const geometry::Transform T_m_c = geometry::makeTransform(
        geometry::expSO3({0.0, 0.01 * (k % 7), 0.0}), {0.02 * (k % 11), 0.0, 0.1 * k});
    const vision::StereoFrame f = frameWithClutter(scene, T_m_c, 1000, 100u + unsigned(k));
    const geometry::Transform prior =
        relocalizing ? offsetPose(T_m_c, 1.0, 5.0) : offsetPose(T_m_c, 0.05, 0.5);
    const double cpu0 = threadCpuMs();
    const localization::LocalizationResult r = localizer.localize(f, prior, relocalizing);
    cpu.push_back(threadCpuMs() - cpu0);
    ms.push_back(r.time_ms);
    localized += r.localized;
    features += int(f.size());
    inliers += r.inliers;
  }
  std::printf(
      "synthetic 640x480, %4d landmarks, %4d features/frame, %-12s: localize ms median %.2f "
      "p95 %.2f max %.2f (thread CPU ms median %.2f p95 %.2f) | localized %d/100, mean "
      "inliers %d\n",
      landmarks, features / 100, relocalizing ? "relocalizing" : "tracking", percentile(ms, 0.5),
      percentile(ms, 0.95), percentile(ms, 1.0), percentile(cpu, 0.5), percentile(cpu, 0.95),
      localized, inliers / 100);
}

void kittiRun(const localization::LocalizationConfig& config) {
  const std::filesystem::path dir =
      std::filesystem::path(VTR_SHARED_DATA_DIR) / "kitti-raw-2011_09_26_drive_0001";
  if (!std::filesystem::exists(dir)) {
    std::printf("KITTI: no shared data at %s, skipped\n", dir.c_str());
    return;
  }
  const auto data = io::openDataset(dir);
  const Submaps submaps = teachEveryOther(*data);
  std::size_t landmarks = 0;
  for (const auto& s : submaps) landmarks += s->landmarkCount();
  std::printf("KITTI %s: %zu submaps from the even frames, %zu landmarks/submap\n",
              data->name().c_str(), submaps.size(),
              landmarks / std::max<std::size_t>(1, submaps.size()));
  const auto gt = data->groundTruth();
  for (const double gain : {1.0, 0.6}) {
    RepeatOptions options;
    options.gain = gain;
    options.config = config;
    const auto frames = repeatOpenLoop(*data, submaps, options);
    std::vector<double> ms, error;
    int localized = 0, inliers = 0;
    for (const RepeatFrame& rf : frames) {
      ms.push_back(rf.result.time_ms);
      localized += rf.result.localized;
      inliers += rf.result.inliers;
      const auto& T_w_c = gt->T_w_c.at(rf.dataset_index);
      const auto& T_w_m =
          gt->T_w_c.at(2 * std::size_t(submaps[rf.submap]->reference.front().frame_index));
      if (rf.result.localized && T_w_c && T_w_m)
        error.push_back(
            ((T_w_m->inverse() * *T_w_c).translation() - rf.result.T_m_c.translation()).norm());
    }
    std::printf(
        "  odd frames, brightness x%.1f: localize ms median %.2f p95 %.2f max %.2f | "
        "localized %d/%zu, mean inliers %zu, error vs submap GT m median %.3f p95 %.3f\n",
        gain, percentile(ms, 0.5), percentile(ms, 0.95), percentile(ms, 1.0), localized,
        frames.size(), inliers / std::max<std::size_t>(1, frames.size()), percentile(error, 0.5),
        percentile(error, 0.95));
  }
}

}  // namespace

int main(int argc, char** argv) {
  localization::LocalizationConfig config;
  bool kitti = true;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--radius" && has_value)
      config.match.search_radius_px = std::stod(argv[++i]);
    else if (arg == "--max-distance" && has_value)
      config.match.max_distance = std::stoi(argv[++i]);
    else if (arg == "--ratio" && has_value)
      config.match.ratio = std::stod(argv[++i]);
    else if (arg == "--no-kitti")
      kitti = false;
    else {
      std::fprintf(stderr,
                   "usage: %s [--radius PX] [--max-distance BITS] [--ratio R] [--no-kitti]\n",
                   argv[0]);
      return 1;
    }
  }
  for (const int landmarks : {2000, 4000})
    for (const bool relocalizing : {false, true}) syntheticRun(config, landmarks, relocalizing);
  if (kitti) kittiRun(config);
  return 0;
}
