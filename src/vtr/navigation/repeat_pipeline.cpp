#include "vtr/navigation/repeat_pipeline.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "vtr/map/projection_frame.hpp"

namespace vtr::navigation {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::vector<RouteSubmapId> routeIds(const std::vector<map::SubmapId>& chain) {
  std::vector<RouteSubmapId> ids;
  for (map::SubmapId id : chain) ids.push_back(RouteSubmapId{id.value});
  return ids;
}

std::string rigText(const camera::StereoRig& r) {
  return "fx " + std::to_string(r.fx) + ", baseline " + std::to_string(r.baseline) + ", " +
         std::to_string(r.width) + "x" + std::to_string(r.height);
}

const std::vector<map::SubmapId>& checked(const std::vector<map::SubmapId>& chain,
                                          const map::MapStore& store,
                                          const camera::StereoRig& rig) {
  const camera::StereoRig& taught = store.metadata().rig;
  if (!camera::sameRig(taught, rig))
    throw RepeatRefused("map " + store.file().string() + " was taught with another camera rig (" +
                        rigText(taught) + ") than the one repeating (" + rigText(rig) + ")");
  return chain;
}

RouteGeometry::Place startPlace(const RouteGeometry& geometry, const RepeatStart& start,
                                control::Direction direction, const std::string& file) {
  if (start.submap_index && start.distance_m)
    throw RepeatRefused("start refused: give a start submap or a start distance, not both");
  if (start.submap_index) {
    if (*start.submap_index >= geometry.size())
      throw RepeatRefused("start refused: map " + file + " has " + std::to_string(geometry.size()) +
                          " submaps, no submap " + std::to_string(*start.submap_index));
    return {*start.submap_index, -1.0};  // s < 0: the submap's start in the driving direction
  }
  if (start.distance_m) {
    const double d = *start.distance_m;
    if (!std::isfinite(d) || d < 0.0 || d > geometry.length())
      throw RepeatRefused("start refused: start distance " + std::to_string(d) +
                          " m is outside the route (0 to " + std::to_string(geometry.length()) +
                          " m)");
    return geometry.placeAt(d);
  }
  const std::size_t first = direction == control::Direction::kForward ? 0 : geometry.size() - 1;
  return {first, -1.0};
}

/// Index of the reference pose at arc length s (or the path's start in the driving direction
/// when s < 0).
std::size_t poseAt(const map::Submap& submap, double s, control::Direction direction) {
  if (s < 0.0) return direction == control::Direction::kForward ? 0 : submap.reference.size() - 1;
  double along = 0.0;
  for (std::size_t k = 1; k < submap.reference.size(); ++k) {
    const geometry::Vec3 d =
        submap.reference[k].T_p_v.translation() - submap.reference[k - 1].T_p_v.translation();
    const double next = along + d.head<2>().norm();
    if (next > s) return s - along < next - s ? k - 1 : k;
    along = next;
  }
  return submap.reference.size() - 1;
}

}  // namespace

map::MapStore openRepeatStore(const std::filesystem::path& file, bool for_experiences,
                              const map::ExperienceStoreConfig& config) {
  if (!std::filesystem::exists(file))
    throw RepeatRefused("map " + file.string() + " does not exist");
  // A map that cannot be written (read-only file or folder: SQLite needs the folder for its
  // journal) is repeated without storing experiences; the pipeline reports it.
  const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : ".";
  const bool can_write = ::access(file.c_str(), W_OK) == 0 && ::access(folder.c_str(), W_OK) == 0;
  try {
    if (for_experiences && can_write) return map::MapStore::openForExperiences(file, config);
    return map::MapStore::open(file);
  } catch (const std::exception& e) {
    throw RepeatRefused(std::string("cannot repeat on map ") + file.string() + ": " + e.what());
  }
}

RepeatPipeline::RepeatPipeline(map::MapStore store, const camera::StereoRig& rig,
                               control::Direction direction, RepeatConfig config, RepeatStart start,
                               std::unique_ptr<MapLocalizer> localizer, Executor preload)
    : store_(std::make_shared<map::MapStore>(std::move(store))),
      rig_(rig),
      direction_(direction),
      config_(std::move(config)),
      chain_(checked(routeChain(*store_), *store_, rig)),
      geometry_(*store_, chain_, direction),
      start_place_(startPlace(geometry_, start, direction, store_->file().string())),
      route_(routeIds(chain_), direction, config_.route),
      tracker_(config_.tracker),
      T_c_v_(store_->metadata().T_v_c.inverse()),
      policy_(config_, rig, store_->metadata().T_v_c, std::move(localizer)),
      obstacles_(config_.obstacles, rig),
      preload_(std::move(preload)),
      recorder_(store_, config_.experiences) {}

RepeatPipeline::~RepeatPipeline() {
  try {
    closePass("the repeat ended before its route did");
  } catch (...) {  // a destructor must not throw; the pass stays "running" in the store
  }
}

void RepeatPipeline::describePass(std::string label, std::string changes) {
  recorder_.describe(std::move(label), std::move(changes));
}

void RepeatPipeline::stop(const std::string& why) {
  route_.stop(why);
  closePass(why);
}

RepeatPipeline::Loaded RepeatPipeline::load(const map::MapStore& store, map::SubmapId id,
                                            bool experiences) {
  Loaded out;
  out.submap = std::make_shared<const map::Submap>(store.loadSubmap(id));
  if (experiences)
    for (map::SubmapExperience& e : store.loadExperiences(id))
      out.experiences.push_back(std::make_shared<const map::SubmapExperience>(std::move(e)));
  return out;
}

RepeatPipeline::Loaded RepeatPipeline::load(map::SubmapId id) const {
  return load(*store_, id, config_.experiences.select > 0);
}

void RepeatPipeline::enterSubmap(Loaded loaded) {
  current_ = std::move(loaded.submap);
  policy_.enterSubmap(current_, std::move(loaded.experiences));
  recorder_.storeUses(policy_.selector().takeUses());
  corridor_ = {};
  corridor_has_next_ = false;
}

void RepeatPipeline::closePass(const std::string& why) {
  if (!recorder_.open()) return;
  recorder_.close(why, route_.status().state == RouteState::kComplete,
                  policy_.selector().takeUses(true));
}

geometry::Pose2D RepeatPipeline::poseInP() const {
  return map::projectTo2d(current_->T_m_p, policy_.T_m_c() * T_c_v_);
}

std::size_t RepeatPipeline::chainIndex(map::SubmapId id) const {
  return static_cast<std::size_t>(std::find(chain_.begin(), chain_.end(), id) - chain_.begin());
}

void RepeatPipeline::preloadNext() {
  next_id_.reset();
  next_ = {};
  const std::size_t index = chainIndex(current_->id);
  if (direction_ == control::Direction::kForward && index + 1 < chain_.size())
    next_id_ = chain_[index + 1];
  if (direction_ == control::Direction::kReverse && index > 0) next_id_ = chain_[index - 1];
  if (!next_id_) return;
  // The job owns what it reads (the store, a promise), never the pipeline.
  auto loaded = std::make_shared<std::promise<Loaded>>();
  next_ = loaded->get_future().share();
  runOn(preload_,
        [loaded, store = store_, id = *next_id_, experiences = config_.experiences.select > 0] {
          try {
            loaded->set_value(load(*store, id, experiences));
          } catch (...) {
            loaded->set_exception(std::current_exception());
          }
        });
}

std::optional<bool> RepeatPipeline::tryHandoff() {
  if (!next_.valid()) {
    route_.stop("handoff due but no next submap is loading");
    return std::nullopt;
  }
  // Loaded on entering the current submap, so normally ready; if not, wait for it here
  // rather than drive on with the old submap or skip the frame.
  const bool waited = next_.wait_for(std::chrono::seconds(0)) != std::future_status::ready;
  if (waited && next_.wait_for(std::chrono::duration<double>(config_.preload_timeout_s)) !=
                    std::future_status::ready) {
    route_.stop("submap " + std::to_string(next_id_->value) + " of the route did not load within " +
                    std::to_string(config_.preload_timeout_s) + " s; the pass stops before it",
                StopReason::kMapUnusable);
    return std::nullopt;
  }
  Loaded next;
  try {
    next = next_.get();
  } catch (const std::exception& e) {  // from the preload thread: the route cannot go on
    route_.stop("cannot load submap " + std::to_string(next_id_->value) + " of the route (" +
                    e.what() + "); the pass stops before it",
                StopReason::kMapUnusable);
    return std::nullopt;
  }
  const std::optional<geometry::Transform> T_mnew_mold = edgeTransform(*current_, *next.submap);
  if (!T_mnew_mold) {
    route_.stop("no edge between submaps " + std::to_string(current_->id.value) + " and " +
                std::to_string(next.submap->id.value));
    return std::nullopt;
  }
  policy_.moveTo(*T_mnew_mold);  // T_mnew_c = T_mnew_mold * T_mold_c
  enterSubmap(std::move(next));
  route_.completeHandoff(RouteSubmapId{current_->id.value}, referencePath2d(*current_));
  tracker_.setPath(route_.currentPath(), direction_, route_.currentPathEnd());
  ++handoffs_;
  preloadNext();
  return waited;
}

RepeatFrame RepeatPipeline::recordOf(const localization::LocalizationResult& loc) {
  RepeatFrame record;
  record.localized = loc.localized;
  record.candidates = loc.candidates;
  record.matches = loc.matches;
  record.carried = loc.carried;
  record.inliers = loc.inliers;
  record.quality = loc.quality;
  record.localization_reason = loc.reason;
  record.features = loc.features;
  return record;
}

std::vector<StartCandidate> RepeatPipeline::startCandidates(std::size_t start_index,
                                                            const Loaded& start) {
  // Standing still, cost does not matter: each submap with all its stored experiences.
  auto combined = [](const Loaded& l) {
    std::vector<const map::SubmapExperience*> all;
    for (const auto& e : l.experiences) all.push_back(e.get());
    return all.empty() ? l.submap : combineLandmarks(*l.submap, all);
  };
  std::vector<StartCandidate> out{{combined(start), geometry::Transform::Identity()}};
  for (int side : {1, -1}) {  // ahead in the driving direction first, then behind
    const int step = direction_ == control::Direction::kForward ? side : -side;
    std::shared_ptr<const map::Submap> previous = current_;
    geometry::Transform T_ms_prev = geometry::Transform::Identity();
    for (int d = 1; d <= config_.start.neighbours; ++d) {
      const long index = static_cast<long>(start_index) + step * d;
      if (index < 0 || index >= static_cast<long>(chain_.size())) break;
      const Loaded next = load(chain_[static_cast<std::size_t>(index)]);
      const std::optional<geometry::Transform> T_prev_next = edgeTransform(*next.submap, *previous);
      if (!T_prev_next) break;
      T_ms_prev = T_ms_prev * *T_prev_next;
      out.push_back({combined(next), T_ms_prev});
      previous = next.submap;
    }
  }
  return out;
}

RepeatFrame RepeatPipeline::startRoute(const TrackedFrame& tracked) {
  const map::SubmapId first = chain_.at(start_place_.index);
  const vision::FeatureType taught = store_->metadata().feature_type;
  if (tracked.frame.feature_type != taught)
    throw RepeatRefused("map " + store_->file().string() + " was taught with '" +
                        vision::toString(taught) + "' features, the front end makes '" +
                        vision::toString(tracked.frame.feature_type) +
                        "' (set extractor.feature_type in the config to repeat it)");
  if (!policy_.searching()) {
    start_loaded_ = load(first);
    current_ = start_loaded_.submap;
    const std::size_t k = poseAt(*current_, start_place_.s, direction_);
    policy_.beginStart(startCandidates(start_place_.index, start_loaded_),
                       current_->T_m_v(k) * T_c_v_.inverse());
  }
  const StartOutcome outcome = policy_.startStep(tracked);
  RepeatFrame record = recordOf(outcome.result);
  if (outcome.state == StartOutcome::State::kSearching) {
    record.starting = true;  // search on the next frame, standing still
    record.localized = false;
    return record;
  }
  enterSubmap(std::move(start_loaded_));
  if (outcome.state == StartOutcome::State::kRefused)
    throw RepeatRefused("start refused: no localization against submap " +
                        std::to_string(first.value) + " of " + store_->file().string() + " (" +
                        outcome.reason + "); is the vehicle at the start of the route?");
  record.localized = true;
  route_.start(RouteSubmapId{first.value}, referencePath2d(*current_));
  const double distance = route_.currentPath().project(poseInP()).distance_to_path;
  if (distance > config_.max_start_distance_m)
    throw RepeatRefused("start refused: the vehicle is " + std::to_string(distance) +
                        " m from the taught path (limit " +
                        std::to_string(config_.max_start_distance_m) + " m)");
  tracker_.setPath(route_.currentPath(), direction_, route_.currentPathEnd());
  recorder_.begin(direction_);
  preloadNext();
  return record;
}

std::optional<odometry::MotionPrior> RepeatPipeline::motionPrior(double dt) const {
  return policy_.motionPrior(dt);
}

bool RepeatPipeline::odometryAllowsDriving() {
  const OdometryWatch& odometry = policy_.odometry();
  const bool lost = odometry.state() == VoState::kLost;
  if (lost && !vo_lost_) tracker_.reset();  // ramp up from standstill once it is had again
  vo_lost_ = lost;
  if (odometry.timedOut() && !route_.finished()) {
    char why[200];
    std::snprintf(why, sizeof why,
                  "visual odometry lost for %.0f s (odometry.lost_timeout_s) after %.2f m on the "
                  "command's prediction, and the map does not localize",
                  odometry.lostSeconds(), odometry.predictedDistance());
    route_.stop(why, StopReason::kLocalizationLost);
  }
  return !lost;
}

void RepeatPipeline::setHold(bool hold) {
  if (hold_ && !hold) tracker_.reset();  // ramp up from standstill
  hold_ = hold;
}

std::vector<CorridorPose> RepeatPipeline::corridorPoses(const map::Submap& submap,
                                                        const geometry::Transform& T_mcur_m) const {
  std::vector<CorridorPose> out;
  const std::size_t index = chainIndex(submap.id);
  double along = 0.0;
  for (std::size_t k = 0; k < submap.reference.size(); ++k) {
    if (k > 0)
      along +=
          (submap.reference[k].T_p_v.translation() - submap.reference[k - 1].T_p_v.translation())
              .head<2>()
              .norm();
    out.push_back({T_mcur_m * submap.T_m_v(k), geometry_.distanceAlong(index, along)});
  }
  return out;
}

void RepeatPipeline::buildCorridor() {
  std::vector<CorridorPose> poses = corridorPoses(*current_, geometry::Transform::Identity());
  const bool next_ready =
      next_.valid() && next_.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
  corridor_has_next_ = false;
  if (next_ready) {
    try {
      const Loaded& next = next_.get();
      if (const auto T_mcur_mnext = edgeTransform(*next.submap, *current_)) {
        const std::vector<CorridorPose> ahead = corridorPoses(*next.submap, *T_mcur_mnext);
        if (!ahead.empty())
          std::erase_if(poses,
                        [&](const CorridorPose& p) { return p.route_s >= ahead[0].route_s; });
        poses.insert(poses.end(), ahead.begin(), ahead.end());
        corridor_has_next_ = true;
      }
    } catch (const std::exception&) {  // a failed preload: the handoff reports it
    }
  }
  corridor_ = Corridor(std::move(poses));
}

void RepeatPipeline::checkObstacles(const TrackedFrame& tracked) {
  const vision::StereoFrame& frame = tracked.frame;
  if (!config_.obstacles.enabled || direction_ != control::Direction::kForward) {
    obstacles_.skip();
    return;
  }
  if (corridor_.empty() || (!corridor_has_next_ && next_id_)) buildCorridor();
  const RouteStatus& s = route_.status();
  const ObstacleStatus& o =
      obstacles_.check(frame, tracked.estimate.T_prev_c, corridor_, policy_.T_m_c(),
                       vehicleRouteS(), s.lateral_error, frame.timestamp);
  const bool was_stopped = stopped_for_obstacle_;
  stopped_for_obstacle_ = o.state == ObstacleState::kStopped;
  if (was_stopped && !stopped_for_obstacle_) tracker_.reset();  // ramp up again
  if (o.timed_out && config_.obstacles.on_blocked == ObstacleReaction::kStop &&
      !route_.finished()) {
    char why[200];
    std::snprintf(
        why, sizeof why,
        "an obstacle %.2f m ahead stayed in the way for %.0f s (obstacles.wait_timeout_s)%s",
        o.distance_m.value_or(0.0), o.stopped_s,
        o.no_room ? "; no detour fits within obstacles.detour.max_offset" : "");
    route_.stop(why, StopReason::kObstacle);
  }
}

double RepeatPipeline::vehicleRouteS() const { return vehicle_route_s_; }

const RouteStatus& RepeatPipeline::updateRoute(bool localized, double distance_step) {
  const RouteStatus& s = route_.update(observation(localized, distance_step));
  // Only here do the submap and s agree: a handoff swaps the submap and keeps the old s.
  vehicle_route_s_ = geometry_.distanceAlong(s.route_index, s.s);
  return s;
}

RouteObservation RepeatPipeline::observation(bool localized, double distance_step) const {
  const DetourProfile& detour = obstacles_.detour();
  const double s = vehicleRouteS();
  return {poseInP(), localized, distance_step, detour.offsetAt(s), std::atan(detour.slopeAt(s))};
}

control::PathProjection RepeatPipeline::detourProjection() const {
  control::PathProjection p = route_.projection();
  const DetourProfile& detour = obstacles_.detour();
  if (detour.empty()) return p;
  const double s = vehicleRouteS();
  p.lateral_error -= detour.offsetAt(s);
  p.heading_error = std::remainder(p.heading_error - std::atan(detour.slopeAt(s)), 2.0 * M_PI);
  p.curvature += detour.curvatureAt(s);
  return p;
}

control::VelocityCommand RepeatPipeline::limitForObstacles(control::VelocityCommand command) {
  const double v = obstacles_.limit(command.v);
  // The same curvature at the lower speed: omega scales with v.
  command.omega = std::abs(command.v) > 1e-9 ? command.omega * v / command.v : 0.0;
  command.v = v;
  return command;
}

RepeatPipeline::Driven RepeatPipeline::drive(double dt, bool localized, double distance_step,
                                             const TrackedFrame& frame) {
  Driven out;
  const RouteStatus* status = &updateRoute(localized, distance_step);
  // A frame may pass the middle of the submap it was just handed to (a long step, short
  // submaps): hand over again, each time to the next submap of the chain, until none is due.
  while (status->state == RouteState::kHandoffDue) {
    const std::optional<bool> waited = tryHandoff();
    if (!waited) break;
    out.handoff = true;
    if (*waited) {
      out.handoff_waited = true;
      ++handoff_waits_;
    }
    status = &updateRoute(localized, 0.0);
  }
  if (!route_.finished()) checkObstacles(frame);
  const bool may_drive = odometryAllowsDriving();
  if (!hold_ && may_drive && !route_.finished()) {
    const control::TrackerOutput step =
        tracker_.stepProjected(detourProjection(), dt > 0 ? dt : 0.1);
    out.command = limitForObstacles(route_.gate(step.command));
  }
  return out;
}

RepeatFrame RepeatPipeline::process(const TrackedFrame& tracked, double dt) {
  const auto clock = Clock::now();
  RepeatStageTimes times{tracked.extract_ms, tracked.odometry_ms, 0.0, 0.0, 0.0};
  RepeatFrame record;
  if (!policy_.started()) {
    record = startRoute(tracked);
  } else {  // VO -> localize against the submap (or dead-reckon) -> the estimate T_m_c
    const PolicyFrame loc = policy_.localize(tracked, route_.status().unlocalized_distance, dt);
    record = recordOf(loc.result);
    record.distance_step = loc.distance_step;
    record.T_vprev_v = loc.T_vprev_v;
    record.experience_inliers = loc.experience_inliers;
    record.experiences_selected = loc.experiences_selected;
    record.vo_state = loc.vo_state;
    record.predicted_distance = loc.predicted_distance;
    recorder_.record(tracked, loc.result, loc.T_m_c, loc.distance_step, current_->id,
                     static_cast<std::int64_t>(frames_));
  }
  if (tracked.estimate.status == odometry::TrackingStatus::kPredicted) {
    record.vo_reason = tracked.estimate.failure_reason;
    if (record.starting) record.vo_state = VoState::kPredicted;
  }
  record.image_noise = tracked.image_noise;
  record.image_gain = tracked.image_gain;
  record.denoised = tracked.denoised;
  record.index = frames_++;
  record.timestamp = tracked.frame.timestamp;
  times.localize_ms = msSince(clock);
  if (!record.starting) {  // -> project to the ground plane -> route manager -> tracker
    const auto control_start = Clock::now();
    const Driven driven = drive(dt, record.localized, record.distance_step, tracked);
    record.handoff = driven.handoff;
    record.handoff_waited = driven.handoff_waited;
    if (driven.handoff) recorder_.storeFinished();
    if (route_.finished()) closePass(route_.status().message);
    record.command = driven.command;
    policy_.commanded(driven.command);
    times.control_ms = msSince(control_start);
    record.T_m_v = policy_.T_m_c() * T_c_v_;
    record.pose_p = poseInP();
  }
  times.total_ms = times.extract_ms + times.odometry_ms + times.localize_ms + times.control_ms;
  record.times = times;
  describeRoute(record);
  return record;
}

void RepeatPipeline::describeRoute(RepeatFrame& record) const {
  record.submap = current_->id;
  record.route_index = chainIndex(current_->id);
  record.route_submaps = chain_.size();
  record.reverse = direction_ == control::Direction::kReverse;
  const RouteStatus& s = route_.status();
  record.lateral_error = s.lateral_error;
  record.heading_error = s.heading_error;
  record.unlocalized_distance = s.unlocalized_distance;
  record.route_distance = geometry_.distanceAlong(record.route_index, s.s);
  record.route_to_go = std::max(0.0, geometry_.length() - record.route_distance);
  record.state = s.state;
  record.stop_reason = s.stop_reason;
  record.message = s.message;
  record.handoffs = handoffs_;
  record.obstacle = obstacles_.status();
  record.turn_back = record.obstacle.timed_out && !route_.finished() &&
                     config_.obstacles.on_blocked == ObstacleReaction::kReturnHome;
  record.experiences_stored = recorder_.report().stored;
  record.store_pass = recorder_.report().pass;
  if (!current_->reference.empty())
    record.submap_origin_stamp = current_->reference.front().timestamp;
}

}  // namespace vtr::navigation
