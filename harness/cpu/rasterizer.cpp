#include "cpu/rasterizer.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

namespace sheen::cpu {
namespace {

// floor(a / 256): an arithmetic shift (C++20 defines >> of a negative
// value so), without the two int64 divisions of a general floor division.
std::int64_t floor_div_subpixel(std::int64_t a) {
  static_assert(kSubpixel == std::int64_t{1} << kSubpixelBits);
  return a >> kSubpixelBits;
}

// Pixel range whose centres p * 256 + 128 lie in [lo, hi], half-open.
std::pair<int, int> centre_range(std::int64_t lo, std::int64_t hi, int size) {
  const std::int64_t half = kSubpixel / 2;
  const std::int64_t first = floor_div_subpixel(lo - half + kSubpixel - 1);
  const std::int64_t last = floor_div_subpixel(hi - half);
  return {static_cast<int>(std::clamp<std::int64_t>(first, 0, size)),
          static_cast<int>(std::clamp<std::int64_t>(last + 1, 0, size))};
}

std::int64_t snap(double window) {
  return std::llround(window * static_cast<double>(kSubpixel));
}

}  // namespace

WindowVertex to_window(const glm::dvec4& clip, int width, int height) {
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;  // 13.6: normalised device coordinates
  WindowVertex w;
  w.x = snap((ndc.x + 1.0) * width / 2.0);
  w.y = snap((ndc.y + 1.0) * height / 2.0);
  w.z = (ndc.z + 1.0) / 2.0;
  w.inv_w = 1.0 / clip.w;
  return w;
}

std::optional<RasterTriangle> setup_triangle(const std::array<WindowVertex, 3>& v,
                                             const std::array<std::uint32_t, 3>& id, int width,
                                             int height) {
  RasterTriangle t;
  t.v = v;
  t.id = id;
  t.area2 = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y);
  if (t.area2 == 0) return std::nullopt;
  if (t.area2 < 0) {  // clockwise: swap two vertices (and their varyings)
    std::swap(t.v[1], t.v[2]);
    std::swap(t.id[1], t.id[2]);
    t.area2 = -t.area2;
  }
  for (int i = 0; i < 3; ++i) {
    const WindowVertex& a = t.v[(i + 1) % 3];
    const WindowVertex& b = t.v[(i + 2) % 3];
    const std::int64_t dx = b.x - a.x, dy = b.y - a.y;
    // Counter-clockwise with y up: a left edge runs toward -y; a horizontal
    // edge with the interior at greater y runs toward +x.
    t.owns_ties[i] = dy < 0 || (dy == 0 && dx > 0);
  }
  const auto [xlo, xhi] = std::minmax({t.v[0].x, t.v[1].x, t.v[2].x});
  const auto [ylo, yhi] = std::minmax({t.v[0].y, t.v[1].y, t.v[2].y});
  std::tie(t.bounds.x0, t.bounds.x1) = centre_range(xlo, xhi, width);
  std::tie(t.bounds.y0, t.bounds.y1) = centre_range(ylo, yhi, height);
  if (t.bounds.x0 >= t.bounds.x1 || t.bounds.y0 >= t.bounds.y1) return std::nullopt;
  return t;
}

}  // namespace sheen::cpu
