#pragma once
// The sun's depth map sampled by the scene shader (shadow mapping): every uploaded mesh
// touching the light box (terrain, objects, walls and roofs) is drawn into it, depth only,
// with a slope-scaled polygon offset against shadow acne. The map is kept between frames
// and redrawn only when the light box moves (a snap step, see shadow_view.hpp) or the set
// of meshes in it changes (an upload or release; Renderer::replace keeps it), so most
// frames cost only the lookups. The rover's own shadow is not in the map: it moves every
// frame, and the scene shader traces it against the rover's boxes (RoverShape).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "vtr/sim/gpu_mesh.hpp"
#include "vtr/sim/shadow_view.hpp"

namespace vtr::sim {

/// A mesh that casts into the map; `id` tells apart meshes uploaded at different times.
struct ShadowCaster {
  std::uint64_t id = 0;
  const GpuMesh* mesh = nullptr;
};

class ShadowMap {
 public:
  /// Creates the depth texture, its framebuffer and the depth program.
  explicit ShadowMap(const ShadowConfig& config);
  ~ShadowMap();
  ShadowMap(const ShadowMap&) = delete;
  ShadowMap& operator=(const ShadowMap&) = delete;

  /// Redraws the map if the view or the casters changed since the last draw; changes
  /// the framebuffer, program and viewport bindings when it does.
  void update(const LightView& view, const std::vector<ShadowCaster>& casters);
  /// The depth texture to sample (GL_TEXTURE_2D, compare mode on, border = lit).
  std::uint32_t texture() const;
  /// How often the casters were drawn.
  std::size_t draws() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtr::sim
