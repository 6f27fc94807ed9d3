#include "cpu/framebuffer.h"

#include <cstring>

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

// to_unorm8 lane by lane: k / 255 computed as the table computes it, with
// k = 255 for v >= 1 (255 / 255 is 1 exactly) and 0 for v <= 0 or NaN.
LaneFloats to_unorm8(const Lanes& v) {
  const Lanes k = select(v >= 1.0, broadcast(255.0), select(v > 0.0, v * 255.0 + 0.5, broadcast(0.0)));
  return __builtin_convertvector(__builtin_convertvector(k, LaneInts), LaneFloats) / 255.0f;
}

}  // namespace

glm::vec4 stored_color(OutputFormat format, const glm::dvec4& color) {
  glm::vec4 c;
  for (int k = 0; k < 4; ++k) c[k] = format == OutputFormat::png ? to_unorm8(color[k]) : static_cast<float>(color[k]);
  return c;
}

void TileTarget::begin(OutputFormat format, int x0, int y0, int x1, int y1, const glm::vec4& clear) {
  format_ = format;
  x0_ = x0, y0_ = y0, x1_ = x1, y1_ = y1;
  stride_ = x1 - x0;
  const std::size_t pixels = static_cast<std::size_t>(stride_) * (y1 - y0);
  color_.resize(4 * pixels);
  depth_.assign(pixels, 1.0);
  for (std::size_t i = 0; i < pixels; ++i) std::memcpy(&color_[4 * i], &clear, sizeof clear);
}

void TileTarget::write_quad_color(int x, int y, unsigned fragments, const std::array<Lanes, 4>& rgba) {
  std::array<LaneFloats, 4> c;
  for (int i = 0; i < 4; ++i) c[i] = format_ == OutputFormat::png ? to_unorm8(rgba[i]) : __builtin_convertvector(rgba[i], LaneFloats);
  // Transposed: lane k's RGBA together, one store per pixel.
  const LaneFloats rg01 = __builtin_shuffle(c[0], c[1], LaneInts{0, 4, 1, 5});
  const LaneFloats ba01 = __builtin_shuffle(c[2], c[3], LaneInts{0, 4, 1, 5});
  const LaneFloats rg23 = __builtin_shuffle(c[0], c[1], LaneInts{2, 6, 3, 7});
  const LaneFloats ba23 = __builtin_shuffle(c[2], c[3], LaneInts{2, 6, 3, 7});
  const std::array<LaneFloats, kLanes> pixels = {
      __builtin_shuffle(rg01, ba01, LaneInts{0, 1, 4, 5}), __builtin_shuffle(rg01, ba01, LaneInts{2, 3, 6, 7}),
      __builtin_shuffle(rg23, ba23, LaneInts{0, 1, 4, 5}), __builtin_shuffle(rg23, ba23, LaneInts{2, 3, 6, 7})};
  float* const quad = &color_[4 * offset(x, y)];
  for (int k = 0; k < kLanes; ++k) {
    if (fragments & (1u << k)) std::memcpy(quad + 4 * lane_offset(k), &pixels[k], sizeof(LaneFloats));
  }
}

Lanes TileTarget::quad_depth(int x, int y) const {
  const double* quad = &depth_[offset(x, y)];
  if (x + 1 < x1_ && y + 1 < y1_) return Lanes{quad[0], quad[1], quad[stride_], quad[stride_ + 1]};
  Lanes d = broadcast(1.0);  // at the rectangle's odd right or top edge
  for (int k = 0; k < kLanes; ++k) {
    if (x + (k & 1) < x1_ && y + (k >> 1) < y1_) d[k] = quad[lane_offset(k)];
  }
  return d;
}

void TileTarget::set_quad_depth(int x, int y, unsigned fragments, const Lanes& depth) {
  double* quad = &depth_[offset(x, y)];
  for (int k = 0; k < kLanes; ++k) {
    if (fragments & (1u << k)) quad[lane_offset(k)] = depth[k];
  }
}

Framebuffer::Framebuffer(int width, int height, OutputFormat format, const glm::dvec4& clear_color, bool keep_depth)
    : format_(format),
      image_(width, height, 4),
      clear_pixel_(stored_color(format, clear_color)),
      depth_(keep_depth ? static_cast<std::size_t>(width) * height : 0, 1.0) {}

void Framebuffer::store(const TileTarget& tile) {
  const std::size_t row_floats = 4 * static_cast<std::size_t>(tile.x1() - tile.x0());
  for (int y = tile.y0(); y < tile.y1(); ++y) {
    std::memcpy(&image_.pixels[image_.index(tile.x0(), image_.height - 1 - y)], tile.color(tile.x0(), y),
                row_floats * sizeof(float));
    if (depth_.empty()) continue;
    for (int x = tile.x0(); x < tile.x1(); ++x) {
      depth_[static_cast<std::size_t>(y) * image_.width + x] = tile.depth(x, y);
    }
  }
}

glm::vec4 Framebuffer::color(int x, int y) const {
  const float* p = &image_.pixels[image_.index(x, image_.height - 1 - y)];
  return {p[0], p[1], p[2], p[3]};
}

}  // namespace sheen::cpu
