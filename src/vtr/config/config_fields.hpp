#pragma once
// The one table of every config key: for each struct, one `fields` function lists its keys
// in file order with their valid range and one-line comment, its nested structs as
// sections, and its cross-field rules. Reading (yaml_reader.hpp), writing (yaml_writer.hpp)
// and the tests all walk this table, so a new config field is one line here.
//
// A visitor V provides:
//   v.field(key, value, Range, comment)        a number (double, int, unsigned, size_t)
//   v.field(key, value, comment)               a bool, or a number of any value
//   v.field(key, value, kEnumNames, comment)   an enum, by name
//   v.section(key, comment, [&] { fields(v, nested); })
//   v.check([&] { return validationError(c); })  "KEY PROBLEM" relative to the section
//   v.marker(key, version, comment)            the file's format marker (top level)
#include <array>
#include <string_view>

#include "vtr/config/extra_checks.hpp"
#include "vtr/config/field_range.hpp"
#include "vtr/runtime/runtime_config.hpp"

namespace vtr::config {

/// Format version written as `vtr_config: 1`; optional when reading.
inline constexpr int kConfigVersion = 1;

template <class E>
struct EnumName {
  std::string_view name;
  E value;
};

inline constexpr std::array<EnumName<vision::FeatureType>, 2> kFeatureTypes{
    {{"orb", vision::FeatureType::kOrb}, {"orb-upright", vision::FeatureType::kOrbUpright}}};
inline constexpr std::array<EnumName<vision::StereoMethod>, 2> kStereoMethods{
    {{"patch", vision::StereoMethod::kPatch}, {"descriptor", vision::StereoMethod::kDescriptor}}};
inline constexpr std::array<EnumName<runtime::FrameDelivery>, 2> kFrameDeliveries{
    {{"newest_wins", runtime::FrameDelivery::kNewestWins},
     {"every_frame", runtime::FrameDelivery::kEveryFrame}}};

template <class V>
void fields(V& v, vision::OrbConfig& c) {
  v.field("max_features", c.max_features, atLeast(1), "detector candidates before bucketing");
  v.field("scale_factor", c.scale_factor, openClosed(1.0, 4.0), "scale between pyramid levels");
  v.field("levels", c.levels, closed(1, 16), "pyramid levels");
  v.field("fast_threshold", c.fast_threshold, closed(0, 255),
          "FAST corner threshold (grey levels)");
  v.field("edge_threshold", c.edge_threshold, atLeast(0), "border without features (px)");
  v.field("patch_size", c.patch_size, atLeast(2), "descriptor patch (px)");
}

template <class V>
void fields(V& v, vision::GridConfig& c) {
  v.field("cols", c.cols, atLeast(1), "grid columns");
  v.field("rows", c.rows, atLeast(1), "grid rows");
  v.field("per_cell", c.per_cell, atLeast(1), "strongest keypoints kept per cell");
  v.field("fill_per_cell", c.fill_per_cell, atLeast(0),
          "a cell the detector leaves with fewer keypoints gets FAST corners of its own up "
          "to this many; 0 = off");
  v.field("fill_threshold", c.fill_threshold, closed(0, 255),
          "FAST threshold of the fill (grey levels)");
}

template <class V>
void fields(V& v, vision::PatchStereoConfig& c) {
  v.field("min_disparity", c.min_disparity, atLeast(0), "px");
  v.field("max_disparity", c.max_disparity, closed(1, 255), "px");
  v.field("half_window", c.half_window, closed(1, 7), "SAD patch half size (4 = 9x9)");
  v.field("uniqueness", c.uniqueness, openClosed(0.0, 1.0),
          "best cost must be below this share of the runner-up");
  v.field("max_mean_sad", c.max_mean_sad, atLeast(0), "per pixel, on 8-bit images");
  v.field("left_right_tolerance", c.left_right_tolerance, atLeast(0), "px");
  v.check([&] { return disparityRangeError(c); });
}

template <class V>
void fields(V& v, vision::StereoMatchConfig& c) {
  v.field("min_disparity", c.min_disparity, positive(), "px; smaller is too far to triangulate");
  v.field("max_disparity", c.max_disparity, positive(), "px");
  v.field("row_tolerance_px", c.row_tolerance_px, atLeast(0.0), "at octave 0, scaled per octave");
  v.field("max_distance", c.max_distance, closed(0, 256), "Hamming");
  v.field("ratio", c.ratio, openClosed(0.0, 1.0), "best / second best descriptor distance");
  v.field("left_right_check", c.left_right_check, "match back from right to left");
  v.field("sad_half_window", c.sad_half_window, atLeast(1), "subpixel SAD patch half size");
  v.field("refine_search_px", c.refine_search_px, closed(1, 7),
          "integer disparities tried around the match");
  v.check([&] { return disparityRangeError(c); });
}

template <class V>
void fields(V& v, vision::StereoExtractorConfig& c) {
  v.field("feature_type", c.feature_type, kFeatureTypes, "keypoint detector and descriptor");
  v.section("orb", "ORB detector", [&] { fields(v, c.orb); });
  v.section("grid", "spreads left keypoints over the image", [&] { fields(v, c.grid); });
  v.field("method", c.method, kStereoMethods,
          "stereo matching: SAD patch search, or descriptors in both images");
  v.section("patch", "method patch: SAD search along the row", [&] { fields(v, c.patch); });
  v.section("stereo", "method descriptor: descriptor matching along the row",
            [&] { fields(v, c.stereo); });
  v.field("pixel_sigma", c.pixel_sigma, positive(), "px, for the triangulation covariance");
}

template <class V>
void fields(V& v, odometry::OdometryConfig& c) {
  v.field("search_radius_px", c.search_radius_px, positive(),
          "search radius around the motion-prior prediction (px)");
  v.field("search_radius_lost_px", c.search_radius_lost_px, positive(),
          "wider radius when the prior failed (px)");
  v.field("max_descriptor_distance", c.max_descriptor_distance, closed(0, 256), "Hamming");
  v.field("match_ratio", c.match_ratio, openClosed(0.0, 1.0), "best / second best for a match");
  v.field("ransac_iterations", c.ransac_iterations, atLeast(1), "RANSAC iterations");
  v.field("ransac_threshold_px", c.ransac_threshold_px, positive(),
          "RANSAC inlier threshold (px, left and right images)");
  v.field("min_inliers", c.min_inliers, atLeast(3), "fewest inliers for a tracked frame");
  v.field("refine_iterations", c.refine_iterations, atLeast(0), "Gauss-Newton iterations");
  v.field("cauchy_scale_px", c.cauchy_scale_px, positive(), "Cauchy loss scale (px)");
  v.field("keyframe_min_translation_m", c.keyframe_min_translation_m, atLeast(0.0),
          "new keyframe after this translation (m)");
  v.field("keyframe_min_rotation_deg", c.keyframe_min_rotation_deg, atLeast(0.0),
          "new keyframe after this rotation (deg)");
  v.field("keyframe_min_match_fraction", c.keyframe_min_match_fraction, closed(0.0, 1.0),
          "new keyframe when fewer of its features are matched");
  v.field("max_depth_m", c.max_depth_m, positive(), "farther points are not used for motion (m)");
  v.field("subpixel_refinement", c.subpixel_refinement,
          "refine matches to subpixel against the keyframe image (KLT)");
  v.field("random_seed", c.random_seed, "RANSAC seed");
}

template <class V>
void fields(V& v, map::GroundPlaneConfig& c) {
  v.field("sigma_m", c.sigma_m, positive(), "weight w_i = 1 / (d_i + sigma) (m)");
  v.field("tau_m", c.tau_m, positive(),
          "landmarks farther than this from every reference position get w = 0 (m)");
  v.field("min_weighted_landmarks", c.min_weighted_landmarks, atLeast(3),
          "fewest landmarks with w > 0 for a fit; fewer falls back to the vehicle poses");
  v.field("min_spread_ratio", c.min_spread_ratio, closedOpen(0.0, 1.0),
          "middle / largest eigenvalue below this is all on a line");
  v.field("max_normal_tilt_deg", c.max_normal_tilt_deg, openClosed(0.0, 90.0),
          "a normal tilted more than this from the vehicle up axis is a wall (deg)");
}

template <class V>
void fields(V& v, map::SubmapBuilderConfig& c) {
  v.field("min_spacing_m", c.min_spacing_m, positive(),
          "minimum distance between reference vehicle poses (m)");
  v.field("path_length_m", c.path_length_m, positive(),
          "a submap is finished when its path reaches this (m, at least 2 * min_spacing_m)");
  v.field("overlap", c.overlap, closed(0.0, 0.9), "fraction of the path kept for the next submap");
  v.field("min_track_frames", c.min_track_frames, atLeast(1),
          "landmarks seen in fewer frames are dropped");
  v.field("max_landmarks", c.max_landmarks, atLeast(0), "most landmarks per submap; 0 = no cap");
  v.section("plane", "weighted ground-plane fit", [&] { fields(v, c.plane); });
  v.check([&] { return map::validationError(c); });
}

template <class V>
void fields(V& v, localization::LandmarkMatchConfig& c) {
  v.field("search_radius_px", c.search_radius_px, positive(), "search radius while tracking (px)");
  v.field("max_distance", c.max_distance, closed(0, 256), "Hamming, of 256 bits for ORB");
  v.field("ratio", c.ratio, openClosed(0.0, 1.0), "best < ratio * second best");
  v.field("min_depth_m", c.min_depth_m, atLeast(0.0), "m");
  v.field("max_depth_m", c.max_depth_m, positive(), "m");
  v.field("disparity_gate_px", c.disparity_gate_px, atLeast(0.0),
          "disparity within gate_px + gate_ratio * predicted disparity");
  v.field("disparity_gate_ratio", c.disparity_gate_ratio, atLeast(0.0), "see disparity_gate_px");
  v.field("max_candidates", c.max_candidates, atLeast(0),
          "match at most this many landmarks, evenly spread; 0 = all");
}

template <class V>
void fields(V& v, localization::LandmarkRansacConfig& c) {
  v.field("max_iterations", c.max_iterations, atLeast(1), "RANSAC samples at most");
  v.field("min_iterations", c.min_iterations, atLeast(1), "RANSAC samples at least");
  v.field("confidence", c.confidence, open(0.0, 1.0),
          "stop when an all-inlier sample is this likely");
  v.field("threshold_px", c.threshold_px, positive(), "on |(u, v, uR) residual| (px)");
  v.field("rigidity_tol_m", c.rigidity_tol_m, atLeast(0.0),
          "pairwise distances may differ by tol_m + tol_ratio * distance");
  v.field("rigidity_tol_ratio", c.rigidity_tol_ratio, atLeast(0.0), "see rigidity_tol_m");
  v.field("local_iterations", c.local_iterations, atLeast(0),
          "Gauss-Newton steps per local optimisation");
  v.field("local_max_points", c.local_max_points, atLeast(0),
          "local optimisation on at most this many inliers; 0 = all");
  v.field("cauchy_scale_px", c.cauchy_scale_px, positive(), "Cauchy loss scale (px)");
}

template <class V>
void fields(V& v, localization::LocalizationConfig& c) {
  v.section("match", "landmark matching (normal mode)", [&] { fields(v, c.match); });
  v.field("narrow_search_radius_px", c.narrow_search_radius_px, atLeast(0.0),
          "tried first while tracking (px); 0 = off");
  v.field("final_search_radius_px", c.final_search_radius_px, atLeast(0.0),
          "re-match around the estimate with all landmarks (px); 0 = off");
  v.field("search_max_candidates", c.search_max_candidates, atLeast(0),
          "landmarks matched in the first search per landmark set (teach, each experience), evenly "
          "spread; 0 = all");
  v.field("relocalize_search_radius_px", c.relocalize_search_radius_px, positive(),
          "search radius after a dropout (px)");
  v.section("ransac", "robust pose from landmark matches", [&] { fields(v, c.ransac); });
  v.field("refine_iterations", c.refine_iterations, atLeast(0), "final Gauss-Newton iterations");
  v.field("cauchy_scale_px", c.cauchy_scale_px, positive(), "Cauchy loss scale (px)");
  v.field("min_inliers", c.min_inliers, atLeast(3), "fewest inliers while tracking");
  v.field("close_min_inliers", c.close_min_inliers, atLeast(3),
          "fewer inliers accepted while tracking when the correction is within the close "
          "gates; >= min_inliers: off");
  v.field("close_gate_m", c.close_gate_m, positive(), "see close_min_inliers (m)");
  v.field("close_gate_deg", c.close_gate_deg, positive(), "see close_min_inliers (deg)");
  v.field("relocalize_min_inliers", c.relocalize_min_inliers, atLeast(3),
          "fewest inliers after a dropout");
  v.field("carry_matches", c.carry_matches,
          "repeat: an inlier stays matched to its landmark along its VO track");
  v.field("max_rms_px", c.max_rms_px, positive(), "RMS of the inlier residuals at most (px)");
  v.field("gate_m", c.gate_m, positive(), "largest accepted correction of the prior (m)");
  v.field("gate_deg", c.gate_deg, positive(), "largest accepted correction of the prior (deg)");
  v.field("relocalize_gate_m", c.relocalize_gate_m, positive(), "gate after a dropout (m)");
  v.field("relocalize_gate_deg", c.relocalize_gate_deg, positive(), "gate after a dropout (deg)");
  v.field("search_radius_px", c.search_radius_px, positive(),
          "start search: radius around each start hypothesis (px), all candidates");
  v.field(
      "search_min_ransac_inliers", c.search_min_ransac_inliers, atLeast(3),
      "start search: smallest RANSAC fit re-matched and checked against relocalize_min_inliers");
  v.field("seed", c.seed, "RANSAC seed (reseeded per frame)");
  v.check([&] { return localization::validationError(c); });
}

template <class V>
void fields(V& v, control::PathTrackerConfig& c) {
  v.field("nominal_speed", c.nominal_speed, positive(), "m/s on a straight path, small errors");
  v.field("min_speed", c.min_speed, atLeast(0.0),
          "m/s, floor of the schedule, at most nominal_speed");
  v.field("max_accel", c.max_accel, positive(), "m/s^2, limit on increasing |v|");
  v.field("max_decel", c.max_decel, positive(), "m/s^2, limit on decreasing |v|");
  v.field("stop_decel", c.stop_decel, positive(), "m/s^2, stop profile at the path end");
  v.field("max_omega", c.max_omega, positive(), "rad/s, |omega| limit");
  v.field("max_lateral_accel", c.max_lateral_accel, positive(),
          "m/s^2, |v| <= sqrt(max_lateral_accel / |kappa|)");
  v.field("curvature_lookahead", c.curvature_lookahead, atLeast(0.0),
          "m ahead searched for the largest |kappa|");
  v.field("lateral_slowdown", c.lateral_slowdown, positive(),
          "m, speed factor (1 - |e_y| / lateral_slowdown)");
  v.field("heading_slowdown", c.heading_slowdown, positive(),
          "rad, speed factor (1 - |e_theta| / heading_slowdown)");
  v.field("min_error_speed_factor", c.min_error_speed_factor, openClosed(0.0, 1.0),
          "floor of the error speed factor");
  v.field("k_lateral", c.k_lateral, positive(), "1/m^2, steering gain on e_y");
  v.field("k_heading", c.k_heading, positive(), "1/m, on e_theta; 2 sqrt(k_lateral) = critical");
  v.field("min_curvature_denominator", c.min_curvature_denominator, openClosed(0.0, 1.0),
          "clamp of (1 - kappa e_y) near the singularity");
  v.field("goal_tolerance", c.goal_tolerance, positive(), "m, done this close to the path end");
  v.field("search_window", c.search_window, atLeast(1),
          "segments searched either side of the last closest one");
  v.check([&] { return control::validationError(c); });
}

template <class V>
void fields(V& v, navigation::RouteManagerConfig& c) {
  v.field("max_unlocalized_distance", c.max_unlocalized_distance, positive(),
          "m driven on VO alone before a stop");
  v.field("max_lateral_error", c.max_lateral_error, positive(), "m from the reference path");
  v.field("max_heading_error", c.max_heading_error, positive(), "rad");
  v.field("end_tolerance", c.end_tolerance, positive(),
          "m before the last pose that counts as arrived; keep >= tracker.goal_tolerance");
  v.field("search_window", c.search_window, atLeast(1),
          "segments searched either side of the last closest one");
  v.check([&] { return navigation::validationError(c); });
}

template <class V>
void fields(V& v, navigation::StartSearchConfig& c) {
  v.field("max_frames", c.max_frames, atLeast(1), "frames standing still before a refusal");
  v.field("hypotheses_per_frame", c.hypotheses_per_frame, atLeast(1), "searches per frame");
  v.field("neighbours", c.neighbours, atLeast(0),
          "submaps either side of the start submap also searched");
  v.field("lateral_m", c.lateral_m, atLeast(0.0),
          "start hypotheses moved across the path in steps of this (m)");
  v.field("lateral_steps", c.lateral_steps, closed(0, 10), "steps either side of the path");
  v.field("heading_deg", c.heading_deg, atLeast(0.0), "and turned in steps of this (deg)");
  v.field("heading_steps", c.heading_steps, closed(0, 10), "steps either way");
  v.field("agree_min_inliers", c.agree_min_inliers, atLeast(3),
          "two frames that agree, each with at least this many inliers, also start");
  v.field("agree_m", c.agree_m, positive(), "agreement in translation (m)");
  v.field("agree_deg", c.agree_deg, positive(), "agreement in rotation (deg)");
  v.check([&] { return navigation::validationError(c); });
}

template <class V>
void fields(V& v, navigation::ExperienceConfig& c) {
  v.field("record", c.record, "store this pass's experience of each submap it drives through");
  v.field("select", c.select, closed(0, 16),
          "stored experiences matched per frame besides the teach (0 = teach only)");
  v.field("max_per_submap", c.max_per_submap, atLeast(1),
          "repeat experiences kept per submap; the least useful is dropped beyond it");
  v.field("dead_reckon_limit_m", c.dead_reckon_limit_m, atLeast(0.0),
          "frames on VO alone are stored up to this far past a localized one (m) ...");
  v.field("max_reacquire_correction_m", c.max_reacquire_correction_m, positive(),
          "... if the next localization corrects VO by at most this (m)");
  v.field("min_usable_fraction", c.min_usable_fraction, closed(0.0, 1.0),
          "share of a submap's frames with a good pose needed to store its experience");
  v.field("min_landmarks", c.min_landmarks, atLeast(3), "fewest landmarks of a stored experience");
  v.field("max_landmarks", c.max_landmarks, atLeast(3), "most landmarks stored (most observed)");
  v.field("min_track_frames", c.min_track_frames, atLeast(1),
          "landmarks seen in fewer frames are not stored");
  v.field("reselect_frames", c.reselect_frames, atLeast(1),
          "experiences are selected again every this many frames");
  v.field("vote_distance", c.vote_distance, closed(0, 256),
          "a frame feature votes for an experience with a descriptor this close (Hamming)");
  v.field("vote_features", c.vote_features, atLeast(1), "frame features that vote");
  v.field("success_weight", c.success_weight, atLeast(0.0),
          "weight of recent success along the pass against the vote share");
  v.check([&] { return navigation::validationError(c); });
}

/// Only the start of a repeat; its tracker, route and localization are sections of their own.
template <class V>
void fields(V& v, navigation::RepeatConfig& c) {
  v.field("max_start_distance_m", c.max_start_distance_m, positive(),
          "refuse a start farther than this from the path (m)");
  v.field("relocalize_after_m", c.relocalize_after_m, atLeast(0.0),
          "after a dropout, the wide relocalizing search only once this far on VO alone (m)");
  v.field("relocalize_after_refusals", c.relocalize_after_refusals, atLeast(0),
          "frames in a row whose well-supported fit was refused only by the tracking gate, "
          "with the same correction, before the next relocalizes (the prior is wrong); 0 = "
          "never");
  v.field("preload_timeout_s", c.preload_timeout_s, positive(),
          "longest a handoff waits for the next submap's preload (s); then a stop, map "
          "unusable");
  v.section("start", "the start search while the vehicle stands still",
            [&] { fields(v, c.start); });
  v.section("experiences", "experiences: what a pass stores and what it localizes against",
            [&] { fields(v, c.experiences); });
}

template <class V>
void fields(V& v, runtime::SensorFaultConfig& c) {
  v.field("enabled", c.enabled, "check every frame before a pass sees it");
  v.field("black_mean", c.black_mean, closed(0.0, 255.0),
          "an image with a mean grey level below this is black");
  v.field("saturated_mean", c.saturated_mean, closed(0.0, 255.0), "... above this, saturated");
  v.field("detect_frozen", c.detect_frozen,
          "an image byte-identical to the camera's previous one is frozen");
  v.field("max_bad_frames", c.max_bad_frames, atLeast(0),
          "bad frames in a row skipped (last command held); one more stops the pass");
  v.field("max_bad_s", c.max_bad_s, atLeast(0.0),
          "the pass also stops once frames were bad this long since a good one (s)");
  v.field("max_bad_stamps", c.max_bad_stamps, atLeast(0),
          "frames in a row refused for an out-of-order stamp; one more stops the pass");
  v.check([&] { return runtime::validationError(c); });
}

template <class V>
void fields(V& v, runtime::RuntimeConfig& c) {
  v.field("delivery", c.delivery, kFrameDeliveries,
          "frame delivery: drop late frames (camera) or wait (recording)");
  v.field("watchdog_s", c.watchdog_s, atLeast(0.0),
          "safety stop after this long without a frame while repeating (s); 0 = off");
  v.field("fixed_frame_dt_s", c.fixed_frame_dt_s, atLeast(0.0),
          "tracker dt of every frame for a source with a fixed period (s); 0 = from stamps");
  v.field("default_frame_dt_s", c.default_frame_dt_s, positive(),
          "tracker dt for the first frame after a start or resume (s)");
  v.field("max_frame_dt_s", c.max_frame_dt_s, positive(), "longer gaps are clamped to this (s)");
  v.field("command_timeout_s", c.command_timeout_s, positive(),
          "longest a command waits for the processing thread (s); then refused, never run");
  v.field("shutdown_timeout_s", c.shutdown_timeout_s, positive(),
          "longest the shutdown waits for the processing thread (s); observers get 0.4 s more");
  v.section("sensor_faults", "camera faults: black, saturated, frozen, missing, bad stamps",
            [&] { fields(v, c.sensor_faults); });
}

/// The whole file: one section per stage.
template <class V>
void fields(V& v, runtime::Config& c) {
  v.marker("vtr_config", kConfigVersion, "format version of this file");
  v.section("extractor", "stereo features: detector, bucketing grid, stereo matching",
            [&] { fields(v, c.front_end.extractor); });
  v.section("odometry", "stereo visual odometry", [&] { fields(v, c.front_end.odometry); });
  v.section("submap_builder", "teach: submaps and their ground planes",
            [&] { fields(v, c.teach.builder); });
  v.section("localization", "repeat: localization against a submap",
            [&] { fields(v, c.repeat.localization); });
  v.section("tracker", "repeat: path tracker speeds and steering gains",
            [&] { fields(v, c.repeat.tracker); });
  v.section("route_manager", "repeat: route following, handoffs and safety stops",
            [&] { fields(v, c.repeat.route); });
  v.section("repeat", "repeat: the start", [&] { fields(v, c.repeat); });
  v.section("runtime", "navigation runtime: frame delivery and timeouts",
            [&] { fields(v, c.runtime); });
}

}  // namespace vtr::config
