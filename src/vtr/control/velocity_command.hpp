#pragma once
// Unicycle command and the driving direction of a repeat pass.
#include <string_view>

namespace vtr::control {

/// Linear and angular velocity of the unicycle: x' = v cos(theta), y' = v sin(theta),
/// theta' = omega. v < 0 drives backwards.
struct VelocityCommand {
  double v = 0.0;      // m/s along the vehicle x-axis
  double omega = 0.0;  // rad/s about the vehicle z-axis (up)
};

/// Direction of travel along a reference path. In kReverse the vehicle drives the taught
/// path from its end to its start with the camera still facing the taught direction, so
/// the commanded v is negative (the paper's "either direction").
enum class Direction { kForward, kReverse };

/// +1 for kForward, -1 for kReverse.
constexpr double directionSign(Direction d) { return d == Direction::kForward ? 1.0 : -1.0; }

constexpr std::string_view toString(Direction d) {
  return d == Direction::kForward ? "forward" : "reverse";
}

}  // namespace vtr::control
