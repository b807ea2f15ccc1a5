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
#include "vtr/sim/shadow_map.hpp"
#include "vtr/sim/texture_baker.hpp"

namespace vtr::sim {
struct Renderer::Impl {
  RendererConfig config;
  EglContext context;
  GLuint program = 0;
  GLuint textures = 0;
  GLuint fbo = 0;
  GLuint color = 0;
  GLuint depth = 0;
  std::map<MeshHandle, GpuMesh> meshes;
  MeshHandle next_handle = 1;
  std::size_t last_triangles = 0;
  std::unique_ptr<ShadowMap> shadow_map;     // none when config.shadow.map_size is 0
  std::optional<LightView> light;            // this frame's sun view, when it casts shadows
  std::optional<geometry::Transform> T_v_w;  // this frame's rover, when it casts

  explicit Impl(const RendererConfig& c) : config(c) {
    program = buildSceneProgram(config.shadow.pcf_taps);
    createTextures();
    createFramebuffer();
    if (config.shadow.map_size > 0) shadow_map = std::make_unique<ShadowMap>(config.shadow);
  }

  ~Impl() {
    for (auto& [handle, mesh] : meshes) destroyMesh(mesh);
    shadow_map.reset();
    glDeleteFramebuffers(1, &fbo);
    glDeleteRenderbuffers(1, &color);
    glDeleteRenderbuffers(1, &depth);
    glDeleteTextures(1, &textures);
    glDeleteProgram(program);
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

  void setRoverUniforms() {
    // Direction to the sun in the vehicle frame, as 1 / d per axis for the slab test.
    const geometry::Vec3 sun_v = T_v_w->linear() * light->R_l_w.row(2).transpose();
    geometry::Vec3 inv;
    for (int i = 0; i < 3; ++i)
      inv[i] = 1.0 / (std::abs(sun_v[i]) > 1e-6 ? sun_v[i] : std::copysign(1e-6, sun_v[i]));
    glUniform3f(glGetUniformLocation(program, "u_rover_inv_sun"), float(inv.x()), float(inv.y()),
                float(inv.z()));
    const std::array<RoverBox, 3> boxes = roverBoxes(config.shadow.rover);
    float lo[9], hi[9];
    for (int b = 0; b < 3; ++b) {
      for (int i = 0; i < 3; ++i) {
        lo[3 * b + i] = float(boxes[b].lo[i]);
        hi[3 * b + i] = float(boxes[b].hi[i]);
      }
    }
    glUniform3fv(glGetUniformLocation(program, "u_rover_lo"), 3, lo);
    glUniform3fv(glGetUniformLocation(program, "u_rover_hi"), 3, hi);
    glUniform1f(glGetUniformLocation(program, "u_rover_penumbra"),
                float(config.shadow.rover_penumbra));
  }

  void checkSize(const camera::StereoRig& rig) const;
  void prepareShadows(const Lighting& lighting, const FrameEffects& effects,
                      const geometry::Transform& T_w_c);
  void beginFrame(const Lighting& lighting, const FrameEffects& effects);
  void drawView(const camera::StereoRig& rig, const geometry::Transform& T_w_c, std::uint32_t seed,
                int x_offset);
  cv::Mat readBack(int width, int height) const;

  // Sphere outside the view frustum (or beyond far) of a camera at T_c_w.
  bool culled(const GpuMesh& mesh, const geometry::Transform& T_c_w,
              const camera::StereoRig& rig) const {
    const geometry::Vec3 c = T_c_w * mesh.centre_w;
    const double r = mesh.radius;
    if (c.z() < -r || c.z() - r > config.far) return true;
    const double half_x = std::atan(std::max(rig.cx + 1, rig.width - rig.cx) / rig.fx);
    const double half_y = std::atan(std::max(rig.cy + 1, rig.height - rig.cy) / rig.fy);
    const double off_x = std::abs(c.x()) * std::cos(half_x) - c.z() * std::sin(half_x);
    const double off_y = std::abs(c.y()) * std::cos(half_y) - c.z() * std::sin(half_y);
    return off_x > r || off_y > r;
  }

  void setLighting(const Lighting& l, const FrameEffects& e) {
    const geometry::Vec3 sun = l.sun_direction_w.normalized();
    glUniform3f(glGetUniformLocation(program, "u_sun_dir"), float(sun.x()), float(sun.y()),
                float(sun.z()));
    glUniform1f(glGetUniformLocation(program, "u_sun"), float(l.sun));
    glUniform1f(glGetUniformLocation(program, "u_ambient"), float(l.ambient));
    glUniform1f(glGetUniformLocation(program, "u_indoor"), float(l.indoor));
    glUniform1f(glGetUniformLocation(program, "u_exposure"), float(l.exposure));
    glUniform1f(glGetUniformLocation(program, "u_noise_sigma"), float(e.noise_sigma));
    glUniform1f(glGetUniformLocation(program, "u_inv_fine"), float(1.0 / config.fine_scale));
    glUniform1f(glGetUniformLocation(program, "u_inv_coarse"), float(1.0 / config.coarse_scale));
    glUniform1i(glGetUniformLocation(program, "u_textures"), 0);
    const int n = static_cast<int>(std::min(kMaxTextureShifts, e.texture_shifts.size()));
    glUniform1i(glGetUniformLocation(program, "u_num_shifts"), n);
    for (int i = 0; i < n; ++i) {
      const TextureShift& s = e.texture_shifts[i];
      const std::string idx = "[" + std::to_string(i) + "]";
      glUniform4f(glGetUniformLocation(program, ("u_shift_rect" + idx).c_str()), float(s.x_min),
                  float(s.y_min), float(s.x_max), float(s.y_max));
      glUniform2f(glGetUniformLocation(program, ("u_shift_offset" + idx).c_str()), float(s.dx),
                  float(s.dy));
    }
    setShadowUniforms();
  }

  void setShadowUniforms() {
    glUniform1i(glGetUniformLocation(program, "u_shadows"), light ? 1 : 0);
    glUniform1i(glGetUniformLocation(program, "u_shadow_map"), 1);
    glUniform1i(glGetUniformLocation(program, "u_rover"), T_v_w ? 1 : 0);
    if (!light) return;
    glUniform1f(glGetUniformLocation(program, "u_pcf"),
                float(config.shadow.pcf_texels / light->size));
    const double texel_u = 2.0 * light->half_u / light->size;
    const double texel_v = 2.0 * light->half_v / light->size;
    glUniform1f(glGetUniformLocation(program, "u_normal_offset"),
                float(config.shadow.normal_offset_texels * std::max(texel_u, texel_v)));
    if (T_v_w) setRoverUniforms();
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, shadow_map->texture());
    glActiveTexture(GL_TEXTURE0);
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
std::size_t Renderer::shadowMapDraws() const {
  return impl_->shadow_map ? impl_->shadow_map->draws() : 0;
}
const RendererConfig& Renderer::config() const { return impl_->config; }

void Renderer::Impl::checkSize(const camera::StereoRig& rig) const {
  if (rig.width == config.width && rig.height == config.height) return;
  throw std::invalid_argument("sim renderer: rig is " + std::to_string(rig.width) + "x" +
                              std::to_string(rig.height) + " but the renderer was made for " +
                              std::to_string(config.width) + "x" + std::to_string(config.height));
}

void Renderer::Impl::prepareShadows(const Lighting& lighting, const FrameEffects& effects,
                                    const geometry::Transform& T_w_c) {
  light.reset();
  T_v_w.reset();
  if (!shadow_map || !lighting.shadows || lighting.sun <= 0.0) return;
  light = lightView(lighting.sun_direction_w, T_w_c, config.shadow);
  if (!light) return;
  if (effects.T_w_v) T_v_w = effects.T_w_v->inverse();
  std::vector<ShadowCaster> casters;
  for (const auto& [handle, mesh] : meshes) {
    if (light->touches(mesh.centre_w, mesh.radius)) casters.push_back({handle, &mesh});
  }
  shadow_map->update(*light, casters);
}

void Renderer::Impl::beginFrame(const Lighting& lighting, const FrameEffects& effects) {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  const float sky = static_cast<float>(std::clamp(lighting.sky, 0.0, 1.0));
  glClearColor(sky, sky, sky, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(program);
  setLighting(lighting, effects);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D_ARRAY, textures);
  last_triangles = 0;
}

void Renderer::Impl::drawView(const camera::StereoRig& rig, const geometry::Transform& T_w_c,
                              std::uint32_t seed, int x_offset) {
  glViewport(x_offset, 0, rig.width, rig.height);
  glUniform1ui(glGetUniformLocation(program, "u_seed"), seed);
  const geometry::Transform T_c_w = T_w_c.inverse();
  const Eigen::Matrix4d P = clipFromCamera(rig, config.near, config.far);
  const GLint loc_clip = glGetUniformLocation(program, "u_clip_from_model");
  const GLint loc_origin = glGetUniformLocation(program, "u_origin");
  const GLint loc_shadow = glGetUniformLocation(program, "u_shadow_from_model");
  const GLint loc_rover = glGetUniformLocation(program, "u_rover_from_model");
  const Eigen::Matrix4d S = light ? light->textureFromWorld() : Eigen::Matrix4d::Identity();
  // Front to back, so early depth rejection skips hidden fragments.
  std::vector<std::pair<double, const GpuMesh*>> visible;
  for (const auto& [handle, mesh] : meshes) {
    if (!culled(mesh, T_c_w, rig))
      visible.emplace_back((T_c_w * mesh.centre_w).norm() - mesh.radius, &mesh);
  }
  std::sort(visible.begin(), visible.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [distance, mesh] : visible) {
    const geometry::Transform T_w_m = mesh->T_w_m();
    const Eigen::Matrix4f M = (P * (T_c_w * T_w_m).matrix()).cast<float>();
    glUniformMatrix4fv(loc_clip, 1, GL_FALSE, M.data());
    const Eigen::Matrix4f M_shadow = (S * T_w_m.matrix()).cast<float>();
    glUniformMatrix4fv(loc_shadow, 1, GL_FALSE, M_shadow.data());
    const Eigen::Matrix4f M_rover = T_v_w ? Eigen::Matrix4f((*T_v_w * T_w_m).matrix().cast<float>())
                                          : Eigen::Matrix4f::Identity();
    glUniformMatrix4fv(loc_rover, 1, GL_FALSE, M_rover.data());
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
  impl_->prepareShadows(lighting, effects, T_w_c);
  impl_->beginFrame(lighting, effects);
  impl_->drawView(rig, T_w_c, effects.noise_seed, 0);
  return impl_->readBack(rig.width, rig.height);
}

StereoImages Renderer::renderStereo(const camera::StereoRig& rig, const geometry::Transform& T_w_c,
                                    const Lighting& lighting, const FrameEffects& effects) {
  impl_->checkSize(rig);
  impl_->prepareShadows(lighting, effects, T_w_c);  // one sun view for both cameras
  impl_->beginFrame(lighting, effects);
  impl_->drawView(rig, T_w_c, effects.noise_seed, 0);
  impl_->drawView(rig, rightCameraPose(rig, T_w_c), effects.noise_seed + 1, rig.width);
  const cv::Mat both = impl_->readBack(2 * rig.width, rig.height);
  return {both.colRange(0, rig.width).clone(), both.colRange(rig.width, 2 * rig.width).clone()};
}

}  // namespace vtr::sim
