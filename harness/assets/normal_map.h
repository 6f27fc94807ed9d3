#pragma once
// The assignment's C++ part: height map -> normal map, exactly as the course
// code does it (original-harness.md, "Height map -> normal map"):
//   c = h(i, j), cx = h((i+1) mod W, j), cy = h(i, (j+1) mod H), h = byte/255
//   n = normalize(scale * (c - cx), scale * (c - cy), 1)
//   byte = (unsigned char)(128 + 127 * n)   (truncated)
// computed in float, as the course code did.
#include "image/image_buf.h"

namespace sheen {

// height: one channel (other channel counts use channel 0). Returns RGB8.
Image8 height_to_normal_map(const Image8& height, float scale);

}  // namespace sheen
