#include "vtr/sim/renderer.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "vtr/sim/egl_context.hpp"
#include "vtr/sim/gl_program.hpp"
#include "vtr/sim/gpu_mesh.hpp"
#include "vtr/sim/projection.hpp"
#include "vtr/sim/sun_shadows.hpp"
#include "vtr/sim/texture_baker.hpp"

namespace vtr::sim {

struct Renderer::Impl {
  RendererConfig config;
  EglContext context;
  std::array<GLuint, 3> programs{};  // by ShadowProgram: none, the sun's map, + the rover
  GLuint program = 0;                // this frame's
  GLuint textures = 0;
  GLuint fbo = 0;
  GLuint color = 0;
  GLuint depth = 0;
  std::map<MeshHandle, GpuMesh> meshes;
  MeshHandle next_handle = 1;
  std::size_t last_triangles = 0;
  std::unique_ptr<SunShadows> shadows;

  explicit Impl(const RendererConfig& c) : config(c) {
    const int taps = config.shadow.pcf_taps;
    programs = {buildSceneProgram({false, false, taps}), buildSceneProgram({true, false, taps}),
                buildSceneProgram({true, true, taps})};
    program = programs[0];
    createTextures();
    createFramebuffer();
    shadows = std::make_unique<SunShadows>(config.shadow);
  }

  ~Impl() {
    for (auto& [handle, mesh] : meshes) destroyMesh(mesh);
    shadows.reset();
    glDeleteFramebuffers(1, &fbo);
    glDeleteRenderbuffers(1, &color);
    glDeleteRenderbuffers(1, &depth);
    glDeleteTextures(1, &textures);
    for (GLuint p : programs) glDeleteProgram(p);
  }

  void createTextures() {
    const int n = config.texture_size;
    const int layers = static_cast<int>(Material::kCount);
    glGenTextures(1, &textures);
    glBindTexture(GL_TEXTURE_2D_ARRAY, textures);
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_R8, n, n, layers, 0, GL_RED, GL_UNSIGNED_BYTE, nullptr);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const std::vector<cv::Mat> baked = bakeAllMaterialTextures({n, config.texture_seed});
    for (int layer = 0; layer < layers; ++layer) {
      glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, layer, n, n, 1, GL_RED, GL_UNSIGNED_BYTE,
                      baked[layer].data);
    }
    glGenerateMipmap(GL_TEXTURE_2D_ARRAY);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_REPEAT);
  }

  void createFramebuffer() {
    glGenRenderbuffers(1, &color);
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    // Twice as wide: a stereo pair is drawn side by side in one pass.
    glRenderbufferStorage(GL_RENDERBUFFER, GL_R8, 2 * config.width, config.height);
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, 2 * config.width, config.height);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("sim renderer: framebuffer incomplete");
  }

  void checkSize(const camera::StereoRig& rig) const;
  void prepareShadows(const camera::StereoRig& rig, const std::vector<geometry::Transform>& T_w_cs,
                      const Lighting& lighting, const FrameEffects& effects);
  void beginFrame(const Lighting& lighting, const FrameEffects& effects);
  void drawView(const camera::StereoRig& rig, const geometry::Transform& T_w_c, std::uint32_t seed,
                int x_offset);
  void drawMeshes(GLuint p, const std::vector<const GpuMesh*>& list, const Eigen::Matrix4d& P,
                  const geometry::Transform& T_c_w, std::uint32_t seed);
  cv::Mat readBack(int width, int height) const;

  void setLighting(GLuint p, const Lighting& l, const FrameEffects& e) {
    const geometry::Vec3 sun = l.sun_direction_w.normalized();
    glUniform3f(glGetUniformLocation(p, "u_sun_dir"), float(sun.x()), float(sun.y()),
                float(sun.z()));
    glUniform1f(glGetUniformLocation(p, "u_sun"), float(l.sun));
    glUniform1f(glGetUniformLocation(p, "u_ambient"), float(l.ambient));
    glUniform1f(glGetUniformLocation(p, "u_indoor"), float(l.indoor));
    glUniform1f(glGetUniformLocation(p, "u_exposure"), float(l.exposure));
    glUniform1f(glGetUniformLocation(p, "u_noise_sigma"), float(e.noise_sigma));
    glUniform1f(glGetUniformLocation(p, "u_inv_fine"), float(1.0 / config.fine_scale));
    glUniform1f(glGetUniformLocation(p, "u_inv_coarse"), float(1.0 / config.coarse_scale));
    glUniform1i(glGetUniformLocation(p, "u_textures"), 0);
    const int n = static_cast<int>(std::min(kMaxTextureShifts, e.texture_shifts.size()));
    glUniform1i(glGetUniformLocation(p, "u_num_shifts"), n);
    for (int i = 0; i < n; ++i) {
      const TextureShift& s = e.texture_shifts[i];
      const std::string idx = "[" + std::to_string(i) + "]";
      glUniform4f(glGetUniformLocation(p, ("u_shift_rect" + idx).c_str()), float(s.x_min),
                  float(s.y_min), float(s.x_max), float(s.y_max));
      glUniform2f(glGetUniformLocation(p, ("u_shift_offset" + idx).c_str()), float(s.dx),
                  float(s.dy));
    }
    shadows->setFrameUniforms(p);
  }
};

Renderer::Renderer(const RendererConfig& config) : impl_(std::make_unique<Impl>(config)) {}
Renderer::~Renderer() = default;

Renderer::MeshHandle Renderer::upload(const Mesh& mesh) {
  const MeshHandle handle = impl_->next_handle++;
  impl_->meshes.emplace(handle, uploadMesh(mesh));
  return handle;
}

void Renderer::release(MeshHandle handle) {
  auto it = impl_->meshes.find(handle);
  if (it == impl_->meshes.end()) return;
  destroyMesh(it->second);
  impl_->meshes.erase(it);
}

void Renderer::replace(MeshHandle handle, const Mesh& mesh) {
  auto it = impl_->meshes.find(handle);
  if (it == impl_->meshes.end())
    throw std::invalid_argument("sim renderer: replace of unknown mesh " + std::to_string(handle));
  destroyMesh(it->second);
  it->second = uploadMesh(mesh);
}

std::size_t Renderer::meshCount() const { return impl_->meshes.size(); }
std::size_t Renderer::lastTriangleCount() const { return impl_->last_triangles; }
std::size_t Renderer::shadowMapDraws() const { return impl_->shadows->mapDraws(); }
const RendererConfig& Renderer::config() const { return impl_->config; }

void Renderer::Impl::checkSize(const camera::StereoRig& rig) const {
  if (rig.width == config.width && rig.height == config.height) return;
  throw std::invalid_argument("sim renderer: rig is " + std::to_string(rig.width) + "x" +
                              std::to_string(rig.height) + " but the renderer was made for " +
                              std::to_string(config.width) + "x" + std::to_string(config.height));
}

void Renderer::Impl::prepareShadows(const camera::StereoRig& rig,
                                    const std::vector<geometry::Transform>& T_w_cs,
                                    const Lighting& lighting, const FrameEffects& effects) {
  ShadowFrameInput in;
  in.sun_w = lighting.sun_direction_w;
  in.shadows = lighting.shadows && lighting.sun > 0.0;
  in.T_w_v = effects.T_w_v;
  in.rig = &rig;
  in.T_w_cs = T_w_cs;
  in.far = config.far;
  program = programs[static_cast<int>(shadows->prepare(in, meshes))];
}

void Renderer::Impl::beginFrame(const Lighting& lighting, const FrameEffects& effects) {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  const float sky = static_cast<float>(std::clamp(lighting.sky, 0.0, 1.0));
  glClearColor(sky, sky, sky, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (GLuint p : {programs[0], program}) {
    glUseProgram(p);
    setLighting(p, lighting, effects);
  }
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D_ARRAY, textures);
  last_triangles = 0;
}

void Renderer::Impl::drawView(const camera::StereoRig& rig, const geometry::Transform& T_w_c,
                              std::uint32_t seed, int x_offset) {
  glViewport(x_offset, 0, rig.width, rig.height);
  const geometry::Transform T_c_w = T_w_c.inverse();
  const Eigen::Matrix4d P = clipFromCamera(rig, config.near, config.far);
  // Front to back, so early depth rejection skips hidden fragments.
  std::vector<std::pair<double, const GpuMesh*>> visible;
  for (const auto& [handle, mesh] : meshes) {
    if (!sphereOutsideView(rig, T_c_w, mesh.centre_w, mesh.radius, config.far))
      visible.emplace_back((T_c_w * mesh.centre_w).norm() - mesh.radius, &mesh);
  }
  std::sort(visible.begin(), visible.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  // With shadows, meshes lit only by indoor lamps go first, with the program that has no
  // shadow code (the sun does not reach them), then the rest.
  std::vector<const GpuMesh*> lamp_lit, rest;
  for (const auto& [distance, mesh] : visible)
    (program != programs[0] && !mesh->outdoor ? lamp_lit : rest).push_back(mesh);
  if (!lamp_lit.empty()) drawMeshes(programs[0], lamp_lit, P, T_c_w, seed);
  drawMeshes(program, rest, P, T_c_w, seed);
}

void Renderer::Impl::drawMeshes(GLuint p, const std::vector<const GpuMesh*>& list,
                                const Eigen::Matrix4d& P, const geometry::Transform& T_c_w,
                                std::uint32_t seed) {
  glUseProgram(p);
  glUniform1ui(glGetUniformLocation(p, "u_seed"), seed);
  const GLint loc_clip = glGetUniformLocation(p, "u_clip_from_model");
  const GLint loc_origin = glGetUniformLocation(p, "u_origin");
  const GLint loc_shadow = glGetUniformLocation(p, "u_shadow_from_model");
  const GLint loc_rover = glGetUniformLocation(p, "u_rover_from_model");
  for (const GpuMesh* mesh : list) {
    const geometry::Transform T_w_m = mesh->T_w_m();
    const Eigen::Matrix4f M = (P * (T_c_w * T_w_m).matrix()).cast<float>();
    glUniformMatrix4fv(loc_clip, 1, GL_FALSE, M.data());
    shadows->setMeshUniforms(loc_shadow, loc_rover, T_w_m);
    glUniform3f(loc_origin, float(mesh->origin_w.x()), float(mesh->origin_w.y()),
                float(mesh->origin_w.z()));
    glBindVertexArray(mesh->vao);
    glDrawElements(GL_TRIANGLES, mesh->index_count, GL_UNSIGNED_INT, nullptr);
    last_triangles += mesh->index_count / 3;
  }
  glBindVertexArray(0);
}

cv::Mat Renderer::Impl::readBack(int width, int height) const {
  cv::Mat image(height, width, CV_8UC1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RED, GL_UNSIGNED_BYTE, image.data);
  return image;
}

cv::Mat Renderer::render(const camera::StereoRig& rig, const geometry::Transform& T_w_c,
                         const Lighting& lighting, const FrameEffects& effects) {
  impl_->checkSize(rig);
  impl_->prepareShadows(rig, {T_w_c}, lighting, effects);
  impl_->beginFrame(lighting, effects);
  impl_->drawView(rig, T_w_c, effects.noise_seed, 0);
  return impl_->readBack(rig.width, rig.height);
}

camera::StereoPair Renderer::renderStereo(const camera::StereoRig& rig,
                                          const geometry::Transform& T_w_c,
                                          const Lighting& lighting, const FrameEffects& effects) {
  impl_->checkSize(rig);
  const geometry::Transform T_w_r = rightCameraPose(rig, T_w_c);
  impl_->prepareShadows(rig, {T_w_c, T_w_r}, lighting, effects);  // one sun view for both
  impl_->beginFrame(lighting, effects);
  impl_->drawView(rig, T_w_c, effects.noise_seed, 0);
  impl_->drawView(rig, T_w_r, effects.noise_seed + 1, rig.width);
  const cv::Mat both = impl_->readBack(2 * rig.width, rig.height);
  camera::StereoPair pair;  // stamped by the caller (the simulator's time)
  pair.left = both.colRange(0, rig.width).clone();
  pair.right = both.colRange(rig.width, 2 * rig.width).clone();
  return pair;
}

}  // namespace vtr::sim
