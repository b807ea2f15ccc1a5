// Shadows from the sun: a box on flat ground casts a shadow of the right length and
// darkness (and none with shadows off), sunlit ground has no acne, the rover's own
// shadow falls where the sun puts it, and the cached sun map changes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>

#include "vtr/sim/projection.hpp"
#include "vtr/sim/renderer.hpp"
#include "vtr/sim/shadow_view.hpp"
#include "vtr/sim/simulator.hpp"
#include "vtr/sim/stereo_camera.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::sim {
namespace {

using geometry::Transform;
using geometry::Vec3;

constexpr double kDeg = M_PI / 180.0;
constexpr double kHeight = 20.0;  // top-down camera height

Renderer& sharedRenderer() {
  static RendererConfig config = [] {
    RendererConfig c;
    c.texture_size = 256;
    c.shadow.height_range = 25.0;  // receivers down to the ground below the top-down camera
    return c;
  }();
  static Renderer renderer(config);
  return renderer;
}

Vec3 sunAt(double azimuth_deg, double elevation_deg) {
  const double a = azimuth_deg * kDeg, e = elevation_deg * kDeg;
  return {std::cos(a) * std::cos(e), std::sin(a) * std::cos(e), std::sin(e)};
}

Lighting sunLight(double azimuth_deg, double elevation_deg) {
  Lighting l;
  l.sun_direction_w = sunAt(azimuth_deg, elevation_deg);
  l.sun = 0.6;
  l.ambient = 0.35;
  l.exposure = 1.0;
  l.sky = 0.0;
  return l;
}

FrameEffects noNoise() {
  FrameEffects e;
  e.noise_sigma = 0.0;
  return e;
}

// Camera 20 m above (x, y) looking straight down: image u along world +x, v along -y.
Transform topDown(double x, double y) {
  Transform T_w_c = Transform::Identity();
  T_w_c.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  T_w_c.translation() = Vec3(x, y, kHeight);
  return T_w_c;
}

// Flat white ground with a box of `height` (1 x 1 m footprint) centred on the origin.
Mesh groundWithBox(double height) {
  Mesh mesh;
  const Surface flat{Material::kFlat, 1.0, false};
  appendQuad(mesh, Vec3(-30, -30, 0), Vec3(60, 0, 0), Vec3(0, 60, 0), 30, flat);
  if (height > 0)
    appendBox(mesh, Transform(Eigen::Translation3d(0, 0, 0.5 * height)), Vec3(1, 1, height),
              {Material::kFlat, 0.5, false});
  return mesh;
}

void save(const cv::Mat& image, const std::string& name) {
  if (const char* dir = std::getenv("VTR_SIM_TEST_OUT"))
    cv::imwrite(std::string(dir) + "/" + name, image);
}

// Gray level at ground point (x, y) in an image from topDown(cx, cy).
double grayAt(const cv::Mat& image, const camera::StereoRig& rig, double cx, double cy, double x,
              double y) {
  const int u = static_cast<int>(std::lround(rig.cx + rig.fx * (x - cx) / kHeight));
  const int v = static_cast<int>(std::lround(rig.cy - rig.fy * (y - cy) / kHeight));
  return image.at<std::uint8_t>(v, u);
}

// Mean gray over the ground rectangle [x0, x1] x [y0, y1] (0.05 m steps).
double meanOver(const cv::Mat& image, const camera::StereoRig& rig, double cx, double cy, double x0,
                double x1, double y0, double y1) {
  double sum = 0.0;
  int n = 0;
  for (double x = x0; x <= x1 + 1e-9; x += 0.05) {
    for (double y = y0; y <= y1 + 1e-9; y += 0.05) {
      sum += grayAt(image, rig, cx, cy, x, y);
      ++n;
    }
  }
  return sum / n;
}

// Where the shadow behind the box (along -x, the sun at azimuth 0) ends: the first
// ground point past the box whose gray is halfway between shadow and sunlight.
double shadowEnd(const cv::Mat& image, const camera::StereoRig& rig, double cx, double shadow,
                 double lit) {
  const double half = 0.5 * (shadow + lit);
  for (double x = -0.6; x > -14.0; x -= 0.01) {
    if (grayAt(image, rig, cx, 0.0, x, 0.0) >= half) return x;
  }
  return -14.0;
}

struct BoxShadow {
  double shadow_gray, lit_gray, end_x, lit_stddev;
  cv::Mat image;
};

BoxShadow renderBoxShadow(double elevation_deg, double box_height, bool shadows) {
  Renderer& renderer = sharedRenderer();
  const camera::StereoRig rig = defaultSimRig();
  const auto handle = renderer.upload(groundWithBox(box_height));
  Lighting light = sunLight(0.0, elevation_deg);
  light.shadows = shadows;
  const double cx = -4.0;  // the shadow falls towards -x
  BoxShadow r;
  r.image = renderer.render(rig, topDown(cx, 0.0), light, noNoise());
  renderer.release(handle);
  const double length = box_height / std::tan(elevation_deg * kDeg);
  r.shadow_gray = meanOver(r.image, rig, cx, 0.0, -0.5 - 0.7 * length, -0.5 - 0.3 * length, -0.2,
                           0.2);  // the middle of the shadow
  r.lit_gray = meanOver(r.image, rig, cx, 0.0, -0.5 - 0.7 * length, -0.5 - 0.3 * length, 2.0, 2.4);
  r.end_x = shadowEnd(r.image, rig, cx, r.shadow_gray, r.lit_gray);
  // Acne shows as speckle on sunlit ground: its spread over a 6 x 6 m lit patch.
  double sum = 0, sum2 = 0;
  int n = 0;
  for (double x = -9.0; x <= -3.0; x += 0.1) {
    for (double y = 2.0; y <= 8.0; y += 0.1) {
      const double g = grayAt(r.image, rig, cx, 0.0, x, y);
      sum += g;
      sum2 += g * g;
      ++n;
    }
  }
  r.lit_stddev = std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
  return r;
}

TEST(Shadows, ABoxCastsAShadowOfHeightOverTanElevation) {
  for (const double elevation : {45.0, 30.0, 15.0}) {
    const double height = 1.5;
    const BoxShadow on = renderBoxShadow(elevation, height, true);
    save(on.image, "shadow_box_el" + std::to_string(int(elevation)) + ".png");
    // Lit: ambient + sun sin(el); shadowed: ambient alone (255 * 0.35 = 89).
    const double lit = 255.0 * (0.35 + 0.6 * std::sin(elevation * kDeg));
    EXPECT_NEAR(on.lit_gray, lit, 2.0) << elevation;
    EXPECT_NEAR(on.shadow_gray, 255.0 * 0.35, 2.0) << elevation;
    const double sun_term = 255.0 * 0.6 * std::sin(elevation * kDeg);
    EXPECT_GT(on.lit_gray - on.shadow_gray, 0.95 * sun_term) << elevation;
    const double length = height / std::tan(elevation * kDeg);
    std::printf(
        "sun at %.0f deg: shadow %.2f m long (h / tan(el) = %.2f m), gray %.1f in it, "
        "%.1f in the sun\n",
        elevation, -0.5 - on.end_x, length, on.shadow_gray, on.lit_gray);
    EXPECT_NEAR(-0.5 - on.end_x, length, 0.15) << elevation;  // from the box's back face
    EXPECT_LT(on.lit_stddev, 1.0) << elevation;               // no acne on sunlit ground
    const BoxShadow off = renderBoxShadow(elevation, height, false);
    EXPECT_NEAR(off.shadow_gray, off.lit_gray, 1.0) << elevation;
    EXPECT_NEAR(off.shadow_gray, lit, 2.0) << elevation;
  }
}

TEST(Shadows, NoAcneOnFlatGroundUnderALowSun) {
  for (const double elevation : {8.0, 4.0}) {
    const BoxShadow lit = renderBoxShadow(elevation, 0.0, true);
    save(lit.image, "shadow_ground_el" + std::to_string(int(elevation)) + ".png");
    EXPECT_NEAR(lit.lit_gray, 255.0 * (0.35 + 0.6 * std::sin(elevation * kDeg)), 2.0);
    EXPECT_NEAR(lit.shadow_gray, lit.lit_gray, 1.0);
    EXPECT_LT(lit.lit_stddev, 1.0);
  }
}

// The rover's camera view ahead over flat ground, the sun low behind (azimuth 180 deg,
// the rover facing +x) or in front.
struct RoverView {
  double behind_gray, beside_gray;
  cv::Mat image;
};

RoverView renderRoverView(double sun_azimuth_deg, bool rover) {
  Renderer& renderer = sharedRenderer();
  const camera::StereoRig rig = defaultSimRig();
  const auto handle = renderer.upload(groundWithBox(0.0));
  const Transform T_w_v = Transform::Identity();
  const Transform T_v_c = cameraMount(1.0, 0.3, 12.0 * kDeg);
  FrameEffects effects = noNoise();
  if (rover) effects.T_w_v = T_w_v;
  RoverView r;
  const Transform T_w_c = T_w_v * T_v_c;
  r.image = renderer.render(rig, T_w_c, sunLight(sun_azimuth_deg, 15.0), effects);
  renderer.release(handle);
  // Mean gray of the ground points of a rectangle ahead, seen by the camera.
  auto mean = [&](double y0, double y1) {
    double sum = 0;
    int n = 0;
    for (double x = 1.7; x <= 2.5; x += 0.05) {
      for (double y = y0; y <= y1 + 1e-9; y += 0.05) {
        const camera::StereoObservation o = camera::project(rig, T_w_c.inverse() * Vec3(x, y, 0));
        sum += r.image.at<std::uint8_t>(int(std::lround(o.v)), int(std::lround(o.u)));
        ++n;
      }
    }
    return sum / n;
  };
  r.behind_gray = mean(-0.2, 0.2);  // straight ahead: the body's shadow for a sun behind
  r.beside_gray = mean(1.0, 1.4);
  return r;
}

TEST(Shadows, TheRoverCastsItsOwnShadowAheadUnderALowSunBehind) {
  const RoverView behind = renderRoverView(180.0, true);
  save(behind.image, "shadow_rover_sun_behind.png");
  const double sun_term = 255.0 * 0.6 * std::sin(15.0 * kDeg);  // 39.6 gray levels
  std::printf("rover's shadow: gray %.1f ahead, %.1f beside\n", behind.behind_gray,
              behind.beside_gray);
  EXPECT_GT(behind.beside_gray - behind.behind_gray, 0.9 * sun_term);
  const RoverView no_rover = renderRoverView(180.0, false);
  EXPECT_NEAR(no_rover.beside_gray, no_rover.behind_gray, 1.0);
  const RoverView in_front = renderRoverView(0.0, true);  // its shadow falls behind, unseen
  EXPECT_NEAR(in_front.beside_gray, in_front.behind_gray, 1.0);
}

// The sun's map is kept between frames; a frame renders the same whatever came before.
TEST(Shadows, TheCachedSunMapGivesTheSameImagesAndIsRedrawnRarely) {
  Renderer& renderer = sharedRenderer();
  const camera::StereoRig rig = defaultSimRig();
  const auto handle = renderer.upload(groundWithBox(1.5));
  const Lighting light = sunLight(20.0, 25.0);
  FrameEffects effects = noNoise();
  const Transform T_w_v(Eigen::Translation3d(-3.0, 0.5, 0.0));
  effects.T_w_v = T_w_v;
  const Transform T_w_c = T_w_v * cameraMount(1.0, 0.3, 12.0 * kDeg);
  const cv::Mat first = renderer.render(rig, T_w_c, light, effects);
  const std::size_t draws = renderer.shadowMapDraws();
  for (int i = 1; i <= 10; ++i) {  // drive 0.5 m and come back
    Transform T = T_w_v;
    T.translation().x() += 0.05 * i;
    effects.T_w_v = T;
    renderer.render(rig, T * cameraMount(1.0, 0.3, 12.0 * kDeg), light, effects);
  }
  EXPECT_LE(renderer.shadowMapDraws() - draws, 1u);
  effects.T_w_v = T_w_v;
  const cv::Mat again = renderer.render(rig, T_w_c, light, effects);
  EXPECT_EQ(cv::norm(first, again, cv::NORM_INF), 0.0);
  // Another level of detail of the same mesh keeps the map; a new mesh redraws it.
  const std::size_t before = renderer.shadowMapDraws();
  renderer.replace(handle, groundWithBox(1.5));
  renderer.render(rig, T_w_c, light, effects);
  EXPECT_EQ(renderer.shadowMapDraws(), before);
  const auto extra = renderer.upload(groundWithBox(0.5));
  renderer.render(rig, T_w_c, light, effects);
  EXPECT_EQ(renderer.shadowMapDraws(), before + 1);
  renderer.release(extra);
  renderer.release(handle);
}

TEST(Shadows, TheSunBoxIsSnappedToWholeTexelsAndCoversTheGroundAhead) {
  const ShadowConfig config;
  const Vec3 sun = sunAt(35.0, 20.0);
  const Transform T_w_c =
      Transform(Eigen::Translation3d(1234.56, -789.1, 3.0)) * cameraMount(1.0, 0.3, 12.0 * kDeg);
  const std::optional<LightView> view = lightView(sun, T_w_c, config);
  ASSERT_TRUE(view);
  const Vec3 q = view->R_l_w * view->origin_w;
  const double texel_u = 2.0 * view->half_u / view->size;
  const double texel_v = 2.0 * view->half_v / view->size;
  EXPECT_NEAR(q.x() / texel_u, std::round(q.x() / texel_u), 1e-6);
  EXPECT_NEAR(q.y() / texel_v, std::round(q.y() / texel_v), 1e-6);
  EXPECT_NEAR(view->half_v,
              config.radius * std::sin(20 * kDeg) + config.height_range * std::cos(20 * kDeg),
              1e-9);
  // Ground within 25 m ahead of the camera is inside the box.
  for (double d : {0.0, 10.0, 25.0}) {
    for (double side : {-10.0, 10.0}) {
      const Vec3 p_c(side, 1.0, d);  // camera frame: ahead and to the sides
      const Vec3 s = view->textureFromWorld().topLeftCorner<3, 3>() * (T_w_c * p_c) +
                     view->textureFromWorld().topRightCorner<3, 1>();
      EXPECT_GT(s.x(), 0.0);
      EXPECT_LT(s.x(), 1.0);
      EXPECT_GT(s.y(), 0.0);
      EXPECT_LT(s.y(), 1.0);
    }
  }
  // A 0.3 m move keeps the box (or moves it by one snap step); 5 m moves it.
  const Transform moved = Transform(Eigen::Translation3d(0.3, 0, 0)) * T_w_c;
  EXPECT_LE((lightView(sun, moved, config)->origin_w - view->origin_w).norm(), 2.0 * 1.5);
  const Transform far = Transform(Eigen::Translation3d(5.0, 0, 0)) * T_w_c;
  EXPECT_GT((lightView(sun, far, config)->origin_w - view->origin_w).norm(), 2.0);
  EXPECT_FALSE(lightView(sunAt(0.0, 0.5), T_w_c, config));  // sun on the horizon
}

// Indoors the lamps light the scene: shadows change nothing there (paper-route's start,
// under the hall's roof).
TEST(Shadows, IndoorsNothingChanges) {
  auto render = [](bool shadows) {
    WorldSpec spec = loadWorld("paper-route");
    spec.lighting.shadows = shadows;
    SimulatorConfig config;
    config.renderer.texture_size = 256;
    config.camera.noise_sigma = 0.0;
    Simulator sim(spec, config);
    sim.placeAtStart({6.0, 0.0, 0.0});
    return sim.render().pair.left;
  };
  const cv::Mat on = render(true);
  save(on, "shadow_indoors.png");
  EXPECT_EQ(cv::norm(on, render(false), cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace vtr::sim
