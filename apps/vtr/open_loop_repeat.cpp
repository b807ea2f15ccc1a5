#include "open_loop_repeat.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <vector>

#include "progress.hpp"
#include "vtr/eval/repeat_metrics.hpp"
#include "vtr/io/stereo_dataset.hpp"
#include "vtr/navigation/repeat_pipeline.hpp"

namespace vtr::cli {
namespace {

using geometry::Transform;

/// Ground-truth camera poses of a recording, looked up by timestamp.
class StampedTruth {
 public:
  explicit StampedTruth(const io::StereoDataset& data) {
    const std::optional<io::GroundTruth> gt = data.groundTruth();
    if (!gt || gt->translation_only) return;
    for (std::size_t i = 0; i < data.size() && i < gt->T_w_c.size(); ++i)
      if (gt->T_w_c[i]) poses_.push_back({data.timestamp(i), *gt->T_w_c[i]});
    std::sort(poses_.begin(), poses_.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
  }
  bool empty() const { return poses_.empty(); }
  /// The pose within 1 ms of t, if any.
  std::optional<Transform> at(double t) const {
    auto it = std::lower_bound(poses_.begin(), poses_.end(), t - 1e-3,
                               [](const auto& p, double v) { return p.first < v; });
    if (it == poses_.end() || it->first > t + 1e-3) return std::nullopt;
    return it->second;
  }

 private:
  std::vector<std::pair<double, Transform>> poses_;
};

struct Figures {
  std::size_t frames = 0, localized = 0;
  std::vector<double> error_m, ms;
  std::size_t longest_dropout = 0, dropout = 0;
};

void check(const OpenLoopOptions& o) {
  if (o.every == 0) throw std::invalid_argument("repeat: --every must be >= 1");
  if (!(o.gain > 0.0 && o.gain <= 4.0))
    throw std::invalid_argument("repeat: --gain must be in (0, 4], got " + std::to_string(o.gain));
}

navigation::RepeatConfig openLoopConfig() {
  navigation::RepeatConfig config;
  config.route.max_unlocalized_distance = 1e9;  // open loop: never stop, just localize
  config.route.max_lateral_error = 1e9;
  config.route.max_heading_error = 1e9;
  config.max_start_distance_m = 1e9;
  return config;
}

void scale(io::StereoImages& images, double gain) {
  if (gain == 1.0) return;
  images.left.convertTo(images.left, -1, gain);  // saturating, like a shorter exposure
  images.right.convertTo(images.right, -1, gain);
}

void printSummary(const OpenLoopOptions& o, const Figures& f, std::size_t handoffs,
                  bool have_truth) {
  const double pct = f.frames ? 100.0 * double(f.localized) / double(f.frames) : 0.0;
  std::printf(
      "open loop: %zu frames (first %zu, every %zu, gain %.2f), %.1f%% localized, "
      "longest dropout %zu frames, median %.1f ms per frame, %zu handoffs\n",
      f.frames, o.first, o.every, o.gain, pct, f.longest_dropout, eval::quantile(f.ms, 0.5),
      handoffs);
  if (have_truth && !f.error_m.empty())
    std::printf(
        "localization error vs ground truth (submap frame), m: median %.3f, p95 %.3f, "
        "max %.3f over %zu localized frames\n",
        eval::quantile(f.error_m, 0.5), eval::quantile(f.error_m, 0.95),
        eval::quantile(f.error_m, 1.0), f.error_m.size());
  else
    std::printf("localization error: not measured (%s)\n",
                have_truth ? "no teach ground truth at the submaps' timestamps"
                           : "no 6-DoF ground truth in both recordings");
  if (!o.summary.empty()) {
    std::ofstream out(o.summary);
    out << "{\"frames\": " << f.frames << ", \"localized_pct\": " << pct
        << ", \"longest_dropout_frames\": " << f.longest_dropout
        << ", \"median_ms\": " << eval::quantile(f.ms, 0.5);
    if (!f.error_m.empty())
      out << ", \"error_median_m\": " << eval::quantile(f.error_m, 0.5)
          << ", \"error_p95_m\": " << eval::quantile(f.error_m, 0.95)
          << ", \"error_max_m\": " << eval::quantile(f.error_m, 1.0);
    out << "}\n";
    if (!out) throw std::runtime_error("cannot write summary " + o.summary);
  }
}

}  // namespace

void repeatOpenLoop(const OpenLoopOptions& o) {
  check(o);
  const auto data = io::openDataset(o.dataset);
  const auto teach_data = o.teach_dataset.empty() || o.teach_dataset == o.dataset
                              ? nullptr
                              : io::openDataset(o.teach_dataset);
  const StampedTruth repeat_truth(*data);
  const StampedTruth teach_truth(teach_data ? *teach_data : *data);
  const bool have_truth = !repeat_truth.empty() && !teach_truth.empty();
  navigation::RepeatPipeline repeat(
      o.map, data->rig(), o.reverse ? control::Direction::kReverse : control::Direction::kForward,
      openLoopConfig());
  const Transform T_c_v = repeat.metadata().T_v_c.inverse();
  std::ofstream log(o.log);
  if (!log) throw std::runtime_error("cannot write log " + o.log);
  log << "frame,dataset_index,t,submap,localized,matches,inliers,quality,x_m,y_m,z_m,error_m,"
         "total_ms,reason\n";
  const std::size_t n =
      o.first < data->size() ? (data->size() - o.first + o.every - 1) / o.every : 0;
  Progress progress("localize", std::max<std::size_t>(n, 1));
  Figures f;
  std::optional<double> last_t;
  for (std::size_t i = o.first; i < data->size(); i += o.every) {
    io::StereoImages images = data->load(i);
    scale(images, o.gain);
    const double dt = last_t ? images.timestamp - *last_t : 0.1;
    last_t = images.timestamp;
    const navigation::RepeatFrame r =
        repeat.processImages(images.left, images.right, images.timestamp, dt);
    ++f.frames;
    f.ms.push_back(r.times.total_ms);
    f.localized += r.localized ? 1 : 0;
    f.dropout = r.localized ? 0 : f.dropout + 1;
    f.longest_dropout = std::max(f.longest_dropout, f.dropout);
    const Transform T_m_c = r.T_m_v * T_c_v.inverse();
    std::optional<double> error;
    if (have_truth && r.localized) {
      const auto submap = repeat.currentSubmap();
      const auto T_w_m = teach_truth.at(submap->reference.front().timestamp);
      const auto T_w_c = repeat_truth.at(images.timestamp);
      if (T_w_m && T_w_c)
        error = ((T_w_m->inverse() * *T_w_c).translation() - T_m_c.translation()).norm();
    }
    if (error) f.error_m.push_back(*error);
    char line[512];
    std::snprintf(line, sizeof line, "%zu,%zu,%.6f,%lld,%d,%d,%d,%.3f,%.4f,%.4f,%.4f,",
                  f.frames - 1, i, images.timestamp, static_cast<long long>(r.submap.value),
                  r.localized ? 1 : 0, r.matches, r.inliers, r.quality, T_m_c.translation().x(),
                  T_m_c.translation().y(), T_m_c.translation().z());
    log << line << (error ? std::to_string(*error) : "") << "," << r.times.total_ms << ",\""
        << r.localization_reason << "\"\n";
    progress.update(f.frames, "submap " + std::to_string(r.submap.value) +
                                  (r.localized ? " localized" : " VO only"));
  }
  printSummary(o, f, repeat.handoffs(), have_truth);
  std::cout << "log: " << o.log << "\n";
}

}  // namespace vtr::cli
