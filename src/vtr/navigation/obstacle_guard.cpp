#include "vtr/navigation/obstacle_guard.hpp"

#include <algorithm>
#include <cmath>

namespace vtr::navigation {

std::string_view toString(ObstacleState state) {
  switch (state) {
    case ObstacleState::kOff:
      return "off";
    case ObstacleState::kClear:
      return "clear";
    case ObstacleState::kSlowing:
      return "slowing";
    case ObstacleState::kStopped:
      return "stopped";
  }
  return "off";
}

std::vector<CorridorPlace> obstaclePoints(const vision::StereoFrame& frame,
                                          const geometry::Transform& T_m_c,
                                          const Corridor& corridor, double vehicle_route_s,
                                          double lateral_error, const ObstacleConfig& c) {
  std::vector<CorridorPlace> out;
  if (corridor.empty()) return out;
  const double near = vehicle_route_s + c.vehicle_front;
  const double far = near + c.look_ahead;
  const double left = std::max(0.0, lateral_error) + c.halfCorridor();
  const double right = std::min(0.0, lateral_error) - c.halfCorridor();
  const double max_depth = c.vehicle_front + c.look_ahead + 2.0;  // camera to the far end
  for (const vision::StereoFeature& f : frame.features) {
    // Cheap test first: in front of the camera, within reach.
    if (!(f.p_c.z() > 0.1 && f.p_c.z() < max_depth && std::abs(f.p_c.x()) < max_depth)) continue;
    const std::optional<CorridorPlace> at = corridor.locate(T_m_c * f.p_c);
    if (!at || at->route_s <= near || at->route_s > far) continue;
    if (at->lateral > left || at->lateral < right) continue;
    if (at->height < c.min_height || at->height > c.max_height) continue;
    out.push_back(*at);
  }
  return out;
}

ObstacleGuard::ObstacleGuard(ObstacleConfig config, camera::StereoRig rig)
    : config_(config), rig_(rig) {}

ObstacleGuard::Key ObstacleGuard::keyOf(const CorridorPlace& p) const {
  return {static_cast<long>(std::floor(p.route_s / config_.cell)),
          static_cast<long>(std::floor(p.lateral / config_.cell))};
}

void ObstacleGuard::observe(const std::vector<CorridorPlace>& points) {
  std::map<Key, std::pair<int, CorridorPlace>> frame;  // points per cell and their sum
  for (const CorridorPlace& p : points) {
    auto& [n, sum] = frame[keyOf(p)];
    ++n;
    sum.route_s += p.route_s;
    sum.lateral += p.lateral;
    sum.height += p.height;
  }
  for (const auto& [key, entry] : frame) {
    const auto& [n, sum] = entry;
    if (n < config_.min_points) continue;
    Cell& cell = cells_[key];
    ++cell.hits;
    cell.empty = -1;  // hit this frame (forget() skips it)
    cell.centre = {sum.route_s / n, sum.lateral / n, sum.height / n};
  }
}

bool ObstacleGuard::inView(const geometry::Vec3& p_m, const geometry::Transform& T_c_m) const {
  const geometry::Vec3 p_c = T_c_m * p_m;
  if (p_c.z() < 0.2) return false;
  const double u = rig_.fx * p_c.x() / p_c.z() + rig_.cx;
  const double v = rig_.fy * p_c.y() / p_c.z() + rig_.cy;
  constexpr double kBorder = 8.0;  // px: features are not found closer to the edge
  return u >= kBorder && u < rig_.width - kBorder && v >= kBorder && v < rig_.height - kBorder;
}

void ObstacleGuard::forget(const Corridor& corridor, const geometry::Transform& T_m_c,
                           double vehicle_route_s) {
  const geometry::Transform T_c_m = T_m_c.inverse();
  for (auto it = cells_.begin(); it != cells_.end();) {
    Cell& cell = it->second;
    if (cell.empty < 0) {  // hit this frame
      cell.empty = 0;
      ++it;
      continue;
    }
    const bool confirmed = cell.hits >= config_.confirm_frames;
    const bool behind =
        cell.centre.route_s < vehicle_route_s + config_.vehicle_front - config_.cell;
    if (!confirmed || behind) {  // hits must come on frames in a row; passed ones are gone
      it = cells_.erase(it);
      continue;
    }
    if (!corridor.empty() && inView(corridor.pointAt(cell.centre), T_c_m)) ++cell.empty;
    if (cell.empty >= config_.clear_frames)
      it = cells_.erase(it);
    else
      ++it;
  }
}

std::optional<double> ObstacleGuard::nearestBlocking(double vehicle_route_s) const {
  std::optional<double> nearest;
  for (const auto& [key, cell] : cells_) {
    if (cell.hits < config_.confirm_frames) continue;
    const double d = key.first * config_.cell - (vehicle_route_s + config_.vehicle_front);
    nearest = nearest ? std::min(*nearest, d) : d;
  }
  if (nearest) *nearest = std::max(0.0, *nearest);
  return nearest;
}

const ObstacleStatus& ObstacleGuard::update(const std::vector<CorridorPlace>& points,
                                            const Corridor& corridor,
                                            const geometry::Transform& T_m_c,
                                            double vehicle_route_s, double stamp) {
  status_.points = static_cast<int>(points.size());
  observe(points);
  forget(corridor, T_m_c, vehicle_route_s);
  status_.distance_m = nearestBlocking(vehicle_route_s);
  status_.timed_out = false;
  if (!status_.distance_m) {
    status_.state = ObstacleState::kClear;
    status_.speed_limit = std::numeric_limits<double>::infinity();
    status_.stopped_s = 0.0;
    stopped_since_.reset();
    return status_;
  }
  const double room = *status_.distance_m - config_.stop_distance;
  status_.speed_limit = std::sqrt(2.0 * config_.decel * std::max(0.0, room));
  constexpr double kStandStill = 0.03;  // m/s: a limit this low is standing before it
  if (status_.speed_limit > kStandStill) {
    status_.state = ObstacleState::kSlowing;
    status_.stopped_s = 0.0;
    stopped_since_.reset();
    return status_;
  }
  status_.speed_limit = 0.0;
  if (!stopped_since_) {
    stopped_since_ = stamp;
    ++status_.stops;
  }
  status_.state = ObstacleState::kStopped;
  status_.stopped_s = stamp - *stopped_since_;
  status_.timed_out = status_.stopped_s >= config_.wait_timeout_s;
  return status_;
}

double ObstacleGuard::limit(double v) const {
  if (status_.state == ObstacleState::kOff) return v;
  return std::clamp(v, -status_.speed_limit, status_.speed_limit);
}

}  // namespace vtr::navigation
