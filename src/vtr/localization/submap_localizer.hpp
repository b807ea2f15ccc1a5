#pragma once
// Localization of one stereo frame against the landmarks of the submap in
// memory (design.md 4, paper section III-B): the pose of the current left
// camera c in the submap frame m, T_m_c, from the VO-propagated prior.
//
//   prior T_m_c --> project landmarks p_m into c --> guided descriptor matching
//        (landmark_matcher.hpp: radius, Hamming, ratio test, mutual best) of
//        up to search_max_candidates landmarks
//   --> 3-point LO-RANSAC, one-sided (landmark_ransac.hpp)
//   --> match all landmarks again around the estimate in a small window and
//        keep that set when it has more inliers
//   --> one-sided Gauss-Newton on the inliers: minimise over T_c_m
//        sum_i rho(|s(T_c_m p_m,i) - y_c,i|^2), s = stereo projection (u, v, uR),
//        rho = Cauchy (odometry::refinePose, symmetric = false)
//   --> gate: accept only if inliers >= min, rms <= max and the correction
//        |log(T_m_c_prior^-1 T_m_c)| is inside the gate (wider when relocalizing).
//
// While tracking, a narrow search (narrow_search_radius_px) is tried first and
// the normal one only when it does not localize: a good prior costs little.
// A rejected frame keeps the prior (localized = false with a reason), so a bad
// localization never jumps the pose; the caller carries on with VO alone and
// sets `relocalizing` until a frame is accepted again.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/geometry/se3.hpp"
#include "vtr/localization/localization_config.hpp"
#include "vtr/map/submap.hpp"
#include "vtr/odometry/correspondence.hpp"
#include "vtr/vision/stereo_frame.hpp"

namespace vtr::localization {

/// A frame feature matched to a submap landmark: where it is in the left image and whether
/// it agreed with the estimate (for viewers).
struct MatchedFeature {
  float u = 0.0f, v = 0.0f;  ///< left image pixel
  bool inlier = false;
};

/// A frame feature matched to a landmark before this frame: the feature continues a VO
/// track whose earlier feature was an inlier against that landmark (repeat pipeline,
/// TrackedMatches). feature indexes this frame's features; landmark the current landmark
/// set's landmarks, or -1 when the pair comes from another set (a submap handed over, an
/// experience selection changed): then p_m, the landmark in the submap frame m, is used.
struct CarriedMatch {
  int feature = -1;
  int landmark = -1;
  geometry::Vec3 p_m = geometry::Vec3::Zero();
  friend bool operator==(const CarriedMatch&, const CarriedMatch&) = default;
};

struct LocalizationResult {
  bool localized = false;
  std::string reason;  ///< why not, when not localized
  /// The estimate when localized, otherwise the prior.
  geometry::Transform T_m_c = geometry::Transform::Identity();
  int candidates = 0;    ///< landmarks predicted inside the image
  int matches = 0;       ///< descriptor matches
  int inliers = 0;       ///< matches consistent with the estimate
  double rms_px = 0.0;   ///< RMS of the inliers' |(u, v, uR) residual|
  double quality = 0.0;  ///< inlier share: inliers / matches, in [0, 1]
  /// Size of the correction of the prior, T_m_c_prior^-1 T_m_c (also filled
  /// when the gate rejected it).
  double correction_m = 0.0;
  double correction_deg = 0.0;
  double time_ms = 0.0;
  /// The refined estimate when a fit was made, also when the gate rejected it.
  std::optional<geometry::Transform> fit;
  /// Landmark indices (into the submap's landmarks) of the inliers of the fit.
  std::vector<int> inlier_landmarks;
  /// Frame feature indices of the same inliers (parallel to inlier_landmarks; a carried
  /// match of another landmark set has landmark -1) and their landmarks in the frame m.
  std::vector<int> inlier_features;
  std::vector<geometry::Vec3> inlier_points_m;
  int carried = 0;  ///< carried matches offered (CarriedMatch) that joined the match set
  /// The matches of the final search with their inlier flags (empty before matching).
  std::vector<MatchedFeature> features;
};

class SubmapLocalizer {
 public:
  /// Throws std::invalid_argument for an unusable rig or config.
  explicit SubmapLocalizer(const camera::StereoRig& rig, const LocalizationConfig& config = {});

  /// Swaps the landmark set. Throws std::invalid_argument naming the submap
  /// when its landmarks and descriptors do not fit together.
  void setSubmap(std::shared_ptr<const map::Submap> submap);
  const map::Submap* submap() const { return submap_.get(); }
  const LocalizationConfig& config() const { return config_; }

  /// T_m_c_prior: predicted pose of the current left camera in the submap
  /// frame. relocalizing: after a dropout (tried first as while tracking, without the close
  /// tier; then a wider search and gate, more
  /// inliers needed). Throws std::invalid_argument when the frame's
  /// descriptors differ in width from the submap's. carried: matches known from earlier
  /// frames, used beside the descriptor matches when their feature and landmark are not
  /// matched already (invalid indices are ignored); RANSAC and the gates treat them alike.
  LocalizationResult localize(const vision::StereoFrame& frame,
                              const geometry::Transform& T_m_c_prior, bool relocalizing = false,
                              const std::vector<CarriedMatch>& carried = {}) const;

  /// The start search (the vehicle stands still; one of several start hypotheses):
  /// every landmark candidate is matched within search_radius_px of T_m_c_prior, and a
  /// RANSAC fit of at least search_min_ransac_inliers is re-matched around its estimate
  /// and accepted only when the re-match gives relocalize_min_inliers inliers inside the
  /// relocalize gates. A weak fit is confirmed or rejected by the re-match, not refused
  /// before it.
  LocalizationResult search(const vision::StereoFrame& frame,
                            const geometry::Transform& T_m_c_prior) const;

 private:
  struct Mode {
    bool relocalizing;
    double radius_px;
    int min_inliers;
    double gate_m;
    double gate_deg;
    int min_ransac_inliers;  ///< RANSAC fit needed before the re-match
    int max_candidates;      ///< first search, evenly spread (0 = all)
    int close_min_inliers;   ///< fewer inliers accepted within the close gates
    double close_gate_m;
    double close_gate_deg;
  };
  using Carried = std::vector<CarriedMatch>;
  LocalizationResult run(const vision::StereoFrame& frame, const geometry::Transform& T_m_c_prior,
                         const Mode& mode, const Carried& carried) const;
  Mode mode(bool relocalizing) const;
  void estimate(const vision::StereoFrame& frame, const Mode& mode, const Carried& carried,
                LocalizationResult& result) const;
  void solve(const vision::StereoFrame& frame, double radius_px, const Mode& mode,
             const Carried& carried, LocalizationResult& result) const;
  struct Fit {
    int candidates = 0;
    std::vector<odometry::Correspondence> cs;
    std::vector<int> inliers;
    geometry::Transform T_c_m = geometry::Transform::Identity();
    double rms_px = 0.0;
    int carried = 0;  ///< of cs, carried matches
  };
  Fit matchAndFit(const vision::StereoFrame& frame, const geometry::Transform& T_c_m_prior,
                  double radius_px, int max_candidates, const Carried& carried) const;
  void rematchAndRefine(const vision::StereoFrame& frame, const Carried& carried, Fit& fit) const;
  /// Appends the carried matches whose feature and landmark `cs` does not hold; how many.
  int addCarried(const vision::StereoFrame& frame, const geometry::Transform& T_c_m,
                 const Carried& carried, std::vector<odometry::Correspondence>& cs) const;
  std::string gateReason(const LocalizationResult& result, const Mode& mode) const;

  camera::StereoRig rig_;
  LocalizationConfig config_;
  std::shared_ptr<const map::Submap> submap_;
};

}  // namespace vtr::localization
