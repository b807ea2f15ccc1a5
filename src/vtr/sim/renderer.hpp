#pragma once
// Headless rasteriser of the simulated world: meshes are uploaded once (and
// released when streamed out), then each call renders one grayscale pinhole
// image (CV_8UC1) of everything in view from a camera pose T_w_c, using the
// exact pinhole projection of projection.hpp. Meshes whose bounding sphere is
// behind the camera, outside the view frustum or beyond `far` are culled.
// The sun casts shadows (shadow mapping, shadow_map.hpp): every uploaded mesh
// casts, and so does the rover at FrameEffects::T_w_v, which the camera never
// sees. The same meshes, pose, lighting and seed give the same image (a mesh
// `replace`d by another level of detail casts as before until the sun's map is
// next redrawn).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "vtr/camera/stereo_pair.hpp"
#include "vtr/camera/stereo_rig.hpp"
#include "vtr/geometry/se3.hpp"
#include "vtr/sim/mesh.hpp"
#include "vtr/sim/shadow_view.hpp"

namespace vtr::sim {

struct Lighting {
  geometry::Vec3 sun_direction_w{0.35, 0.25, 0.9};  ///< towards the sun (normalised on use)
  double sun = 0.55;                                ///< direct sunlight on a surface facing the sun
  double ambient = 0.45;                            ///< outdoor sky light
  double indoor = 0.6;                              ///< lamp light in indoor zones
  double exposure = 1.15;                           ///< camera gain
  double sky = 0.85;                                ///< brightness of the background
  bool shadows = true;  ///< the sun's light is blocked by what stands between it and a surface
};

/// Texture offset applied inside an axis-aligned world rectangle (gravel
/// raked or shifted between passes).
struct TextureShift {
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;
  double dx = 0, dy = 0;
};

/// Most texture shifts a frame can have (uniform arrays of the scene shader).
inline constexpr std::size_t kMaxTextureShifts = 64;

struct FrameEffects {
  double noise_sigma = 1.0;  ///< sensor noise, gray levels
  std::uint32_t noise_seed = 0;
  std::vector<TextureShift> texture_shifts;  ///< at most kMaxTextureShifts
  /// Rover pose: the rover (RendererConfig::shadow.rover) casts its shadow from here;
  /// none: no rover in the scene.
  std::optional<geometry::Transform> T_w_v;
};

struct RendererConfig {
  int width = 640;
  int height = 480;
  double near = 0.05;       ///< metres
  double far = 70.0;        ///< metres; also the culling distance
  int texture_size = 2048;  ///< texels per material texture side
  std::uint64_t texture_seed = 7;
  double fine_scale = 8.0;     ///< metres covered by one fine texture period
  double coarse_scale = 29.3;  ///< metres covered by one coarse period
  ShadowConfig shadow;         ///< map_size 0: no shadows whatever Lighting::shadows says
};

class Renderer {
 public:
  using MeshHandle = std::uint64_t;

  /// Creates the EGL context, shaders, textures and framebuffer; throws
  /// std::runtime_error when headless OpenGL is unavailable.
  explicit Renderer(const RendererConfig& config = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  MeshHandle upload(const Mesh& mesh);
  void release(MeshHandle handle);
  /// New geometry for a mesh, keeping its handle: the same surface at another level of
  /// detail. The sun's depth map is not redrawn for it (it is when the sun's box moves or
  /// a mesh is uploaded or released): levels of detail differ by centimetres, inside the
  /// shadow bias, and they change every few frames.
  void replace(MeshHandle handle, const Mesh& mesh);
  std::size_t meshCount() const;

  /// Renders one image; rig.width/height must equal the configured size.
  cv::Mat render(const camera::StereoRig& rig, const geometry::Transform& T_w_c,
                 const Lighting& lighting, const FrameEffects& effects);

  /// Renders the left camera at T_w_c and the right one `baseline` along its
  /// +x in one pass (side by side in one framebuffer; faster than two calls).
  /// The right image's noise uses effects.noise_seed + 1.
  camera::StereoPair renderStereo(const camera::StereoRig& rig, const geometry::Transform& T_w_c,
                                  const Lighting& lighting, const FrameEffects& effects);

  /// Triangles submitted by the last render (after culling).
  std::size_t lastTriangleCount() const;
  /// How often the shadow casters were drawn into the sun's depth map (it is kept while
  /// the sun's view box and the meshes in it stay the same).
  std::size_t shadowMapDraws() const;
  const RendererConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtr::sim
