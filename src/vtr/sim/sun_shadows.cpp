#include "vtr/sim/sun_shadows.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "vtr/sim/projection.hpp"

namespace vtr::sim {

using geometry::Vec3;

namespace {

constexpr double kMarginPx = 40.0;  // the rover's shadow counts as seen this near the image
constexpr int kSamples = 12;        // points along each corner's shadow

}  // namespace

SunShadows::SunShadows(const ShadowConfig& config) : config_(config) {
  if (config_.map_size > 0) map_ = std::make_unique<ShadowMap>(config_);
}

SunShadows::~SunShadows() = default;

ShadowProgram SunShadows::prepare(const ShadowFrameInput& in,
                                  const std::map<std::uint64_t, GpuMesh>& meshes) {
  light_.reset();
  T_v_w_.reset();
  if (!map_ || !in.shadows || in.T_w_cs.empty()) return ShadowProgram::kNone;
  light_ = lightView(in.sun_w, in.T_w_cs.front(), config_);
  if (!light_) return ShadowProgram::kNone;
  texture_from_world_ = light_->textureFromWorld();
  std::vector<ShadowCaster> casters;
  for (const auto& [id, mesh] : meshes) {
    if (light_->touches(mesh.centre_w, mesh.radius)) casters.push_back({id, &mesh});
  }
  map_->update(*light_, casters);
  if (!in.T_w_v || !roverShadowSeen(in)) return ShadowProgram::kSun;
  T_v_w_ = in.T_w_v->inverse();
  return ShadowProgram::kSunAndRover;
}

// The rover's shadow on the ground plane under it (vehicle z = 0): for each box corner,
// the ground from below the corner to where the sun's ray through it lands, sampled;
// seen when a sample projects into a camera's image (with a margin).
bool SunShadows::roverShadowSeen(const ShadowFrameInput& in) const {
  const Vec3 sun_v = in.T_w_v->linear().transpose() * light_->R_l_w.row(2).transpose();
  if (sun_v.z() < 0.01) return true;  // grazing: the shadow runs far
  std::vector<geometry::Transform> T_c_vs;
  for (const geometry::Transform& T_w_c : in.T_w_cs) T_c_vs.push_back(T_w_c.inverse() * *in.T_w_v);
  const camera::StereoRig& rig = *in.rig;
  auto seen = [&](const Vec3& p_v) {
    for (const geometry::Transform& T_c_v : T_c_vs) {
      const Vec3 p_c = T_c_v * p_v;
      if (p_c.z() < 0.05 || p_c.z() > in.far) continue;
      const double u = rig.fx * p_c.x() / p_c.z() + rig.cx;
      const double v = rig.fy * p_c.y() / p_c.z() + rig.cy;
      if (u > -kMarginPx && u < rig.width + kMarginPx && v > -kMarginPx &&
          v < rig.height + kMarginPx)
        return true;
    }
    return false;
  };
  for (const RoverBox& b : roverBoxes(config_.rover)) {
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 p_v((corner & 1) ? b.hi.x() : b.lo.x(), (corner & 2) ? b.hi.y() : b.lo.y(),
                     (corner & 4) ? b.hi.z() : b.lo.z());
      const Vec3 foot(p_v.x(), p_v.y(), 0.0);
      const Vec3 cast = p_v - p_v.z() / sun_v.z() * sun_v;
      for (int k = 0; k <= kSamples; ++k) {
        if (seen(foot + (cast - foot) * (static_cast<double>(k) / kSamples))) return true;
      }
    }
  }
  return false;
}

void SunShadows::setFrameUniforms(std::uint32_t program) const {
  if (!light_) return;
  glUniform1i(glGetUniformLocation(program, "u_shadow_map"), 1);
  glUniform1f(glGetUniformLocation(program, "u_pcf"),
              static_cast<float>(config_.pcf_texels / light_->size));
  const double texel = 2.0 * std::max(light_->half_u, light_->half_v) / light_->size;
  glUniform1f(glGetUniformLocation(program, "u_normal_offset"),
              static_cast<float>(config_.normal_offset_texels * texel));
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, map_->texture());
  glActiveTexture(GL_TEXTURE0);
  if (!T_v_w_) return;
  // Direction to the sun in the vehicle frame, as 1 / d per axis for the slab test.
  const Vec3 sun_v = T_v_w_->linear() * light_->R_l_w.row(2).transpose();
  Vec3 inv;
  for (int i = 0; i < 3; ++i)
    inv[i] = 1.0 / (std::abs(sun_v[i]) > 1e-6 ? sun_v[i] : std::copysign(1e-6, sun_v[i]));
  glUniform3f(glGetUniformLocation(program, "u_rover_inv_sun"), float(inv.x()), float(inv.y()),
              float(inv.z()));
  const std::array<RoverBox, 3> boxes = roverBoxes(config_.rover);
  float lo[9], hi[9];
  for (int b = 0; b < 3; ++b) {
    for (int i = 0; i < 3; ++i) {
      lo[3 * b + i] = static_cast<float>(boxes[b].lo[i]);
      hi[3 * b + i] = static_cast<float>(boxes[b].hi[i]);
    }
  }
  glUniform3fv(glGetUniformLocation(program, "u_rover_lo"), 3, lo);
  glUniform3fv(glGetUniformLocation(program, "u_rover_hi"), 3, hi);
  glUniform1f(glGetUniformLocation(program, "u_rover_penumbra"),
              static_cast<float>(config_.rover_penumbra));
}

void SunShadows::setMeshUniforms(std::int32_t loc_shadow, std::int32_t loc_rover,
                                 const geometry::Transform& T_w_m) const {
  if (light_ && loc_shadow >= 0) {
    const Eigen::Matrix4f M = (texture_from_world_ * T_w_m.matrix()).cast<float>();
    glUniformMatrix4fv(loc_shadow, 1, GL_FALSE, M.data());
  }
  if (T_v_w_ && loc_rover >= 0) {
    const Eigen::Matrix4f M = (*T_v_w_ * T_w_m).matrix().cast<float>();
    glUniformMatrix4fv(loc_rover, 1, GL_FALSE, M.data());
  }
}

std::size_t SunShadows::mapDraws() const { return map_ ? map_->draws() : 0; }

}  // namespace vtr::sim
