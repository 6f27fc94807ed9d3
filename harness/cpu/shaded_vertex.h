#pragma once
// A vertex after the vertex twin: its clip-space position and its varyings,
// flattened to doubles in the order the twin declares them.
#include <array>

#include <glm/glm.hpp>

namespace sheen::cpu {

// torus.vert sends 20 floats (vec2 + 6 x vec3); the internal programs fewer.
inline constexpr int kMaxVaryings = 20;

struct ShadedVertex {
  glm::dvec4 clip{0.0};                   // gl_Position
  std::array<double, kMaxVaryings> varyings{};
};

}  // namespace sheen::cpu
