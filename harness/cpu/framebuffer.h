#pragma once
// The CPU reference's render target. Colour is kept as the target stores it
// (17.3.x, 2.3.4.1): OutputFormat::png behaves like an RGBA8 target (clamp to
// [0,1], round v * 255 to nearest, k / 255; NaN -> 0), exr like RGBA32F
// (float, unclamped). Without blending the last write wins, so converting at
// each write gives what converting at the end would. Colour rows are stored
// as the output picture has them (row 0 = top = window y height - 1); depth
// in window order. Depth is double rather than 24-bit fixed point: the
// scenes have no coplanar surfaces, so the extra precision can only remove
// z-fighting, never change which surface is nearest by more than 2^-24.
#include <array>
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "cpu/lanes.h"
#include "image/image_buf.h"
#include "scene/scene.h"

namespace sheen::cpu {

class Framebuffer {
 public:
  // Cleared as glClear does (17.4.3): colour to `clear_color`, depth to 1.
  Framebuffer(int width, int height, OutputFormat format, const glm::dvec4& clear_color);

  int width() const { return image_.width; }
  int height() const { return image_.height; }

  // Window coordinates (x, y), y = 0 at the bottom.
  double& depth(int x, int y) { return depth_[static_cast<std::size_t>(y) * image_.width + x]; }
  void write_color(int x, int y, const glm::dvec4& color);
  // The same for the fragments (bit k) of the 2x2 quad at even (x, y):
  // fragment k's RGBA is lane k of rgba (lanes.h).
  void write_quad_color(int x, int y, unsigned fragments, const std::array<Lanes, 4>& rgba);
  glm::vec4 color(int x, int y) const;

  // The picture, row 0 = top; the framebuffer is left empty.
  ImageF take_image() { return std::move(image_); }

 private:
  float* pixel(int x, int y) { return &image_.pixels[image_.index(x, image_.height - 1 - y)]; }

  OutputFormat format_;
  ImageF image_;
  std::vector<double> depth_;
};

}  // namespace sheen::cpu
