#include "assets/brick_layout.h"

#include <algorithm>

namespace sheen::builtin {

BrickTexel brick_texel(int x, int y) {
  const int course = y / kBrickHeight;
  const int shifted = x + (course % 2) * (kBrickWidth / 2);
  const int column = (shifted / kBrickWidth) % (kBrickTextureSize / kBrickWidth);
  // Half the mortar on each side of a brick: centres in texel units.
  const double lx = shifted % kBrickWidth + 0.5, ly = y % kBrickHeight + 0.5;
  const double m = kMortarWidth / 2.0;
  const double edge = std::min({lx - m, kBrickWidth - m - lx, ly - m, kBrickHeight - m - ly});
  return {static_cast<std::uint32_t>(course * 16 + column), edge};
}

}  // namespace sheen::builtin
