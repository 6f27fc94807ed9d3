#pragma once
// The interface between the CPU pipeline and the C++ twins of the GLSL
// programs. A vertex twin maps one attribute value to gl_Position and the
// flattened varyings; a fragment twin maps the interpolated varyings of a
// 2x2 quad's four fragments to their gl_FragColor, all four in lockstep
// (glsl_quad.h). Both read their uniforms from DrawUniforms (computed once
// by make_scene_frame) and take a TwinVariant.
#include <array>

#include <glm/glm.hpp>

#include "cpu/lanes.h"
#include "cpu/quad_textures.h"
#include "cpu/shaded_vertex.h"
#include "cpu/twins/glsl_quad.h"
#include "scene/scene_frame.h"

namespace sheen::cpu {

// Texture units (original-harness.md, "Shader interface").
inline constexpr int kNormalMapUnit = 0;
inline constexpr int kDecalUnit = 1;
inline constexpr int kHeightFieldUnit = 2;
inline constexpr int kEnvmapUnit = 3;

// How the half-angle vector reaches the fragment (assignment, task 4).
enum class HalfAngleMode {
  per_vertex,            // choice A: n(toLight) + n(toEye) per vertex (the reference)
  per_fragment,          // choice B: n(L) + n(E) from the interpolated directions
  unnormalised_average,  // "the average of the light vector and view vector", literally
};

// The points the assignment leaves open (original-harness.md, last section;
// docs/grading.md, "Accepted variants"). Every field's default is the
// reference, so a default TwinVariant renders the committed goldens.
//
struct TwinVariant {
  // normalMapTexCoord = (s_sign 6u, t_sign 2v), or (t_sign 2v, s_sign 6u)
  // when swap_uv: the factor signs and order of the decal's tiling.
  int s_sign = -1;
  int t_sign = 1;
  bool swap_uv = false;
  // c0 = x_sign (-T), c1 = y_sign B: the normal map's x and y axes against
  // the surface frame (the light and eye vectors follow M).
  int tangent_x_sign = 1;
  int tangent_y_sign = 1;
  HalfAngleMode half_angle = HalfAngleMode::per_vertex;
  // Task 6: which terms the decal colour multiplies (diffuse always).
  bool decal_modulates_ambient = true;
  bool decal_modulates_specular = false;

  bool operator==(const TwinVariant&) const = default;
};

struct DrawUniforms {
  const SceneFrame* frame = nullptr;
  // gl_ModelViewProjectionMatrix (torus), viewProjection (backdrop) or
  // modelViewProjection (light marker).
  glm::dmat4 mvp{1.0};
};

using VertexShaderFn = void (*)(const glm::dvec3& attribute, const DrawUniforms& u,
                                const TwinVariant& variant, ShadedVertex& out);
// A quad's interpolated varyings: varying i of fragment k is [i][k].
using QuadVaryings = std::array<Lanes, kMaxVaryings>;

using FragmentShaderFn = glsl_quad::vec4 (*)(const QuadVaryings& varyings, const DrawUniforms& u,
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
  int texture_calls;   // per run, the same in every run (uniform control flow)
  // Bit i: the twin (in any TwinVariant) reads varying i. Only these are
  // interpolated (the others read 0), as a GLSL compiler drops the unused.
  unsigned varyings;
};

inline constexpr unsigned unit_bit(int unit) { return 1u << unit; }

}  // namespace sheen::cpu
