#include "cpu/quad_shading.h"

#include "cpu/interpolate.h"

namespace sheen::cpu {
namespace {

// Quads as the primitive hands them over: which fragments are covered,
// their depths, and per quad the three vertices whose varyings are
// interpolated (a line repeats one).
struct QuadInput {
  TileTarget::QuadPos at;
  unsigned mask = 0;
  Lanes depth{};
  std::array<std::array<std::uint32_t, 3>, kQuads> id{};
};

// 17.3.4: the covered fragments whose depth is less than the stored one.
unsigned depth_test(const QuadInput& q, const TileTarget& target) {
  return q.mask & lane_bits(q.depth < target.quad_depth(q.at));
}

// The lanes of quad q.
LaneMask quad_lanes(int q) { return lane_mask(0xFu << (q * kQuadLanes)); }

// The twin on the lanes' fragments with vertex weights `weights`; colour and
// depth of the `passed` ones written.
void shade(const QuadInput& q, unsigned passed, const DrawState& draw, const QuadWeights& weights, TileTarget& target,
           QuadTextures& textures, VaryingScratch& scratch) {
  QuadVaryings& varyings = scratch.for_draw(draw);  // the ones the twin does not read stay 0
  std::array<std::array<const double*, 3>, kQuads> v;  // each quad's vertices' varyings
  bool one_triangle = true;  // (vertex by vertex: std::array's == calls memcmp)
  for (std::size_t quad = 0; quad < kQuads; ++quad) {
    for (std::size_t j = 0; j < 3; ++j) {
      v[quad][j] = draw.vertices[q.id[quad][j]].varyings.data();
      one_triangle = one_triangle && q.id[quad][j] == q.id[0][j];
    }
  }
  const int count = draw.vertex->varying_count;
  if (one_triangle) {
    interpolate(weights, [&](int j, int i) { return v[0][j][i]; }, count, draw.fragment->varyings, varyings.data());
  } else {  // each quad its own triangle's vertices, the same operations lane by lane
    const auto per_quad = [&](int j, int i) {
      Lanes r = broadcast(v[0][j][i]);
      for (int quad = 1; quad < kQuads; ++quad) r = select(quad_lanes(quad), broadcast(v[quad][j][i]), r);
      return r;
    };
    interpolate(weights, per_quad, count, draw.fragment->varyings, varyings.data());
  }
  const glsl_quad::vec4 color = run_fragment_twin(draw, varyings, passed, textures);
  target.write_quad_color(q.at, passed, {color.x, color.y, color.z, color.w});
  target.set_quad_depth(q.at, passed, q.depth);
}

// Every quad's lanes: quad `from`'s.
template <std::size_t... K>
Lanes repeat_quad(const Lanes& v, int from, std::index_sequence<K...>) {
  if (from == 0) return __builtin_shufflevector(v, v, static_cast<int>(K % kQuadLanes)...);
  return __builtin_shufflevector(v, v, static_cast<int>(kLanes - kQuadLanes + K % kQuadLanes)...);
}
Lanes repeat_quad(const Lanes& v, int from) { return repeat_quad(v, from, std::make_index_sequence<kLanes>{}); }

// The first quad's lanes of `first`, the last quad's of quad `from` of `v`
// (two quads per lane vector).
Lanes join_quads(const Lanes& first, const Lanes& v, int from) {
  return select(quad_lanes(0), first, repeat_quad(v, from));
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

void QuadPairs::shade(const Quad& quad, const RasterTriangle& t, const DrawState& draw, TileTarget& target,
                      QuadTextures& textures, VaryingScratch& varyings) {
  const QuadWeights abc = barycentric(t, quad);
  QuadInput q{target.quad_pos(quad.x, quad.y), quad.mask, window_depth(t, abc), {}};
  q.id.fill(t.id);
  if (holding_ && (held_.draw != &draw || overlaps(q.at))) flush(target, textures, varyings);
  const unsigned passed = depth_test(q, target);
  if (passed == 0) return;
  const QuadWeights weights = perspective_weights(t, abc);
  int quads = 0, last = 0;  // quads with a passed fragment
  for (int i = 0; i < kQuads; ++i) {
    if (quad_bits(passed, i) != 0) ++quads, last = i;
  }
  if (kQuads == 1 || quads == kQuads) {
    cpu::shade(q, passed, draw, weights, target, textures, varyings);
    return;
  }
  const unsigned bits = quad_bits(passed, last);
  if (!holding_) {  // the quad waits in the first quad's lanes
    holding_ = true;
    held_.draw = &draw;
    held_.at = q.at.quad[static_cast<std::size_t>(last)];
    held_.passed = bits;
    held_.id = t.id;
    held_.depth = repeat_quad(q.depth, last);
    for (int j = 0; j < 3; ++j) held_.weights[j] = repeat_quad(weights[j], last);
    return;
  }
  holding_ = false;  // the held quad first, this one second
  ++paired_;
  QuadInput pair;
  pair.at.quad.front() = held_.at, pair.at.quad.back() = q.at.quad[static_cast<std::size_t>(last)];
  pair.id.front() = held_.id, pair.id.back() = t.id;
  pair.depth = join_quads(held_.depth, q.depth, last);
  QuadWeights w;
  for (int j = 0; j < 3; ++j) w[j] = join_quads(held_.weights[j], weights[j], last);
  cpu::shade(pair, held_.passed | (bits << kQuadLanes), draw, w, target, textures, varyings);
}

bool QuadPairs::overlaps(const TileTarget::QuadPos& at) const {
  for (const TileTarget::QuadSpot& s : at.quad) {
    if (s.x == held_.at.x && s.y == held_.at.y) return true;
  }
  return false;
}

void QuadPairs::flush(TileTarget& target, QuadTextures& textures, VaryingScratch& varyings) {
  if (!holding_) return;
  holding_ = false;
  // Alone: the other quad's lanes repeat it and shade nothing.
  QuadInput q{{}, 0, held_.depth, {}};
  q.at.quad.fill(held_.at);
  q.id.fill(held_.id);
  cpu::shade(q, held_.passed, *held_.draw, held_.weights, target, textures, varyings);
}

void shade_line_quad(int x, int y, unsigned mask, const RasterLine& line, const DrawState& draw,
                     TileTarget& target, QuadTextures& textures, VaryingScratch& varyings) {
  Lanes t{};
  for (int k = 0; k < kLanes; ++k) t[k] = line_parameter(line, x + lane_dx(k), y + lane_dy(k));
  QuadInput q{target.quad_pos(x, y), mask, (1.0 - t) * line.a.z + t * line.b.z, {}};
  q.id.fill({line.id[0], line.id[1], line.id[0]});
  const unsigned passed = depth_test(q, target);
  if (passed == 0) return;
  // 14.5.1: ((1 - t) f_a / w_a + t f_b / w_b) / ((1 - t) / w_a + t / w_b).
  const Lanes pa = (1.0 - t) * line.a.inv_w, pb = t * line.b.inv_w;
  shade(q, passed, draw, {pa / (pa + pb), pb / (pa + pb), broadcast(0.0)}, target, textures, varyings);
}

}  // namespace sheen::cpu
