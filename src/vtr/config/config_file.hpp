#pragma once
// The one configuration file of a session (runtime::Config): read at the edge (the CLI),
// printed by `vtr config`. Sections `extractor`, `odometry`, `submap_builder`,
// `localization`, `tracker`, `route_manager`, `repeat` and `runtime`; nested structs are
// nested maps. Every key is optional (a missing one keeps the struct's default); an unknown
// key, a value of the wrong type, a non-finite number or one out of range is a ConfigError
// naming the file and the full key, e.g.
//   my.yaml:12: localization.ransac.threshold_px: must be > 0, got -1
// The keys, defaults' comments and ranges are one table (config_fields.hpp).
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "vtr/runtime/runtime_config.hpp"

namespace vtr::config {

/// A bad configuration file. what() is "FILE[:LINE]: KEY: PROBLEM" (no KEY for a file that
/// cannot be read or parsed).
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string source, std::optional<int> line, std::string key, std::string problem);

  const std::string& source() const { return source_; }
  std::optional<int> line() const { return line_; }  ///< 1-based, when known
  const std::string& key() const { return key_; }    ///< e.g. "localization.ransac.threshold_px"
  const std::string& problem() const { return problem_; }

 private:
  std::string source_;
  std::optional<int> line_;
  std::string key_;
  std::string problem_;
};

/// Reads a config file; throws ConfigError for a missing, unreadable or bad file.
runtime::Config loadConfigFile(const std::filesystem::path& file);

/// Parses YAML text; `source_name` names it in errors (a file name, "<stdin>").
runtime::Config parseConfig(std::string_view yaml, std::string_view source_name);

/// The config as YAML that parseConfig reads back to the same values (doubles exactly);
/// with `comments`, each key has its one-line description and valid range above it.
std::string toYaml(const runtime::Config& config, bool comments = true);

/// toYaml of the defaults, with comments: what `vtr config` prints.
std::string defaultConfigYaml();

}  // namespace vtr::config
