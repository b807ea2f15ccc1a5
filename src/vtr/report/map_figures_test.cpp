// Unit tests of the map figures (Fig. 4 and Fig. 5): a hand-built submap is drawn at the
// page size and bad input throws a clear error.
#include "vtr/report/map_figures.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "vtr/io/test_folder.hpp"

namespace vtr::report {
namespace {

namespace fs = std::filesystem;
using geometry::Transform;
using geometry::Vec3;

/// A 4 m straight submap starting at `x0` of o, ground 1.5 m below the vehicle path, with
/// landmarks on the ground (near the path, weighted) and on a far wall (unweighted).
map::Submap straightSubmap(std::int64_t id, double x0) {
  map::Submap s;
  s.id = map::SubmapId{id};
  s.T_o_m.translation() = Vec3(x0, 0.0, 0.0);
  for (int k = 0; k < 5; ++k) {
    map::ReferencePose pose;
    pose.T_p_v.translation() = Vec3(k, 0.0, 0.0);
    pose.frame_index = k;
    s.reference.push_back(pose);
  }
  s.path_length_m = 4.0;
  s.plane.b = 1.5;  // z = -1.5 in m
  s.plane.weighted_landmarks = 20;
  s.landmarks_m.resize(3, 30);
  for (int j = 0; j < 20; ++j) s.landmarks_m.col(j) << 0.2f * j, 0.5f, -1.5f;
  for (int j = 20; j < 30; ++j) s.landmarks_m.col(j) << 2.0f, 12.0f, 0.1f * j - 2.0f;
  return s;
}

std::pair<int, int> pngSize(const fs::path& file) {
  cairo_surface_t* png = cairo_image_surface_create_from_png(file.c_str());
  std::pair<int, int> size{-1, -1};
  if (cairo_surface_status(png) == CAIRO_STATUS_SUCCESS)
    size = {cairo_image_surface_get_width(png), cairo_image_surface_get_height(png)};
  cairo_surface_destroy(png);
  return size;
}

template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(MapFigures, SubmapFigureIsAPageOf1400x1000) {
  const io::testing::TestFolder dir("map_figures");
  drawSubmapFigure(straightSubmap(3, 0.0), {}, {}, dir.path() / "fig4.png");
  EXPECT_EQ(pngSize(dir.path() / "fig4.png"), std::make_pair(1400, 1000));
}

TEST(MapFigures, RunFigureIsAPageOf1400x1000) {
  const io::testing::TestFolder dir("map_figures");
  drawSubmapRunFigure({straightSubmap(0, 0.0), straightSubmap(1, 2.0), straightSubmap(2, 4.0)},
                      dir.path() / "fig5.png");
  EXPECT_EQ(pngSize(dir.path() / "fig5.png"), std::make_pair(1400, 1000));
}

TEST(MapFigures, BadInputThrowsAClearError) {
  const io::testing::TestFolder dir("map_figures");
  map::Submap empty = straightSubmap(0, 0.0);
  empty.reference.clear();
  EXPECT_EQ(errorOf([&] { drawSubmapFigure(empty, {}, {}, dir.path() / "a.png"); }),
            "submap has no reference poses");
  EXPECT_EQ(errorOf([&] { drawSubmapRunFigure({}, dir.path() / "b.png"); }), "no submaps to draw");
  const fs::path missing = dir.path() / "no-such-folder" / "c.png";
  EXPECT_EQ(errorOf([&] { drawSubmapFigure(straightSubmap(0, 0.0), {}, {}, missing); }),
            "cannot write figure " + missing.string());
}

}  // namespace
}  // namespace vtr::report
