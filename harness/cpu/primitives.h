#pragma once
// The rasterisable primitives of a frame, in draw order: triangles, and the
// lines of wireframe draws (glPolygonMode GL_LINE, 14.6.4).
#include <cstdint>
#include <vector>

#include "cpu/line_rasterizer.h"
#include "cpu/rasterizer.h"

namespace sheen::cpu {

struct PrimitiveList {
  struct Ref {
    bool line = false;
    std::uint32_t index = 0;  // into triangles or lines
  };
  std::vector<RasterTriangle> triangles;
  std::vector<RasterLine> lines;
  std::vector<Ref> order;  // draw order

  void add(const RasterTriangle& t) {
    order.push_back({false, static_cast<std::uint32_t>(triangles.size())});
    triangles.push_back(t);
  }
  void add(const RasterLine& l) {
    order.push_back({true, static_cast<std::uint32_t>(lines.size())});
    lines.push_back(l);
  }
  const PixelRect& bounds(const Ref& r) const { return r.line ? lines[r.index].bounds : triangles[r.index].bounds; }
  std::uint32_t draw(const Ref& r) const { return r.line ? lines[r.index].draw : triangles[r.index].draw; }
};

}  // namespace sheen::cpu
