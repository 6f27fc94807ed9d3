#pragma once
// Triangle rasterisation, GL 4.5 compatibility spec 14.6.1: a fragment is
// produced for each pixel whose centre (x + 1/2, y + 1/2) lies inside the
// triangle. Window coordinates are snapped to kSubpixelBits fractional bits
// (round to nearest), as real implementations do, and coverage is decided by
// exact int64 edge functions, so two triangles sharing an edge agree on every
// pixel centre. Ties (a centre exactly on an edge) follow the top-left rule
// of D3D and of Mesa's rasterisers, applied with y = window y (Mesa renders
// to a framebuffer object with its row 0 at window y = 0 and treats row 0 as
// the top): a centre on an edge belongs to the triangle only if that edge
// is a left edge (interior to its right) or a horizontal edge whose interior
// lies at greater window y. In the picture as shown (row 0 = top, window y
// flipped) that is a bottom-left rule. Either winding is accepted (no
// culling): triangles are reordered to counter-clockwise, which changes no
// varying.
#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <utility>

#include <glm/glm.hpp>

#include "cpu/lanes.h"

namespace sheen::cpu {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixel = std::int64_t{1} << kSubpixelBits;  // 256 per pixel

// A vertex after the perspective divide and the viewport transform (13.6.1).
struct WindowVertex {
  std::int64_t x = 0, y = 0;  // x_w, y_w in 1/256 pixel, snapped
  double z = 0.0;             // z_w in [0,1] (default depth range)
  double inv_w = 0.0;         // 1 / w_c, for perspective-correct varyings
};

// Perspective divide and viewport transform, 13.6.1 (viewport (0, 0, width,
// height), depth range [0, 1]): x_w = (x_d + 1) width / 2, y_w = (y_d + 1)
// height / 2, z_w = (z_d + 1) / 2; x_w, y_w rounded to the nearest 1/256.
WindowVertex to_window(const glm::dvec4& clip, int width, int height);

// Half-open pixel rectangle [x0, x1) x [y0, y1) in window coordinates.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct RasterTriangle {
  std::array<WindowVertex, 3> v;       // counter-clockwise
  std::array<std::uint32_t, 3> id{};  // the vertices' indices in their draw's vertex pool
  std::int64_t area2 = 0;             // twice the area, in 1/256^2 pixel, > 0
  std::array<bool, 3> owns_ties{};    // edge i (opposite vertex i) is top or left
  PixelRect bounds;                   // pixels whose centres can be inside, in the viewport
  std::uint32_t draw = 0;             // which draw call it belongs to
};

// Orders the vertices counter-clockwise and prepares the edges. nullopt for a
// triangle of zero area after snapping (it produces no fragment) or one that
// covers no pixel centre of the width x height viewport.
std::optional<RasterTriangle> setup_triangle(const std::array<WindowVertex, 3>& v,
                                             const std::array<std::uint32_t, 3>& id, int width,
                                             int height);

// A block of kQuads 2x2 quads side by side at (x, y), x a multiple of
// kBlockPixels, y even (lanes.h). In each quad fragment f is pixel
// (x' + (f & 1), y + (f >> 1)): 0 and 1 on the lower row, 2 and 3 on the
// upper one; lane k is fragment k % 4 of quad k / 4 (lane_dx, lane_dy).
// Lane k of edge[i] is edge function i at the centre of lane k's fragment
// (so its barycentric coordinate i is edge[i][k] / area2); it is defined for
// helper fragments too. The edge values are integers below 2^53 in magnitude
// (window coordinates inside the guard band, centres inside a viewport of at
// most 16384 pixels: |e| < 2^52.4), so the doubles hold them exactly.
struct Quad {
  int x = 0, y = 0;
  unsigned mask = 0;  // bit k: lane k's fragment is covered and inside the rectangle
  std::array<Lanes, 3> edge{};
};

// Edge function i at the centre of pixel (px, py).
inline std::int64_t edge_at(const RasterTriangle& t, int i, int px, int py) {
  const WindowVertex& a = t.v[(i + 1) % 3];
  const WindowVertex& b = t.v[(i + 2) % 3];
  const std::int64_t cx = px * kSubpixel + kSubpixel / 2;
  const std::int64_t cy = py * kSubpixel + kSubpixel / 2;
  // Positive on the left of a -> b, i.e. inside a counter-clockwise triangle.
  return (b.x - a.x) * (cy - a.y) - (b.y - a.y) * (cx - a.x);
}

// True if a centre with edge values e is covered (tie rule included).
inline bool covers(const RasterTriangle& t, const std::array<std::int64_t, 3>& e) {
  for (int i = 0; i < 3; ++i) {
    if (e[i] < 0 || (e[i] == 0 && !t.owns_ties[i])) return false;
  }
  return true;
}

// The blocks [n0, n1) of a row that can have a covered fragment, n counting
// blocks from the row's first. Edge i at block n's lane 0 is
// row[i] + n * step[i]; the block's largest value of it adds `slack[i]`.
// Where that largest value is negative for some edge no fragment of the
// block is covered, so leaving such blocks out visits exactly the blocks
// with a non-empty mask. Exact integer arithmetic.
inline std::pair<std::int64_t, std::int64_t> coverable_quads(const std::array<std::int64_t, 3>& row,
                                                             const std::array<std::int64_t, 3>& step,
                                                             const std::array<std::int64_t, 3>& slack,
                                                             std::int64_t count) {
  std::int64_t n0 = 0, n1 = count;
  for (int i = 0; i < 3; ++i) {
    const std::int64_t top = row[i] + slack[i], s = step[i];  // top + n s >= 0 needed
    if (s == 0) {
      if (top < 0) return {0, 0};
    } else if (s > 0) {
      n0 = std::max(n0, top >= 0 ? 0 : (-top + s - 1) / s);  // ceil(-top / s)
    } else {
      if (top < 0) return {0, 0};
      n1 = std::min(n1, top / -s + 1);  // floor(top / -s) + 1
    }
  }
  return {n0, std::max(n0, n1)};
}

// Bits k of the lanes of the block at (x, y) whose column, or row, lies
// inside rect; a fragment is inside rect if both of its are.
inline unsigned quad_columns_inside(const PixelRect& rect, int x) {
  unsigned bits = 0;
  for (int k = 0; k < kLanes; ++k) bits |= (x + lane_dx(k) >= rect.x0 && x + lane_dx(k) < rect.x1) ? 1u << k : 0u;
  return bits;
}
inline unsigned quad_rows_inside(const PixelRect& rect, int y) {
  unsigned bits = 0;
  for (int k = 0; k < kLanes; ++k) bits |= (y + lane_dy(k) >= rect.y0 && y + lane_dy(k) < rect.y1) ? 1u << k : 0u;
  return bits;
}

// Calls visit(const Quad&) for each block of kQuads quads of `rect` (at x a
// multiple of kBlockPixels) that has a covered fragment, bottom to top, left
// to right.
template <class Visit>
void for_each_quad(const RasterTriangle& t, const PixelRect& rect, Visit&& visit) {
  const int x0 = std::max(rect.x0, t.bounds.x0), x1 = std::min(rect.x1, t.bounds.x1);
  const int y0 = std::max(rect.y0, t.bounds.y0), y1 = std::min(rect.y1, t.bounds.y1);
  if (x0 >= x1 || y0 >= y1) return;
  const int qx0 = x0 & ~(kBlockPixels - 1), qy0 = y0 & ~1;
  const std::int64_t blocks_per_row = (x1 - qx0 + kBlockPixels - 1) / kBlockPixels;
  std::array<std::int64_t, 3> base{}, step_x{}, step_y{}, slack{}, block_step{};
  std::array<Lanes, 3> lane_offset{};  // lane k's edge values minus lane 0's
  // covers() on integral edge values: e > 0, or e >= 0 where the edge owns
  // its ties, i.e. e > -1/2 (one comparison per edge).
  std::array<double, 3> above{};
  for (int i = 0; i < 3; ++i) {
    base[i] = edge_at(t, i, qx0, qy0);
    step_x[i] = edge_at(t, i, qx0 + 1, qy0) - base[i];
    step_y[i] = edge_at(t, i, qx0, qy0 + 1) - base[i];
    block_step[i] = kBlockPixels * step_x[i];
    slack[i] = (kBlockPixels - 1) * std::max<std::int64_t>(step_x[i], 0) + std::max<std::int64_t>(step_y[i], 0);
    for (int k = 0; k < kLanes; ++k) {
      lane_offset[i][k] = static_cast<double>(lane_dx(k) * step_x[i] + lane_dy(k) * step_y[i]);
    }
    above[i] = t.owns_ties[i] ? -0.5 : 0.0;
  }
  // Edge values are stepped by exact arithmetic (int64 along the rows, exact
  // integral doubles along a row): the same numbers as evaluating each
  // centre afresh. Each row skips the blocks that no edge test can pass
  // (large backdrop triangles' bounds cover many tiles they do not touch).
  std::array<double, 3> step{};  // edge i from one block to the next along a row (exact)
  for (int i = 0; i < 3; ++i) step[i] = static_cast<double>(block_step[i]);
  Quad q;
  std::array<std::int64_t, 3> row = base;  // at (q.x, q.y) = (qx0, q.y)
  for (q.y = qy0; q.y < y1; q.y += 2) {
    const auto [n0, n1] = coverable_quads(row, block_step, slack, blocks_per_row);
    const unsigned rows = quad_rows_inside(rect, q.y);
    for (int i = 0; i < 3; ++i) q.edge[i] = static_cast<double>(row[i] + n0 * block_step[i]) + lane_offset[i];
    for (q.x = qx0 + static_cast<int>(kBlockPixels * n0); q.x < qx0 + kBlockPixels * n1; q.x += kBlockPixels) {
      const LaneMask covered = (q.edge[0] > above[0]) & (q.edge[1] > above[1]) & (q.edge[2] > above[2]);
      // Only a row's first and last blocks can reach past rect.
      const bool inner = q.x >= rect.x0 && q.x + kBlockPixels - 1 < rect.x1;
      q.mask = lane_bits(covered) & rows & (inner ? kAllLanes : quad_columns_inside(rect, q.x));
      if (q.mask != 0) visit(q);
      for (int i = 0; i < 3; ++i) q.edge[i] += step[i];
    }
    for (int i = 0; i < 3; ++i) row[i] += 2 * step_y[i];
  }
}

}  // namespace sheen::cpu
