#pragma once
// Range checks of numeric options, with messages a user can act on ("--every: must be a
// whole number >= 1, got -1"); CLI11 runs them on the text before converting it, so a
// negative count never wraps around into a huge unsigned one.
#include <CLI/CLI.hpp>

namespace vtr::cli {

/// A whole number >= `min` (frame counts, indices, strides).
CLI::Validator wholeNumber(long long min);
/// A finite number > 0 (lengths, speeds).
CLI::Validator positiveNumber();
/// A finite number in [lo, hi].
CLI::Validator numberIn(double lo, double hi);
/// A route's map file, FOLDER/NAME.vtrmap (".vtrmap" added when missing): the CLI hands the
/// runtime the folder and the name (runtime/route_name.hpp), so NAME must be a route name.
CLI::Validator routeMapFile();

}  // namespace vtr::cli
