#include "vtr/navigation/odometry_watch.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vtr::navigation {

const char* toString(VoState state) {
  switch (state) {
    case VoState::kTracked:
      return "tracked";
    case VoState::kPredicted:
      return "predicted";
    case VoState::kLost:
      return "lost";
  }
  return "unknown";
}

OdometryWatch::OdometryWatch(const OdometryWatchConfig& config, const geometry::Transform& T_v_c)
    : config_(config), T_v_c_(T_v_c) {}

odometry::MotionPrior OdometryWatch::prior(double dt) const {
  const OdometryWatchConfig& c = config_;
  // The command changed during the frame, or the vehicle had not caught up with it.
  const double dv = std::max(std::abs(last_.v - before_.v), std::abs(measured_.v - last_.v));
  const double dw =
      std::max(std::abs(last_.omega - before_.omega), std::abs(measured_.omega - last_.omega));
  odometry::MotionPrior p;
  p.T_v_c = T_v_c_;
  p.along_m = last_.v * dt;
  p.yaw_rad = last_.omega * dt;
  p.along_tolerance_m = c.along_noise_m + (c.slip_speed_fraction * std::abs(last_.v) + dv) * dt;
  p.lateral_tolerance_m = c.lateral_noise_m + c.lateral_slip_fraction * std::abs(last_.v) * dt;
  p.yaw_tolerance_rad = c.yaw_noise_deg * std::numbers::pi / 180.0 +
                        (c.yaw_rate_slip + c.yaw_slip_fraction * std::abs(last_.omega) + dw) * dt;
  return p;
}

void OdometryWatch::commanded(const control::VelocityCommand& command) {
  before_ = last_;
  last_ = command;
}

VoState OdometryWatch::observe(odometry::TrackingStatus status, bool localized,
                               const geometry::Transform& T_vprev_v, double dt) {
  const bool measured = status != odometry::TrackingStatus::kPredicted;
  const double distance_step = T_vprev_v.translation().norm();
  if (measured && dt > 0.0) {
    const geometry::Vec3 x = T_vprev_v.linear().col(0);
    measured_ = {T_vprev_v.translation().x() / dt, std::atan2(x.y(), x.x()) / dt};
  }
  if (measured || localized)
    predicted_m_ = 0.0;
  else
    predicted_m_ += distance_step;
  if (!config_.use_command)
    state_ = measured ? VoState::kTracked : VoState::kPredicted;
  else if (measured)
    state_ = VoState::kTracked;
  else
    state_ = predicted_m_ > config_.max_predicted_m ? VoState::kLost : VoState::kPredicted;
  lost_s_ = state_ == VoState::kLost ? lost_s_ + dt : 0.0;
  switch (state_) {
    case VoState::kTracked:
      ++counts_.tracked;
      break;
    case VoState::kPredicted:
      ++counts_.predicted;
      break;
    case VoState::kLost:
      ++counts_.lost;
      break;
  }
  return state_;
}

}  // namespace vtr::navigation
