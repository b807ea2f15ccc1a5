#include "vtr/navigation/detour_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtr::navigation {

bool bodyMeets(const ObstacleCell& cell, const DetourProfile& profile, double front, double rear,
               const BodyBand& band, double from_s) {
  const double a = std::max(from_s, cell.s_min - front);
  const double b = cell.s_max + rear;
  if (b < a) return false;
  const auto [lo, hi] = profile.range(a, b);
  const double left = hi + band.half_width + band.widen_left;
  const double right = lo - band.half_width - band.widen_right;
  return cell.lat_min <= left && cell.lat_max >= right;
}

DetourPlanner::DetourPlanner(ObstacleConfig config) : config_(config) {}

void DetourPlanner::reset() {
  profile_ = {};
  no_room_ = false;
  last_ms_ = 0.0;
}

const DetourProfile& DetourPlanner::update(const std::vector<ObstacleCell>& cells,
                                           const std::vector<ObstacleCell>& blocking,
                                           double vehicle_s) {
  last_ms_ = 0.0;
  if (active() && vehicle_s >= profile_.end()) profile_ = {};  // back on the taught path
  if (blocking.empty()) {
    no_room_ = false;
    return profile_;
  }
  if (!active() && !due(blocking, vehicle_s)) {  // not yet: more of it comes into view
    no_room_ = false;
    return profile_;
  }
  const auto start = std::chrono::steady_clock::now();
  std::optional<DetourProfile> p = plan(cells, blocking, vehicle_s);
  no_room_ = !p;
  if (p) {
    if (!active()) ++detours_;
    profile_ = std::move(*p);
  } else if (active() && vehicle_s < profile_.begin()) {
    profile_ = {};  // not begun: stop before it on the taught path, and it was no detour
    --detours_;
  }
  last_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return profile_;
}

bool DetourPlanner::due(const std::vector<ObstacleCell>& blocking, double vehicle_s) const {
  double c0 = std::numeric_limits<double>::infinity();
  for (const ObstacleCell& c : blocking) c0 = std::min(c0, c.s_min);
  const DetourConfig& d = config_.detour;
  const double ramp_begin = c0 - config_.vehicle_front - d.along_margin - d.ramp_in;
  constexpr double kLead = 0.25;  // m: a few frames' driving before the ramp must begin
  return ramp_begin <= vehicle_s + kLead;
}

std::optional<DetourProfile> DetourPlanner::candidate(double offset, double full_begin,
                                                      double full_end, double vehicle_s) const {
  const DetourConfig& d = config_.detour;
  const double o_now = profile_.offsetAt(vehicle_s);
  const double max_slope = std::tan(d.max_slope_deg * M_PI / 180.0);
  // Room to move out at the steepest allowed slope (a Hermite step's steepest is 1.5 x mean).
  const double needed = std::max(0.5, 1.5 * std::abs(offset - o_now) / max_slope);
  full_begin = std::max(full_begin, vehicle_s + needed);
  full_end = std::max(full_end, full_begin + 0.1);
  const double s0 = std::max(vehicle_s, full_begin - d.ramp_in);
  std::vector<DetourKnot> knots;
  if (std::abs(offset - o_now) > 1e-6 || s0 > vehicle_s)
    knots.push_back({s0, o_now, s0 > vehicle_s ? 0.0 : profile_.slopeAt(vehicle_s)});
  knots.push_back({full_begin, offset, 0.0});
  knots.push_back({full_end, offset, 0.0});
  knots.push_back({full_end + d.ramp_out, 0.0, 0.0});
  if (offset == 0.0)
    knots = {{vehicle_s, o_now, profile_.slopeAt(vehicle_s)},
             {std::max(vehicle_s + needed, vehicle_s + 0.1), 0.0, 0.0}};
  DetourProfile p(std::move(knots));
  constexpr double kStep = 0.1;
  for (double s = p.begin(); s < p.end(); s += kStep)
    if (std::abs(p.slopeAt(s)) > max_slope * 1.05) return std::nullopt;
  return p;
}

bool DetourPlanner::fits(const DetourProfile& p, const std::vector<ObstacleCell>& cells,
                         double vehicle_s) const {
  const double front = config_.vehicle_front, rear = config_.vehicle_rear;
  const BodyBand plan_band{config_.vehicle_half_width + config_.detour.clearance, 0.0, 0.0};
  const BodyBand now_band{config_.vehicle_half_width, 0.0, 0.0};
  for (const ObstacleCell& c : cells) {
    if (c.s_max + rear < vehicle_s) continue;  // passed
    // A cell the body already overlaps (a false hit driven over, or one it touches): no
    // plan can change that, so it does not rule out every plan.
    if (bodyMeets(c, profile_, front, rear, now_band, vehicle_s) && c.s_min - front <= vehicle_s)
      continue;
    if (bodyMeets(c, p, front, rear, plan_band, vehicle_s)) return false;
  }
  return true;
}

std::optional<DetourProfile> DetourPlanner::plan(const std::vector<ObstacleCell>& cells,
                                                 const std::vector<ObstacleCell>& blocking,
                                                 double vehicle_s) const {
  const DetourConfig& d = config_.detour;
  double c0 = std::numeric_limits<double>::infinity(), c1 = -c0;
  for (const ObstacleCell& c : blocking) {
    c0 = std::min(c0, c.s_min);
    c1 = std::max(c1, c.s_max);
  }
  double full_begin = c0 - config_.vehicle_front - d.along_margin;
  double full_end = c1 + d.assumed_depth + config_.vehicle_rear + d.along_margin;
  const double o_now = profile_.offsetAt(vehicle_s);
  double side = 0.0;  // on a detour that has begun: keep its side
  if (active() && vehicle_s >= profile_.begin()) {
    side = profile_.peak() >= 0 ? 1.0 : -1.0;
    const std::vector<DetourKnot>& k = profile_.knots();
    if (k.size() >= 3) full_end = std::max(full_end, k[k.size() - 2].s);
  }
  std::optional<DetourProfile> best;
  double best_cost = std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(std::floor(d.max_offset / d.step + 1e-9));
  for (int i = -n; i <= n; ++i) {
    const double offset = i * d.step;
    if (side != 0.0 && offset * side <= 0.0) continue;
    const double cost = std::abs(offset) + 0.01 * std::abs(offset - o_now);
    if (cost >= best_cost) continue;
    std::optional<DetourProfile> p = candidate(offset, full_begin, full_end, vehicle_s);
    if (!p || !fits(*p, cells, vehicle_s)) continue;
    best = std::move(p);
    best_cost = cost;
  }
  return best;
}

}  // namespace vtr::navigation
