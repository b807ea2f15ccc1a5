#include "vtr/odometry/frame_estimate.hpp"

namespace vtr::odometry {

const char* toString(TrackingStatus status) {
  switch (status) {
    case TrackingStatus::kFirstFrame:
      return "first";
    case TrackingStatus::kTracked:
      return "tracked";
    case TrackingStatus::kPredicted:
      return "predicted";
  }
  return "unknown";
}

}  // namespace vtr::odometry
