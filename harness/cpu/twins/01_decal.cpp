// Twin of glsl/01_decal.frag.
#include "cpu/twins/torus_varyings.h"
#include "cpu/twins/twins.h"

namespace sheen::cpu {
namespace {

using namespace glsl_quad;

vec4 frag_main(const QuadVaryings& varyings, const DrawUniforms&, const TwinVariant&, QuadTextures& t) {
  const sampler2D decal{&t, kDecalUnit};
  const auto [normalMapTexCoord, lightDirection, halfAngle, eyeDirection, c0, c1, c2] = load_torus_varyings(varyings);

  return texture2D(decal, normalMapTexCoord);
}

}  // namespace

const FragmentTwin kDecal01 = {"01_decal.frag", frag_main, unit_bit(kDecalUnit), 1, kTexCoordVaryings};

}  // namespace sheen::cpu
