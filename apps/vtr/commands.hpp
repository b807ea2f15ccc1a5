#pragma once
// Each subcommand registers itself on the root CLI11 app. Registration only
// declares flags; the work runs in the callback, which throws on bad input.
#include <CLI/CLI.hpp>

namespace vtr::cli {

}  // namespace vtr::cli
