#include "vtr/runtime/route_name.hpp"

#include <algorithm>
#include <stdexcept>

namespace vtr::runtime {
namespace {

bool nameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
         c == '_' || c == '.';
}

constexpr std::string_view kExtension = ".vtrmap";

}  // namespace

std::optional<std::string> routeNameError(std::string_view name) {
  const std::string quoted = "route name '" + std::string(name.substr(0, 120)) + "'";
  if (name.empty()) return std::string("the route name is empty");
  if (name.size() > kMaxRouteNameLength)
    return quoted + " is longer than " + std::to_string(kMaxRouteNameLength) + " characters";
  if (!std::all_of(name.begin(), name.end(), nameChar))
    return quoted +
           " is not valid: a route is a plain name of letters, digits, '-', '_' and '.' (no "
           "folders, no spaces)";
  if (name.front() == '.') return quoted + " is not valid: it must not start with '.'";
  if (name.find("..") != std::string_view::npos)
    return quoted + " is not valid: it must not contain '..'";
  if (name.size() >= kExtension.size() &&
      name.substr(name.size() - kExtension.size()) == kExtension)
    return quoted + " is not valid: give the route's name without " + std::string(kExtension);
  return std::nullopt;
}

std::filesystem::path routeFileIn(const std::filesystem::path& maps, std::string_view name) {
  if (const auto error = routeNameError(name)) throw std::invalid_argument(*error);
  return maps / (std::string(name) + std::string(kExtension));
}

RouteLocation locateRoute(const std::filesystem::path& file) {
  const std::string filename = file.filename().string();
  if (file.extension() != kExtension || filename.size() <= kExtension.size())
    throw std::invalid_argument("map file " + file.string() + ": a route's map file is named " +
                                "NAME" + std::string(kExtension));
  RouteLocation where;
  where.maps = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  where.name = filename.substr(0, filename.size() - kExtension.size());
  if (const auto error = routeNameError(where.name))
    throw std::invalid_argument("map file " + file.string() + ": " + *error);
  return where;
}

}  // namespace vtr::runtime
