// Twin of glsl/09_combo.frag.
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
  const samplerCube envmap{&t, kEnvmapUnit};
  const mat3 objectToWorld = u.frame->object_to_world;
  const auto [normalMapTexCoord, lightDirection, halfAngle, eyeDirection, c0, c1, c2] = load_torus_varyings(varyings);

  vec3 N = unpackNormal(texture2D(normalMap, normalMapTexCoord), variant);
  vec3 L = fragmentLight(lightDirection, variant);
  vec3 H = fragmentHalfAngle(lightDirection, halfAngle, eyeDirection, variant);
  real NdotL = dot(N, L);
  real diffuse = max(NdotL, 0.0);
  real specular = blinn(specularGuard(NdotL, variant), dot(N, H), shininess, t.shaded());
  vec3 R = reflectedEye(eyeDirection, N, variant);
  vec3 world = reflectionWorld(objectToWorld, mat3(c0, c1, c2), R, variant);
  vec3 reflection = vec3(textureCube(envmap, world));
  return vec4(0.5 * (vec3(LMa) + vec3(LMd) * diffuse) + 0.5 * vec3(LMs) * specular + 0.6 * reflection, 1.0);
}

}  // namespace

const FragmentTwin kCombo09 = {"09_combo.frag", frag_main,
                               unit_bit(kNormalMapUnit) | unit_bit(kEnvmapUnit), 2,
                               kTexCoordVaryings | kHalfAngleInputVaryings | kEyeDirectionVaryings | kSurfaceFrameVaryings};

}  // namespace sheen::cpu
