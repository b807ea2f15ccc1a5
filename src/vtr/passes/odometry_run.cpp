#include "vtr/passes/odometry_run.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "vtr/eval/drift.hpp"
#include "vtr/observers/progress_line.hpp"
#include "vtr/odometry/visual_odometry.hpp"
#include "vtr/vision/stereo_extractor.hpp"

namespace vtr::passes {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

OdometryRun runOdometry(const io::StereoDataset& dataset, std::size_t max_frames,
                        bool show_progress, const navigation::FrontEndConfig& config) {
  const std::size_t n = max_frames > 0 ? std::min(max_frames, dataset.size()) : dataset.size();
  vision::StereoExtractor extractor(dataset.rig(), config.extractor);
  odometry::VisualOdometry vo(dataset.rig(), config.odometry);
  observers::ProgressLine progress("odometry", n);
  OdometryRun run;
  for (std::size_t i = 0; i < n; ++i) {
    const camera::StereoPair images = dataset.load(i);
    vision::ExtractionTimes times;
    const vision::StereoFrame frame =
        extractor.extract(images.left, images.right, images.stamp, &times);
    odometry::FrameEstimate est = vo.process(frame);
    run.poses.push_back({images.stamp, est.T_o_c});
    run.detect_ms.push_back(times.detect_ms);
    run.stereo_ms.push_back(times.stereo_ms);
    run.odometry_ms.push_back(est.times.total_ms);
    if (est.status == odometry::TrackingStatus::kPredicted) ++run.predicted;
    if (show_progress) {
      std::ostringstream extra;
      extra << frame.size() << " stereo points, " << est.inliers << " inliers";
      if (!est.failure_reason.empty()) extra << " (" << est.failure_reason << ")";
      progress.update(i + 1, extra.str());
    }
    run.estimates.push_back(std::move(est));
  }
  return run;
}

std::string formatOdometrySummary(const io::StereoDataset& dataset, const OdometryRun& run) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(2);
  os << "dataset " << dataset.name() << " (" << dataset.layout() << "): " << run.poses.size()
     << " frames, " << run.predicted << " predicted through\n";
  os << "ms per frame (median): detect " << median(run.detect_ms) << ", stereo "
     << median(run.stereo_ms) << ", odometry " << median(run.odometry_ms) << "\n";
  const auto gt = dataset.groundTruth();
  if (!gt) {
    os << "no ground truth: accuracy not evaluated\n";
    return os.str();
  }
  std::vector<std::optional<geometry::Transform>> est;
  for (const auto& p : run.poses) est.push_back(p.T);
  std::vector<std::optional<geometry::Transform>> gt_used(gt->T_w_c.begin(),
                                                          gt->T_w_c.begin() + est.size());
  const std::size_t paired = eval::pairedFrameCount(gt_used, est);
  if (paired < eval::kMinDriftFrames) {
    os << eval::formatTooFewFramesNote(paired);
    return os.str();
  }
  os << eval::formatDriftReport(eval::evaluateDrift(gt_used, est, gt->translation_only));
  return os.str();
}

}  // namespace vtr::passes
