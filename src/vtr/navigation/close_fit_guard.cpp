#include "vtr/navigation/close_fit_guard.hpp"

#include <cmath>
#include <cstdio>

namespace vtr::navigation {

bool CloseFitGuard::check(localization::LocalizationResult& result,
                          const geometry::Transform& prior) {
  if (!result.localized) return false;
  if (result.inliers >= config_.min_inliers) {
    anchor(result.T_m_c);
    return false;
  }
  const geometry::Transform d = T_m_c_vo_.inverse() * result.T_m_c;
  const double m = d.translation().norm(), deg = geometry::rotationAngle(d) * 180.0 / M_PI;
  if (m <= config_.close_gate_m && deg <= config_.close_gate_deg) return false;
  char text[200];
  std::snprintf(text, sizeof text,
                "%d inliers: the fit is %.2f m, %.1f deg from VO since the last fit of %d or more "
                "inliers (close gate %.2f m, %.1f deg)",
                result.inliers, m, deg, config_.min_inliers, config_.close_gate_m,
                config_.close_gate_deg);
  result.localized = false;
  result.reason = text;
  result.T_m_c = prior;
  return true;
}

}  // namespace vtr::navigation
