#include "vtr/sim/gpu_mesh.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <cstddef>

namespace vtr::sim {
namespace {

void setAttribute(GLuint index, GLint count, std::size_t offset) {
  glEnableVertexAttribArray(index);
  glVertexAttribPointer(index, count, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offset));
}

}  // namespace

geometry::Transform GpuMesh::T_w_m() const {
  geometry::Transform T = geometry::Transform::Identity();
  T.translation() = origin_w;
  return T;
}

GpuMesh uploadMesh(const Mesh& mesh) {
  GpuMesh gpu;
  gpu.origin_w = mesh.origin_w;
  std::tie(gpu.centre_w, gpu.radius) = mesh.boundingSphere();
  gpu.index_count = static_cast<GLsizei>(mesh.indices.size());
  for (const Vertex& v : mesh.vertices) gpu.outdoor = gpu.outdoor || v.indoor < 0.5f;
  glGenVertexArrays(1, &gpu.vao);
  glBindVertexArray(gpu.vao);
  glGenBuffers(1, &gpu.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
  glBufferData(GL_ARRAY_BUFFER, mesh.vertices.size() * sizeof(Vertex), mesh.vertices.data(),
               GL_STATIC_DRAW);
  glGenBuffers(1, &gpu.ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.size() * sizeof(std::uint32_t),
               mesh.indices.data(), GL_STATIC_DRAW);
  setAttribute(0, 3, offsetof(Vertex, x));
  setAttribute(1, 3, offsetof(Vertex, nx));
  setAttribute(2, 1, offsetof(Vertex, albedo));
  setAttribute(3, 1, offsetof(Vertex, indoor));
  glEnableVertexAttribArray(4);
  glVertexAttribIPointer(4, 1, GL_INT, sizeof(Vertex),
                         reinterpret_cast<const void*>(offsetof(Vertex, material)));
  glBindVertexArray(0);
  return gpu;
}

void destroyMesh(GpuMesh& mesh) {
  glDeleteVertexArrays(1, &mesh.vao);
  glDeleteBuffers(1, &mesh.vbo);
  glDeleteBuffers(1, &mesh.ibo);
}

void drawMesh(const GpuMesh& mesh) {
  glBindVertexArray(mesh.vao);
  glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

}  // namespace vtr::sim
