// Twin of glsl/08_bump_reflection.frag.
#include "cpu/twins/shader_functions.h"
#include "cpu/twins/torus_varyings.h"
#include "cpu/twins/twins.h"

namespace sheen::cpu {
namespace {

using namespace glsl_quad;

vec4 frag_main(const QuadVaryings& varyings, const DrawUniforms& u, const TwinVariant& variant, QuadTextures& t) {
  const samplerCube envmap{&t, kEnvmapUnit};
  const sampler2D normalMap{&t, kNormalMapUnit};
  const mat3 objectToWorld = u.frame->object_to_world;
  const auto [normalMapTexCoord, lightDirection, halfAngle, eyeDirection, c0, c1, c2] = load_torus_varyings(varyings);

  vec3 N = unpackNormal(texture2D(normalMap, normalMapTexCoord), variant);
  vec3 R = reflectedEye(eyeDirection, N, variant);
  vec3 world = reflectionWorld(objectToWorld, mat3(c0, c1, c2), R, variant);
  return vec4(vec3(textureCube(envmap, world)), 1.0);
}

}  // namespace

const FragmentTwin kBumpReflection08 = {"08_bump_reflection.frag", frag_main,
                                        unit_bit(kEnvmapUnit) | unit_bit(kNormalMapUnit), 2,
                                        kTexCoordVaryings | kEyeDirectionVaryings | kSurfaceFrameVaryings};

}  // namespace sheen::cpu
