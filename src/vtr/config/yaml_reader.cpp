#include "vtr/config/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "vtr/config/config_file.hpp"
#include "vtr/config/scalar_text.hpp"
#include "vtr/config/suggest.hpp"
#include "vtr/core/text_file.hpp"

namespace vtr::config {
namespace {

const char* kindOf(const YAML::Node& node) {
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  if (node.IsNull()) return "nothing";
  return "a scalar";
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool quoted(const YAML::Node& node) { return node.Tag() == "!"; }

std::optional<int> lineOf(const YAML::Node& node) {
  if (node.Mark().is_null()) return std::nullopt;
  return node.Mark().line + 1;
}

/// Line of the value at a dotted key below `map`, if the file has that key.
std::optional<int> lineOf(const YAML::Node& map, std::string_view dotted) {
  if (!map.IsMap()) return std::nullopt;
  const std::size_t dot = dotted.find('.');
  const std::string_view head = dotted.substr(0, dot);
  for (const auto& entry : map) {
    if (!entry.first.IsScalar() || entry.first.Scalar() != head) continue;
    if (dot == std::string_view::npos) return lineOf(entry.second);
    return lineOf(entry.second, dotted.substr(dot + 1));
  }
  return std::nullopt;
}

}  // namespace

YamlReader::YamlReader(std::string source, const YAML::Node& root) : source_(std::move(source)) {
  if (root.IsDefined() && !root.IsNull() && !root.IsMap())
    fail(root, "", std::string("expected a map of sections, got ") + kindOf(root));
  levels_.push_back({root, "", {}});
}

std::string YamlReader::fullKey(std::string_view key) const {
  const std::string& path = levels_.back().path;
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

void YamlReader::fail(const YAML::Node& node, const std::string& key,
                      const std::string& problem) const {
  failAt(lineOf(node), key, problem);
}

void YamlReader::failAt(std::optional<int> line, const std::string& key,
                        const std::string& problem) const {
  throw ConfigError(source_, line, key, problem);
}

std::optional<YAML::Node> YamlReader::take(std::string_view key) {
  Level& level = levels_.back();
  level.known.emplace_back(key);
  if (!level.node.IsMap()) return std::nullopt;
  for (const auto& entry : level.node)
    if (entry.first.IsScalar() && entry.first.Scalar() == key) return entry.second;
  return std::nullopt;
}

void YamlReader::requireScalar(const YAML::Node& node, std::string_view key,
                               const char* expected) const {
  if (node.IsNull())
    fail(node, fullKey(key), std::string("has no value (expected ") + expected + ")");
  if (!node.IsScalar())
    fail(node, fullKey(key), std::string("expected ") + expected + ", got " + kindOf(node));
}

void YamlReader::requireIn(const Range& range, double value, const std::string& text,
                           const YAML::Node& node, std::string_view key) const {
  if (!range.contains(value))
    fail(node, fullKey(key), "must be " + range.describe() + ", got " + text);
}

double YamlReader::readDouble(const YAML::Node& node, std::string_view key,
                              const Range& range) const {
  requireScalar(node, key, "a number");
  const std::optional<double> value = quoted(node) ? std::nullopt : parseDouble(node.Scalar());
  if (!value)
    fail(node, fullKey(key), "expected a number, got '" + quoteForError(node.Scalar()) + "'");
  if (!std::isfinite(*value))
    fail(node, fullKey(key), "must be finite, got " + quoteForError(node.Scalar()));
  requireIn(range, *value, quoteForError(node.Scalar()), node, key);
  return *value;
}

long long YamlReader::readInteger(const YAML::Node& node, std::string_view key, const Range& range,
                                  long long min, long long max) const {
  requireScalar(node, key, "an integer");
  long long value = 0;
  const IntegerParse parsed =
      quoted(node) ? IntegerParse::kNotAnInteger : parseInteger(node.Scalar(), value);
  if (parsed == IntegerParse::kNotAnInteger)
    fail(node, fullKey(key), "expected an integer, got '" + quoteForError(node.Scalar()) + "'");
  if (parsed == IntegerParse::kOutOfRange || value < min || value > max) {
    fail(node, fullKey(key),
         "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
             quoteForError(node.Scalar()));
  }
  requireIn(range, static_cast<double>(value), quoteForError(node.Scalar()), node, key);
  return value;
}

bool YamlReader::readBool(const YAML::Node& node, std::string_view key) const {
  requireScalar(node, key, "true or false");
  bool value = false;
  if (quoted(node) || !YAML::convert<bool>::decode(node, value))
    fail(node, fullKey(key), "expected true or false, got '" + quoteForError(node.Scalar()) + "'");
  return value;
}

std::string YamlReader::readString(const YAML::Node& node, std::string_view key) const {
  requireScalar(node, key, "a string");
  return node.Scalar();
}

std::size_t YamlReader::readChoice(const YAML::Node& node, std::string_view key,
                                   const std::vector<std::string_view>& names) const {
  const std::vector<std::string> choices(names.begin(), names.end());
  requireScalar(node, key, ("one of " + joined(choices)).c_str());
  const auto it = std::find(choices.begin(), choices.end(), node.Scalar());
  if (it != choices.end()) return static_cast<std::size_t>(it - choices.begin());
  std::string problem = "unknown value '" + quoteForError(node.Scalar()) + "'";
  if (const auto close = closestName(node.Scalar(), choices))
    problem += " (did you mean '" + *close + "'?)";
  fail(node, fullKey(key), problem + "; one of " + joined(choices));
}

void YamlReader::marker(std::string_view key, int version, std::string_view /*comment*/) {
  const std::optional<YAML::Node> node = take(key);
  if (!node) return;
  const long long value = readInteger(*node, key, anyValue(), std::numeric_limits<int>::min(),
                                      std::numeric_limits<int>::max());
  if (value != version) {
    fail(*node, fullKey(key),
         "format version " + std::to_string(value) + " is not supported (this vtr reads " +
             std::to_string(version) + ")");
  }
}

void YamlReader::enter(std::string_view key) {
  const std::optional<YAML::Node> node = take(key);
  if (node && !node->IsNull() && !node->IsMap())
    fail(*node, fullKey(key), std::string("expected a map of keys, got ") + kindOf(*node));
  levels_.push_back({node ? *node : YAML::Node(), fullKey(key), {}});
}

void YamlReader::leave() {
  rejectUnknownKeys(levels_.back());
  levels_.pop_back();
}

void YamlReader::finish() { rejectUnknownKeys(levels_.front()); }

void YamlReader::rejectUnknownKeys(const Level& level) const {
  if (!level.node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& entry : level.node) {
    const std::string prefix = level.path.empty() ? "" : level.path + ".";
    if (!entry.first.IsScalar()) fail(entry.first, prefix + "?", "a key must be a plain name");
    const std::string& name = entry.first.Scalar();
    if (!seen.insert(name).second) fail(entry.first, prefix + quoteForError(name), "duplicate key");
    if (std::find(level.known.begin(), level.known.end(), name) != level.known.end()) continue;
    std::string problem = "unknown key";
    if (const auto close = closestName(name, level.known))
      problem += " (did you mean '" + *close + "'?)";
    else
      problem += "; the keys here are " + joined(level.known);
    fail(entry.first, prefix + quoteForError(name), problem);
  }
}

void YamlReader::failCheck(const std::string& error) const {
  const std::size_t space = error.find(' ');
  const std::string key = error.substr(0, space);
  const std::string problem = space == std::string::npos ? error : error.substr(space + 1);
  failAt(lineOf(levels_.back().node, key), fullKey(key), problem);
}

}  // namespace vtr::config
