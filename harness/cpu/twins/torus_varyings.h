#pragma once
// torus.vert's varyings, in declaration order, and their flattening into
// ShadedVertex::varyings (20 doubles) for interpolation.
#include "cpu/shaded_vertex.h"
#include "cpu/twins/glsl.h"

namespace sheen::cpu {

struct TorusVaryings {
  glsl::vec2 normalMapTexCoord{0.0};
  glsl::vec3 lightDirection{0.0};
  glsl::vec3 halfAngle{0.0};
  glsl::vec3 eyeDirection{0.0};
  glsl::vec3 c0{0.0}, c1{0.0}, c2{0.0};
};

inline constexpr int kTorusVaryingCount = 20;
static_assert(kTorusVaryingCount <= kMaxVaryings);

void store_varyings(const TorusVaryings& v, double* out);
TorusVaryings load_torus_varyings(const double* in);

}  // namespace sheen::cpu
