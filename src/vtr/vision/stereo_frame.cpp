#include "vtr/vision/stereo_frame.hpp"

namespace vtr::vision {

const char* toString(FeatureType type) {
  switch (type) {
    case FeatureType::kOrb:
      return "orb";
    case FeatureType::kOrbUpright:
      return "orb-upright";
  }
  return "unknown";
}

}  // namespace vtr::vision
