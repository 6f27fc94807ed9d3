#include "cpu/plain/fragment_quad.h"

namespace sheen::cpu::plain {

std::array<glm::dvec4, 4> run_twin_on_quad(const DrawState& draw, const std::array<FragmentVaryings, 4>& varyings,
                                           unsigned shaded, QuadTextures& textures) {
  QuadVaryings lanes;
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    for (int k = 0; k < kLanes; ++k) lanes[i][k] = varyings[static_cast<std::size_t>(k % kQuadLanes)][i];
  }
  textures.bind(&draw.textures);
  textures.begin_quad(shaded & 0xFu, draw.fragment->texture_calls);
  const glsl_quad::vec4 c = draw.fragment->run(lanes, draw.uniforms, draw.variant, textures);
  textures.end_quad();
  std::array<glm::dvec4, 4> colors;
  for (int f = 0; f < 4; ++f) colors[static_cast<std::size_t>(f)] = {c.x[f], c.y[f], c.z[f], c.w[f]};
  return colors;
}

}  // namespace sheen::cpu::plain
