#include "exact/exact_shading.h"

#include <array>

#include "cpu/quad_shading.h"

namespace sheen::exact {
namespace {

using Varyings = std::array<double, cpu::kMaxVaryings>;

// Fragment 3 of a quad feeds no derivative (coarse differences use 0, 1 and
// 2, quad_textures.h), so lane 3 repeats lane 0; lane 0 is the sample.
constexpr unsigned kCentreFragment = 0x1;

Varyings vertex_varyings(const cpu::DrawState& draw, const glm::dvec3& attribute) {
  cpu::ShadedVertex v;
  draw.vertex->run(attribute, draw.uniforms, draw.variant, v);
  return v.varyings;
}

// The quad's fragments 0, 1, 2 (and 0 again as 3) as lanes.
cpu::QuadVaryings quad_varyings(const Varyings& centre, const Varyings& right, const Varyings& up) {
  cpu::QuadVaryings q;
  for (std::size_t i = 0; i < q.size(); ++i) {
    for (int h = 0; h < cpu::kQuads; ++h) {  // every quad of the lanes alike
      q[i][h * cpu::kQuadLanes] = centre[i], q[i][h * cpu::kQuadLanes + 1] = right[i];
      q[i][h * cpu::kQuadLanes + 2] = up[i], q[i][h * cpu::kQuadLanes + 3] = centre[i];
    }
  }
  return q;
}

glm::dvec4 shade_hit(const ExactScene& scene, const SurfaceHit& hit, double x, double y, double step,
                     cpu::QuadTextures& textures) {
  const cpu::DrawState& draw = scene.draw(hit.surface);
  const Varyings centre = vertex_varyings(draw, hit.attribute);
  const bool samples = draw.fragment->samplers != 0;
  // Without texture calls the helpers change nothing: lanes 1 and 2 repeat the centre.
  const cpu::QuadVaryings v =
      samples ? quad_varyings(centre, vertex_varyings(draw, scene.helper_attribute(hit, x + step, y)),
                              vertex_varyings(draw, scene.helper_attribute(hit, x, y + step)))
              : quad_varyings(centre, centre, centre);
  textures.set_derivative_scale(1.0 / step);
  const cpu::glsl_quad::vec4 c = cpu::run_fragment_twin(draw, v, kCentreFragment, textures);
  return {c.x[0], c.y[0], c.z[0], c.w[0]};
}

double clamp_unit(double c) { return c > 0.0 ? (c < 1.0 ? c : 1.0) : 0.0; }  // NaN -> 0

}  // namespace

glm::dvec4 shade_sample(const ExactScene& scene, double x, double y, double step, cpu::QuadTextures& textures) {
  const SurfaceHit hit = scene.trace(x, y);
  glm::dvec4 color = hit.surface == Surface::none ? scene.background() : shade_hit(scene, hit, x, y, step, textures);
  if (scene.clamps_colour()) {
    for (int c = 0; c < 4; ++c) color[c] = clamp_unit(color[c]);
  }
  return color;
}

}  // namespace sheen::exact
