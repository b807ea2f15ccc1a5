#include "vtr/localization/submap_localizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "vtr/localization/landmark_matcher.hpp"
#include "vtr/localization/landmark_ransac.hpp"
#include "vtr/odometry/pose_refiner.hpp"

namespace vtr::localization {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

std::vector<MatchedFeature> matchedFeatures(const std::vector<odometry::Correspondence>& cs,
                                            const std::vector<int>& inliers) {
  std::vector<MatchedFeature> out(cs.size());
  for (std::size_t i = 0; i < cs.size(); ++i)
    out[i] = {static_cast<float>(cs[i].obs_c.u), static_cast<float>(cs[i].obs_c.v), false};
  for (int i : inliers) out.at(static_cast<std::size_t>(i)).inlier = true;
  return out;
}

std::string submapName(const map::Submap& submap) {
  return "submap " + std::to_string(submap.id.value);
}

std::string format(const char* pattern, double a, double b) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, pattern, a, b);
  return buffer;
}

std::string countReason(const char* what, int have, int of, int need) {
  return std::to_string(have) + " " + what + " of " + std::to_string(of) + " (need " +
         std::to_string(need) + ")";
}

// Final refinement: Gauss-Newton on the RANSAC inliers, then once more on the
// inliers of the refined pose (which may pick up matches RANSAC missed).
odometry::RefineResult refine(const camera::StereoRig& rig, const LocalizationConfig& cfg,
                              const geometry::Transform& T_c_m,
                              const std::vector<odometry::Correspondence>& cs,
                              std::vector<int>& inliers) {
  const odometry::RefineConfig rc{cfg.refine_iterations, cfg.cauchy_scale_px, false, 1e-10};
  odometry::RefineResult r = odometry::refinePose(rig, T_c_m, cs, inliers, rc);
  std::vector<int> again = oneSidedInliers(rig, r.T_c_r, cs, cfg.ransac.threshold_px);
  if (again.size() >= inliers.size() && again != inliers) {
    inliers = std::move(again);
    r = odometry::refinePose(rig, r.T_c_r, cs, inliers, rc);
  }
  return r;
}

}  // namespace

SubmapLocalizer::SubmapLocalizer(const camera::StereoRig& rig, const LocalizationConfig& config)
    : rig_(rig), config_(config) {
  camera::validateOrThrow(rig, "SubmapLocalizer");
  if (const auto error = validationError(config))
    throw std::invalid_argument("localization config: " + *error);
}

void SubmapLocalizer::setSubmap(std::shared_ptr<const map::Submap> submap) {
  if (submap && submap->landmarkCount() > 0) {
    const cv::Mat& d = submap->descriptors;
    if (d.rows != static_cast<int>(submap->landmarkCount()) || d.type() != CV_8UC1 ||
        d.cols % 8 != 0 || d.cols == 0)
      throw std::invalid_argument("SubmapLocalizer: " + submapName(*submap) + " has " +
                                  std::to_string(submap->landmarkCount()) +
                                  " landmarks but descriptors of " + std::to_string(d.rows) +
                                  " x " + std::to_string(d.cols) +
                                  " (need one CV_8U row per landmark, a multiple of 8 bytes wide)");
  }
  submap_ = std::move(submap);
}

SubmapLocalizer::Mode SubmapLocalizer::mode(bool relocalizing) const {
  const int cap = config_.final_search_radius_px > 0.0 ? config_.search_max_candidates
                                                       : config_.match.max_candidates;
  if (relocalizing)  // the prior has drifted: no close tier
    return {true,
            config_.relocalize_search_radius_px,
            config_.relocalize_min_inliers,
            config_.relocalize_gate_m,
            config_.relocalize_gate_deg,
            config_.relocalize_min_inliers,
            cap,
            config_.relocalize_min_inliers,
            config_.relocalize_gate_m,
            config_.relocalize_gate_deg};
  const int fewest = std::min(config_.close_min_inliers, config_.min_inliers);
  return {false,
          config_.match.search_radius_px,
          config_.min_inliers,
          config_.gate_m,
          config_.gate_deg,
          fewest,
          cap,
          fewest,
          config_.close_gate_m,
          config_.close_gate_deg};
}

LocalizationResult SubmapLocalizer::localize(const vision::StereoFrame& frame,
                                             const geometry::Transform& T_m_c_prior,
                                             bool relocalizing, const Carried& carried) const {
  if (!relocalizing) return run(frame, T_m_c_prior, mode(false), carried);
  // After a dropout the dead-reckoned prior is often still good to centimetres: first the
  // tracking search (fewer distractors than the wide window) with the normal rule, no close
  // tier; the wide search and its stricter rule only when that does not localize.
  Mode tracking = mode(false);
  tracking.close_min_inliers = tracking.min_ransac_inliers = tracking.min_inliers;
  LocalizationResult near = run(frame, T_m_c_prior, tracking, carried);
  if (near.localized) return near;
  LocalizationResult wide = run(frame, T_m_c_prior, mode(true), carried);
  wide.time_ms += near.time_ms;
  return wide;
}

LocalizationResult SubmapLocalizer::search(const vision::StereoFrame& frame,
                                           const geometry::Transform& T_m_c_prior) const {
  Mode m = mode(true);
  m.radius_px = config_.search_radius_px;
  m.min_ransac_inliers = std::min(config_.search_min_ransac_inliers, m.min_inliers);
  m.close_min_inliers = m.min_inliers;  // confirmed by relocalize_min_inliers only
  m.max_candidates = 0;
  return run(frame, T_m_c_prior, m, {});
}

LocalizationResult SubmapLocalizer::run(const vision::StereoFrame& frame,
                                        const geometry::Transform& T_m_c_prior, const Mode& m,
                                        const Carried& carried) const {
  const auto start = std::chrono::steady_clock::now();
  LocalizationResult result;
  result.T_m_c = T_m_c_prior;
  if (!submap_) {
    result.reason = "no submap loaded";
  } else if (frame.size() == 0) {
    result.reason = "empty frame (no features)";
  } else if (submap_->landmarkCount() == 0) {
    result.reason = submapName(*submap_) + " has no landmarks";
  } else {
    if (frame.descriptors.cols != submap_->descriptors.cols ||
        frame.descriptors.rows != static_cast<int>(frame.size()))
      throw std::invalid_argument(
          "SubmapLocalizer: frame descriptors are " + std::to_string(frame.descriptors.cols) +
          " bytes wide (" + std::to_string(frame.descriptors.rows) + " rows for " +
          std::to_string(frame.size()) + " features), " + submapName(*submap_) + "'s " +
          std::to_string(submap_->descriptors.cols));
    estimate(frame, m, carried, result);
  }
  result.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void SubmapLocalizer::estimate(const vision::StereoFrame& frame, const Mode& m,
                               const Carried& carried, LocalizationResult& result) const {
  const LocalizationResult prior = result;
  const double narrow = config_.narrow_search_radius_px;
  if (!m.relocalizing && narrow > 0.0 && narrow < m.radius_px) {
    LocalizationResult first = prior;
    solve(frame, narrow, m, carried, first);
    // A fit on few inliers (the close tier) is kept only if the wider search finds none
    // better: it may hold enough inliers for the normal rule.
    if (first.localized && first.inliers >= m.min_inliers) {
      result = std::move(first);
      return;
    }
    LocalizationResult wide = prior;
    solve(frame, m.radius_px, m, carried, wide);
    result = first.localized && !wide.localized ? std::move(first) : std::move(wide);
  } else {
    solve(frame, m.radius_px, m, carried, result);
  }
  // Few matches among the evenly spread candidates: those that still match may be among the
  // ones left out (re-laid gravel leaves a few in a thousand). Once more with all of them.
  if (!result.localized && !m.relocalizing && m.max_candidates > 0 &&
      result.candidates > m.max_candidates * std::max(1, submap_->landmark_sets) &&
      result.inliers < m.min_inliers) {
    Mode all = m;
    all.max_candidates = 0;
    LocalizationResult uncapped = prior;
    solve(frame, m.radius_px, all, carried, uncapped);
    if (uncapped.localized || uncapped.inliers > result.inliers) result = std::move(uncapped);
  }
}

void SubmapLocalizer::solve(const vision::StereoFrame& frame, double radius_px, const Mode& m,
                            const Carried& carried, LocalizationResult& result) const {
  const geometry::Transform T_c_m_prior = result.T_m_c.inverse();
  Fit fit = matchAndFit(frame, T_c_m_prior, radius_px, m.max_candidates, carried);
  result.carried = fit.carried;
  result.candidates = fit.candidates;
  result.matches = static_cast<int>(fit.cs.size());
  result.inliers = static_cast<int>(fit.inliers.size());
  result.features = matchedFeatures(fit.cs, fit.inliers);
  if (result.matches < m.min_ransac_inliers) {
    result.reason =
        countReason("matches", result.matches, result.candidates, m.min_ransac_inliers) +
        " candidate landmarks";
    return;
  }
  if (result.inliers < m.min_ransac_inliers) {
    result.reason =
        countReason("RANSAC inliers", result.inliers, result.matches, m.min_ransac_inliers) +
        " matches";
    return;
  }
  rematchAndRefine(frame, carried, fit);
  result.carried = fit.carried;
  const geometry::Transform T_m_c = fit.T_c_m.inverse();
  const geometry::Transform correction = result.T_m_c.inverse() * T_m_c;
  result.matches = static_cast<int>(fit.cs.size());
  result.inliers = static_cast<int>(fit.inliers.size());
  result.rms_px = fit.rms_px;
  result.features = matchedFeatures(fit.cs, fit.inliers);
  result.quality = static_cast<double>(result.inliers) / result.matches;
  result.correction_m = correction.translation().norm();
  result.correction_deg = geometry::rotationAngle(correction) * kRadToDeg;
  result.fit = T_m_c;
  result.inlier_landmarks.clear();
  result.inlier_features.clear();
  result.inlier_points_m.clear();
  for (int i : fit.inliers) {
    const odometry::Correspondence& c = fit.cs[static_cast<std::size_t>(i)];
    result.inlier_landmarks.push_back(c.ref);
    result.inlier_features.push_back(c.cur);
    result.inlier_points_m.push_back(c.p_r);
  }
  result.reason = gateReason(result, m);
  if (!result.reason.empty()) return;
  result.localized = true;
  result.T_m_c = T_m_c;
}

SubmapLocalizer::Fit SubmapLocalizer::matchAndFit(const vision::StereoFrame& frame,
                                                  const geometry::Transform& T_c_m_prior,
                                                  double radius_px, int max_candidates,
                                                  const Carried& carried) const {
  LandmarkMatchConfig match = config_.match;
  match.search_radius_px = radius_px;
  match.max_candidates = max_candidates * std::max(1, submap_->landmark_sets);
  LandmarkMatches lm = matchLandmarks(rig_, *submap_, frame, T_c_m_prior, match);
  Fit fit;
  fit.candidates = lm.candidates;
  fit.cs = std::move(lm.correspondences);
  fit.carried = addCarried(frame, T_c_m_prior, carried, fit.cs);
  fit.T_c_m = T_c_m_prior;
  if (fit.cs.size() < 3) return fit;
  std::mt19937 rng(config_.seed);
  LandmarkRansacResult ransac =
      estimateLandmarkPose(rig_, fit.cs, T_c_m_prior, config_.ransac, rng);
  fit.inliers = std::move(ransac.inliers);
  fit.T_c_m = ransac.T_c_m;
  return fit;
}

// Matches again around the RANSAC estimate in a small window (the wide first
// search loses matches to the ratio test among its many neighbours), keeps
// whichever set has more inliers and refines the pose on it.
void SubmapLocalizer::rematchAndRefine(const vision::StereoFrame& frame, const Carried& carried,
                                       Fit& fit) const {
  if (config_.final_search_radius_px > 0.0) {
    LandmarkMatchConfig match = config_.match;
    match.search_radius_px = config_.final_search_radius_px;
    match.max_candidates = 0;
    LandmarkMatches lm = matchLandmarks(rig_, *submap_, frame, fit.T_c_m, match);
    const int added = addCarried(frame, fit.T_c_m, carried, lm.correspondences);
    std::vector<int> inliers =
        oneSidedInliers(rig_, fit.T_c_m, lm.correspondences, config_.ransac.threshold_px);
    if (inliers.size() > fit.inliers.size()) {
      fit.cs = std::move(lm.correspondences);
      fit.inliers = std::move(inliers);
      fit.carried = added;
    }
  }
  const odometry::RefineResult refined = refine(rig_, config_, fit.T_c_m, fit.cs, fit.inliers);
  fit.T_c_m = refined.T_c_r;
  fit.rms_px = refined.rms_px;
}

int SubmapLocalizer::addCarried(const vision::StereoFrame& frame, const geometry::Transform& T_c_m,
                                const Carried& carried,
                                std::vector<odometry::Correspondence>& cs) const {
  if (carried.empty()) return 0;
  const int landmarks = static_cast<int>(submap_->landmarkCount());
  const int features = static_cast<int>(frame.size());
  std::vector<char> feature_used(frame.size(), 0), landmark_used(submap_->landmarkCount(), 0);
  for (const odometry::Correspondence& c : cs) {
    feature_used[static_cast<std::size_t>(c.cur)] = 1;
    if (c.ref >= 0) landmark_used[static_cast<std::size_t>(c.ref)] = 1;
  }
  int added = 0;
  for (const CarriedMatch& m : carried) {
    if (m.feature < 0 || m.feature >= features || m.landmark >= landmarks) continue;
    const bool in_set = m.landmark >= 0;
    if (!in_set && !m.p_m.allFinite()) continue;
    char& f_used = feature_used[static_cast<std::size_t>(m.feature)];
    if (f_used || (in_set && landmark_used[static_cast<std::size_t>(m.landmark)])) continue;
    f_used = 1;
    if (in_set) landmark_used[static_cast<std::size_t>(m.landmark)] = 1;
    const geometry::Vec3 p_m =
        in_set ? geometry::Vec3(submap_->landmarks_m.col(m.landmark).cast<double>()) : m.p_m;
    const geometry::Vec3 p_c = T_c_m * p_m;
    if (!(p_c.z() > 0.0)) continue;  // behind the camera under the prior: no prediction
    const vision::StereoFeature& f = frame.features[static_cast<std::size_t>(m.feature)];
    cs.push_back({m.landmark, m.feature, p_m, camera::project(rig_, p_c), f.p_c, f.obs});
    ++added;
  }
  return added;
}

std::string SubmapLocalizer::gateReason(const LocalizationResult& r, const Mode& m) const {
  const bool close_tier = r.inliers < m.min_inliers && r.inliers >= m.close_min_inliers;
  if (r.inliers < m.min_inliers && !close_tier)
    return countReason("inliers", r.inliers, r.matches, m.min_inliers) + " matches";
  if (r.rms_px > config_.max_rms_px)
    return format("rms %.2f px exceeds %.2f px", r.rms_px, config_.max_rms_px);
  if (close_tier && (r.correction_m > m.close_gate_m || r.correction_deg > m.close_gate_deg)) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "%d inliers of %d matches (need %d, or %d with a correction within %.2f m and "
                  "%.1f deg; it is %.2f m, %.1f deg)",
                  r.inliers, r.matches, m.min_inliers, m.close_min_inliers, m.close_gate_m,
                  m.close_gate_deg, r.correction_m, r.correction_deg);
    return text;
  }
  if (r.correction_m > m.gate_m)
    return format("correction %.2f m exceeds gate %.2f m", r.correction_m, m.gate_m);
  if (r.correction_deg > m.gate_deg)
    return format("correction %.2f deg exceeds gate %.2f deg", r.correction_deg, m.gate_deg);
  return {};
}

}  // namespace vtr::localization
