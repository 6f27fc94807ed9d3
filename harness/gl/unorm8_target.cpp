#include "gl/unorm8_target.h"

#include <algorithm>
#include <cmath>

namespace sheen {

ImageF unorm8_target_colours(const ImageF& float_render) {
  ImageF out = float_render;
  for (float& v : out.pixels) {
    const float clamped = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
    v = std::nearbyint(clamped * 255.0f) / 255.0f;
  }
  return out;
}

}  // namespace sheen
