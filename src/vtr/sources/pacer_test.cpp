// The pacer hands frames over at their stamps' spacing divided by the rate, from the first.
#include "vtr/sources/pacer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace vtr::sources {
namespace {

double secondsAfter(Pacer::Clock::time_point t, Pacer::Clock::time_point start) {
  return std::chrono::duration<double>(t - start).count();
}

TEST(Pacer, FramesAreDueAtTheirStampsSpacingOverTheRate) {
  Pacer pacer(2.0);  // twice the camera rate
  const Pacer::Clock::time_point start{std::chrono::seconds(100)};
  EXPECT_DOUBLE_EQ(secondsAfter(pacer.due(5.0, start), start), 0.0);
  // Later "now" values do not move the schedule: it is fixed by the first frame.
  EXPECT_NEAR(secondsAfter(pacer.due(5.1, start + std::chrono::seconds(3)), start), 0.05, 1e-9);
  EXPECT_NEAR(secondsAfter(pacer.due(7.0, start), start), 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(secondsAfter(pacer.due(4.0, start), start), 0.0);  // stamp before the first
}

TEST(Pacer, RateZeroDoesNotPaceAndNonsenseIsRefused) {
  EXPECT_FALSE(Pacer(0.0).pacing());
  EXPECT_TRUE(Pacer(1.0).pacing());
  EXPECT_THROW(Pacer(-1.0), std::invalid_argument);
  EXPECT_THROW(Pacer(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(Pacer(std::numeric_limits<double>::infinity()), std::invalid_argument);
  try {
    Pacer p(-2.0);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--pace"), std::string::npos);
  }
}

TEST(Pacer, WaitReturnsAtOnceWithoutPacing) {
  Pacer pacer(0.0);
  const auto t0 = Pacer::Clock::now();
  for (int k = 0; k < 100; ++k) pacer.wait(1000.0 * k);  // 100 000 s of stamps
  EXPECT_LT(secondsAfter(Pacer::Clock::now(), t0), 5.0);
}

}  // namespace
}  // namespace vtr::sources
