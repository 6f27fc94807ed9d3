#include "cpu/framebuffer.h"

#include <array>


namespace sheen::cpu {
namespace {

// k / 255 as to_float() reads byte k.
struct Unorm8Table {
  std::array<float, 256> value{};
  Unorm8Table() {
    for (int k = 0; k < 256; ++k) value[k] = static_cast<float>(k) / 255.0f;
  }
};
const Unorm8Table kUnorm8;

float to_unorm8(double v) {
  if (!(v > 0.0)) return 0.0f;  // also NaN
  if (v >= 1.0) return 1.0f;
  return kUnorm8.value[static_cast<int>(v * 255.0 + 0.5)];  // floor: the value is positive
}

}  // namespace

Framebuffer::Framebuffer(int width, int height, OutputFormat format, const glm::dvec4& clear_color)
    : format_(format), image_(width, height, 4), depth_(static_cast<std::size_t>(width) * height, 1.0) {
  if (width == 0 || height == 0) return;
  write_color(0, height - 1, clear_color);  // picture pixel 0
  for (std::size_t i = 4; i < image_.pixels.size(); ++i) image_.pixels[i] = image_.pixels[i - 4];
}

void Framebuffer::write_color(int x, int y, const glm::dvec4& color) {
  float* p = pixel(x, y);
  if (format_ == OutputFormat::png) {
    for (int k = 0; k < 4; ++k) p[k] = to_unorm8(color[k]);
  } else {
    for (int k = 0; k < 4; ++k) p[k] = static_cast<float>(color[k]);
  }
}

glm::vec4 Framebuffer::color(int x, int y) const {
  const float* p = &image_.pixels[image_.index(x, image_.height - 1 - y)];
  return {p[0], p[1], p[2], p[3]};
}

}  // namespace sheen::cpu
