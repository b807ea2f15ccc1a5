#pragma once
// One teach for the closed-loop tests that repeat the same route. The simulator teach is
// deterministic (lockstep), so the map and ground truth of "the first L m of world W with
// the default configuration" are the same in every test process: the first process to ask
// teaches it into a cache beside the test binary (under an flock, so parallel ctest jobs
// wait instead of teaching it twice), every caller gets a private copy of the map to repeat
// (a repeat may store an experience in it). The cache is keyed by the binary's modification
// time: a rebuilt binary teaches again and the stale entries are removed.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "vtr/io/trajectory_io.hpp"

namespace vtr::passes::testing {

struct SharedTeach {
  std::filesystem::path map;        ///< the caller's own copy; removed by the destructor
  std::vector<io::StampedPose> gt;  ///< true T_w_v per teach frame
  bool taught_here = false;         ///< this call taught it (false: read from the cache)
  SharedTeach() = default;
  SharedTeach(const SharedTeach&) = delete;
  SharedTeach& operator=(const SharedTeach&) = delete;
  SharedTeach(SharedTeach&& other) noexcept
      : map(std::exchange(other.map, {})),
        gt(std::move(other.gt)),
        taught_here(other.taught_here) {}
  SharedTeach& operator=(SharedTeach&&) = delete;
  ~SharedTeach();
};

/// The first `length_m` of the built-in or file world `world`, taught with the default
/// configuration at 0.5 m/s, 10 Hz; the map copied to `map_copy`. Throws what teachInSim
/// throws, or std::runtime_error naming the cache file that could not be read or written.
SharedTeach sharedTeach(const std::string& world, double length_m,
                        const std::filesystem::path& map_copy);

}  // namespace vtr::passes::testing
