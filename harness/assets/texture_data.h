#pragma once
// Texture contents as both renderers see them: the GL path uploads these very
// levels (glTexImage2D level by level), the CPU reference samples them.
#include <array>
#include <vector>

#include "image/image_buf.h"

namespace sheen {

struct MipChain {
  std::vector<Image8> levels;  // level 0 first, down to 1 x 1
};

// Cube faces in GL order: +x, -x, +y, -y, +z, -z (the course's xpos, xneg,
// ypos, yneg, zpos, zneg).
using CubeFaces = std::array<Image8, 6>;
using CubeMips = std::array<MipChain, 6>;

}  // namespace sheen
