#pragma once
// Reads a parsed YAML tree into config structs by walking the key table (config_fields.hpp):
// a missing key keeps the struct's value, a present one must have the right type, be finite
// and in range, and every key of a map must be one the table knows. Throws ConfigError
// naming the source, the line and the full key ("localization.ransac.threshold_px").
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "vtr/config/config_fields.hpp"
#include "vtr/config/field_range.hpp"

namespace vtr::config {

class YamlReader {
 public:
  /// `root` must be a map or null (an empty file); `source` names it in errors.
  YamlReader(std::string source, const YAML::Node& root);

  template <class T>
  void field(std::string_view key, T& value, Range range, std::string_view /*comment*/) {
    const std::optional<YAML::Node> node = take(key);
    if (!node) return;
    if constexpr (std::is_same_v<T, bool>) {
      value = readBool(*node, key);
    } else if constexpr (std::is_same_v<T, std::string>) {
      value = readString(*node, key);
    } else if constexpr (std::is_floating_point_v<T>) {
      value = static_cast<T>(readDouble(*node, key, range));
    } else {
      static_assert(std::is_integral_v<T>, "config fields are numbers, bools, strings or enums");
      constexpr long long kMax =
          std::cmp_greater(std::numeric_limits<T>::max(), std::numeric_limits<long long>::max())
              ? std::numeric_limits<long long>::max()
              : static_cast<long long>(std::numeric_limits<T>::max());
      value = static_cast<T>(readInteger(
          *node, key, range, static_cast<long long>(std::numeric_limits<T>::min()), kMax));
    }
  }

  template <class T>
  void field(std::string_view key, T& value, std::string_view comment) {
    field(key, value, anyValue(), comment);
  }

  template <class E, std::size_t N>
  void field(std::string_view key, E& value, const std::array<EnumName<E>, N>& names,
             std::string_view /*comment*/) {
    const std::optional<YAML::Node> node = take(key);
    if (!node) return;
    std::vector<std::string_view> spellings;
    for (const EnumName<E>& n : names) spellings.push_back(n.name);
    value = names[readChoice(*node, key, spellings)].value;
  }

  template <class F>
  void section(std::string_view key, std::string_view /*comment*/, F&& body) {
    enter(key);
    body();
    leave();
  }

  /// `error()` is a validationError-style "KEY PROBLEM" relative to the current section.
  template <class F>
  void check(F&& error) {
    if (const std::optional<std::string> e = error()) failCheck(*e);
  }

  void marker(std::string_view key, int version, std::string_view comment);

  /// Refuses unknown keys at the top level; call after walking the table.
  void finish();

 private:
  struct Level {
    YAML::Node node;  ///< a map, or null when the section is absent or empty
    std::string path;
    std::vector<std::string> known;
  };

  std::optional<YAML::Node> take(std::string_view key);
  std::string fullKey(std::string_view key) const;
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& problem) const;
  [[noreturn]] void failAt(std::optional<int> line, const std::string& key,
                           const std::string& problem) const;
  void requireScalar(const YAML::Node& node, std::string_view key, const char* expected) const;
  void requireIn(const Range& range, double value, const std::string& text, const YAML::Node& node,
                 std::string_view key) const;
  double readDouble(const YAML::Node& node, std::string_view key, const Range& range) const;
  long long readInteger(const YAML::Node& node, std::string_view key, const Range& range,
                        long long min, long long max) const;
  bool readBool(const YAML::Node& node, std::string_view key) const;
  std::string readString(const YAML::Node& node, std::string_view key) const;
  std::size_t readChoice(const YAML::Node& node, std::string_view key,
                         const std::vector<std::string_view>& names) const;
  void enter(std::string_view key);
  void leave();
  void rejectUnknownKeys(const Level& level) const;
  [[noreturn]] void failCheck(const std::string& error) const;

  std::string source_;
  std::vector<Level> levels_;
};

}  // namespace vtr::config
