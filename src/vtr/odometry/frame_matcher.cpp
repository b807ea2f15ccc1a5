#include "vtr/odometry/frame_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vtr/vision/hamming.hpp"

namespace vtr::odometry {
namespace {

// Current features binned in square cells of the search radius.
bool inSubset(const vision::StereoFeature& f, FeatureSubset subset) {
  return subset == FeatureSubset::kAll || f.fill == (subset == FeatureSubset::kFill);
}

class FeatureGrid {
 public:
  FeatureGrid(const vision::StereoFrame& frame, int width, int height, double cell,
              FeatureSubset subset)
      : cell_(cell),
        cols_(std::max(1, int(std::ceil(width / cell)))),
        rows_(std::max(1, int(std::ceil(height / cell)))),
        bins_(cols_ * rows_) {
    for (std::size_t i = 0; i < frame.features.size(); ++i) {
      if (!inSubset(frame.features[i], subset)) continue;
      const auto& o = frame.features[i].obs;
      bins_[index(col(o.u), row(o.v))].push_back(static_cast<int>(i));
    }
  }

  template <typename F>
  void forEachNear(double u, double v, F&& f) const {
    const int c0 = col(u - cell_), c1 = col(u + cell_);
    const int r0 = row(v - cell_), r1 = row(v + cell_);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        for (int i : bins_[index(c, r)]) f(i);
  }

 private:
  int col(double u) const { return std::clamp(int(u / cell_), 0, cols_ - 1); }
  int row(double v) const { return std::clamp(int(v / cell_), 0, rows_ - 1); }
  int index(int c, int r) const { return r * cols_ + c; }
  double cell_;
  int cols_, rows_;
  std::vector<std::vector<int>> bins_;
};

struct Best {
  int best = std::numeric_limits<int>::max();
  int second = std::numeric_limits<int>::max();
  int index = -1;
  void offer(int d, int i) {
    if (d < best) {
      second = best;
      best = d;
      index = i;
    } else if (d < second) {
      second = d;
    }
  }
};

}  // namespace

std::vector<Correspondence> matchFrames(const camera::StereoRig& rig,
                                        const vision::StereoFrame& ref,
                                        const vision::StereoFrame& cur,
                                        const geometry::Transform& T_c_r,
                                        const FrameMatchConfig& cfg) {
  const double radius = cfg.search_radius_px;
  const FeatureGrid grid(cur, rig.width, rig.height, radius, cfg.subset);
  const int bytes = cur.descriptors.cols;
  std::vector<Best> for_ref(ref.size()), for_cur(cur.size());
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const vision::StereoFeature& f = ref.features[i];
    if (!inSubset(f, cfg.subset) || f.p_c.z() > cfg.max_depth_m) continue;
    const geometry::Vec3 p_c = T_c_r * f.p_c;
    if (p_c.z() < 0.1) continue;
    const camera::StereoObservation pred = camera::project(rig, p_c);
    if (pred.u < -radius || pred.v < -radius || pred.u > rig.width + radius ||
        pred.v > rig.height + radius)
      continue;
    const double disparity_gate = 2.0 + 0.5 * radius;
    const std::uint8_t* di = ref.descriptors.ptr<std::uint8_t>(int(i));
    grid.forEachNear(pred.u, pred.v, [&](int j) {
      const auto& o = cur.features[j].obs;
      const double du = o.u - pred.u, dv = o.v - pred.v;
      if (du * du + dv * dv > radius * radius) return;
      if (std::abs(o.d - pred.d) > disparity_gate) return;
      const int d = vision::hammingDistance(di, cur.descriptors.ptr<std::uint8_t>(j), bytes);
      for_ref[i].offer(d, j);
      for_cur[j].offer(d, int(i));
    });
  }
  std::vector<Correspondence> out;
  out.reserve(ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const Best& b = for_ref[i];
    if (b.index < 0 || b.best > cfg.max_distance) continue;
    if (b.second != std::numeric_limits<int>::max() && b.best > cfg.ratio * b.second) continue;
    if (for_cur[b.index].index != int(i)) continue;
    const auto& fr = ref.features[i];
    const auto& fc = cur.features[b.index];
    out.push_back({int(i), b.index, fr.p_c, fr.obs, fc.p_c, fc.obs});
  }
  return out;
}

int refineCorrespondences(const camera::StereoRig& rig, const cv::Mat& ref_image,
                          const cv::Mat& cur_image, const SubpixelTracker& tracker,
                          std::vector<Correspondence>& cs) {
  if (ref_image.empty() || cur_image.empty()) return 0;
  int refined = 0;
  for (Correspondence& c : cs) {
    const auto p = tracker.track(ref_image, int(std::lround(c.obs_r.u)),
                                 int(std::lround(c.obs_r.v)), cur_image, {c.obs_c.u, c.obs_c.v});
    if (!p) continue;
    c.obs_c.u = p->x;
    c.obs_c.v = p->y;
    c.p_c = camera::triangulate(rig, c.obs_c);
    ++refined;
  }
  return refined;
}

}  // namespace vtr::odometry
