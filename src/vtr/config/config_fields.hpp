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

// Upper bounds of the keys: every value in range runs on a 2-core robot (an ORB border of
// 100000 px made OpenCV allocate 60 GB, 2^31 RANSAC iterations gave no frame in 100 s).
// Each is far beyond what a tuned config uses and well short of what stalls a frame.
inline constexpr int kMaxFeatures = 20000;             ///< keypoints, inliers, points per frame
inline constexpr int kMaxBorderPx = 128;               ///< ORB edge_threshold and patch_size
inline constexpr int kMaxGridCells = 256;              ///< bucketing grid columns or rows
inline constexpr int kMaxFillPerCell = 100;            ///< FAST fill per grid cell
inline constexpr double kMaxDisparityPx = 4096.0;      ///< disparities and disparity gates
inline constexpr double kMaxPixelTolerancePx = 100.0;  ///< thresholds, loss scales, sigmas
inline constexpr double kMaxSearchRadiusPx = 2000.0;   ///< match search radii
inline constexpr int kMaxIterations = 10000;           ///< RANSAC samples
inline constexpr int kMaxRefineIterations = 100;       ///< Gauss-Newton steps
inline constexpr double kMaxDistanceM = 1000.0;        ///< gates, tolerances, spacings (m)
inline constexpr double kMaxDepthM = 10000.0;          ///< point depths (m)
inline constexpr double kMaxRouteM = 100000.0;         ///< distances along a route (m)
inline constexpr int kMaxLandmarks = 100000;           ///< landmarks per submap or experience
inline constexpr int kMaxTrackFrames = 1000;           ///< frames a landmark must be seen in
inline constexpr int kMaxFrames = 100000;              ///< counts of frames
inline constexpr int kMaxSearchWindow = 10000;         ///< path segments searched either side
inline constexpr double kMaxSpeed = 10.0;              ///< m/s
inline constexpr double kMaxAccel = 20.0;              ///< m/s^2
inline constexpr double kMaxOmega = 10.0;              ///< rad/s
inline constexpr double kMaxGain = 1000.0;             ///< steering gains
inline constexpr double kPi = 3.141592653589793;       ///< rad
inline constexpr double kMaxWaitS = 600.0;             ///< timeouts and fault durations (s)
inline constexpr double kMaxFrameDtS = 60.0;           ///< frame periods (s)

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
inline constexpr std::array<EnumName<navigation::ObstacleReaction>, 3> kObstacleReactions{
    {{"wait", navigation::ObstacleReaction::kWait},
     {"stop", navigation::ObstacleReaction::kStop},
     {"return_home", navigation::ObstacleReaction::kReturnHome}}};

template <class V>
void fields(V& v, vision::OrbConfig& c) {
  v.field("max_features", c.max_features, closed(1, kMaxFeatures),
          "detector candidates before bucketing");
  v.field("scale_factor", c.scale_factor, openClosed(1.0, 4.0), "scale between pyramid levels");
  v.field("levels", c.levels, closed(1, 16), "pyramid levels");
  v.field("fast_threshold", c.fast_threshold, closed(0, 255),
          "FAST corner threshold (grey levels)");
  v.field("edge_threshold", c.edge_threshold, closed(0, kMaxBorderPx),
          "border without features (px)");
  v.field("patch_size", c.patch_size, closed(2, kMaxBorderPx), "descriptor patch (px)");
}

template <class V>
void fields(V& v, vision::GridConfig& c) {
  v.field("cols", c.cols, closed(1, kMaxGridCells), "grid columns");
  v.field("rows", c.rows, closed(1, kMaxGridCells), "grid rows");
  v.field("per_cell", c.per_cell, closed(1, kMaxFeatures), "strongest keypoints kept per cell");
  v.field("fill_per_cell", c.fill_per_cell, closed(0, kMaxFillPerCell),
          "a cell the detector leaves with fewer keypoints gets FAST corners of its own up "
          "to this many; 0 = off");
  v.field("fill_threshold", c.fill_threshold, closed(0, 255),
          "FAST threshold of the fill (grey levels)");
  v.check([&] { return gridFillError(c, kMaxFeatures); });
}

template <class V>
void fields(V& v, vision::PatchStereoConfig& c) {
  v.field("min_disparity", c.min_disparity, closed(0, 254), "px");
  v.field("max_disparity", c.max_disparity, closed(1, 255), "px");
  v.field("half_window", c.half_window, closed(1, 7), "SAD patch half size (4 = 9x9)");
  v.field("uniqueness", c.uniqueness, openClosed(0.0, 1.0),
          "best cost must be below this share of the runner-up");
  v.field("max_mean_sad", c.max_mean_sad, closed(0, 255), "per pixel, on 8-bit images");
  v.field("left_right_tolerance", c.left_right_tolerance, closed(0, 255), "px");
  v.check([&] { return disparityRangeError(c); });
}

template <class V>
void fields(V& v, vision::StereoMatchConfig& c) {
  v.field("min_disparity", c.min_disparity, openClosed(0.0, kMaxDisparityPx),
          "px; smaller is too far to triangulate");
  v.field("max_disparity", c.max_disparity, openClosed(0.0, kMaxDisparityPx), "px");
  v.field("row_tolerance_px", c.row_tolerance_px, closed(0.0, kMaxPixelTolerancePx),
          "at octave 0, scaled per octave");
  v.field("max_distance", c.max_distance, closed(0, 256), "Hamming");
  v.field("ratio", c.ratio, openClosed(0.0, 1.0), "best / second best descriptor distance");
  v.field("left_right_check", c.left_right_check, "match back from right to left");
  v.field("sad_half_window", c.sad_half_window, closed(1, 15), "subpixel SAD patch half size");
  v.field("refine_search_px", c.refine_search_px, closed(1, 7),
          "integer disparities tried around the match");
  v.check([&] { return disparityRangeError(c); });
}

template <class V>
void fields(V& v, vision::ConditioningConfig& c) {
  v.field(
      "enabled", c.enabled,
      "fit the FAST thresholds to the pair's contrast and noise; denoise, brighten a dark pair");
  v.field("reference_contrast", c.reference_contrast, closed(0.0, 255.0),
          "grey levels (upper quartile of the grid cells' deviation): at or above it the "
          "configured thresholds, below it lowered in proportion");
  v.field("min_scale", c.min_scale, closed(0.0, 1.0), "lowered to this share of them at most");
  v.field("denoise", c.denoise,
          "a 3 x 3 Gaussian on a noisy pair first (off: on paper-route's lowlight it gave the "
          "obstacle check phantom points)");
  v.field("denoise_above_sigma", c.denoise_above_sigma, closed(0.0, 255.0),
          "grey levels of noise (left image) above which both images get a 3 x 3 Gaussian");
  v.field("brighten", c.brighten, "brighten a dark pair (off, as denoise)");
  v.field("dark_mean", c.dark_mean, closed(0.0, 255.0),
          "grey level: a left image darker than this on average is brightened to it");
  v.field("max_gain", c.max_gain, closed(1.0, 16.0), "at most this gain");
  v.field("noise_sigmas", c.noise_sigmas, closed(0.0, 100.0),
          "FAST thresholds (orb and fill) at least this many sigmas of the noise left");
}

template <class V>
void fields(V& v, vision::StereoExtractorConfig& c) {
  v.field("feature_type", c.feature_type, kFeatureTypes, "keypoint detector and descriptor");
  v.section("orb", "ORB detector", [&] { fields(v, c.orb); });
  v.section("grid", "spreads left keypoints over the image", [&] { fields(v, c.grid); });
  v.section("conditioning", "features in the dark: noise, gain and thresholds per pair",
            [&] { fields(v, c.conditioning); });
  v.field("method", c.method, kStereoMethods,
          "stereo matching: SAD patch search, or descriptors in both images");
  v.section("patch", "method patch: SAD search along the row", [&] { fields(v, c.patch); });
  v.section("stereo", "method descriptor: descriptor matching along the row",
            [&] { fields(v, c.stereo); });
  v.field("pixel_sigma", c.pixel_sigma, openClosed(0.0, kMaxPixelTolerancePx),
          "px, for the triangulation covariance");
}

template <class V>
void fields(V& v, odometry::OdometryConfig& c) {
  v.field("search_radius_px", c.search_radius_px, openClosed(0.0, kMaxSearchRadiusPx),
          "search radius around the motion-prior prediction (px)");
  v.field("search_radius_lost_px", c.search_radius_lost_px, openClosed(0.0, kMaxSearchRadiusPx),
          "wider radius when the prior failed (px)");
  v.field("max_descriptor_distance", c.max_descriptor_distance, closed(0, 256), "Hamming");
  v.field("match_ratio", c.match_ratio, openClosed(0.0, 1.0), "best / second best for a match");
  v.field("ransac_iterations", c.ransac_iterations, closed(1, kMaxIterations), "RANSAC iterations");
  v.field("ransac_threshold_px", c.ransac_threshold_px, openClosed(0.0, kMaxPixelTolerancePx),
          "RANSAC inlier threshold (px, left and right images)");
  v.field("min_inliers", c.min_inliers, closed(3, kMaxFeatures),
          "fewest inliers for a tracked frame");
  v.field("refine_iterations", c.refine_iterations, closed(0, kMaxRefineIterations),
          "Gauss-Newton iterations");
  v.field("cauchy_scale_px", c.cauchy_scale_px, openClosed(0.0, kMaxPixelTolerancePx),
          "Cauchy loss scale (px)");
  v.field("keyframe_min_translation_m", c.keyframe_min_translation_m, closed(0.0, kMaxDistanceM),
          "new keyframe after this translation (m)");
  v.field("keyframe_min_rotation_deg", c.keyframe_min_rotation_deg, closed(0.0, 180.0),
          "new keyframe after this rotation (deg)");
  v.field("keyframe_min_match_fraction", c.keyframe_min_match_fraction, closed(0.0, 1.0),
          "new keyframe when fewer of its features are matched");
  v.field("max_depth_m", c.max_depth_m, openClosed(0.0, kMaxDepthM),
          "farther points are not used for motion (m)");
  v.field("subpixel_refinement", c.subpixel_refinement,
          "refine matches to subpixel against the keyframe image (KLT)");
  v.field("min_inlier_cells", c.min_inlier_cells, closed(0, 16),
          "with the commanded motion as prior: a fit whose inliers cover fewer cells of a 4 x 4 "
          "image grid is predicted through");
  v.field("random_seed", c.random_seed, "RANSAC seed");
}

template <class V>
void fields(V& v, map::GroundPlaneConfig& c) {
  v.field("sigma_m", c.sigma_m, openClosed(0.0, kMaxDistanceM),
          "weight w_i = 1 / (d_i + sigma) (m)");
  v.field("tau_m", c.tau_m, openClosed(0.0, kMaxDistanceM),
          "landmarks farther than this from every reference position get w = 0 (m)");
  v.field("min_weighted_landmarks", c.min_weighted_landmarks, closed(3, kMaxLandmarks),
          "fewest landmarks with w > 0 for a fit; fewer falls back to the vehicle poses");
  v.field("min_spread_ratio", c.min_spread_ratio, closedOpen(0.0, 1.0),
          "middle / largest eigenvalue below this is all on a line");
  v.field("max_normal_tilt_deg", c.max_normal_tilt_deg, openClosed(0.0, 90.0),
          "a normal tilted more than this from the vehicle up axis is a wall (deg)");
}

template <class V>
void fields(V& v, map::SubmapBuilderConfig& c) {
  v.field("min_spacing_m", c.min_spacing_m, closed(0.01, kMaxDistanceM),
          "minimum distance between reference vehicle poses (m)");
  v.field("path_length_m", c.path_length_m, openClosed(0.0, kMaxDistanceM),
          "a submap is finished when its path reaches this (m, at least 2 * min_spacing_m)");
  v.field("overlap", c.overlap, closed(0.0, 0.9), "fraction of the path kept for the next submap");
  v.field("min_track_frames", c.min_track_frames, closed(1, kMaxTrackFrames),
          "landmarks seen in fewer frames are dropped");
  v.field("max_landmarks", c.max_landmarks, closed(0, kMaxLandmarks),
          "most landmarks per submap; 0 = no cap");
  v.section("plane", "weighted ground-plane fit", [&] { fields(v, c.plane); });
  v.check([&] { return map::validationError(c); });
}

template <class V>
void fields(V& v, localization::LandmarkMatchConfig& c) {
  v.field("search_radius_px", c.search_radius_px, openClosed(0.0, kMaxSearchRadiusPx),
          "search radius while tracking (px)");
  v.field("max_distance", c.max_distance, closed(0, 256), "Hamming, of 256 bits for ORB");
  v.field("ratio", c.ratio, openClosed(0.0, 1.0), "best < ratio * second best");
  v.field("min_depth_m", c.min_depth_m, closed(0.0, kMaxDepthM), "m");
  v.field("max_depth_m", c.max_depth_m, openClosed(0.0, kMaxDepthM), "m");
  v.field("disparity_gate_px", c.disparity_gate_px, closed(0.0, kMaxDisparityPx),
          "disparity within gate_px + gate_ratio * predicted disparity");
  v.field("disparity_gate_ratio", c.disparity_gate_ratio, closed(0.0, 10.0),
          "see disparity_gate_px");
  v.field("max_candidates", c.max_candidates, closed(0, kMaxLandmarks),
          "match at most this many landmarks, evenly spread; 0 = all");
}

template <class V>
void fields(V& v, localization::LandmarkRansacConfig& c) {
  v.field("max_iterations", c.max_iterations, closed(1, kMaxIterations), "RANSAC samples at most");
  v.field("min_iterations", c.min_iterations, closed(1, kMaxIterations), "RANSAC samples at least");
  v.field("confidence", c.confidence, open(0.0, 1.0),
          "stop when an all-inlier sample is this likely");
  v.field("threshold_px", c.threshold_px, openClosed(0.0, kMaxPixelTolerancePx),
          "on |(u, v, uR) residual| (px)");
  v.field("rigidity_tol_m", c.rigidity_tol_m, closed(0.0, kMaxDistanceM),
          "pairwise distances may differ by tol_m + tol_ratio * distance");
  v.field("rigidity_tol_ratio", c.rigidity_tol_ratio, closed(0.0, 10.0), "see rigidity_tol_m");
  v.field("local_iterations", c.local_iterations, closed(0, kMaxRefineIterations),
          "Gauss-Newton steps per local optimisation");
  v.field("local_max_points", c.local_max_points, closed(0, kMaxFeatures),
          "local optimisation on at most this many inliers; 0 = all");
  v.field("cauchy_scale_px", c.cauchy_scale_px, openClosed(0.0, kMaxPixelTolerancePx),
          "Cauchy loss scale (px)");
}

template <class V>
void fields(V& v, localization::LocalizationConfig& c) {
  v.section("match", "landmark matching (normal mode)", [&] { fields(v, c.match); });
  v.field("narrow_search_radius_px", c.narrow_search_radius_px, closed(0.0, kMaxSearchRadiusPx),
          "tried first while tracking (px); 0 = off");
  v.field("final_search_radius_px", c.final_search_radius_px, closed(0.0, kMaxSearchRadiusPx),
          "re-match around the estimate with all landmarks (px); 0 = off");
  v.field("search_max_candidates", c.search_max_candidates, closed(0, kMaxLandmarks),
          "landmarks matched in the first search per landmark set (teach, each experience), evenly "
          "spread; 0 = all");
  v.field("relocalize_search_radius_px", c.relocalize_search_radius_px,
          openClosed(0.0, kMaxSearchRadiusPx), "search radius after a dropout (px)");
  v.section("ransac", "robust pose from landmark matches", [&] { fields(v, c.ransac); });
  v.field("refine_iterations", c.refine_iterations, closed(0, kMaxRefineIterations),
          "final Gauss-Newton iterations");
  v.field("cauchy_scale_px", c.cauchy_scale_px, openClosed(0.0, kMaxPixelTolerancePx),
          "Cauchy loss scale (px)");
  v.field("min_inliers", c.min_inliers, closed(3, kMaxFeatures), "fewest inliers while tracking");
  v.field("close_min_inliers", c.close_min_inliers, closed(3, kMaxFeatures),
          "fewer inliers accepted while tracking when the correction is within the close "
          "gates; >= min_inliers: off");
  v.field("close_gate_m", c.close_gate_m, openClosed(0.0, kMaxDistanceM),
          "see close_min_inliers (m)");
  v.field("close_gate_deg", c.close_gate_deg, openClosed(0.0, 180.0),
          "see close_min_inliers (deg)");
  v.field("relocalize_min_inliers", c.relocalize_min_inliers, closed(3, kMaxFeatures),
          "fewest inliers after a dropout");
  v.field("carry_matches", c.carry_matches,
          "repeat: an inlier stays matched to its landmark along its VO track");
  v.field("max_rms_px", c.max_rms_px, openClosed(0.0, kMaxPixelTolerancePx),
          "RMS of the inlier residuals at most (px)");
  v.field("gate_m", c.gate_m, openClosed(0.0, kMaxDistanceM),
          "largest accepted correction of the prior (m)");
  v.field("gate_deg", c.gate_deg, openClosed(0.0, 180.0),
          "largest accepted correction of the prior (deg)");
  v.field("relocalize_gate_m", c.relocalize_gate_m, openClosed(0.0, kMaxDistanceM),
          "gate after a dropout (m)");
  v.field("relocalize_gate_deg", c.relocalize_gate_deg, openClosed(0.0, 180.0),
          "gate after a dropout (deg)");
  v.field("search_radius_px", c.search_radius_px, openClosed(0.0, kMaxSearchRadiusPx),
          "start search: radius around each start hypothesis (px), all candidates");
  v.field(
      "search_min_ransac_inliers", c.search_min_ransac_inliers, closed(3, kMaxFeatures),
      "start search: smallest RANSAC fit re-matched and checked against relocalize_min_inliers");
  v.field("seed", c.seed, "RANSAC seed (reseeded per frame)");
  v.check([&] { return localization::validationError(c); });
}

template <class V>
void fields(V& v, control::PathTrackerConfig& c) {
  v.field("nominal_speed", c.nominal_speed, openClosed(0.0, kMaxSpeed),
          "m/s on a straight path, small errors");
  v.field("min_speed", c.min_speed, closed(0.0, kMaxSpeed),
          "m/s, floor of the schedule, at most nominal_speed");
  v.field("max_accel", c.max_accel, openClosed(0.0, kMaxAccel), "m/s^2, limit on increasing |v|");
  v.field("max_decel", c.max_decel, openClosed(0.0, kMaxAccel), "m/s^2, limit on decreasing |v|");
  v.field("stop_decel", c.stop_decel, openClosed(0.0, kMaxAccel),
          "m/s^2, stop profile at the path end");
  v.field("max_omega", c.max_omega, openClosed(0.0, kMaxOmega), "rad/s, |omega| limit");
  v.field("max_lateral_accel", c.max_lateral_accel, openClosed(0.0, kMaxAccel),
          "m/s^2, |v| <= sqrt(max_lateral_accel / |kappa|)");
  v.field("curvature_lookahead", c.curvature_lookahead, closed(0.0, kMaxDistanceM),
          "m ahead searched for the largest |kappa|");
  v.field("lateral_slowdown", c.lateral_slowdown, openClosed(0.0, kMaxDistanceM),
          "m, speed factor (1 - |e_y| / lateral_slowdown)");
  v.field("heading_slowdown", c.heading_slowdown, openClosed(0.0, kPi),
          "rad, speed factor (1 - |e_theta| / heading_slowdown)");
  v.field("min_error_speed_factor", c.min_error_speed_factor, openClosed(0.0, 1.0),
          "floor of the error speed factor");
  v.field("k_lateral", c.k_lateral, openClosed(0.0, kMaxGain), "1/m^2, steering gain on e_y");
  v.field("k_heading", c.k_heading, openClosed(0.0, kMaxGain),
          "1/m, on e_theta; 2 sqrt(k_lateral) = critical");
  v.field("min_curvature_denominator", c.min_curvature_denominator, openClosed(0.0, 1.0),
          "clamp of (1 - kappa e_y) near the singularity");
  v.field("goal_tolerance", c.goal_tolerance, openClosed(0.0, kMaxDistanceM),
          "m, done this close to the path end");
  v.field("search_window", c.search_window, closed(1, kMaxSearchWindow),
          "segments searched either side of the last closest one");
  v.check([&] { return control::validationError(c); });
}

template <class V>
void fields(V& v, navigation::RouteManagerConfig& c) {
  v.field("max_unlocalized_distance", c.max_unlocalized_distance, openClosed(0.0, kMaxRouteM),
          "m driven on VO alone before a stop");
  v.field("max_lateral_error", c.max_lateral_error, openClosed(0.0, kMaxDistanceM),
          "m from the reference path");
  v.field("max_approach_error", c.max_approach_error, openClosed(0.0, kMaxDistanceM),
          "m from it at the start; from farther off than max_lateral_error the limit follows "
          "the vehicle in (0.25 m behind) until it is within max_lateral_error");
  v.field("max_approach_heading_error", c.max_approach_heading_error, openClosed(0.0, kPi),
          "rad from the path's heading while approaching it from such a start");
  v.field("max_heading_error", c.max_heading_error, openClosed(0.0, kPi), "rad");
  v.field("end_tolerance", c.end_tolerance, openClosed(0.0, kMaxDistanceM),
          "m before the last pose that counts as arrived; keep >= tracker.goal_tolerance");
  v.field("search_window", c.search_window, closed(1, kMaxSearchWindow),
          "segments searched either side of the last closest one");
  v.check([&] { return navigation::validationError(c); });
}

template <class V>
void fields(V& v, navigation::StartSearchConfig& c) {
  v.field("max_frames", c.max_frames, closed(1, kMaxFrames),
          "frames standing still before a refusal");
  v.field("hypotheses_per_frame", c.hypotheses_per_frame, closed(1, 121), "searches per frame");
  v.field("neighbours", c.neighbours, closed(0, 20),
          "submaps either side of the start submap also searched");
  v.field("lateral_m", c.lateral_m, closed(0.0, kMaxDistanceM),
          "start hypotheses moved across the path in steps of this (m)");
  v.field("lateral_steps", c.lateral_steps, closed(0, 10), "steps either side of the path");
  v.field("heading_deg", c.heading_deg, closed(0.0, 180.0), "and turned in steps of this (deg)");
  v.field("heading_steps", c.heading_steps, closed(0, 10), "steps either way");
  v.field("agree_min_inliers", c.agree_min_inliers, closed(3, kMaxFeatures),
          "two frames that agree, each with at least this many inliers, also start");
  v.field("agree_m", c.agree_m, openClosed(0.0, kMaxDistanceM), "agreement in translation (m)");
  v.field("agree_deg", c.agree_deg, openClosed(0.0, 180.0), "agreement in rotation (deg)");
  v.check([&] { return navigation::validationError(c); });
}

template <class V>
void fields(V& v, navigation::ExperienceConfig& c) {
  v.field("record", c.record, "store this pass's experience of each submap it drives through");
  v.field("select", c.select, closed(0, 16),
          "stored experiences matched per frame besides the teach (0 = teach only)");
  v.field("max_per_submap", c.max_per_submap, closed(1, 100),
          "repeat experiences kept per submap; the least useful is dropped beyond it");
  v.field("dead_reckon_limit_m", c.dead_reckon_limit_m, closed(0.0, kMaxRouteM),
          "frames on VO alone are stored up to this far past a localized one (m) ...");
  v.field("max_reacquire_correction_m", c.max_reacquire_correction_m,
          openClosed(0.0, kMaxDistanceM),
          "... if the next localization corrects VO by at most this (m)");
  v.field("min_usable_fraction", c.min_usable_fraction, closed(0.0, 1.0),
          "share of a submap's frames with a good pose needed to store its experience");
  v.field("min_landmarks", c.min_landmarks, closed(3, kMaxLandmarks),
          "fewest landmarks of a stored experience");
  v.field("max_landmarks", c.max_landmarks, closed(3, kMaxLandmarks),
          "most landmarks stored (most observed)");
  v.field("min_track_frames", c.min_track_frames, closed(1, kMaxTrackFrames),
          "landmarks seen in fewer frames are not stored");
  v.field("reselect_frames", c.reselect_frames, closed(1, kMaxFrames),
          "experiences are selected again every this many frames");
  v.field("vote_distance", c.vote_distance, closed(0, 256),
          "a frame feature votes for an experience with a descriptor this close (Hamming)");
  v.field("vote_features", c.vote_features, closed(1, kMaxFeatures), "frame features that vote");
  v.field("success_weight", c.success_weight, closed(0.0, 1000.0),
          "weight of recent success along the pass against the vote share");
  v.check([&] { return navigation::validationError(c); });
}

template <class V>
void fields(V& v, navigation::DetourConfig& c) {
  v.field("enabled", c.enabled, "go around an obstacle that leaves room (else stop before it)");
  v.field("max_offset", c.max_offset, openClosed(0.0, kMaxDistanceM),
          "m either side of the taught path the vehicle may leave it");
  v.field("clearance", c.clearance, closed(0.0, kMaxDistanceM),
          "m planned from the vehicle's side to the nearest point seen of the obstacle (its "
          "edge may lie a little beyond: points are sparse on it)");
  v.field("ramp_in", c.ramp_in, openClosed(0.0, kMaxDistanceM),
          "m along the route to move out to the offset, at most");
  v.field("ramp_out", c.ramp_out, openClosed(0.0, kMaxDistanceM),
          "m along the route to move back onto the taught path");
  v.field("along_margin", c.along_margin, closed(0.0, kMaxDistanceM),
          "m at full offset before the obstacle and after it");
  v.field("assumed_depth", c.assumed_depth, closed(0.0, kMaxDistanceM),
          "m the obstacle may reach beyond the farthest point seen of it");
  v.field("max_slope_deg", c.max_slope_deg, openClosed(0.0, 60.0),
          "deg, steepest angle of the offset path to the taught one");
  v.field("max_speed", c.max_speed, openClosed(0.0, kMaxSpeed), "m/s while on the detour");
  v.field("step", c.step, closed(0.01, kMaxDistanceM), "m between the offsets tried");
}

template <class V>
void fields(V& v, navigation::ObstacleConfig& c) {
  v.field("enabled", c.enabled, "check the corridor ahead for obstacles (forward repeats)");
  v.field("vehicle_half_width", c.vehicle_half_width, openClosed(0.0, kMaxDistanceM),
          "m from the vehicle origin to its side");
  v.field("vehicle_front", c.vehicle_front, closed(0.0, kMaxDistanceM),
          "m from the vehicle origin to its front");
  v.field("vehicle_rear", c.vehicle_rear, closed(0.0, kMaxDistanceM),
          "m from the vehicle origin to its back");
  v.field("margin", c.margin, closed(0.0, kMaxDistanceM), "m added to the half-width either side");
  v.field("look_ahead", c.look_ahead, openClosed(0.0, kMaxDistanceM),
          "m ahead of the front, along the route");
  v.field("min_height", c.min_height, openClosed(0.0, kMaxDistanceM),
          "m above the taught ground: lower is ground");
  v.field("max_height", c.max_height, openClosed(0.0, kMaxDistanceM),
          "m above the taught ground: higher is passed under");
  v.field("cell", c.cell, closed(0.01, kMaxDistanceM), "m, evidence cells along and across");
  v.field("min_points", c.min_points, closed(1, kMaxFeatures),
          "stereo points a cell needs on a frame to be hit");
  v.field("persistent_only", c.persistent_only,
          "only stereo points the frame before saw at the same place (VO's motion): a stereo "
          "mismatch moves with the camera");
  v.field("persist_m", c.persist_m, closed(0.0, kMaxDistanceM),
          "m, at least, how far apart the two sightings may be (else 3 sigma of the depth)");
  v.field("confirm_frames", c.confirm_frames, closed(1, kMaxFrames),
          "frames in a row a cell must be hit in to block the way");
  v.field("clear_frames", c.clear_frames, closed(1, kMaxFrames),
          "frames a blocking cell must be seen empty to clear");
  v.field("stop_distance", c.stop_distance, closed(0.0, kMaxDistanceM),
          "m, front to obstacle, where the vehicle stands");
  v.field("decel", c.decel, openClosed(0.0, kMaxAccel), "m/s^2, braking towards an obstacle");
  v.field("wait_timeout_s", c.wait_timeout_s, closed(0.0, kMaxWaitS),
          "s standing before an obstacle before on_blocked applies");
  v.field("on_blocked", c.on_blocked, kObstacleReactions,
          "then: stop (end the pass, stopped for the obstacle), wait (for it to clear) or "
          "return_home (turn back: repeat the route back to its start)");
  v.section("detour", "detour: go around what leaves room beside the taught path",
            [&] { fields(v, c.detour); });
  v.check([&] { return navigation::validationError(c); });
}

template <class V>
void fields(V& v, navigation::OdometryWatchConfig& c) {
  v.field("use_command", c.use_command,
          "search around, check VO against and predict by the commanded motion (a unicycle); "
          "else constant velocity and no lost state");
  v.field("along_noise_m", c.along_noise_m, closed(0.0, kMaxDistanceM),
          "m per frame the forward motion may differ from the command's");
  v.field("slip_speed_fraction", c.slip_speed_fraction, closed(0.0, 10.0),
          "and this fraction of it (slip)");
  v.field("lateral_noise_m", c.lateral_noise_m, closed(0.0, kMaxDistanceM),
          "m per frame the vehicle may move sideways");
  v.field("lateral_slip_fraction", c.lateral_slip_fraction, closed(0.0, 10.0),
          "and this fraction of its forward motion (skid)");
  v.field("yaw_noise_deg", c.yaw_noise_deg, closed(0.0, 180.0),
          "deg per frame the heading change may differ from the command's");
  v.field("yaw_slip_fraction", c.yaw_slip_fraction, closed(0.0, 10.0),
          "and this fraction of it (skid)");
  v.field("yaw_rate_slip", c.yaw_rate_slip, closed(0.0, 10.0),
          "and rad/s of turning the command did not ask for");
  v.field("max_predicted_m", c.max_predicted_m, openClosed(0.0, kMaxRouteM),
          "m driven on the command's prediction, not localized, before VO is lost (command "
          "zero until VO or the map has the pose again)");
  v.field("lost_timeout_s", c.lost_timeout_s, openClosed(0.0, kMaxWaitS),
          "s lost before the pass stops (localization_lost)");
}

/// Only the start of a repeat; its tracker, route and localization are sections of their own.
template <class V>
void fields(V& v, navigation::RepeatConfig& c) {
  v.field("max_start_distance_m", c.max_start_distance_m, openClosed(0.0, kMaxDistanceM),
          "refuse a start farther than this from the path (m)");
  v.field("relocalize_after_m", c.relocalize_after_m, closed(0.0, kMaxRouteM),
          "after a dropout, the wide relocalizing search only once this far on VO alone (m)");
  v.field("relocalize_after_refusals", c.relocalize_after_refusals, closed(0, kMaxFrames),
          "frames in a row whose well-supported fit was refused only by the tracking gate, "
          "with the same correction, before the next relocalizes (the prior is wrong); 0 = "
          "never");
  v.field("preload_timeout_s", c.preload_timeout_s, openClosed(0.0, kMaxWaitS),
          "longest a handoff waits for the next submap's preload (s); then a stop, map "
          "unusable");
  v.section("start", "the start search while the vehicle stands still",
            [&] { fields(v, c.start); });
  v.section("experiences", "experiences: what a pass stores and what it localizes against",
            [&] { fields(v, c.experiences); });
  v.section("obstacles", "obstacles: stop before what is in the way, go on once it has gone",
            [&] { fields(v, c.obstacles); });
  v.section("odometry", "VO state: the commanded motion as VO's prior and check",
            [&] { fields(v, c.odometry); });
}

template <class V>
void fields(V& v, runtime::SensorFaultConfig& c) {
  v.field("enabled", c.enabled, "check every frame before a pass sees it");
  v.field("black_mean", c.black_mean, closed(0.0, 255.0),
          "an image with a mean grey level below this is black");
  v.field("saturated_mean", c.saturated_mean, closed(0.0, 255.0), "... above this, saturated");
  v.field("detect_frozen", c.detect_frozen,
          "an image byte-identical to the camera's previous one is frozen");
  v.field("max_bad_frames", c.max_bad_frames, closed(0, kMaxFrames),
          "bad frames in a row skipped (last command held); one more stops the pass");
  v.field("max_bad_s", c.max_bad_s, closed(0.0, kMaxWaitS),
          "the pass also stops once frames were bad this long since a good one (s)");
  v.field("max_bad_stamps", c.max_bad_stamps, closed(0, kMaxFrames),
          "frames in a row refused for an out-of-order stamp; one more stops the pass");
  v.check([&] { return runtime::validationError(c); });
}

template <class V>
void fields(V& v, runtime::RuntimeConfig& c) {
  v.field("delivery", c.delivery, kFrameDeliveries,
          "frame delivery: drop late frames (camera) or wait (recording)");
  v.field("watchdog_s", c.watchdog_s, closed(0.0, kMaxWaitS),
          "safety stop after this long without a frame while repeating (s); 0 = off");
  v.field("fixed_frame_dt_s", c.fixed_frame_dt_s, closed(0.0, kMaxFrameDtS),
          "tracker dt of every frame for a source with a fixed period (s); 0 = from stamps");
  v.field("default_frame_dt_s", c.default_frame_dt_s, openClosed(0.0, kMaxFrameDtS),
          "tracker dt for the first frame after a start or resume (s)");
  v.field("max_frame_dt_s", c.max_frame_dt_s, openClosed(0.0, kMaxFrameDtS),
          "longer gaps are clamped to this (s)");
  v.field("command_timeout_s", c.command_timeout_s, openClosed(0.0, kMaxWaitS),
          "longest a command waits for the processing thread (s); then refused, never run");
  v.field("shutdown_timeout_s", c.shutdown_timeout_s, openClosed(0.0, kMaxWaitS),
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
