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

using LaneFloats = float __attribute__((vector_size(kLanes * sizeof(float))));

// to_unorm8 lane by lane: k / 255 computed as the table computes it.
LaneFloats to_unorm8(const Lanes& v) {
  const LaneMask inside = (v > 0.0) & (v < 1.0);  // NaN: outside, 0
  const LaneInts k = __builtin_convertvector(select(inside, v * 255.0 + 0.5, broadcast(0.0)), LaneInts);
  const LaneFloats unorm = __builtin_convertvector(k, LaneFloats) / 255.0f;
  const LaneFloats one = {1.0f, 1.0f, 1.0f, 1.0f};
  return __builtin_convertvector(v >= 1.0, LaneInts) ? one : unorm;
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

void Framebuffer::write_quad_color(int x, int y, unsigned fragments, const std::array<Lanes, 4>& rgba) {
  std::array<LaneFloats, 4> c;
  for (int i = 0; i < 4; ++i) c[i] = format_ == OutputFormat::png ? to_unorm8(rgba[i]) : __builtin_convertvector(rgba[i], LaneFloats);
  for (int k = 0; k < kLanes; ++k) {
    if ((fragments & (1u << k)) == 0) continue;
    float* p = pixel(x + (k & 1), y + (k >> 1));
    for (int i = 0; i < 4; ++i) p[i] = c[i][k];
  }
}

glm::vec4 Framebuffer::color(int x, int y) const {
  const float* p = &image_.pixels[image_.index(x, image_.height - 1 - y)];
  return {p[0], p[1], p[2], p[3]};
}

}  // namespace sheen::cpu
