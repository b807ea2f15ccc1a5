// vtr: stereo visual teach & repeat. Parses flags, runs one subcommand, and
// turns any error into a message and a non-zero exit.
#include <unistd.h>

#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "vtr/config/suggest.hpp"

namespace {

/// The first word of argv that names no subcommand where one is required ("vtr frob",
/// "vtr sim frob"), said with the commands there are; CLI11 itself would only say that a
/// subcommand is required.
std::optional<std::string> unknownCommand(CLI::App& app, int argc, char** argv) {
  CLI::App* at = &app;
  std::string path = "vtr";
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') return std::nullopt;  // options: CLI11 judges
    std::vector<std::string> names;
    CLI::App* next = nullptr;
    for (CLI::App* sub : at->get_subcommands([](CLI::App*) { return true; })) {
      names.push_back(sub->get_name());
      if (sub->get_name() == word) next = sub;
    }
    if (!next) {
      if (names.empty() || at->get_require_subcommand_min() == 0) return std::nullopt;
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      std::string text = path + ": unknown command '" + word + "'";
      if (const auto close = vtr::config::closestName(word, names))
        text += " (did you mean '" + *close + "'?)";
      return text + "; the commands are " + list + " (`" + path + " --help`)";
    }
    at = next;
    path += " " + word;
  }
  return std::nullopt;
}

/// The one line after a signal stopped the command (stderr), and its exit code 128 + signal.
int stoppedBy(vtr::cli::SignalStop& signals, const std::string& what) {
  signals.finishing();
  const int signal = signals.received();
  const std::string line =
      what.rfind("stopped by ", 0) == 0
          ? what
          : "stopped by " + vtr::cli::SignalStop::name(signal) + (what.empty() ? "" : ": " + what);
  std::string one_line = line;
  for (char& c : one_line)
    if (c == '\n') c = ' ';
  if (isatty(STDERR_FILENO)) std::cerr << "\r\033[K";  // clear a progress line
  std::cerr << "vtr: " << one_line << std::endl;
  return 128 + signal;
}

}  // namespace

int main(int argc, char** argv) {
  vtr::cli::SignalStop signals;  // first: blocks SIGINT and SIGTERM before any thread starts
  CLI::App app{"vtr: stereo visual teach & repeat"};
  app.set_version_flag("--version", VTR_VERSION);
  app.require_subcommand(1);
  vtr::cli::addOdometryCommand(app);
  vtr::cli::addEvalCommand(app);
  vtr::cli::addSimCommand(app);
  vtr::cli::addMapCommand(app);
  vtr::cli::addTeachCommand(app, signals);
  vtr::cli::addRepeatCommand(app, signals);
  vtr::cli::addDemoCommand(app);
  vtr::cli::addConfigCommand(app);
  vtr::cli::addCalibrateCommand(app);
  vtr::cli::addCheckRigCommand(app);
  vtr::cli::addConsoleCommand(app, signals);
  if (const auto unknown = unknownCommand(app, argc, argv)) {
    std::cerr << *unknown << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, the version or what is wrong with the flags
    return code == 0 ? 0 : 2;      // a usage error: exit 2, a failed run: exit 1
  } catch (const std::exception& e) {
    if (signals.received() != 0) return stoppedBy(signals, e.what());
    std::cerr << "vtr: error: " << e.what() << "\n";
    return 1;
  }
  if (signals.received() != 0) return stoppedBy(signals, "after the command had finished");
  return 0;
}
