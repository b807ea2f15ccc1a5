// vtr odometry: stereo visual odometry over a dataset (or a rosbag, --bag), one left-camera
// pose per frame (first pose identity) in KITTI or TUM format.
#include <iostream>
#include <memory>

#include "bag_options.hpp"
#include "commands.hpp"
#include "config_option.hpp"
#include "file_roles.hpp"
#include "option_checks.hpp"
#include "output_paths.hpp"
#include "vtr/io/stereo_dataset.hpp"
#include "vtr/io/trajectory_io.hpp"
#include "vtr/passes/odometry_run.hpp"

namespace vtr::cli {

void addOdometryCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("odometry", "Stereo visual odometry over a dataset");
  struct Options {
    std::string dataset, out, format = "kitti", config;
    std::size_t max_frames = 0;
    BagFlags bag;
  };
  auto opt = std::make_shared<Options>();
  auto* dataset = cmd->add_option("--dataset", opt->dataset,
                                  "Dataset folder (KITTI raw, Karlsruhe, EuRoC, vtr)")
                      ->required();
  cmd->add_option("--out", opt->out, "Output trajectory file")->required();
  cmd->add_option("--format", opt->format, "kitti (12 numbers per line) or tum")
      ->check(CLI::IsMember({"kitti", "tum"}));
  cmd->add_option("--max-frames", opt->max_frames, "Process at most this many frames (0: all)")
      ->check(wholeNumber(0));
  addConfigOption(*cmd, opt->config);
  addBagOptions(*cmd, opt->bag, dataset, nullptr);  // last: it widens what needs dataset
  cmd->callback([opt] {
    requireWritable(opt->out, "--out");
    FileRoles()
        .input("--dataset", opt->dataset)
        .input("--bag", opt->bag.bag)
        .input("--rig", opt->bag.rig)
        .input("--config", opt->config)
        .output("--out", opt->out)
        .check();
    const auto format = io::parseTrajectoryFormat(opt->format);
    const runtime::Config config = loadRunConfig(opt->config);
    const std::shared_ptr<const io::StereoDataset> dataset =
        opt->bag.given() ? openBag(opt->bag, opt->bag.bag) : io::openDataset(opt->dataset);
    const passes::OdometryRun run =
        passes::runOdometry(*dataset, opt->max_frames, true, config.front_end);
    io::writeTrajectory(opt->out, run.poses, format);
    std::cout << passes::formatOdometrySummary(*dataset, run);
    std::cout << "wrote " << run.poses.size() << " poses to " << opt->out << "\n";
  });
}

}  // namespace vtr::cli
