// vtr demo: the README's main job. With --experiences N: the drifting series of
// demo_experiences.hpp instead of the six repeats; with --long: a 2 km route taught and
// repeated once at 5 Hz and 1 m/s, with the long run's figures (demo_long.hpp).
// Teaches `paper-route` in the simulator, repeats it six
// times (plain x3, a lighting change, gravel shifted, in reverse) closed loop, and writes
// a report folder: index.html with the figures and the table, summary.json, the
// ground-truth vehicle tracks in TUM format and the per-frame logs.
//   vtr demo --out DIR [--quick] [--world paper-route] [--passes plain,lighting,...]
//            [--start-lateral M] [--start-heading DEG] [--reuse-teach | --overwrite]
//            [--rate HZ] [--speed M/S] [--long]
// A non-empty --out is refused unless --overwrite (output_folder.hpp), or --reuse-teach,
// which keeps the teach in it and replaces the rest of the demo's files.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "commands.hpp"
#include "config_option.hpp"
#include "demo_experiences.hpp"
#include "demo_long.hpp"
#include "demo_pace.hpp"
#include "option_checks.hpp"
#include "output_folder.hpp"
#include "vtr/eval/repeat_summary_text.hpp"
#include "vtr/map/map_store.hpp"
#include "vtr/navigation/repeat_pipeline.hpp"
#include "vtr/observers/profile_observer.hpp"
#include "vtr/passes/sim_passes.hpp"
#include "vtr/report/repeat_report.hpp"
#include "vtr/sim/appearance.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::cli {
namespace {

constexpr const char* kDemoWorld = "paper-route";
constexpr const char* kLongWorld = "generated:2000";

struct DemoOptions {
  std::string out;
  std::string world;  ///< empty: kDemoWorld, or kLongWorld with --long
  bool quick = false;
  bool long_run = false;  ///< --long: teach and one plain repeat of kLongWorld, long-run figures
  double rate = 0.0;      ///< frames per second of teach and repeats; 0: 10, or 5 with --long
  double speed = 0.0;     ///< m/s of the teach pilot and the repeat's tracker; 0: the config's
                          ///< (0.5), or 1 with --long
  double max_length = 0.0;
  bool reuse_teach = false;
  bool overwrite = false;
  double max_vo_distance = navigation::RouteManagerConfig{}.max_unlocalized_distance;
  std::string config;
  std::string passes;  ///< comma-separated pass kinds; empty: the default six (or one, quick)
  double start_lateral = passes::SimRepeatOptions{}.start_lateral;
  double start_heading = passes::SimRepeatOptions{}.start_heading_deg;
  int experiences = 0;  ///< > 0: the drifting series with and without experiences
  std::uint64_t drift_seed = 1;
};

/// What the demo writes in --out (the report of repeat_report.hpp at the top, and in with/
/// and without/ for --experiences); without the teach when `keep_teach`.
OwnedFiles demoFiles(bool keep_teach) {
  OwnedFiles owned{
      {"experiences.md", "experiences.csv", "reconstruction.png", "memory.png", "profile.png"},
      {"with", "without"}};
  if (!keep_teach) owned.files.insert(owned.files.end(), {"teach.vtrmap*", "teach_gt.tum"});
  for (const std::string folder : {"", "with/", "without/"}) {
    for (const char* file : {"index.html", "summary.json", "corridor.png", "pitch_roll.png",
                             "errors.png", "cost.png", "repeat_*.csv", "repeat_*_gt.tum"})
      owned.files.push_back(folder + file);
    if (!folder.empty()) owned.files.push_back(folder + "route.vtrmap*");
  }
  return owned;
}

/// --reuse-teach with a teach in `out` to reuse.
bool reusesTeach(const DemoOptions& opt) {
  const std::filesystem::path out(opt.out);
  return opt.reuse_teach && std::filesystem::exists(out / "teach.vtrmap") &&
         std::filesystem::exists(out / "teach_gt.tum");
}

struct DemoRepeat {
  std::string name, changes;
  std::uint64_t seed;
  bool reverse;
};

std::vector<DemoRepeat> demoRepeats(bool quick) {
  if (quick) return {{"plain-1", "none", 2, false}};
  // The varied passes first, so a run cut short has already covered them.
  return {{"plain-1", "none", 2, false},      {"reverse", "none", 7, true},
          {"lighting", "lighting", 5, false}, {"gravel", "gravel", 6, false},
          {"plain-2", "none", 3, false},      {"plain-3", "none", 4, false}};
}

/// Pass kinds for --passes: "plain", "reverse" or an appearance change ("lighting",
/// "gravel", "gravel-all", "objects", "blur", "lowlight", or several joined by '+').
/// Seeds follow the position in the list, so a list is reproducible.
std::vector<DemoRepeat> parsePasses(const std::string& list) {
  std::vector<DemoRepeat> out;
  std::stringstream ss(list);
  std::string kind;
  int plain = 0;
  while (std::getline(ss, kind, ',')) {
    if (kind.empty()) continue;
    const std::uint64_t seed = 2 + out.size();
    if (kind == "plain") {
      out.push_back({"plain-" + std::to_string(++plain), "none", seed, false});
      continue;
    }
    if (kind == "reverse") {
      out.push_back({"reverse", "none", seed, true});
      continue;
    }
    std::string changes = kind;
    std::replace(changes.begin(), changes.end(), '+', ',');
    sim::parseChanges(changes, seed);  // throws naming an unknown change
    out.push_back({kind, changes, seed, false});
  }
  if (out.empty()) throw std::invalid_argument("--passes: no passes in '" + list + "'");
  return out;
}

DemoPace demoPace(const DemoOptions& opt) {
  return cli::demoPace(opt.rate, opt.speed, opt.long_run);
}

eval::RepeatSummary refusedSummary(const std::string& name, const std::string& why) {
  eval::RepeatSummary s;
  s.name = name;
  s.outcome = "refused: " + why;
  return s;
}

std::string machineNote() {
  return "machine: " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
}

// The reused teach map's submaps, landmarks and size, as a teach would have reported them.
void describeStore(navigation::TeachSummary& s) {
  const map::MapStore store = map::MapStore::open(s.store);
  for (const map::SubmapInfo& info : store.listSubmaps()) {
    ++s.submaps;
    s.landmarks += static_cast<std::size_t>(info.landmark_count);
    s.fallback_planes += info.plane_method != map::PlaneMethod::kWeightedLandmarks;
  }
  s.bytes = static_cast<std::int64_t>(std::filesystem::file_size(s.store));
  if (s.length_m > 0.0) s.mb_per_km = s.bytes / 1e6 / (s.length_m / 1000.0);
}

passes::SimTeachResult teachOrReuse(const sim::WorldSpec& world, const std::filesystem::path& out,
                                    const DemoOptions& opt, const runtime::Config& config,
                                    const passes::Observers& observers = {}) {
  if (reusesTeach(opt)) {
    std::cout << "demo: reusing the teach pass in " << out.string() << std::endl;
    passes::SimTeachResult teach;
    teach.gt = io::readTrajectory(out / "teach_gt.tum", io::TrajectoryFormat::kTum);
    teach.track = observers::passTrack("teach", teach.gt);
    teach.summary.store = out / "teach.vtrmap";
    teach.summary.frames = teach.gt.size();
    teach.summary.length_m = teach.track.distance.back();
    describeStore(teach.summary);
    return teach;
  }
  const DemoPace pace = demoPace(opt);
  passes::SimTeachOptions o;
  o.max_length_m = opt.max_length;
  o.rate = pace.rate;
  if (pace.speed) o.speed = *pace.speed;
  o.config = config;
  std::cout << "demo: teaching " << opt.world << " in the simulator at " << o.rate << " Hz, "
            << o.speed << " m/s" << std::endl;
  passes::SimTeachResult teach = passes::teachInSim(world, out / "teach.vtrmap", o, observers);
  io::writeTrajectory(out / "teach_gt.tum", teach.gt, io::TrajectoryFormat::kTum);
  return teach;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// --long: the teach sampled by a profile observer, then demo_long.hpp; `start`: of the demo
/// (the world's generation counts in its wall time).
void runLong(const DemoOptions& opt, const sim::WorldSpec& world, const runtime::Config& config,
             std::chrono::steady_clock::time_point start) {
  const std::filesystem::path out(opt.out);
  auto profile = std::make_shared<observers::ProfileObserver>("teach");
  const passes::SimTeachResult teach = teachOrReuse(world, out, opt, config, {profile});
  std::cout << navigation::formatTeachSummary(teach.summary) << std::flush;
  LongDemoOptions l;
  l.world_name = opt.world;
  l.rate = demoPace(opt).rate;
  l.start_lateral = opt.start_lateral;
  l.start_heading_deg = opt.start_heading;
  l.wall_start_s = secondsSince(start);
  runLongDemo(world, teach, profile->profile(), out, config, l);
}

void runDemo(DemoOptions opt) {
  const auto start = std::chrono::steady_clock::now();
  if (opt.world.empty()) opt.world = opt.long_run ? kLongWorld : kDemoWorld;
  const std::filesystem::path out(opt.out);
  const sim::WorldSpec world = sim::loadWorld(opt.world);
  const DemoPace pace = demoPace(opt);
  runtime::Config config = pacedConfig(loadRunConfig(opt.config), pace);
  config.repeat.route.max_unlocalized_distance = opt.max_vo_distance;
  const std::vector<DemoRepeat> passes =
      opt.passes.empty() ? demoRepeats(opt.quick) : parsePasses(opt.passes);
  const bool reuse = reusesTeach(opt);
  prepareOutputFolder(out, demoFiles(reuse), opt.overwrite || reuse);
  std::filesystem::create_directories(out);
  if (opt.long_run) return runLong(opt, world, config, start);
  const passes::SimTeachResult teach = teachOrReuse(world, out, opt, config);
  std::cout << navigation::formatTeachSummary(teach.summary) << std::flush;
  if (opt.experiences > 0) {
    ExperienceDemoOptions e;
    e.passes = opt.experiences;
    e.seed = opt.drift_seed;
    e.start_lateral = opt.start_lateral;
    e.start_heading_deg = opt.start_heading;
    e.max_vo_distance = opt.max_vo_distance;
    e.rate = pace.rate;
    runExperienceDemo(world, opt.world, teach, out, config, e);
    return;
  }
  report::RepeatReport report;
  report.title = "vtr demo: " + opt.world;
  report.world = opt.world;
  report.teach = teach.track;
  for (const DemoRepeat& r : passes) {
    passes::SimRepeatOptions o;
    o.name = r.name;
    o.map = out / "teach.vtrmap";
    o.changes = r.changes;
    o.seed = r.seed;
    o.reverse = r.reverse;
    o.rate = pace.rate;
    o.start_lateral = opt.start_lateral;
    o.start_heading_deg = opt.start_heading;
    o.config = config;
    o.log_csv = out / ("repeat_" + r.name + ".csv");
    std::cout << "demo: repeat " << r.name << " (changes: " << r.changes
              << (r.reverse ? ", reverse" : "") << ")" << std::endl;
    try {
      observers::RepeatResult res = passes::repeatInSim(world, teach.gt, o);
      io::writeTrajectory(out / ("repeat_" + r.name + "_gt.tum"), res.gt,
                          io::TrajectoryFormat::kTum);
      report.repeats.push_back(res.track);
      report.summaries.push_back(res.summary);
    } catch (const navigation::RepeatRefused& e) {
      std::cout << "demo: repeat " << r.name << " refused: " << e.what() << "\n";
      report.summaries.push_back(refusedSummary(r.name, e.what()));
    }
    std::cout << eval::summaryTable({report.summaries.back()}) << std::flush;
    report::writeRepeatReport(out, report);  // after each repeat, so a partial run leaves a report
  }
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  char wall[128];
  std::snprintf(wall, sizeof(wall), "demo wall time %.0f s (teach %.0f s)\n", report.wall_s,
                teach.wall_s);
  report.notes = navigation::formatTeachSummary(teach.summary) + wall + machineNote() + "\n";
  report::writeRepeatReport(out, report);
  std::cout << eval::summaryTable(report.summaries) << wall
            << "report: " << (out / "index.html").string() << "\n";
  int incomplete = 0;
  for (const eval::RepeatSummary& summary : report.summaries) incomplete += !summary.completed;
  if (incomplete > 0)  // the report is written; the exit status says not every pass made it
    throw std::runtime_error(std::to_string(incomplete) + " of " +
                             std::to_string(report.summaries.size()) +
                             " repeats did not complete (see the table above)");
}

}  // namespace

void addDemoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "demo", "Teach paper-route in the simulator, repeat it six times, write a report");
  auto opt = std::make_shared<DemoOptions>();
  cmd->add_option("--out", opt->out, "Report folder (created; new or empty, unless --overwrite)")
      ->required();
  cmd->add_flag("--overwrite", opt->overwrite,
                "Write into a non-empty --out, deleting first the files a demo writes there "
                "(its teach map included; other files are kept)");
  cmd->add_flag("--quick", opt->quick, "Teach and one repeat only");
  cmd->add_option("--world", opt->world,
                  "Simulator world (default paper-route; generated:2000 with --long)");
  cmd->add_option("--max-length", opt->max_length,
                  "Teach only the first metres of the route (0: all)")
      ->check(numberIn(0.0, 1e6));
  cmd->add_option("--max-vo-distance", opt->max_vo_distance,
                  "Safety stop after driving this far (m) on visual odometry alone")
      ->check(positiveNumber());
  cmd->add_flag("--reuse-teach", opt->reuse_teach,
                "Reuse teach.vtrmap and teach_gt.tum already in --out (the demo's other "
                "files there are replaced)");
  cmd->add_option("--passes", opt->passes,
                  "Repeats to run, e.g. plain,reverse,lighting,gravel,gravel-all,objects,lowlight "
                  "(changes joined by '+'); default: the six of the demo");
  cmd->add_option("--start-lateral", opt->start_lateral,
                  "Start offset to the left of the route (m)")
      ->check(numberIn(-2.0, 2.0));
  cmd->add_option("--start-heading", opt->start_heading, "Start heading offset (degrees)")
      ->check(numberIn(-45.0, 45.0));
  cmd->add_option("--experiences", opt->experiences,
                  "Instead: N repeats whose appearance drifts (sun into dusk, gravel re-laid, "
                  "objects moved), once storing and using experiences and once with the teach "
                  "alone, compared in experiences.md")
      ->check(CLI::Range(1, 50))
      ->excludes("--passes");
  cmd->add_option("--drift-seed", opt->drift_seed, "Seed of the drifting series")
      ->check(wholeNumber(0));
  cmd->add_option("--rate", opt->rate,
                  "Frames per second of the teach and the repeats (default 10; 5 with --long)")
      ->check(numberIn(1.0, 30.0));
  cmd->add_option("--speed", opt->speed,
                  "Speed of the teach pilot and the repeat's path tracker, m/s (default 0.5, "
                  "the config's tracker.nominal_speed; 1 with --long)")
      ->check(numberIn(0.1, 2.0));
  cmd->add_flag("--long", opt->long_run,
                "Instead: teach generated:2000 (or --world) and repeat it once, at 5 Hz and "
                "1 m/s unless --rate / --speed say otherwise; the report adds the chained "
                "teach reconstruction against ground truth (Fig. 6), resident memory, cost, "
                "submaps and handoff waits against distance")
      ->excludes("--experiences")
      ->excludes("--passes")
      ->excludes("--quick");
  addConfigOption(*cmd, opt->config);
  cmd->callback([opt] { runDemo(*opt); });
}

}  // namespace vtr::cli
