#pragma once
// What the repeat pipeline needs from localization (design.md section 4): set the current
// submap, then per frame estimate T_m_c from the frame's stereo features matched to the
// submap's landmarks, guided by a prior. localization::SubmapLocalizer is the default
// (SubmapLocalizerAdapter); tests plug in fakes.
#include <memory>
#include <vector>

#include "vtr/geometry/se3.hpp"
#include "vtr/localization/submap_localizer.hpp"
#include "vtr/map/submap.hpp"
#include "vtr/vision/stereo_frame.hpp"

namespace vtr::navigation {

class MapLocalizer {
 public:
  virtual ~MapLocalizer() = default;
  virtual void setSubmap(std::shared_ptr<const map::Submap> submap) = 0;
  /// relocalizing: the prior is poor (first frame, after a dropout): search wider and gate looser.
  /// carried: matches known from earlier frames along VO tracks (tracked_matches.hpp).
  virtual localization::LocalizationResult localize(
      const vision::StereoFrame& frame, const geometry::Transform& T_m_c_prior, bool relocalizing,
      const std::vector<localization::CarriedMatch>& carried) = 0;
  /// The start search (start_search.hpp): the vehicle stands still, one hypothesis of
  /// several; slower and more thorough. Defaults to a relocalizing localize().
  virtual localization::LocalizationResult search(const vision::StereoFrame& frame,
                                                  const geometry::Transform& T_m_c_prior) {
    return localize(frame, T_m_c_prior, true, {});
  }
};

}  // namespace vtr::navigation
