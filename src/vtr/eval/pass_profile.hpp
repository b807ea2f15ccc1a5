#pragma once
// PassProfile: how one pass's cost grows with distance, sampled every few metres (the long
// run of `vtr demo --long`): resident memory of the process, processing cost per frame,
// submaps touched and handoff waits. Plain data; the observer that records it is
// vtr/observers/profile_observer.hpp, the figures vtr/report/long_run_figures.hpp.
#include <cstddef>
#include <string>
#include <vector>

namespace vtr::eval {

/// The pass at one distance.
struct ProfileSample {
  double distance_m = 0.0;        ///< driven since the pass's first frame (ground truth)
  double rss_mb = 0.0;            ///< resident memory of the process (VmRSS), MB
  double ms_per_frame = 0.0;      ///< mean processing cost of the frames since the last sample
  std::size_t frames = 0;         ///< processed so far in the pass
  std::size_t submaps = 0;        ///< teach: submaps written; repeat: submaps loaded (handoffs + 1)
  std::size_t handoff_waits = 0;  ///< repeat: handoffs so far that waited for a preload
};

struct PassProfile {
  std::string name;
  std::vector<ProfileSample> samples;  ///< increasing distance_m
};

}  // namespace vtr::eval
