// Unit tests of writeRepeatReport(): the four figures at their page sizes, summary.json as
// serialize::summaryJson() writes it, one HTML table row per repeat, and a clear error when the
// folder cannot be written.
#include "vtr/report/repeat_report.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "vtr/eval/repeat_summary_text.hpp"
#include "vtr/io/test_folder.hpp"
#include "vtr/serialize/json.hpp"

namespace vtr::report {
namespace {

namespace fs = std::filesystem;

eval::PassTrack track(const std::string& name, double offset_m) {
  eval::PassTrack t;
  t.name = name;
  for (int i = 0; i < 100; ++i) {
    const double s = 0.5 * i;
    t.x.push_back(s);
    t.y.push_back(3.0 * std::sin(s / 10.0) + offset_m);
    t.distance.push_back(s);
    t.lateral.push_back(offset_m);
    t.heading_deg.push_back(2.0 * offset_m);
    t.localized.push_back(i % 20 != 0);
    t.pitch_deg.push_back(std::sin(s / 8.0));
    t.roll_deg.push_back(std::cos(s / 8.0));
  }
  t.stage_mean_ms = {{"extract", 12.0}, {"vo", 4.0}, {"localize", 8.0}};
  return t;
}

RepeatReport report() {
  RepeatReport r;
  r.world = "flat";
  r.notes = "teach: 100 frames";
  r.teach = track("teach", 0.0);
  r.repeats = {track("repeat 1", 0.05), track("repeat 2", -0.1)};
  for (const eval::PassTrack& p : r.repeats) {
    eval::RepeatSummary s;
    s.name = p.name;
    s.completed = p.name == "repeat 1";
    s.outcome = s.completed ? "completed" : "lost";
    r.summaries.push_back(s);
  }
  r.wall_s = 3.5;
  return r;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::pair<int, int> pngSize(const fs::path& file) {
  cairo_surface_t* png = cairo_image_surface_create_from_png(file.c_str());
  std::pair<int, int> size{-1, -1};
  if (cairo_surface_status(png) == CAIRO_STATUS_SUCCESS)
    size = {cairo_image_surface_get_width(png), cairo_image_surface_get_height(png)};
  cairo_surface_destroy(png);
  return size;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(RepeatReport, WritesTheFourFiguresAtTheirPageSizes) {
  const io::testing::TestFolder dir("report");
  writeRepeatReport(dir.path() / "out", report());
  EXPECT_EQ(pngSize(dir.path() / "out" / "corridor.png"), std::make_pair(1600, 800));
  EXPECT_EQ(pngSize(dir.path() / "out" / "pitch_roll.png"), std::make_pair(1400, 420));
  EXPECT_EQ(pngSize(dir.path() / "out" / "errors.png"), std::make_pair(1400, 760));
  EXPECT_EQ(pngSize(dir.path() / "out" / "cost.png"), std::make_pair(1000, 480));
}

TEST(RepeatReport, WritesTheSummaryJsonAndOneTableRowPerRepeat) {
  const io::testing::TestFolder dir("report");
  const RepeatReport r = report();
  writeRepeatReport(dir.path(), r);
  EXPECT_EQ(readText(dir.path() / "summary.json"), serialize::summaryJson(r.summaries, 3.5));
  const std::string html = readText(dir.path() / "index.html");
  EXPECT_EQ(count(html, "<tr>"), 3u);  // header + 2 repeats
  EXPECT_EQ(count(html, "class=\"ok\""), 1u);
  EXPECT_EQ(count(html, "class=\"bad\""), 1u);
  EXPECT_EQ(count(html, "<img src="), 4u);
  EXPECT_NE(html.find("<h1>vtr demo</h1>"), std::string::npos);
  EXPECT_NE(html.find("World: flat."), std::string::npos);
}

TEST(RepeatReport, TheLongRunAddsItsThreeFiguresAndSummaryFields) {
  const io::testing::TestFolder dir("report");
  RepeatReport r = report();
  for (const char* name : {"teach", "plain-1"}) {
    eval::PassProfile p{name, {}};
    for (int k = 0; k <= 20; ++k)
      p.samples.push_back(
          {10.0 * k, 300.0 + 0.1 * k, 15.0, std::size_t(50 * k), std::size_t(4 * k + 1), 0});
    r.profiles.push_back(p);
  }
  std::vector<eval::ChainPair> pairs;
  for (int k = 0; k <= 80; ++k) {
    geometry::Transform est = geometry::Transform::Identity(), truth = est;
    est.translation() = geometry::Vec3(2.5 * k, 0.01 * k, 0.02 * k);
    truth.translation() = geometry::Vec3(2.5 * k, 0, 0);
    pairs.push_back({est, truth});
  }
  r.reconstruction = eval::compareReconstruction(pairs);
  writeRepeatReport(dir.path(), r);
  EXPECT_EQ(pngSize(dir.path() / "reconstruction.png"), std::make_pair(1600, 1240));
  EXPECT_EQ(pngSize(dir.path() / "memory.png"), std::make_pair(1400, 460));
  EXPECT_EQ(pngSize(dir.path() / "profile.png"), std::make_pair(1400, 1100));
  EXPECT_EQ(readText(dir.path() / "summary.json"),
            serialize::summaryJson(r.summaries, 3.5, r.profiles, r.reconstruction));
  const std::string html = readText(dir.path() / "index.html");
  EXPECT_EQ(count(html, "<img src="), 7u);
  EXPECT_NE(html.find("paper Fig. 6"), std::string::npos);
  EXPECT_NE(html.find("1.79 m"), std::string::npos) << "the final error, |(0.8, 1.6)| m";
}

TEST(RepeatReport, UnwritableFolderThrowsNamingTheFile) {
  const io::testing::TestFolder dir("report");
  const fs::path blocker = dir.path() / "file";
  std::ofstream(blocker) << "not a folder";
  try {
    writeRepeatReport(blocker / "sub", report());
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find((blocker / "sub").string()), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace vtr::report
