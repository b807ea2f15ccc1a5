#pragma once
// Open-loop repeat on a recorded sequence, for the real-image localization
// test and benchmark: teach a map from every other frame (the even ones),
// then localize the remaining (odd) frames against it.
//
// Teach: StereoExtractor -> VisualOdometry -> SubmapBuilder on frames 0, 2, 4...
// (the teach odometry frame o is the camera of frame 0). Repeat on frames
// 1, 3, 5...: its own VO propagates the last pose, T_o_c = T_o_c_prev T_prev_c;
// the submap whose reference path middle is nearest is the one in memory, and
// the prior is T_m_c = T_o_m^-1 T_o_c (T_o_m chains the submaps here, as the
// edges would: the route manager is not part of this open-loop check). The
// first frame has no prior (identity, 1 frame off) and so relocalizes.
#include <algorithm>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "vtr/io/stereo_dataset.hpp"
#include "vtr/localization/submap_localizer.hpp"
#include "vtr/map/submap_builder.hpp"
#include "vtr/odometry/visual_odometry.hpp"
#include "vtr/vision/stereo_extractor.hpp"

namespace vtr::localization::testing {

using Submaps = std::vector<std::shared_ptr<const map::Submap>>;

inline camera::StereoPair loadScaled(const io::StereoDataset& data, std::size_t i, double gain) {
  camera::StereoPair images = data.load(i);
  if (gain != 1.0) {
    images.left.convertTo(images.left, -1, gain);
    images.right.convertTo(images.right, -1, gain);
  }
  return images;
}

/// Submaps taught from frames first, first + step, ...
inline Submaps teachEveryOther(const io::StereoDataset& data, std::size_t first = 0,
                               std::size_t step = 2) {
  vision::StereoExtractor extractor(data.rig());
  odometry::VisualOdometry vo(data.rig());
  map::SubmapBuilder builder(data.T_v_c().value_or(geometry::Transform::Identity()).inverse());
  Submaps submaps;
  for (std::size_t i = first; i < data.size(); i += step) {
    const camera::StereoPair images = data.load(i);
    const vision::StereoFrame frame = extractor.extract(images.left, images.right, images.stamp);
    odometry::FrameEstimate estimate = vo.process(frame);
    if (auto submap = builder.add(frame, estimate))
      submaps.push_back(std::make_shared<map::Submap>(std::move(*submap)));
  }
  if (auto submap = builder.flush())
    submaps.push_back(std::make_shared<map::Submap>(std::move(*submap)));
  return submaps;
}

/// The submap whose middle reference pose is nearest the position r_o_c.
inline std::size_t nearestSubmap(const Submaps& submaps, const geometry::Vec3& r_o_c) {
  std::size_t best = 0;
  double best_d = 1e300;
  for (std::size_t k = 0; k < submaps.size(); ++k) {
    const map::Submap& s = *submaps[k];
    const geometry::Vec3 r = (s.T_o_m * s.T_m_v(s.reference.size() / 2)).translation();
    const double d = (r - r_o_c).norm();
    if (d < best_d) best_d = d, best = k;
  }
  return best;
}

struct RepeatFrame {
  std::size_t dataset_index = 0;
  std::size_t submap = 0;  ///< index into the submaps
  LocalizationResult result;
  geometry::Transform T_o_c;  ///< the pose carried on (localized, or VO-propagated)
};

struct RepeatOptions {
  std::size_t first = 1;
  std::size_t step = 2;
  double gain = 1.0;  ///< image brightness factor
  /// Frames [blackout_begin, blackout_end) are black (a dropout).
  std::size_t blackout_begin = 0;
  std::size_t blackout_end = 0;
  LocalizationConfig config;
};

/// Localizes frames first, first + step, ... of `data`.
inline std::vector<RepeatFrame> repeatOpenLoop(const io::StereoDataset& data,
                                               const Submaps& submaps,
                                               const RepeatOptions& options = {}) {
  vision::StereoExtractor extractor(data.rig());
  odometry::VisualOdometry vo(data.rig());
  SubmapLocalizer localizer(data.rig(), options.config);
  std::vector<RepeatFrame> out;
  geometry::Transform T_o_c = geometry::Transform::Identity();
  bool relocalizing = true;
  for (std::size_t i = options.first; i < data.size(); i += options.step) {
    const bool black = i >= options.blackout_begin && i < options.blackout_end;
    const camera::StereoPair images = loadScaled(data, i, black ? 0.0 : options.gain);
    const vision::StereoFrame frame = extractor.extract(images.left, images.right, images.stamp);
    T_o_c = T_o_c * vo.process(frame).T_prev_c;
    RepeatFrame rf{i, nearestSubmap(submaps, T_o_c.translation()), {}, {}};
    const map::Submap& submap = *submaps[rf.submap];
    if (localizer.submap() != &submap) localizer.setSubmap(submaps[rf.submap]);
    rf.result = localizer.localize(frame, submap.T_o_m.inverse() * T_o_c, relocalizing);
    if (rf.result.localized) T_o_c = submap.T_o_m * rf.result.T_m_c;
    relocalizing = !rf.result.localized;
    rf.T_o_c = T_o_c;
    out.push_back(rf);
  }
  return out;
}

inline double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5));
  return v[k];
}

}  // namespace vtr::localization::testing
