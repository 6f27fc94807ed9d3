#include "exact/exact_shading.h"

#include <array>
#include <stdexcept>

#include "cpu/quad_shading.h"

namespace sheen::exact {
namespace {

using Varyings = cpu::FragmentVaryings;

// Fragment 3 of a quad feeds no derivative (coarse differences use 0, 1 and
// 2, quad_textures.cpp), so only fragments 0 to 2 run; 0 is the sample.
constexpr unsigned kCentreFragment = 0x1;

Varyings vertex_varyings(const cpu::DrawState& draw, const glm::dvec3& attribute) {
  cpu::ShadedVertex v;
  draw.vertex->run(attribute, draw.uniforms, draw.variant, v);
  return v.varyings;
}

glm::dvec4 run_fragment(const cpu::DrawState& draw, const Varyings& v, cpu::QuadTextures& textures) {
  return draw.fragment->run(v.data(), draw.uniforms, draw.variant, textures);
}

void check_calls(int calls, int expected) {
  if (calls != expected) throw std::logic_error("exact renderer: texture calls in non-uniform control flow");
}

// The lockstep stages (cpu/quad_shading.h): every texture call resolved for
// the derivative fragments, the last one only for the centre; then the
// centre's colour.
glm::dvec4 run_quad(const cpu::DrawState& draw, const std::array<Varyings, 4>& v, cpu::QuadTextures& textures) {
  const int calls = cpu::run_texture_stages(draw, v, cpu::kDerivativeFragments, kCentreFragment, textures);
  textures.begin(calls, 0);
  const glm::dvec4 color = run_fragment(draw, v[0], textures);
  check_calls(textures.end(), calls);
  return color;
}

glm::dvec4 shade_hit(const ExactScene& scene, const SurfaceHit& hit, double x, double y, double step,
                     cpu::QuadTextures& textures) {
  const cpu::DrawState& draw = scene.draw(hit.surface);
  textures.bind(&draw.textures);
  if (draw.fragment->samplers == 0) {
    textures.begin(0, 0);
    const glm::dvec4 color = run_fragment(draw, vertex_varyings(draw, hit.attribute), textures);
    check_calls(textures.end(), 0);
    return color;
  }
  const std::array<Varyings, 4> v = {
      vertex_varyings(draw, hit.attribute), vertex_varyings(draw, scene.helper_attribute(hit, x + step, y)),
      vertex_varyings(draw, scene.helper_attribute(hit, x, y + step))};
  textures.set_derivative_scale(1.0 / step);
  return run_quad(draw, v, textures);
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
