#pragma once
// Streams a world into the renderer around the camera, so memory and draw
// cost do not grow with the world's size: terrain is cut into square tiles
// meshed at a level of detail chosen by distance (fine near the camera,
// coarse far away, with skirts hiding cracks between levels), and objects are
// grouped into chunks; tiles and chunks beyond `load_radius` are released.
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "vtr/sim/renderer.hpp"
#include "vtr/sim/world.hpp"

namespace vtr::sim {

struct StreamerConfig {
  double tile_size = 8.0;     ///< metres
  double load_radius = 60.0;  ///< metres from the camera to a tile centre
  double fine_radius = 10.0;  ///< fine level of detail inside this
  double mid_radius = 24.0;
  double fine_spacing = 0.25;  ///< terrain grid spacing per level, metres
  double mid_spacing = 0.5;
  double coarse_spacing = 1.0;  ///< (8 m tiles: 2048, 512, 128 triangles)
  double chunk_size = 16.0;     ///< metres, objects are grouped by these cells
};

/// Terrain mesh of the square [x0, x0 + size] x [y0, y0 + size].
Mesh buildTerrainTile(const World& world, double x0, double y0, double size, double spacing);

/// Mesh of the given objects (boxes and rocks) standing on the terrain.
Mesh buildObjectMesh(const World& world, const std::vector<const Object*>& objects);

class SceneStreamer {
 public:
  SceneStreamer(const World& world, Renderer& renderer, StreamerConfig config = {});
  ~SceneStreamer();
  SceneStreamer(const SceneStreamer&) = delete;
  SceneStreamer& operator=(const SceneStreamer&) = delete;

  /// Loads what is near `p_w` and releases what is far.
  void update(const geometry::Vec3& p_w);
  std::size_t loadedTiles() const { return tiles_.size(); }
  std::size_t loadedChunks() const;

 private:
  struct LoadedTile {
    int lod = 0;
    Renderer::MeshHandle handle = 0;
  };
  struct Chunk {
    Vec2 lo, hi;
    std::vector<const Object*> objects;
    std::optional<Renderer::MeshHandle> handle;
  };
  int levelFor(double distance) const;
  void updateTerrain(const geometry::Vec3& p_w);
  void updateChunks(const geometry::Vec3& p_w);

  const World& world_;
  Renderer& renderer_;
  StreamerConfig config_;
  std::map<std::pair<int, int>, LoadedTile> tiles_;
  std::vector<Chunk> chunks_;
};

}  // namespace vtr::sim
