#include "vtr/sim/scene_streamer.hpp"

#include <cmath>
#include <set>

#include "vtr/geometry/rotations.hpp"

namespace vtr::sim {

using geometry::Vec3;

namespace {

// Vertical strips below the tile's border so level-of-detail seams never show sky.
void addSkirts(Mesh& mesh, int n, double depth) {
  const auto row = static_cast<std::uint32_t>(n + 1);
  auto skirt = [&](std::uint32_t a, std::uint32_t b) {
    const Vertex va = mesh.vertices[a];
    const Vertex vb = mesh.vertices[b];
    Vertex da = va;
    Vertex db = vb;
    da.z -= static_cast<float>(depth);
    db.z -= static_cast<float>(depth);
    const auto ia = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.push_back(da);
    mesh.vertices.push_back(db);
    mesh.addTriangle(a, b, ia + 1);
    mesh.addTriangle(a, ia + 1, ia);
  };
  for (int i = 0; i < n; ++i) {
    skirt(i, i + 1);                        // y = y0 edge
    skirt(n * row + i, n * row + i + 1);    // y = y0 + size edge
    skirt(i * row, (i + 1) * row);          // x = x0 edge
    skirt(i * row + n, (i + 1) * row + n);  // x = x0 + size edge
  }
}

}  // namespace

Mesh buildTerrainTile(const World& world, double x0, double y0, double size, double spacing) {
  const int n = std::max(1, static_cast<int>(std::lround(size / spacing)));
  const double step = size / n;
  Mesh mesh;
  mesh.origin_w = Vec3(x0, y0, 0.0);
  mesh.vertices.reserve((n + 1) * (n + 1) + 8 * n);
  const Terrain& terrain = world.terrain();
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double x = x0 + i * step;
      const double y = y0 + j * step;
      const Surface s{terrain.material(x, y), 1.0, world.indoor(x, y)};
      mesh.addVertex(Vec3(x, y, terrain.height(x, y)), terrain.normal(x, y), s);
    }
  }
  const auto row = static_cast<std::uint32_t>(n + 1);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = j * row + i;
      mesh.addTriangle(a, a + 1, a + row + 1);
      mesh.addTriangle(a, a + row + 1, a + row);
    }
  }
  addSkirts(mesh, n, 0.5 * step + 0.1);
  return mesh;
}

Mesh buildObjectMesh(const World& world, const std::vector<const Object*>& objects) {
  Mesh mesh;
  if (!objects.empty()) mesh.origin_w = Vec3(objects[0]->centre.x(), objects[0]->centre.y(), 0);
  for (const Object* o : objects) {
    const double ground =
        o->on_ground ? world.groundHeight(o->centre.x(), o->centre.y()) : o->base_z;
    if (o->kind == Object::Kind::kRock) {
      const double r = o->size.x();
      const auto seed = static_cast<std::uint64_t>(std::llround(o->centre.x() * 1000.0) * 7919 +
                                                   std::llround(o->centre.y() * 1000.0));
      appendRock(mesh, Vec3(o->centre.x(), o->centre.y(), ground + 0.3 * r), r, seed, o->surface);
      continue;
    }
    geometry::Transform T_w_b = geometry::Transform::Identity();
    T_w_b.linear() = geometry::fromYawPitchRoll({o->yaw, 0.0, 0.0});
    T_w_b.translation() = Vec3(o->centre.x(), o->centre.y(), ground + 0.5 * o->size.z());
    appendBox(mesh, T_w_b, o->size, o->surface);
  }
  return mesh;
}

SceneStreamer::SceneStreamer(const World& world, Renderer& renderer, StreamerConfig config)
    : world_(world), renderer_(renderer), config_(config) {
  std::map<std::pair<int, int>, std::size_t> index;
  for (const Object& o : world_.allObjects()) {
    const std::pair<int, int> key{static_cast<int>(std::floor(o.centre.x() / config_.chunk_size)),
                                  static_cast<int>(std::floor(o.centre.y() / config_.chunk_size))};
    auto [it, fresh] = index.emplace(key, chunks_.size());
    if (fresh) chunks_.push_back({Vec2::Constant(1e30), Vec2::Constant(-1e30), {}, std::nullopt});
    Chunk& c = chunks_[it->second];
    const double reach = 0.5 * std::hypot(o.size.x(), o.size.y()) + o.size.x();
    c.lo = c.lo.cwiseMin(o.centre - Vec2::Constant(reach));
    c.hi = c.hi.cwiseMax(o.centre + Vec2::Constant(reach));
    c.objects.push_back(&o);
  }
}

SceneStreamer::~SceneStreamer() {
  for (auto& [key, tile] : tiles_) renderer_.release(tile.handle);
  for (Chunk& c : chunks_) {
    if (c.handle) renderer_.release(*c.handle);
  }
}

std::size_t SceneStreamer::loadedChunks() const {
  std::size_t n = 0;
  for (const Chunk& c : chunks_) n += c.handle.has_value() ? 1 : 0;
  return n;
}

int SceneStreamer::levelFor(double distance) const {
  if (distance < config_.fine_radius) return 0;
  if (distance < config_.mid_radius) return 1;
  return 2;
}

void SceneStreamer::update(const Vec3& p_w) {
  updateTerrain(p_w);
  updateChunks(p_w);
}

void SceneStreamer::updateTerrain(const Vec3& p_w) {
  const double t = config_.tile_size;
  const double r = config_.load_radius;
  std::set<std::pair<int, int>> wanted;
  for (int ix = int(std::floor((p_w.x() - r) / t)); ix <= int(std::floor((p_w.x() + r) / t));
       ++ix) {
    for (int iy = int(std::floor((p_w.y() - r) / t)); iy <= int(std::floor((p_w.y() + r) / t));
         ++iy) {
      const double d = std::hypot((ix + 0.5) * t - p_w.x(), (iy + 0.5) * t - p_w.y());
      if (d > r) continue;
      wanted.insert({ix, iy});
      const int lod = levelFor(std::max(0.0, d - 0.5 * t));
      auto it = tiles_.find({ix, iy});
      if (it != tiles_.end() && it->second.lod == lod) continue;
      const double spacing = lod == 0   ? config_.fine_spacing
                             : lod == 1 ? config_.mid_spacing
                                        : config_.coarse_spacing;
      const Mesh mesh = buildTerrainTile(world_, ix * t, iy * t, t, spacing);
      if (it != tiles_.end()) {
        renderer_.replace(it->second.handle, mesh);  // another level of detail
        it->second.lod = lod;
      } else {
        tiles_[{ix, iy}] = {lod, renderer_.upload(mesh)};
      }
    }
  }
  for (auto it = tiles_.begin(); it != tiles_.end();) {
    if (wanted.count(it->first) != 0) {
      ++it;
      continue;
    }
    renderer_.release(it->second.handle);
    it = tiles_.erase(it);
  }
}

void SceneStreamer::updateChunks(const Vec3& p_w) {
  const Vec2 p(p_w.x(), p_w.y());
  for (Chunk& c : chunks_) {
    const Vec2 nearest = p.cwiseMax(c.lo).cwiseMin(c.hi);
    const bool near = (nearest - p).norm() < config_.load_radius;
    if (near && !c.handle) {
      c.handle = renderer_.upload(buildObjectMesh(world_, c.objects));
    } else if (!near && c.handle) {
      renderer_.release(*c.handle);
      c.handle.reset();
    }
  }
}

}  // namespace vtr::sim
