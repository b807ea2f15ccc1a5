#include "vtr/sim/shadow_map.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "vtr/sim/gl_program.hpp"

namespace vtr::sim {

struct ShadowMap::Impl {
  ShadowConfig config;
  GLuint program = 0;
  GLint loc_clip = -1;
  GLuint texture = 0;
  GLuint fbo = 0;
  std::optional<LightView> drawn_view;
  std::vector<std::uint64_t> drawn_ids;
  std::size_t draws = 0;

  explicit Impl(const ShadowConfig& c) : config(c) {
    program = buildDepthProgram();
    loc_clip = glGetUniformLocation(program, "u_clip_from_model");
    createTarget(config.map_size);
  }

  ~Impl() {
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &texture);
    glDeleteProgram(program);
  }

  void createTarget(int n) {
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, n, n, 0, GL_DEPTH_COMPONENT,
                 GL_UNSIGNED_INT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float lit[] = {1.0f, 1.0f, 1.0f, 1.0f};  // outside the map: nothing casts
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, lit);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, texture, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("sim renderer: shadow map framebuffer incomplete");
  }

  void draw(const LightView& view, const std::vector<ShadowCaster>& casters) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, config.map_size, config.map_size);
    glUseProgram(program);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_DEPTH_CLAMP);  // casters beyond the box's sun side still cast
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(static_cast<float>(config.slope_bias),
                    static_cast<float>(config.constant_bias));
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    const Eigen::Matrix4d clip_from_world = view.clipFromWorld();
    for (const ShadowCaster& c : casters) {
      const Eigen::Matrix4f M = (clip_from_world * c.mesh->T_w_m().matrix()).cast<float>();
      glUniformMatrix4fv(loc_clip, 1, GL_FALSE, M.data());
      drawMesh(*c.mesh);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_DEPTH_CLAMP);
    ++draws;
  }
};

ShadowMap::ShadowMap(const ShadowConfig& config) : impl_(std::make_unique<Impl>(config)) {}
ShadowMap::~ShadowMap() = default;

void ShadowMap::update(const LightView& view, const std::vector<ShadowCaster>& casters) {
  std::vector<std::uint64_t> ids;
  ids.reserve(casters.size());
  for (const ShadowCaster& c : casters) ids.push_back(c.id);
  std::sort(ids.begin(), ids.end());
  Impl& m = *impl_;
  if (m.drawn_view && *m.drawn_view == view && ids == m.drawn_ids) return;
  m.draw(view, casters);
  m.drawn_view = view;
  m.drawn_ids = std::move(ids);
}

std::uint32_t ShadowMap::texture() const { return impl_->texture; }
std::size_t ShadowMap::draws() const { return impl_->draws; }

}  // namespace vtr::sim
