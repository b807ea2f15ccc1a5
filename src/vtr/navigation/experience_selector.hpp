#pragma once
// Which stored experiences of the current submap a repeat frame is localized against
// (design.md 4; map/experience.hpp). The teach's landmarks are always used; of the stored
// repeat experiences, up to ExperienceConfig::select are chosen, by
//
//   score(e) = votes(e) + success_weight * success(pass of e)
//
//   votes(e):   share of (up to vote_features, evenly spread) features of the current frame
//               that have a descriptor within vote_distance among e's landmarks: how much
//               e looks like now (brute force, a few ms; computed only when there are more
//               stored experiences than are selected);
//   success(p): running mean over this pass's frames of the share of localization inliers
//               that came from pass p's experiences: what worked along the last metres,
//               carried across submaps by pass, so the experience of the same pass (the same
//               light, the same gravel) is preferred in the next submap too.
//
// The chosen landmarks are concatenated behind the teach's into one submap (teach geometry:
// path, plane, edges), so one RANSAC sees them all, and the localizer's mutual-best matching
// keeps, per frame feature, the landmark (of whichever experience) it resembles most.
// Selection is redone on entering a submap, every reselect_frames frames and after a frame
// that did not localize.
#include <map>
#include <memory>
#include <vector>

#include "vtr/localization/submap_localizer.hpp"
#include "vtr/map/experience.hpp"
#include "vtr/map/submap.hpp"
#include "vtr/navigation/experience_config.hpp"
#include "vtr/vision/stereo_frame.hpp"

namespace vtr::navigation {

/// A contiguous block of landmarks of the combined submap and where it came from.
struct ExperienceBlock {
  map::PassId pass;  ///< map::kTeachPass for the teach's own landmarks
  int begin = 0, end = 0;
  double votes = 0.0;  ///< at the last selection
  double score = 0.0;
};

/// Teach landmarks then each experience's, in one submap with the teach's geometry.
std::shared_ptr<const map::Submap> combineLandmarks(
    const map::Submap& teach, const std::vector<const map::SubmapExperience*>& experiences,
    std::vector<ExperienceBlock>* blocks = nullptr);

/// Share of `frame`'s sampled features with a descriptor within max_distance in `descriptors`.
double appearanceVotes(const vision::StereoFrame& frame, const cv::Mat& descriptors,
                       int max_distance, int max_features);

class ExperienceSelector {
 public:
  /// Throws std::invalid_argument for a bad config.
  explicit ExperienceSelector(const ExperienceConfig& config);

  /// A new current submap and its stored experiences. The uses of the previous one are kept
  /// for takeUses().
  void setSubmap(std::shared_ptr<const map::Submap> teach,
                 std::vector<std::shared_ptr<const map::SubmapExperience>> stored);
  /// The submap to localize this frame against when the selection changed, else nullptr
  /// (the previous one stands). The first call after setSubmap() always returns one.
  std::shared_ptr<const map::Submap> select(const vision::StereoFrame& frame);
  /// After localizing against the current selection: inliers credited to their passes.
  void observe(const localization::LocalizationResult& result);
  /// Per submap left (or the current one with `current`), each stored experience that was
  /// selected, and whether it gave inliers; cleared.
  std::vector<map::ExperienceUse> takeUses(bool current = false);

  const std::vector<ExperienceBlock>& blocks() const { return blocks_; }
  std::size_t storedCount() const { return stored_.size(); }
  /// Inliers per pass on the last observed frame.
  const std::map<map::PassId, int>& lastInliers() const { return last_inliers_; }

 private:
  std::vector<std::size_t> choose(const vision::StereoFrame& frame);
  void noteUses();

  ExperienceConfig config_;
  std::shared_ptr<const map::Submap> teach_;
  std::vector<std::shared_ptr<const map::SubmapExperience>> stored_;
  std::vector<std::size_t> chosen_;  ///< indices into stored_
  std::vector<ExperienceBlock> blocks_;
  std::vector<double> scores_;  ///< per stored_, at the last selection (empty: all selected)
  std::map<map::PassId, double> success_;
  std::map<map::PassId, int> last_inliers_;
  std::map<map::PassId, bool> used_;  ///< this submap: selected, gave inliers
  std::vector<map::ExperienceUse> uses_;
  int since_select_ = 0;
  bool fresh_ = false;
  bool failed_ = false;
};

}  // namespace vtr::navigation
