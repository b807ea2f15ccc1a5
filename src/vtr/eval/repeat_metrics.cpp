#include "vtr/eval/repeat_metrics.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

namespace vtr::eval {

GroundTrack::GroundTrack(std::vector<Eigen::Vector2d> xy) {
  for (const Eigen::Vector2d& p : xy)
    if (xy_.empty() || (p - xy_.back()).norm() > 1e-6) xy_.push_back(p);
  if (xy_.size() < 2) throw std::invalid_argument("GroundTrack: fewer than 2 distinct points");
  s_.push_back(0.0);
  for (std::size_t i = 1; i < xy_.size(); ++i)
    s_.push_back(s_.back() + (xy_[i] - xy_[i - 1]).norm());
}

GroundTrack::Projection GroundTrack::project(const Eigen::Vector2d& p,
                                             std::optional<std::size_t> hint,
                                             std::size_t window) const {
  const std::size_t n = xy_.size() - 1;
  std::size_t lo = 0, hi = n;
  if (hint) {
    lo = *hint > window ? *hint - window : 0;
    hi = std::min(n, *hint + window + 1);
  }
  Projection best;
  double best_d2 = INFINITY;
  for (std::size_t i = lo; i < hi; ++i) {
    const Eigen::Vector2d a = xy_[i], d = xy_[i + 1] - a;
    const double len2 = d.squaredNorm();
    double t = (p - a).dot(d) / len2;
    if (!(i == 0 && t < 0) && !(i + 1 == n && t > 1)) t = std::clamp(t, 0.0, 1.0);
    const Eigen::Vector2d q = a + t * d;
    const double d2 = (p - q).squaredNorm();
    if (d2 >= best_d2) continue;
    best_d2 = d2;
    const double cross = d.x() * (p - a).y() - d.y() * (p - a).x();
    best = {i, s_[i] + t * std::sqrt(len2), (cross >= 0 ? 1.0 : -1.0) * std::sqrt(d2),
            std::atan2(d.y(), d.x())};
  }
  return best;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = std::clamp(q, 0.0, 1.0) * double(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (pos - double(i)) * (v[i + 1] - v[i]);
}

ErrorStats errorStats(std::vector<double> a) {
  ErrorStats s;
  if (a.empty()) return s;
  double sum2 = 0.0;
  for (double x : a) {
    sum2 += x * x;
    s.max = std::max(s.max, std::abs(x));
  }
  s.rms = std::sqrt(sum2 / double(a.size()));
  for (double& x : a) x = std::abs(x);
  s.p95 = quantile(std::move(a), 0.95);
  return s;
}

namespace {

/// The largest turn about the vehicle's up axis between the estimated and the true attitude
/// on a started, processed frame VO tracked, each submap's frame turned onto the world by the
/// mean rotation R_w_m over its localized frames (the chordal mean: the sum's nearest rotation).
double trackedHeadingErrorMax(const std::vector<RepeatSample>& samples) {
  std::map<std::int64_t, Eigen::Matrix3d> sums;
  for (const RepeatSample& s : samples)
    if (s.processed && s.started && s.localized) {
      auto [it, added] = sums.try_emplace(s.submap, Eigen::Matrix3d::Zero());
      it->second += s.R_w_v * s.R_m_v.transpose();
    }
  std::map<std::int64_t, Eigen::Matrix3d> R_w_m;
  for (const auto& [submap, sum] : sums) {
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
    R_w_m[submap] = svd.matrixU() * d * svd.matrixV().transpose();
  }
  double worst = 0.0;
  for (const RepeatSample& s : samples) {
    if (!s.processed || !s.started || s.vo_predicted || s.vo_lost) continue;
    const auto it = R_w_m.find(s.submap);
    if (it == R_w_m.end()) continue;  // a submap never localized: nothing to compare with
    // The true vehicle's forward axis seen in the estimated vehicle frame.
    const Eigen::Vector3d x = (it->second * s.R_m_v).transpose() * s.R_w_v.col(0);
    worst = std::max(worst, std::abs(std::atan2(x.y(), x.x())));
  }
  return worst;
}

}  // namespace

void summarizeRepeat(const std::vector<RepeatSample>& samples, RepeatSummary& out) {
  std::vector<double> lateral, heading, ms;
  std::size_t localized = 0;
  double localized_m = 0.0, previous = samples.empty() ? 0.0 : samples.front().distance;
  double dropout_start = 0.0;
  bool in_dropout = false;
  out.longest_dropout_m = 0.0;
  out.handoff_waits = 0;
  out.vo_predicted = out.vo_lost = 0;
  out.max_tracked_heading_error_deg = trackedHeadingErrorMax(samples) * 180.0 / std::numbers::pi;
  for (const RepeatSample& s : samples) {
    lateral.push_back(s.lateral_true);
    heading.push_back(s.heading_true * 180.0 / std::numbers::pi);
    if (s.processed) ms.push_back(s.processing_ms);
    if (s.handoff_waited) ++out.handoff_waits;
    if (s.processed) {
      out.vo_predicted += s.vo_predicted;
      out.vo_lost += s.vo_lost;
    }
    const double step = s.distance - previous;
    previous = s.distance;
    if (s.localized) {
      ++localized;
      localized_m += step;
      if (in_dropout)
        out.longest_dropout_m = std::max(out.longest_dropout_m, s.distance - dropout_start);
      in_dropout = false;
      continue;
    }
    if (!in_dropout) dropout_start = s.distance;
    in_dropout = true;
    out.longest_dropout_m = std::max(out.longest_dropout_m, s.distance - dropout_start);
  }
  out.frames = samples.size();
  out.distance_m = samples.empty() ? 0.0 : samples.back().distance;
  out.lateral = errorStats(lateral);
  out.heading_deg = errorStats(heading);
  const double driven = samples.empty() ? 0.0 : samples.back().distance - samples.front().distance;
  if (driven > 0.0)
    out.localized_percent = 100.0 * localized_m / driven;
  else
    out.localized_percent =
        samples.empty() ? 0.0 : 100.0 * double(localized) / double(samples.size());
  out.median_ms = quantile(ms, 0.5);
  out.p95_ms = quantile(ms, 0.95);
}

}  // namespace vtr::eval
