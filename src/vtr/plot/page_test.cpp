// Unit tests of vtr::plot: pixel mapping of Axes and Panel (plain and equal scale), the
// colours, paddedRange(), and PNG output read back with Cairo.
#include "vtr/plot/page.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>

#include "vtr/plot/axes.hpp"
#include "vtr/plot/panel.hpp"

namespace vtr::plot {
namespace {

// A 200 x 100 page with a panel at pixels (10, 20, 100, 50) is used throughout: pixel column
// u runs 10..110 left to right, pixel row v runs 70 (bottom) .. 20 (top).

TEST(PlotAxes, MapsTheWindowToThePixelRectangle) {
  Page page(200, 100);
  Axes ax(page, 10, 20, 100, 50, 0, 10, 0, 10);  // 10 px per x unit, 5 px per y unit
  EXPECT_DOUBLE_EQ(ax.scaleX(), 10.0);
  EXPECT_DOUBLE_EQ(ax.scaleY(), 5.0);
  EXPECT_DOUBLE_EQ(ax.u(0), 10.0);
  EXPECT_DOUBLE_EQ(ax.u(10), 110.0);
  EXPECT_DOUBLE_EQ(ax.u(2.5), 35.0);
  EXPECT_DOUBLE_EQ(ax.v(0), 70.0);
  EXPECT_DOUBLE_EQ(ax.v(10), 20.0);
  EXPECT_DOUBLE_EQ(ax.v(4), 50.0);
}

TEST(PlotAxes, EqualScaleWidensTheNarrowerAxisAboutItsCentre) {
  Page page(200, 100);
  // x would get 10 px/unit and y 5 px/unit; equal scale takes 5 and widens x to [-5, 15].
  Axes ax(page, 10, 20, 100, 50, 0, 10, 0, 10, true);
  EXPECT_DOUBLE_EQ(ax.scaleX(), 5.0);
  EXPECT_DOUBLE_EQ(ax.scaleY(), 5.0);
  EXPECT_DOUBLE_EQ(ax.u(-5), 10.0);
  EXPECT_DOUBLE_EQ(ax.u(5), 60.0);  // the centre stays in the middle
  EXPECT_DOUBLE_EQ(ax.u(15), 110.0);
  EXPECT_DOUBLE_EQ(ax.v(0), 70.0);
  EXPECT_DOUBLE_EQ(ax.v(10), 20.0);
}

TEST(PlotAxes, EmptyRangeBecomesOneUnitWide) {
  Page page(200, 100);
  Axes ax(page, 10, 20, 100, 50, 3, 3, 2, 1);
  EXPECT_DOUBLE_EQ(ax.scaleX(), 100.0);
  EXPECT_DOUBLE_EQ(ax.scaleY(), 50.0);
  EXPECT_DOUBLE_EQ(ax.u(3), 10.0);
  EXPECT_DOUBLE_EQ(ax.u(4), 110.0);
  EXPECT_DOUBLE_EQ(ax.v(2), 70.0);
  EXPECT_DOUBLE_EQ(ax.v(3), 20.0);
}

TEST(PlotPanel, IsEqualScaleAndWidensAboutTheCentre) {
  Page page(200, 100);
  Panel panel(page, 10, 20, 100, 50, 0, 10, 0, 10);
  EXPECT_DOUBLE_EQ(panel.scale(), 5.0);
  EXPECT_DOUBLE_EQ(panel.u(-5), 10.0);
  EXPECT_DOUBLE_EQ(panel.u(5), 60.0);
  EXPECT_DOUBLE_EQ(panel.u(15), 110.0);
  EXPECT_DOUBLE_EQ(panel.v(0), 70.0);
  EXPECT_DOUBLE_EQ(panel.v(10), 20.0);
  EXPECT_TRUE(panel.inside(-4.9, 5));   // in the widened part
  EXPECT_FALSE(panel.inside(-5.1, 5));  // left of it
  EXPECT_FALSE(panel.inside(5, 10.1));  // y was not widened
}

TEST(PlotPanel, AgreesWithEqualScaleAxes) {
  Page page(200, 100);
  Panel panel(page, 10, 20, 100, 50, -3, 7, 1, 2);
  Axes ax(page, 10, 20, 100, 50, -3, 7, 1, 2, true);
  EXPECT_DOUBLE_EQ(panel.scale(), 10.0);  // x limits: 100 px / 10 m
  for (double x : {-3.0, 0.0, 2.0, 7.0}) EXPECT_NEAR(panel.u(x), ax.u(x), 1e-9) << x;
  for (double y : {-1.0, 1.5, 4.0}) EXPECT_NEAR(panel.v(y), ax.v(y), 1e-9) << y;
  EXPECT_NEAR(panel.v(1.5), 45.0, 1e-9);  // centre of y in the middle of the rectangle
}

TEST(PlotColour, SeriesPaletteRepeatsAfterNine) {
  const Colour a = seriesColour(0), b = seriesColour(9), c = seriesColour(1);
  EXPECT_DOUBLE_EQ(a.r, 0.12);
  EXPECT_DOUBLE_EQ(a.g, 0.47);
  EXPECT_DOUBLE_EQ(a.b, 0.71);
  EXPECT_DOUBLE_EQ(a.a, 1.0);
  EXPECT_DOUBLE_EQ(b.r, a.r);
  EXPECT_DOUBLE_EQ(b.g, a.g);
  EXPECT_DOUBLE_EQ(b.b, a.b);
  EXPECT_NE(c.r, a.r);
}

TEST(PlotColour, RampInterpolatesItsStopsAndClamps) {
  const Colour lo = colourRamp(-1.0), first = colourRamp(0.0), last = colourRamp(2.0);
  EXPECT_DOUBLE_EQ(lo.r, 0.27);
  EXPECT_DOUBLE_EQ(first.b, 0.33);
  EXPECT_DOUBLE_EQ(last.r, 0.99);
  EXPECT_DOUBLE_EQ(last.g, 0.91);
  EXPECT_DOUBLE_EQ(last.b, 0.14);
  const Colour mid = colourRamp(0.125);  // half way between the first two stops
  EXPECT_NEAR(mid.r, 0.25, 1e-12);
  EXPECT_NEAR(mid.g, 0.16, 1e-12);
  EXPECT_NEAR(mid.b, 0.44, 1e-12);
  EXPECT_DOUBLE_EQ(mid.a, 1.0);
}

TEST(PlotPage, PaddedRangeOfKnownValues) {
  const auto [lo, hi] = paddedRange({1.0, 3.0, 2.0});  // span 2, 5 % margin
  EXPECT_DOUBLE_EQ(lo, 0.9);
  EXPECT_DOUBLE_EQ(hi, 3.1);
  const auto [lo2, hi2] = paddedRange({-2.0, 2.0}, 0.5);
  EXPECT_DOUBLE_EQ(lo2, -4.0);
  EXPECT_DOUBLE_EQ(hi2, 4.0);
  const auto [lo3, hi3] = paddedRange({5.0});  // never empty
  EXPECT_DOUBLE_EQ(lo3, 5.0 - 1e-6);
  EXPECT_DOUBLE_EQ(hi3, 5.0 + 1e-6);
  const auto [lo4, hi4] = paddedRange({});
  EXPECT_DOUBLE_EQ(lo4, 0.0);
  EXPECT_DOUBLE_EQ(hi4, 1.0);
}

/// A fresh folder under the system temp directory, removed with the object.
class TempFolder {
 public:
  TempFolder() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("vtr_plot_" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// The ARGB32 pixel (0xAARRGGBB) at column x, row y of an image surface.
std::uint32_t pixel(cairo_surface_t* s, int x, int y) {
  const unsigned char* row =
      cairo_image_surface_get_data(s) + y * cairo_image_surface_get_stride(s);
  return reinterpret_cast<const std::uint32_t*>(row)[x];
}

TEST(PlotPage, WritesAPngOfThePageSize) {
  TempFolder dir;
  const std::string file = (dir.path() / "page.png").string();
  {
    Page page(200, 100);
    Axes ax(page, 10, 20, 100, 50, 0, 10, 0, 10);
    ax.rect(2, 2, 4, 6, {1, 0, 0});  // pixels u 30..50, v 40..60
    page.writePng(file);
  }
  cairo_surface_t* png = cairo_image_surface_create_from_png(file.c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(png), 200);
  EXPECT_EQ(cairo_image_surface_get_height(png), 100);
  cairo_surface_flush(png);
  EXPECT_EQ(pixel(png, 2, 2), 0xFFFFFFFFu);    // white page
  EXPECT_EQ(pixel(png, 40, 50), 0xFFFF0000u);  // inside the red bar
  EXPECT_EQ(pixel(png, 55, 50), 0xFFFFFFFFu);  // right of it
  cairo_surface_destroy(png);
}

TEST(PlotPage, WritePngToAMissingFolderThrowsNamingTheFile) {
  TempFolder dir;
  const std::string file = (dir.path() / "no-such-folder" / "page.png").string();
  Page page(20, 10);
  try {
    page.writePng(file);
    FAIL() << "no exception for " << file;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(file));
}

}  // namespace
}  // namespace vtr::plot
