#pragma once
// What a map store says about its route (the `meta` table, docs/map-format.md):
// the stereo rig and camera mount it was taught with, the feature type, the
// config used, when and from what it was taught, and whether the teach pass
// finished.
#include <map>
#include <string>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/geometry/se3.hpp"
#include "vtr/vision/stereo_frame.hpp"

namespace vtr::map {

struct MapMetadata {
  camera::StereoRig rig;
  geometry::Transform T_v_c = geometry::Transform::Identity();  ///< camera mount
  vision::FeatureType feature_type = vision::FeatureType::kOrbUpright;
  int descriptor_bytes = 32;
  std::string config;              ///< the teach config (JSON or YAML text)
  std::string created_utc;         ///< ISO 8601, filled by MapStore::create if empty
  std::string source;              ///< dataset path or simulator world
  std::string state = "teaching";  ///< "teaching" until MapStore::finish, then "complete"
  std::string completed_utc;
};

/// The meta table rows of `metadata` (numbers written to round-trip exactly).
std::map<std::string, std::string> toKeyValues(const MapMetadata& metadata);

/// Parses meta rows; throws std::invalid_argument naming the missing or bad key: a number
/// that is not finite, a size that is not a whole number in range, a rig that
/// camera::validationError refuses, a mount T_v_c that is not rigid.
MapMetadata fromKeyValues(const std::map<std::string, std::string>& rows);

/// The current UTC time as "YYYY-MM-DDTHH:MM:SSZ".
std::string utcNow();

}  // namespace vtr::map
