#pragma once
// Passes over recorded datasets through the runtime (FrameDelivery::kEveryFrame: every
// frame processed, in order): a teach, and an open-loop repeat that localizes a recording
// against a map without control, for `vtr teach --dataset` and `vtr repeat --dataset`.
//
// Open loop, with ground truth in both recordings, the localization error is
//
//   error = | r_m_c(estimated) - r_m_c(true) |,  T_m_c(true) = T_w_m^-1 T_w_c,
//
// where m is the teach camera at the first reference pose of the submap in memory (found
// in the teach recording's ground truth by its timestamp) and c the repeat camera: the error
// of the localization itself, in the frame the tracker would steer in. With a separate teach
// recording (--teach-dataset) the repeat's truth is first put in the teach's world frame w
// (io/ground_truth_frame.hpp: one Mercator origin for two KITTI drives); truths that cannot
// be related give no error, with the reason.
#include <filesystem>
#include <memory>
#include <string>

#include "vtr/eval/localization_metrics.hpp"
#include "vtr/io/stereo_dataset.hpp"
#include "vtr/navigation/teach_pipeline.hpp"
#include "vtr/passes/stop_check.hpp"
#include "vtr/runtime/pass_outcome.hpp"
#include "vtr/runtime/runtime_config.hpp"
#include "vtr/runtime/sensor_health.hpp"

namespace vtr::passes {

struct DatasetTeachOptions {
  std::size_t first = 0, every = 1;  ///< frames first, first + every, ...
  std::size_t max_frames = 0;        ///< 0: all
  bool replace = false;
  double pace = 0.0;  ///< play at this multiple of the camera rate (1: real time), 0: at once
  bool progress = true;
  runtime::Config config;
  StopPtr stop;  ///< checked between frames: stops the teach, keeping its finished submaps
};

struct DatasetTeachResult {
  navigation::TeachSummary summary;
  std::string note;  ///< e.g. that the dataset gives no camera mount
};

/// Throws std::invalid_argument for bad options, io::DatasetError or MapStoreError naming the
/// file for bad input, runtime::Interrupted when stopped by options.stop.
DatasetTeachResult teachDataset(const std::filesystem::path& dataset,
                                const std::filesystem::path& map, const DatasetTeachOptions& o);
/// The same on a recording already opened (a rosbag, say); `where` names it in the map's
/// source and in notes (the path it was opened from).
DatasetTeachResult teachDataset(std::shared_ptr<const io::StereoDataset> dataset,
                                const std::string& where, const std::filesystem::path& map,
                                const DatasetTeachOptions& o);

struct LocalizeOptions {
  std::filesystem::path map, dataset;
  std::filesystem::path teach_dataset;  ///< recording the map was taught from; empty: dataset
  std::size_t first = 0, every = 1;
  double gain = 1.0;  ///< brightness factor applied to both images, (0, 4]
  bool reverse = false;
  double pace = 0.0;  ///< play at this multiple of the camera rate (1: real time), 0: at once
  std::filesystem::path log;  ///< per-frame CSV
  bool progress = true;
  runtime::Config config;
  StopPtr stop;  ///< checked between frames: aborts the pass
};

struct LocalizeResult {
  eval::LocalizationSummary summary;  ///< of the frames the pass processed
  bool have_truth = false;
  std::string truth_note;  ///< why there is no error measured (when !have_truth), if known
  std::size_t handoffs = 0;
  std::size_t selected = 0;        ///< frames of the recording selected (first, every)
  std::size_t skipped_frames = 0;  ///< skipped for a sensor fault (runtime::SensorHealth)
  std::size_t after_end = 0;       ///< selected but after the pass ended (the route's end)
  runtime::SensorFaultCounts faults;
  /// How the pass ended: completed at the route's end, or stopped; source_ended when the
  /// recording ended first (its figures are then what the map stores for the pass, too).
  runtime::PassOutcome outcome;
};

/// Throws runtime::Interrupted when stopped by o.stop.
LocalizeResult localizeDataset(const LocalizeOptions& o);
/// The same on recordings already opened (o.dataset and o.teach_dataset are not used):
/// `teach` is the recording the map was taught from, null when it is `data`.
LocalizeResult localizeDataset(const LocalizeOptions& o,
                               std::shared_ptr<const io::StereoDataset> data,
                               std::shared_ptr<const io::StereoDataset> teach);

}  // namespace vtr::passes
