// vtr sim: the closed-loop rover simulator's front end.
//   vtr sim record  --world paper-route --out DIR   teach pass as a vtr-layout dataset
//                   [--raw-rig RIG]                 ... as raw images of RIG's cameras
//   vtr sim preview --world paper-route --out DIR   top-down map and sample frames
// A non-empty --out is refused unless --overwrite (output_folder.hpp).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "option_checks.hpp"
#include "output_folder.hpp"
#include "vtr/geometry/rotations.hpp"
#include "vtr/io/rig_file.hpp"
#include "vtr/io/vtr_dataset.hpp"
#include "vtr/observers/progress_line.hpp"
#include "vtr/sim/simulator.hpp"
#include "vtr/sim/teach_pilot.hpp"
#include "vtr/sim/top_down_map.hpp"
#include "vtr/sim/world_file.hpp"
#include "vtr/sources/pilot_drive.hpp"

namespace vtr::cli {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct SimOptions {
  std::string world = "paper-route";
  std::string out;
  std::size_t frames = 0;  // 0: until the route ends (or --distance)
  double distance = 0.0;
  std::uint64_t seed = 1;
  std::string changes = "none";
  double rate = 10.0;
  double speed = 0.5;
  double start_lateral = 0.0;
  double start_heading_deg = 0.0;
  int samples = 6;
  std::string raw_rig;  // a rig file with a raw section: record raw images of its cameras
  bool overwrite = false;
};

/// What `sim record` writes: the vtr layout of vtr_dataset.hpp.
const OwnedFiles kRecordingFiles{
    {"rig.yaml", "times.txt", "groundtruth_camera.tum", "groundtruth_vehicle.tum",
     "left/[0-9]*.png", "right/[0-9]*.png", "stereo/[0-9]*.png"},
    {"left", "right", "stereo"}};
/// What `sim preview` writes.
const OwnedFiles kPreviewFiles{{"map.png", "sample_[0-9]*_s[0-9]*.png"}, {}};

sim::SimulatorConfig simulatorConfig(const SimOptions& opt) {
  if (!(opt.rate > 0.0 && opt.rate <= 100.0))
    throw std::invalid_argument("--rate must be in (0, 100] frames per second");
  sim::SimulatorConfig config;
  config.seed = opt.seed;
  config.appearance = sim::parseChanges(opt.changes, opt.seed);
  return config;
}

std::size_t expectedFrames(const SimOptions& opt, const sim::Simulator& sim) {
  if (opt.frames > 0) return opt.frames;
  const double metres =
      opt.distance > 0 ? std::min(opt.distance, sim.route().length()) : sim.route().length();
  return static_cast<std::size_t>(metres / opt.speed * opt.rate * 1.05) + 1;
}

/// The recording's rig file: the simulator's camera, or with --raw-rig that
/// file's rectified rig (which the simulator then renders) and raw cameras.
io::RigFile recordingRig(const SimOptions& opt, sim::SimulatorConfig* config) {
  io::RigFile rig_file;
  if (!opt.raw_rig.empty()) {
    rig_file = io::readRigFile(opt.raw_rig);
    if (!rig_file.raw) throw std::invalid_argument(opt.raw_rig + ": --raw-rig needs a raw section");
    config->camera.rig = rig_file.rig;
  }
  rig_file.rig = config->camera.rig;
  rig_file.T_v_c = config->camera.T_v_c;
  return rig_file;
}

void record(const SimOptions& opt) {
  sim::SimulatorConfig config = simulatorConfig(opt);
  const io::RigFile rig_file = recordingRig(opt, &config);
  sim::WorldSpec world = sim::loadWorld(opt.world);
  prepareOutputFolder(opt.out, kRecordingFiles, opt.overwrite);
  std::optional<camera::StereoRemap> to_raw;
  if (rig_file.raw) to_raw = camera::distortMaps(*rig_file.raw, rig_file.rig);
  sim::Simulator sim(std::move(world), config);
  sim.placeAtStart({0.0, opt.start_lateral, opt.start_heading_deg * kDeg});
  sim::TeachPilotConfig pilot_config;
  pilot_config.speed = opt.speed;
  pilot_config.seed = opt.seed;
  sim::TeachPilot pilot(sim.route(), pilot_config);
  io::VtrDatasetWriter writer(opt.out, rig_file);
  const std::size_t total = expectedFrames(opt, sim);
  observers::ProgressLine progress("sim record " + opt.world, total);
  sources::PilotDriveLimits limits;
  limits.rate = opt.rate;
  limits.max_odometer_m = opt.distance;
  limits.max_frames = opt.frames;
  std::size_t written = 0;
  const sources::PilotDriveSummary driven =
      sources::driveTeachPilot(sim, pilot, limits, [&](sim::StepResult& r, double) {
        if (to_raw)
          to_raw->apply(r.pair.left.clone(), r.pair.right.clone(), &r.pair.left, &r.pair.right);
        writer.add(r.pair.left, r.pair.right, r.pair.stamp, r.T_w_c, r.T_w_v);
        char extra[96];
        std::snprintf(extra, sizeof(extra), "%.1f / %.1f m", pilot.progress(),
                      sim.route().length());
        progress.update(std::min(++written, total - 1), extra);
      });
  progress.update(total, "done");
  writer.finish();
  std::printf(
      "wrote %zu stereo frames to %s: %.1f m driven, max |pitch| %.1f deg, max |roll| %.1f deg\n",
      driven.frames, opt.out.c_str(), driven.odometer_m, driven.max_abs_pitch / kDeg,
      driven.max_abs_roll / kDeg);
}

void preview(const SimOptions& opt) {
  sim::WorldSpec world = sim::loadWorld(opt.world);
  const sim::SimulatorConfig config = simulatorConfig(opt);
  prepareOutputFolder(opt.out, kPreviewFiles, opt.overwrite);
  sim::Simulator sim(std::move(world), config);
  std::filesystem::create_directories(opt.out);
  const std::string map_file = opt.out + "/map.png";
  if (!cv::imwrite(map_file, sim::drawTopDownMap(sim.world())))
    throw std::runtime_error(map_file + ": cannot write");
  double max_pitch = 0.0, max_roll = 0.0;
  for (const sim::AttitudeSample& a : sim::attitudeAlongRoute(sim.world(), sim::RoverConfig{})) {
    max_pitch = std::max(max_pitch, std::abs(a.pitch));
    max_roll = std::max(max_roll, std::abs(a.roll));
  }
  const int n = std::max(1, opt.samples);
  for (int i = 0; i < n; ++i) {
    const double s = sim.route().length() * (i + 0.5) / n;
    sim.placeAtStart({s, 0.0, 0.0});
    const sim::StepResult r = sim.render();
    cv::Mat pair;
    cv::hconcat(r.pair.left, r.pair.right, pair);
    char name[64];
    std::snprintf(name, sizeof(name), "/sample_%02d_s%03d.png", i, static_cast<int>(s));
    cv::imwrite(opt.out + name, pair);
  }
  std::printf(
      "%s: route %.1f m, max |pitch| %.1f deg, max |roll| %.1f deg; wrote %s and %d samples\n",
      sim.world().spec().name.c_str(), sim.route().length(), max_pitch / kDeg, max_roll / kDeg,
      map_file.c_str(), n);
}

void addCommonOptions(CLI::App* cmd, SimOptions* opt) {
  cmd->add_option(
         "--world", opt->world,
         "World: a built-in name (paper-route), a .yaml file, or generated:<metres>[:<seed>]")
      ->capture_default_str();
  cmd->add_option("--out", opt->out, "Output folder (new or empty, unless --overwrite)")
      ->required();
  cmd->add_flag("--overwrite", opt->overwrite,
                "Write into a non-empty --out, deleting first the files this command writes "
                "there (other files are kept)");
  cmd->add_option("--seed", opt->seed, "Seed for noise, slip, weaving and changes")
      ->check(wholeNumber(0))
      ->capture_default_str();
  cmd->add_option("--changes", opt->changes,
                  "Appearance changes: comma list of "
                  "lighting,gravel,gravel-all,objects,blur,lowlight (or none)")
      ->capture_default_str();
}

}  // namespace

void addSimCommand(CLI::App& app) {
  auto* sim = app.add_subcommand("sim", "Closed-loop rover simulator (record, preview)");
  sim->require_subcommand(1);
  auto opt = std::make_shared<SimOptions>();
  auto* rec = sim->add_subcommand("record",
                                  "Drive the world's route with the teach pilot and "
                                  "write a vtr-layout stereo dataset with ground truth");
  addCommonOptions(rec, opt.get());
  auto* frames = rec->add_option("--frames", opt->frames, "Stop after this many frames")
                     ->check(wholeNumber(0));
  rec->add_option("--distance", opt->distance, "Stop after driving this many metres")
      ->check(numberIn(0.0, 1e6))
      ->excludes(frames);
  rec->add_option("--rate", opt->rate, "Frames per second of simulated time")
      ->check(numberIn(0.1, 1000.0))
      ->capture_default_str();
  rec->add_option("--speed", opt->speed, "Pilot cruise speed, m/s")
      ->check(numberIn(0.01, 10.0))
      ->capture_default_str();
  rec->add_option("--start-lateral", opt->start_lateral, "Start offset to the left of the route, m")
      ->check(numberIn(-5.0, 5.0));
  rec->add_option("--start-heading", opt->start_heading_deg, "Start heading offset, degrees")
      ->check(numberIn(-180.0, 180.0));
  rec->add_option("--raw-rig", opt->raw_rig,
                  "Rig file with a raw section: render its rectified rig, write raw images of "
                  "its cameras (config/rig-sim-raw.yaml)");
  rec->callback([opt] { record(*opt); });
  auto* pre = sim->add_subcommand("preview", "Write a top-down map and sample stereo frames (PNG)");
  addCommonOptions(pre, opt.get());
  pre->add_option("--samples", opt->samples, "Number of sample frames")
      ->check(wholeNumber(1))
      ->capture_default_str();
  pre->callback([opt] { preview(*opt); });
}

}  // namespace vtr::cli
