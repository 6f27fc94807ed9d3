// Twin of glsl/04_specular.frag.
#include "cpu/twins/course_uniforms.h"
#include "cpu/twins/shader_functions.h"
#include "cpu/twins/torus_varyings.h"
#include "cpu/twins/twins.h"

namespace sheen::cpu {
namespace {

using namespace glsl_quad;

vec4 frag_main(const QuadVaryings& varyings, const DrawUniforms& u, const TwinVariant& variant, QuadTextures& t) {
  const auto [LMa, LMd, LMs, shininess] = lighting(u);
  const auto [normalMapTexCoord, lightDirection, halfAngle, eyeDirection, c0, c1, c2] = load_torus_varyings(varyings);

  vec3 L = safeNormalize(lightDirection);
  vec3 H = fragmentHalfAngle(lightDirection, halfAngle, eyeDirection, variant);
  real specular = blinn(specularGuard(L.z, variant), H.z, shininess, t.shaded());
  return vec4(vec3(LMs) * specular, 1.0);
}

}  // namespace

const FragmentTwin kSpecular04 = {"04_specular.frag", frag_main, 0, 0, kHalfAngleInputVaryings};

}  // namespace sheen::cpu
