// vtr check-rig: is a stereo rig good enough for teach and repeat? Row offset of
// stereo matches, stereo points per frame and disparity spread on a recording.
#include <iostream>

#include "commands.hpp"
#include "vtr/calibration/rig_check.hpp"
#include "vtr/io/stereo_dataset.hpp"

namespace vtr::cli {

void addCheckRigCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "check-rig", "Check a stereo rig on a short recording: row offset, stereo points, depth");
  struct Options {
    std::string dataset;
    std::size_t frames = 20;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("--dataset", opt->dataset, "Recording (vtr layout with its rig.yaml, EuRoC, ...)")
      ->required();
  cmd->add_option("--frames", opt->frames, "Frames to check, spread over the recording")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->callback([opt] {
    calibration::RigCheckConfig config;
    config.frames = opt->frames;
    const auto dataset = io::openDataset(opt->dataset);
    std::cout << calibration::formatRigCheck(calibration::checkRig(*dataset, config));
  });
}

}  // namespace vtr::cli
