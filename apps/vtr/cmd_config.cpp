// vtr config: prints the default configuration as commented YAML (every key the
// `--config FILE` of the other subcommands reads), or checks a config file.
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "vtr/config/config_file.hpp"

namespace vtr::cli {

void addConfigCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "config", "print the default configuration as commented YAML, or check a config file");
  auto check = std::make_shared<std::string>();
  cmd->add_option("--check", *check, "load FILE and print 'FILE: ok', or its first error (exit 1)")
      ->type_name("FILE");
  cmd->callback([check] {
    if (check->empty()) {
      std::cout << config::defaultConfigYaml();
      return;
    }
    config::loadConfigFile(*check);  // throws ConfigError naming the file and the key
    std::cout << *check << ": ok\n";
  });
}

}  // namespace vtr::cli
