#pragma once
// Whether visual odometry can be trusted on a repeat, and what the vehicle does when it
// cannot (design.md section 4, "VO state"). The command the pipeline sent is known, so the
// motion it makes the vehicle do is predicted (a unicycle, held over the frame's dt, with
// tolerances for slip, for the command's change and for how far the vehicle's last measured
// velocity was from the command: odometry::MotionPrior); VO searches around
// that prediction, refuses a fit that disagrees with it or is poorly constrained, and
// predicts by it instead (visual_odometry.hpp). Per frame the VO state is
//
//   tracked    VO measured the motion
//   predicted  the motion came from the command (VO refused its fit or had none)
//   lost       more than max_predicted_m driven on prediction without a localized frame:
//              the command is zero until VO tracks or the map localizes again; lost for
//              lost_timeout_s, the pass stops (stop reason localization_lost).
//
// A frame that is not localized counts its distance against the route manager's
// max_unlocalized_distance whether VO measured it or the command predicted it.
#include "vtr/control/velocity_command.hpp"
#include "vtr/geometry/se3.hpp"
#include "vtr/odometry/frame_estimate.hpp"
#include "vtr/odometry/motion_prior.hpp"

namespace vtr::navigation {

enum class VoState { kTracked, kPredicted, kLost };
const char* toString(VoState state);

struct OdometryWatchConfig {
  /// Search around, check against and predict by the commanded motion (false: VO on its
  /// own, constant velocity, and no lost state).
  bool use_command = true;
  /// Tolerances of the predicted motion, per frame: a noise floor plus a fraction of the
  /// motion (slip), plus the change of the command since the frame before (it may take
  /// effect at any time during the frame).
  double along_noise_m = 0.02;
  double slip_speed_fraction = 0.25;  ///< of |v| dt
  double lateral_noise_m = 0.02;
  double lateral_slip_fraction = 0.15;  ///< of |v| dt: sideways skid
  double yaw_noise_deg = 0.6;
  double yaw_slip_fraction = 0.3;  ///< of |omega| dt
  double yaw_rate_slip = 0.1;      ///< rad/s: turning while commanded straight (skid, slope)
  /// Driven on prediction since VO last tracked or the map last localized, before lost.
  double max_predicted_m = 3.0;
  /// Lost this long (standing, command zero): the pass stops.
  double lost_timeout_s = 10.0;
};

/// Frames per VO state over a pass.
struct VoStateCounts {
  std::size_t tracked = 0, predicted = 0, lost = 0;
};

class OdometryWatch {
 public:
  OdometryWatch(const OdometryWatchConfig& config, const geometry::Transform& T_v_c);

  /// The motion the last command makes over dt (s): VO's prior for the next frame.
  odometry::MotionPrior prior(double dt) const;
  /// The command sent on this frame (zero while held, stopped or lost).
  void commanded(const control::VelocityCommand& command);
  /// A frame of the pass: its VO status, whether the map localized it, the vehicle's motion
  /// T_vprev_v and its dt. Returns the frame's VO state. The motion VO measured widens the
  /// next prior's tolerances by how far it was from the command (the vehicle still slowing
  /// from a pass before, a command it has not caught up with).
  VoState observe(odometry::TrackingStatus status, bool localized,
                  const geometry::Transform& T_vprev_v, double dt);

  VoState state() const { return state_; }
  double predictedDistance() const { return predicted_m_; }
  double lostSeconds() const { return lost_s_; }
  bool timedOut() const { return state_ == VoState::kLost && lost_s_ >= config_.lost_timeout_s; }
  const VoStateCounts& counts() const { return counts_; }

 private:
  OdometryWatchConfig config_;
  geometry::Transform T_v_c_;
  control::VelocityCommand last_, before_;
  control::VelocityCommand measured_;  ///< the vehicle's velocity by VO, last tracked frame
  VoState state_ = VoState::kTracked;
  double predicted_m_ = 0.0;
  double lost_s_ = 0.0;
  VoStateCounts counts_;
};

}  // namespace vtr::navigation
