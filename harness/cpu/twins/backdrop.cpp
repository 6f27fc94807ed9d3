// Twins of internal_shaders::kBackdropVert and kBackdropFrag.
#include "cpu/twins/twins.h"

namespace sheen::cpu {
namespace {

void backdrop_vert(const glm::dvec3& attribute, const DrawUniforms& u, const TwinVariant&,
                   ShadedVertex& out) {
  using namespace glsl;
  const vec3 position = attribute;
  const mat4 viewProjection = u.mvp;

  vec3 direction = position;
  out.clip = viewProjection * vec4(position, 1.0);
  for (int i = 0; i < 3; ++i) out.varyings[i] = direction[i];
}

glsl_quad::vec4 backdrop_frag(const QuadVaryings& varyings, const DrawUniforms&, const TwinVariant&,
                              QuadTextures& t) {
  using namespace glsl_quad;
  const samplerCube envmap{&t, kEnvmapUnit};
  const vec3 direction = vec3(varyings[0], varyings[1], varyings[2]);

  return vec4(vec3(textureCube(envmap, direction)), 1.0);
}

}  // namespace

const VertexTwin kBackdropVert = {"backdrop.vert (internal)", backdrop_vert, 3};
const FragmentTwin kBackdropFrag = {"backdrop.frag (internal)", backdrop_frag, unit_bit(kEnvmapUnit), 1, 0x7u};

}  // namespace sheen::cpu
