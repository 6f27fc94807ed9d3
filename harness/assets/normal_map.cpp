#include "assets/normal_map.h"

#include <glm/glm.hpp>

namespace sheen {
namespace {

// One packed component: [-1,1] -> 1..255, truncated like the course's cast.
std::uint8_t pack(float n) { return static_cast<std::uint8_t>(128.0f + 127.0f * n); }

}  // namespace

Image8 height_to_normal_map(const Image8& height, float scale) {
  const int w = height.width, h = height.height;
  Image8 out(w, h, 3);
  auto value = [&](int x, int y) { return static_cast<float>(height.at(x, y, 0)) / 255.0f; };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float c = value(x, y);
      const float cx = value((x + 1) % w, y);  // wrap-around neighbours
      const float cy = value(x, (y + 1) % h);
      const glm::vec3 n = glm::normalize(glm::vec3(scale * (c - cx), scale * (c - cy), 1.0f));
      for (int k = 0; k < 3; ++k) out.at(x, y, k) = pack(n[k]);
    }
  }
  return out;
}

}  // namespace sheen
