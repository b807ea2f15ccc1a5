#include "vtr/calibration/rig_check.hpp"

#include <algorithm>
#include <cmath>

#include "vtr/vision/stereo_extractor.hpp"

namespace vtr::calibration {
namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k =
      static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

/// Least-squares slope of dy against the column.
double slope(const std::vector<double>& u, const std::vector<double>& dy) {
  if (u.size() < 2) return 0.0;
  double mu = 0.0, md = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    mu += u[i];
    md += dy[i];
  }
  mu /= static_cast<double>(u.size());
  md /= static_cast<double>(u.size());
  double suu = 0.0, sud = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    suu += (u[i] - mu) * (u[i] - mu);
    sud += (u[i] - mu) * (dy[i] - md);
  }
  return suu > 0.0 ? sud / suu : 0.0;
}

std::vector<std::size_t> spreadIndices(std::size_t size, std::size_t count) {
  std::vector<std::size_t> out;
  const std::size_t n = std::min(size, std::max<std::size_t>(count, 1));
  for (std::size_t i = 0; i < n; ++i) out.push_back(n == 1 ? 0 : i * (size - 1) / (n - 1));
  return out;
}

}  // namespace

RigCheckReport checkRig(const io::StereoDataset& dataset, const RigCheckConfig& config) {
  RigCheckReport r;
  r.dataset = dataset.name() + " (" + dataset.layout() + ")";
  r.rig = dataset.rig();
  vision::StereoExtractor extractor(r.rig);
  std::vector<double> dy, abs_dy, u, disparities, points;
  for (std::size_t index : spreadIndices(dataset.size(), config.frames)) {
    const camera::StereoPair images = dataset.load(index);
    const vision::StereoFrame frame = extractor.extract(images.left, images.right, images.stamp);
    const std::vector<RowMatch> matches =
        matchAcrossRows(images.left, images.right, config.matching);
    FrameCheck f{index, frame.size(), matches.size(), medianAbsRowOffset(matches)};
    for (const vision::StereoFeature& s : frame.features) disparities.push_back(s.obs.d);
    for (const RowMatch& m : matches) {
      dy.push_back(m.dy());
      abs_dy.push_back(std::abs(m.dy()));
      u.push_back(m.left.x);
    }
    points.push_back(static_cast<double>(f.stereo_points));
    r.frames.push_back(f);
  }
  r.row_matches = dy.size();
  r.median_dy = percentile(dy, 0.5);
  r.median_abs_dy = percentile(abs_dy, 0.5);
  r.p90_abs_dy = percentile(abs_dy, 0.9);
  r.dy_slope = 100.0 * slope(u, dy);
  r.disparity_p5 = percentile(disparities, 0.05);
  r.disparity_median = percentile(disparities, 0.5);
  r.disparity_p95 = percentile(disparities, 0.95);
  r.median_stereo_points = percentile(points, 0.5);
  if (r.disparity_median > 0.0) {
    r.depth_median = r.rig.fb() / r.disparity_median;
    r.depth_precision_median =
        r.depth_median * r.depth_median / r.rig.fb() * config.disparity_sigma;
  }
  judgeRigCheck(&r, config);
  return r;
}

}  // namespace vtr::calibration
