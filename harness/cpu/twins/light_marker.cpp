// Twins of internal_shaders::kMarkerVert and kMarkerFrag.
#include "cpu/twins/twins.h"

namespace sheen::cpu {
namespace {

using namespace glsl;

void marker_vert(const glm::dvec3& attribute, const DrawUniforms& u, const TwinVariant&,
                 ShadedVertex& out) {
  const vec3 position = attribute;
  const mat4 modelViewProjection = u.mvp;

  out.clip = modelViewProjection * vec4(position, 1.0);
}

vec4 marker_frag(const double*, const DrawUniforms& u, const TwinVariant&, QuadTextures&) {
  const vec3 color = u.frame->light_color;

  return vec4(color, 1.0);
}

}  // namespace

const VertexTwin kMarkerVert = {"light_marker.vert (internal)", marker_vert, 0};
const FragmentTwin kMarkerFrag = {"light_marker.frag (internal)", marker_frag, 0};

}  // namespace sheen::cpu
