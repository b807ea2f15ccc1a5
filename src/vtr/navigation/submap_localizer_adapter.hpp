#pragma once
// localization::SubmapLocalizer behind the repeat pipeline's MapLocalizer interface
// (the default localizer of RepeatPipeline).
#include "vtr/localization/submap_localizer.hpp"
#include "vtr/navigation/map_localizer.hpp"

namespace vtr::navigation {

class SubmapLocalizerAdapter final : public MapLocalizer {
 public:
  SubmapLocalizerAdapter(const camera::StereoRig& rig,
                         const localization::LocalizationConfig& config)
      : localizer_(rig, config) {}
  void setSubmap(std::shared_ptr<const map::Submap> submap) override {
    localizer_.setSubmap(std::move(submap));
  }
  localization::LocalizationResult localize(
      const vision::StereoFrame& frame, const geometry::Transform& T_m_c_prior, bool relocalizing,
      const std::vector<localization::CarriedMatch>& carried) override {
    return localizer_.localize(frame, T_m_c_prior, relocalizing, carried);
  }
  localization::LocalizationResult search(const vision::StereoFrame& frame,
                                          const geometry::Transform& T_m_c_prior) override {
    return localizer_.search(frame, T_m_c_prior);
  }

 private:
  localization::SubmapLocalizer localizer_;
};

}  // namespace vtr::navigation
