#include "vtr/io/pose_interpolation.hpp"

#include <algorithm>

namespace vtr::io {
namespace {

geometry::Transform blend(const geometry::Transform& a, const geometry::Transform& b, double s) {
  const Eigen::Quaterniond qa(a.linear());
  const Eigen::Quaterniond qb(b.linear());
  const Eigen::Vector3d t = (1.0 - s) * a.translation() + s * b.translation();
  return geometry::makeTransform(qa.slerp(s, qb).toRotationMatrix(), t);
}

}  // namespace

std::vector<std::optional<geometry::Transform>> interpolatePoses(
    const std::vector<StampedPose>& samples, const std::vector<double>& times, double max_gap) {
  std::vector<std::optional<geometry::Transform>> out(times.size());
  if (samples.empty()) return out;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    auto after = std::lower_bound(samples.begin(), samples.end(), t,
                                  [](const StampedPose& p, double x) { return p.t < x; });
    if (after == samples.end()) continue;
    if (after->t == t) {
      out[i] = after->T;
      continue;
    }
    if (after == samples.begin()) continue;
    const auto before = std::prev(after);
    const double dt = after->t - before->t;
    if (dt > max_gap || dt <= 0.0) continue;
    out[i] = blend(before->T, after->T, (t - before->t) / dt);
  }
  return out;
}

}  // namespace vtr::io
