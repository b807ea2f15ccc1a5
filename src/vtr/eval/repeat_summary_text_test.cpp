// Unit tests of the repeat summary as text: the fixed-width table.
#include "vtr/eval/repeat_summary_text.hpp"

#include <gtest/gtest.h>

namespace vtr::eval {
namespace {

RepeatSummary summary(const std::string& name, bool completed) {
  RepeatSummary s;
  s.name = name;
  s.completed = completed;
  s.outcome = completed ? "completed" : "lost: \"no match\"\nafter 3 m";
  s.frames = 120;
  s.distance_m = 42.25;
  s.lateral = {0.0312, 0.0671, 0.0934};
  s.heading_deg = {1.234, 2.5, 3.75};
  s.localized_percent = 97.5;
  s.longest_dropout_m = 1.25;
  s.median_ms = 31.5;
  s.p95_ms = 44.25;
  s.handoffs = 7;
  s.handoff_waits = 2;
  s.wall_s = 18.0;
  return s;
}

TEST(SummaryText, TableHasAHeaderAndOneFixedWidthRowPerRepeat) {
  const std::string table = summaryTable({summary("repeat 1", true)});
  const std::string header =
      "repeat                 outcome     dist m  lat RMS   p95    max  head RMS  loc %  drop m  "
      "ms/frame  waits\n";
  EXPECT_EQ(table, header +
                       "repeat 1               completed     42.2   0.031  0.067  0.093    1.23"
                       "    97.5   1.25     31.5      2\n");
}

TEST(SummaryText, TableAddsTheStopReasonOfAStoppedRepeat) {
  const std::string table = summaryTable({summary("r2", false)});
  EXPECT_NE(table.find("\nr2                     STOPPED       42.2"), std::string::npos) << table;
  EXPECT_NE(table.find("    stop: lost: \"no match\"\nafter 3 m\n"), std::string::npos) << table;
}

}  // namespace
}  // namespace vtr::eval
