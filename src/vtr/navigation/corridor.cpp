#include "vtr/navigation/corridor.hpp"

#include <algorithm>
#include <stdexcept>

namespace vtr::navigation {

Corridor::Corridor(std::vector<CorridorPose> poses) : poses_(std::move(poses)) {
  for (std::size_t k = 1; k < poses_.size(); ++k)
    if (poses_[k].route_s < poses_[k - 1].route_s)
      throw std::invalid_argument("Corridor: poses must be in order along the route");
  T_v_m_.reserve(poses_.size());
  for (const CorridorPose& p : poses_) T_v_m_.push_back(p.T_m_v.inverse());
}

std::optional<CorridorPlace> Corridor::locate(const geometry::Vec3& p_m) const {
  if (poses_.empty()) return std::nullopt;
  std::size_t best = 0;
  double best_d2 = 1e300;
  for (std::size_t k = 0; k < poses_.size(); ++k) {
    const double d2 = (poses_[k].T_m_v.translation() - p_m).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = k;
    }
  }
  const geometry::Vec3 p_v = T_v_m_[best] * p_m;
  // Beyond an end pose by more than the spacing of poses: not in the corridor.
  if ((best == 0 && p_v.x() < -0.25) || (best + 1 == poses_.size() && p_v.x() > 0.25))
    return std::nullopt;
  return CorridorPlace{poses_[best].route_s + p_v.x(), p_v.y(), p_v.z()};
}

geometry::Vec3 Corridor::pointAt(const CorridorPlace& place) const {
  const auto it = std::lower_bound(poses_.begin(), poses_.end(), place.route_s,
                                   [](const CorridorPose& p, double s) { return p.route_s < s; });
  std::size_t k = static_cast<std::size_t>(it - poses_.begin());
  if (k == poses_.size() ||
      (k > 0 && place.route_s - poses_[k - 1].route_s < poses_[k].route_s - place.route_s))
    k = k == 0 ? 0 : k - 1;
  const CorridorPose& p = poses_[k];
  return p.T_m_v * geometry::Vec3(place.route_s - p.route_s, place.lateral, place.height);
}

}  // namespace vtr::navigation
