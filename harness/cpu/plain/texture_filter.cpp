#include "cpu/plain/texture_filter.h"

#include <algorithm>
#include <cmath>

#include "cpu/plain/level_of_detail.h"

namespace sheen::cpu::plain {
namespace {

// A filter weight in [0, 1] on the 1/256 grid (TextureModel::filter_unorm8:
// 8.14.2 leaves the filter's precision to the implementation).
double weight(double x, TextureModel model) {
  return model == TextureModel::filter_unorm8 ? std::floor(x * 256.0 + 0.5) / 256.0 : x;
}

// 8.14.2's wrap of an integral texel coordinate x: REPEAT takes x mod size,
// CLAMP_TO_EDGE clamps to [0, size - 1].
int wrap_texel(double x, int size, Wrap wrap) {
  if (wrap == Wrap::repeat) {
    const int i = static_cast<int>(x - size * std::floor(x / size));
    return i >= size ? 0 : i;  // x / size rounded up to an integer: the mod is size
  }
  return x < 0.0 ? 0 : x > size - 1 ? size - 1 : static_cast<int>(x);
}

glm::dvec4 round_to_unorm8(const glm::dvec4& v) {
  glm::dvec4 r;
  for (int c = 0; c < 4; ++c) r[c] = std::floor(std::clamp(v[c], 0.0, 1.0) * 255.0 + 0.5) * (1.0 / 255.0);
  return r;
}

}  // namespace

glm::dvec4 bilinear(const Image8& level, Wrap wrap, const glm::dvec2& st, TextureModel model) {
  const double u = st.s * level.width - 0.5, v = st.t * level.height - 0.5;
  // Beyond 2^52 texels a double has no fraction left (and NaN has no texel):
  // such a lookup reads 0 (kMaxTexelCoordinate).
  if (!(std::abs(u) < kMaxTexelCoordinate && std::abs(v) < kMaxTexelCoordinate)) return glm::dvec4(0.0);
  const double fu = std::floor(u), fv = std::floor(v);
  const double a = weight(u - fu, model), b = weight(v - fv, model);
  const int i0 = wrap_texel(fu, level.width, wrap), i1 = wrap_texel(fu + 1.0, level.width, wrap);
  const int j0 = wrap_texel(fv, level.height, wrap), j1 = wrap_texel(fv + 1.0, level.height, wrap);
  const double w00 = (1.0 - a) * (1.0 - b), w10 = a * (1.0 - b), w01 = (1.0 - a) * b, w11 = a * b;
  glm::dvec4 r(0.0, 0.0, 0.0, 1.0);
  for (int c = 0; c < level.channels; ++c) {
    r[c] = (w00 * level.at(i0, j0, c) + w10 * level.at(i1, j0, c) + w01 * level.at(i0, j1, c) +
            w11 * level.at(i1, j1, c)) *
           (1.0 / 255.0);
  }
  return r;
}

glm::dvec4 mipmapped(const MipChain& mips, Wrap wrap, const glm::dvec2& st, double lambda, TextureModel model) {
  const int q = static_cast<int>(mips.levels.size()) - 1;
  glm::dvec4 filtered;
  if (!(lambda > 0.0)) {  // also NaN
    filtered = bilinear(mips.levels[0], wrap, st, model);
  } else if (lambda >= q) {
    filtered = bilinear(mips.levels[static_cast<std::size_t>(q)], wrap, st, model);
  } else {
    const double d1 = std::floor(lambda);
    const double f = weight(lambda - d1, model);
    const auto level = static_cast<std::size_t>(d1);
    const glm::dvec4 t1 = bilinear(mips.levels[level], wrap, st, model);
    const glm::dvec4 t2 = bilinear(mips.levels[level + 1], wrap, st, model);
    filtered = (1.0 - f) * t1 + f * t2;
  }
  return model == TextureModel::filter_unorm8 ? round_to_unorm8(filtered) : filtered;
}

glm::dvec4 texture_2d(const MipChain& mips, Wrap wrap, const glm::dvec2& st, const glm::dvec2& dst_dx,
                      const glm::dvec2& dst_dy, TextureModel model) {
  const Image8& level0 = mips.levels[0];
  const glm::dvec2 size0(level0.width, level0.height);
  return mipmapped(mips, wrap, st, level_of_detail(size0, dst_dx, dst_dy, model), model);
}

}  // namespace sheen::cpu::plain
