#pragma once
// Screen tiles for the threads. Each tile rasterises, in draw order, every
// primitive whose bounds overlap it, and writes only its own pixels, so the
// picture does not depend on how many threads there are or which tile runs
// first. Tiles are kTileSize square (even, so no 2x2 quad straddles two).
#include <cstdint>
#include <vector>

#include "cpu/primitives.h"

namespace sheen::cpu {

inline constexpr int kTileSize = 64;
static_assert(kTileSize % 2 == 0);

struct TileBins {
  int width = 0, height = 0;
  int tiles_x = 0, tiles_y = 0;
  std::vector<std::vector<std::uint32_t>> primitives;  // per tile, indices into PrimitiveList::order

  int count() const { return tiles_x * tiles_y; }
  PixelRect rect(int tile) const;  // clamped to the viewport
};

// Bins once, after all geometry is processed.
TileBins bin_primitives(const PrimitiveList& primitives, int width, int height);

}  // namespace sheen::cpu
