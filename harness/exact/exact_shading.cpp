#include "exact/exact_shading.h"

#include <array>

#include "cpu/plain/fragment_quad.h"

namespace sheen::exact {
namespace {

using Varyings = cpu::plain::FragmentVaryings;

// Fragment 3 of a quad feeds no derivative (coarse differences use 0, 1 and
// 2, quad_textures.h), so it repeats fragment 0; fragment 0 is the sample.
constexpr unsigned kCentreFragment = 0x1;

Varyings vertex_varyings(const cpu::DrawState& draw, const glm::dvec3& attribute) {
  cpu::ShadedVertex v;
  draw.vertex->run(attribute, draw.uniforms, draw.variant, v);
  return v.varyings;
}

glm::dvec4 shade_hit(const ExactScene& scene, const SurfaceHit& hit, double x, double y, double step,
                     cpu::QuadTextures& textures) {
  const cpu::DrawState& draw = scene.draw(hit.surface);
  const Varyings centre = vertex_varyings(draw, hit.attribute);
  const bool samples = draw.fragment->samplers != 0;
  // Without texture calls the helpers change nothing: fragments 1 and 2 repeat the centre.
  const std::array<Varyings, 4> quad =
      samples ? std::array<Varyings, 4>{centre, vertex_varyings(draw, scene.helper_attribute(hit, x + step, y)),
                                        vertex_varyings(draw, scene.helper_attribute(hit, x, y + step)), centre}
              : std::array<Varyings, 4>{centre, centre, centre, centre};
  textures.set_derivative_scale(1.0 / step);
  return cpu::plain::run_twin_on_quad(draw, quad, kCentreFragment, textures)[0];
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
