#include "vtr/observers/repeat_observers.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numbers>

#include "vtr/geometry/rotations.hpp"

namespace vtr::observers {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

}  // namespace

FrameTruth TruthProjector::project(const geometry::Transform& T_w_v) {
  FrameTruth t;
  const geometry::Vec3 p = T_w_v.translation();
  t.projection = track_.project({p.x(), p.y()}, hint_);
  hint_ = t.projection.segment;
  t.yaw = geometry::toYawPitchRoll(T_w_v.rotation()).yaw;
  t.heading_error = geometry::wrapAngle(t.yaw - t.projection.heading);
  return t;
}

RepeatMetricsObserver::RepeatMetricsObserver(std::string name,
                                             const std::vector<io::StampedPose>& teach_gt)
    : name_(std::move(name)), track_(groundTrack(teach_gt)), projector_(track_) {}

void RepeatMetricsObserver::onSnapshot(const runtime::SnapshotPtr& s) {
  faults_ = s->faults;
  if (s->mode == runtime::Mode::kStopped) outcome_ = s->stop_reason;  // also between frames
  if (!s->frame || !s->repeat || !s->truth) return;
  const navigation::RepeatFrame& r = *s->repeat;
  const FrameTruth truth = projector_.project(s->truth->T_w_v);
  const geometry::Vec3 p = s->truth->T_w_v.translation();
  if (!gt_.empty()) driven_ += (p - gt_.back().T.translation()).norm();
  gt_.push_back({s->stamp, s->truth->T_w_v});
  // A frame skipped for a fault carries the pass's last record: it was not localized.
  const bool processed = s->processed;
  samples_.push_back({driven_, p.x(), p.y(), truth.projection.lateral, truth.heading_error,
                      processed && r.localized, s->times.pipeline_ms, processed && r.handoff_waited,
                      processed, r.vo_state == navigation::VoState::kPredicted,
                      r.vo_state == navigation::VoState::kLost, !r.starting, r.submap.value,
                      r.T_m_v.linear(), s->truth->T_w_v.linear()});
  stage_sums_[0] += s->times.extract_ms;
  stage_sums_[1] += s->times.odometry_ms;
  stage_sums_[2] += s->times.localize_ms;
  stage_sums_[3] += s->times.control_ms;
  noteEvents(*s, r);
  handoffs_ = r.handoffs;
  // A turn back starts a new pass whose counts start from 0: carry the forward pass's.
  if (r.obstacle.stops < pass_stops_ || r.obstacle.detours < pass_detours_) {
    earlier_stops_ += pass_stops_;
    earlier_detours_ += pass_detours_;
  }
  pass_stops_ = r.obstacle.stops;
  pass_detours_ = r.obstacle.detours;
  obstacle_stops_ = earlier_stops_ + pass_stops_;
  detours_ = earlier_detours_ + pass_detours_;
  if (!first_collisions_) first_collisions_ = s->truth->collisions;
  collisions_ = s->truth->collisions - *first_collisions_;
  if (const auto& c = s->truth->obstacle_clearance_m)
    closest_ = closest_ ? std::min(*closest_, *c) : *c;
  trackRejoin(s->truth->past_obstacle_m, truth.projection.lateral);
  completed_ = r.state == navigation::RouteState::kComplete;
  outcome_ = s->mode == runtime::Mode::kStopped ? s->stop_reason : std::string();
}

void RepeatMetricsObserver::trackRejoin(const std::optional<double>& past, double lateral) {
  if (past && (!past_ || *past < *past_ - 1.0)) {  // passing an obstacle (a new one)
    rejoined_ = false;
    rejoin_ = std::max(rejoin_.value_or(0.0), 0.0);
  }
  past_ = past;
  if (rejoined_ || !past) return;
  if (std::abs(lateral) < eval::kRejoinLateral) {
    rejoined_ = true;
    rejoin_ = std::max(*rejoin_, *past);
  }
}

void RepeatMetricsObserver::noteEvents(const runtime::Snapshot& s,
                                       const navigation::RepeatFrame& r) {
  const navigation::ObstacleStatus& o = r.obstacle;
  // A skipped frame carries the last record: the vehicle drives on along the same path.
  detouring_.push_back(o.state == navigation::ObstacleState::kDetouring || o.detour_offset != 0.0);
  if (s.processed) {
    const bool stopped = o.state == navigation::ObstacleState::kStopped;
    if (stopped && !obstacle_stopped_) obstacle_stops_m_.push_back(driven_);
    obstacle_stopped_ = stopped;
  }
  // The pass asks to turn back on its last frame; a turn back by command shows only in the
  // outcome of the pass it ended, which the first frames of the repeat back carry.
  const runtime::PassOutcome* last = s.last_outcome.get();
  if (s.processed && r.turn_back && s.pass != turned_back_) {
    turn_backs_m_.push_back(driven_);
    turned_back_ = s.pass;
  } else if (last && last->code == runtime::StopCode::kTurnedBack && last->pass != s.pass &&
             last->route == s.route && last->pass != turned_back_) {
    turn_backs_m_.push_back(driven_);
    turned_back_ = last->pass;
  }
}

RepeatResult RepeatMetricsObserver::result() const {
  RepeatResult out;
  eval::RepeatSummary& s = out.summary;
  s.name = name_;
  s.completed = completed_;
  s.outcome = completed_          ? "completed"
              : !outcome_.empty() ? outcome_
                                  : "frame limit reached before the end of the route";
  s.handoffs = handoffs_;
  s.collisions = collisions_;
  s.obstacle_stops = obstacle_stops_;
  s.detours = detours_;
  s.closest_approach_m = closest_;
  s.rejoin_m = rejoin_;
  if (rejoin_ && !rejoined_) s.rejoin_m = std::numeric_limits<double>::infinity();
  eval::summarizeRepeat(samples_, s);
  out.gt = gt_;
  out.faults = faults_;
  out.track = passTrack(name_, gt_);
  for (const eval::RepeatSample& sample : samples_) {
    out.track.lateral.push_back(sample.lateral_true);
    out.track.heading_deg.push_back(sample.heading_true * kDeg);
    out.track.localized.push_back(sample.localized);
  }
  out.track.detouring = detouring_;
  out.track.obstacle_stops_m = obstacle_stops_m_;
  out.track.turn_backs_m = turn_backs_m_;
  const double n = double(std::max<std::size_t>(1, samples_.size()));
  out.track.stage_mean_ms = {{"extract", stage_sums_[0] / n},
                             {"odometry", stage_sums_[1] / n},
                             {"localize", stage_sums_[2] / n},
                             {"control", stage_sums_[3] / n}};
  return out;
}

RepeatLogObserver::RepeatLogObserver(const std::filesystem::path& file,
                                     const std::vector<io::StampedPose>& teach_gt)
    : csv_(std::make_unique<io::OutputFile>(file)),
      track_(groundTrack(teach_gt)),
      projector_(track_) {
  csv_->stream()
      << "frame,t,submap,localized,matches,inliers,quality,est_x,est_y,est_theta,est_lateral,"
         "est_heading,true_x,true_y,true_z,true_yaw,true_lateral,true_heading,true_s,v,omega,"
         "state,handoff,handoff_waited,extract_ms,odometry_ms,localize_ms,control_ms,total_ms,"
         "render_ms,experience_inliers,experiences_selected,carried,reason,status,obstacle_state,"
         "obstacle_distance,obstacle_points,true_obstacle_clearance,true_collisions,detour_offset,"
         "obstacle_check_ms,detour_plan_ms,vo_state,predicted_distance,vo_reason,image_noise,"
         "image_gain,denoised\n";
}

RepeatLogObserver::~RepeatLogObserver() {
  try {
    if (frames_ > 0) csv_->commit();  // the pass ran: its log replaces the last one
  } catch (...) {  // a destructor must not throw: the old log stays, the temporary goes
  }
}

void RepeatLogObserver::onSnapshot(const runtime::SnapshotPtr& s) {
  if (!s->frame || !s->repeat || !s->truth) return;
  const bool skipped = !s->processed && !s->frame_fault.empty();
  if (!s->processed && !skipped) return;  // not a frame of the pass
  const navigation::RepeatFrame& r = *s->repeat;
  const FrameTruth truth = projector_.project(s->truth->T_w_v);
  const geometry::Vec3 p = s->truth->T_w_v.translation();
  const runtime::StageTimes& t = s->times;
  const std::string why = skipped ? "frame skipped: " + s->frame_fault : r.localization_reason;
  const std::string reason = why + " " + (s->mode == runtime::Mode::kStopped ? s->stop_reason : "");
  char line[1024];
  char obstacle[640];
  const navigation::ObstacleStatus& o = r.obstacle;
  const std::optional<double>& clearance = s->truth->obstacle_clearance_m;
  char detour[96] = ",,,";  // a skipped frame was not checked
  if (!skipped)
    std::snprintf(detour, sizeof detour, ",%.3f,%.3f,%.3f", o.detour_offset, o.check_ms, o.plan_ms);
  char vo[320] = ",,,,,,";
  if (!skipped)
    std::snprintf(vo, sizeof vo, ",%s,%.3f,\"%s\",%.2f,%.2f,%d", navigation::toString(r.vo_state),
                  r.predicted_distance, r.vo_reason.c_str(), r.image_noise, r.image_gain,
                  r.denoised);
  std::snprintf(obstacle, sizeof obstacle, ",%s,%s,%d,%s,%zu%s%s\n",
                skipped ? "" : std::string(navigation::toString(o.state)).c_str(),
                !skipped && o.distance_m ? std::to_string(*o.distance_m).c_str() : "",
                skipped ? 0 : o.points, clearance ? std::to_string(*clearance).c_str() : "",
                s->truth->collisions, detour, vo);
  if (skipped) {  // what happened to it: no pose, no localization, only the truth
    std::snprintf(line, sizeof(line),
                  "%zu,%.3f,,,,,,,,,,,%.4f,%.4f,%.4f,%.5f,%.4f,%.5f,%.3f,%.4f,%.4f,%s,,,,,,,,"
                  "%.2f,,,,\"%s\",skipped_fault",
                  frames_++, s->stamp, p.x(), p.y(), p.z(), truth.yaw, truth.projection.lateral,
                  truth.heading_error, truth.projection.s, s->command.v, s->command.omega,
                  std::string(navigation::toString(r.state)).c_str(), t.source_ms, reason.c_str());
  } else {
    std::snprintf(
        line, sizeof(line),
        "%zu,%.3f,%lld,%d,%d,%d,%.3f,%.4f,%.4f,%.5f,%.4f,%.5f,%.4f,%.4f,%.4f,%.5f,%.4f,"
        "%.5f,%.3f,%.4f,%.4f,%s,%d,%d,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%d,%d,%d,\"%s\",processed",
        frames_++, s->stamp, static_cast<long long>(r.submap.value), r.localized, r.matches,
        r.inliers, r.quality, r.pose_p.x, r.pose_p.y, r.pose_p.theta, r.lateral_error,
        r.heading_error, p.x(), p.y(), p.z(), truth.yaw, truth.projection.lateral,
        truth.heading_error, truth.projection.s, s->command.v, s->command.omega,
        std::string(navigation::toString(r.state)).c_str(), r.handoff, r.handoff_waited,
        t.extract_ms, t.odometry_ms, t.localize_ms, t.control_ms, t.pipeline_ms, t.source_ms,
        r.experience_inliers, r.experiences_selected, r.carried, reason.c_str());
  }
  csv_->stream() << line << obstacle;
  csv_->checkWritten();
}

}  // namespace vtr::observers
