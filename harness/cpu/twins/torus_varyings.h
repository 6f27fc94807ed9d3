#pragma once
// torus.vert's varyings, in declaration order, and their flattening into
// ShadedVertex::varyings (20 doubles) for interpolation: written per vertex
// (TorusVaryings), read per quad of fragments (TorusQuadVaryings).
#include "cpu/shaded_vertex.h"
#include "cpu/twins/glsl.h"
#include "cpu/twins/glsl_quad.h"
#include "cpu/twins/twin.h"

namespace sheen::cpu {

struct TorusVaryings {
  glsl::vec2 normalMapTexCoord{0.0};
  glsl::vec3 lightDirection{0.0};
  glsl::vec3 halfAngle{0.0};
  glsl::vec3 eyeDirection{0.0};
  glsl::vec3 c0{0.0}, c1{0.0}, c2{0.0};
};

struct TorusQuadVaryings {
  glsl_quad::vec2 normalMapTexCoord;
  glsl_quad::vec3 lightDirection;
  glsl_quad::vec3 halfAngle;
  glsl_quad::vec3 eyeDirection;
  glsl_quad::vec3 c0, c1, c2;
};

inline constexpr int kTorusVaryingCount = 20;

// The fields' varyings, for FragmentTwin::varyings.
inline constexpr unsigned kTexCoordVaryings = 0x3u;              // normalMapTexCoord
inline constexpr unsigned kLightDirectionVaryings = 0x7u << 2;   // lightDirection
inline constexpr unsigned kHalfAngleVaryings = 0x7u << 5;        // halfAngle
inline constexpr unsigned kEyeDirectionVaryings = 0x7u << 8;     // eyeDirection
inline constexpr unsigned kSurfaceFrameVaryings = 0x1FFu << 11;  // c0, c1, c2
// What fragmentHalfAngle reads, in any HalfAngleMode.
inline constexpr unsigned kHalfAngleInputVaryings = kLightDirectionVaryings | kHalfAngleVaryings | kEyeDirectionVaryings;
static_assert(kTorusVaryingCount <= kMaxVaryings);

void store_varyings(const TorusVaryings& v, double* out);

// Inline: every quad of the torus passes through here.
inline TorusQuadVaryings load_torus_varyings(const QuadVaryings& in) {
  auto v3 = [&](int i) { return glsl_quad::vec3(in[i], in[i + 1], in[i + 2]); };
  return {{in[0], in[1]}, v3(2), v3(5), v3(8), v3(11), v3(14), v3(17)};
}

}  // namespace sheen::cpu
