#include "vtr/config/config_file.hpp"

#include <yaml-cpp/yaml.h>

#include "vtr/config/config_fields.hpp"
#include "vtr/config/yaml_reader.hpp"
#include "vtr/config/yaml_writer.hpp"
#include "vtr/core/text_file.hpp"
#include "vtr/core/yaml_text.hpp"

namespace vtr::config {
namespace {

std::string describe(const std::string& source, std::optional<int> line, const std::string& key,
                     const std::string& problem) {
  std::string out = source;
  if (line) out += ":" + std::to_string(*line);
  out += ": ";
  if (!key.empty()) out += key + ": ";
  return out + problem;
}

constexpr const char* kHeader =
    "# vtr configuration: every stage's tuning in one file (docs/configuration.md).\n"
    "# Every key is optional: one left out keeps the default printed by `vtr config`.\n"
    "# Check a file with `vtr config --check FILE`; pass it with `--config FILE`.\n";

YAML::Node loadYaml(std::string_view yaml, const std::string& source) {
  try {
    return loadOneYamlDocument(std::string(yaml));
  } catch (const ExtraYamlDocument& e) {
    throw ConfigError(source, e.line(), "", e.what());
  } catch (const YAML::ParserException& e) {
    const std::optional<int> line =
        e.mark.is_null() ? std::nullopt : std::optional<int>(e.mark.line + 1);
    throw ConfigError(source, line, "", "not valid YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source, std::nullopt, "", std::string("not valid YAML: ") + e.what());
  }
}

}  // namespace

ConfigError::ConfigError(std::string source, std::optional<int> line, std::string key,
                         std::string problem)
    : std::runtime_error(describe(source, line, key, problem)),
      source_(std::move(source)),
      line_(line),
      key_(std::move(key)),
      problem_(std::move(problem)) {}

runtime::Config loadConfigFile(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::string text;
  try {
    text = readTextFile(file, "config", kMaxSettingsFileBytes);
  } catch (const TextFileError& e) {
    const bool missing = e.kind() == TextFileProblem::kNotFound;
    throw ConfigError(name, std::nullopt, "", missing ? "config file does not exist" : e.problem());
  }
  return parseConfig(text, name);
}

runtime::Config parseConfig(std::string_view yaml, std::string_view source_name) {
  const std::string source(source_name);
  const YAML::Node root = loadYaml(yaml, source);
  runtime::Config config;
  YamlReader reader(source, root);
  fields(reader, config);
  reader.finish();
  return config;
}

std::string toYaml(const runtime::Config& config, bool comments) {
  runtime::Config copy = config;
  YamlWriter writer(comments);
  fields(writer, copy);
  return (comments ? std::string(kHeader) : std::string()) + writer.str();
}

std::string defaultConfigYaml() { return toYaml(runtime::Config{}, true); }

}  // namespace vtr::config
