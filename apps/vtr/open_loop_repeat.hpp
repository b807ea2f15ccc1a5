#pragma once
// `vtr repeat --map ROUTE --dataset DIR`: localize a recorded sequence against a map open
// loop (no control), optionally a subset of its frames (--first, --every) with their
// brightness scaled (--gain), and, when ground truth exists for both the teach and the
// repeat recording, measure the localization error:
//
//   error = | r_m_c(estimated) - r_m_c(true) |,  T_m_c(true) = T_w_m^-1 T_w_c,
//
// where m is the teach camera at the first reference pose of the submap in memory (found
// in the teach recording's ground truth by its timestamp) and c the repeat camera. This
// is the error of the localization itself, in the frame the tracker would steer in; the
// teach odometry's drift between submaps does not enter it.
#include <cstddef>
#include <string>

namespace vtr::cli {

struct OpenLoopOptions {
  std::string map;
  std::string dataset;  ///< the recording to localize
  std::string
      teach_dataset;      ///< recording the map was taught from (ground truth of m); empty: dataset
  std::size_t first = 0;  ///< frames first, first + every, ...
  std::size_t every = 1;
  double gain = 1.0;  ///< brightness factor applied to both images
  bool reverse = false;
  std::string log;      ///< per-frame CSV
  std::string summary;  ///< JSON summary, empty: none
};

/// Runs the open-loop repeat, prints a summary and writes the log. Throws
/// std::invalid_argument for bad options, io::DatasetError / RepeatRefused for bad input.
void repeatOpenLoop(const OpenLoopOptions& options);

}  // namespace vtr::cli
