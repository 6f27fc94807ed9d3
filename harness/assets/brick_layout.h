#pragma once
// Private to assets/: the running-bond brick pattern shared by the brick
// decal and the brick height map, so that the two line up on the torus.
#include <cstdint>

namespace sheen::builtin {

constexpr int kBrickTextureSize = 200;  // NPOT on purpose, like the course's brick
constexpr int kBrickWidth = 50;         // 4 bricks per course
constexpr int kBrickHeight = 25;        // 8 courses; odd courses shift half a brick
constexpr int kMortarWidth = 4;

struct BrickTexel {
  std::uint32_t brick = 0;  // which brick (for per-brick colour), wraps with the texture
  double edge = 0.0;        // texels from the texel centre into the brick; <= 0 in mortar
};

// Texel (x, y) of the 200 x 200 pattern; it tiles with GL_REPEAT.
BrickTexel brick_texel(int x, int y);

}  // namespace sheen::builtin
