#include "cpu/line_rasterizer.h"

#include <algorithm>
#include <cstdlib>

namespace sheen::cpu {
namespace {

constexpr std::int64_t kHalf = kSubpixel / 2;  // 1/2 pixel

std::int64_t centre(int pixel) { return pixel * kSubpixel + kHalf; }

// floor(a / b) for b > 0.
std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}

// Is the perturbed point (x - eps, y - eps^2) inside pixel (i, j)'s diamond?
// On the boundary the eps term decides: inside iff the point lies right of
// the centre (with dx = 0 the point moves out).
bool in_diamond(std::int64_t x, std::int64_t y, int i, int j) {
  const std::int64_t dx = x - centre(i), dy = y - centre(j);
  const std::int64_t l1 = std::abs(dx) + std::abs(dy);
  return l1 < kHalf || (l1 == kHalf && dx > 0);
}

// Whether centre coordinate c lies in the range of the perturbed ends
// p - e, q - e (e > 0 infinitesimal): p <= c < q, or q <= c < p.
bool crossed(std::int64_t p, std::int64_t q, std::int64_t c) {
  return p < q ? (p <= c && c < q) : (q <= c && c < p);
}

void add_if_exits(const RasterLine& l, int i, int j, const PixelRect& rect, std::vector<glm::ivec2>& out) {
  if (i < rect.x0 || i >= rect.x1 || j < rect.y0 || j >= rect.y1) return;
  if (in_diamond(l.b.x, l.b.y, i, j)) return;  // ends inside: never exits
  out.emplace_back(i, j);
}

// x-major: the diamond whose vertical diagonal the segment crosses in each
// column. At y exactly between two rows the perturbed line passes above if
// it rises, below otherwise (y(xc + eps) - eps^2).
void x_major(const RasterLine& l, const PixelRect& rect, std::vector<glm::ivec2>& out) {
  const std::int64_t dx = l.b.x - l.a.x, dy = l.b.y - l.a.y;
  const int first = static_cast<int>(floor_div(std::min(l.a.x, l.b.x) - kHalf, kSubpixel));
  const int last = static_cast<int>(floor_div(std::max(l.a.x, l.b.x) - kHalf, kSubpixel)) + 1;
  for (int i = std::max(first, rect.x0); i <= std::min(last, rect.x1 - 1); ++i) {
    const std::int64_t xc = centre(i);
    if (!crossed(l.a.x, l.b.x, xc)) continue;
    // y(xc) = a.y + (xc - a.x) dy / dx = num / den, den > 0.
    const std::int64_t den = dx > 0 ? dx : -dx;
    const std::int64_t num = (l.a.y * dx + (xc - l.a.x) * dy) * (dx > 0 ? 1 : -1);
    std::int64_t j = floor_div(num, den * kSubpixel);
    const bool on_boundary = num == j * den * kSubpixel;
    const bool rising = (dy > 0) == (dx > 0) && dy != 0;
    if (on_boundary && !rising) --j;
    add_if_exits(l, i, static_cast<int>(j), rect, out);
  }
}

// y-major: likewise per row; at x exactly between two columns the perturbed
// line passes to the left (x(yc + eps^2) - eps).
void y_major(const RasterLine& l, const PixelRect& rect, std::vector<glm::ivec2>& out) {
  const std::int64_t dx = l.b.x - l.a.x, dy = l.b.y - l.a.y;
  const int first = static_cast<int>(floor_div(std::min(l.a.y, l.b.y) - kHalf, kSubpixel));
  const int last = static_cast<int>(floor_div(std::max(l.a.y, l.b.y) - kHalf, kSubpixel)) + 1;
  for (int j = std::max(first, rect.y0); j <= std::min(last, rect.y1 - 1); ++j) {
    const std::int64_t yc = centre(j);
    if (!crossed(l.a.y, l.b.y, yc)) continue;
    const std::int64_t den = dy > 0 ? dy : -dy;
    const std::int64_t num = (l.a.x * dy + (yc - l.a.y) * dx) * (dy > 0 ? 1 : -1);
    std::int64_t i = floor_div(num, den * kSubpixel);
    if (num == i * den * kSubpixel) --i;  // on the boundary: the left column
    add_if_exits(l, static_cast<int>(i), j, rect, out);
  }
}

}  // namespace

std::optional<RasterLine> setup_line(const WindowVertex& a, const WindowVertex& b,
                                     const std::array<std::uint32_t, 2>& id, int width, int height) {
  if (a.x == b.x && a.y == b.y) return std::nullopt;
  RasterLine l{a, b, id, {}, 0};
  const auto pixel = [](std::int64_t v) { return static_cast<int>(floor_div(v, kSubpixel)); };
  l.bounds.x0 = std::max(0, pixel(std::min(a.x, b.x)) - 1);
  l.bounds.y0 = std::max(0, pixel(std::min(a.y, b.y)) - 1);
  l.bounds.x1 = std::min(width, pixel(std::max(a.x, b.x)) + 2);
  l.bounds.y1 = std::min(height, pixel(std::max(a.y, b.y)) + 2);
  if (l.bounds.x0 >= l.bounds.x1 || l.bounds.y0 >= l.bounds.y1) return std::nullopt;
  return l;
}

void line_fragments(const RasterLine& l, const PixelRect& rect, std::vector<glm::ivec2>& out) {
  out.clear();
  const std::int64_t dx = l.b.x - l.a.x, dy = l.b.y - l.a.y;
  // The diamond the segment starts in: it is exited (unless the segment
  // also ends there). One of the four pixels around p_a holds it, if any.
  const int i0 = static_cast<int>(floor_div(l.a.x - kHalf, kSubpixel));
  const int j0 = static_cast<int>(floor_div(l.a.y - kHalf, kSubpixel));
  for (int j = j0; j <= j0 + 1; ++j) {
    for (int i = i0; i <= i0 + 1; ++i) {
      if (in_diamond(l.a.x, l.a.y, i, j)) add_if_exits(l, i, j, rect, out);
    }
  }
  if (std::abs(dx) >= std::abs(dy)) x_major(l, rect, out);
  else y_major(l, rect, out);
  // By 2x2 quad, then pixel, so that a quad's fragments are adjacent.
  std::sort(out.begin(), out.end(), [](const glm::ivec2& p, const glm::ivec2& q) {
    const int pq = p.y >> 1, qq = q.y >> 1;
    if (pq != qq) return pq < qq;
    if ((p.x >> 1) != (q.x >> 1)) return (p.x >> 1) < (q.x >> 1);
    return p.y != q.y ? p.y < q.y : p.x < q.x;
  });
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

double line_parameter(const RasterLine& l, int px, int py) {
  const std::int64_t dx = l.b.x - l.a.x, dy = l.b.y - l.a.y;
  const std::int64_t dot = (centre(px) - l.a.x) * dx + (centre(py) - l.a.y) * dy;
  return static_cast<double>(dot) / static_cast<double>(dx * dx + dy * dy);
}

}  // namespace sheen::cpu
