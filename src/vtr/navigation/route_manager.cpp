#include "vtr/navigation/route_manager.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace vtr::navigation {
namespace {

using control::Direction;

std::string submapName(RouteSubmapId id) { return "submap " + std::to_string(id.value); }

std::string formatMetres(double value) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f m", value);
  return buf;
}

std::string formatDegrees(double radians) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f deg", radians * 180.0 / std::numbers::pi);
  return buf;
}

}  // namespace

RouteManager::RouteManager(std::vector<RouteSubmapId> route, Direction direction,
                           RouteManagerConfig config)
    : route_(std::move(route)), direction_(direction), config_(config) {
  if (route_.empty()) throw std::invalid_argument("route manager: the route has no submaps");
  if (auto error = validationError(config_))
    throw std::invalid_argument("route manager config: " + *error);
  index_ = direction_ == Direction::kForward ? 0 : route_.size() - 1;
  status_.submap = route_[index_];
  status_.route_index = index_;
}

RouteSubmapId RouteManager::firstSubmap() const {
  return direction_ == Direction::kForward ? route_.front() : route_.back();
}

void RouteManager::start(RouteSubmapId id, const std::vector<control::Pose2D>& path_p) {
  if (started()) throw std::logic_error("RouteManager::start: the route has already started");
  const auto it = std::find(route_.begin(), route_.end(), id);
  if (it == route_.end())
    throw std::logic_error("RouteManager::start: " + submapName(id) + " is not in the route");
  setPath(static_cast<std::size_t>(it - route_.begin()), path_p);
  approaching_ = true;
  approach_limit_ = std::max(config_.max_approach_error, config_.max_lateral_error);
}

void RouteManager::setPath(std::size_t index, const std::vector<control::Pose2D>& path_p) {
  // Built aside first: a bad path leaves the current one in place.
  std::optional<control::ReferencePath> path;
  try {
    path.emplace(path_p);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(submapName(route_[index]) + ": " + e.what());
  }
  path_ = std::move(path);
  index_ = index;
  hint_.reset();
  status_.state = RouteState::kFollowing;
  status_.submap = route_[index_];
  status_.route_index = index_;
  status_.next.reset();
}

std::optional<std::size_t> RouteManager::nextIndex() const {
  if (direction_ == Direction::kForward) {
    if (index_ + 1 < route_.size()) return index_ + 1;
    return std::nullopt;
  }
  if (index_ > 0) return index_ - 1;
  return std::nullopt;
}

bool RouteManager::onLastSubmap() const { return !nextIndex().has_value(); }

bool RouteManager::finished() const {
  return status_.state == RouteState::kComplete || status_.state == RouteState::kStopped;
}

control::PathEnd RouteManager::currentPathEnd() const {
  return onLastSubmap() ? control::PathEnd::kStop : control::PathEnd::kContinue;
}

const control::ReferencePath& RouteManager::currentPath() const {
  if (!path_) throw std::logic_error("RouteManager::currentPath called before start");
  return *path_;
}

void RouteManager::project(const control::Pose2D& pose_p) {
  const control::PathProjection p = path_->project(pose_p, hint_, config_.search_window);
  projection_ = p;
  hint_ = p.segment;
  status_.closest_pose = p.closest_pose;
  status_.s = p.s;
  status_.lateral_error = p.lateral_error;
  status_.heading_error = p.heading_error;
  status_.distance_to_path = p.distance_to_path;
  status_.distance_to_path_end = direction_ == Direction::kForward ? path_->length() - p.s : p.s;
}

bool RouteManager::checkLimits() {
  const std::string where = " on " + submapName(status_.submap);
  if (status_.unlocalized_distance > config_.max_unlocalized_distance) {
    makeStop(StopReason::kLocalizationLost,
             "localization lost for " + formatMetres(status_.unlocalized_distance) + " (limit " +
                 formatMetres(config_.max_unlocalized_distance) + ")" + where);
    return false;
  }
  const bool detour = status_.path_offset != 0.0;
  const double off_path =
      detour ? std::abs(status_.lateral_error - status_.path_offset) : status_.distance_to_path;
  // A start up to max_start_distance_m off the path: the limit closes in behind the vehicle
  // as it converges (a growing distance on the approach still stops it).
  constexpr double kApproachMargin = 0.25;
  double limit = config_.max_lateral_error;
  const double heading_error =
      std::remainder(status_.heading_error - path_offset_heading_, 2 * M_PI);
  if (approaching_ && off_path <= limit && std::abs(heading_error) <= config_.max_heading_error)
    approaching_ = false;
  if (approaching_) {
    approach_limit_ = std::min(approach_limit_, off_path + kApproachMargin);
    limit = approach_limit_;
  }
  if (off_path > limit) {
    makeStop(StopReason::kLateralError,
             formatMetres(off_path) +
                 (detour ? " from the detour path" : " from the reference path") + " (limit " +
                 formatMetres(limit) + (approaching_ ? " on the approach from the start" : "") +
                 ")" + where);
    return false;
  }
  const double heading_limit =
      approaching_ ? std::max(config_.max_heading_error, config_.max_approach_heading_error)
                   : config_.max_heading_error;
  if (std::abs(heading_error) > heading_limit) {
    makeStop(StopReason::kHeadingError,
             "heading error " + formatDegrees(heading_error) + " (limit " +
                 formatDegrees(heading_limit) +
                 (approaching_ ? " on the approach from the start" : "") + ")" + where);
    return false;
  }
  return true;
}

const RouteStatus& RouteManager::update(const RouteObservation& obs) {
  if (!path_) throw std::logic_error("RouteManager::update called before start");
  if (finished()) return status_;
  if (!obs.pose_p.isFinite() || !(obs.distance_step >= 0.0) || !std::isfinite(obs.distance_step) ||
      !std::isfinite(obs.path_offset) || !std::isfinite(obs.path_offset_heading)) {
    makeStop(StopReason::kInvalidPose, "non-finite pose or negative distance step fed in");
    return status_;
  }
  status_.path_offset = obs.path_offset;
  path_offset_heading_ = obs.path_offset_heading;
  status_.unlocalized_distance =
      obs.localized ? 0.0 : status_.unlocalized_distance + obs.distance_step;
  project(obs.pose_p);
  if (!checkLimits()) return status_;
  const bool arrived = status_.distance_to_path_end <= config_.end_tolerance;
  const std::optional<std::size_t> next = nextIndex();
  if (!next) {
    if (arrived) status_.state = RouteState::kComplete;
    return status_;
  }
  if (status_.state == RouteState::kHandoffDue && arrived) {
    makeStop(StopReason::kHandoffNotDone, "reached the end of " + submapName(status_.submap) +
                                              " before " + submapName(route_[*next]) +
                                              " was handed over");
    return status_;
  }
  const double middle = 0.5 * path_->length();
  const bool past_middle =
      direction_ == Direction::kForward ? status_.s >= middle : status_.s <= middle;
  if (past_middle) {
    status_.state = RouteState::kHandoffDue;
    status_.next = route_[*next];
  }
  return status_;
}

void RouteManager::completeHandoff(RouteSubmapId id, const std::vector<control::Pose2D>& path_p) {
  if (finished()) return;
  if (status_.state != RouteState::kHandoffDue || !status_.next) {
    throw std::logic_error("RouteManager::completeHandoff: no handoff is due");
  }
  if (id != *status_.next) {
    throw std::logic_error("RouteManager::completeHandoff: expected " + submapName(*status_.next) +
                           ", got " + submapName(id));
  }
  setPath(*nextIndex(), path_p);
}

void RouteManager::stop(std::string why, StopReason reason) {
  if (finished()) return;
  makeStop(reason, std::move(why));
}

void RouteManager::makeStop(StopReason reason, std::string message) {
  status_.state = RouteState::kStopped;
  status_.stop_reason = reason;
  status_.message = std::move(message);
  status_.next.reset();
}

control::VelocityCommand RouteManager::gate(const control::VelocityCommand& command) const {
  if (!started() || finished()) return {};
  return command;
}

}  // namespace vtr::navigation
