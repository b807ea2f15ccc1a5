#pragma once
// Triangle meshes for the renderer: positions relative to a mesh origin (so
// vertices stay small in float even 10 km from the world origin), per-vertex
// normals, albedo, indoor flag (1 = lit by indoor lamps, not by the sun) and a
// material (a layer of the baked texture array, see texture_baker.hpp).
#include <cstdint>
#include <vector>

#include "vtr/geometry/se3.hpp"

namespace vtr::sim {

enum class Material : std::int32_t {
  kFlat = 0,  ///< plain white, for markers and tests
  kGravel,
  kSoil,
  kGrass,
  kConcrete,
  kWall,
  kAsphalt,
  kRock,
  kCount
};

struct Vertex {
  float x, y, z;
  float nx, ny, nz;
  float albedo;
  float indoor;
  std::int32_t material;
};

/// How a surface looks: which texture, how bright, indoor or outdoor light.
struct Surface {
  Material material = Material::kConcrete;
  double albedo = 1.0;
  bool indoor = false;
};

struct Mesh {
  geometry::Vec3 origin_w = geometry::Vec3::Zero();  ///< world position of local (0, 0, 0)
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  ///< triangles

  std::size_t triangleCount() const { return indices.size() / 3; }
  /// Adds a vertex given in world coordinates; returns its index.
  std::uint32_t addVertex(const geometry::Vec3& p_w, const geometry::Vec3& n_w, const Surface& s,
                          double albedo_scale = 1.0);
  void addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
  /// Bounding sphere (centre in world, radius) of all vertices.
  std::pair<geometry::Vec3, double> boundingSphere() const;
};

/// An oriented box: T_w_b places the box centre, `size` its full extents.
void appendBox(Mesh& mesh, const geometry::Transform& T_w_b, const geometry::Vec3& size,
               const Surface& surface);

/// A lumpy low-poly rock of about `radius`, resting with its centre at `centre_w`.
void appendRock(Mesh& mesh, const geometry::Vec3& centre_w, double radius, std::uint64_t seed,
                const Surface& surface);

/// A flat disc facing `normal_w`, albedo 1 at the centre falling linearly to 0
/// at `radius`: its intensity centroid in an image is the projected centre.
void appendMarkerDisc(Mesh& mesh, const geometry::Vec3& centre_w, const geometry::Vec3& normal_w,
                      double radius);

/// An axis-aligned rectangle z = const (or any plane through four corners),
/// split into `cells` x `cells` quads.
void appendQuad(Mesh& mesh, const geometry::Vec3& corner_w, const geometry::Vec3& edge_a,
                const geometry::Vec3& edge_b, int cells, const Surface& surface);

}  // namespace vtr::sim
