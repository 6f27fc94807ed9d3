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

// A named fault (grade/fault_space.h): one wrong line a student writes,
// modelled where the twin computes that term so that the grader can tell
// a known mistake from an unknown one. none is the reference. Faults of the
// scene's inputs (no ambient, hard-coded radii) are overrides of the Scene
// there and change no twin.
enum class TwinFault {
  none,
  no_specular_guard,         // blinn() without the N.L > 0 test (or with N.L == 0)
  light_unnormalised,        // L = lightDirection, not normalised per fragment
  normal_map_not_unpacked,   // N = normalize(texel), without 2 c - 1
  reflection_mirrored,       // reflect(eyeDirection, N): the eye vector's sign
  reflection_along_normal,   // the cube map looked up along N: not view-dependent
  no_object_to_world,        // the reflection left in object space
  decal_added_unlit,         // task 6: lighting + decal, not lighting x decal
  surface_point_m_position,  // torus.vert: toLight and toEye from M * position
  inward_normals,            // torus.vert: c2 = -N
  decal_1x1,                 // torus.vert: normalMapTexCoord = parametric
  no_ambient,                // scene input: the material's ambient 0
  hard_coded_radii,          // scene input: torusInfo ignored, R = 1.5, r = 0.5
};

// Its stable name: the rubric's key and part of a variant golden's cache key.
inline const char* twin_fault_key(TwinFault fault) {
  switch (fault) {
    case TwinFault::none: return "none";
    case TwinFault::no_specular_guard: return "no_specular_guard";
    case TwinFault::light_unnormalised: return "light_unnormalised";
    case TwinFault::normal_map_not_unpacked: return "normal_map_not_unpacked";
    case TwinFault::reflection_mirrored: return "reflection_mirrored";
    case TwinFault::reflection_along_normal: return "reflection_along_normal";
    case TwinFault::no_object_to_world: return "no_object_to_world";
    case TwinFault::decal_added_unlit: return "decal_added_unlit";
    case TwinFault::surface_point_m_position: return "surface_point_m_position";
    case TwinFault::inward_normals: return "inward_normals";
    case TwinFault::decal_1x1: return "decal_1x1";
    case TwinFault::no_ambient: return "no_ambient";
    case TwinFault::hard_coded_radii: return "hard_coded_radii";
  }
  return "none";
}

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
  // Not an accepted variant: the fault a variant golden models, if any.
  TwinFault fault = TwinFault::none;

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
