#include "vtr/config/scalar_text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <system_error>

namespace vtr::config {
namespace {

bool isOneOf(std::string_view text, std::initializer_list<std::string_view> spellings) {
  for (std::string_view s : spellings)
    if (text == s) return true;
  return false;
}

std::string_view withoutPlus(std::string_view text) {
  if (text.size() > 1 && text.front() == '+') text.remove_prefix(1);
  return text;
}

}  // namespace

std::string formatDouble(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  std::array<char, 64> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  std::string text(buffer.data(), ec == std::errc() ? end : buffer.data());
  if (text.find_first_of(".e") == std::string::npos) text += ".0";  // reads as a float
  return text;
}

std::optional<double> parseDouble(std::string_view text) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (isOneOf(text, {".nan", ".NaN", ".NAN", "nan", "NaN"}))
    return std::numeric_limits<double>::quiet_NaN();
  if (isOneOf(text, {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF", "inf", "+inf"}))
    return kInf;
  if (isOneOf(text, {"-.inf", "-.Inf", "-.INF", "-inf"})) return -kInf;
  text = withoutPlus(text);
  if (text.empty() || text.front() == '+') return std::nullopt;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (end != text.data() + text.size()) return std::nullopt;
  // 1e999 is inf (then refused as not finite), 1e-999 underflows to (nearly) zero.
  if (ec == std::errc::result_out_of_range) return std::strtod(std::string(text).c_str(), nullptr);
  if (ec != std::errc()) return std::nullopt;
  return value;
}

IntegerParse parseInteger(std::string_view text, long long& value) {
  text = withoutPlus(text);
  if (text.empty() || text.front() == '+') return IntegerParse::kNotAnInteger;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (end != text.data() + text.size()) return IntegerParse::kNotAnInteger;
  if (ec == std::errc::result_out_of_range) return IntegerParse::kOutOfRange;
  if (ec != std::errc()) return IntegerParse::kNotAnInteger;
  return IntegerParse::kOk;
}

}  // namespace vtr::config
