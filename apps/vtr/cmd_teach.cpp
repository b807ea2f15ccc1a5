// vtr teach: the teach pass. Runs the stereo front end and visual odometry on
// a recorded dataset or on the simulator driven by its teach pilot, cuts the
// route into overlapping submaps and writes them to the route's map store.
//   vtr teach --dataset DIR --map ROUTE [--replace] [--first K] [--every N]
//   vtr teach --sim WORLD   --map ROUTE [--replace]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "progress.hpp"
#include "vtr/io/stereo_dataset.hpp"
#include "vtr/navigation/teach_pipeline.hpp"
#include "vtr/odometry/visual_odometry.hpp"
#include "vtr/sim/simulator.hpp"
#include "vtr/sim/teach_pilot.hpp"
#include "vtr/sim/world_file.hpp"
#include "vtr/vision/stereo_extractor.hpp"

namespace vtr::cli {
namespace {

struct TeachOptions {
  std::string dataset, sim, map;
  bool replace = false;
  std::size_t max_frames = 0;
  std::size_t first = 0, every = 1;  // dataset: teach frames first, first + every, ...
  double speed = 0.5;                // sim: teach pilot speed, m/s
  double rate = 10.0;                // sim: frames per second
};

/// Camera looking straight ahead from the vehicle origin (x fwd = z_c, y left = -x_c, z up = -y_c).
geometry::Transform forwardMount() {
  geometry::Mat3 C_v_c;
  C_v_c << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return geometry::makeTransform(C_v_c, geometry::Vec3::Zero());
}

/// One stereo pair per call, nullopt at the end.
using FrameSource = std::function<std::optional<io::StereoImages>()>;

void runTeach(const camera::StereoRig& rig, map::MapMetadata metadata, const TeachOptions& opt,
              std::size_t expected_frames, const FrameSource& next) {
  metadata.rig = rig;
  if (opt.max_frames > 0) expected_frames = std::min(expected_frames, opt.max_frames);
  expected_frames = std::max<std::size_t>(expected_frames, 1);
  navigation::TeachPipeline teach(opt.map, metadata, {}, opt.replace);
  vision::StereoExtractor extractor(rig);
  odometry::VisualOdometry vo(rig);
  Progress progress("teach", expected_frames);
  std::size_t frames = 0;
  while (opt.max_frames == 0 || frames < opt.max_frames) {
    const std::optional<io::StereoImages> images = next();
    if (!images) break;
    vision::ExtractionTimes times;
    const vision::StereoFrame frame =
        extractor.extract(images->left, images->right, images->timestamp, &times);
    const odometry::FrameEstimate estimate = vo.process(frame);
    teach.recordStage("extract", times.detect_ms + times.stereo_ms);
    teach.recordStage("odometry", estimate.times.total_ms);
    teach.process(frame, estimate);
    ++frames;
    char extra[128];
    std::snprintf(extra, sizeof(extra), "%.1f m, %zu submaps", teach.lengthM(),
                  teach.submapsWritten());
    progress.update(std::min(frames, expected_frames - 1), extra);
  }
  progress.update(expected_frames, "done");
  std::cout << navigation::formatTeachSummary(teach.finish());
}

void teachDataset(const TeachOptions& opt) {
  const auto dataset = io::openDataset(opt.dataset);
  map::MapMetadata metadata;
  metadata.source = "dataset " + opt.dataset + " (" + dataset->layout() + ")";
  if (const auto mount = dataset->T_v_c()) {
    metadata.T_v_c = *mount;
  } else {
    metadata.T_v_c = forwardMount();
    metadata.source += ", no camera mount: vehicle frame = forward-looking camera";
    std::cout << "note: " << opt.dataset << " gives no camera mount T_v_c; using the camera "
              << "looking straight ahead from the vehicle origin\n";
  }
  if (opt.every == 0) throw std::invalid_argument("teach: --every must be >= 1");
  if (opt.first > 0 || opt.every > 1)
    metadata.source +=
        ", frames " + std::to_string(opt.first) + " + " + std::to_string(opt.every) + " k";
  const std::size_t available =
      opt.first < dataset->size() ? (dataset->size() - opt.first + opt.every - 1) / opt.every : 0;
  const std::size_t n = opt.max_frames > 0 ? std::min(opt.max_frames, available) : available;
  std::size_t k = 0;
  runTeach(dataset->rig(), metadata, opt, n, [&]() -> std::optional<io::StereoImages> {
    if (k >= n) return std::nullopt;
    return dataset->load(opt.first + opt.every * k++);
  });
}

void teachSim(const TeachOptions& opt) {
  if (!(opt.rate > 0.0 && opt.rate <= 100.0))
    throw std::invalid_argument("--rate must be in (0, 100]");
  sim::Simulator sim(sim::loadWorld(opt.sim), sim::SimulatorConfig{});
  sim::TeachPilotConfig pilot_config;
  pilot_config.speed = opt.speed;
  sim::TeachPilot pilot(sim.route(), pilot_config);
  map::MapMetadata metadata;
  metadata.T_v_c = sim.camera().T_v_c;
  metadata.source = "sim world " + opt.sim;
  constexpr int kSubsteps = 5;
  const double dt = 1.0 / (opt.rate * kSubsteps);
  const auto expected =
      static_cast<std::size_t>(sim.route().length() / opt.speed * opt.rate * 1.05) + 1;
  bool done = false;
  runTeach(sim.camera().rig, metadata, opt, expected, [&]() -> std::optional<io::StereoImages> {
    if (done) return std::nullopt;
    const sim::StepResult r = sim.render();
    for (int k = 0; k < kSubsteps && !done; ++k) {
      const sim::PilotCommand cmd = pilot.command(sim.state(), dt);
      done = cmd.done;
      sim.advance(cmd.v, cmd.omega, dt);
    }
    return io::StereoImages{r.left, r.right, r.t};
  });
}

}  // namespace

void addTeachCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("teach", "Teach pass: build a route's map of overlapping submaps");
  auto opt = std::make_shared<TeachOptions>();
  auto* dataset = cmd->add_option("--dataset", opt->dataset, "Recorded stereo dataset folder");
  auto* sim = cmd->add_option("--sim", opt->sim, "Simulator world (driven by its teach pilot)");
  dataset->excludes(sim);
  cmd->add_option("--map", opt->map, "Map store file to create for the route")->required();
  cmd->add_flag("--replace", opt->replace, "Overwrite an existing map store of this route");
  cmd->add_option("--max-frames", opt->max_frames, "Teach at most this many frames (0: all)");
  cmd->add_option("--first", opt->first, "Dataset: first frame to teach")->needs(dataset);
  cmd->add_option("--every", opt->every, "Dataset: teach every N-th frame")->needs(dataset);
  cmd->add_option("--speed", opt->speed, "Simulator: teach speed in m/s");
  cmd->add_option("--rate", opt->rate, "Simulator: frames per second");
  cmd->callback([opt] {
    if (opt->dataset.empty() == opt->sim.empty())
      throw std::invalid_argument("teach: give exactly one of --dataset DIR or --sim WORLD");
    if (!opt->dataset.empty())
      teachDataset(*opt);
    else
      teachSim(*opt);
  });
}

}  // namespace vtr::cli
