#pragma once
// Route names (runtime.hpp): a route is known to the runtime by a plain name only, never by
// a path, and lives in the map folder as NAME.vtrmap, so no name a client sends can reach a
// file outside that folder ("../x", "/etc/x", "a/b"). The CLI turns its path arguments into a
// map folder and a name before it talks to the runtime.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace vtr::runtime {

inline constexpr std::size_t kMaxRouteNameLength = 100;

/// Why `name` is not a route name, or nothing: 1 to 100 letters, digits, '-', '_' and '.',
/// not starting with '.', no "..", not ending in ".vtrmap".
std::optional<std::string> routeNameError(std::string_view name);

/// maps / (name + ".vtrmap"); `name` must be valid (std::invalid_argument otherwise).
std::filesystem::path routeFileIn(const std::filesystem::path& maps, std::string_view name);

/// A route's map file as the runtime addresses it: its map folder and its name.
struct RouteLocation {
  std::filesystem::path maps;  ///< "." for a file in the current folder
  std::string name;
};

/// FOLDER/NAME.vtrmap -> {FOLDER, NAME}. Throws std::invalid_argument naming the file when it
/// does not end in .vtrmap or NAME is not a route name.
RouteLocation locateRoute(const std::filesystem::path& file);

}  // namespace vtr::runtime
