#pragma once
// Numbers as YAML text: the shortest decimal that reads back to the same double, and
// strict parsing of plain scalars (no trailing characters, YAML's .inf / .nan spelled out).
#include <optional>
#include <string>
#include <string_view>

namespace vtr::config {

/// Shortest text that parses back to exactly `value` ("0.5", "40.0", "1e-09", ".nan").
std::string formatDouble(double value);

/// A decimal or YAML special (".inf", "-.Inf", ".nan", also "nan", "inf"); nothing if the
/// text is not a number.
std::optional<double> parseDouble(std::string_view text);

/// A decimal integer (optional sign, digits only); nothing if the text is not one.
enum class IntegerParse { kOk, kNotAnInteger, kOutOfRange };
IntegerParse parseInteger(std::string_view text, long long& value);

}  // namespace vtr::config
