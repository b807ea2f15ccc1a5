#pragma once
// Tuning of the teach pass's submap building (design.md section 3), with the
// paper's numbers as defaults.
#include <optional>
#include <string>

namespace vtr::map {

/// Weighted ground-plane fit (paper eq. 5, design.md 3.5) and its fallback.
struct GroundPlaneConfig {
  double sigma_m = 0.01;  ///< weight w_i = 1 / (d_i + sigma) (the paper's sigma_p = sigma_d)
  double tau_m = 1.5;     ///< landmarks farther than tau from every reference position get w = 0
  /// Fewest landmarks with w > 0 for a landmark fit; fewer falls back to the vehicle poses.
  int min_weighted_landmarks = 10;
  /// A fit whose middle eigenvalue is below this fraction of the largest is "all on a line".
  double min_spread_ratio = 1e-3;
  /// A fitted normal tilted more than this from the mean vehicle up axis is a wall, not ground.
  double max_normal_tilt_deg = 45.0;
};

struct SubmapBuilderConfig {
  double min_spacing_m = 0.5;  ///< minimum distance between reference vehicle poses
  double path_length_m = 5.0;  ///< a submap is finished when its reference path reaches this
  double overlap = 0.5;        ///< fraction of the path kept as the start of the next submap
  int min_track_frames = 2;    ///< landmarks seen in fewer frames are dropped (never tracked)
  /// Most landmarks stored per submap (most observed first, then nearest the path); 0 = no cap.
  /// 1600 ORB landmarks ~ 74 KB, i.e. ~30 MB/km at one submap per 2.5 m.
  int max_landmarks = 1600;
  GroundPlaneConfig plane;
};

/// Describes the first bad value ("overlap must be in [0, 0.9], got 1.2"), or nothing.
std::optional<std::string> validationError(const SubmapBuilderConfig& config);

/// The config as one line of JSON, stored in the map's metadata.
std::string toJson(const SubmapBuilderConfig& config);

}  // namespace vtr::map
