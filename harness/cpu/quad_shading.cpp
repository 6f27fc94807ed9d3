#include "cpu/quad_shading.h"

#include "cpu/interpolate.h"

namespace sheen::cpu {
namespace {

// A quad as the primitive hands it over: which fragments are covered, their
// depths, and the (up to three) vertices whose varyings are interpolated.
struct QuadInput {
  TileTarget::QuadPos at;
  unsigned mask = 0;
  Lanes depth{};
  std::array<std::uint32_t, 3> id{};
};

// 17.3.4: the covered fragments whose depth is less than the stored one.
unsigned depth_test(const QuadInput& q, const TileTarget& target) {
  return q.mask & lane_bits(q.depth < target.quad_depth(q.at));
}

// The twin on the quad's four fragments with vertex weights `weights`;
// colour and depth of the `passed` ones written.
void shade(const QuadInput& q, unsigned passed, const DrawState& draw, const QuadWeights& weights, TileTarget& target,
           QuadTextures& textures, VaryingScratch& scratch) {
  QuadVaryings& varyings = scratch.for_draw(draw);  // the ones the twin does not read stay 0
  interpolate(weights, draw.vertices[q.id[0]].varyings.data(), draw.vertices[q.id[1]].varyings.data(),
              draw.vertices[q.id[2]].varyings.data(), draw.vertex->varying_count, draw.fragment->varyings,
              varyings.data());
  const glsl_quad::vec4 color = run_fragment_twin(draw, varyings, passed, textures);
  target.write_quad_color(q.at, passed, {color.x, color.y, color.z, color.w});
  target.set_quad_depth(q.at, passed, q.depth);
}

}  // namespace

glsl_quad::vec4 run_fragment_twin(const DrawState& draw, const QuadVaryings& varyings, unsigned shaded,
                                  QuadTextures& textures) {
  textures.bind(&draw.textures);
  textures.begin_quad(shaded, draw.fragment->texture_calls);
  const glsl_quad::vec4 color = draw.fragment->run(varyings, draw.uniforms, draw.variant, textures);
  textures.end_quad();
  return color;
}

void shade_quad(const Quad& quad, const RasterTriangle& t, const DrawState& draw, TileTarget& target,
                QuadTextures& textures, VaryingScratch& varyings) {
  const QuadWeights abc = barycentric(t, quad);
  const QuadInput q{target.quad_pos(quad.x, quad.y), quad.mask, window_depth(t, abc), t.id};
  const unsigned passed = depth_test(q, target);
  if (passed == 0) return;
  shade(q, passed, draw, perspective_weights(t, abc), target, textures, varyings);
}

void shade_line_quad(int x, int y, unsigned mask, const RasterLine& line, const DrawState& draw,
                     TileTarget& target, QuadTextures& textures, VaryingScratch& varyings) {
  Lanes t{};
  for (int k = 0; k < kLanes; ++k) t[k] = line_parameter(line, x + lane_dx(k), y + lane_dy(k));
  const QuadInput q{target.quad_pos(x, y), mask, (1.0 - t) * line.a.z + t * line.b.z,
                    {line.id[0], line.id[1], line.id[0]}};
  const unsigned passed = depth_test(q, target);
  if (passed == 0) return;
  // 14.5.1: ((1 - t) f_a / w_a + t f_b / w_b) / ((1 - t) / w_a + t / w_b).
  const Lanes pa = (1.0 - t) * line.a.inv_w, pb = t * line.b.inv_w;
  shade(q, passed, draw, {pa / (pa + pb), pb / (pa + pb), broadcast(0.0)}, target, textures, varyings);
}

}  // namespace sheen::cpu
