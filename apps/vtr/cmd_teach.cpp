// vtr teach: the teach pass, on a recorded dataset or on the simulator driven by its teach
// pilot, through the runtime (vtr/passes); the route's submaps go to its map store.
//   vtr teach --dataset DIR --map ROUTE [--replace] [--first K] [--every N] [--config FILE]
//   vtr teach --sim WORLD   --map ROUTE [--replace] [--speed V] [--rate HZ] [--config FILE]
//   vtr teach --bag FILE --left TOPIC --right TOPIC --map ROUTE [...] (bag_options.hpp)
// SIGINT / SIGTERM stop the teach between frames: its finished submaps are kept (state
// "teaching"), one line says so, the exit code is 130 / 143.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "bag_options.hpp"
#include "commands.hpp"
#include "config_option.hpp"
#include "file_roles.hpp"
#include "option_checks.hpp"
#include "stopped_line.hpp"
#include "vtr/passes/dataset_passes.hpp"
#include "vtr/passes/sim_passes.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::cli {
namespace {

struct TeachOptions {
  std::string dataset, sim, map, config;
  bool replace = false;
  std::size_t max_frames = 0;
  std::size_t first = 0, every = 1;
  double pace = 0.0;
  double speed = 0.5;
  double rate = 10.0;
  BagFlags bag;
  std::shared_ptr<const runtime::StopRequest> stop;
};

void teachDataset(const TeachOptions& opt) {
  passes::DatasetTeachOptions o;
  o.first = opt.first;
  o.every = opt.every;
  o.max_frames = opt.max_frames;
  o.replace = opt.replace;
  o.pace = opt.pace;
  o.config = loadRunConfig(opt.config);
  o.stop = opt.stop;
  const passes::DatasetTeachResult r =
      opt.bag.given() ? passes::teachDataset(openBag(opt.bag, opt.bag.bag), opt.bag.bag, opt.map, o)
                      : passes::teachDataset(opt.dataset, opt.map, o);
  if (!r.note.empty()) std::cout << "note: " << r.note << "\n";
  std::cout << navigation::formatTeachSummary(r.summary);
}

void teachSim(const TeachOptions& opt) {
  passes::SimTeachOptions o;
  o.max_frames = opt.max_frames;
  o.speed = opt.speed;
  o.rate = opt.rate;
  o.replace = opt.replace;
  o.config = loadRunConfig(opt.config);
  o.stop = opt.stop;
  const passes::SimTeachResult r = passes::teachInSim(sim::loadWorld(opt.sim), opt.map, o);
  std::cout << navigation::formatTeachSummary(r.summary);
}

}  // namespace

void addTeachCommand(CLI::App& app, SignalStop& signals) {
  auto* cmd = app.add_subcommand("teach", "Teach pass: build a route's map of overlapping submaps");
  auto opt = std::make_shared<TeachOptions>();
  auto* dataset = cmd->add_option("--dataset", opt->dataset, "Recorded stereo dataset folder");
  auto* sim = cmd->add_option("--sim", opt->sim, "Simulator world (driven by its teach pilot)");
  dataset->excludes(sim);
  cmd->add_option("--map", opt->map, "Map store file to create for the route")
      ->required()
      ->transform(routeMapFile());
  cmd->add_flag("--replace", opt->replace, "Overwrite an existing map store of this route");
  cmd->add_option("--max-frames", opt->max_frames, "Teach at most this many frames (0: all)")
      ->check(wholeNumber(0));
  cmd->add_option("--first", opt->first, "Dataset: first frame to teach")
      ->check(wholeNumber(0))
      ->needs(dataset);
  cmd->add_option("--every", opt->every, "Dataset: teach every N-th frame")
      ->check(wholeNumber(1))
      ->needs(dataset);
  cmd->add_option("--pace", opt->pace,
                  "Dataset: play the recording at this multiple of its camera rate, as a live "
                  "camera would (1: real time; 0: as fast as it is processed)")
      ->check(numberIn(0.0, 1000.0))
      ->needs(dataset);
  cmd->add_option("--speed", opt->speed, "Simulator: teach speed in m/s")
      ->check(numberIn(0.01, 10.0));
  cmd->add_option("--rate", opt->rate, "Simulator: frames per second")
      ->check(numberIn(0.1, 1000.0));
  addConfigOption(*cmd, opt->config);
  addBagOptions(*cmd, opt->bag, dataset, sim);  // last: it widens the options that need dataset
  cmd->callback([opt, &signals] {
    if (int(!opt->dataset.empty()) + int(opt->bag.given()) + int(!opt->sim.empty()) != 1)
      throw std::invalid_argument("teach: give exactly one of " + recordingChoices() +
                                  " or --sim WORLD");
    FileRoles()
        .input("--dataset", opt->dataset)
        .input("--sim", opt->sim)
        .input("--bag", opt->bag.bag)
        .input("--rig", opt->bag.rig)
        .input("--config", opt->config)
        .output("--map", opt->map)
        .check();
    const bool replacing = opt->replace && std::filesystem::exists(opt->map);
    opt->stop = signals.arm();
    try {
      if (!opt->dataset.empty() || opt->bag.given())
        teachDataset(*opt);
      else
        teachSim(*opt);
    } catch (const runtime::Interrupted& e) {
      throw std::runtime_error(stoppedTeachLine(e.what(), opt->map, replacing));
    } catch (const std::exception& e) {
      if (!replacing) throw;
      // The new route was built beside the old one (map_store.hpp): nothing was swapped in.
      throw std::runtime_error(std::string(e.what()) + "\n" + opt->map +
                               " was not replaced: the route it holds is kept as it was");
    }
  });
}

}  // namespace vtr::cli
