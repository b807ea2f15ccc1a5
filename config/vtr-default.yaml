# vtr configuration: every stage's tuning in one file (docs/configuration.md).
# Every key is optional: one left out keeps the default printed by `vtr config`.
# Check a file with `vtr config --check FILE`; pass it with `--config FILE`.
# format version of this file
vtr_config: 1

# stereo features: detector, bucketing grid, stereo matching
extractor:
  # keypoint detector and descriptor; one of orb, orb-upright
  feature_type: orb-upright
  # ORB detector
  orb:
    # detector candidates before bucketing; in [1, 20000]
    max_features: 1500
    # scale between pyramid levels; in (1, 4]
    scale_factor: 1.2
    # pyramid levels; in [1, 16]
    levels: 3
    # FAST corner threshold (grey levels); in [0, 255]
    fast_threshold: 15
    # border without features (px); in [0, 128]
    edge_threshold: 19
    # descriptor patch (px); in [2, 128]
    patch_size: 31
  # spreads left keypoints over the image
  grid:
    # grid columns; in [1, 256]
    cols: 16
    # grid rows; in [1, 256]
    rows: 6
    # strongest keypoints kept per cell; in [1, 20000]
    per_cell: 20
    # a cell the detector leaves with fewer keypoints gets FAST corners of its own up to this many; 0 = off; in [0, 100]
    fill_per_cell: 5
    # FAST threshold of the fill (grey levels); in [0, 255]
    fill_threshold: 7
  # features in the dark: noise, gain and thresholds per pair
  conditioning:
    # fit the FAST thresholds to the pair's contrast and noise; denoise, brighten a dark pair
    enabled: true
    # grey levels (upper quartile of the grid cells' deviation): at or above it the configured thresholds, below it lowered in proportion; in [0, 255]
    reference_contrast: 12.5
    # lowered to this share of them at most; in [0, 1]
    min_scale: 0.5
    # a 3 x 3 Gaussian on a noisy pair first (off: on paper-route's lowlight it gave the obstacle check phantom points)
    denoise: false
    # grey levels of noise (left image) above which both images get a 3 x 3 Gaussian; in [0, 255]
    denoise_above_sigma: 2.5
    # brighten a dark pair (off, as denoise)
    brighten: false
    # grey level: a left image darker than this on average is brightened to it; in [0, 255]
    dark_mean: 60.0
    # at most this gain; in [1, 16]
    max_gain: 2.5
    # FAST thresholds (orb and fill) at least this many sigmas of the noise left; in [0, 100]
    noise_sigmas: 2.0
  # stereo matching: SAD patch search, or descriptors in both images; one of patch, descriptor
  method: patch
  # method patch: SAD search along the row
  patch:
    # px; in [0, 254]
    min_disparity: 1
    # px; in [1, 255]
    max_disparity: 160
    # SAD patch half size (4 = 9x9); in [1, 7]
    half_window: 4
    # best cost must be below this share of the runner-up; in (0, 1]
    uniqueness: 0.85
    # per pixel, on 8-bit images; in [0, 255]
    max_mean_sad: 25
    # px; in [0, 255]
    left_right_tolerance: 1
  # method descriptor: descriptor matching along the row
  stereo:
    # px; smaller is too far to triangulate; in (0, 4096]
    min_disparity: 0.5
    # px; in (0, 4096]
    max_disparity: 160.0
    # at octave 0, scaled per octave; in [0, 100]
    row_tolerance_px: 1.0
    # Hamming; in [0, 256]
    max_distance: 60
    # best / second best descriptor distance; in (0, 1]
    ratio: 0.85
    # match back from right to left
    left_right_check: true
    # subpixel SAD patch half size; in [1, 15]
    sad_half_window: 3
    # integer disparities tried around the match; in [1, 7]
    refine_search_px: 2
  # px, for the triangulation covariance; in (0, 100]
  pixel_sigma: 0.5

# stereo visual odometry
odometry:
  # search radius around the motion-prior prediction (px); in (0, 2000]
  search_radius_px: 40.0
  # wider radius when the prior failed (px); in (0, 2000]
  search_radius_lost_px: 120.0
  # Hamming; in [0, 256]
  max_descriptor_distance: 80
  # best / second best for a match; in (0, 1]
  match_ratio: 0.9
  # RANSAC iterations; in [1, 10000]
  ransac_iterations: 100
  # RANSAC inlier threshold (px, left and right images); in (0, 100]
  ransac_threshold_px: 3.0
  # fewest inliers for a tracked frame; in [3, 20000]
  min_inliers: 12
  # Gauss-Newton iterations; in [0, 100]
  refine_iterations: 10
  # Cauchy loss scale (px); in (0, 100]
  cauchy_scale_px: 1.0
  # new keyframe after this translation (m); in [0, 1000]
  keyframe_min_translation_m: 0.25
  # new keyframe after this rotation (deg); in [0, 180]
  keyframe_min_rotation_deg: 3.0
  # new keyframe when fewer of its features are matched; in [0, 1]
  keyframe_min_match_fraction: 0.3
  # farther points are not used for motion (m); in (0, 10000]
  max_depth_m: 80.0
  # refine matches to subpixel against the keyframe image (KLT)
  subpixel_refinement: true
  # with the commanded motion as prior: a fit whose inliers cover fewer cells of a 4 x 4 image grid is predicted through; in [0, 16]
  min_inlier_cells: 3
  # RANSAC seed
  random_seed: 42

# teach: submaps and their ground planes
submap_builder:
  # minimum distance between reference vehicle poses (m); in [0.01, 1000]
  min_spacing_m: 0.5
  # a submap is finished when its path reaches this (m, at least 2 * min_spacing_m); in (0, 1000]
  path_length_m: 5.0
  # fraction of the path kept for the next submap; in [0, 0.9]
  overlap: 0.5
  # landmarks seen in fewer frames are dropped; in [1, 1000]
  min_track_frames: 2
  # most landmarks per submap; 0 = no cap; in [0, 100000]
  max_landmarks: 1600
  # weighted ground-plane fit
  plane:
    # weight w_i = 1 / (d_i + sigma) (m); in (0, 1000]
    sigma_m: 0.01
    # landmarks farther than this from every reference position get w = 0 (m); in (0, 1000]
    tau_m: 1.5
    # fewest landmarks with w > 0 for a fit; fewer falls back to the vehicle poses; in [3, 100000]
    min_weighted_landmarks: 10
    # middle / largest eigenvalue below this is all on a line; in [0, 1)
    min_spread_ratio: 0.001
    # a normal tilted more than this from the vehicle up axis is a wall (deg); in (0, 90]
    max_normal_tilt_deg: 45.0

# repeat: localization against a submap
localization:
  # landmark matching (normal mode)
  match:
    # search radius while tracking (px); in (0, 2000]
    search_radius_px: 30.0
    # Hamming, of 256 bits for ORB; in [0, 256]
    max_distance: 64
    # best < ratio * second best; in (0, 1]
    ratio: 0.85
    # m; in [0, 10000]
    min_depth_m: 0.5
    # m; in (0, 10000]
    max_depth_m: 60.0
    # disparity within gate_px + gate_ratio * predicted disparity; in [0, 4096]
    disparity_gate_px: 3.0
    # see disparity_gate_px; in [0, 10]
    disparity_gate_ratio: 0.3
    # match at most this many landmarks, evenly spread; 0 = all; in [0, 100000]
    max_candidates: 0
  # tried first while tracking (px); 0 = off; in [0, 2000]
  narrow_search_radius_px: 10.0
  # re-match around the estimate with all landmarks (px); 0 = off; in [0, 2000]
  final_search_radius_px: 5.0
  # landmarks matched in the first search per landmark set (teach, each experience), evenly spread; 0 = all; in [0, 100000]
  search_max_candidates: 800
  # search radius after a dropout (px); in (0, 2000]
  relocalize_search_radius_px: 100.0
  # robust pose from landmark matches
  ransac:
    # RANSAC samples at most; in [1, 10000]
    max_iterations: 300
    # RANSAC samples at least; in [1, 10000]
    min_iterations: 30
    # stop when an all-inlier sample is this likely; in (0, 1)
    confidence: 0.999
    # on |(u, v, uR) residual| (px); in (0, 100]
    threshold_px: 3.0
    # pairwise distances may differ by tol_m + tol_ratio * distance; in [0, 1000]
    rigidity_tol_m: 0.3
    # see rigidity_tol_m; in [0, 10]
    rigidity_tol_ratio: 0.15
    # Gauss-Newton steps per local optimisation; in [0, 100]
    local_iterations: 5
    # local optimisation on at most this many inliers; 0 = all; in [0, 20000]
    local_max_points: 300
    # Cauchy loss scale (px); in (0, 100]
    cauchy_scale_px: 1.0
  # final Gauss-Newton iterations; in [0, 100]
  refine_iterations: 10
  # Cauchy loss scale (px); in (0, 100]
  cauchy_scale_px: 1.0
  # fewest inliers while tracking; in [3, 20000]
  min_inliers: 20
  # fewer inliers accepted while tracking when the correction is within the close gates; >= min_inliers: off; in [3, 20000]
  close_min_inliers: 12
  # see close_min_inliers (m); in (0, 1000]
  close_gate_m: 0.1
  # see close_min_inliers (deg); in (0, 180]
  close_gate_deg: 1.5
  # fewest inliers after a dropout; in [3, 20000]
  relocalize_min_inliers: 40
  # repeat: an inlier stays matched to its landmark along its VO track
  carry_matches: true
  # RMS of the inlier residuals at most (px); in (0, 100]
  max_rms_px: 2.0
  # largest accepted correction of the prior (m); in (0, 1000]
  gate_m: 0.4
  # largest accepted correction of the prior (deg); in (0, 180]
  gate_deg: 5.0
  # gate after a dropout (m); in (0, 1000]
  relocalize_gate_m: 2.0
  # gate after a dropout (deg); in (0, 180]
  relocalize_gate_deg: 20.0
  # start search: radius around each start hypothesis (px), all candidates; in (0, 2000]
  search_radius_px: 40.0
  # start search: smallest RANSAC fit re-matched and checked against relocalize_min_inliers; in [3, 20000]
  search_min_ransac_inliers: 12
  # RANSAC seed (reseeded per frame)
  seed: 42

# repeat: path tracker speeds and steering gains
tracker:
  # m/s on a straight path, small errors; in (0, 10]
  nominal_speed: 0.5
  # m/s, floor of the schedule, at most nominal_speed; in [0, 10]
  min_speed: 0.05
  # m/s^2, limit on increasing |v|; in (0, 20]
  max_accel: 0.25
  # m/s^2, limit on decreasing |v|; in (0, 20]
  max_decel: 0.5
  # m/s^2, stop profile at the path end; in (0, 20]
  stop_decel: 0.25
  # rad/s, |omega| limit; in (0, 10]
  max_omega: 0.8
  # m/s^2, |v| <= sqrt(max_lateral_accel / |kappa|); in (0, 20]
  max_lateral_accel: 0.1
  # m ahead searched for the largest |kappa|; in [0, 1000]
  curvature_lookahead: 1.5
  # m, speed factor (1 - |e_y| / lateral_slowdown); in (0, 1000]
  lateral_slowdown: 1.0
  # rad, speed factor (1 - |e_theta| / heading_slowdown); in (0, 3.141592653589793]
  heading_slowdown: 0.8
  # floor of the error speed factor; in (0, 1]
  min_error_speed_factor: 0.3
  # 1/m^2, steering gain on e_y; in (0, 1000]
  k_lateral: 2.25
  # 1/m, on e_theta; 2 sqrt(k_lateral) = critical; in (0, 1000]
  k_heading: 3.0
  # clamp of (1 - kappa e_y) near the singularity; in (0, 1]
  min_curvature_denominator: 0.2
  # m, done this close to the path end; in (0, 1000]
  goal_tolerance: 0.03
  # segments searched either side of the last closest one; in [1, 10000]
  search_window: 10

# repeat: route following, handoffs and safety stops
route_manager:
  # m driven on VO alone before a stop; in (0, 100000]
  max_unlocalized_distance: 15.0
  # m from the reference path; in (0, 1000]
  max_lateral_error: 0.75
  # m from it at the start; from farther off than max_lateral_error the limit follows the vehicle in (0.25 m behind) until it is within max_lateral_error; in (0, 1000]
  max_approach_error: 1.5
  # rad from the path's heading while approaching it from such a start; in (0, 3.141592653589793]
  max_approach_heading_error: 0.8726646259971648
  # rad; in (0, 3.141592653589793]
  max_heading_error: 0.5235987755982988
  # m before the last pose that counts as arrived; keep >= tracker.goal_tolerance; in (0, 1000]
  end_tolerance: 0.03
  # segments searched either side of the last closest one; in [1, 10000]
  search_window: 10

# repeat: the start
repeat:
  # refuse a start farther than this from the path (m); in (0, 1000]
  max_start_distance_m: 1.5
  # after a dropout, the wide relocalizing search only once this far on VO alone (m); in [0, 100000]
  relocalize_after_m: 5.0
  # frames in a row whose well-supported fit was refused only by the tracking gate, with the same correction, before the next relocalizes (the prior is wrong); 0 = never; in [0, 100000]
  relocalize_after_refusals: 3
  # longest a handoff waits for the next submap's preload (s); then a stop, map unusable; in (0, 600]
  preload_timeout_s: 20.0
  # the start search while the vehicle stands still
  start:
    # frames standing still before a refusal; in [1, 100000]
    max_frames: 40
    # searches per frame; in [1, 121]
    hypotheses_per_frame: 10
    # submaps either side of the start submap also searched; in [0, 20]
    neighbours: 1
    # start hypotheses moved across the path in steps of this (m); in [0, 1000]
    lateral_m: 0.25
    # steps either side of the path; in [0, 10]
    lateral_steps: 4
    # and turned in steps of this (deg); in [0, 180]
    heading_deg: 5.0
    # steps either way; in [0, 10]
    heading_steps: 3
    # two frames that agree, each with at least this many inliers, also start; in [3, 20000]
    agree_min_inliers: 25
    # agreement in translation (m); in (0, 1000]
    agree_m: 0.05
    # agreement in rotation (deg); in (0, 180]
    agree_deg: 1.0
  # experiences: what a pass stores and what it localizes against
  experiences:
    # store this pass's experience of each submap it drives through
    record: true
    # stored experiences matched per frame besides the teach (0 = teach only); in [0, 16]
    select: 4
    # repeat experiences kept per submap; the least useful is dropped beyond it; in [1, 100]
    max_per_submap: 8
    # frames on VO alone are stored up to this far past a localized one (m) ...; in [0, 100000]
    dead_reckon_limit_m: 8.0
    # ... if the next localization corrects VO by at most this (m); in (0, 1000]
    max_reacquire_correction_m: 0.1
    # share of a submap's frames with a good pose needed to store its experience; in [0, 1]
    min_usable_fraction: 0.5
    # fewest landmarks of a stored experience; in [3, 100000]
    min_landmarks: 100
    # most landmarks stored (most observed); in [3, 100000]
    max_landmarks: 1600
    # landmarks seen in fewer frames are not stored; in [1, 1000]
    min_track_frames: 2
    # experiences are selected again every this many frames; in [1, 100000]
    reselect_frames: 10
    # a frame feature votes for an experience with a descriptor this close (Hamming); in [0, 256]
    vote_distance: 40
    # frame features that vote; in [1, 20000]
    vote_features: 100
    # weight of recent success along the pass against the vote share; in [0, 1000]
    success_weight: 1.0
  # obstacles: stop before what is in the way, go on once it has gone
  obstacles:
    # check the corridor ahead for obstacles (forward repeats)
    enabled: true
    # m from the vehicle origin to its side; in (0, 1000]
    vehicle_half_width: 0.4
    # m from the vehicle origin to its front; in [0, 1000]
    vehicle_front: 0.5
    # m from the vehicle origin to its back; in [0, 1000]
    vehicle_rear: 0.5
    # m added to the half-width either side; in [0, 1000]
    margin: 0.15
    # m ahead of the front, along the route; in (0, 1000]
    look_ahead: 6.0
    # m above the taught ground: lower is ground; in (0, 1000]
    min_height: 0.15
    # m above the taught ground: higher is passed under; in (0, 1000]
    max_height: 1.6
    # m, evidence cells along and across; in [0.01, 1000]
    cell: 0.25
    # stereo points a cell needs on a frame to be hit; in [1, 20000]
    min_points: 2
    # only stereo points the frame before saw at the same place (VO's motion): a stereo mismatch moves with the camera
    persistent_only: true
    # m, at least, how far apart the two sightings may be (else 3 sigma of the depth); in [0, 1000]
    persist_m: 0.02
    # frames in a row a cell must be hit in to block the way; in [1, 100000]
    confirm_frames: 2
    # frames a blocking cell must be seen empty to clear; in [1, 100000]
    clear_frames: 5
    # m, front to obstacle, where the vehicle stands; in [0, 1000]
    stop_distance: 0.8
    # m/s^2, braking towards an obstacle; in (0, 20]
    decel: 0.25
    # s standing before an obstacle before on_blocked applies; in [0, 600]
    wait_timeout_s: 30.0
    # then: stop (end the pass, stopped for the obstacle), wait (for it to clear) or return_home (turn back: repeat the route back to its start); one of wait, stop, return_home
    on_blocked: stop
    # detour: go around what leaves room beside the taught path
    detour:
      # go around an obstacle that leaves room (else stop before it)
      enabled: true
      # m either side of the taught path the vehicle may leave it; in (0, 1000]
      max_offset: 1.0
      # m planned from the vehicle's side to the nearest point seen of the obstacle (its edge may lie a little beyond: points are sparse on it); in [0, 1000]
      clearance: 0.35
      # m along the route to move out to the offset, at most; in (0, 1000]
      ramp_in: 4.0
      # m along the route to move back onto the taught path; in (0, 1000]
      ramp_out: 3.0
      # m at full offset before the obstacle and after it; in [0, 1000]
      along_margin: 0.3
      # m the obstacle may reach beyond the farthest point seen of it; in [0, 1000]
      assumed_depth: 0.8
      # deg, steepest angle of the offset path to the taught one; in (0, 60]
      max_slope_deg: 25.0
      # m/s while on the detour; in (0, 10]
      max_speed: 0.3
      # m between the offsets tried; in [0.01, 1000]
      step: 0.05
  # VO state: the commanded motion as VO's prior and check
  odometry:
    # search around, check VO against and predict by the commanded motion (a unicycle); else constant velocity and no lost state
    use_command: true
    # m per frame the forward motion may differ from the command's; in [0, 1000]
    along_noise_m: 0.02
    # and this fraction of it (slip); in [0, 10]
    slip_speed_fraction: 0.25
    # m per frame the vehicle may move sideways; in [0, 1000]
    lateral_noise_m: 0.02
    # and this fraction of its forward motion (skid); in [0, 10]
    lateral_slip_fraction: 0.15
    # deg per frame the heading change may differ from the command's; in [0, 180]
    yaw_noise_deg: 0.6
    # and this fraction of it (skid); in [0, 10]
    yaw_slip_fraction: 0.3
    # and rad/s of turning the command did not ask for; in [0, 10]
    yaw_rate_slip: 0.1
    # m driven on the command's prediction, not localized, before VO is lost (command zero until VO or the map has the pose again); in (0, 100000]
    max_predicted_m: 3.0
    # s lost before the pass stops (localization_lost); in (0, 600]
    lost_timeout_s: 10.0

# navigation runtime: frame delivery and timeouts
runtime:
  # frame delivery: drop late frames (camera) or wait (recording); one of newest_wins, every_frame
  delivery: newest_wins
  # safety stop after this long without a frame while repeating (s); 0 = off; in [0, 600]
  watchdog_s: 0.5
  # tracker dt of every frame for a source with a fixed period (s); 0 = from stamps; in [0, 60]
  fixed_frame_dt_s: 0.0
  # tracker dt for the first frame after a start or resume (s); in (0, 60]
  default_frame_dt_s: 0.1
  # longer gaps are clamped to this (s); in (0, 60]
  max_frame_dt_s: 1.0
  # longest a command waits for the processing thread (s); then refused, never run; in (0, 600]
  command_timeout_s: 10.0
  # longest the shutdown waits for the processing thread (s); observers get 0.4 s more; in (0, 600]
  shutdown_timeout_s: 1.0
  # camera faults: black, saturated, frozen, missing, bad stamps
  sensor_faults:
    # check every frame before a pass sees it
    enabled: true
    # an image with a mean grey level below this is black; in [0, 255]
    black_mean: 8.0
    # ... above this, saturated; in [0, 255]
    saturated_mean: 250.0
    # an image byte-identical to the camera's previous one is frozen
    detect_frozen: true
    # bad frames in a row skipped (last command held); one more stops the pass; in [0, 100000]
    max_bad_frames: 3
    # the pass also stops once frames were bad this long since a good one (s); in [0, 600]
    max_bad_s: 0.5
    # frames in a row refused for an out-of-order stamp; one more stops the pass; in [0, 100000]
    max_bad_stamps: 3
