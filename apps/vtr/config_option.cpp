#include "config_option.hpp"

#include <stdexcept>

namespace vtr::cli {

void addConfigOption(CLI::App& command, std::string& file) {
  command.add_option("--config", file,
                     "Configuration file (YAML, see `vtr config`); default: built-in defaults");
}

runtime::Config loadRunConfig(const std::string& file) {
  if (file.empty()) return {};
  throw std::invalid_argument("--config " + file + ": configuration files are not read yet");
}

}  // namespace vtr::cli
