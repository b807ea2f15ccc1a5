#pragma once
// What the repeat pipeline needs from localization (design.md section 4): set the current
// submap, then per frame estimate T_m_c from the frame's stereo features matched to the
// submap's landmarks, guided by a prior. The interface mirrors
// localization::SubmapLocalizer so either can be plugged into RepeatPipeline.
#include <memory>
#include <string>

#include "vtr/geometry/se3.hpp"
#include "vtr/map/submap.hpp"
#include "vtr/vision/stereo_frame.hpp"

namespace vtr::navigation {

struct MapLocalization {
  bool localized = false;
  std::string reason;  ///< why not, when !localized
  geometry::Transform T_m_c = geometry::Transform::Identity();
  int matches = 0;
  int inliers = 0;
  double quality = 0.0;  ///< inliers / matches
};

class MapLocalizer {
 public:
  virtual ~MapLocalizer() = default;
  virtual void setSubmap(std::shared_ptr<const map::Submap> submap) = 0;
  /// relocalizing: the prior is poor (first frame, after a dropout): search wider and gate looser.
  virtual MapLocalization localize(const vision::StereoFrame& frame,
                                   const geometry::Transform& T_m_c_prior, bool relocalizing) = 0;
};

}  // namespace vtr::navigation
