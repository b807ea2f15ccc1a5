// Unit tests of writeRepeatReport(): the four figures at their page sizes, summary.json as
// serialize::summaryJson() writes it, one HTML table row per repeat, a repeat's detours,
// obstacle stops and turn backs marked on the error figure and listed, and a clear error when
// the folder cannot be written.
#include "vtr/report/repeat_report.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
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

struct Rgb {
  int r = -1, g = -1, b = -1;
};

/// The colour of pixel (x, y) of an opaque PNG.
Rgb pixel(const fs::path& file, int x, int y) {
  cairo_surface_t* png = cairo_image_surface_create_from_png(file.c_str());
  Rgb c;
  if (cairo_surface_status(png) == CAIRO_STATUS_SUCCESS) {
    cairo_surface_flush(png);
    const unsigned char* row =
        cairo_image_surface_get_data(png) + y * cairo_image_surface_get_stride(png);
    const std::uint32_t argb = reinterpret_cast<const std::uint32_t*>(row)[x];
    c = {int((argb >> 16) & 0xff), int((argb >> 8) & 0xff), int(argb & 0xff)};
  }
  cairo_surface_destroy(png);
  return c;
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

TEST(RepeatReport, MarksDetoursObstacleStopsAndTurnBacksAlongTheDistance) {
  const io::testing::TestFolder dir("report");
  RepeatReport r = report();
  eval::PassTrack& p = r.repeats[0];  // 0.5 m per frame, 0 to 49.5 m
  p.detouring.assign(p.distance.size(), false);
  for (std::size_t k = 20; k <= 40; ++k) p.detouring[k] = true;  // 10 to 20 m
  p.obstacle_stops_m = {25.0};
  p.turn_backs_m = {35.0};
  writeRepeatReport(dir.path(), r);
  const fs::path errors = dir.path() / "errors.png";
  // The panels: lateral at pixels (70, 40, 1300, 300), heading at (70, 420, 1300, 300), both
  // over 0 to 49.5 m; a line 2 px wide at u covers the whole pixel floor(u).
  const auto u = [](double m) { return int(std::floor(70.0 + m * 1300.0 / 49.5)); };
  for (int y : {337, 717}) {  // near the bottom of each panel, clear of the curves
    const Rgb shaded = pixel(errors, u(15.0), y);
    EXPECT_NEAR(shaded.r, 204, 3) << y;  // green at 25 % over white
    EXPECT_NEAR(shaded.g, 236, 3) << y;
    EXPECT_NEAR(shaded.b, 210, 3) << y;
    const Rgb plain = pixel(errors, u(22.0), y);
    EXPECT_EQ(plain.r + plain.g + plain.b, 3 * 255) << "no detour at 22 m";
    const Rgb stop = pixel(errors, u(25.0), y);
    EXPECT_GT(stop.r, 150) << y;  // magenta
    EXPECT_LT(stop.g, 100) << y;
    EXPECT_GT(stop.b, 80) << y;
    const Rgb back = pixel(errors, u(35.0), y);
    EXPECT_LT(std::max({back.r, back.g, back.b}), 100) << y;  // black
  }
  // The legend, top right: the two repeats, then detour, obstacle stop and turn back.
  const Rgb legend_stop = pixel(errors, 1229, 40 + 14 + 16 * 3 - 4);
  EXPECT_GT(legend_stop.r, 200);
  EXPECT_LT(legend_stop.g, 30);
  const Rgb legend_back = pixel(errors, 1229, 40 + 14 + 16 * 4 - 4);
  EXPECT_LT(legend_back.r, 40);
  const std::string html = readText(dir.path() / "index.html");
  EXPECT_NE(html.find("<li>repeat 1: detour 10.0-20.0 m; obstacle stop at 25.0 m; turned back "
                      "at 35.0 m</li>"),
            std::string::npos)
      << html;
  EXPECT_EQ(html.find("repeat 2:"), std::string::npos) << "nothing happened to repeat 2";

  const io::testing::TestFolder none("report");
  writeRepeatReport(none.path(), report());
  const Rgb unmarked = pixel(none.path() / "errors.png", u(15.0), 337);
  EXPECT_EQ(unmarked.r + unmarked.g + unmarked.b, 3 * 255);
  EXPECT_EQ(readText(none.path() / "index.html").find("detour around"), std::string::npos);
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
