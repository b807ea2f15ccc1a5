// vtr eval: drift of an estimated trajectory against a dataset's ground truth
// (eval/drift.hpp: KITTI segment errors, final position error, ATE).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "commands.hpp"
#include "option_checks.hpp"
#include "vtr/eval/drift.hpp"
#include "vtr/io/stereo_dataset.hpp"
#include "vtr/io/trajectory_association.hpp"
#include "vtr/io/trajectory_io.hpp"

namespace vtr::cli {
namespace {

using Poses = std::vector<std::optional<geometry::Transform>>;

struct EvalOptions {
  std::string estimate, dataset, format;
  std::vector<double> lengths{10.0, 20.0, 50.0};
  std::size_t step = 1;
};

io::TrajectoryFormat resolveFormat(const EvalOptions& opt) {
  if (!opt.format.empty()) return io::parseTrajectoryFormat(opt.format);
  const auto detected = io::detectTrajectoryFormat(opt.estimate);
  if (!detected) {
    throw std::runtime_error(opt.estimate +
                             ": cannot detect the trajectory format (first data line needs 12 "
                             "numbers for kitti or 8 for tum); pass --format");
  }
  return *detected;
}

void runEval(const EvalOptions& opt) {
  const io::TrajectoryFormat format = resolveFormat(opt);
  const auto estimate = io::readTrajectory(opt.estimate, format);
  const auto dataset = io::openDataset(opt.dataset);
  const auto gt = dataset->groundTruth();
  if (!gt)
    throw std::runtime_error(opt.dataset + ": dataset has no ground truth to evaluate against");
  const Poses est = io::associateWithFrames(estimate, *dataset, format, opt.estimate);
  std::cout << "estimate: " << opt.estimate << " (" << io::toString(format) << ", "
            << estimate.size() << " poses)\n"
            << "dataset:  " << dataset->name() << " (" << dataset->layout()
            << "), ground truth: " << gt->source << "\n";
  const std::size_t paired = eval::pairedFrameCount(gt->T_w_c, est);
  if (paired < eval::kMinDriftFrames) {
    std::cout << eval::formatTooFewFramesNote(paired);
    return;
  }
  eval::DriftConfig config;
  config.segment_lengths = opt.lengths;
  config.start_step = opt.step;
  std::cout << eval::formatDriftReport(
      eval::evaluateDrift(gt->T_w_c, est, gt->translation_only, config));
}

}  // namespace

void addEvalCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "Drift of an estimated trajectory against ground truth");
  auto opt = std::make_shared<EvalOptions>();
  cmd->add_option("--estimate", opt->estimate, "Estimated left-camera trajectory file")->required();
  cmd->add_option("--dataset", opt->dataset, "Dataset folder with ground truth")->required();
  cmd->add_option("--format", opt->format, "kitti or tum (default: detected from the file)")
      ->check(CLI::IsMember({"kitti", "tum"}));
  cmd->add_option("--lengths", opt->lengths, "Segment lengths in metres (each > 0)")
      ->delimiter(',')
      ->check(positiveNumber())
      ->capture_default_str();
  cmd->add_option("--step", opt->step, "Segment start every N frames (KITTI uses 10)")
      ->check(wholeNumber(1))
      ->capture_default_str();
  cmd->callback([opt] { runEval(*opt); });
}

}  // namespace vtr::cli
