#pragma once
// Writes config structs as YAML by walking the key table (config_fields.hpp): nested maps,
// two-space indent, doubles in their shortest exact form, and (optionally) each key's
// comment and valid range on the line above it.
#include <array>
#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>

#include "vtr/config/config_fields.hpp"
#include "vtr/config/field_range.hpp"
#include "vtr/config/scalar_text.hpp"

namespace vtr::config {

class YamlWriter {
 public:
  explicit YamlWriter(bool comments) : comments_(comments) {}

  template <class T>
  void field(std::string_view key, const T& value, Range range, std::string_view comment) {
    const std::string rule = range.describe();
    std::string note(comment);
    if (!rule.empty()) note += (note.empty() ? "" : "; ") + rule;
    entry(key, text(value), note);
  }

  template <class T>
  void field(std::string_view key, const T& value, std::string_view comment) {
    field(key, value, anyValue(), comment);
  }

  template <class E, std::size_t N>
  void field(std::string_view key, const E& value, const std::array<EnumName<E>, N>& names,
             std::string_view comment) {
    std::string choices;
    std::string_view name;
    for (const EnumName<E>& n : names) {
      choices += (choices.empty() ? "" : ", ") + std::string(n.name);
      if (n.value == value) name = n.name;
    }
    entry(key, std::string(name), std::string(comment) + "; one of " + choices);
  }

  template <class F>
  void section(std::string_view key, std::string_view comment, F&& body) {
    entry(key, "", std::string(comment));
    ++depth_;
    body();
    --depth_;
  }

  template <class F>
  void check(F&& /*error*/) {}

  void marker(std::string_view key, int version, std::string_view comment) {
    entry(key, std::to_string(version), std::string(comment));
  }

  std::string str() const { return out_.str(); }

 private:
  template <class T>
  static std::string text(const T& value) {
    if constexpr (std::is_same_v<T, bool>) {
      return value ? "true" : "false";
    } else if constexpr (std::is_same_v<T, std::string>) {
      return quotedString(value);
    } else if constexpr (std::is_floating_point_v<T>) {
      return formatDouble(value);
    } else {
      static_assert(std::is_integral_v<T>, "config fields are numbers, bools, strings or enums");
      return std::to_string(value);
    }
  }

  static std::string quotedString(const std::string& value);
  /// "key: value" (or "key:" opening a section), after a comment line when enabled.
  void entry(std::string_view key, const std::string& value, const std::string& comment);

  std::ostringstream out_;
  int depth_ = 0;
  bool comments_;
};

}  // namespace vtr::config
