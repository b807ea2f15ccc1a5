#include "vtr/eval/drift.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "vtr/eval/alignment.hpp"

namespace vtr::eval {
namespace {

using geometry::Transform;
using geometry::Vec3;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
/// Summed path distances carry rounding: a segment within this of L counts as L.
constexpr double kDistanceTolerance = 1e-9;

struct Paired {
  std::vector<Transform> gt, est;
  std::vector<double> distance;                            // cumulative ground-truth path distance
  Eigen::Matrix3d R_gt_est = Eigen::Matrix3d::Identity();  // alignment rotation
  Transform T_gt_est = Transform::Identity();              // alignment
};

Paired pairFrames(const std::vector<std::optional<Transform>>& gt,
                  const std::vector<std::optional<Transform>>& est) {
  Paired p;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    if (!gt[i] || !est[i]) continue;
    p.gt.push_back(*gt[i]);
    p.est.push_back(*est[i]);
    const double step =
        p.distance.empty()
            ? 0.0
            : (p.gt.back().translation() - p.gt[p.gt.size() - 2].translation()).norm();
    p.distance.push_back(p.distance.empty() ? 0.0 : p.distance.back() + step);
  }
  return p;
}

void align(Paired& p) {
  std::vector<Vec3> a, b;
  for (std::size_t i = 0; i < p.gt.size(); ++i) {
    a.push_back(p.gt[i].translation());
    b.push_back(p.est[i].translation());
  }
  p.T_gt_est = alignRigid(a, b);
  p.R_gt_est = p.T_gt_est.linear();
}

std::optional<std::size_t> segmentEnd(const Paired& p, std::size_t i, double length) {
  for (std::size_t j = i + 1; j < p.distance.size(); ++j) {
    if (p.distance[j] - p.distance[i] >= length - kDistanceTolerance) return j;
  }
  return std::nullopt;
}

SegmentError segmentErrors(const Paired& p, double length, std::size_t step, bool trans_only) {
  SegmentError s;
  s.length_m = length;
  double t_sum = 0.0, r_sum = 0.0;
  for (std::size_t i = 0; i < p.gt.size(); i += step) {
    const auto j = segmentEnd(p, i, length);
    if (!j) break;
    ++s.count;
    if (trans_only) {
      const Vec3 dg = p.gt[*j].translation() - p.gt[i].translation();
      const Vec3 de = p.R_gt_est * (p.est[*j].translation() - p.est[i].translation());
      t_sum += (dg - de).norm() / length;
      continue;
    }
    const Transform E = (p.gt[i].inverse() * p.gt[*j]).inverse() * (p.est[i].inverse() * p.est[*j]);
    t_sum += E.translation().norm() / length;
    r_sum += geometry::rotationAngle(E) / length;
  }
  if (s.count > 0) {
    const double n = static_cast<double>(s.count);
    s.translation_percent = 100.0 * t_sum / n;
    if (!trans_only) s.rotation_deg_per_m = kRadToDeg * r_sum / n;
  }
  return s;
}

double finalError(const Paired& p, bool trans_only) {
  const std::size_t last = p.gt.size() - 1;
  if (trans_only) {
    const Vec3 end =
        p.gt[0].translation() + p.R_gt_est * (p.est[last].translation() - p.est[0].translation());
    return (end - p.gt[last].translation()).norm();
  }
  const Transform T_align = p.gt[0] * p.est[0].inverse();
  return ((T_align * p.est[last]).translation() - p.gt[last].translation()).norm();
}

void fillMeans(DriftReport& r) {
  double t = 0.0, rot = 0.0;
  std::size_t n = 0;
  for (const SegmentError& s : r.segments) {
    if (s.count == 0) continue;
    t += s.translation_percent;
    rot += s.rotation_deg_per_m.value_or(0.0);
    ++n;
  }
  if (n == 0) return;
  r.mean_translation_percent = t / static_cast<double>(n);
  if (!r.translation_only) r.mean_rotation_deg_per_m = rot / static_cast<double>(n);
}

}  // namespace

std::size_t pairedFrameCount(const std::vector<std::optional<Transform>>& T_w_c_gt,
                             const std::vector<std::optional<Transform>>& T_o_c_est) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < std::min(T_w_c_gt.size(), T_o_c_est.size()); ++i)
    if (T_w_c_gt[i] && T_o_c_est[i]) ++n;
  return n;
}

DriftReport evaluateDrift(const std::vector<std::optional<Transform>>& T_w_c_gt,
                          const std::vector<std::optional<Transform>>& T_o_c_est,
                          bool translation_only, const DriftConfig& config) {
  if (T_w_c_gt.size() != T_o_c_est.size()) {
    throw std::invalid_argument("evaluateDrift: " + std::to_string(T_o_c_est.size()) +
                                " estimated poses for " + std::to_string(T_w_c_gt.size()) +
                                " ground-truth frames");
  }
  for (double length : config.segment_lengths)
    if (!(length > 0.0 && std::isfinite(length)))
      throw std::invalid_argument("evaluateDrift: segment lengths must be > 0 m, got " +
                                  std::to_string(length));
  Paired p = pairFrames(T_w_c_gt, T_o_c_est);
  if (p.gt.size() < kMinDriftFrames) {
    throw std::invalid_argument("evaluateDrift: fewer than " + std::to_string(kMinDriftFrames) +
                                " frames have both an estimate and ground truth");
  }
  align(p);
  DriftReport r;
  r.frames = T_o_c_est.size();
  r.frames_used = p.gt.size();
  r.translation_only = translation_only;
  r.path_length_m = p.distance.back();
  const std::size_t step = std::max<std::size_t>(1, config.start_step);
  for (double length : config.segment_lengths) {
    r.segments.push_back(segmentErrors(p, length, step, translation_only));
  }
  fillMeans(r);
  r.final_error_m = finalError(p, translation_only);
  r.final_error_percent = r.path_length_m > 0 ? 100.0 * r.final_error_m / r.path_length_m : 0.0;
  std::vector<Vec3> a, b;
  for (std::size_t i = 0; i < p.gt.size(); ++i) {
    a.push_back(p.gt[i].translation());
    b.push_back(p.est[i].translation());
  }
  r.ate_rmse_m = alignedRmse(a, b, p.T_gt_est);
  return r;
}

DriftReport evaluateDrift(const std::vector<std::optional<Transform>>& T_w_c_gt,
                          const std::vector<Transform>& T_o_c_est, bool translation_only,
                          const DriftConfig& config) {
  std::vector<std::optional<Transform>> est(T_o_c_est.begin(), T_o_c_est.end());
  return evaluateDrift(T_w_c_gt, est, translation_only, config);
}

}  // namespace vtr::eval
