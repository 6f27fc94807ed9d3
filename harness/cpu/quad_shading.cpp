#include "cpu/quad_shading.h"

#include <stdexcept>

#include "cpu/interpolate.h"

namespace sheen::cpu {
namespace {

using Varyings = FragmentVaryings;

// A quad as the primitive hands it over: which fragments are covered, their
// depths, and the (up to three) vertices whose varyings are interpolated.
struct QuadInput {
  int x = 0, y = 0;
  unsigned mask = 0;
  std::array<double, 4> depth{};
  std::array<std::uint32_t, 3> id{};
};

void fail_control_flow() {
  throw std::logic_error("CPU reference: texture calls in non-uniform control flow");
}

glm::dvec4 run_twin(const DrawState& draw, const Varyings& varyings, QuadTextures& textures) {
  return draw.fragment->run(varyings.data(), draw.uniforms, draw.variant, textures);
}

// 17.3.4: the covered fragments whose depth is less than the stored one.
unsigned depth_test(const QuadInput& q, Framebuffer& fb) {
  unsigned passed = 0;
  for (int k = 0; k < 4; ++k) {
    if ((q.mask & (1u << k)) && q.depth[k] < fb.depth(q.x + (k & 1), q.y + (k >> 1))) passed |= 1u << k;
  }
  return passed;
}

// Which fragments need varyings (and twin runs): the derivative fragments
// and the shaded ones when the twin samples textures, else only the shaded.
// An unshaded fragment 3 is left out: nothing it computes reaches a
// derivative or a pixel.
unsigned needs_varyings(const DrawState& draw, unsigned passed) {
  return draw.fragment->samplers != 0 ? (kDerivativeFragments | passed) : passed;
}

// `weights(k)` gives fragment k's perspective-correct vertex weights.
template <class Weights>
void shade(const QuadInput& q, unsigned passed, const DrawState& draw, Weights&& weights, Framebuffer& fb,
           QuadTextures& textures) {
  const unsigned interpolated = needs_varyings(draw, passed);
  const int count = draw.vertex->varying_count;
  std::array<Varyings, 4> varyings;
  for (int k = 0; k < 4; ++k) {
    if ((interpolated & (1u << k)) == 0) continue;
    interpolate(weights(k), draw.vertices[q.id[0]].varyings.data(), draw.vertices[q.id[1]].varyings.data(),
                draw.vertices[q.id[2]].varyings.data(), count, varyings[k].data());
  }
  textures.bind(&draw.textures);
  const int stages =
      draw.fragment->samplers != 0 ? run_texture_stages(draw, varyings, interpolated, passed, textures) : 0;
  for (int k = 0; k < 4; ++k) {
    if ((passed & (1u << k)) == 0) continue;
    textures.begin(stages, k);
    const glm::dvec4 color = run_twin(draw, varyings[k], textures);
    if (textures.end() != stages) fail_control_flow();
    fb.write_color(q.x + (k & 1), q.y + (k >> 1), color);
    fb.depth(q.x + (k & 1), q.y + (k >> 1)) = q.depth[k];
  }
}

}  // namespace

int run_texture_stages(const DrawState& draw, const std::array<Varyings, 4>& varyings, unsigned needed,
                       unsigned shaded, QuadTextures& textures) {
  int calls = -1;
  for (int stage = 0; calls < 0 || stage < calls; ++stage) {
    for (int k = 0; k < 4; ++k) {
      if ((needed & (1u << k)) == 0) continue;
      textures.begin(stage, k);
      run_twin(draw, varyings[k], textures);
      const int n = textures.end();
      if (calls < 0) calls = n;
      if (n != calls) fail_control_flow();
    }
    if (calls == 0) break;
    textures.resolve(stage, stage + 1 < calls ? needed : shaded);
  }
  return calls;
}

void shade_quad(const Quad& quad, const RasterTriangle& t, const DrawState& draw, Framebuffer& fb,
                QuadTextures& textures) {
  QuadInput q{quad.x, quad.y, quad.mask, {}, t.id};
  std::array<std::array<double, 3>, 4> abc;
  for (int k = 0; k < 4; ++k) {
    abc[k] = barycentric(t, quad.edge[k]);
    q.depth[k] = window_depth(t, abc[k]);
  }
  const unsigned passed = depth_test(q, fb);
  if (passed == 0) return;
  shade(q, passed, draw, [&](int k) { return perspective_weights(t, abc[k]); }, fb, textures);
}

void shade_line_quad(int x, int y, unsigned mask, const RasterLine& line, const DrawState& draw,
                     Framebuffer& fb, QuadTextures& textures) {
  QuadInput q{x, y, mask, {}, {line.id[0], line.id[1], line.id[0]}};
  std::array<double, 4> t{};
  for (int k = 0; k < 4; ++k) {
    t[k] = line_parameter(line, x + (k & 1), y + (k >> 1));
    q.depth[k] = (1.0 - t[k]) * line.a.z + t[k] * line.b.z;
  }
  const unsigned passed = depth_test(q, fb);
  if (passed == 0) return;
  auto weights = [&](int k) {
    // 14.5.1: ((1 - t) f_a / w_a + t f_b / w_b) / ((1 - t) / w_a + t / w_b).
    const double pa = (1.0 - t[k]) * line.a.inv_w, pb = t[k] * line.b.inv_w;
    return std::array<double, 3>{pa / (pa + pb), pb / (pa + pb), 0.0};
  };
  shade(q, passed, draw, weights, fb, textures);
}

}  // namespace sheen::cpu
