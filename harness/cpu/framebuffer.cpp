#include "cpu/framebuffer.h"

#include <cstdint>
#include <cstring>

#include <xmmintrin.h>  // SSE: part of x86-64

namespace sheen::cpu {
namespace {

// Copies n floats (a multiple of 4) past the cache where dst allows: the
// picture is written once and read only after the frame (measured 2 to 3%
// faster per 640 x 480 frame than memcpy here). Callers end with _mm_sfence.
void stream_row(float* dst, const float* src, std::size_t n) {
  if ((reinterpret_cast<std::uintptr_t>(dst) & 15) != 0) {
    std::memcpy(dst, src, n * sizeof(float));
    return;
  }
  for (std::size_t i = 0; i < n; i += 4) _mm_stream_ps(dst + i, _mm_loadu_ps(src + i));
}

}  // namespace

glm::vec4 stored_color(OutputFormat format, const glm::dvec4& color) {
  // One lane per channel.
  Lanes v{};
  v[0] = color.r, v[1] = color.g, v[2] = color.b, v[3] = color.a;
  const detail::LaneFloats c = detail::stored_lanes(format, v);
  return {c[0], c[1], c[2], c[3]};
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

Framebuffer::Framebuffer(int width, int height, OutputFormat format, const glm::dvec4& clear_color, bool keep_depth)
    : format_(format),
      image_(width, height, 4, kNoFill),  // the tiles store every pixel
      clear_pixel_(stored_color(format, clear_color)),
      depth_(keep_depth ? static_cast<std::size_t>(width) * height : 0, 1.0) {}

void Framebuffer::store(const TileTarget& tile) {
  const std::size_t row_floats = 4 * static_cast<std::size_t>(tile.x1() - tile.x0());
  for (int y = tile.y0(); y < tile.y1(); ++y) {
    stream_row(&image_.pixels[image_.index(tile.x0(), image_.height - 1 - y)], tile.color(tile.x0(), y), row_floats);
    if (depth_.empty()) continue;
    for (int x = tile.x0(); x < tile.x1(); ++x) {
      depth_[static_cast<std::size_t>(y) * image_.width + x] = tile.depth(x, y);
    }
  }
  _mm_sfence();  // the streamed rows are visible to the thread that joins this one
}

glm::vec4 Framebuffer::color(int x, int y) const {
  const float* p = &image_.pixels[image_.index(x, image_.height - 1 - y)];
  return {p[0], p[1], p[2], p[3]};
}

}  // namespace sheen::cpu
