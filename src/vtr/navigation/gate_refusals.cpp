#include "vtr/navigation/gate_refusals.hpp"

namespace vtr::navigation {
namespace {

constexpr double kAgreeM = 0.05;  // corrections of consecutive refusals agree to this
constexpr double kAgreeRad = 1.0 * M_PI / 180.0;

}  // namespace

void GateRefusals::observe(const localization::LocalizationResult& result,
                           const geometry::Transform& prior) {
  const bool refused_by_gate =
      !result.localized && result.fit && result.inliers >= config_.relocalize_min_inliers &&
      (result.correction_m > config_.gate_m || result.correction_deg > config_.gate_deg);
  if (!refused_by_gate) {
    streak_ = 0;
    return;
  }
  const geometry::Transform correction = prior.inverse() * *result.fit;
  const geometry::Transform change = last_correction_.inverse() * correction;
  const bool agrees =
      geometry::translationNorm(change) <= kAgreeM && geometry::rotationAngle(change) <= kAgreeRad;
  streak_ = streak_ > 0 && agrees ? streak_ + 1 : 1;
  last_correction_ = correction;
}

}  // namespace vtr::navigation
