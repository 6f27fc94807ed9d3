// Twin of glsl/06_bump_lit.frag.
#include "cpu/twins/course_uniforms.h"
#include "cpu/twins/shader_functions.h"
#include "cpu/twins/torus_varyings.h"
#include "cpu/twins/twins.h"

namespace sheen::cpu {
namespace {

using namespace glsl;

vec4 frag_main(const double* varyings, const DrawUniforms& u, const TwinVariant&, QuadTextures& t) {
  const auto [LMa, LMd, LMs, shininess] = lighting(u);
  const sampler2D normalMap{&t, kNormalMapUnit};
  const sampler2D decal{&t, kDecalUnit};
  const auto [normalMapTexCoord, lightDirection, halfAngle, eyeDirection, c0, c1, c2] = load_torus_varyings(varyings);

  vec3 N = safeNormalize(2.0 * vec3(texture2D(normalMap, normalMapTexCoord)) - 1.0);
  vec3 L = safeNormalize(lightDirection);
  vec3 H = safeNormalize(halfAngle);
  vec3 D = vec3(texture2D(decal, normalMapTexCoord));
  double NdotL = dot(N, L);
  double diffuse = max(NdotL, 0.0);
  double specular = blinn(NdotL, dot(N, H), shininess);
  return vec4((vec3(LMa) + vec3(LMd) * diffuse) * D + vec3(LMs) * specular, 1.0);
}

}  // namespace

const FragmentTwin kBumpLit06 = {"06_bump_lit.frag", frag_main,
                                 unit_bit(kNormalMapUnit) | unit_bit(kDecalUnit)};

}  // namespace sheen::cpu
