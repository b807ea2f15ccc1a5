#pragma once
// Each subcommand registers itself on the root CLI11 app. Registration only
// declares flags; the work runs in the callback, which throws on bad input.
#include <CLI/CLI.hpp>

#include "signal_stop.hpp"

namespace vtr::cli {

void addOdometryCommand(CLI::App& app);
void addEvalCommand(CLI::App& app);
void addSimCommand(CLI::App& app);
void addMapCommand(CLI::App& app);
/// vtr map copy, vtr map checkpoint (on the `map` subcommand).
void addMapFileCommands(CLI::App& map);
/// teach and repeat stop cleanly on SIGINT / SIGTERM (signal_stop.hpp).
void addTeachCommand(CLI::App& app, SignalStop& signals);
void addRepeatCommand(CLI::App& app, SignalStop& signals);
void addDemoCommand(CLI::App& app);
void addConfigCommand(CLI::App& app);
void addCalibrateCommand(CLI::App& app);
void addCheckRigCommand(CLI::App& app);
/// The browser console; ends cleanly on SIGINT / SIGTERM.
void addConsoleCommand(CLI::App& app, SignalStop& signals);

}  // namespace vtr::cli
