#include "vtr/control/path_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vtr::control {
namespace {

double sinc(double a) { return std::abs(a) < 1e-6 ? 1.0 - a * a / 6.0 : std::sin(a) / a; }

}  // namespace

PathTracker::PathTracker(PathTrackerConfig config) : config_(config) {
  if (auto error = validationError(config_))
    throw std::invalid_argument("path tracker config: " + *error);
}

void PathTracker::setPath(ReferencePath path, Direction direction, PathEnd end) {
  path_ = std::move(path);
  direction_ = direction;
  end_ = end;
  hint_.reset();
  done_ = false;
}

void PathTracker::reset() {
  hint_.reset();
  speed_ = 0.0;
  done_ = false;
}

double PathTracker::commandedCurvature(const PathProjection& proj) const {
  const double e_y = proj.lateral_error;
  const double e_th = proj.heading_error;
  const double kappa = proj.curvature;
  const double denom = std::max(1.0 - kappa * e_y, config_.min_curvature_denominator);
  const double sign = directionSign(direction_);
  // omega / v of the law in the header: the |v| heading term becomes sign(v) k_theta e_theta.
  return kappa * std::cos(e_th) / denom - sign * config_.k_heading * e_th -
         config_.k_lateral * e_y * sinc(e_th);
}

double PathTracker::targetSpeed(const PathProjection& proj, double distance_to_end,
                                double curvature) const {
  const PathTrackerConfig& c = config_;
  double v = c.nominal_speed;
  const double s_ahead = proj.s + directionSign(direction_) * c.curvature_lookahead;
  const double kappa_max = path_->maxAbsCurvature(proj.s, s_ahead);
  if (kappa_max > 1e-9) v = std::min(v, std::sqrt(c.max_lateral_accel / kappa_max));
  const double factor = (1.0 - std::abs(proj.lateral_error) / c.lateral_slowdown) *
                        (1.0 - std::abs(proj.heading_error) / c.heading_slowdown);
  v = std::min(v, c.nominal_speed * std::clamp(factor, c.min_error_speed_factor, 1.0));
  v = std::max(v, c.min_speed);
  if (std::abs(curvature) > 1e-9) v = std::min(v, c.max_omega / std::abs(curvature));
  if (end_ == PathEnd::kStop) {
    const double left = std::max(0.0, distance_to_end - c.goal_tolerance);
    v = std::min(v, std::sqrt(2.0 * c.stop_decel * left));
  }
  return v;
}

double PathTracker::rateLimit(double target, double dt) const {
  if (target > speed_) return std::min(target, speed_ + config_.max_accel * dt);
  return std::max(target, speed_ - config_.max_decel * dt);
}

TrackerOutput PathTracker::step(const Pose2D& pose_p, double dt) {
  if (!path_) throw std::logic_error("PathTracker::step called before setPath");
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("PathTracker::step: dt must be positive, got " +
                                std::to_string(dt));
  }
  if (!pose_p.isFinite()) throw std::invalid_argument("PathTracker::step: pose is not finite");
  return stepProjected(path_->project(pose_p, hint_, config_.search_window), dt);
}

TrackerOutput PathTracker::stepProjected(const PathProjection& proj, double dt) {
  if (!path_) throw std::logic_error("PathTracker::step called before setPath");
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("PathTracker::step: dt must be positive, got " +
                                std::to_string(dt));
  }
  hint_ = proj.segment;
  TrackerOutput out;
  out.lateral_error = proj.lateral_error;
  out.heading_error = proj.heading_error;
  out.curvature = proj.curvature;
  out.segment = proj.segment;
  out.closest_pose = proj.closest_pose;
  out.distance_to_end = direction_ == Direction::kForward ? path_->length() - proj.s : proj.s;
  if (end_ == PathEnd::kStop && (done_ || out.distance_to_end <= config_.goal_tolerance)) {
    done_ = true;
    speed_ = 0.0;
    out.done = true;
    return out;
  }
  const double curvature = commandedCurvature(proj);
  speed_ = rateLimit(targetSpeed(proj, out.distance_to_end, curvature), dt);
  out.command.v = directionSign(direction_) * speed_;
  out.command.omega = std::clamp(curvature * out.command.v, -config_.max_omega, config_.max_omega);
  return out;
}

}  // namespace vtr::control
