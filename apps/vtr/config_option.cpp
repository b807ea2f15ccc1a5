#include "config_option.hpp"

#include "vtr/config/config_file.hpp"

namespace vtr::cli {

void addConfigOption(CLI::App& command, std::string& file) {
  command.add_option("--config", file,
                     "Configuration file (YAML, see `vtr config`); default: built-in defaults");
}

runtime::Config loadRunConfig(const std::string& file) {
  return file.empty() ? runtime::Config{} : config::loadConfigFile(file);
}

}  // namespace vtr::cli
