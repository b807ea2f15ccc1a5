#pragma once
// `--config FILE` of the subcommands that run a pass: the session configuration read at the
// edge (vtr/config), defaults when no file is given.
#include <CLI/CLI.hpp>
#include <string>

#include "vtr/runtime/runtime_config.hpp"

namespace vtr::cli {

/// Adds --config to a subcommand, storing the path in `file`.
void addConfigOption(CLI::App& command, std::string& file);
/// The configuration in `file` (defaults when empty). Throws naming the file and the key.
runtime::Config loadRunConfig(const std::string& file);

}  // namespace vtr::cli
