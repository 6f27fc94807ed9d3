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
#include <vector>

#include <glm/glm.hpp>

#include "cpu/lanes.h"
#include "image/image_buf.h"
#include "scene/scene.h"

namespace sheen::cpu {

// Colour as the target of `format` stores it.
glm::vec4 stored_color(OutputFormat format, const glm::dvec4& color);

class TileTarget {
 public:
  // Clears the window rectangle [x0, x1) x [y0, y1) (at most kTileSize
  // square) to `clear` (a stored colour) and depth 1, and targets it.
  void begin(OutputFormat format, int x0, int y0, int x1, int y1, const glm::vec4& clear);

  // Window coordinates (x, y) inside the rectangle, y = 0 at the bottom.
  double& depth(int x, int y) { return depth_[offset(x, y)]; }
  double depth(int x, int y) const { return depth_[offset(x, y)]; }
  // Fragment k of the 2x2 quad at even (x, y), relative to fragment 0.
  std::size_t lane_offset(int k) const { return static_cast<std::size_t>(k & 1) + (k >> 1) * static_cast<std::size_t>(stride_); }
  // The depths of the quad's fragments, lane k = fragment k (lanes outside
  // the rectangle read 1); and the `fragments` (bit k) of them set to `depth`.
  Lanes quad_depth(int x, int y) const;
  void set_quad_depth(int x, int y, unsigned fragments, const Lanes& depth);
  // The fragments (bit k) of the 2x2 quad at even (x, y): fragment k's RGBA
  // is lane k of rgba (lanes.h).
  void write_quad_color(int x, int y, unsigned fragments, const std::array<Lanes, 4>& rgba);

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

}  // namespace sheen::cpu
