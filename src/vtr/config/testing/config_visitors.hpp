#pragma once
// Test helpers that walk the key table (config_fields.hpp): every field as "key = value"
// text, every field changed to another valid value, and the entries of one struct's table.
// Header-only, used by the config tests; not part of the library.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "vtr/config/config_fields.hpp"
#include "vtr/config/scalar_text.hpp"

namespace vtr::config::testing {

/// What the visitors below share: the dotted key of the section they are in.
class KeyPath {
 public:
  template <class F>
  void section(std::string_view key, std::string_view, F&& body) {
    path_.emplace_back(key);
    body();
    path_.pop_back();
  }
  template <class F>
  void check(F&&) {}
  void marker(std::string_view, int, std::string_view) {}

 protected:
  std::string fullKey(std::string_view key) const {
    std::string full;
    for (const std::string& p : path_) full += p + ".";
    return full + std::string(key);
  }

 private:
  std::vector<std::string> path_;
};

/// Every field of a config as (full key, exact value text), in table order.
class FlatFields : public KeyPath {
 public:
  template <class T>
  void field(std::string_view key, const T& value, Range, std::string_view) {
    if constexpr (std::is_floating_point_v<T>)
      add(key, formatDouble(value));
    else if constexpr (std::is_same_v<T, std::string>)
      add(key, value);
    else
      add(key, std::to_string(value));
  }
  template <class T>
  void field(std::string_view key, const T& value, std::string_view comment) {
    field(key, value, anyValue(), comment);
  }
  template <class E, std::size_t N>
  void field(std::string_view key, const E& value, const std::array<EnumName<E>, N>&,
             std::string_view) {
    add(key, std::to_string(static_cast<long long>(value)));
  }

  std::vector<std::pair<std::string, std::string>> fields;

 private:
  void add(std::string_view key, std::string value) {
    fields.emplace_back(fullKey(key), std::move(value));
  }
};

template <class S>
std::vector<std::pair<std::string, std::string>> flatFields(S config) {
  FlatFields flat;
  fields(flat, config);
  return flat.fields;
}

/// Every numeric field as (full key, range), in table order; bools, strings and enums are
/// left out.
class NumericRanges : public KeyPath {
 public:
  template <class T>
  void field(std::string_view key, const T&, Range range, std::string_view) {
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>)
      ranges.emplace_back(fullKey(key), range);
  }
  template <class T>
  void field(std::string_view key, const T& value, std::string_view comment) {
    field(key, value, anyValue(), comment);
  }
  template <class E, std::size_t N>
  void field(std::string_view, const E&, const std::array<EnumName<E>, N>&, std::string_view) {}

  std::vector<std::pair<std::string, Range>> ranges;
};

/// Moves every field to another value inside its range: numbers up by a quarter (or
/// towards the lower bound when that leaves the range), bools flipped, enums to the next
/// name. Enums with one name stay; `unchanged` counts them.
class Perturber {
 public:
  template <class T>
  void field(std::string_view, T& value, Range range, std::string_view) {
    if constexpr (std::is_same_v<T, bool>) {
      value = !value;
    } else if constexpr (std::is_floating_point_v<T>) {
      const double up = value * 1.25 + 0.01;
      value = range.contains(up) ? up : 0.5 * (value + std::max(range.lo, value - 1.0));
    } else {
      const auto up = static_cast<T>(value + 1);
      value = range.contains(static_cast<double>(up)) ? up : static_cast<T>(value - 1);
    }
  }
  template <class T>
  void field(std::string_view key, T& value, std::string_view comment) {
    field(key, value, anyValue(), comment);
  }
  template <class E, std::size_t N>
  void field(std::string_view, E& value, const std::array<EnumName<E>, N>& names,
             std::string_view) {
    if (N == 1) ++unchanged;
    for (std::size_t i = 0; i < N; ++i)
      if (names[i].value == value) {
        value = names[(i + 1) % N].value;
        break;
      }
  }
  template <class F>
  void section(std::string_view, std::string_view, F&& body) {
    body();
  }
  template <class F>
  void check(F&&) {}
  void marker(std::string_view, int, std::string_view) {}

  int unchanged = 0;
};

/// Counts the entries (fields and sections, not their contents) of one struct's table.
class EntryCounter {
 public:
  template <class T, class... Rest>
  void field(std::string_view, T&, Rest&&...) {
    ++entries;
  }
  template <class F>
  void section(std::string_view, std::string_view, F&&) {
    ++entries;
  }
  template <class F>
  void check(F&&) {}
  void marker(std::string_view, int, std::string_view) {}

  std::size_t entries = 0;
};

template <class S>
std::size_t tableEntries() {
  S config{};
  EntryCounter counter;
  fields(counter, config);
  return counter.entries;
}

/// Number of members of an aggregate S, counted by brace-initialising it with ever more
/// values that convert to anything (the way Boost.PFR does).
struct AnyValue {
  template <class T>
  operator T() const;
};

template <class S, class... A>
constexpr std::size_t memberCount() {
  if constexpr (requires { S{std::declval<A>()..., std::declval<AnyValue>()}; })
    return memberCount<S, A..., AnyValue>();
  else
    return sizeof...(A);
}

}  // namespace vtr::config::testing
