#include "vtr/navigation/obstacle_guard.hpp"

#include <algorithm>
#include <chrono>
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
    case ObstacleState::kDetouring:
      return "detouring";
  }
  return "off";
}

std::vector<CorridorPlace> obstaclePoints(const vision::StereoFrame& frame,
                                          const geometry::Transform& T_m_c,
                                          const Corridor& corridor, double vehicle_route_s,
                                          double lateral_error, const ObstacleConfig& c,
                                          const std::vector<bool>* use) {
  std::vector<CorridorPlace> out;
  if (corridor.empty()) return out;
  const double near = vehicle_route_s + c.vehicle_front;
  const double far = near + c.look_ahead;
  double left = std::max(0.0, lateral_error) + c.halfCorridor();
  double right = std::min(0.0, lateral_error) - c.halfCorridor();
  if (c.detour.enabled) {  // what the detour planner needs to see: its whole corridor
    const double wide = c.detour.max_offset + c.vehicle_half_width + c.detour.clearance + c.cell;
    left = std::max(left, wide);
    right = std::min(right, -wide);
  }
  const double max_depth = c.vehicle_front + c.look_ahead + 2.0;  // camera to the far end
  for (std::size_t i = 0; i < frame.features.size(); ++i) {
    const vision::StereoFeature& f = frame.features[i];
    if (use && !(*use)[i]) continue;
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
    : config_(config), rig_(rig), planner_(config) {}

ObstacleGuard::Key ObstacleGuard::keyOf(const CorridorPlace& p) const {
  return {static_cast<long>(std::floor(p.route_s / config_.cell)),
          static_cast<long>(std::floor(p.lateral / config_.cell))};
}

void ObstacleGuard::observe(const std::vector<CorridorPlace>& points) {
  struct Hit {
    int n = 0;
    CorridorPlace sum;
    ObstacleCell extent{1e300, -1e300, 1e300, -1e300};
  };
  std::map<Key, Hit> frame;  // points per cell, their sum and extent
  for (const CorridorPlace& p : points) {
    Hit& h = frame[keyOf(p)];
    ++h.n;
    h.sum.route_s += p.route_s;
    h.sum.lateral += p.lateral;
    h.sum.height += p.height;
    h.extent.s_min = std::min(h.extent.s_min, p.route_s);
    h.extent.s_max = std::max(h.extent.s_max, p.route_s);
    h.extent.lat_min = std::min(h.extent.lat_min, p.lateral);
    h.extent.lat_max = std::max(h.extent.lat_max, p.lateral);
  }
  const auto widen = [](ObstacleCell& e, const ObstacleCell& by) {
    e.s_min = std::min(e.s_min, by.s_min);
    e.s_max = std::max(e.s_max, by.s_max);
    e.lat_min = std::min(e.lat_min, by.lat_min);
    e.lat_max = std::max(e.lat_max, by.lat_max);
  };
  for (const auto& [key, h] : frame) {
    if (h.n < config_.min_points) continue;
    Cell& cell = cells_[key];
    if (cell.hits == 0) cell.extent = h.extent;
    widen(cell.extent, h.extent);  // all it was seen to hold
    ++cell.hits;
    cell.empty = -1;  // hit this frame (forget() skips it)
    cell.centre = {h.sum.route_s / h.n, h.sum.lateral / h.n, h.sum.height / h.n};
  }
  // An obstacle's edges are where its points are sparse (a rock's silhouette): too few in a
  // cell to hit it, beside a confirmed cell they widen that one, so a detour keeps its
  // clearance from the whole object.
  for (const auto& [key, h] : frame) {
    if (h.n >= config_.min_points) continue;
    for (const long side : {-1L, 1L}) {
      const auto it = cells_.find({key.first, key.second + side});
      if (it != cells_.end() && it->second.hits >= config_.confirm_frames)
        widen(it->second.extent, h.extent);
    }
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
    // Kept until the back has passed it: a detour plans around what is beside the vehicle.
    const bool behind = cell.extent.s_max < vehicle_route_s - config_.vehicle_rear;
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

void ObstacleGuard::confirmed(double vehicle_route_s, double lateral_error,
                              std::vector<ObstacleCell>& all,
                              std::vector<ObstacleCell>& blocking) const {
  all.clear();
  blocking.clear();
  const DetourProfile& path = planner_.profile();
  const double e = lateral_error - path.offsetAt(vehicle_route_s);  // off the path it is on
  const BodyBand band{config_.halfCorridor(), std::max(0.0, e), std::max(0.0, -e)};
  const double front = vehicle_route_s + config_.vehicle_front;
  for (const auto& [key, cell] : cells_) {
    if (cell.hits < config_.confirm_frames) continue;
    all.push_back(cell.extent);
    // Only what is ahead blocks: a cell the front has passed was driven by (or over, a false
    // hit under the camera's view), and is never seen again to clear it.
    if (key.first * config_.cell < front - config_.cell) continue;
    if (bodyMeets(cell.extent, path, config_.vehicle_front, config_.vehicle_rear, band,
                  vehicle_route_s))
      blocking.push_back(cell.extent);
  }
}

std::optional<double> ObstacleGuard::nearestBlocking(
    double vehicle_route_s, const std::vector<ObstacleCell>& blocking) const {
  std::optional<double> nearest;
  for (const ObstacleCell& c : blocking) {
    // The cell's edge (as without detours: its key), front to it.
    const double edge = std::floor(0.5 * (c.s_min + c.s_max) / config_.cell) * config_.cell;
    const double d = edge - (vehicle_route_s + config_.vehicle_front);
    nearest = nearest ? std::min(*nearest, d) : d;
  }
  if (nearest) *nearest = std::max(0.0, *nearest);
  return nearest;
}

std::vector<bool> ObstacleGuard::persistent(const vision::StereoFrame& frame,
                                            const geometry::Transform& T_prev_c) {
  const double max_depth = config_.vehicle_front + config_.look_ahead + 2.0;
  const geometry::Transform T_c_prev = T_prev_c.inverse();
  std::vector<Sighting> before;  // the last frame's points in this frame's camera frame
  before.reserve(last_points_.size());
  for (const Sighting& s : last_points_) before.push_back({T_c_prev * s.p_c, s.sigma});
  std::vector<bool> seen(frame.features.size(), false);
  std::vector<Sighting> now;
  for (std::size_t i = 0; i < frame.features.size(); ++i) {
    const vision::StereoFeature& f = frame.features[i];
    if (!(f.p_c.z() > 0.1 && f.p_c.z() < max_depth && std::isfinite(f.p_c.squaredNorm()))) continue;
    const double trace = f.cov_c.trace();
    const Sighting s{f.p_c, std::isfinite(trace) && trace > 0.0 ? std::sqrt(trace) : 0.0};
    for (const Sighting& b : before) {
      const double gate =
          std::max(config_.persist_m, 3.0 * std::sqrt(s.sigma * s.sigma + b.sigma * b.sigma));
      if ((b.p_c - s.p_c).squaredNorm() <= gate * gate) {
        seen[i] = true;
        break;
      }
    }
    now.push_back(s);
  }
  last_points_ = std::move(now);
  return seen;
}

const ObstacleStatus& ObstacleGuard::check(const vision::StereoFrame& frame,
                                           const geometry::Transform& T_prev_c,
                                           const Corridor& corridor,
                                           const geometry::Transform& T_m_c, double vehicle_route_s,
                                           double lateral_error, double stamp) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<bool> seen =
      config_.persistent_only ? persistent(frame, T_prev_c) : std::vector<bool>{};
  const std::vector<CorridorPlace> points =
      obstaclePoints(frame, T_m_c, corridor, vehicle_route_s, lateral_error, config_,
                     config_.persistent_only ? &seen : nullptr);
  update(points, corridor, T_m_c, vehicle_route_s, lateral_error, stamp);
  status_.check_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return status_;
}

const ObstacleStatus& ObstacleGuard::update(const std::vector<CorridorPlace>& points,
                                            const Corridor& corridor,
                                            const geometry::Transform& T_m_c,
                                            double vehicle_route_s, double lateral_error,
                                            double stamp) {
  status_.points = static_cast<int>(points.size());
  observe(points);
  forget(corridor, T_m_c, vehicle_route_s);
  std::vector<ObstacleCell> all, blocking;
  confirmed(vehicle_route_s, lateral_error, all, blocking);
  status_.plan_ms = 0.0;
  status_.no_room = false;
  if (config_.detour.enabled) {
    planner_.update(all, blocking, vehicle_route_s);
    status_.plan_ms = planner_.lastMs();
    status_.no_room = planner_.noRoom();
    if (!blocking.empty() && !planner_.noRoom())  // replanned: what blocks the new path
      confirmed(vehicle_route_s, lateral_error, all, blocking);
  }
  status_.detour_offset = planner_.profile().offsetAt(vehicle_route_s);
  status_.detour_peak = planner_.profile().peak();
  status_.detours = planner_.detours();
  status_.distance_m = nearestBlocking(vehicle_route_s, blocking);
  setState(stamp);
  return status_;
}

void ObstacleGuard::setState(double stamp) {
  status_.timed_out = false;
  if (!status_.distance_m) {
    status_.state = planner_.active() ? ObstacleState::kDetouring : ObstacleState::kClear;
    status_.speed_limit =
        planner_.active() ? config_.detour.max_speed : std::numeric_limits<double>::infinity();
    status_.stopped_s = 0.0;
    stopped_since_.reset();
    return;
  }
  const double room = *status_.distance_m - config_.stop_distance;
  status_.speed_limit = std::sqrt(2.0 * config_.decel * std::max(0.0, room));
  if (planner_.active())
    status_.speed_limit = std::min(status_.speed_limit, config_.detour.max_speed);
  constexpr double kStandStill = 0.03;  // m/s: a limit this low is standing before it
  if (status_.speed_limit > kStandStill) {
    status_.state = ObstacleState::kSlowing;
    status_.stopped_s = 0.0;
    stopped_since_.reset();
    return;
  }
  status_.speed_limit = 0.0;
  if (!stopped_since_) {
    stopped_since_ = stamp;
    ++status_.stops;
  }
  status_.state = ObstacleState::kStopped;
  status_.stopped_s = stamp - *stopped_since_;
  status_.timed_out = status_.stopped_s >= config_.wait_timeout_s;
}

double ObstacleGuard::limit(double v) const {
  if (status_.state == ObstacleState::kOff) return v;
  return std::clamp(v, -status_.speed_limit, status_.speed_limit);
}

}  // namespace vtr::navigation
