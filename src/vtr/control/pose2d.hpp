#pragma once
// The path tracker works on geometry::Pose2D (vtr's one planar pose type); this header
// makes it available as control::Pose2D.
#include "vtr/geometry/pose2d.hpp"

namespace vtr::control {

using geometry::Pose2D;

}  // namespace vtr::control
