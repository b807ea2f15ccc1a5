#include "vtr/sim/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace vtr::sim {

using geometry::Vec3;

std::uint32_t Mesh::addVertex(const Vec3& p_w, const Vec3& n_w, const Surface& s,
                              double albedo_scale) {
  const Vec3 p = p_w - origin_w;
  const Vec3 n = n_w.normalized();
  vertices.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()),
                      static_cast<float>(p.z()), static_cast<float>(n.x()),
                      static_cast<float>(n.y()), static_cast<float>(n.z()),
                      static_cast<float>(s.albedo * albedo_scale), s.indoor ? 1.0f : 0.0f,
                      static_cast<std::int32_t>(s.material)});
  return static_cast<std::uint32_t>(vertices.size() - 1);
}

void Mesh::addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  indices.insert(indices.end(), {a, b, c});
}

std::pair<Vec3, double> Mesh::boundingSphere() const {
  if (vertices.empty()) return {origin_w, 0.0};
  Vec3 lo = Vec3::Constant(1e30);
  Vec3 hi = Vec3::Constant(-1e30);
  for (const Vertex& v : vertices) {
    const Vec3 p(v.x, v.y, v.z);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {origin_w + 0.5 * (lo + hi), 0.5 * (hi - lo).norm()};
}

void appendQuad(Mesh& mesh, const Vec3& corner_w, const Vec3& edge_a, const Vec3& edge_b, int cells,
                const Surface& surface) {
  const Vec3 n = edge_a.cross(edge_b).normalized();
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) {
      mesh.addVertex(corner_w + edge_a * (double(i) / cells) + edge_b * (double(j) / cells), n,
                     surface);
    }
  }
  const auto row = static_cast<std::uint32_t>(cells + 1);
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      const std::uint32_t a = base + j * row + i;
      mesh.addTriangle(a, a + 1, a + row + 1);
      mesh.addTriangle(a, a + row + 1, a + row);
    }
  }
}

void appendBox(Mesh& mesh, const geometry::Transform& T_w_b, const Vec3& size,
               const Surface& surface) {
  const Vec3 h = 0.5 * size;
  const geometry::Mat3 C = T_w_b.linear();
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      const int a = (axis + 1) % 3;
      const int b = (axis + 2) % 3;
      Vec3 corner = Vec3::Zero();
      corner[axis] = sign * h[axis];
      corner[a] = -h[a];
      corner[b] = -h[b];
      Vec3 ea = Vec3::Zero();
      Vec3 eb = Vec3::Zero();
      ea[a] = size[a];
      eb[b] = size[b];
      if (sign < 0) std::swap(ea, eb);
      // Larger faces get more cells so lighting and depth stay smooth.
      const double extent = std::max(size[a], size[b]);
      const int cells = std::clamp(static_cast<int>(extent / 4.0), 1, 16);
      appendQuad(mesh, T_w_b * corner, C * ea, C * eb, cells, surface);
    }
  }
}

void appendRock(Mesh& mesh, const Vec3& centre_w, double radius, std::uint64_t seed,
                const Surface& surface) {
  constexpr int kRings = 6;
  constexpr int kSegments = 9;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(0.75, 1.2);
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int r = 0; r <= kRings; ++r) {
    const double theta = M_PI * r / kRings;
    for (int s = 0; s < kSegments; ++s) {
      const double phi = 2.0 * M_PI * s / kSegments;
      const Vec3 dir(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                     std::cos(theta));
      const double k = (r == 0 || r == kRings) ? 0.9 : jitter(rng);
      const Vec3 p = centre_w + radius * k * Vec3(dir.x(), dir.y(), 0.7 * dir.z());
      mesh.addVertex(p, dir, surface, 0.8 + 0.4 * (k - 0.75));
    }
  }
  for (int r = 0; r < kRings; ++r) {
    for (int s = 0; s < kSegments; ++s) {
      const std::uint32_t a = base + r * kSegments + s;
      const std::uint32_t b = base + r * kSegments + (s + 1) % kSegments;
      mesh.addTriangle(a, b, b + kSegments);
      mesh.addTriangle(a, b + kSegments, a + kSegments);
    }
  }
}

void appendMarkerDisc(Mesh& mesh, const Vec3& centre_w, const Vec3& normal_w, double radius) {
  constexpr int kSegments = 48;
  const Vec3 n = normal_w.normalized();
  const Vec3 a = n.unitOrthogonal();
  const Vec3 b = n.cross(a);
  const Surface flat{Material::kFlat, 1.0, false};
  const std::uint32_t centre = mesh.addVertex(centre_w, n, flat, 1.0);
  for (int s = 0; s < kSegments; ++s) {
    const double phi = 2.0 * M_PI * s / kSegments;
    mesh.addVertex(centre_w + radius * (std::cos(phi) * a + std::sin(phi) * b), n, flat, 0.0);
  }
  for (int s = 0; s < kSegments; ++s) {
    mesh.addTriangle(centre, centre + 1 + s, centre + 1 + (s + 1) % kSegments);
  }
}

}  // namespace vtr::sim
