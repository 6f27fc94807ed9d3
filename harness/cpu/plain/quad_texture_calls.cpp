#include "cpu/plain/quad_texture_calls.h"

#include "cpu/plain/cube_map.h"
#include "cpu/plain/texture_filter.h"

namespace sheen::cpu::plain {
namespace {

template <std::size_t N>
glm::vec<N, double> fragment(const std::array<Lanes, N>& coord, int lane) {
  glm::vec<N, double> v;
  for (std::size_t i = 0; i < N; ++i) v[static_cast<glm::length_t>(i)] = coord[i][lane];
  return v;
}

// Lane k's quad's fragment f.
int quad_fragment(int lane, int f) { return lane / kQuadLanes * kQuadLanes + f; }

template <std::size_t N>
glm::vec<N, double> ddx(const std::array<Lanes, N>& coord, int lane, double scale) {
  return (fragment(coord, quad_fragment(lane, 1)) - fragment(coord, quad_fragment(lane, 0))) * scale;
}
template <std::size_t N>
glm::vec<N, double> ddy(const std::array<Lanes, N>& coord, int lane, double scale) {
  return (fragment(coord, quad_fragment(lane, 2)) - fragment(coord, quad_fragment(lane, 0))) * scale;
}

void store(QuadColor& out, int lane, const glm::dvec4& rgba) {
  for (int c = 0; c < 4; ++c) out[static_cast<std::size_t>(c)][lane] = rgba[c];
}

}  // namespace

QuadColor texture_2d_fragments(const MipChain& mips, const QuadCoord2& st, unsigned fragments, double derivative_scale,
                               TextureModel model) {
  QuadColor out{};
  for (int k = 0; k < kLanes; ++k) {
    if ((fragments & (1u << k)) == 0) continue;
    store(out, k, texture_2d(mips, Wrap::repeat, fragment(st, k), ddx(st, k, derivative_scale),
                             ddy(st, k, derivative_scale), model));
  }
  return out;
}

QuadColor texture_cube_fragments(const CubeMips& mips, const QuadCoord3& direction, unsigned fragments,
                                 double derivative_scale, TextureModel model) {
  QuadColor out{};
  for (int k = 0; k < kLanes; ++k) {
    if ((fragments & (1u << k)) == 0) continue;
    store(out, k, texture_cube(mips, fragment(direction, k), ddx(direction, k, derivative_scale),
                               ddy(direction, k, derivative_scale), model));
  }
  return out;
}

}  // namespace sheen::cpu::plain
