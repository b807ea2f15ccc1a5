#pragma once
// The ground of a world as a heightfield z = h(x, y), the sum of analytic
// features: Gaussian hills (or hollows), mesas (a flat top with linear ramps
// on each side: raised platforms, ramps, banked side slopes) and ditches, plus
// a little smooth roughness. Features are bucketed on a grid so evaluating h
// costs the same on a 100 m and a 10 km world.
#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "vtr/sim/mesh.hpp"

namespace vtr::sim {

using Vec2 = Eigen::Vector2d;

struct Hill {
  Vec2 centre = Vec2::Zero();
  double height = 1.0;  ///< metres; negative for a hollow
  double sigma = 3.0;   ///< metres; steepest slope is 0.607 height / sigma
};

/// A plateau: flat top `length` x `width` (along its local u, w axes, u at
/// `yaw` from world x), `height` above the surroundings, with linear ramps of
/// horizontal length front (+u), back (-u), left (+w), right (-w).
struct Mesa {
  Vec2 centre = Vec2::Zero();
  double yaw = 0.0;
  double length = 4.0;
  double width = 4.0;
  double height = 1.0;
  double ramp_front = 2.0;
  double ramp_back = 2.0;
  double ramp_left = 2.0;
  double ramp_right = 2.0;
};

/// A trench along a segment with a cosine cross-section.
struct Ditch {
  Vec2 from = Vec2::Zero();
  Vec2 to = Vec2::Zero();
  double depth = 0.3;
  double width = 1.0;
};

struct MaterialRegion {
  Material material = Material::kSoil;
  Vec2 min = Vec2::Zero();
  Vec2 max = Vec2::Zero();
};

struct TerrainConfig {
  double base_height = 0.0;
  double roughness = 0.03;  ///< metres of smooth bumps
  double roughness_wavelength = 1.5;
  std::uint64_t seed = 1;
  Material default_material = Material::kGrass;
  std::vector<Hill> hills;
  std::vector<Mesa> mesas;
  std::vector<Ditch> ditches;
  std::vector<MaterialRegion> materials;  ///< later regions win
};

class Terrain {
 public:
  explicit Terrain(TerrainConfig config);

  double height(double x, double y) const;
  /// Upward unit normal from central differences.
  geometry::Vec3 normal(double x, double y) const;
  Material material(double x, double y) const;
  const TerrainConfig& config() const { return config_; }

 private:
  struct Bucket {
    std::vector<int> hills, mesas, ditches, materials;
  };
  using Key = std::int64_t;
  Key keyOf(int ix, int iy) const;
  const Bucket* bucket(double x, double y) const;
  void index(const Vec2& lo, const Vec2& hi, int kind, int id);
  double roughness(double x, double y) const;

  TerrainConfig config_;
  std::unordered_map<Key, Bucket> buckets_;
};

}  // namespace vtr::sim
