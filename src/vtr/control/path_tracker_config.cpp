#include "vtr/control/path_tracker_config.hpp"

#include <cmath>
#include <sstream>
#include <utility>

namespace vtr::control {
namespace {

std::string describe(const char* name, const char* rule, double value) {
  std::ostringstream out;
  out << name << " must be " << rule << ", got " << value;
  return out.str();
}

}  // namespace

std::optional<std::string> validationError(const PathTrackerConfig& c) {
  const std::pair<const char*, double> positive[] = {{"nominal_speed", c.nominal_speed},
                                                     {"max_accel", c.max_accel},
                                                     {"max_decel", c.max_decel},
                                                     {"stop_decel", c.stop_decel},
                                                     {"max_omega", c.max_omega},
                                                     {"max_lateral_accel", c.max_lateral_accel},
                                                     {"lateral_slowdown", c.lateral_slowdown},
                                                     {"heading_slowdown", c.heading_slowdown},
                                                     {"k_lateral", c.k_lateral},
                                                     {"k_heading", c.k_heading},
                                                     {"goal_tolerance", c.goal_tolerance}};
  for (const auto& [name, value] : positive)
    if (!(value > 0.0) || !std::isfinite(value)) return describe(name, "a positive number", value);
  if (!(c.min_speed >= 0.0) || c.min_speed > c.nominal_speed)
    return describe("min_speed", "in [0, nominal_speed]", c.min_speed);
  if (!(c.curvature_lookahead >= 0.0) || !std::isfinite(c.curvature_lookahead))
    return describe("curvature_lookahead", ">= 0", c.curvature_lookahead);
  if (!(c.min_error_speed_factor > 0.0 && c.min_error_speed_factor <= 1.0))
    return describe("min_error_speed_factor", "in (0, 1]", c.min_error_speed_factor);
  if (!(c.min_curvature_denominator > 0.0 && c.min_curvature_denominator <= 1.0))
    return describe("min_curvature_denominator", "in (0, 1]", c.min_curvature_denominator);
  if (c.search_window == 0) return "search_window must be at least 1, got 0";
  return std::nullopt;
}

}  // namespace vtr::control
