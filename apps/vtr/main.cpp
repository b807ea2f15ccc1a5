// vtr: stereo visual teach & repeat. Parses flags, runs one subcommand, and
// turns any error into a message and a non-zero exit.
#include <exception>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"vtr: stereo visual teach & repeat"};
  app.set_version_flag("--version", VTR_VERSION);
  app.require_subcommand(1);
  vtr::cli::addOdometryCommand(app);
  vtr::cli::addEvalCommand(app);
  vtr::cli::addSimCommand(app);
  vtr::cli::addMapCommand(app);
  vtr::cli::addTeachCommand(app);
  vtr::cli::addRepeatCommand(app);
  vtr::cli::addDemoCommand(app);
  vtr::cli::addConfigCommand(app);
  vtr::cli::addCalibrateCommand(app);
  vtr::cli::addCheckRigCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, the version or what is wrong with the flags
    return code == 0 ? 0 : 2;      // a usage error: exit 2, a failed run: exit 1
  } catch (const std::exception& e) {
    std::cerr << "vtr: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
