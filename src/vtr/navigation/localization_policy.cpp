#include "vtr/navigation/localization_policy.hpp"

#include "vtr/navigation/submap_localizer_adapter.hpp"

namespace vtr::navigation {

LocalizationPolicy::LocalizationPolicy(const RepeatConfig& config, const camera::StereoRig& rig,
                                       const geometry::Transform& T_v_c,
                                       std::unique_ptr<MapLocalizer> localizer)
    : config_(config),
      T_c_v_(T_v_c.inverse()),
      localizer_(localizer ? std::move(localizer)
                           : std::make_unique<SubmapLocalizerAdapter>(rig, config.localization)),
      selector_(config.experiences),
      close_guard_(config.localization),
      gate_refusals_(config.localization, config.relocalize_after_refusals),
      odometry_(config.odometry, T_v_c) {}

void LocalizationPolicy::beginStart(std::vector<StartCandidate> candidates,
                                    const geometry::Transform& T_ms_c0) {
  search_ = std::make_unique<StartSearch>(std::move(candidates), T_ms_c0, T_c_v_.inverse(),
                                          config_.start);
}

StartOutcome LocalizationPolicy::startStep(const TrackedFrame& frame) {
  StartOutcome outcome = search_->step(frame, *localizer_);
  if (outcome.state == StartOutcome::State::kFound) {
    T_m_c_ = outcome.T_ms_c;
    close_guard_.anchor(T_m_c_);
    started_ = true;
    last_localized_ = true;
  }
  if (outcome.state != StartOutcome::State::kSearching) search_.reset();
  return outcome;
}

void LocalizationPolicy::enterSubmap(
    std::shared_ptr<const map::Submap> submap,
    std::vector<std::shared_ptr<const map::SubmapExperience>> experiences) {
  selector_.setSubmap(submap, std::move(experiences));
  localizer_->setSubmap(std::move(submap));
  tracked_matches_.forgetLandmarkIndices();
}

void LocalizationPolicy::moveTo(const geometry::Transform& T_mnew_mold) {
  T_m_c_ = T_mnew_mold * T_m_c_;  // T_mnew_c = T_mnew_mold * T_mold_c
  tracked_matches_.moveTo(T_mnew_mold);
  close_guard_.moveTo(T_mnew_mold);
}

PolicyFrame LocalizationPolicy::localize(const TrackedFrame& tracked, double unlocalized_distance,
                                         double dt) {
  const geometry::Transform& T_prev_c = tracked.estimate.T_prev_c;
  const geometry::Transform prior = T_m_c_ * T_prev_c;  // T_m_c = T_m_c_prev * T_prev_c
  PolicyFrame out;
  if (std::shared_ptr<const map::Submap> landmarks = selector_.select(tracked.frame)) {
    localizer_->setSubmap(std::move(landmarks));
    tracked_matches_.forgetLandmarkIndices();  // indices of another set, the same frame m
  }
  const bool relocalizing =
      (!last_localized_ && unlocalized_distance > config_.relocalize_after_m) ||
      gate_refusals_.relocalize();
  const std::vector<odometry::TrackId>& tracks = tracked.estimate.track_ids;
  const bool carry = config_.localization.carry_matches;
  out.result = localizer_->localize(
      tracked.frame, prior, relocalizing,
      carry ? tracked_matches_.carried(tracks) : std::vector<localization::CarriedMatch>{});
  close_guard_.propagate(T_prev_c);
  close_guard_.check(out.result, prior);
  gate_refusals_.observe(out.result, prior);
  if (carry) tracked_matches_.update(tracks, out.result);
  selector_.observe(out.result);
  T_m_c_ = out.result.localized ? out.result.T_m_c : prior;  // VO alone when not localized
  last_localized_ = out.result.localized;
  out.T_m_c = T_m_c_;
  // Distance the vehicle origin moved: |r| of T_v_prev_v = T_v_c T_prev_c T_c_v.
  out.T_vprev_v = T_c_v_.inverse() * T_prev_c * T_c_v_;
  out.distance_step = out.T_vprev_v.translation().norm();
  for (const auto& [pass, n] : selector_.lastInliers())
    if (pass != map::kTeachPass) out.experience_inliers += n;
  out.experiences_selected =
      selector_.blocks().empty() ? 0 : static_cast<int>(selector_.blocks().size()) - 1;
  out.vo_state =
      odometry_.observe(tracked.estimate.status, out.result.localized, out.T_vprev_v, dt);
  out.predicted_distance = odometry_.predictedDistance();
  return out;
}

std::optional<odometry::MotionPrior> LocalizationPolicy::motionPrior(double dt) const {
  if (!config_.odometry.use_command || !started_) return std::nullopt;
  return odometry_.prior(dt);
}

}  // namespace vtr::navigation
