#pragma once
// The CPU reference's render target. Colour is kept as the target stores it
// (17.3.x, 2.3.4.1): OutputFormat::png behaves like an RGBA8 target (clamp to
// [0,1], round v * 255 to nearest, k / 255; NaN -> 0), exr like RGBA32F
// (float, unclamped). Without blending the last write wins, so converting at
// each write gives what converting at the end would. Depth is double rather
// than 24-bit fixed point: the scenes have no coplanar surfaces, so the extra
// precision can only remove z-fighting, never change which surface is
// nearest by more than 2^-24.
//
// A tile is rasterised into a TileTarget of its own (colour and depth of
// 64 x 64 pixels, small enough to stay in the cache), cleared as glClear
// does (17.4.3: colour to the clear colour, depth to 1) just before, and
// stored into the Framebuffer's picture once, after. The picture is what
// rendering into one frame-sized buffer gives, without its cache misses.
#include <array>
#include <cstddef>
#include <cstring>
#include <vector>

#include <glm/glm.hpp>

#include "cpu/lanes.h"
#include "cpu/texture_sampler.h"  // kByte
#include "image/image_buf.h"
#include "scene/scene.h"

namespace sheen::cpu {

// Colour as the target of `format` stores it.
glm::vec4 stored_color(OutputFormat format, const glm::dvec4& color);

class TileTarget {
 public:
  // A 2x2 quad at even window (x, y) and its fragment 0's place in the
  // tile, found once for the quad's depth test and writes.
  struct QuadSpot {
    int x = 0, y = 0;
    std::size_t offset = 0;
  };
  // The quads whose fragments the lanes hold (lanes.h): a block's side by
  // side, or two quads of anywhere in the tile (quad_shading.cpp pairs them).
  struct QuadPos {
    std::array<QuadSpot, kQuads> quad;
  };

  // Clears the window rectangle [x0, x1) x [y0, y1) (at most kTileSize
  // square) to `clear` (a stored colour) and depth 1, and targets it.
  void begin(OutputFormat format, int x0, int y0, int x1, int y1, const glm::vec4& clear);

  // Window coordinates (x, y) inside the rectangle, y = 0 at the bottom.
  double& depth(int x, int y) { return depth_[offset(x, y)]; }
  double depth(int x, int y) const { return depth_[offset(x, y)]; }
  // Lane k's pixel: its quad's fragment k % 4.
  std::size_t lane_offset(const QuadPos& q, int k) const {
    return q.quad[static_cast<std::size_t>(k / kQuadLanes)].offset + static_cast<std::size_t>(k & 1) +
           static_cast<std::size_t>((k >> 1) & 1) * static_cast<std::size_t>(stride_);
  }
  QuadSpot quad_spot(int x, int y) const { return {x, y, offset(x, y)}; }
  // The block at (x, y): its quads side by side.
  QuadPos quad_pos(int x, int y) const {
    QuadPos q;
    for (int i = 0; i < kQuads; ++i) q.quad[static_cast<std::size_t>(i)] = quad_spot(x + 2 * i, y);
    return q;
  }
  // The depths of the lanes' fragments (lanes outside the rectangle read 1);
  // and the `fragments` (bit k: lane k) of them set to `depth`.
  Lanes quad_depth(const QuadPos& q) const;
  void set_quad_depth(const QuadPos& q, unsigned fragments, const Lanes& depth);
  // The fragments (bit k) of the lanes: lane k's RGBA is lane k of rgba.
  void write_quad_color(const QuadPos& q, unsigned fragments, const std::array<Lanes, 4>& rgba);

  int x0() const { return x0_; }
  int y0() const { return y0_; }
  int x1() const { return x1_; }
  int y1() const { return y1_; }
  const float* color(int x, int y) const { return &color_[4 * offset(x, y)]; }

 private:
  std::size_t offset(int x, int y) const { return static_cast<std::size_t>(y - y0_) * stride_ + (x - x0_); }

  OutputFormat format_ = OutputFormat::png;
  int x0_ = 0, y0_ = 0, x1_ = 0, y1_ = 0, stride_ = 0;
  std::vector<float> color_;   // RGBA, rows in window order
  std::vector<double> depth_;
};

class Framebuffer {
 public:
  // keep_depth: also keep each tile's final depth (tests read it). The
  // picture is not cleared: each of its pixels is unset until its tile is
  // stored (render_tiles stores every tile).
  Framebuffer(int width, int height, OutputFormat format, const glm::dvec4& clear_color, bool keep_depth = false);

  int width() const { return image_.width; }
  int height() const { return image_.height; }
  OutputFormat format() const { return format_; }
  const glm::vec4& clear_pixel() const { return clear_pixel_; }

  // Copies a finished tile into the picture (and the depth, if kept).
  void store(const TileTarget& tile);

  // Window coordinates (x, y), y = 0 at the bottom.
  glm::vec4 color(int x, int y) const;
  double depth(int x, int y) const { return depth_.at(static_cast<std::size_t>(y) * image_.width + x); }

  // The picture, row 0 = top; the framebuffer is left empty.
  ImageF take_image() { return std::move(image_); }

 private:
  OutputFormat format_;
  ImageF image_;  // row 0 = top = window y height - 1
  glm::vec4 clear_pixel_;
  std::vector<double> depth_;  // window order; empty unless kept
};

// The per-quad reads and writes, inline: called for every quad, they take
// the twin's colour in registers (measured 4 to 5% faster per frame than
// calls into framebuffer.cpp).
namespace detail {

using LaneFloats = float __attribute__((vector_size(kLanes * sizeof(float))));

// An RGBA8 target's k / 255 (as to_float() reads byte k), k = v * 255
// rounded to nearest, 255 for v >= 1 (255 / 255 is 1 exactly), 0 for v <= 0
// or NaN; an RGBA32F target's float. Lane by lane. float(k * (1.0 / 255.0))
// is the float k / 255.0f for every k in 0..255 (tested exhaustively), without
// a division.
inline LaneFloats stored_lanes(OutputFormat format, const Lanes& v) {
  if (format != OutputFormat::png) return __builtin_convertvector(v, LaneFloats);
  const Lanes k = floor(select(v >= 1.0, broadcast(255.0), select(v > 0.0, v * 255.0 + 0.5, broadcast(0.0))));
  return __builtin_convertvector(k * kByte, LaneFloats);
}

}  // namespace detail

inline void TileTarget::write_quad_color(const QuadPos& q, unsigned fragments, const std::array<Lanes, 4>& rgba) {
  std::array<detail::LaneFloats, 4> c;
  for (int i = 0; i < 4; ++i) c[i] = detail::stored_lanes(format_, rgba[i]);
  // Lane k's RGBA (16 bytes at `pixel`) into its pixel, if it is written.
  auto store = [&](int k, const void* pixel) {
    if (fragments == kAllLanes || (fragments & (1u << k))) std::memcpy(&color_[4 * lane_offset(q, k)], pixel, 16);
  };
  // Transposed by shuffles (within each 4-lane half with two quads: pixel k
  // and k + 4 share a vector), one store per pixel.
#if defined(__AVX512F__)
  const detail::LaneFloats rg0 = __builtin_shuffle(c[0], c[1], LaneInts{0, 8, 1, 9, 4, 12, 5, 13});
  const detail::LaneFloats ba0 = __builtin_shuffle(c[2], c[3], LaneInts{0, 8, 1, 9, 4, 12, 5, 13});
  const detail::LaneFloats rg1 = __builtin_shuffle(c[0], c[1], LaneInts{2, 10, 3, 11, 6, 14, 7, 15});
  const detail::LaneFloats ba1 = __builtin_shuffle(c[2], c[3], LaneInts{2, 10, 3, 11, 6, 14, 7, 15});
  const LaneInts first = {0, 1, 8, 9, 4, 5, 12, 13}, second = {2, 3, 10, 11, 6, 7, 14, 15};
#else
  const detail::LaneFloats rg0 = __builtin_shuffle(c[0], c[1], LaneInts{0, 4, 1, 5});
  const detail::LaneFloats ba0 = __builtin_shuffle(c[2], c[3], LaneInts{0, 4, 1, 5});
  const detail::LaneFloats rg1 = __builtin_shuffle(c[0], c[1], LaneInts{2, 6, 3, 7});
  const detail::LaneFloats ba1 = __builtin_shuffle(c[2], c[3], LaneInts{2, 6, 3, 7});
  const LaneInts first = {0, 1, 4, 5}, second = {2, 3, 6, 7};
#endif
  const std::array<detail::LaneFloats, 4> pixels = {__builtin_shuffle(rg0, ba0, first), __builtin_shuffle(rg0, ba0, second),
                                                    __builtin_shuffle(rg1, ba1, first), __builtin_shuffle(rg1, ba1, second)};
  for (int k = 0; k < kLanes; ++k) {
    store(k, reinterpret_cast<const float*>(&pixels[static_cast<std::size_t>(k % 4)]) + 4 * (k / 4));
  }
}

inline Lanes TileTarget::quad_depth(const QuadPos& q) const {
  bool inside = true;  // every quad inside the rectangle
  for (const QuadSpot& s : q.quad) inside = inside && s.x + 1 < x1_ && s.y + 1 < y1_;
  if (inside) {  // each quad's two rows, two depths each (lanes 4q, 4q + 1 and 4q + 2, 4q + 3)
#if defined(__AVX512F__)
    const double* row0 = &depth_[q.quad[0].offset];
    const double* row1 = &depth_[q.quad[kQuads - 1].offset];
    __m512d d = _mm512_castpd128_pd512(_mm_loadu_pd(row0));
    d = _mm512_insertf64x2(d, _mm_loadu_pd(row0 + stride_), 1);
    d = _mm512_insertf64x2(d, _mm_loadu_pd(row1), 2);
    return _mm512_insertf64x2(d, _mm_loadu_pd(row1 + stride_), 3);
#elif defined(__AVX__)
    const double* row0 = &depth_[q.quad[0].offset];
    return _mm256_loadu2_m128d(row0 + stride_, row0);
#else
    Lanes d;
    for (int k = 0; k < kLanes; ++k) d[k] = depth_[lane_offset(q, k)];
    return d;
#endif
  }
  Lanes d = broadcast(1.0);  // lanes outside the rectangle (its right or top edge)
  for (int k = 0; k < kLanes; ++k) {
    const QuadSpot& s = q.quad[static_cast<std::size_t>(k / kQuadLanes)];
    if (s.x + (k & 1) < x1_ && s.y + ((k >> 1) & 1) < y1_) d[k] = depth_[lane_offset(q, k)];
  }
  return d;
}

inline void TileTarget::set_quad_depth(const QuadPos& q, unsigned fragments, const Lanes& depth) {
  if (fragments == kAllLanes) {  // two depths at a time, as quad_depth reads them
    for (int k = 0; k < kLanes; k += 2) std::memcpy(&depth_[lane_offset(q, k)], reinterpret_cast<const double*>(&depth) + k, 16);
    return;
  }
  for (int k = 0; k < kLanes; ++k) {
    if (fragments & (1u << k)) depth_[lane_offset(q, k)] = depth[k];
  }
}

}  // namespace sheen::cpu
