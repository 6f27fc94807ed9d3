// Twin of glsl/06_bump_lit.frag.
#include "cpu/twins/course_uniforms.h"
#include "cpu/twins/shader_functions.h"
#include "cpu/twins/torus_varyings.h"
#include "cpu/twins/twins.h"

namespace sheen::cpu {
namespace {

using namespace glsl_quad;

vec4 frag_main(const QuadVaryings& varyings, const DrawUniforms& u, const TwinVariant& variant, QuadTextures& t) {
  const auto [LMa, LMd, LMs, shininess] = lighting(u);
  const sampler2D normalMap{&t, kNormalMapUnit};
  const sampler2D decal{&t, kDecalUnit};
  const auto [normalMapTexCoord, lightDirection, halfAngle, eyeDirection, c0, c1, c2] = load_torus_varyings(varyings);

  vec3 N = unpackNormal(texture2D(normalMap, normalMapTexCoord), variant);
  vec3 L = fragmentLight(lightDirection, variant);
  vec3 H = fragmentHalfAngle(lightDirection, halfAngle, eyeDirection, variant);
  vec3 D = vec3(texture2D(decal, normalMapTexCoord));
  real NdotL = dot(N, L);
  real diffuse = max(NdotL, 0.0);
  real specular = blinn(specularGuard(NdotL, variant), dot(N, H), shininess, t.shaded());
  // The decal multiplies diffuse always, ambient and specular per variant;
  // the reference's grouping is kept so that its bits do not change.
  vec3 lit = variant.decal_modulates_ambient ? (vec3(LMa) + vec3(LMd) * diffuse) * D
                                             : vec3(LMa) + vec3(LMd) * diffuse * D;
  vec3 highlight = vec3(LMs) * specular * (variant.decal_modulates_specular ? D : vec3(1.0));
  if (variant.fault == TwinFault::decal_added_unlit) lit = vec3(LMa) + vec3(LMd) * diffuse + D;
  return vec4(lit + highlight, 1.0);
}

}  // namespace

const FragmentTwin kBumpLit06 = {"06_bump_lit.frag", frag_main,
                                 unit_bit(kNormalMapUnit) | unit_bit(kDecalUnit), 2,
                                 kTexCoordVaryings | kHalfAngleInputVaryings};

}  // namespace sheen::cpu
