#include "vtr/odometry/visual_odometry.hpp"

#include <algorithm>
#include <chrono>
#include <random>

#include "vtr/odometry/frame_matcher.hpp"
#include "vtr/odometry/motion_ransac.hpp"
#include "vtr/odometry/pose_refiner.hpp"

namespace vtr::odometry {
namespace {

using Clock = std::chrono::steady_clock;
double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

}  // namespace

struct VisualOdometry::State {
  camera::StereoRig rig;
  OdometryConfig config;
  std::mt19937 rng;
  SubpixelTracker tracker;
  std::size_t frame_index = 0;
  std::uint64_t next_track = 1;
  int consecutive_failures = 0;

  vision::StereoFrame keyframe;
  std::vector<TrackId> keyframe_ids;
  std::size_t keyframe_strong = 0;  ///< keyframe features not from the cell fill
  geometry::Transform T_o_kf = geometry::Transform::Identity();
  geometry::Transform T_o_prev = geometry::Transform::Identity();
  geometry::Transform T_c_prev_velocity = geometry::Transform::Identity();

  std::vector<TrackId> newIds(std::size_t n) {
    std::vector<TrackId> ids(n);
    for (auto& id : ids) id = TrackId{next_track++};
    return ids;
  }

  void setKeyframe(const vision::StereoFrame& frame, const std::vector<TrackId>& ids,
                   const geometry::Transform& T_o_c) {
    keyframe = frame;
    keyframe_ids = ids;
    keyframe_strong = static_cast<std::size_t>(
        std::count_if(frame.features.begin(), frame.features.end(),
                      [](const vision::StereoFeature& f) { return !f.fill; }));
    T_o_kf = T_o_c;
  }

  bool needsNewKeyframe(const geometry::Transform& T_c_kf, int inliers) const {
    if (geometry::translationNorm(T_c_kf) >= config.keyframe_min_translation_m) return true;
    if (geometry::rotationAngle(T_c_kf) >= config.keyframe_min_rotation_deg * kDegToRad)
      return true;
    return inliers < config.keyframe_min_match_fraction * double(keyframe_strong);
  }

  /// The keyframe's strong features matched in `frame` within radius_px of where the prior
  /// puts them, refined to subpixel (out.matches and match_ms, added up over calls).
  std::vector<Correspondence> match(const vision::StereoFrame& frame,
                                    const geometry::Transform& prior_T_c_kf, double radius_px,
                                    FrameEstimate& out);
  std::optional<RansacResult> estimate(const std::vector<Correspondence>& cs,
                                       const geometry::Transform& prior, FrameEstimate& out);
  /// Why a fit is not to be trusted given the commanded motion (empty: trusted).
  std::string untrusted(const RansacResult& fit, const std::vector<Correspondence>& cs,
                        const geometry::Transform& T_prev_kf, const MotionPrior& prior) const;
  void continueFillTracks(const vision::StereoFrame& frame, const geometry::Transform& T_c_kf,
                          FrameEstimate& out) const;
};

std::vector<Correspondence> VisualOdometry::State::match(const vision::StereoFrame& frame,
                                                         const geometry::Transform& prior_T_c_kf,
                                                         double radius_px, FrameEstimate& out) {
  // The motion comes from the detector's strongest features alone; the fill features
  // of sparse cells (weaker corners) only continue their tracks under that motion.
  const FrameMatchConfig mc{radius_px, config.max_descriptor_distance, config.match_ratio,
                            config.max_depth_m, FeatureSubset::kStrong};
  const auto t0 = Clock::now();
  std::vector<Correspondence> cs = matchFrames(rig, keyframe, frame, prior_T_c_kf, mc);
  if (config.subpixel_refinement)
    refineCorrespondences(rig, keyframe.left_image, frame.left_image, tracker, cs);
  out.times.match_ms += ms(t0, Clock::now());
  out.matches = static_cast<int>(cs.size());
  return cs;
}

std::optional<RansacResult> VisualOdometry::State::estimate(const std::vector<Correspondence>& cs,
                                                            const geometry::Transform& prior,
                                                            FrameEstimate& out) {
  const auto t0 = Clock::now();
  const RansacConfig rc{config.ransac_iterations, config.ransac_threshold_px, config.min_inliers,
                        0};
  auto ransac = estimateMotionRansac(rig, cs, prior, rc, rng);
  const auto t1 = Clock::now();
  out.times.ransac_ms += ms(t0, t1);
  if (!ransac) return std::nullopt;
  const RefineConfig fc{config.refine_iterations, config.cauchy_scale_px, true, 1e-10};
  for (int round = 0; round < 2; ++round) {
    ransac->T_c_r = refinePose(rig, ransac->T_c_r, cs, ransac->inliers, fc).T_c_r;
    ransac->inliers = inlierIndices(rig, ransac->T_c_r, cs, config.ransac_threshold_px);
  }
  out.times.refine_ms += ms(t1, Clock::now());
  if (static_cast<int>(ransac->inliers.size()) < config.min_inliers) return std::nullopt;
  return ransac;
}

std::string VisualOdometry::State::untrusted(const RansacResult& fit,
                                             const std::vector<Correspondence>& cs,
                                             const geometry::Transform& T_prev_kf,
                                             const MotionPrior& prior) const {
  // Inliers bunched in a corner (a lit patch in the dark) constrain the motion poorly.
  constexpr int kGrid = 4;
  std::vector<bool> covered(kGrid * kGrid, false);
  for (int i : fit.inliers) {
    const int cx = std::clamp(int(cs[i].obs_c.u * kGrid / rig.width), 0, kGrid - 1);
    const int cy = std::clamp(int(cs[i].obs_c.v * kGrid / rig.height), 0, kGrid - 1);
    covered[cy * kGrid + cx] = true;
  }
  const int cells = static_cast<int>(std::count(covered.begin(), covered.end(), true));
  if (cells < config.min_inlier_cells)
    return "its " + std::to_string(fit.inliers.size()) + " inliers cover " + std::to_string(cells) +
           " of 16 image cells";
  // T_prev_c = T_prev_kf T_kf_c: the fit's motion since the last frame.
  const MotionDisagreement d = compare(prior, T_prev_kf * fit.T_c_r.inverse());
  if (d.ratio > 1.0) return "the fit is " + d.text();
  return {};
}

// Matches the fill features of the keyframe and the frame under the estimated motion
// and gives those consistent with it their keyframe feature's track id.
void VisualOdometry::State::continueFillTracks(const vision::StereoFrame& frame,
                                               const geometry::Transform& T_c_kf,
                                               FrameEstimate& out) const {
  constexpr double kFillRadiusPx = 8.0;  // around the prediction by the estimated motion
  const FrameMatchConfig mc{kFillRadiusPx, config.max_descriptor_distance, config.match_ratio,
                            config.max_depth_m, FeatureSubset::kFill};
  const std::vector<Correspondence> cs = matchFrames(rig, keyframe, frame, T_c_kf, mc);
  for (int i : inlierIndices(rig, T_c_kf, cs, config.ransac_threshold_px))
    out.track_ids[cs[i].cur] = keyframe_ids[cs[i].ref];
}

VisualOdometry::VisualOdometry(const camera::StereoRig& rig, const OdometryConfig& config)
    : state_(std::make_unique<State>()) {
  camera::validateOrThrow(rig, "visual odometry");
  state_->rig = rig;
  state_->config = config;
  state_->rng.seed(config.random_seed);
}

VisualOdometry::~VisualOdometry() = default;
VisualOdometry::VisualOdometry(VisualOdometry&&) noexcept = default;
VisualOdometry& VisualOdometry::operator=(VisualOdometry&&) noexcept = default;

FrameEstimate VisualOdometry::process(const vision::StereoFrame& frame, const MotionPrior* prior) {
  State& s = *state_;
  const auto t_start = Clock::now();
  FrameEstimate out;
  out.frame_index = s.frame_index++;
  out.timestamp = frame.timestamp;
  if (out.frame_index == 0) {
    out.status = TrackingStatus::kFirstFrame;
    out.track_ids = s.newIds(frame.size());
    s.setKeyframe(frame, out.track_ids, out.T_o_c);
    return out;
  }
  const geometry::Transform T_prev_kf = s.T_o_prev.inverse() * s.T_o_kf;
  // T_c_kf = T_c_prev T_prev_kf, T_c_prev from the command or from constant velocity.
  const geometry::Transform T_c_prev = prior ? prior->T_prev_c().inverse() : s.T_c_prev_velocity;
  const geometry::Transform prior_T_c_kf = T_c_prev * T_prev_kf;
  const bool lost = s.consecutive_failures > 0;
  std::string refused;  // why the last fit was not trusted
  auto check = [&](std::optional<RansacResult>& fit, const std::vector<Correspondence>& with) {
    if (!fit || !prior) return;
    refused = s.untrusted(*fit, with, T_prev_kf, *prior);
    if (!refused.empty()) fit.reset();
  };
  std::vector<Correspondence> cs = s.match(
      frame, prior_T_c_kf, lost ? s.config.search_radius_lost_px : s.config.search_radius_px, out);
  std::optional<RansacResult> est = s.estimate(cs, prior_T_c_kf, out);
  check(est, cs);
  if (!est && !lost) {
    // A sudden change of motion the constant-velocity prior cannot know (a ramp's edge
    // pitches the camera ~7 degrees, 50 px, in one frame at 0.2 m a frame): the wide window
    // on this frame at once, rather than predicting through and keying a wrong pose.
    refused.clear();
    cs = s.match(frame, prior_T_c_kf, s.config.search_radius_lost_px, out);
    est = s.estimate(cs, prior_T_c_kf, out);
    check(est, cs);
  }
  geometry::Transform T_c_kf = prior_T_c_kf;
  out.track_ids.assign(frame.size(), TrackId{});
  if (est) {
    T_c_kf = est->T_c_r;
    out.status = TrackingStatus::kTracked;
    out.inliers = static_cast<int>(est->inliers.size());
    for (int i : est->inliers) out.track_ids[cs[i].cur] = s.keyframe_ids[cs[i].ref];
    s.continueFillTracks(frame, T_c_kf, out);
    s.consecutive_failures = 0;
  } else {
    out.status = TrackingStatus::kPredicted;
    out.failure_reason =
        !refused.empty() ? "fit refused: " + refused
        : cs.size() < std::size_t(s.config.min_inliers)
            ? "too few matches (" + std::to_string(cs.size()) + ")"
            : "no consistent motion among " + std::to_string(cs.size()) + " matches";
    if (prior) out.failure_reason += "; predicted by the command";
    ++s.consecutive_failures;
  }
  for (auto& id : out.track_ids)
    if (id.value == 0) id = TrackId{s.next_track++};

  out.T_o_c = geometry::normalized(s.T_o_kf * T_c_kf.inverse());
  out.T_prev_c = s.T_o_prev.inverse() * out.T_o_c;
  if (est) s.T_c_prev_velocity = out.T_prev_c.inverse();
  s.T_o_prev = out.T_o_c;
  const bool reset = s.consecutive_failures >= 2;
  if ((est && s.needsNewKeyframe(T_c_kf, out.inliers)) || reset) {
    s.setKeyframe(frame, out.track_ids, out.T_o_c);
  }
  out.times.total_ms = ms(t_start, Clock::now());
  return out;
}

}  // namespace vtr::odometry
