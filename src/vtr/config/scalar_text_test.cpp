#include "vtr/config/scalar_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace vtr::config {
namespace {

TEST(ScalarText, DoublesPrintShortAndReadBackExactly) {
  EXPECT_EQ(formatDouble(0.5), "0.5");
  EXPECT_EQ(formatDouble(40.0), "40.0");
  EXPECT_EQ(formatDouble(1e-3), "0.001");
  EXPECT_EQ(formatDouble(-2.0), "-2.0");
  EXPECT_EQ(formatDouble(0.1 + 0.2), "0.30000000000000004");
  for (double x : {0.1 + 0.2, 1e-300, 6.02214076e23, std::numeric_limits<double>::denorm_min(),
                   std::numeric_limits<double>::max(), -0.0, 30.0 * std::numbers::pi / 180.0}) {
    const auto back = parseDouble(formatDouble(x));
    ASSERT_TRUE(back.has_value()) << formatDouble(x);
    EXPECT_EQ(*back, x) << formatDouble(x);
  }
}

TEST(ScalarText, ParsesDecimalsAndYamlSpecials) {
  EXPECT_EQ(parseDouble("3"), 3.0);
  EXPECT_EQ(parseDouble("+2.5"), 2.5);
  EXPECT_EQ(parseDouble("-1e-2"), -0.01);
  EXPECT_TRUE(std::isnan(*parseDouble(".nan")));
  EXPECT_EQ(parseDouble("-.Inf"), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(parseDouble("1e999"), std::numeric_limits<double>::infinity());
  for (const char* bad : {"", "+", "++1", "1.5m", "0x10", "one", "1,5", " 1"})
    EXPECT_FALSE(parseDouble(bad).has_value()) << bad;
}

TEST(ScalarText, ParsesIntegersStrictly) {
  long long v = 0;
  EXPECT_EQ(parseInteger("42", v), IntegerParse::kOk);
  EXPECT_EQ(v, 42);
  EXPECT_EQ(parseInteger("-7", v), IntegerParse::kOk);
  EXPECT_EQ(v, -7);
  EXPECT_EQ(parseInteger("+7", v), IntegerParse::kOk);
  EXPECT_EQ(v, 7);
  EXPECT_EQ(parseInteger("99999999999999999999", v), IntegerParse::kOutOfRange);
  for (const char* bad : {"", "1.0", "1e3", "12abc", "0x1f", "-"})
    EXPECT_EQ(parseInteger(bad, v), IntegerParse::kNotAnInteger) << bad;
}

}  // namespace
}  // namespace vtr::config
