// Twin of glsl/02_diffuse.frag.
#include "cpu/twins/course_uniforms.h"
#include "cpu/twins/shader_functions.h"
#include "cpu/twins/torus_varyings.h"
#include "cpu/twins/twins.h"

namespace sheen::cpu {
namespace {

using namespace glsl_quad;

vec4 frag_main(const QuadVaryings& varyings, const DrawUniforms& u, const TwinVariant& variant, QuadTextures&) {
  const auto [LMa, LMd, LMs, shininess] = lighting(u);
  const auto [normalMapTexCoord, lightDirection, halfAngle, eyeDirection, c0, c1, c2] = load_torus_varyings(varyings);

  vec3 L = fragmentLight(lightDirection, variant);
  real diffuse = max(L.z, 0.0);
  return vec4(vec3(LMa) + vec3(LMd) * diffuse, 1.0);
}

}  // namespace

const FragmentTwin kDiffuse02 = {"02_diffuse.frag", frag_main, 0, 0, kLightDirectionVaryings};

}  // namespace sheen::cpu
