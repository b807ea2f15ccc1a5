#include "vtr/io/trajectory_association.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vtr::io {

namespace {

/// Index of the dataset frame at time t (within half a frame interval), if any.
std::optional<std::size_t> frameAt(const io::StereoDataset& ds, double t) {
  const std::size_t n = ds.size();
  const double half = n > 1 ? 0.5 * (ds.timestamp(n - 1) - ds.timestamp(0)) / double(n - 1) : 0.0;
  std::size_t lo = 0, hi = n;  // first frame with timestamp >= t
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    (ds.timestamp(mid) < t ? lo = mid + 1 : hi = mid);
  }
  for (std::size_t k : {lo, lo - 1}) {
    if (k < n && std::abs(ds.timestamp(k) - t) <= half) return k;
  }
  return std::nullopt;
}

}  // namespace

std::vector<std::optional<geometry::Transform>> associateWithFrames(
    const std::vector<io::StampedPose>& est, const io::StereoDataset& ds,
    io::TrajectoryFormat format, const std::string& file) {
  std::vector<std::optional<geometry::Transform>> out(ds.size());
  if (est.size() == ds.size()) {
    for (std::size_t i = 0; i < est.size(); ++i) out[i] = est[i].T;
    return out;
  }
  std::ostringstream why;
  why << file << ": " << est.size() << " poses but dataset " << ds.name() << " has " << ds.size()
      << " frames";
  if (format == io::TrajectoryFormat::kKitti) throw std::runtime_error(why.str());
  for (const io::StampedPose& p : est) {
    const auto k = frameAt(ds, p.t);
    if (!k) {
      why << ", and pose time " << std::to_string(p.t) << " matches no frame time";
      throw std::runtime_error(why.str());
    }
    out[*k] = p.T;
  }
  return out;
}

}  // namespace vtr::io
