#include "cpu/framebuffer.h"

#include <cstdint>
#include <cstring>

#include <xmmintrin.h>  // SSE: part of x86-64

#include "cpu/texture_sampler.h"  // kByte

namespace sheen::cpu {
namespace {

using LaneFloats = float __attribute__((vector_size(kLanes * sizeof(float))));

// An RGBA8 target's k / 255 (as to_float() reads byte k), k = v * 255
// rounded to nearest, 255 for v >= 1 (255 / 255 is 1 exactly), 0 for v <= 0
// or NaN; an RGBA32F target's float. Lane by lane. float(k * (1.0 / 255.0))
// is the float k / 255.0f for every k in 0..255 (tested exhaustively), without
// a division.
LaneFloats stored_lanes(OutputFormat format, const Lanes& v) {
  if (format != OutputFormat::png) return __builtin_convertvector(v, LaneFloats);
  const Lanes k = floor(select(v >= 1.0, broadcast(255.0), select(v > 0.0, v * 255.0 + 0.5, broadcast(0.0))));
  return __builtin_convertvector(k * kByte, LaneFloats);
}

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
  const LaneFloats c = stored_lanes(format, Lanes{color.r, color.g, color.b, color.a});  // one lane per channel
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

void TileTarget::write_quad_color(int x, int y, unsigned fragments, const std::array<Lanes, 4>& rgba) {
  std::array<LaneFloats, 4> c;
  for (int i = 0; i < 4; ++i) c[i] = stored_lanes(format_, rgba[i]);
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
