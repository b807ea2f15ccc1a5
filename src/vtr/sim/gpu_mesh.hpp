#pragma once
// A mesh uploaded to OpenGL (vertex array, vertex and index buffers), with its
// bounding sphere for culling; shared by the scene and the shadow passes.
#include <cstdint>

#include "vtr/geometry/se3.hpp"
#include "vtr/sim/mesh.hpp"

namespace vtr::sim {

struct GpuMesh {
  std::uint32_t vao = 0;
  std::uint32_t vbo = 0;
  std::uint32_t ibo = 0;
  std::int32_t index_count = 0;
  geometry::Vec3 origin_w = geometry::Vec3::Zero();
  geometry::Vec3 centre_w = geometry::Vec3::Zero();
  double radius = 0.0;
  bool outdoor = false;  ///< some vertex is lit by the sun (not only by indoor lamps)

  /// Pose of the mesh's local frame: its origin, world-aligned.
  geometry::Transform T_w_m() const;
};

/// Uploads the mesh (attributes 0-4: position, normal, albedo, indoor, material).
GpuMesh uploadMesh(const Mesh& mesh);
void destroyMesh(GpuMesh& mesh);
/// Draws all its triangles (binds and unbinds its vertex array).
void drawMesh(const GpuMesh& mesh);

}  // namespace vtr::sim
