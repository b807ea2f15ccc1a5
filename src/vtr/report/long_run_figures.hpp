#pragma once
// The figures `vtr demo --long` adds to the repeat report (repeat_report.hpp):
//
//   reconstruction.png  the teach's submaps chained through their edges against ground truth,
//                       top view and height along the route (the paper's Fig. 6)
//   memory.png          resident memory of the process against distance, per pass
//   profile.png         processing cost per frame, submaps written / loaded and handoff waits
//                       against distance, per pass (flat but for the submap count)
#include <filesystem>
#include <vector>

#include "vtr/eval/pass_profile.hpp"
#include "vtr/eval/reconstruction.hpp"

namespace vtr::report {

/// Each throws std::runtime_error naming the file when it cannot be written.
void reconstructionFigure(const std::filesystem::path& file, const eval::Reconstruction& r);
void memoryFigure(const std::filesystem::path& file, const std::vector<eval::PassProfile>& passes);
void profileFigure(const std::filesystem::path& file, const std::vector<eval::PassProfile>& passes);

}  // namespace vtr::report
