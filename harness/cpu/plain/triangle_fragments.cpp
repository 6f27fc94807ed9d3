#include "cpu/plain/triangle_fragments.h"

#include <algorithm>

namespace sheen::cpu::plain {
namespace {

// Twice the signed area of (a, b, p) in 1/256^2 pixel: positive when p is
// left of a -> b, i.e. inside a counter-clockwise triangle. Exact in int64.
std::int64_t edge_function(const WindowVertex& a, const WindowVertex& b, std::int64_t px, std::int64_t py) {
  return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
}

// The tie rule for edge a -> b of a counter-clockwise triangle (y up): a
// left edge runs toward -y; a horizontal edge with the interior at greater
// y runs toward +x.
bool owns_centres_on_edge(const WindowVertex& a, const WindowVertex& b) {
  const std::int64_t dx = b.x - a.x, dy = b.y - a.y;
  return dy < 0 || (dy == 0 && dx > 0);
}

// Pixel p whose centre is at p * 256 + 128: the pixel range [first, last]
// of snapped coordinates [lo, hi], clamped to [0, size).
int first_pixel(std::int64_t lo) { return static_cast<int>(std::max<std::int64_t>(0, lo / kSubpixel - 1)); }
int end_pixel(std::int64_t hi, int size) { return static_cast<int>(std::min<std::int64_t>(size, hi / kSubpixel + 1)); }

}  // namespace

void rasterize_triangle(const RasterTriangle& t, int width, int height,
                        const std::function<void(const QuadFragments&)>& visit) {
  const std::array<WindowVertex, 3>& v = t.v;
  const double area2 = static_cast<double>(t.area2);
  // Edge i is the one opposite vertex i, from vertex i + 1 to vertex i + 2.
  std::array<bool, 3> owns{};
  for (int i = 0; i < 3; ++i) owns[i] = owns_centres_on_edge(v[(i + 1) % 3], v[(i + 2) % 3]);
  const auto [xlo, xhi] = std::minmax({v[0].x, v[1].x, v[2].x});
  const auto [ylo, yhi] = std::minmax({v[0].y, v[1].y, v[2].y});
  const int x0 = first_pixel(xlo) & ~1, x1 = end_pixel(xhi, width);
  const int y0 = first_pixel(ylo) & ~1, y1 = end_pixel(yhi, height);
  QuadFragments q;
  q.id = t.id;
  for (q.y = y0; q.y < y1; q.y += 2) {
    for (q.x = x0; q.x < x1; q.x += 2) {
      q.covered = 0;
      for (int f = 0; f < 4; ++f) {
        const int px = q.x + (f & 1), py = q.y + (f >> 1);
        const std::int64_t cx = px * kSubpixel + kSubpixel / 2, cy = py * kSubpixel + kSubpixel / 2;
        std::array<double, 3> abc;  // barycentric coordinates of the centre
        bool inside = px < width && py < height;
        for (int i = 0; i < 3; ++i) {
          const std::int64_t e = edge_function(v[(i + 1) % 3], v[(i + 2) % 3], cx, cy);
          inside = inside && (e > 0 || (e == 0 && owns[i]));
          abc[i] = static_cast<double>(e) / area2;
        }
        if (inside) q.covered |= 1u << f;
        // Equation 14.10: depth linear in window space; 14.9: perspective-correct weights.
        q.depth[f] = abc[0] * v[0].z + abc[1] * v[1].z + abc[2] * v[2].z;
        const double p0 = abc[0] * v[0].inv_w, p1 = abc[1] * v[1].inv_w, p2 = abc[2] * v[2].inv_w;
        const double sum = p0 + p1 + p2;
        q.weight[f] = {p0 / sum, p1 / sum, p2 / sum};
      }
      if (q.covered != 0) visit(q);
    }
  }
}

}  // namespace sheen::cpu::plain
