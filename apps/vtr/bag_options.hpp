#pragma once
// `--bag FILE.bag` and its topic flags on the commands that read a recording (vtr odometry,
// teach, repeat): the recording is read from a ROS 1 bag (ros/bag/bag_dataset.hpp) instead
// of a --dataset folder. Built only when vtr links the rosbag reader (VTR_WITH_ROSBAG);
// without it addBagOptions() adds nothing and the flags do not exist.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "vtr/io/stereo_dataset.hpp"

namespace vtr::cli {

struct BagFlags {
  std::string bag, teach_bag;
  std::string left, right, left_info, right_info, truth, rig;
  double sync_tolerance = 0.005;

  bool given() const { return !bag.empty(); }
};

/// Adds --bag, --left, --right, --left-info, --right-info, --truth, --rig, --sync-tolerance
/// (and --teach-bag with `teach_bag`) to `cmd`, --bag excluding `dataset` and `sim` (either
/// may be null). The options that need `dataset` (--every, ...) then need it or --bag, and a
/// required `dataset` is required unless --bag is given.
void addBagOptions(CLI::App& cmd, BagFlags& flags, CLI::Option* dataset, CLI::Option* sim,
                   bool teach_bag = false);

/// "--dataset DIR, --bag FILE" with rosbag input, "--dataset DIR" without: for messages
/// that list the recordings a command takes.
std::string recordingChoices();

/// Opens `file` (flags.bag or flags.teach_bag) with the topics of `flags`; throws
/// io::DatasetError naming the file and the problem.
std::shared_ptr<const io::StereoDataset> openBag(const BagFlags& flags, const std::string& file);

}  // namespace vtr::cli
