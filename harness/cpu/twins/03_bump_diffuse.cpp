// Twin of glsl/03_bump_diffuse.frag.
#include "cpu/twins/course_uniforms.h"
#include "cpu/twins/shader_functions.h"
#include "cpu/twins/torus_varyings.h"
#include "cpu/twins/twins.h"

namespace sheen::cpu {
namespace {

using namespace glsl_quad;

vec4 frag_main(const QuadVaryings& varyings, const DrawUniforms& u, const TwinVariant&, QuadTextures& t) {
  const auto [LMa, LMd, LMs, shininess] = lighting(u);
  const sampler2D normalMap{&t, kNormalMapUnit};
  const auto [normalMapTexCoord, lightDirection, halfAngle, eyeDirection, c0, c1, c2] = load_torus_varyings(varyings);

  // [0,1] texel -> [-1,1] normal; renormalised after filtering.
  vec3 N = safeNormalize(2.0 * vec3(texture2D(normalMap, normalMapTexCoord)) - 1.0);
  vec3 L = safeNormalize(lightDirection);
  real diffuse = max(dot(N, L), 0.0);
  return vec4(vec3(LMa) + vec3(LMd) * diffuse, 1.0);
}

}  // namespace

const FragmentTwin kBumpDiffuse03 = {"03_bump_diffuse.frag", frag_main, unit_bit(kNormalMapUnit), 1,
                                     kTexCoordVaryings | kLightDirectionVaryings};

}  // namespace sheen::cpu
