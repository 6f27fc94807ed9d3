#pragma once
// The interface between the CPU pipeline and the C++ twins of the GLSL
// programs. A vertex twin maps one attribute value to gl_Position and the
// flattened varyings; a fragment twin maps the interpolated varyings to
// gl_FragColor. Both read their uniforms from DrawUniforms (computed once
// by make_scene_frame) and take a TwinVariant.
#include <glm/glm.hpp>

#include "cpu/quad_textures.h"
#include "cpu/shaded_vertex.h"
#include "scene/scene_frame.h"

namespace sheen::cpu {

// Texture units (original-harness.md, "Shader interface").
inline constexpr int kNormalMapUnit = 0;
inline constexpr int kDecalUnit = 1;
inline constexpr int kHeightFieldUnit = 2;
inline constexpr int kEnvmapUnit = 3;

// Accepted variants of the reference behaviour (a later issue adds decal
// orientation, per-fragment half angle, ...). Empty: the reference.
struct TwinVariant {};

struct DrawUniforms {
  const SceneFrame* frame = nullptr;
  // gl_ModelViewProjectionMatrix (torus), viewProjection (backdrop) or
  // modelViewProjection (light marker).
  glm::dmat4 mvp{1.0};
};

using VertexShaderFn = void (*)(const glm::dvec3& attribute, const DrawUniforms& u,
                                const TwinVariant& variant, ShadedVertex& out);
using FragmentShaderFn = glm::dvec4 (*)(const double* varyings, const DrawUniforms& u,
                                        const TwinVariant& variant, QuadTextures& textures);

struct VertexTwin {
  const char* file;   // "torus.vert"
  VertexShaderFn run;
  int varying_count;  // doubles in ShadedVertex::varyings
};

struct FragmentTwin {
  const char* file;    // "06_bump_lit.frag"
  FragmentShaderFn run;
  unsigned samplers;   // bit u: reads texture unit u
};

inline constexpr unsigned unit_bit(int unit) { return 1u << unit; }

}  // namespace sheen::cpu
