#include "cpu/quad_textures.h"

#include <stdexcept>
#include <string>

#include "cpu/plain/quad_texture_calls.h"
#include "cpu/quad_sampler.h"
#include "cpu/texture_sampler.h"

namespace sheen::cpu {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::logic_error("CPU reference: " + what); }

// Lane k's coordinates as one vector.
glm::dvec2 lane(const QuadCoord2& c, int k) { return {c[0][k], c[1][k]}; }

// Coarse derivatives, one per quad (rasterizer.h's fragment order).
template <class Coord>
auto ddx(const Coord& c, int quad, double scale) {
  return (lane(c, quad * kQuadLanes + 1) - lane(c, quad * kQuadLanes)) * scale;
}
template <class Coord>
auto ddy(const Coord& c, int quad, double scale) {
  return (lane(c, quad * kQuadLanes + 2) - lane(c, quad * kQuadLanes)) * scale;
}

// Each quad's coarse derivatives of c in its lanes: fragment 1 - fragment 0
// and fragment 2 - fragment 0, times scale (the same operations as ddx and
// ddy above).
QuadCoord3 quad_ddx_lanes(const QuadCoord3& c, double scale) {
  QuadCoord3 r;
  for (int i = 0; i < 3; ++i) r[i] = (quad_lane<1>(c[i]) - quad_lane<0>(c[i])) * scale;
  return r;
}
QuadCoord3 quad_ddy_lanes(const QuadCoord3& c, double scale) {
  QuadCoord3 r;
  for (int i = 0; i < 3; ++i) r[i] = (quad_lane<2>(c[i]) - quad_lane<0>(c[i])) * scale;
  return r;
}

}  // namespace

void QuadTextures::end_quad() const {
  if (made_ != calls_) {
    fail("a twin made " + std::to_string(made_) + " texture calls, its FragmentTwin declares " +
         std::to_string(calls_));
  }
}

unsigned QuadTextures::next_call_fragments() {
  const int k = made_++;
  if (k >= calls_) fail("a twin makes more texture calls than its FragmentTwin declares");
  return k + 1 < calls_ ? (derivative_fragments(shaded_) | shaded_) : shaded_;
}

QuadColor QuadTextures::texture2D(int unit, const QuadCoord2& st, int channels) {
  const unsigned fragments = next_call_fragments();
  const auto u = static_cast<std::size_t>(unit);
  const MipChain* mips = u < textures_->unit2d.size() ? textures_->unit2d[u] : nullptr;
  if (mips == nullptr) fail("2D texture unit not bound");
  if (sampler_ == Sampler::plain) return plain::texture_2d_fragments(*mips, st, fragments, derivative_scale_, model_);
  // One level of detail serves the four fragments.
  const Image8& level0 = mips->levels[0];
  std::array<double, kQuads> lambda{};
  int sampled = 0;  // a quad that is sampled
  for (int q = 0; q < kQuads; ++q) {
    if (quad_bits(fragments, q) != 0) {
      sampled = q;
      lambda[q] = filter_lambda({level0.width, level0.height}, ddx(st, q, derivative_scale_),
                                ddy(st, q, derivative_scale_), model_);
    }
  }
  for (int q = 0; q < kQuads; ++q) {  // a quad not sampled reads another's levels (one level for the lanes)
    if (quad_bits(fragments, q) == 0) lambda[q] = lambda[sampled];
  }
  return sample_mipmapped_quad(*mips, Wrap::repeat, st, lambda, fragments, model_, channels);
}

QuadColor QuadTextures::textureCube(int /*unit*/, const QuadCoord3& direction, int channels) {
  const unsigned fragments = next_call_fragments();
  if (textures_->cube == nullptr) fail("cube map unit not bound");  // the only cube unit
  if (sampler_ == Sampler::plain)
    return plain::texture_cube_fragments(*textures_->cube, direction, fragments, derivative_scale_, model_);
  const QuadCoord3 dx = quad_ddx_lanes(direction, derivative_scale_);
  const QuadCoord3 dy = quad_ddy_lanes(direction, derivative_scale_);
  return sample_cube_quad(*textures_->cube, direction, dx, dy, fragments, model_, channels);
}

}  // namespace sheen::cpu
