#pragma once
// Triangle rasterisation as GL 4.5 compatibility spec 14.6.1 reads, one
// 2x2 quad of fragments at a time (the plain reference). A fragment is
// produced for each pixel whose centre (x + 1/2, y + 1/2) lies inside the
// triangle, decided by exact edge functions on the snapped window
// coordinates (1/256 pixel, rasterizer.h's WindowVertex). A centre on an
// edge belongs to the triangle only if the edge is a left edge or a
// horizontal edge with the interior at greater window y (the top-left rule
// of Mesa's rasterisers with y = window y; docs/reference.md, "The tie
// rule"). Barycentric coordinates are the edge values over twice the area
// (defined for helper fragments outside the triangle too: the plane's
// extrapolated values); depth is linear in them (equation 14.10), varyings
// perspective-correct (equation 14.9).
#include <array>
#include <cstdint>
#include <functional>

#include "cpu/rasterizer.h"

namespace sheen::cpu::plain {

// The four fragments of the quad at (x, y) (even): fragment f is pixel
// (x + (f & 1), y + (f >> 1)).
struct QuadFragments {
  int x = 0, y = 0;
  unsigned covered = 0;                          // bit f: produced, and inside the viewport
  std::array<double, 4> depth{};                 // z_w
  std::array<std::array<double, 3>, 4> weight{};  // equation 14.9's weights of the three vertices
  std::array<std::uint32_t, 3> id{};             // the vertices, in their draw's vertex pool
};

// Calls visit for each quad of the width x height viewport with a covered
// fragment. `t` is set up (counter-clockwise, area2 > 0: setup_triangle);
// only its vertices, ids and area are read.
void rasterize_triangle(const RasterTriangle& t, int width, int height,
                        const std::function<void(const QuadFragments&)>& visit);

}  // namespace sheen::cpu::plain
