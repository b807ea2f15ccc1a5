#pragma once
// Tuning of localization against a submap (design.md 4), with the defaults
// used everywhere. "Normal" values apply while tracking (the VO-propagated
// prior is good to centimetres); the relocalize_* values after a dropout,
// when the prior has drifted: a wider search, a wider gate and more inliers.
#include <optional>
#include <string>

#include "vtr/localization/landmark_matcher.hpp"
#include "vtr/localization/landmark_ransac.hpp"

namespace vtr::localization {

struct LocalizationConfig {
  LandmarkMatchConfig match;  ///< search_radius_px for normal mode
  /// Tried first while tracking (0 = off); the normal radius if it fails.
  double narrow_search_radius_px = 10.0;
  /// Re-match around the estimate in this window (0 = off), with all landmarks.
  double final_search_radius_px = 5.0;
  /// Landmarks matched in the first (narrow, normal or relocalizing) search,
  /// evenly spread (0 = all), per landmark set (the teach's, each experience's: see
  /// map::Submap::landmark_sets); the re-match uses all of them.
  int search_max_candidates = 800;
  double relocalize_search_radius_px = 100.0;
  LandmarkRansacConfig ransac;
  int refine_iterations = 10;  ///< final one-sided Gauss-Newton
  double cauchy_scale_px = 1.0;
  int min_inliers = 20;
  /// While tracking, a fit with fewer than min_inliers but at least close_min_inliers is
  /// accepted when it agrees with the VO prior: a correction within close_gate_m and
  /// close_gate_deg (VO drifts by centimetres over metres; a wrong fit on few inliers
  /// rarely lands that close). Bridges stretches where most landmarks have changed, e.g.
  /// re-laid gravel. close_min_inliers >= min_inliers turns it off.
  int close_min_inliers = 12;
  double close_gate_m = 0.10;
  double close_gate_deg = 1.5;
  int relocalize_min_inliers = 40;
  /// Landmark matches carried along VO's feature tracks (used by the repeat pipeline):
  /// an inlier of a localized frame stays matched to its landmark in the later frames
  /// where VO tracks the feature, and joins their RANSAC beside the descriptor matches.
  /// Where most landmarks changed (re-laid gravel), the few that still match accumulate
  /// over frames instead of being found again, or not, frame by frame.
  bool carry_matches = true;
  double max_rms_px = 2.0;  ///< RMS of |(u, v, uR) residual| on inliers
  /// Largest accepted correction of the prior (translation, rotation).
  double gate_m = 0.4;
  double gate_deg = 5.0;
  double relocalize_gate_m = 2.0;
  double relocalize_gate_deg = 20.0;
  /// The start search (submap_localizer.hpp, search()): the vehicle stands still, so each
  /// hypothesis is matched with all its candidates in this radius, and a RANSAC fit of at
  /// least search_min_ransac_inliers is re-matched around its estimate and kept only when
  /// the re-match confirms it with relocalize_min_inliers (relocalize gates apply).
  double search_radius_px = 40.0;
  int search_min_ransac_inliers = 12;
  unsigned seed = 42;  ///< RANSAC samples (reseeded per frame)
};

/// Describes the first bad value ("gate_m must be > 0, got -1"), or nothing.
std::optional<std::string> validationError(const LocalizationConfig& config);

}  // namespace vtr::localization
