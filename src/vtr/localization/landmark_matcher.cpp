#include "vtr/localization/landmark_matcher.hpp"

#include <cmath>
#include <limits>

#include "vtr/localization/feature_grid.hpp"
#include "vtr/vision/hamming.hpp"

namespace vtr::localization {
namespace {

struct Best {
  int best = std::numeric_limits<int>::max();
  int second = std::numeric_limits<int>::max();
  int index = -1;
  void offer(int distance, int i) {
    if (distance < best) {
      second = best;
      best = distance;
      index = i;
    } else if (distance < second) {
      second = distance;
    }
  }
  bool unique(double ratio) const {
    return second == std::numeric_limits<int>::max() || best < ratio * second;
  }
};

struct Candidate {
  int landmark;
  camera::StereoObservation predicted;
};

std::vector<Candidate> predictCandidates(const camera::StereoRig& rig, const map::Submap& submap,
                                         const geometry::Transform& T_c_m,
                                         const LandmarkMatchConfig& cfg) {
  std::vector<Candidate> out;
  out.reserve(submap.landmarkCount());
  const double margin = cfg.search_radius_px;
  const Eigen::Matrix3f C = T_c_m.linear().cast<float>();
  const Eigen::Vector3f r = T_c_m.translation().cast<float>();
  for (int j = 0; j < static_cast<int>(submap.landmarkCount()); ++j) {
    const Eigen::Vector3f p_c = C * submap.landmarks_m.col(j) + r;
    if (!(p_c.z() >= cfg.min_depth_m) || p_c.z() > cfg.max_depth_m) continue;
    const camera::StereoObservation o = camera::project(rig, p_c.cast<double>());
    if (o.u < -margin || o.v < -margin || o.u > rig.width + margin || o.v > rig.height + margin)
      continue;
    out.push_back({j, o});
  }
  return out;
}

void keepEvenlySpread(std::vector<Candidate>& candidates, int max_candidates) {
  const std::size_t n = candidates.size(), cap = static_cast<std::size_t>(max_candidates);
  if (max_candidates <= 0 || n <= cap) return;
  for (std::size_t k = 0; k < cap; ++k) candidates[k] = candidates[k * n / cap];
  candidates.resize(cap);
}

}  // namespace

LandmarkMatches matchLandmarks(const camera::StereoRig& rig, const map::Submap& submap,
                               const vision::StereoFrame& frame,
                               const geometry::Transform& T_c_m_prior,
                               const LandmarkMatchConfig& cfg) {
  LandmarkMatches result;
  std::vector<Candidate> candidates = predictCandidates(rig, submap, T_c_m_prior, cfg);
  result.candidates = static_cast<int>(candidates.size());
  keepEvenlySpread(candidates, cfg.max_candidates);
  if (candidates.empty() || frame.size() == 0) return result;
  // Cells of half the radius: the cells scanned cover at most (2.5 r)^2, not (3 r)^2.
  const FeatureGrid grid(frame, rig.width, rig.height, 0.5 * cfg.search_radius_px);
  const int bytes = frame.descriptors.cols;
  std::vector<Best> for_candidate(candidates.size()), for_feature(frame.size());
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const camera::StereoObservation& pred = candidates[k].predicted;
    const std::uint8_t* d_m = submap.descriptors.ptr<std::uint8_t>(candidates[k].landmark);
    const double gate = cfg.disparity_gate_px + cfg.disparity_gate_ratio * pred.d;
    const float d_lo = static_cast<float>(pred.d - gate), d_hi = static_cast<float>(pred.d + gate);
    grid.forEachWithin(pred.u, pred.v, cfg.search_radius_px, [&](const FeatureGrid::Entry& e) {
      if (e.d < d_lo || e.d > d_hi) return;
      const int i = e.index;
      const int d = vision::hammingDistance(d_m, frame.descriptors.ptr<std::uint8_t>(i), bytes);
      if (d > cfg.max_distance) return;
      for_candidate[k].offer(d, i);
      for_feature[static_cast<std::size_t>(i)].offer(d, static_cast<int>(k));
    });
  }
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const Best& b = for_candidate[k];
    if (b.index < 0 || !b.unique(cfg.ratio)) continue;
    if (for_feature[static_cast<std::size_t>(b.index)].index != static_cast<int>(k)) continue;
    const int j = candidates[k].landmark;
    const vision::StereoFeature& f = frame.features[static_cast<std::size_t>(b.index)];
    result.correspondences.push_back({j, b.index, submap.landmarks_m.col(j).cast<double>(),
                                      candidates[k].predicted, f.p_c, f.obs});
  }
  return result;
}

}  // namespace vtr::localization
