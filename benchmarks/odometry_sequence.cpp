// Sequence benchmark of the stereo front end and visual odometry.
//
// For each dataset: preloads every image (so disk and PNG decoding are not
// timed), runs extraction + odometry, prints accuracy against ground truth
// and the cost per frame by stage (median, p95). Processing runs between
// CALLGRIND_START/STOP_INSTRUMENTATION, so under
//   valgrind --tool=callgrind --instr-atstart=no vtr_bench_odometry_sequence DIR
// the instruction total is the processing alone (scripts/bench_instructions.sh
// divides it by the frame count).
//
// Usage: vtr_bench_odometry_sequence [DATASET_DIR ...]   (default: the shared sequences)
#include <valgrind/callgrind.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "vtr/eval/drift.hpp"
#include "vtr/io/stereo_dataset.hpp"
#include "vtr/odometry/visual_odometry.hpp"
#include "vtr/vision/stereo_extractor.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Stat {
  double median = 0.0, p95 = 0.0;
};

Stat stat(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v[std::min(v.size() - 1, std::size_t(0.95 * v.size()))]};
}

void printStage(const char* name, const std::vector<double>& ms) {
  const Stat s = stat(ms);
  std::printf("  %-18s median %7.2f ms   p95 %7.2f ms\n", name, s.median, s.p95);
}

void benchmark(const std::filesystem::path& dir) {
  const auto dataset = vtr::io::openDataset(dir);
  std::vector<vtr::camera::StereoPair> images;
  for (std::size_t i = 0; i < dataset->size(); ++i) images.push_back(dataset->load(i));
  vtr::vision::StereoExtractor extractor(dataset->rig());
  vtr::odometry::VisualOdometry vo(dataset->rig());
  std::vector<double> detect, stereo, match, ransac, refine, vo_total, total;
  std::vector<vtr::geometry::Transform> poses;
  std::size_t points = 0, inliers = 0, predicted = 0;
  CALLGRIND_START_INSTRUMENTATION;
  for (const auto& im : images) {
    const auto t0 = Clock::now();
    vtr::vision::ExtractionTimes et;
    const auto frame = extractor.extract(im.left, im.right, im.stamp, &et);
    const auto est = vo.process(frame);
    total.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    detect.push_back(et.detect_ms);
    stereo.push_back(et.stereo_ms);
    match.push_back(est.times.match_ms);
    ransac.push_back(est.times.ransac_ms);
    refine.push_back(est.times.refine_ms);
    vo_total.push_back(est.times.total_ms);
    poses.push_back(est.T_o_c);
    points += frame.size();
    inliers += est.inliers;
    predicted += est.status == vtr::odometry::TrackingStatus::kPredicted;
  }
  CALLGRIND_STOP_INSTRUMENTATION;
  const std::size_t n = images.size();
  std::printf(
      "== %s (%s, %dx%d): %zu frames, %.0f stereo points and %.0f inliers per frame, "
      "%zu predicted\n",
      dataset->name().c_str(), dataset->layout().c_str(), dataset->rig().width,
      dataset->rig().height, n, double(points) / n, double(inliers) / n, predicted);
  printStage("detect (ORB)", detect);
  printStage("stereo match", stereo);
  printStage("frame match", match);
  printStage("ransac", ransac);
  printStage("refine", refine);
  printStage("odometry total", vo_total);
  printStage("frame total", total);
  if (const auto gt = dataset->groundTruth()) {
    std::printf("%s", vtr::eval::formatDriftReport(
                          vtr::eval::evaluateDrift(gt->T_w_c, poses, gt->translation_only))
                          .c_str());
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::filesystem::path> dirs;
  for (int i = 1; i < argc; ++i) dirs.emplace_back(argv[i]);
  if (dirs.empty()) {
    const std::filesystem::path shared(VTR_SHARED_DATA_DIR);
    dirs = {shared / "kitti-raw-2011_09_26_drive_0001", shared / "karlsruhe-2010_03_09_drive_0023",
            shared / "euroc-V1_01_easy-micro"};
  }
  try {
    for (const auto& d : dirs) benchmark(d);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vtr_bench_odometry_sequence: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
