#include "vtr/sim/gl_program.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <stdexcept>
#include <string>

namespace vtr::sim {
namespace {

// Both shaders are preceded by a header: #version and the SHADOWS, ROVER_SHADOW and
// SHADOW_TAPS defines (SceneProgramOptions).
constexpr const char* kVertexShader = R"(
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_albedo;
layout(location = 3) in float a_indoor;
layout(location = 4) in int a_material;
uniform mat4 u_clip_from_model;
uniform vec3 u_origin;
#if SHADOWS
uniform mat4 u_shadow_from_model;  // shadow-map (s, t, depth)
uniform float u_normal_offset;     // metres, against shadow acne
out vec3 v_shadow;
#endif
#if ROVER_SHADOW
uniform mat4 u_rover_from_model;  // vehicle frame, for the rover's own shadow
out vec3 v_rover;
#endif
out vec2 v_uv;
out vec2 v_xy;
out vec3 v_normal;
out float v_albedo;
out float v_indoor;
flat out int v_material;
void main() {
  vec3 p = a_pos + u_origin;
  vec3 n = abs(a_normal);
  v_uv = n.z > 0.7 ? p.xy : (n.x > n.y ? p.yz : p.xz);
  v_xy = p.xy;
  v_normal = a_normal;
  v_albedo = a_albedo;
  v_indoor = a_indoor;
  v_material = a_material;
#if SHADOWS
  v_shadow = (u_shadow_from_model * vec4(a_pos + u_normal_offset * a_normal, 1.0)).xyz;
#endif
#if ROVER_SHADOW
  v_rover = (u_rover_from_model * vec4(a_pos, 1.0)).xyz;
#endif
  gl_Position = u_clip_from_model * vec4(a_pos, 1.0);
}
)";

constexpr const char* kFragmentShader = R"(
in vec2 v_uv;
in vec2 v_xy;
in vec3 v_normal;
in float v_albedo;
in float v_indoor;
flat in int v_material;
uniform sampler2DArray u_textures;
uniform vec3 u_sun_dir;
uniform float u_sun;
uniform float u_ambient;
uniform float u_indoor;
uniform float u_exposure;
uniform float u_noise_sigma;
uniform uint u_seed;
uniform float u_inv_fine;
uniform float u_inv_coarse;
uniform int u_num_shifts;
uniform vec4 u_shift_rect[64];  // kMaxTextureShifts
uniform vec2 u_shift_offset[64];
layout(location = 0) out vec4 frag;

uint hash(uint x) {
  x ^= x >> 16; x *= 0x7feb352du; x ^= x >> 15; x *= 0x846ca68bu; x ^= x >> 16;
  return x;
}
float gaussianNoise() {
  uint h = hash(uint(gl_FragCoord.x) + 4096u * uint(gl_FragCoord.y) + 0x9e3779b9u * u_seed);
  uint g = hash(h ^ 0x5bd1e995u);
  float s = float(h & 0xffffu) + float(h >> 16) + float(g & 0xffffu) + float(g >> 16);
  return (s / 65535.0 - 2.0) * 1.7320508;
}
#if SHADOWS
in vec3 v_shadow;
uniform sampler2DShadow u_shadow_map;
uniform float u_pcf;  // PCF tap offset, texture units
// Fraction of the sun seen: SHADOW_TAPS bilinear depth comparisons (PCF; one tap
// compares 2x2 texels, four at +-u_pcf cover 4x4). Straight-line code: in llvmpipe a
// loop around the lookups costs more than the lookups.
float sunVisible() {
  vec3 s = vec3(v_shadow.xy, clamp(v_shadow.z, 0.0, 1.0));
#if SHADOW_TAPS == 1
  return texture(u_shadow_map, s);
#else
  return 0.25 * (texture(u_shadow_map, s + vec3(-u_pcf, -u_pcf, 0.0)) +
                 texture(u_shadow_map, s + vec3(u_pcf, u_pcf, 0.0)) +
                 texture(u_shadow_map, s + vec3(u_pcf, -u_pcf, 0.0)) +
                 texture(u_shadow_map, s + vec3(-u_pcf, u_pcf, 0.0)));
#endif
}
#endif
#if ROVER_SHADOW
in vec3 v_rover;
uniform vec3 u_rover_inv_sun;  // 1 / (direction to the sun in the vehicle frame)
uniform vec3 u_rover_lo[3];
uniform vec3 u_rover_hi[3];
uniform float u_rover_penumbra;
// How much a rover box hides the sun: the sun's ray from the fragment (slab test in the
// vehicle frame) passes through the box for a chord of t_far - t_near metres.
float boxShade(vec3 lo, vec3 hi) {
  vec3 t1 = (lo - v_rover) * u_rover_inv_sun;
  vec3 t2 = (hi - v_rover) * u_rover_inv_sun;
  vec3 t_min = min(t1, t2);
  vec3 t_max = max(t1, t2);
  float t_near = max(max(t_min.x, t_min.y), max(t_min.z, 0.0));
  float t_far = min(min(t_max.x, t_max.y), t_max.z);
  return smoothstep(0.0, u_rover_penumbra, t_far - t_near);
}
float roverVisible() {
  float body = boxShade(u_rover_lo[0], u_rover_hi[0]);
  float mast = boxShade(u_rover_lo[1], u_rover_hi[1]);
  float head = boxShade(u_rover_lo[2], u_rover_hi[2]);
  return 1.0 - max(body, max(mast, head));
}
#endif
void main() {
  vec2 uv = v_uv;
  // Shifted gravel: only gravel surfaces whose world (x, y) lies in a shift rectangle
  // (walls, objects and other materials in the rectangle keep their texture).
  for (int i = 0; i < u_num_shifts && v_material == 1; ++i) {
    vec4 r = u_shift_rect[i];
    if (v_xy.x >= r.x && v_xy.y >= r.y && v_xy.x <= r.z && v_xy.y <= r.w) {
      uv += u_shift_offset[i];
      break;
    }
  }
  float layer = float(v_material);
  float fine = texture(u_textures, vec3(uv * u_inv_fine, layer)).r;
  vec2 uv2 = mat2(0.7986, 0.6018, -0.6018, 0.7986) * uv * u_inv_coarse + vec2(0.37, 0.61);
  float coarse = texture(u_textures, vec3(uv2, layer)).r;
  float reflectance = v_albedo * (0.6 * fine + 0.4 * coarse);
  vec3 n = normalize(v_normal);
  float direct = max(dot(n, u_sun_dir), 0.0);
#if SHADOWS
  if (direct > 0.0 && v_indoor < 1.0) direct *= sunVisible();
#endif
#if ROVER_SHADOW
  if (direct > 0.0 && v_indoor < 1.0) direct *= roverVisible();
#endif
  float outdoor = u_ambient + u_sun * direct;
  float indoor = u_indoor * (0.8 + 0.2 * n.z);
  float value = u_exposure * reflectance * mix(outdoor, indoor, v_indoor);
  if (u_noise_sigma > 0.0) value += u_noise_sigma * gaussianNoise() / 255.0;
  frag = vec4(clamp(value, 0.0, 1.0));
}
)";

std::uint32_t compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    throw std::runtime_error(std::string("sim renderer: shader compile failed: ") + log);
  }
  return shader;
}

constexpr const char* kDepthVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_clip_from_model;
void main() { gl_Position = u_clip_from_model * vec4(a_pos, 1.0); }
)";

constexpr const char* kDepthFragmentShader = R"(#version 330 core
void main() {}
)";

std::uint32_t link(const char* vertex_source, const char* fragment_source) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_source);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    glGetProgramInfoLog(program, sizeof(log), nullptr, log);
    throw std::runtime_error(std::string("sim renderer: shader link failed: ") + log);
  }
  return program;
}

}  // namespace

std::uint32_t buildSceneProgram(const SceneProgramOptions& options) {
  if (options.shadow_taps != 1 && options.shadow_taps != 4)
    throw std::invalid_argument("sim renderer: shadow taps must be 1 or 4, not " +
                                std::to_string(options.shadow_taps));
  const std::string header = "#version 330 core\n#define SHADOWS " +
                             std::to_string(options.shadows ? 1 : 0) + "\n#define ROVER_SHADOW " +
                             std::to_string(options.rover_shadow ? 1 : 0) +
                             "\n#define SHADOW_TAPS " + std::to_string(options.shadow_taps) + "\n";
  return link((header + kVertexShader).c_str(), (header + kFragmentShader).c_str());
}

std::uint32_t buildDepthProgram() { return link(kDepthVertexShader, kDepthFragmentShader); }

}  // namespace vtr::sim
