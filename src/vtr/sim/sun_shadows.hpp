#pragma once
// The renderer's shadows for one frame: the sun's view box for the camera, the sun's depth
// map brought up to date (shadow_map.hpp), and whether the rover's own shadow can be seen
// by the cameras; it picks the scene program variant (no shadow code, the sun's map, the
// map and the rover's boxes), so a frame pays only for the shadows it can show, and sets
// that program's shadow uniforms.
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/geometry/se3.hpp"
#include "vtr/sim/gpu_mesh.hpp"
#include "vtr/sim/shadow_map.hpp"
#include "vtr/sim/shadow_view.hpp"

namespace vtr::sim {

enum class ShadowProgram { kNone = 0, kSun = 1, kSunAndRover = 2 };

struct ShadowFrameInput {
  geometry::Vec3 sun_w = geometry::Vec3::UnitZ();  ///< towards the sun
  bool shadows = true;                             ///< Lighting::shadows and sun > 0
  std::optional<geometry::Transform> T_w_v;        ///< the rover, if it casts
  const camera::StereoRig* rig = nullptr;
  std::vector<geometry::Transform> T_w_cs;  ///< the cameras of the frame; [0] places the box
  double far = 70.0;                        ///< camera culling distance
};

class SunShadows {
 public:
  /// Creates the sun's map unless config.map_size is 0 (then no frame has shadows).
  explicit SunShadows(const ShadowConfig& config);
  ~SunShadows();

  /// Prepares the frame and returns the program variant to draw it with. Draws the map
  /// when it is out of date (changes framebuffer, program and viewport bindings).
  ShadowProgram prepare(const ShadowFrameInput& in, const std::map<std::uint64_t, GpuMesh>& meshes);
  /// Frame uniforms of the bound scene program (the map on texture unit 1).
  void setFrameUniforms(std::uint32_t program) const;
  /// Per-mesh matrices: u_shadow_from_model and u_rover_from_model (locations, -1: none).
  void setMeshUniforms(std::int32_t loc_shadow, std::int32_t loc_rover,
                       const geometry::Transform& T_w_m) const;
  std::size_t mapDraws() const;

 private:
  bool roverShadowSeen(const ShadowFrameInput& in) const;

  ShadowConfig config_;
  std::unique_ptr<ShadowMap> map_;
  std::optional<LightView> light_;            // this frame's, when it has shadows
  std::optional<geometry::Transform> T_v_w_;  // this frame's rover, when its shadow is seen
  Eigen::Matrix4d texture_from_world_ = Eigen::Matrix4d::Identity();
};

}  // namespace vtr::sim
