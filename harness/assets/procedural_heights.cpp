// The built-in height maps (procedural.h), one channel, 255 = high. Each
// tiles with GL_REPEAT, as the normal map's wrap-around neighbours assume.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "assets/brick_layout.h"
#include "assets/procedural_builders.h"

namespace sheen::builtin {
namespace {

constexpr int kBumpsSize = 128;
constexpr int kBumpCell = 16;  // 8 x 8 domes

Image8 grey(int size, const std::function<double(int x, int y)>& height) {
  return render_image(size, size, 1, [&](int x, int y) { return glm::dvec3(height(x, y)); });
}

// Spherical domes of radius 6.5 texels centred in each cell.
double dome(int x, int y) {
  const double dx = x % kBumpCell + 0.5 - kBumpCell / 2.0, dy = y % kBumpCell + 0.5 - kBumpCell / 2.0;
  const double r = 6.5;
  return std::sqrt(std::max(0.0, 1.0 - (dx * dx + dy * dy) / (r * r)));
}

// Distance along one axis on a wrapping texture of `size` texels.
double wrapped(double d, double size) {
  d = std::abs(d);
  return std::min(d, size - d);
}

// Cellular tiles: the groove lies where the nearest two sites are equally
// far; sites are jittered on a 6 x 6 grid with wrap-around distances.
double mosaic(int x, int y, int size) {
  constexpr int kCells = 6;
  const double cell = static_cast<double>(size) / kCells;
  double d1 = 1e9, d2 = 1e9;
  std::uint32_t nearest = 0;
  for (std::uint32_t k = 0; k < kCells * kCells; ++k) {
    const double sx = (k % kCells + 0.15 + 0.7 * hash01(k, 3)) * cell;
    const double sy = (k / kCells + 0.15 + 0.7 * hash01(k, 4)) * cell;
    const double dx = wrapped(x + 0.5 - sx, size), dy = wrapped(y + 0.5 - sy, size);
    const double d = std::sqrt(dx * dx + dy * dy);
    if (d < d1) {
      d2 = d1;
      d1 = d;
      nearest = k;
    } else if (d < d2) {
      d2 = d;
    }
  }
  const double groove = std::clamp((d2 - d1) / 2.0 / 1.5, 0.0, 1.0);
  return groove * (0.8 + 0.2 * hash01(nearest, 5));
}

}  // namespace

Image8 outward_bumps() { return grey(kBumpsSize, dome); }

Image8 inward_bumps() {
  Image8 image = outward_bumps();
  for (auto& v : image.pixels) v = static_cast<std::uint8_t>(255 - v);
  return image;
}

Image8 brick_height() {
  return grey(kBrickTextureSize, [](int x, int y) {
    return std::clamp(brick_texel(x, y).edge / 3.0, 0.0, 1.0);  // 3-texel bevel into the groove
  });
}

Image8 stripes_height() {
  constexpr int kSize = 257, kStripes = 8;
  return grey(kSize, [](int x, int) {
    const double phase = 2.0 * std::numbers::pi * kStripes * (x + 0.5) / kSize;
    return std::clamp(0.5 + 1.2 * std::sin(phase), 0.0, 1.0);
  });
}

Image8 mosaic_height() {
  constexpr int kSize = 129;
  return grey(kSize, [](int x, int y) { return mosaic(x, y, kSize); });
}

}  // namespace sheen::builtin
