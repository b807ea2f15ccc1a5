#include "vtr/map/submap_builder_config.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

namespace vtr::map {
namespace {

std::string describe(const char* key, const char* rule, double value) {
  std::ostringstream out;
  out << key << " must be " << rule << ", got " << value;
  return out.str();
}

}  // namespace

std::optional<std::string> validationError(const SubmapBuilderConfig& c) {
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!positive(c.min_spacing_m)) return describe("min_spacing_m", "> 0", c.min_spacing_m);
  if (!positive(c.path_length_m) || c.path_length_m < 2.0 * c.min_spacing_m)
    return describe("path_length_m", ">= 2 * min_spacing_m", c.path_length_m);
  if (!(c.overlap >= 0.0 && c.overlap <= 0.9)) return describe("overlap", "in [0, 0.9]", c.overlap);
  if (c.min_track_frames < 1) return describe("min_track_frames", ">= 1", c.min_track_frames);
  if (c.max_landmarks < 0) return describe("max_landmarks", ">= 0", c.max_landmarks);
  if (!positive(c.plane.sigma_m)) return describe("plane.sigma_m", "> 0", c.plane.sigma_m);
  if (!positive(c.plane.tau_m)) return describe("plane.tau_m", "> 0", c.plane.tau_m);
  if (c.plane.min_weighted_landmarks < 3)
    return describe("plane.min_weighted_landmarks", ">= 3", c.plane.min_weighted_landmarks);
  if (!(c.plane.min_spread_ratio >= 0.0 && c.plane.min_spread_ratio < 1.0))
    return describe("plane.min_spread_ratio", "in [0, 1)", c.plane.min_spread_ratio);
  if (!(c.plane.max_normal_tilt_deg > 0.0 && c.plane.max_normal_tilt_deg <= 90.0))
    return describe("plane.max_normal_tilt_deg", "in (0, 90]", c.plane.max_normal_tilt_deg);
  return std::nullopt;
}

std::string toJson(const SubmapBuilderConfig& c) {
  const nlohmann::ordered_json plane = {{"sigma_m", c.plane.sigma_m},
                                        {"tau_m", c.plane.tau_m},
                                        {"min_weighted_landmarks", c.plane.min_weighted_landmarks},
                                        {"min_spread_ratio", c.plane.min_spread_ratio},
                                        {"max_normal_tilt_deg", c.plane.max_normal_tilt_deg}};
  const nlohmann::ordered_json j = {{"min_spacing_m", c.min_spacing_m},
                                    {"path_length_m", c.path_length_m},
                                    {"overlap", c.overlap},
                                    {"min_track_frames", c.min_track_frames},
                                    {"max_landmarks", c.max_landmarks},
                                    {"plane", plane}};
  return j.dump();
}

}  // namespace vtr::map
