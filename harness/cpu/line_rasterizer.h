#pragma once
// Line segments, width 1, by the diamond-exit rule of GL 4.5 compatibility
// spec 14.5.1: the segment from p_a to p_b produces the fragment of pixel
// (i, j) if it exits the open diamond |x - x_c| + |y - y_c| < 1/2 around the
// pixel's centre; a diamond the segment ends in is not exited, so the last
// pixel is left out and polylines hit shared endpoints once. Boundary cases
// follow the spec's perturbation of both endpoints by -(eps, eps^2), decided
// exactly on the snapped fixed-point coordinates (rasterizer.h). Used for
// wireframe scenes (glPolygonMode GL_LINE, 14.6.4): each triangle's edges.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "cpu/rasterizer.h"

namespace sheen::cpu {

struct RasterLine {
  WindowVertex a, b;                   // p_a (start), p_b (end)
  std::array<std::uint32_t, 2> id{};  // the vertices' indices in their draw's vertex pool
  PixelRect bounds;                   // pixels it can produce, in the viewport
  std::uint32_t draw = 0;
};

// nullopt when the segment can produce no fragment in the viewport.
std::optional<RasterLine> setup_line(const WindowVertex& a, const WindowVertex& b,
                                     const std::array<std::uint32_t, 2>& id, int width, int height);

// The pixels (x, y) of the line's fragments inside rect, each once, sorted
// so that the fragments of one 2x2 quad are adjacent.
void line_fragments(const RasterLine& line, const PixelRect& rect, std::vector<glm::ivec2>& out);

// 14.5.1: t = ((p_r - p_a) . (p_b - p_a)) / |p_b - p_a|^2 for the centre p_r
// of pixel (px, py); defined for any pixel (helper fragments).
double line_parameter(const RasterLine& line, int px, int py);

}  // namespace sheen::cpu
