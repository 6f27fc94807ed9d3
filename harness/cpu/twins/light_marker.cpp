// Twins of internal_shaders::kMarkerVert and kMarkerFrag.
#include "cpu/twins/twins.h"

namespace sheen::cpu {
namespace {

void marker_vert(const glm::dvec3& attribute, const DrawUniforms& u, const TwinVariant&,
                 ShadedVertex& out) {
  using namespace glsl;
  const vec3 position = attribute;
  const mat4 modelViewProjection = u.mvp;

  out.clip = modelViewProjection * vec4(position, 1.0);
}

glsl_quad::vec4 marker_frag(const QuadVaryings&, const DrawUniforms& u, const TwinVariant&, QuadTextures&) {
  using namespace glsl_quad;
  const vec3 color = u.frame->light_color;

  return vec4(color, 1.0);
}

}  // namespace

const VertexTwin kMarkerVert = {"light_marker.vert (internal)", marker_vert, 0};
const FragmentTwin kMarkerFrag = {"light_marker.frag (internal)", marker_frag, 0, 0, 0};

}  // namespace sheen::cpu
