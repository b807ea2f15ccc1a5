#include "vtr/sim/terrain.hpp"

#include <algorithm>
#include <cmath>

namespace vtr::sim {
namespace {

constexpr double kBucket = 16.0;

double lattice(std::int64_t ix, std::int64_t iy, std::uint64_t seed) {
  std::uint64_t h = static_cast<std::uint64_t>(ix) * 0x9E3779B97F4A7C15ULL ^
                    static_cast<std::uint64_t>(iy) * 0xC2B2AE3D27D4EB4FULL ^ seed;
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  return static_cast<double>(h >> 11) / static_cast<double>(1ULL << 53) * 2.0 - 1.0;
}

double smoothValueNoise(double x, double y, std::uint64_t seed) {
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx);
  const auto iy = static_cast<std::int64_t>(fy);
  auto fade = [](double t) { return t * t * (3.0 - 2.0 * t); };
  const double tx = fade(x - fx);
  const double ty = fade(y - fy);
  const double a = lattice(ix, iy, seed) + tx * (lattice(ix + 1, iy, seed) - lattice(ix, iy, seed));
  const double b =
      lattice(ix, iy + 1, seed) + tx * (lattice(ix + 1, iy + 1, seed) - lattice(ix, iy + 1, seed));
  return a + ty * (b - a);
}

// 1 on [-half, half], linear to 0 over `ramp` beyond it.
double trapezoid(double t, double half, double ramp_pos, double ramp_neg) {
  if (t > half) return ramp_pos <= 0 ? 0.0 : std::max(0.0, 1.0 - (t - half) / ramp_pos);
  if (t < -half) return ramp_neg <= 0 ? 0.0 : std::max(0.0, 1.0 - (-half - t) / ramp_neg);
  return 1.0;
}

double mesaHeight(const Mesa& m, double x, double y) {
  const double dx = x - m.centre.x();
  const double dy = y - m.centre.y();
  const double c = std::cos(m.yaw);
  const double s = std::sin(m.yaw);
  const double u = c * dx + s * dy;
  const double w = -s * dx + c * dy;
  const double fu = trapezoid(u, 0.5 * m.length, m.ramp_front, m.ramp_back);
  const double fw = trapezoid(w, 0.5 * m.width, m.ramp_left, m.ramp_right);
  return m.height * std::min(fu, fw);
}

double ditchDepth(const Ditch& d, double x, double y) {
  const Vec2 p(x, y);
  const Vec2 ab = d.to - d.from;
  const double t = std::clamp((p - d.from).dot(ab) / std::max(ab.squaredNorm(), 1e-9), 0.0, 1.0);
  const double dist = (p - (d.from + t * ab)).norm();
  if (dist >= 0.5 * d.width) return 0.0;
  return -d.depth * 0.5 * (1.0 + std::cos(M_PI * dist / (0.5 * d.width)));
}

}  // namespace

Terrain::Terrain(TerrainConfig config) : config_(std::move(config)) {
  for (int i = 0; i < static_cast<int>(config_.hills.size()); ++i) {
    const Hill& h = config_.hills[i];
    const Vec2 r = Vec2::Constant(4.0 * h.sigma);
    index(h.centre - r, h.centre + r, 0, i);
  }
  for (int i = 0; i < static_cast<int>(config_.mesas.size()); ++i) {
    const Mesa& m = config_.mesas[i];
    const double reach = 0.5 * std::hypot(m.length, m.width) +
                         std::max({m.ramp_front, m.ramp_back, m.ramp_left, m.ramp_right});
    index(m.centre - Vec2::Constant(reach), m.centre + Vec2::Constant(reach), 1, i);
  }
  for (int i = 0; i < static_cast<int>(config_.ditches.size()); ++i) {
    const Ditch& d = config_.ditches[i];
    const Vec2 r = Vec2::Constant(d.width);
    index(d.from.cwiseMin(d.to) - r, d.from.cwiseMax(d.to) + r, 2, i);
  }
  for (int i = 0; i < static_cast<int>(config_.materials.size()); ++i) {
    index(config_.materials[i].min, config_.materials[i].max, 3, i);
  }
}

Terrain::Key Terrain::keyOf(int ix, int iy) const {
  return (static_cast<Key>(ix) << 32) ^ static_cast<Key>(static_cast<std::uint32_t>(iy));
}

void Terrain::index(const Vec2& lo, const Vec2& hi, int kind, int id) {
  for (int ix = int(std::floor(lo.x() / kBucket)); ix <= int(std::floor(hi.x() / kBucket)); ++ix) {
    for (int iy = int(std::floor(lo.y() / kBucket)); iy <= int(std::floor(hi.y() / kBucket));
         ++iy) {
      Bucket& b = buckets_[keyOf(ix, iy)];
      (kind == 0   ? b.hills
       : kind == 1 ? b.mesas
       : kind == 2 ? b.ditches
                   : b.materials)
          .push_back(id);
    }
  }
}

const Terrain::Bucket* Terrain::bucket(double x, double y) const {
  auto it = buckets_.find(
      keyOf(static_cast<int>(std::floor(x / kBucket)), static_cast<int>(std::floor(y / kBucket))));
  return it == buckets_.end() ? nullptr : &it->second;
}

double Terrain::roughness(double x, double y) const {
  const double k = 1.0 / config_.roughness_wavelength;
  return config_.roughness * (0.7 * smoothValueNoise(x * k, y * k, config_.seed) +
                              0.3 * smoothValueNoise(2.7 * x * k, 2.7 * y * k, config_.seed + 1));
}

double Terrain::height(double x, double y) const {
  double z = config_.base_height + roughness(x, y);
  const Bucket* b = bucket(x, y);
  if (b == nullptr) return z;
  for (int i : b->hills) {
    const Hill& h = config_.hills[i];
    z += h.height * std::exp(-0.5 * ((Vec2(x, y) - h.centre).squaredNorm()) / (h.sigma * h.sigma));
  }
  for (int i : b->mesas) z += mesaHeight(config_.mesas[i], x, y);
  for (int i : b->ditches) z += ditchDepth(config_.ditches[i], x, y);
  return z;
}

geometry::Vec3 Terrain::normal(double x, double y) const {
  constexpr double e = 0.05;
  const double gx = (height(x + e, y) - height(x - e, y)) / (2 * e);
  const double gy = (height(x, y + e) - height(x, y - e)) / (2 * e);
  return geometry::Vec3(-gx, -gy, 1.0).normalized();
}

Material Terrain::material(double x, double y) const {
  const Bucket* b = bucket(x, y);
  if (b == nullptr) return config_.default_material;
  int best = -1;
  for (int i : b->materials) {
    const MaterialRegion& r = config_.materials[i];
    if (x >= r.min.x() && x <= r.max.x() && y >= r.min.y() && y <= r.max.y())
      best = std::max(best, i);
  }
  return best < 0 ? config_.default_material : config_.materials[best].material;
}

}  // namespace vtr::sim
