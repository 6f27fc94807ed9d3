#include "cpu/tiles.h"

#include <algorithm>

namespace sheen::cpu {

PixelRect TileBins::rect(int tile) const {
  const int tx = tile % tiles_x, ty = tile / tiles_x;
  return {tx * kTileSize, ty * kTileSize, std::min(width, (tx + 1) * kTileSize),
          std::min(height, (ty + 1) * kTileSize)};
}

TileBins bin_primitives(const PrimitiveList& primitives, int width, int height) {
  TileBins bins;
  bins.width = width;
  bins.height = height;
  bins.tiles_x = (width + kTileSize - 1) / kTileSize;
  bins.tiles_y = (height + kTileSize - 1) / kTileSize;
  bins.primitives.resize(static_cast<std::size_t>(bins.count()));
  for (std::size_t i = 0; i < primitives.order.size(); ++i) {
    const PixelRect& b = primitives.bounds(primitives.order[i]);  // non-empty, inside the viewport
    for (int ty = b.y0 / kTileSize; ty <= (b.y1 - 1) / kTileSize; ++ty) {
      for (int tx = b.x0 / kTileSize; tx <= (b.x1 - 1) / kTileSize; ++tx) {
        bins.primitives[static_cast<std::size_t>(ty) * bins.tiles_x + tx].push_back(static_cast<std::uint32_t>(i));
      }
    }
  }
  return bins;
}

}  // namespace sheen::cpu
