// vtr repeat: the repeat pass, through the runtime (vtr/passes).
//   vtr repeat --map ROUTE --sim WORLD [--reverse] [--changes lighting,gravel,blur,...]
//              [--drift-pass K --drift-passes N --drift-seed S]
//       drives the simulated rover closed loop from an offset start and logs every frame
//       (CSV) and a summary; errors are measured against --teach-gt (a TUM track of the
//       teach pass) or, without it, against the world's route.
//   vtr repeat --map ROUTE --dataset DIR [--first K --every N --gain G --teach-dataset DIR]
//       localizes a recorded sequence against the map open loop (no control) and, with
//       ground truth, measures the localization error (passes/dataset_passes.hpp).
//   vtr repeat --map ROUTE --bag FILE --left TOPIC --right TOPIC [--truth TOPIC --teach-bag FILE]
//       the same on a rosbag (bag_options.hpp).
// SIGINT / SIGTERM stop the pass between frames (zero command): the pass is aborted in the
// map with the reason, the experiences of its finished submaps kept; one line says so, the
// exit code is 130 / 143.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "bag_options.hpp"
#include "commands.hpp"
#include "config_option.hpp"
#include "file_roles.hpp"
#include "option_checks.hpp"
#include "output_paths.hpp"
#include "stopped_line.hpp"
#include "vtr/eval/repeat_summary_text.hpp"
#include "vtr/io/output_file.hpp"
#include "vtr/map/map_store.hpp"
#include "vtr/map/route_catalog.hpp"
#include "vtr/passes/dataset_passes.hpp"
#include "vtr/passes/sim_passes.hpp"
#include "vtr/serialize/json.hpp"
#include "vtr/sim/appearance_series.hpp"
#include "vtr/sim/world.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::cli {
namespace {

struct RepeatOptions {
  std::string map, sim, dataset, changes = "none", log, teach_gt, summary, config;
  bool reverse = false;
  double turn_back_at = -1.0;  ///< < 0: never
  double lateral = 0.3, heading_deg = 5.0;
  double max_vo_distance = navigation::RouteManagerConfig{}.max_unlocalized_distance;
  std::uint64_t seed = 2;
  std::size_t first = 0, every = 1;
  double gain = 1.0;
  double pace = 0.0;
  std::string teach_dataset;
  int drift_pass = -1;  // >= 0: pass K of a drift series (sim/appearance_series.hpp)
  int drift_passes = sim::DriftSeriesConfig{}.passes;
  std::uint64_t drift_seed = 1;
  bool no_experience = false;
  BagFlags bag;
  std::shared_ptr<const runtime::StopRequest> stop;
};

std::vector<io::StampedPose> routeAsTrack(const sim::WorldSpec& world) {
  const sim::World w(world);
  std::vector<io::StampedPose> track;
  for (const sim::RoutePoint& p : w.route().points()) {
    const geometry::Mat3 C =
        Eigen::AngleAxisd(p.heading, geometry::Vec3::UnitZ()).toRotationMatrix();
    track.push_back({p.s, geometry::makeTransform(C, {p.x, p.y, p.z})});
  }
  return track;
}

/// The per-frame log: --log, else next to the map, else (a read-only map folder) in the
/// current folder, said in a note. Checked before the pass starts.
std::string logFile(const RepeatOptions& opt, const char* extension) {
  if (!opt.log.empty()) {
    requireWritable(opt.log, "--log");
    return opt.log;
  }
  const std::filesystem::path beside = std::filesystem::path(opt.map).replace_extension(extension);
  if (writableFolder(beside.parent_path())) return beside.string();
  const std::filesystem::path here = beside.filename();
  requireWritable(here, "log (the map's folder is read-only, so here)");
  std::cout << "note: the map's folder " << beside.parent_path().string()
            << " is read-only: the log goes to " << here.string() << " (or give --log FILE)\n";
  return here.string();
}

/// What the pass left in the map: its experiences and the figures stored for it, or why
/// none; then each thing storing failed at.
std::string experienceLine(const std::filesystem::path& file, const runtime::Config& config,
                           const runtime::PassSummary& pass) {
  std::string out;
  if (!config.repeat.experiences.record) return "experiences: not stored (--no-experience)\n";
  const map::RouteInfo route = map::describeRoute(file);
  if (!route.error.empty()) throw std::runtime_error(route.error);
  const map::RoutePass& last = route.passes.back();
  if (last.info.kind != map::PassKind::kRepeat) {
    out = "experiences: not stored\n";
  } else {
    char figures[160];
    std::snprintf(figures, sizeof figures, ", %.1f m, %.1f%% localized", last.info.length_m,
                  100.0 * last.info.localized_fraction);
    out = "experiences: pass " + std::to_string(last.info.id.value) + " (" +
          map::toString(last.info.state) + figures +
          (last.info.note.empty() ? std::string() : ": " + last.info.note) + ") stored " +
          std::to_string(last.experiences) + " submap experiences; the map holds " +
          std::to_string(route.experiences) + "\n";
  }
  for (const std::string& e : pass.store_errors) out += "experiences: " + e + "\n";
  return out;
}

/// Storing the pass's experiences was asked for (the default) and failed: a non-zero exit,
/// after the results are printed.
void requireStored(const runtime::Config& config, const runtime::PassSummary& pass) {
  if (!config.repeat.experiences.record || pass.store_errors.empty()) return;
  throw std::runtime_error("storing the pass's experiences failed (" +
                           std::to_string(pass.store_errors.size()) +
                           " problem(s) above); give --no-experience to repeat without storing");
}

/// What to say of a map whose teach was interrupted (empty for a complete one, or one that
/// does not open: the repeat refuses it with the reason).
std::string unfinishedNote(const std::string& file) {
  try {
    const map::MapStore store = map::MapStore::open(file);
    if (store.metadata().state == "complete") return {};
    return "map " + file + " is unfinished (its teach was interrupted, state '" +
           store.metadata().state + "'): the route ends after its " +
           std::to_string(store.submapCount()) + " finished submaps";
  } catch (const std::exception&) {
    return {};
  }
}

void repeatSim(const RepeatOptions& opt) {
  const std::string unfinished = unfinishedNote(opt.map);
  if (!unfinished.empty()) std::cout << "note: " << unfinished << "\n";
  const sim::WorldSpec world = sim::loadWorld(opt.sim);
  std::vector<io::StampedPose> teach_gt;
  if (!opt.teach_gt.empty()) {
    teach_gt = io::readTrajectory(opt.teach_gt, io::TrajectoryFormat::kTum);
  } else {
    std::cout << "note: no --teach-gt: errors are measured against the world's route, not the "
                 "teach track\n";
    teach_gt = routeAsTrack(world);
  }
  passes::SimRepeatOptions o;
  o.name = opt.reverse ? "reverse" : "repeat";
  o.map = opt.map;
  o.changes = opt.changes;
  if (opt.drift_pass >= 0) {
    sim::DriftSeriesConfig drift;
    drift.passes = opt.drift_passes;
    drift.seed = opt.drift_seed;
    o.appearance = sim::driftPass(world, opt.drift_pass, drift);
    o.name = "drift-" + std::to_string(opt.drift_pass) + "-of-" + std::to_string(opt.drift_passes);
  }
  o.seed = opt.seed;
  o.reverse = opt.reverse;
  if (opt.turn_back_at >= 0.0) o.turn_back_at = opt.turn_back_at;
  if (opt.drift_pass < 0) {
    const sim::World w(world);
    for (const sim::Obstacle& ob : sim::passObstacles(w, sim::parseChanges(opt.changes, opt.seed)))
      std::cout << "obstacle: " << sim::describeObstacle(w, ob) << "\n";
  }
  o.start_lateral = opt.lateral;
  o.start_heading_deg = opt.heading_deg;
  o.config = loadRunConfig(opt.config);
  if (opt.no_experience) o.config.repeat.experiences.record = false;
  o.config.repeat.route.max_unlocalized_distance = opt.max_vo_distance;
  o.log_csv = logFile(opt, ".repeat.csv");
  o.stop = opt.stop;
  std::cout.flush();  // the notes now, not at the end of the pass
  observers::RepeatResult r = passes::repeatInSim(world, teach_gt, o);
  if (!unfinished.empty() && r.summary.completed)
    r.summary.outcome = "completed the finished part of an unfinished route";
  runtime::PassSummary stored;
  stored.store_errors = r.store_errors;
  std::cout << eval::summaryTable({r.summary}) << experienceLine(o.map, o.config, stored)
            << "sensor faults: " << runtime::describe(r.faults) << "\n"
            << "log: " << o.log_csv.string() << "\n";
  if (!unfinished.empty()) std::cout << "note: " << unfinished << "\n";
  if (!opt.summary.empty())
    io::writeFileAtomically(opt.summary, serialize::summaryJson({r.summary}, r.summary.wall_s));
  if (!r.summary.completed)
    throw std::runtime_error("repeat did not complete: " + r.summary.outcome);
  requireStored(o.config, stored);
}

void printLocalization(const passes::LocalizeOptions& o, const passes::LocalizeResult& r) {
  const eval::LocalizationSummary& s = r.summary;
  std::printf(
      "open loop: %zu frames processed of %zu selected (first %zu, every %zu, gain %.2f), "
      "%zu skipped for sensor faults, %zu after the pass ended; %.1f%% of the processed "
      "localized, longest dropout %zu frames, median %.1f ms per frame, %zu handoffs\n",
      s.frames, r.selected, o.first, o.every, o.gain, r.skipped_frames, r.after_end,
      s.localized_percent, s.longest_dropout_frames, s.median_ms, r.handoffs);
  if (r.faults.any()) std::printf("sensor faults: %s\n", runtime::describe(r.faults).c_str());
  if (r.have_truth && s.errors > 0)
    std::printf(
        "localization error vs ground truth (submap frame), m: median %.3f, p95 %.3f, "
        "max %.3f over %zu localized frames\n",
        s.error_median_m, s.error_p95_m, s.error_max_m, s.errors);
  else
    std::printf("localization error: not measured (%s)\n",
                r.have_truth            ? "no teach ground truth at the submaps' timestamps"
                : !r.truth_note.empty() ? r.truth_note.c_str()
                                        : "no 6-DoF ground truth in both recordings");
  const runtime::PassSummary& p = r.outcome.summary;
  std::printf("pass: %s%s%s, %.1f m driven (VO), %.1f%% of it localized\n",
              std::string(runtime::toString(r.outcome.outcome)).c_str(),
              r.outcome.code == runtime::StopCode::kNone ? "" : ": ",
              r.outcome.code == runtime::StopCode::kNone ? "" : r.outcome.reason.c_str(),
              p.distance_m, 100.0 * p.localized_fraction);
}

void writeLocalizationJson(const std::string& file, const eval::LocalizationSummary& s) {
  io::writeFileAtomically(file, serialize::toJson(s).dump(2) + "\n");
}

/// With --bag: the recording the map was taught from (--teach-bag, --teach-dataset), null
/// when it is the --bag itself.
std::shared_ptr<const io::StereoDataset> teachRecording(const RepeatOptions& opt) {
  if (!opt.bag.teach_bag.empty() && opt.bag.teach_bag != opt.bag.bag)
    return openBag(opt.bag, opt.bag.teach_bag);
  if (!opt.teach_dataset.empty()) return io::openDataset(opt.teach_dataset);
  return nullptr;
}

void repeatDataset(const RepeatOptions& opt) {
  passes::LocalizeOptions o;
  o.map = opt.map;
  o.dataset = opt.dataset;
  o.teach_dataset = opt.teach_dataset;
  o.first = opt.first;
  o.every = opt.every;
  o.gain = opt.gain;
  o.pace = opt.pace;
  o.reverse = opt.reverse;
  o.log = logFile(opt, ".open-loop.csv");
  o.config = loadRunConfig(opt.config);
  if (opt.no_experience) o.config.repeat.experiences.record = false;
  o.stop = opt.stop;
  const std::string unfinished = unfinishedNote(opt.map);
  if (!unfinished.empty()) std::cout << "note: " << unfinished << std::endl;
  const passes::LocalizeResult r =
      opt.bag.given()
          ? passes::localizeDataset(o, openBag(opt.bag, opt.bag.bag), teachRecording(opt))
          : passes::localizeDataset(o);
  printLocalization(o, r);
  std::cout << experienceLine(o.map, o.config, r.outcome.summary);
  if (!unfinished.empty()) std::cout << "note: " << unfinished << "\n";
  if (!opt.summary.empty()) writeLocalizationJson(opt.summary, r.summary);
  std::cout << "log: " << o.log.string() << "\n";
  requireStored(o.config, r.outcome.summary);
}

}  // namespace

void addRepeatCommand(CLI::App& app, SignalStop& signals) {
  auto* cmd = app.add_subcommand(
      "repeat", "Repeat pass: follow a taught route (simulator) or localize a sequence");
  auto opt = std::make_shared<RepeatOptions>();
  cmd->add_option("--map", opt->map, "Map store of the route")
      ->required()
      ->transform(routeMapFile());
  auto* sim = cmd->add_option("--sim", opt->sim, "Simulator world: drive closed loop");
  auto* dataset =
      cmd->add_option("--dataset", opt->dataset, "Recorded stereo dataset: localize open loop");
  sim->excludes(dataset);
  cmd->add_flag("--reverse", opt->reverse, "Drive the route backwards (from its end, in reverse)");
  cmd->add_option("--turn-back-at", opt->turn_back_at,
                  "Simulator: turn back once this fraction of the route is driven (0-1) and "
                  "repeat it back to where the pass started")
      ->check(numberIn(0.0, 1.0))
      ->needs(sim);
  cmd->add_option("--changes", opt->changes,
                  "Appearance changes: "
                  "lighting,gravel,gravel-all,objects,blur,lowlight,obstacle,obstacle-side,"
                  "obstacle-clears or none");
  auto* drift =
      cmd->add_option("--drift-pass", opt->drift_pass,
                      "Appearance of pass K (0 = the teach's, N = dusk) of a drifting series: "
                      "sun sinking to dusk, gravel re-laid, objects moved (instead of --changes)")
          ->needs(sim);
  drift->excludes("--changes");
  drift->check(wholeNumber(0));
  cmd->add_option("--drift-passes", opt->drift_passes, "Passes N of the drift series")
      ->check(wholeNumber(1))
      ->capture_default_str()
      ->needs(drift);
  cmd->add_option("--drift-seed", opt->drift_seed, "Seed of the drift series")
      ->check(wholeNumber(0))
      ->capture_default_str()
      ->needs(drift);
  cmd->add_option("--seed", opt->seed, "Simulator seed of this pass")->check(wholeNumber(0));
  cmd->add_option("--lateral", opt->lateral, "Start offset to the left of the route, m")
      ->check(numberIn(-5.0, 5.0));
  cmd->add_option("--heading", opt->heading_deg, "Start heading offset, degrees")
      ->check(numberIn(-180.0, 180.0));
  cmd->add_option("--log", opt->log, "Per-frame CSV log (default: next to the map)");
  cmd->add_option("--teach-gt", opt->teach_gt, "Ground-truth track of the teach pass (TUM)");
  cmd->add_option("--max-vo-distance", opt->max_vo_distance,
                  "Safety stop after driving this far (m) on visual odometry alone")
      ->check(positiveNumber());
  cmd->add_option("--summary", opt->summary, "Write the summary as JSON here");
  cmd->add_option("--first", opt->first, "Dataset: first frame to localize")
      ->check(wholeNumber(0))
      ->needs(dataset);
  cmd->add_option("--every", opt->every, "Dataset: localize every N-th frame")
      ->check(wholeNumber(1))
      ->needs(dataset);
  cmd->add_option("--pace", opt->pace,
                  "Dataset: play the recording at this multiple of its camera rate, as a live "
                  "camera would (1: real time; 0: as fast as it is processed)")
      ->check(numberIn(0.0, 1000.0))
      ->needs(dataset);
  cmd->add_option("--gain", opt->gain, "Dataset: scale the images' brightness (0.6 = cut by 40%)")
      ->check(numberIn(0.01, 4.0))
      ->needs(dataset);
  cmd->add_option("--teach-dataset", opt->teach_dataset,
                  "Dataset: the recording the map was taught from, for its ground truth "
                  "(default: --dataset)")
      ->needs(dataset);
  cmd->add_flag("--no-experience", opt->no_experience,
                "Do not store this pass's experiences in the map (they are stored by default; "
                "stored ones are still used, see repeat.experiences.select)");
  addConfigOption(*cmd, opt->config);
  addBagOptions(*cmd, opt->bag, dataset, sim, true);  // last: it widens what needs dataset
  cmd->callback([opt, &signals] {
    if (int(!opt->sim.empty()) + int(!opt->dataset.empty()) + int(opt->bag.given()) != 1)
      throw std::invalid_argument("repeat: give exactly one of " + recordingChoices() +
                                  " or --sim WORLD");
    if (!opt->summary.empty()) requireWritable(opt->summary, "--summary");
    // Every output checked against every input before any work (file_roles.hpp).
    opt->log = logFile(*opt, opt->sim.empty() ? ".open-loop.csv" : ".repeat.csv");
    FileRoles()
        .map("--map", opt->map)
        .input("--sim", opt->sim)
        .input("--dataset", opt->dataset)
        .input("--teach-dataset", opt->teach_dataset)
        .input("--teach-gt", opt->teach_gt)
        .input("--config", opt->config)
        .input("--bag", opt->bag.bag)
        .input("--teach-bag", opt->bag.teach_bag)
        .input("--rig", opt->bag.rig)
        .output("--log", opt->log)
        .output("--summary", opt->summary)
        .check();
    opt->stop = signals.arm();
    try {
      if (!opt->sim.empty())
        repeatSim(*opt);
      else
        repeatDataset(*opt);
    } catch (const runtime::Interrupted& e) {
      const bool recording =
          !opt->no_experience && loadRunConfig(opt->config).repeat.experiences.record;
      throw std::runtime_error(stoppedRepeatLine(e.what(), opt->map, recording));
    }
  });
}

}  // namespace vtr::cli
